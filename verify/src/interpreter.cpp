// Loading a validated tree into the interpreter (verify/include/otg/verify/interpreter.hpp):
// expressions become postfix programs over the Context's members, with every name resolved here
// (variables, family functions, profiles: per family, below).
#include <otg/verify/interpreter.hpp>

#include <stdexcept>
#include <type_traits>

#include <otg/codegen/model.hpp>

namespace otg::verify {

namespace {

using interp::Op;

template <class F>
using Member = double F::Ctx::*;

// The context members that are tree variables, by family (family.json "variables").
Member<Type2Family> context_member(Type2Family, const std::string& name) {
  using C = Type2Family::Ctx;
  if (name == "p") return &C::p;
  if (name == "v") return &C::v;
  if (name == "pt") return &C::pt;
  if (name == "vt") return &C::vt;
  if (name == "vmax") return &C::vmax;
  if (name == "amax") return &C::amax;
  if (name == "t") return &C::t;
  if (name == "eps_p") return &C::eps_p;
  return nullptr;
}

Member<Type4Family> context_member(Type4Family, const std::string& name) {
  using C = Type4Family::Ctx;
  if (name == "p") return &C::p;
  if (name == "v") return &C::v;
  if (name == "a") return &C::a;
  if (name == "pt") return &C::pt;
  if (name == "vt") return &C::vt;
  if (name == "vmax") return &C::vmax;
  if (name == "amax") return &C::amax;
  if (name == "jmax") return &C::jmax;
  if (name == "t") return &C::t;
  if (name == "eps_p") return &C::eps_p;
  if (name == "eps_v") return &C::eps_v;
  if (name == "eps_d") return &C::eps_d;
  return nullptr;
}

// The family functions of the context (family.json "functions") with their arity; nullptr when
// the context has none of that name. The Type II context implements none.
interp::Function<Type2Family::Ctx> context_function(Type2Family, const std::string&, int& arity) {
  arity = 0;
  return nullptr;
}

interp::Function<Type4Family::Ctx> context_function(Type4Family, const std::string& name, int& arity) {
  using C = Type4Family::Ctx;
  using Fn = interp::Function<C>;
  struct Entry {
    const char* name;
    int arity;
    Fn fn;
  };
  static const Entry table[] = {
      {"reach_dist", 1, [](const C& c, const double* x) { return c.reach_dist(x[0]); }},
      {"change_dist", 2, [](const C& c, const double* x) { return c.change_dist(x[0], x[1]); }},
      {"ramp_dist", 1, [](const C& c, const double* x) { return c.ramp_dist(x[0]); }},
      {"turn_junction", 1, [](const C& c, const double* x) { return c.turn_junction(x[0]); }},
      {"ramp_peak", 1, [](const C& c, const double* x) { return c.ramp_peak(x[0]); }},
      {"ramp_first_peak", 1, [](const C& c, const double* x) { return c.ramp_first_peak(x[0]); }},
      {"ramp_low", 1, [](const C& c, const double* x) { return c.ramp_low(x[0]); }},
      {"dip_junction", 1, [](const C& c, const double* x) { return c.dip_junction(x[0]); }},
      {"pair_time", 1, [](const C& c, const double* x) { return c.pair_time(x[0]); }},
      {"cruise_dist", 1, [](const C& c, const double* x) { return c.cruise_dist(x[0]); }},
  };
  for (const Entry& e : table)
    if (name == e.name) {
      arity = e.arity;
      return e.fn;
    }
  arity = 0;
  return nullptr;
}

gen::type2::Profile profile_of(Type2Family, const std::string& name) { return type2_profile(name); }
gen::type4::Profile profile_of(Type4Family, const std::string& name) { return type4_profile(name); }

interp::Compare compare_of(codegen::CompareOp op) {
  switch (op) {
    case codegen::CompareOp::less: return interp::Compare::less;
    case codegen::CompareOp::less_equal: return interp::Compare::less_equal;
    case codegen::CompareOp::greater: return interp::Compare::greater;
    case codegen::CompareOp::greater_equal: return interp::Compare::greater_equal;
  }
  throw std::invalid_argument("unknown comparison operator");
}

template <class F>
class Compiler {
 public:
  using Instr = interp::Instr<typename F::Ctx>;

  Compiler(const codegen::Tree& tree, interp::Storage<F>& s) : tree_(tree), s_(s) {}

  interp::Code compile(const codegen::Expr& e) {
    interp::Code c;
    c.begin = static_cast<int>(s_.code.size());
    emit(e, 0);
    c.end = static_cast<int>(s_.code.size());
    return c;
  }

  interp::Predicate compile(const codegen::Predicate& p) {
    interp::Predicate r;
    r.lhs = compile(p.lhs);
    r.rhs = compile(p.rhs);
    r.op = compare_of(p.op);
    return r;
  }

 private:
  // Appends the postfix code of e; `base` is the stack depth before it. Derived quantities are
  // inlined (the generated code calls derived_<name>(c), which evaluates the same expression on
  // the same context).
  void emit(const codegen::Expr& e, int base) {
    using codegen::ExprKind;
    auto push = [&](Instr i) {
      s_.code.push_back(i);
    };
    auto need = [&](int depth) {
      if (depth > interp::kMaxStack)
        throw std::invalid_argument(tree_.file + ": expression too deep for the interpreter");
      if (depth > s_.max_stack) s_.max_stack = depth;
    };
    switch (e.kind) {
      case ExprKind::number: {
        Instr i;
        i.op = Op::constant;
        // as generated: T(num), or T(num) / T(den)
        i.value = e.value.den == 1 ? static_cast<double>(e.value.num)
                                   : static_cast<double>(e.value.num) / static_cast<double>(e.value.den);
        need(base + 1);
        push(i);
        return;
      }
      case ExprKind::name: {
        const int d = tree_.find_derived(e.name);
        if (d >= 0) {
          if (++inline_depth_ > 1000) throw std::invalid_argument(tree_.file + ": derived quantities form a cycle");
          emit(tree_.derived[static_cast<std::size_t>(d)].expr, base);
          --inline_depth_;
          return;
        }
        Instr i;
        i.op = Op::variable;
        i.variable = context_member(F{}, e.name);
        if (!i.variable)
          throw std::invalid_argument(tree_.file + ": variable '" + e.name + "' is not a member of the " + F::name +
                                      " context");
        need(base + 1);
        push(i);
        return;
      }
      case ExprKind::negate:
        emit(e.args.at(0), base);
        push(Instr{Op::negate});
        return;
      case ExprKind::binary: {
        emit(e.args.at(0), base);
        emit(e.args.at(1), base + 1);
        Op op;
        switch (e.op) {
          case '+': op = Op::add; break;
          case '-': op = Op::sub; break;
          case '*': op = Op::mul; break;
          case '/': op = Op::div; break;
          default: throw std::invalid_argument(tree_.file + ": unknown operator");
        }
        push(Instr{op});
        return;
      }
      case ExprKind::power: {
        emit(e.args.at(0), base);
        Op op;
        switch (e.exponent) {
          case 2: op = Op::pow2; break;
          case 3: op = Op::pow3; break;
          case 4: op = Op::pow4; break;
          default: throw std::invalid_argument(tree_.file + ": exponent outside 2..4");
        }
        push(Instr{op});
        return;
      }
      case ExprKind::call: {
        Instr i;
        std::size_t arity = 1;
        if (e.name == "sqrt") i.op = Op::sqrt;
        else if (e.name == "abs") i.op = Op::abs;
        else if (e.name == "min") i.op = Op::min, arity = 2;
        else if (e.name == "max") i.op = Op::max, arity = 2;
        else {
          // a family function (Type II: rejected before, reject_family_functions)
          int n = 0;
          i.op = Op::call;
          i.function = context_function(F{}, e.name, n);
          if (!i.function)
            throw std::invalid_argument(tree_.file + ": unknown function '" + e.name + "': the " + F::name +
                                        " context implements no such family function");
          if (n > interp::kMaxArity) throw std::invalid_argument(tree_.file + ": too many arguments of '" + e.name + "'");
          i.arity = n;
          arity = static_cast<std::size_t>(n);
        }
        if (e.args.size() != arity) throw std::invalid_argument(tree_.file + ": wrong arity of '" + e.name + "'");
        for (std::size_t k = 0; k < e.args.size(); ++k) emit(e.args[k], base + static_cast<int>(k));
        push(i);
        return;
      }
    }
    throw std::invalid_argument(tree_.file + ": unknown expression kind");
  }

  const codegen::Tree& tree_;
  interp::Storage<F>& s_;
  int inline_depth_ = 0;
};

// The Type II context has no family functions (family.json "functions"): a tree calling one is
// rejected up front, naming where the call is.
void reject_family_functions(const codegen::Family& family, const codegen::Tree& tree) {
  auto check = [&](const codegen::Expr& e, const std::string& subject, const std::string& what) {
    codegen::for_each_reference(e, [&](const codegen::Expr& r) {
      if (r.kind != codegen::ExprKind::call || codegen::function_arity(r.name)) return;
      throw std::invalid_argument(tree.file + ": " + subject + ": " + what + " calls the family function '" + r.name +
                                  "'" + (family.find_function(r.name) ? "" : " (not declared)") +
                                  "; the interpreter evaluates only Type II trees on otg::type2::Context<double>, "
                                  "which implements no family functions");
    });
  };
  for (const codegen::Derived& d : tree.derived) check(d.expr, "field derived." + d.name, "expr");
  for (const codegen::Node& n : tree.nodes) {
    if (n.is_leaf()) {
      for (std::size_t k = 0; k < n.domain.size(); ++k) {
        check(n.domain[k].lhs, n.subject, "domain[" + std::to_string(k) + "]");
        check(n.domain[k].rhs, n.subject, "domain[" + std::to_string(k) + "]");
      }
      continue;
    }
    check(n.predicate.lhs, n.subject, "if");
    check(n.predicate.rhs, n.subject, "if");
    for (const codegen::EdgeSpec* edge : {&n.then_edge, &n.else_edge}) {
      const std::string name = edge == &n.then_edge ? "then" : "else";
      for (const codegen::Action& a : edge->actions) {
        if (a.kind != codegen::Action::Kind::phase) continue;
        check(a.u, n.subject, "edge '" + name + "' phase u");
        check(a.duration, n.subject, "edge '" + name + "' phase duration");
      }
    }
  }
}

}  // namespace

gen::type2::Profile type2_profile(const std::string& name) {
  for (int k = 0; k < gen::type2::kProfileCount; ++k) {
    const auto p = static_cast<gen::type2::Profile>(k);
    if (name == gen::type2::profile_name(p)) return p;
  }
  throw std::invalid_argument("unknown Type II profile '" + name + "'");
}

gen::type4::Profile type4_profile(const std::string& name) {
  for (int k = 0; k < gen::type4::kProfileCount; ++k) {
    const auto p = static_cast<gen::type4::Profile>(k);
    if (name == gen::type4::profile_name(p)) return p;
  }
  throw std::invalid_argument("unknown Type IV profile '" + name + "'");
}

template <class F>
BasicTreeInterpreter<F>::BasicTreeInterpreter(const codegen::Family& family, const codegen::Tree& tree) {
  if (family.name != F::name)
    throw std::invalid_argument(std::string("this interpreter evaluates the trees of family ") + F::name +
                                ", not of family '" + family.name + "'");
  if (tree.root_index < 0 || !tree.computes_valid)
    throw std::invalid_argument(tree.file + ": the tree was not validated");
  if constexpr (std::is_same_v<F, Type2Family>) reject_family_functions(family, tree);
  auto s = std::make_shared<interp::Storage<F>>();
  s->name = tree.name;
  s->source = tree.file;
  s->sha256 = tree.sha256;
  Compiler<F> compiler(tree, *s);

  const std::vector<codegen::EdgeRef> edge_refs = codegen::edge_list(tree);
  for (const codegen::Node& n : tree.nodes) {
    s->node_ids.push_back(n.id);
    s->node_docs.push_back(n.doc);
    s->node_texts.push_back(codegen::node_text(n));
    for (const std::string& d : n.domain_texts) s->domain_texts.push_back(d);
  }
  for (const codegen::EdgeRef& e : edge_refs) s->edge_actions.push_back(codegen::actions_text(*e.spec));

  int edge_index = 0;
  auto edge = [&](const codegen::EdgeSpec& spec) {
    interp::Edge e;
    e.index = edge_index++;
    e.target = spec.target;
    if (e.target < 0 || e.target >= static_cast<int>(tree.nodes.size()))
      throw std::invalid_argument(tree.file + ": unresolved edge target '" + spec.to + "'");
    e.action_begin = static_cast<int>(s->actions.size());
    for (const codegen::Action& a : spec.actions) {
      interp::Action x;
      x.negate = a.kind == codegen::Action::Kind::negate;
      if (!x.negate) {
        x.u = compiler.compile(a.u);
        x.duration = compiler.compile(a.duration);
      }
      s->actions.push_back(x);
    }
    e.action_end = static_cast<int>(s->actions.size());
    return e;
  };
  for (const codegen::Node& n : tree.nodes) {
    interp::Node x;
    x.leaf = n.is_leaf();
    if (x.leaf) {
      x.profile_begin = static_cast<int>(s->profiles.size());
      for (const std::string& p : n.leaf) s->profiles.push_back(profile_of(F{}, p));
      x.profile_count = static_cast<int>(n.leaf.size());
      x.domain_begin = static_cast<int>(s->domain.size());
      if (n.domain.size() != n.domain_texts.size())
        throw std::invalid_argument(tree.file + ": " + n.subject + ": domain not parsed");
      for (const codegen::Predicate& p : n.domain) s->domain.push_back(compiler.compile(p));
      x.domain_end = static_cast<int>(s->domain.size());
    } else {
      x.predicate = compiler.compile(n.predicate);
      x.then_edge = edge(n.then_edge);  // then before else: the generated numbering
      x.else_edge = edge(n.else_edge);
    }
    s->nodes.push_back(x);
  }
  if (edge_index != static_cast<int>(edge_refs.size())) throw std::logic_error("edge numbering differs from edge_list");

  // tables, pointing into the strings above (which are complete now and never change)
  for (std::size_t i = 0; i < tree.nodes.size(); ++i)
    s->node_info.push_back({s->node_ids[i].c_str(), s->node_docs[i].c_str(), s->node_texts[i].c_str(),
                            tree.nodes[i].is_leaf()});
  for (std::size_t k = 0; k < edge_refs.size(); ++k)
    s->edge_info.push_back({edge_refs[k].from, edge_refs[k].to, edge_refs[k].branch, s->edge_actions[k].c_str()});

  name = s->name.c_str();
  source = s->source.c_str();
  sha256 = s->sha256.c_str();
  computes = tree.computes;
  node_count = static_cast<int>(s->nodes.size());
  edge_count = static_cast<int>(s->edge_info.size());
  root = tree.root_index;
  nodes = s->node_info.data();
  edges = s->edge_info.data();
  storage_ = std::move(s);
}

template <class F>
BasicInterpretedTrees<F> BasicInterpretedTrees<F>::from(const codegen::Family& family) {
  const codegen::Tree* found[4] = {nullptr, nullptr, nullptr, nullptr};
  for (const codegen::Tree& t : family.trees) {
    const auto k = static_cast<std::size_t>(t.computes);
    if (k >= 4) throw std::invalid_argument(t.file + ": unknown tree kind");
    if (found[k]) throw std::invalid_argument(t.file + ": a second tree computing " + t.computes_text);
    found[k] = &t;
  }
  static const char* const kinds[4] = {"t_min", "t_begin", "t_end", "profile"};
  for (std::size_t k = 0; k < 4; ++k)
    if (!found[k]) throw std::invalid_argument(family.file + ": no tree computes " + kinds[k]);
  return {BasicTreeInterpreter<F>(family, *found[0]), BasicTreeInterpreter<F>(family, *found[1]),
          BasicTreeInterpreter<F>(family, *found[2]), BasicTreeInterpreter<F>(family, *found[3])};
}

template class BasicTreeInterpreter<Type2Family>;
template class BasicTreeInterpreter<Type4Family>;
template struct BasicInterpretedTrees<Type2Family>;
template struct BasicInterpretedTrees<Type4Family>;

}  // namespace otg::verify
