// The committed generated type2 headers compile (warning-free) with double and
// Boost.Multiprecision, and evaluate hand-made states to the leaves the trees prescribe.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <otg/generated/type2/trees.hpp>

namespace {

namespace gen = otg::gen::type2;
namespace mp = boost::multiprecision;
using Float50 = mp::cpp_bin_float_50;
using Float50Et = mp::number<mp::cpp_bin_float<50>, mp::et_on>;  // force expression templates

// Minimal context: state, limits, time left; phases integrate with a constant control.
template <class T>
struct MockContext {
  using Scalar = T;
  T p = 0, v = 0, pt = 0, vt = 0, vmax = 1, amax = 1, t = 0;
  T eps_p = 0;  // position precision (a variable of trees/type2/family.json)
  int negations = 0;

  void negate() {
    p = -p;
    v = -v;
    pt = -pt;
    vt = -vt;
    ++negations;
  }
  bool phase(const T& u, const T& d) {
    if (d < 0) return false;
    p += v * d + u * d * d / 2;
    v += u * d;
    t -= d;
    return true;
  }
};

struct CountingProbe {
  std::vector<int> nodes, edges;
  int leaf_node = -1;
  template <class Ctx>
  void node(int i, const Ctx&) { nodes.push_back(i); }
  void edge(int k) { edges.push_back(k); }
  void leaf(int i) { leaf_node = i; }
};

template <class T>
MockContext<T> state(double p, double v, double pt, double vt, double vmax, double amax, double t = 0) {
  MockContext<T> c;
  c.p = T(p); c.v = T(v); c.pt = T(pt); c.vt = T(vt); c.vmax = T(vmax); c.amax = T(amax); c.t = T(t);
  return c;
}

template <class Tree, class T>
std::string leaf_id(MockContext<T> c, CountingProbe* probe_out = nullptr) {
  CountingProbe probe;
  otg::LeafRef<gen::Profile> r = Tree::evaluate(c, probe);
  if (!r.ok()) return "error";
  EXPECT_EQ(probe.leaf_node, r.node);
  EXPECT_EQ(probe.nodes.back(), r.node);
  EXPECT_EQ(Tree::violated_domain(r.node, c, T(1e-12)), -1) << Tree::nodes[r.node].id;  // domain holds at the leaf
  if (probe_out) *probe_out = probe;
  return Tree::nodes[r.node].id;
}

// Instantiates every entry point of a tree for scalar type T.
template <class Tree, class T>
void instantiate_all() {
  MockContext<T> c = state<T>(0, 0, 1, 0, 10, 1, 5);
  CountingProbe probe;
  otg::NoProbe none;
  (void)Tree::evaluate(c, probe);
  (void)Tree::evaluate(c, none);
  MockContext<T> d = state<T>(0, 0, 1, 0, 10, 1, 5);
  (void)Tree::evaluate(d);
  for (int n = 0; n < Tree::node_count; ++n) {
    T m = Tree::decision_margin(n, c);
    if (Tree::nodes[n].is_leaf) {
      EXPECT_TRUE(m == 0);
    }
    (void)Tree::violated_domain(n, c, T(1e-9));
    EXPECT_EQ(Tree::domain_text(n, Tree::domain_size(n)), nullptr);
  }
  EXPECT_EQ(Tree::decision_margin(-1, c), T(0));
  EXPECT_EQ(Tree::violated_domain(Tree::node_count, c, T(0)), -1);
}

template <class TypeParam>
void every_entry_point_instantiates() {
  instantiate_all<gen::Tree1A, TypeParam>();
  instantiate_all<gen::Tree1B, TypeParam>();
  instantiate_all<gen::Tree1C, TypeParam>();
  instantiate_all<gen::Tree2, TypeParam>();
}

template <class TypeParam>
void tree_1a_leaves() {
  using T = TypeParam;
  EXPECT_EQ((leaf_id<gen::Tree1A>(state<T>(0, 0, 1, 0, 10, 1))), "1A.005");   // peak 1 <= vmax: PosNeg
  EXPECT_EQ((leaf_id<gen::Tree1A>(state<T>(0, 0, 1, 0, 0.5, 1))), "1A.006");  // cruise at vmax
  EXPECT_EQ((leaf_id<gen::Tree1A>(state<T>(0, 0, -1, 0, 10, 1))), "1A.005");  // mirrored
  // v above vmax: a phase action brings it to vmax first.
  CountingProbe probe;
  EXPECT_EQ((leaf_id<gen::Tree1A>(state<T>(0, 3, 100, 0, 2, 1), &probe)), "1A.006");
  EXPECT_EQ(probe.edges.front(), 0);
  gen::Profile first = gen::Tree1A::leaf_profiles_storage[0];
  EXPECT_EQ(first, gen::Profile::PosNeg);
}

// First profile candidate of the leaf reached (the node ids of trees 1B, 1C and 2 are left to
// the tree authors; the profiles are what the runtime depends on).
template <class Tree, class T>
gen::Profile leaf_profile(MockContext<T> c, CountingProbe* probe_out = nullptr) {
  CountingProbe probe;
  otg::LeafRef<gen::Profile> r = Tree::evaluate(c, probe);
  if (!r.ok() || r.count < 1) {
    ADD_FAILURE() << Tree::name << ": no leaf reached";
    return gen::Profile::None;
  }
  EXPECT_TRUE(Tree::nodes[r.node].is_leaf);
  EXPECT_EQ(probe.leaf_node, r.node);
  EXPECT_EQ(Tree::violated_domain(r.node, c, T(1e-12)), -1) << Tree::nodes[r.node].id;
  if (probe_out) *probe_out = probe;
  return r.profiles[0];
}

template <class TypeParam>
void tree_1b_and_1c_leaves() {
  using T = TypeParam;
  // Same-sign velocities, cannot stop before pt, need not turn back: an inoperative interval,
  // from the slowest motion without turning back (1B) to the fastest one that turns back (1C).
  EXPECT_EQ((leaf_profile<gen::Tree1B>(state<T>(0, 1, 0.5, 1, 2, 1))), gen::Profile::NegPos);
  EXPECT_EQ((leaf_profile<gen::Tree1C>(state<T>(0, 1, 0.5, 1, 2, 1))), gen::Profile::NegPos);
  // Mirrored (negative velocities): the same profiles in the mirrored problem.
  EXPECT_EQ((leaf_profile<gen::Tree1B>(state<T>(0, -1, -0.5, -1, 2, 1))), gen::Profile::NegPos);
  // Far target: it can stop and wait, no interval (profile None) in both trees.
  EXPECT_EQ((leaf_profile<gen::Tree1B>(state<T>(0, 1, 5, 1, 2, 1))), gen::Profile::None);
  EXPECT_EQ((leaf_profile<gen::Tree1C>(state<T>(0, 1, 5, 1, 2, 1))), gen::Profile::None);
  // Opposite signs: no interval.
  EXPECT_EQ((leaf_profile<gen::Tree1C>(state<T>(0, 1, 0.5, -1, 2, 1))), gen::Profile::None);
}

template <class Tree>
bool took_negate_edge(const CountingProbe& probe) {
  for (int k : probe.edges)
    if (std::string(Tree::edges[k].actions).find("negate") != std::string::npos) return true;
  return false;
}

template <class TypeParam>
void tree_2_negates_when_velocity_above_target() {
  using T = TypeParam;
  CountingProbe probe;
  // v > vt: the tree mirrors the problem so that v <= vt; then a cruise between v and vt.
  MockContext<T> c = state<T>(0, 1, 1, 0, 2, 1, 3);
  EXPECT_EQ((leaf_profile<gen::Tree2>(c, &probe)), gen::Profile::PosZeroPos);
  EXPECT_TRUE(took_negate_edge<gen::Tree2>(probe));
  MockContext<T> d = c;
  (void)gen::Tree2::evaluate(d);
  EXPECT_EQ(d.negations, 1);
  // v <= vt: no negation.
  MockContext<T> e = state<T>(0, 0, 1, 1, 2, 1, 3);
  CountingProbe plain;
  (void)leaf_profile<gen::Tree2>(e, &plain);
  EXPECT_FALSE(took_negate_edge<gen::Tree2>(plain));
  (void)gen::Tree2::evaluate(e);
  EXPECT_EQ(e.negations, 0);
}

// The same checks for every scalar type, one test suite per type.
#define OTG_SCALAR_TESTS(Suite, Scalar)                                                   \
  TEST(Suite, EveryEntryPointInstantiates) { every_entry_point_instantiates<Scalar>(); } \
  TEST(Suite, Tree1ALeaves) { tree_1a_leaves<Scalar>(); }                                 \
  TEST(Suite, Tree1BAndTree1CLeaves) { tree_1b_and_1c_leaves<Scalar>(); }                 \
  TEST(Suite, Tree2NegatesWhenVelocityAboveTarget) { tree_2_negates_when_velocity_above_target<Scalar>(); }

OTG_SCALAR_TESTS(GeneratedTreesDouble, double)
OTG_SCALAR_TESTS(GeneratedTreesFloat50, Float50)
OTG_SCALAR_TESTS(GeneratedTreesFloat50EtOn, Float50Et)

TEST(GeneratedTables, Profiles) {
  EXPECT_EQ(gen::kProfileCount, 8);
  static_assert(gen::mirror(gen::Profile::PosZeroNeg) == gen::Profile::NegZeroPos);
  static_assert(gen::mirror(gen::Profile::None) == gen::Profile::None);
  EXPECT_STREQ(gen::profile_name(gen::Profile::NegPos), "NegPos");
}

// The generated tables are consistent with each other, for every tree (structure only: the
// node counts belong to the tree authors and change with the trees).
template <class Tree>
void tables_consistent() {
  int decisions = 0;
  for (int n = 0; n < Tree::node_count; ++n) {
    if (!Tree::nodes[n].is_leaf) ++decisions;
    for (int k = 0; k < Tree::domain_size(n); ++k) {
      EXPECT_NE(Tree::domain_text(n, k), nullptr);
    }
    if (!Tree::nodes[n].is_leaf) {
      EXPECT_EQ(Tree::domain_size(n), 0);
    }
    EXPECT_EQ(std::string(Tree::nodes[n].id).rfind(std::string(Tree::name) + ".", 0), 0u);
  }
  EXPECT_EQ(Tree::edge_count, 2 * decisions);
  EXPECT_TRUE(Tree::root >= 0 && Tree::root < Tree::node_count);
  for (int k = 0; k < Tree::edge_count; ++k) {
    EXPECT_TRUE(Tree::edges[k].from >= 0 && Tree::edges[k].from < Tree::node_count);
    EXPECT_TRUE(Tree::edges[k].to >= 0 && Tree::edges[k].to < Tree::node_count);
    EXPECT_FALSE(Tree::nodes[Tree::edges[k].from].is_leaf);
    EXPECT_EQ(Tree::edges[k].branch, k % 2 == 0);  // then edge first, then else edge
  }
}

template <class Tree>
int node_index(const char* id) {
  for (int n = 0; n < Tree::node_count; ++n)
    if (std::string(Tree::nodes[n].id) == id) return n;
  return -1;
}

TEST(GeneratedTables, Consistent) {
  tables_consistent<gen::Tree1A>();
  tables_consistent<gen::Tree1B>();
  tables_consistent<gen::Tree1C>();
  tables_consistent<gen::Tree2>();
}

TEST(GeneratedTables, Tree1A) {
  using gen::Tree1A;
  static_assert(Tree1A::computes == otg::TreeKind::t_min);
  EXPECT_STREQ(Tree1A::name, "1A");
  EXPECT_STREQ(Tree1A::source, "trees/type2/1A.json");
  const int leaf = node_index<Tree1A>("1A.005");
  ASSERT_GE(leaf, 0);
  EXPECT_STREQ(Tree1A::nodes[leaf].text, "PosNeg");
  EXPECT_STREQ(Tree1A::domain_text(leaf, 2), "vpeak2 <= vmax^2");
  EXPECT_STREQ(Tree1A::edges[0].actions, "phase(u: -amax, duration: (v - vmax) / amax)");
  static_assert(gen::Tree1B::computes == otg::TreeKind::t_begin && gen::Tree1C::computes == otg::TreeKind::t_end &&
                gen::Tree2::computes == otg::TreeKind::profile);
}

TEST(GeneratedTrees, FailingPhaseIsAnError) {
  // A context whose phase always fails: evaluation stops with an error when an edge has a phase.
  struct Failing : MockContext<double> {
    bool phase(const double&, const double&) { return false; }
  };
  Failing c;
  c.v = 3;
  c.vmax = 2;
  EXPECT_FALSE(gen::Tree1A::evaluate(c).ok());
}

}  // namespace
