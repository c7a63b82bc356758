// A tree interpreter with exactly the semantics of the code otg-codegen generates
// (codegen/src/emit_cpp.cpp, contract in runtime/include/otg/tree_support.hpp), for the trees of
// family type2 on otg::type2::Context<double> and of family type4 on otg::type4::Context<double>
// (the family functions of trees/type4/family.json included: the context's const members). It
// lets the verifier run the runtime's steps and the checks on trees that were never compiled:
// mutated copies of the JSON trees (verify/src/mutants.hpp).
//
// Semantics, identical to the generated code (checked bitwise by tests/verify/interpreter_test.cpp):
//  - variables are the Context's members of the same name (resolved once, at load time);
//    derived quantities are evaluated on the current context wherever they are used (they are
//    inlined into the expressions that use them);
//  - a family function call f(x, y) evaluates its arguments and calls c.f(x, y);
//  - arithmetic in double, in the generated order: a literal N is double(N), a literal N/D is
//    double(N) / double(D); x^2 = x*x, x^3 = x*x*x, x^4 = (x*x)*(x*x); sqrt and abs are std::;
//    min(x, y) = y < x ? y : x, max(x, y) = x < y ? y : x (otg::fn);
//  - a decision node compares lhs OP rhs with the predicate's operator (<, <=, >, >=) and takes
//    the then edge when it holds;
//  - edge actions in order: negate -> c.negate(), phase -> c.phase(u, duration) (a failed phase
//    returns the error LeafRef, node -1);
//  - probe calls: probe.node(i, c) on entering node i (file order index), probe.edge(k) with the
//    generated edge numbering (for each decision node in file order: then edge, else edge) before
//    the edge's actions, probe.leaf(i) at the leaf, which returns its profiles.
// The object mirrors the generated structs' interface (name, computes, node_count, edge_count,
// root, nodes[], edges[], evaluate, violated_domain, domain_size, domain_text, decision_margin),
// as non-static members, so that code written against `tree.nodes[i].id` works with both.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <otg/generated/type2/profiles.hpp>
#include <otg/generated/type4/profiles.hpp>
#include <otg/tree_support.hpp>
#include <otg/type2/context.hpp>
#include <otg/type4/context.hpp>

namespace otg::codegen {
struct Family;
struct Tree;
}  // namespace otg::codegen

namespace otg::verify {

// The families the interpreter evaluates: their context in double and their profile enum.
struct Type2Family {
  using Ctx = otg::type2::Context<double>;
  using Profile = gen::type2::Profile;
  static constexpr const char* name = "type2";
};
struct Type4Family {
  using Ctx = otg::type4::Context<double>;
  using Profile = gen::type4::Profile;
  static constexpr const char* name = "type4";
};

namespace interp {

enum class Op : std::uint8_t { constant, variable, negate, add, sub, mul, div, pow2, pow3, pow4, sqrt, abs, min, max, call };

// A family function of the context, called on its arguments (at most kMaxArity).
template <class Ctx>
using Function = double (*)(const Ctx&, const double* args);
inline constexpr int kMaxArity = 4;

// One instruction of a postfix program.
template <class Ctx>
struct Instr {
  Op op = Op::constant;
  double value = 0;                 // constant
  double Ctx::*variable = nullptr;  // variable
  Function<Ctx> function = nullptr;  // call
  int arity = 0;                     // call
};

// A postfix program: instructions [begin, end) of the tree's code vector.
struct Code {
  int begin = 0, end = 0;
};

enum class Compare : std::uint8_t { less, less_equal, greater, greater_equal };

struct Predicate {
  Code lhs, rhs;
  Compare op = Compare::less;
};

struct Action {
  bool negate = false;
  // phase (the two programs)
  Code u, duration;  // phase
};

struct Edge {
  int index = -1;   // in the generated edge table
  int target = -1;  // node index
  int action_begin = 0, action_end = 0;  // into actions
};

struct Node {
  bool leaf = false;
  Predicate predicate;  // decision
  Edge then_edge, else_edge;
  int profile_begin = 0, profile_count = 0;  // leaf: into profiles
  int domain_begin = 0, domain_end = 0;      // leaf: into domain
};

// Everything the interpreter points into; shared between copies, never modified after loading.
template <class F>
struct Storage {
  std::string name, source, sha256;
  std::vector<std::string> node_ids, node_docs, node_texts, edge_actions, domain_texts;
  std::vector<otg::NodeInfo> node_info;
  std::vector<otg::EdgeInfo> edge_info;
  std::vector<Instr<typename F::Ctx>> code;
  std::vector<Node> nodes;
  std::vector<Action> actions;
  std::vector<Predicate> domain;
  std::vector<typename F::Profile> profiles;
  int max_stack = 0;
};

// Postfix evaluation; the stack depth was bounded at load time (kMaxStack).
inline constexpr int kMaxStack = 64;

template <class Ctx>
double run(const Instr<Ctx>* ip, const Instr<Ctx>* end, const Ctx& c) {
  double st[kMaxStack];
  int sp = 0;
  for (; ip != end; ++ip) {
    switch (ip->op) {
      case Op::constant: st[sp++] = ip->value; break;
      case Op::variable: st[sp++] = c.*(ip->variable); break;
      case Op::negate: st[sp - 1] = -st[sp - 1]; break;
      case Op::add: --sp; st[sp - 1] = st[sp - 1] + st[sp]; break;
      case Op::sub: --sp; st[sp - 1] = st[sp - 1] - st[sp]; break;
      case Op::mul: --sp; st[sp - 1] = st[sp - 1] * st[sp]; break;
      case Op::div: --sp; st[sp - 1] = st[sp - 1] / st[sp]; break;
      case Op::pow2: st[sp - 1] = otg::fn::pow2<double>(st[sp - 1]); break;
      case Op::pow3: st[sp - 1] = otg::fn::pow3<double>(st[sp - 1]); break;
      case Op::pow4: st[sp - 1] = otg::fn::pow4<double>(st[sp - 1]); break;
      case Op::sqrt: st[sp - 1] = otg::fn::sqrt<double>(st[sp - 1]); break;
      case Op::abs: st[sp - 1] = otg::fn::abs<double>(st[sp - 1]); break;
      case Op::min: --sp; st[sp - 1] = otg::fn::min<double>(st[sp - 1], st[sp]); break;
      case Op::max: --sp; st[sp - 1] = otg::fn::max<double>(st[sp - 1], st[sp]); break;
      case Op::call:
        sp -= ip->arity;
        st[sp] = ip->function(c, st + sp);
        ++sp;
        break;
    }
  }
  return st[0];
}

inline bool compare(Compare op, double l, double r) {
  switch (op) {
    case Compare::less: return l < r;
    case Compare::less_equal: return l <= r;
    case Compare::greater: return l > r;
    case Compare::greater_equal: return l >= r;
  }
  return false;
}

inline bool is_less(Compare op) { return op == Compare::less || op == Compare::less_equal; }

}  // namespace interp

// The profile of a profile name ("None" included); throws std::invalid_argument when unknown.
gen::type2::Profile type2_profile(const std::string& name);
gen::type4::Profile type4_profile(const std::string& name);

template <class F>
class BasicTreeInterpreter {
 public:
  using Family = F;
  using Profile = typename F::Profile;
  using Ctx = typename F::Ctx;

  // `tree` must belong to `family` (of the family F) and both must have passed otg::codegen
  // validation (load_checked_family, or validate_family without diagnostics). Throws
  // std::invalid_argument for what the context cannot evaluate (a variable it does not have, an
  // unknown profile or function; for Type II, any call of a family function: family.json
  // "functions", which its context does not implement).
  BasicTreeInterpreter(const codegen::Family& family, const codegen::Tree& tree);

  // The generated structs' interface.
  const char* name = "";
  const char* source = "";
  const char* sha256 = "";
  otg::TreeKind computes = otg::TreeKind::t_min;
  int node_count = 0, edge_count = 0, root = 0;
  const otg::NodeInfo* nodes = nullptr;
  const otg::EdgeInfo* edges = nullptr;

  // Optional record of the nodes evaluations reach (every evaluation, whatever the probe): bit
  // visit_base + node of the words at `visits` is set. nullptr: nothing is recorded. The mutation
  // test records the unmutated trees' visits per case: a mutant of a node can change the outcome
  // of a case only where an evaluation reaches that node (evaluations are deterministic).
  std::uint64_t* visits = nullptr;
  int visit_base = 0;

  template <class Probe>
  otg::LeafRef<Profile> evaluate(Ctx& c, Probe& probe) const {
    const interp::Storage<F>& s = *storage_;
    const interp::Instr<Ctx>* code = s.code.data();
    int i = root;
    for (;;) {
      if (visits) {
        const int bit = visit_base + i;
        visits[bit >> 6] |= std::uint64_t{1} << (bit & 63);
      }
      probe.node(i, c);
      const interp::Node& n = s.nodes[static_cast<std::size_t>(i)];
      if (n.leaf) {
        probe.leaf(i);
        return {i, s.profiles.data() + n.profile_begin, n.profile_count};
      }
      const double l = interp::run(code + n.predicate.lhs.begin, code + n.predicate.lhs.end, c);
      const double r = interp::run(code + n.predicate.rhs.begin, code + n.predicate.rhs.end, c);
      const interp::Edge& e = interp::compare(n.predicate.op, l, r) ? n.then_edge : n.else_edge;
      probe.edge(e.index);
      for (int k = e.action_begin; k < e.action_end; ++k) {
        const interp::Action& a = s.actions[static_cast<std::size_t>(k)];
        if (a.negate) {
          c.negate();
        } else {
          const double u = interp::run(code + a.u.begin, code + a.u.end, c);
          const double d = interp::run(code + a.duration.begin, code + a.duration.end, c);
          if (!c.phase(u, d)) return {};
        }
      }
      i = e.target;
    }
  }

  otg::LeafRef<Profile> evaluate(Ctx& c) const {
    otg::NoProbe probe;
    return evaluate(c, probe);
  }

  int domain_size(int node) const noexcept {
    if (node < 0 || node >= node_count) return 0;
    const interp::Node& n = storage_->nodes[static_cast<std::size_t>(node)];
    return n.domain_end - n.domain_begin;
  }

  const char* domain_text(int node, int k) const noexcept {
    if (k < 0 || k >= domain_size(node)) return nullptr;
    return storage_->domain_texts[static_cast<std::size_t>(storage_->nodes[static_cast<std::size_t>(node)].domain_begin + k)]
        .c_str();
  }

  // Index of the first domain predicate of leaf `node` that fails by more than tol
  // (otg::holds_within), or -1 when all hold (and for decision nodes).
  int violated_domain(int node, const Ctx& c, double tol) const {
    if (node < 0 || node >= node_count) return -1;
    const interp::Storage<F>& s = *storage_;
    const interp::Node& n = s.nodes[static_cast<std::size_t>(node)];
    const interp::Instr<Ctx>* code = s.code.data();
    for (int k = n.domain_begin; k < n.domain_end; ++k) {
      const interp::Predicate& p = s.domain[static_cast<std::size_t>(k)];
      const double l = interp::run(code + p.lhs.begin, code + p.lhs.end, c);
      const double r = interp::run(code + p.rhs.begin, code + p.rhs.end, c);
      if (!otg::holds_within<double>(l, r, interp::is_less(p.op), tol)) return k - n.domain_begin;
    }
    return -1;
  }

  // lhs - rhs of a decision node's predicate; 0 for leaves.
  double decision_margin(int node, const Ctx& c) const {
    if (node < 0 || node >= node_count) return 0;
    const interp::Node& n = storage_->nodes[static_cast<std::size_t>(node)];
    if (n.leaf) return 0;
    const interp::Instr<Ctx>* code = storage_->code.data();
    return interp::run(code + n.predicate.lhs.begin, code + n.predicate.lhs.end, c) -
           interp::run(code + n.predicate.rhs.begin, code + n.predicate.rhs.end, c);
  }

 private:
  std::shared_ptr<const interp::Storage<F>> storage_;
};

using TreeInterpreter = BasicTreeInterpreter<Type2Family>;
using Type4TreeInterpreter = BasicTreeInterpreter<Type4Family>;
extern template class BasicTreeInterpreter<Type2Family>;
extern template class BasicTreeInterpreter<Type4Family>;

// The four trees of a validated family as a tree set (runtime/include/otg/type2/steps.hpp,
// type4/tree_set.hpp): t1a computes t_min, t1b t_begin, t1c t_end, t2 the profile. Throws
// std::invalid_argument when the family does not have exactly one tree of each kind.
template <class F>
struct BasicInterpretedTrees {
  BasicTreeInterpreter<F> t1a, t1b, t1c, t2;

  static BasicInterpretedTrees from(const codegen::Family& family);
};

using InterpretedTrees = BasicInterpretedTrees<Type2Family>;
using Type4InterpretedTrees = BasicInterpretedTrees<Type4Family>;
extern template struct BasicInterpretedTrees<Type2Family>;
extern template struct BasicInterpretedTrees<Type4Family>;

// The verifier's probe for an interpreted tree: counts every edge and leaf hit and checks the leaf
// domains (the dynamic counterpart of CoverageProbe, probes.hpp; vectors sized by the tree).
template <class F>
class DynamicCoverageProbe {
  const BasicTreeInterpreter<F>* tree_;

 public:
  explicit DynamicCoverageProbe(const BasicTreeInterpreter<F>& tree)
      : tree_(&tree),
        edges(static_cast<std::size_t>(tree.edge_count), 0),
        leaves(static_cast<std::size_t>(tree.node_count), 0) {}

  std::vector<std::uint64_t> edges;
  std::vector<std::uint64_t> leaves;
  std::uint64_t domain_checks = 0;
  std::vector<std::string> domain_violations;  // first few, for the failure message
  std::uint64_t domain_violation_count = 0;
  double domain_tol = 1e-9;

  void node(int i, const typename F::Ctx& c) {
    if (!tree_->nodes[i].is_leaf) return;
    ++domain_checks;
    const int bad = tree_->violated_domain(i, c, domain_tol);
    if (bad >= 0) {
      ++domain_violation_count;
      if (domain_violations.size() < 5)
        domain_violations.push_back(std::string(tree_->nodes[i].id) + ": " + tree_->domain_text(i, bad));
    }
  }
  void edge(int k) { ++edges[static_cast<std::size_t>(k)]; }
  void leaf(int i) { ++leaves[static_cast<std::size_t>(i)]; }

  const BasicTreeInterpreter<F>& tree() const { return *tree_; }
};

// Probes for an interpreted tree set, in the shape the checks expect (members t1a .. t2).
template <class F>
struct BasicDynamicProbes {
  explicit BasicDynamicProbes(const BasicInterpretedTrees<F>& t) : t1a(t.t1a), t1b(t.t1b), t1c(t.t1c), t2(t.t2) {}
  DynamicCoverageProbe<F> t1a, t1b, t1c, t2;

  std::uint64_t domain_violation_count() const {
    return t1a.domain_violation_count + t1b.domain_violation_count + t1c.domain_violation_count +
           t2.domain_violation_count;
  }
  // The first violation recorded, "" when none.
  std::string first_domain_violation() const {
    for (const DynamicCoverageProbe<F>* p : {&t1a, &t1b, &t1c, &t2})
      if (!p->domain_violations.empty()) return p->domain_violations.front();
    return "";
  }
};

using DynamicProbes = BasicDynamicProbes<Type2Family>;
using Type4DynamicProbes = BasicDynamicProbes<Type4Family>;

}  // namespace otg::verify
