// The end check of calculate() (runtime/include/otg/end_check.hpp): a trajectory's end held to
// the tolerance of its own motion, and what calculate() does where a profile misses it.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

namespace {

using otg::DofTrajectory;
using otg::Segment;

// One cruise of duration d at v from p.
DofTrajectory<double> cruise(double p, double v, double d) {
  DofTrajectory<double> tr;
  tr.push({0, p, v, 0, 0, d});
  tr.duration = d;
  tr.end = {p + v * d, v, 0};
  return tr;
}

TEST(EndCheck, HoldsTheEndToOneBillionthOfThePath) {
  // path 100 at coordinates 0 .. 100: the tolerance is 1e-7
  const auto tr = cruise(0, 10, 10);
  EXPECT_TRUE(otg::ends_within_motion(tr, {0.0, 10.0, 0.0}, 100.0, 10.0, true));
  EXPECT_TRUE(otg::ends_within_motion(tr, {0.0, 10.0, 0.0}, 100.0 + 0.9e-7, 10.0, true));
  EXPECT_FALSE(otg::ends_within_motion(tr, {0.0, 10.0, 0.0}, 100.0 + 1.1e-7, 10.0, true));
  // the velocity to 1e-9 of the largest speed passed (10)
  EXPECT_TRUE(otg::ends_within_motion(tr, {0.0, 10.0, 0.0}, 100.0, 10.0 + 0.9e-8, true));
  EXPECT_FALSE(otg::ends_within_motion(tr, {0.0, 10.0, 0.0}, 100.0, 10.0 + 1.1e-8, true));
}

TEST(EndCheck, TheCoordinatesCountWhereThePathIsShorter) {
  // a path of 1e-3 at p = 1e4: the tolerance is 1e-9 * 1e4 = 1e-5
  const auto tr = cruise(1e4, 1, 1e-3);
  EXPECT_TRUE(otg::ends_within_motion(tr, {1e4, 1.0, 0.0}, 1e4 + 1e-3 + 0.9e-5, 1.0, true));
  EXPECT_FALSE(otg::ends_within_motion(tr, {1e4, 1.0, 0.0}, 1e4 + 1e-3 + 1.1e-5, 1.0, true));
}

// The path is the integral of |v|: a segment from v = 1 to v = -1 at a = -1 over 2 s travels
// 1/2 forward and 1/2 back (its displacement is 0).
TEST(EndCheck, PathCountsBothSidesOfAVelocityZero) {
  Segment<double> s{0, 0, 1, -1, 0, 2};
  EXPECT_NEAR(otg::detail::scales_of(s).path, 1.0, 1e-15);
  // with jerk: v = 1 - tau^2 / 2 (a = 0, j = -1) over 2 s, zero at sqrt(2): |v| integrates to
  // 2 sqrt(2) / 3 before and (2 sqrt(2) - 2) / 3 after
  Segment<double> q{0, 0, 1, 0, -1, 2};
  EXPECT_NEAR(otg::detail::scales_of(q).path, (4 * std::sqrt(2.0) - 2) / 3, 1e-15);
  EXPECT_NEAR(otg::detail::scales_of(q).speed, 1.0, 1e-15);
  EXPECT_NEAR(otg::detail::scales_of(q).accel, 2.0, 1e-15);
}

// The whole trajectory's scales from its segments' starts, integrated only where v turns or
// changes sign inside a segment: a = +1 for 1 s from v = -0.5 (v crosses 0 at 0.5 s: path
// 0.125 + 0.125), a cruise at 0.5 for 2 s (path 1), a = -1 for 0.5 s to rest (path 0.125).
TEST(EndCheck, TrajectoryPathFromTheSegmentsStarts) {
  DofTrajectory<double> tr;
  tr.push({0, 0, -0.5, 1, 0, 1});
  tr.push({1, 0, 0.5, 0, 0, 2});
  tr.push({3, 1, 0.5, -1, 0, 0.5});
  tr.duration = 3.5;
  const auto e = tr.segments[2].at_local(0.5);
  const auto m = otg::scales_of(tr, e);
  EXPECT_NEAR(m.path, 0.25 + 1 + 0.125, 1e-15);
  EXPECT_NEAR(m.speed, 0.5, 1e-15);
  EXPECT_NEAR(m.accel, 1.0, 1e-15);
  // a jerk segment whose a passes 0 inside: v peaks there, above both ends
  DofTrajectory<double> j;
  j.push({0, 0, 0, 1, -1, 2});  // v = tau - tau^2 / 2: 0.5 at tau = 1, 0 at 2
  j.push({2, 2.0 / 3, 0, -1, 1, 1});
  const auto mj = otg::scales_of(j, j.segments[1].at_local(1));
  EXPECT_NEAR(mj.speed, 0.5, 1e-15);
  EXPECT_NEAR(mj.path, 2.0 / 3 + 1.0 / 3, 1e-15);  // the second: v = -tau + tau^2 / 2 down to -0.5
}

TEST(EndCheck, TheAccelerationEndsAtZero) {
  DofTrajectory<double> tr;
  tr.push({0, 0, 0, 1, -1, 1});  // a from 1 to 0
  tr.duration = 1;
  const auto e = tr.segments[0].at_local(1);
  EXPECT_TRUE(otg::ends_within_motion(tr, {0.0, 0.0, 1.0}, e.p, e.v, true));
  tr.segments[0].j = -1 + 2e-9;  // ends at a = 2e-9: 2e-9 of the largest |a|, 1
  const auto f = tr.segments[0].at_local(1);
  EXPECT_FALSE(otg::ends_within_motion(tr, {0.0, 0.0, 1.0}, f.p, f.v, true));
  EXPECT_TRUE(otg::ends_within_motion(tr, {0.0, 0.0, 1.0}, f.p, f.v, false));  // Type II: a is a control
}

TEST(EndCheck, MagnitudesNearTheSubnormalRangeHaveAnAbsoluteFloor) {
  const auto tr = cruise(0, 1e-310, 1);
  EXPECT_TRUE(otg::ends_within_motion(tr, {0.0, 1e-310, 0.0}, 1e-310 + 5e-323, 1e-310, true));
  EXPECT_FALSE(otg::ends_within_motion(tr, {0.0, 1e-310, 0.0}, 1e-280, 1e-310, true));
}

// Without segments the DOF ends where it starts: on its target only to the tolerance of its
// coordinates (8.9e-16 from p = 0 is not; from p = 1e7 it is).
TEST(EndCheck, NoSegmentsEndsAtTheStart) {
  const DofTrajectory<double> none;
  EXPECT_TRUE(otg::ends_within_motion(none, {0.0, 1.0, 0.0}, 0.0, 1.0, true));
  EXPECT_FALSE(otg::ends_within_motion(none, {0.0, 1.0, 0.0}, 8.9e-16, 1.0, true));
  EXPECT_TRUE(otg::ends_within_motion(none, {1e7, 1.0, 0.0}, 1e7 + 2e-9, 1.0, true));
  EXPECT_FALSE(otg::ends_within_motion(none, {0.0, 1.0, 0.0}, 0.0, 1.0 + 1e-6, true));
  EXPECT_FALSE(otg::ends_within_motion(none, {0.0, 1.0, 0.1}, 0.0, 1.0, true));  // a != 0
}

// README "Whole-domain record (issue 21)": DOF 0 on its target at v = vt = -vmax = -8.6e6, amax = 1.1e-7 (its
// units 2^70 m, position precision 1.3e9 m), with a DOF 1 of 3.17 s. DOF 0's Step 2 profile at
// 3.17 s (within its time precision, 156 s, of its t_begin 0), its t_begin profile retimed,
// cruises 2.7e7 m past the target; the end check makes DOF 0's interval (0, 3.1e14 s) strict,
// and t_sync moves to its end: beyond the maximum duration.
TEST(EndCheck, CalculateRefusesAProfileThatMissesItsTargetByTheMotion) {
  otg::Input<2> in;
  in.current_position = {0, 0};
  in.current_velocity = {-8.6e6, 0};
  in.target_position = {0, 1};
  in.target_velocity = {-8.6e6, 0};
  in.max_velocity = {8.6e6, 1};
  in.max_acceleration = {1.1e-7, 1};
  in.max_jerk = {6.8e4, 1};
  otg::Trajectory<2> tr;
  otg::Diagnostic diag;
  EXPECT_EQ(otg::calculate(in, tr, diag), otg::Result::error_invalid_input);
  EXPECT_EQ(diag.code, otg::ErrorCode::out_of_range);
  EXPECT_STREQ(diag.field, "duration");
  EXPECT_TRUE(tr.timing[0].strict);
  EXPECT_NEAR(tr.duration, 3.127e14, 0.001e14);  // 2 vmax / amax (the turn) and back
}

// On its target at v = vt = vmax = 69505 with a = 2.1e-5 (amax 3.2e-5): bringing a to 0 takes
// 7.2e-10 s and moves the DOF 5e-5 m past the target, which the trees take as reached (their
// position precision in the DOF's units, 2^48 m, is 62 m): t_min 7.2e-10 s, interval to 8.8e9 s.
// The profile at t_min misses by its whole motion; the interval closes at its begin, and the
// answer is 8.8e9 s, the t_min of the cpp_bin_float_50 oracle and trees: beyond the maximum.
TEST(EndCheck, AMinimumTimeWhoseProfileMissesByItsMotionIsNotTaken) {
  otg::Input<1> in;
  in.current_position = {-2.268443673478402e-08};
  in.current_velocity = {69504.99237026018};
  in.current_acceleration = {2.082768658608615e-05};
  in.target_position = {-2.268443673478402e-08};
  in.target_velocity = {69504.99237026018};
  in.max_velocity = {69504.99237026018};
  in.max_acceleration = {3.1692755485351925e-05};
  in.max_jerk = {29033.273147593933};
  otg::Trajectory<1> tr;
  otg::Diagnostic diag;
  EXPECT_EQ(otg::calculate(in, tr, diag), otg::Result::error_invalid_input);
  EXPECT_EQ(diag.code, otg::ErrorCode::out_of_range);
  EXPECT_NEAR(tr.duration, 8772350817.19, 1.0);
}

// Type II, v = vt = 1.55e7 with amax = 0.0195 and the target 5.66e6 ahead: the minimum time is
// a velocity bump of 3.6e-3 (6.5e-4 m more than the cruise). Its peak velocity and the Step 2
// discriminant, formed as differences of squares of 1.5e7, missed the target by 1.4 m
// (`imprecise`); formed without the cancellation, the end is the target to 1e-9 m.
TEST(EndCheck, TypeTwoBumpOnAFastCruiseReachesItsTarget) {
  otg::Input<1> in;
  in.current_position = {-0.59901817547513414};
  in.current_velocity = {15451695.990794869};
  in.target_position = {5656433.4009818248};
  in.target_velocity = {15451695.990794869};
  in.max_velocity = {39242801.173332229};
  in.max_acceleration = {0.01951928925968904};
  otg::Trajectory<1> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  const auto& last = tr.dof[0].segments[static_cast<std::size_t>(tr.dof[0].count - 1)];
  EXPECT_NEAR(last.at_local(last.duration).p, in.target_position[0], 5.66e6 * 1e-9);
  EXPECT_NEAR(tr.duration, 0.36607204818913097, 1e-15);
}

// Type II at v = vmax = 1.43e5 with vt 8 ulps below: a cruise, then the velocity change of 1.2e-10
// (2.3e-6 s). Its distance (vt^2 - v^2) / (2 amax), formed from the squares, missed by 0.01 m.
TEST(EndCheck, TypeTwoCruiseAtTheLimitToATargetVelocityAFewUlpsBelow) {
  otg::Input<1> in;
  in.current_velocity = {142918.35210404673};
  in.target_position = {269356.83477818291};
  in.target_velocity = {142918.35210404661};
  in.max_velocity = {142918.35210404673};
  in.max_acceleration = {5.098659385308114e-05};
  otg::Trajectory<1> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  const auto& last = tr.dof[0].segments[static_cast<std::size_t>(tr.dof[0].count - 1)];
  EXPECT_NEAR(last.at_local(last.duration).p, in.target_position[0], 2.7e5 * 1e-9);
}

}  // namespace
