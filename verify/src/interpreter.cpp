// Loading a validated tree into the interpreter (verify/include/otg/verify/interpreter.hpp):
// expressions become postfix programs over the Context's members, with every name resolved here.
#include <otg/verify/interpreter.hpp>

#include <stdexcept>

#include <otg/codegen/model.hpp>

namespace otg::verify {

namespace {

using interp::Instr;
using interp::Op;

using Member = double interp::Ctx::*;

Member context_member(const std::string& name) {
  using C = interp::Ctx;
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

interp::Compare compare_of(codegen::CompareOp op) {
  switch (op) {
    case codegen::CompareOp::less: return interp::Compare::less;
    case codegen::CompareOp::less_equal: return interp::Compare::less_equal;
    case codegen::CompareOp::greater: return interp::Compare::greater;
    case codegen::CompareOp::greater_equal: return interp::Compare::greater_equal;
  }
  throw std::invalid_argument("unknown comparison operator");
}

class Compiler {
 public:
  Compiler(const codegen::Tree& tree, interp::Storage& s) : tree_(tree), s_(s) {}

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
        i.variable = context_member(e.name);
        if (!i.variable)
          throw std::invalid_argument(tree_.file + ": variable '" + e.name + "' is not a member of the Type II context");
        need(base + 1);
        push(i);
        return;
      }
      case ExprKind::negate:
        emit(e.args.at(0), base);
        push({Op::negate, 0, nullptr});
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
        push({op, 0, nullptr});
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
        push({op, 0, nullptr});
        return;
      }
      case ExprKind::call: {
        Op op;
        std::size_t arity = 1;
        if (e.name == "sqrt") op = Op::sqrt;
        else if (e.name == "abs") op = Op::abs;
        else if (e.name == "min") op = Op::min, arity = 2;
        else if (e.name == "max") op = Op::max, arity = 2;
        else throw std::invalid_argument(tree_.file + ": unknown function '" + e.name + "'");  // see reject_family_functions
        if (e.args.size() != arity) throw std::invalid_argument(tree_.file + ": wrong arity of '" + e.name + "'");
        for (std::size_t k = 0; k < e.args.size(); ++k) emit(e.args[k], base + static_cast<int>(k));
        push({op, 0, nullptr});
        return;
      }
    }
    throw std::invalid_argument(tree_.file + ": unknown expression kind");
  }

  const codegen::Tree& tree_;
  interp::Storage& s_;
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

TreeInterpreter::TreeInterpreter(const codegen::Family& family, const codegen::Tree& tree) {
  if (family.name != "type2")
    throw std::invalid_argument("the interpreter evaluates Type II trees, not family '" + family.name + "'");
  if (tree.root_index < 0 || !tree.computes_valid)
    throw std::invalid_argument(tree.file + ": the tree was not validated");
  reject_family_functions(family, tree);
  auto s = std::make_shared<interp::Storage>();
  s->name = tree.name;
  s->source = tree.file;
  s->sha256 = tree.sha256;
  Compiler compiler(tree, *s);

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
      for (const std::string& p : n.leaf) s->profiles.push_back(type2_profile(p));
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

InterpretedTrees InterpretedTrees::from(const codegen::Family& family) {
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
  return {TreeInterpreter(family, *found[0]), TreeInterpreter(family, *found[1]),
          TreeInterpreter(family, *found[2]), TreeInterpreter(family, *found[3])};
}

}  // namespace otg::verify
