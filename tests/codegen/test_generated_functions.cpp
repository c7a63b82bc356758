// Headers generated at build time from tests/codegen/fixtures/fntest (a family with functions)
// compile warning-free against a context implementing the functions, with double and an
// expression-template Boost.Multiprecision type, and call them where the trees say.
#include <gtest/gtest.h>

#include <string>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <otg/generated/fntest/trees.hpp>

namespace {

namespace gen = otg::gen::fntest;
namespace mp = boost::multiprecision;
using Float50Et = mp::number<mp::cpp_bin_float<50>, mp::et_on>;  // force expression templates

// Context of the fntest family: its variables, phases of constant acceleration, and its functions
// as const member functions taking const T& and returning T (they count their calls).
template <class T>
struct FnContext {
  using Scalar = T;
  T p = 0, v = 0, pt = 0, vt = 0, vmax = 1, amax = 1, t = 0;
  mutable int reach_calls = 0, change_calls = 0;

  T change_dist(const T& vj, const T& vk) const {
    ++change_calls;
    T d = (vk * vk - vj * vj) / (2 * amax);
    return d < 0 ? T(-d) : d;
  }
  T reach_dist(const T& vc) const {
    ++reach_calls;
    T d = (vc * vc - v * v) / (2 * amax);
    return d < 0 ? T(-d) : d;
  }

  void negate() {
    p = -p;
    v = -v;
    pt = -pt;
    vt = -vt;
  }
  bool phase(const T& u, const T& d) {
    if (d < 0) return false;
    p += v * d + u * d * d / 2;
    v += u * d;
    t -= d;
    return true;
  }
};

template <class T>
FnContext<T> state(double p, double v, double pt, double vt, double t = 0) {
  FnContext<T> c;
  c.p = T(p); c.v = T(v); c.pt = T(pt); c.vt = T(vt); c.amax = T(2); c.vmax = T(4); c.t = T(t);
  return c;
}

template <class Tree, class T>
std::string leaf_id(FnContext<T>& c) {
  otg::LeafRef<gen::Profile> r = Tree::evaluate(c);
  if (!r.ok()) return "error";
  EXPECT_EQ(Tree::violated_domain(r.node, c, T(1e-12)), -1) << Tree::nodes[r.node].id;
  return Tree::nodes[r.node].id;
}

template <class T>
void step1_calls_the_functions() {
  // reach_dist(vt) = |4 - 0| / 4 = 1 <= pt - p = 3: then edge, phase of change_dist(0, 2) / vmax = 1/4
  FnContext<T> c = state<T>(0, 0, 3, 2);
  EXPECT_EQ(leaf_id<gen::Tree1A>(c), "1A.002");
  EXPECT_EQ(c.reach_calls, 1);
  EXPECT_EQ(c.change_calls, 2);  // the phase duration, the leaf's domain
  EXPECT_EQ(c.v, T(0.5));
  EXPECT_EQ(gen::Tree1A::derived_d_reach(c), T(15) / T(16));  // reach_dist(2) from v = 1/2
  EXPECT_EQ(gen::Tree1A::decision_margin(0, state<T>(0, 0, 3, 2)), T(2));

  FnContext<T> d = state<T>(0, 0, 0.5, 2);
  EXPECT_EQ(leaf_id<gen::Tree1A>(d), "1A.003");
  EXPECT_EQ(d.pt, T(-0.5));  // negated
}

template <class T>
void step2_calls_the_functions() {
  // reach_dist(vt) / vmax = 1 / 4
  FnContext<T> c = state<T>(0, 0, 3, 2, 1);
  EXPECT_EQ(leaf_id<gen::Tree2>(c), "2.002");
  FnContext<T> d = state<T>(0, 0, 3, 2, 0.25);
  EXPECT_EQ(leaf_id<gen::Tree2>(d), "2.003");
  EXPECT_EQ(d.reach_calls, 2);  // the predicate, the leaf's domain
}

TEST(GeneratedFunctions, Step1Double) { step1_calls_the_functions<double>(); }
TEST(GeneratedFunctions, Step1ExpressionTemplates) { step1_calls_the_functions<Float50Et>(); }
TEST(GeneratedFunctions, Step2Double) { step2_calls_the_functions<double>(); }
TEST(GeneratedFunctions, Step2ExpressionTemplates) { step2_calls_the_functions<Float50Et>(); }

TEST(GeneratedFunctions, TablesKeepTheCallsAsWritten) {
  EXPECT_STREQ(gen::Tree2::nodes[0].text, "t > reach_dist(vt) / vmax");
  EXPECT_STREQ(gen::Tree1A::edges[0].actions, "phase(u: amax, duration: change_dist(v, vt) / vmax)");
  EXPECT_STREQ(gen::Tree1A::domain_text(1, 0), "change_dist(v, v) <= 0");
}

}  // namespace
