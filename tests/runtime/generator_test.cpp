// Generator's replanning rule (generator.hpp): in Replanning::on_change a cycle whose input is the
// previous input with the output fed back continues the stored trajectory, and every other input
// calculates anew in that cycle; Replanning::every_cycle calculates in every cycle. The output
// reports which happened (new_calculation) and where the cycle's input state lies on
// trajectory() (time_since_calculation, an integer cycle count times the cycle time).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

namespace {

constexpr double kCycle = 0.001;

otg::Input<2> moving_input() {  // DOF 0 Type IV, DOF 1 Type II; several seconds of motion
  otg::Input<2> in;
  in.current_position = {0.0, 1.0};
  in.current_velocity = {0.2, -0.1};
  in.target_position = {3.0, -2.0};
  in.target_velocity = {0.5, 0.0};
  in.max_velocity = {1.0, 2.0};
  in.max_acceleration = {2.0, 1.0};
  in.max_jerk = {4.0, std::numeric_limits<double>::infinity()};
  return in;
}

// Runs `cycles` fed-back cycles from `in` (updated in place); returns how many calculated.
int feed_back(otg::Generator<2>& gen, otg::Input<2>& in, otg::Output<2>& out, int cycles) {
  int calculations = 0;
  for (int c = 0; c < cycles; ++c) {
    const otg::Result r = gen.update(in, out);
    EXPECT_TRUE(r == otg::Result::working || r == otg::Result::finished) << c;
    calculations += out.new_calculation;
    out.pass_to_input(in);
  }
  return calculations;
}

TEST(Generator, ContinuesWhileTheOutputIsFedBack) {
  otg::Generator<2> gen(kCycle);
  EXPECT_EQ(gen.replanning(), otg::Replanning::on_change);  // the default
  otg::Input<2> in = moving_input();
  otg::Output<2> out;
  EXPECT_EQ(feed_back(gen, in, out, 1000), 1);
  // cycle 999's input state lies 999 cycles after the calculation: the product, not a sum
  EXPECT_EQ(out.time_since_calculation, 999 * kCycle);
  EXPECT_EQ(out.duration, gen.trajectory().duration - 999 * kCycle);
  const auto e = gen.trajectory().at(0, 1000 * kCycle);
  EXPECT_EQ(out.new_position[0], e.p);
  EXPECT_EQ(out.new_velocity[0], e.v);
  EXPECT_EQ(out.new_acceleration[0], e.a);
}

// Each of these changes, made once after 100 fed-back cycles, calculates in that cycle, and the
// cycles after it continue the new trajectory.
TEST(Generator, AnyOtherInputCalculatesInThatCycle) {
  const auto changes = {
      +[](otg::Input<2>& in) { in.target_position[1] = -1.5; },
      +[](otg::Input<2>& in) { in.target_velocity[0] = 0.25; },
      +[](otg::Input<2>& in) { in.max_velocity[0] = 0.9; },
      +[](otg::Input<2>& in) { in.max_acceleration[1] = 1.5; },
      +[](otg::Input<2>& in) { in.max_jerk[0] = 5.0; },
      +[](otg::Input<2>& in) { in.max_jerk[1] = 10.0; },  // Type II to Type IV
      +[](otg::Input<2>& in) { in.enabled[1] = false; },
      // a measured state one ulp off the output
      +[](otg::Input<2>& in) { in.current_position[0] = std::nextafter(in.current_position[0], 10.0); },
      +[](otg::Input<2>& in) { in.current_velocity[1] = std::nextafter(in.current_velocity[1], 10.0); },
      +[](otg::Input<2>& in) { in.current_acceleration[0] = std::nextafter(in.current_acceleration[0], 10.0); },
  };
  int i = 0;
  for (const auto change : changes) {
    SCOPED_TRACE(i++);
    otg::Generator<2> gen(kCycle);
    otg::Input<2> in = moving_input();
    otg::Output<2> out;
    EXPECT_EQ(feed_back(gen, in, out, 100), 1);
    change(in);
    const otg::Input<2> changed = in;
    ASSERT_EQ(gen.update(in, out), otg::Result::working);
    EXPECT_TRUE(out.new_calculation);
    EXPECT_EQ(out.time_since_calculation, 0.0);
    EXPECT_EQ(gen.trajectory().duration, out.duration);
    // the same as a fresh calculation from that input
    otg::Trajectory<2> fresh;
    otg::Diagnostic diag;
    ASSERT_EQ(otg::calculate(changed, fresh, diag), otg::Result::finished);
    EXPECT_EQ(fresh.duration, gen.trajectory().duration);
    out.pass_to_input(in);
    EXPECT_EQ(feed_back(gen, in, out, 50), 0);
  }
}

TEST(Generator, SignedZeroIsTheSameState) {
  otg::Generator<2> gen(kCycle);
  otg::Input<2> in = moving_input();
  in.current_velocity = {0.0, 0.0};
  in.target_velocity = {0.0, 0.0};
  otg::Output<2> out;
  ASSERT_EQ(gen.update(in, out), otg::Result::working);
  out.pass_to_input(in);
  in.target_velocity[1] = -0.0;
  ASSERT_EQ(gen.update(in, out), otg::Result::working);
  EXPECT_FALSE(out.new_calculation);
}

TEST(Generator, EveryCycleCalculatesEachCycle) {
  otg::Generator<2> gen(kCycle, otg::Replanning::every_cycle);
  otg::Input<2> in = moving_input();
  otg::Output<2> out;
  EXPECT_EQ(feed_back(gen, in, out, 200), 200);
  EXPECT_EQ(out.time_since_calculation, 0.0);
  EXPECT_EQ(out.duration, gen.trajectory().duration);
  // switching modes: to every_cycle calculates at once; back to on_change continues the
  // trajectory calculated last
  otg::Generator<0> dyn(kCycle, 2);
  otg::Input<0> in0(2);
  otg::Output<0> out0(2);
  in0.target_position = {1.0, 2.0};
  in0.max_velocity = {1.0, 1.0};
  in0.max_acceleration = {1.0, 1.0};
  for (int c = 0; c < 3; ++c) {
    ASSERT_EQ(dyn.update(in0, out0), otg::Result::working);
    out0.pass_to_input(in0);
  }
  EXPECT_FALSE(out0.new_calculation);
  dyn.set_replanning(otg::Replanning::every_cycle);
  ASSERT_EQ(dyn.update(in0, out0), otg::Result::working);
  EXPECT_TRUE(out0.new_calculation);
  out0.pass_to_input(in0);
  const double t_left = out0.duration;
  dyn.set_replanning(otg::Replanning::on_change);
  ASSERT_EQ(dyn.update(in0, out0), otg::Result::working);
  EXPECT_FALSE(out0.new_calculation);
  EXPECT_EQ(out0.time_since_calculation, kCycle);
  EXPECT_EQ(out0.duration, t_left - kCycle);
  dyn.reset();
  out0.pass_to_input(in0);
  ASSERT_EQ(dyn.update(in0, out0), otg::Result::working);
  EXPECT_TRUE(out0.new_calculation);
}

// An error leaves the output as it was, and the next valid cycle calculates anew even when its
// input is the last good output fed back.
TEST(Generator, ErrorThenRecovery) {
  otg::Generator<2> gen(kCycle);
  otg::Input<2> in = moving_input();
  otg::Output<2> out;
  EXPECT_EQ(feed_back(gen, in, out, 10), 1);
  const otg::Input<2> good = in;
  const otg::Output<2> before = out;
  in.max_velocity[0] = -1;
  EXPECT_EQ(gen.update(in, out), otg::Result::error_invalid_input);
  EXPECT_EQ(out.new_position, before.new_position);
  EXPECT_EQ(out.new_calculation, before.new_calculation);
  in = good;
  ASSERT_EQ(gen.update(in, out), otg::Result::working);
  EXPECT_TRUE(out.new_calculation);
}

// on_change: past the end the state moves on with the target velocity and the result stays
// finished until the input changes; every_cycle: each cycle plans from the state reached.
TEST(Generator, PastTheEnd) {
  otg::Generator<2> gen(kCycle);
  otg::Input<2> in = moving_input();
  otg::Output<2> out;
  otg::Result r = otg::Result::working;
  int c = 0;
  for (; r == otg::Result::working && c < 100000; ++c) {
    r = gen.update(in, out);
    out.pass_to_input(in);
  }
  ASSERT_EQ(r, otg::Result::finished);
  const double t_sync = gen.trajectory().duration;
  // the trajectory ends exactly on the target state
  const auto end = gen.trajectory().at(0, t_sync);
  EXPECT_EQ(end.p, 3.0);
  EXPECT_EQ(end.v, 0.5);
  EXPECT_EQ(end.a, 0.0);
  for (int extra = 1; extra <= 10; ++extra) {
    ASSERT_EQ(gen.update(in, out), otg::Result::finished);
    EXPECT_FALSE(out.new_calculation);
    EXPECT_EQ(out.duration, 0.0);
    const double late = (c + extra) * kCycle - t_sync;
    EXPECT_NEAR(out.new_position[0], 3.0 + 0.5 * late, 1e-12);
    EXPECT_EQ(out.new_velocity[0], 0.5);
    EXPECT_EQ(out.new_position[1], -2.0);
    out.pass_to_input(in);
  }
  gen.set_replanning(otg::Replanning::every_cycle);
  EXPECT_EQ(gen.update(in, out), otg::Result::working);  // DOF 0 is past its target now
  EXPECT_TRUE(out.new_calculation);
  EXPECT_GT(out.duration, kCycle);
}

}  // namespace
