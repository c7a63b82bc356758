// The memo of derived quantities (runtime/include/otg/tree_support.hpp, trees/FORMAT.md
// "Generated code"): a value is kept per state, a new state starts empty, and the shared cache
// finds a state's slot by the values of all its variables.
#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include <otg/tree_support.hpp>
#include <otg/type4/context.hpp>
#include <otg/type4/steps.hpp>

namespace {

TEST(DerivedMemo, KeepsAValueUntilCleared) {
  otg::DerivedMemo<double, 70> m{};
  EXPECT_FALSE(m.has(0));
  EXPECT_FALSE(m.has(69));
  EXPECT_EQ(m.set(69, 2.5), 2.5);
  EXPECT_TRUE(m.has(69));
  EXPECT_FALSE(m.has(5));  // the bits are per quantity, in two words here
  m.clear();
  EXPECT_FALSE(m.has(69));
}

TEST(SharedDerived, AStatesSlotIsFoundByItsKey) {
  otg::SharedDerived<double, 3, 2, 2> s;
  auto& a = s.at({1.0, 2.0});
  a.set(0, 7.0);
  EXPECT_TRUE(s.at({1.0, 2.0}).has(0));            // the same state: its values
  EXPECT_EQ(s.at({1.0, 2.0}).value[0], 7.0);
  EXPECT_FALSE(s.at({1.0, -2.0}).has(0));          // another state: a slot of its own, empty
  EXPECT_TRUE(s.at({1.0, 2.0}).has(0));            // both fit (S = 2)
  EXPECT_FALSE(s.at({3.0, 2.0}).has(0));           // a third evicts the oldest
  EXPECT_FALSE(s.at({1.0, 2.0}).has(0));
}

// The Type IV trees with the shared cache of one Step 1 call (step1.hpp) and without it, each
// evaluation computing its own: the same leaves and the same states at them, bitwise.
TEST(SharedDerived, TheStepOneTreesDecideTheSameWithAndWithoutIt) {
  using C = otg::type4::Context<double>;
  namespace g = otg::gen::type4;
  for (int i = 0; i < 400; ++i) {
    const double x = i * 0.618033988749895;
    otg::DofProblem<double> q{};
    q.p = std::sin(3 * x) * 5;
    q.v = std::sin(5 * x) * 2.5;  // beyond vmax = 2 at times: the prelude brakes
    q.a = std::cos(7 * x) * 1.6;  // beyond amax = 1 at times
    q.pt = std::cos(11 * x) * 5;
    q.vt = std::sin(13 * x) * 1.5;
    q.vmax = 2;
    q.amax = 1;
    q.jmax = 1 + (i % 3);
    g::FamilyDerived::Shared<double> shared;
    auto walk = [&](auto tree, g::FamilyDerived::Shared<double>* s) {
      C c = C::from(q);
      c.shared_derived = s;
      const auto leaf = tree.evaluate(c);
      return std::tuple{leaf.node, c.p, c.v, c.a, c.pt, c.vt};
    };
    for (int round = 0; round < 2; ++round) {  // the second round finds the states in the cache
      EXPECT_EQ(walk(g::Tree1A{}, &shared), walk(g::Tree1A{}, nullptr)) << i;
      EXPECT_EQ(walk(g::Tree1B{}, &shared), walk(g::Tree1B{}, nullptr)) << i;
      EXPECT_EQ(walk(g::Tree1C{}, &shared), walk(g::Tree1C{}, nullptr)) << i;
    }
  }
}

}  // namespace
