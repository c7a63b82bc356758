// The online generator on Type II problems (paper Sec. III requirements 1-3, Fig. 3): with
// constant target and limits and the output fed back, the synchronization time stays constant
// (the remaining duration drops by one cycle per cycle), the states lie on the first cycle's
// trajectory, the limits hold, and the target is reached; in both replanning modes.
// Tolerances: time 1e-9 s; position 1e-9, velocity 1e-9 (double rounding over <= 10^5 cycles of
// re-planning, each exact to ~1e-13 on these magnitudes).
#include <cmath>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

namespace {

struct Case {
  double p0, v0, pt, vt, vmax, amax;
};

class Type2Online : public ::testing::TestWithParam<Case> {};

void follow_first_trajectory(const Case& c, otg::Replanning mode) {
  const double cycle = 0.001;
  otg::Generator<1> gen(cycle, mode);
  otg::Input<1> in;
  in.current_position[0] = c.p0;
  in.current_velocity[0] = c.v0;
  in.target_position[0] = c.pt;
  in.target_velocity[0] = c.vt;
  in.max_velocity[0] = c.vmax;
  in.max_acceleration[0] = c.amax;
  otg::Output<1> out;
  ASSERT_EQ(gen.update(in, out), otg::Result::working);
  const otg::Trajectory<1> first = gen.trajectory();
  const double t_sync = first.duration;
  out.pass_to_input(in);
  int cycles = 1;
  otg::Result r = otg::Result::working;
  while (r == otg::Result::working && cycles < 200000) {
    r = gen.update(in, out);
    ASSERT_TRUE(r == otg::Result::working || r == otg::Result::finished);
    ++cycles;
    const double t_now = (cycles - 1) * cycle;
    EXPECT_NEAR(out.duration + t_now, t_sync, 1e-9) << "cycle " << cycles;
    EXPECT_EQ(out.new_calculation, mode == otg::Replanning::every_cycle) << "cycle " << cycles;
    const auto expected = first.at(0, t_now + cycle);
    EXPECT_NEAR(out.new_position[0], expected.p, 1e-9) << "cycle " << cycles;
    EXPECT_NEAR(out.new_velocity[0], expected.v, 1e-9) << "cycle " << cycles;
    if (std::fabs(c.v0) <= c.vmax) {
      EXPECT_LE(std::fabs(out.new_velocity[0]), c.vmax * (1 + 1e-12));
    }
    EXPECT_LE(std::fabs(out.new_acceleration[0]), c.amax);
    out.pass_to_input(in);
  }
  ASSERT_EQ(r, otg::Result::finished);
  EXPECT_EQ(cycles, static_cast<int>(std::ceil(t_sync / cycle - 1e-9)));
  EXPECT_NEAR(out.new_position[0], c.pt + c.vt * (cycles * cycle - t_sync), 1e-9);
  EXPECT_NEAR(out.new_velocity[0], c.vt, 1e-9);
}

// Both replanning modes: continued (the default) and recalculated in every cycle.
TEST_P(Type2Online, FedBackOutputFollowsTheFirstTrajectory) {
  {
    SCOPED_TRACE("on_change");
    follow_first_trajectory(GetParam(), otg::Replanning::on_change);
  }
  SCOPED_TRACE("every_cycle");
  follow_first_trajectory(GetParam(), otg::Replanning::every_cycle);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, Type2Online,
    ::testing::Values(Case{50, 80, 300, 70, 1000, 20},   // paper Fig. 6
                      Case{0, 0, 1, 0, 10, 1},           // PosNeg
                      Case{0, 0, 100, 0, 2, 1},          // PosZeroNeg
                      Case{0, 5, -3, -1, 6, 2},          // mirrored
                      Case{0, 9, 10, 1, 3, 2}));         // v beyond vmax: limit phase first

TEST(Type2Online, TargetChangeTakesEffectInTheNextCycle) {
  otg::Generator<1> gen(0.001);
  otg::Input<1> in;
  in.target_position[0] = 10;
  in.max_velocity[0] = 5;
  in.max_acceleration[0] = 2;
  otg::Output<1> out;
  for (int i = 0; i < 500; ++i) {
    ASSERT_EQ(gen.update(in, out), otg::Result::working);
    ASSERT_EQ(out.new_calculation, i == 0) << i;  // continued while nothing changes
    out.pass_to_input(in);
  }
  const double v_before = in.current_velocity[0];
  EXPECT_GT(v_before, 0.9);
  in.target_position[0] = -10;  // the sensor event
  ASSERT_EQ(gen.update(in, out), otg::Result::working);
  EXPECT_TRUE(out.new_calculation);
  EXPECT_EQ(out.time_since_calculation, 0.0);
  EXPECT_LT(out.new_velocity[0], v_before);  // already braking in this cycle
  EXPECT_NEAR(out.new_acceleration[0], -2, 1e-12);
}

}  // namespace
