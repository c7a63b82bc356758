// The Type IV tree context: phases integrate constant jerk exactly (eq. 5), negation mirrors the
// problem and is undone in the emitted segments, and invalid durations are refused.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <otg/type4/context.hpp>

namespace {

otg::DofProblem<double> problem() {
  return {1.0, -2.0, 0.5, 4.0, 0.25, 3.0, 2.0, 5.0};
}

TEST(Type4Context, PhaseIntegratesConstantJerk) {
  auto c = otg::type4::Context<double>::from(problem());
  ASSERT_TRUE(c.phase(5.0, 0.4));
  const double d = 0.4, j = 5.0;
  EXPECT_NEAR(c.p, 1.0 - 2.0 * d + 0.5 * d * d / 2 + j * d * d * d / 6, 1e-15);
  EXPECT_NEAR(c.v, -2.0 + 0.5 * d + j * d * d / 2, 1e-15);
  EXPECT_NEAR(c.a, 0.5 + j * d, 1e-15);
  EXPECT_DOUBLE_EQ(c.elapsed, 0.4);
  EXPECT_GT(c.eps_p, 0.0);
  EXPECT_LT(c.eps_p, 1e-9);
}

TEST(Type4Context, NegatedPhasesEmitPhysicalSegments) {
  auto c = otg::type4::Context<double>::from(problem(), 2.0);
  otg::DofTrajectory<double> tr;
  c.sink = &tr;
  c.negate();
  EXPECT_EQ(c.p, -1.0);
  EXPECT_EQ(c.a, -0.5);
  ASSERT_TRUE(c.phase(-5.0, 0.3));  // in the mirrored problem: jerk -5
  ASSERT_TRUE(c.phase(0.0, 0.0));   // zero-length phases emit nothing
  ASSERT_EQ(tr.count, 1);
  EXPECT_EQ(tr.segments[0].j, 5.0);   // physical jerk
  EXPECT_EQ(tr.segments[0].a, 0.5);
  EXPECT_EQ(tr.segments[0].v, -2.0);
  EXPECT_EQ(tr.segments[0].duration, 0.3);  // the phase's own duration
  const auto s = tr.segments[0].at(0.3);
  EXPECT_NEAR(-c.p, s.p, 1e-15);
  EXPECT_NEAR(-c.v, s.v, 1e-15);
  EXPECT_NEAR(-c.a, s.a, 1e-15);
  EXPECT_NEAR(c.t, 1.7, 1e-15);
}

TEST(Type4Context, InvalidDurationsAreRefused) {
  auto c = otg::type4::Context<double>::from(problem());
  EXPECT_FALSE(c.phase(1.0, -1e-3));
  EXPECT_FALSE(c.phase(1.0, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(c.phase(std::numeric_limits<double>::infinity(), 1.0));
  EXPECT_EQ(c.p, 1.0);
}

}  // namespace
