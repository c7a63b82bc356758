// Paper Fig. 6 (Type II): amax = 20, P0 = 50, V0 = 80, Ptrgt = 300, Vtrgt = 70 (vmax large).
// The paper prints t_min = 2820 ms and the inoperative interval (4950 ms, 10050 ms). The exact
// values follow from the profiles' closed forms (derived by hand, independent of the code):
//   t_min   = (2 vp - v - vt) / a,  vp^2 = a dp + (v^2 + vt^2)/2 = 20*250 + 5650 = 10650
//   t_begin = (v + vt - 2 vl) / a,  vl^2 = (v^2 + vt^2)/2 - a dp = 650
//   t_end   = (v + vt + 2 vl) / a
// Tolerance 1e-12 s: closed forms evaluated in double (a few ulps of ~10 s).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

namespace {

TEST(PaperFig6, StepOneMatchesClosedForms) {
  otg::Input<1> in;
  in.current_position[0] = 50;
  in.current_velocity[0] = 80;
  in.target_position[0] = 300;
  in.target_velocity[0] = 70;
  in.max_velocity[0] = 1000;
  in.max_acceleration[0] = 20;
  otg::Trajectory<1> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  const double t_min = (2 * std::sqrt(10650.0) - 150) / 20;
  const double t_begin = (150 - 2 * std::sqrt(650.0)) / 20;
  const double t_end = (150 + 2 * std::sqrt(650.0)) / 20;
  EXPECT_NEAR(tr.timing[0].t_min, t_min, 1e-12);
  ASSERT_TRUE(tr.timing[0].has_interval);
  EXPECT_NEAR(tr.timing[0].t_begin, t_begin, 1e-12);
  EXPECT_NEAR(tr.timing[0].t_end, t_end, 1e-12);
  // the paper's rounded figures
  EXPECT_NEAR(tr.timing[0].t_min, 2.820, 0.0005);
  EXPECT_NEAR(tr.timing[0].t_begin, 4.950, 0.0005);
  EXPECT_NEAR(tr.timing[0].t_end, 10.050, 0.0005);
  EXPECT_DOUBLE_EQ(tr.duration, tr.timing[0].t_min);
  EXPECT_STREQ(tr.profile_min[0], "PosNeg");
  EXPECT_STREQ(tr.profile[0], "PosZeroNeg");  // Step 2 at t_min: the hold phase has length 0
}

// Fig. 6 in a 2-DOF problem whose other DOF needs 6 s: t_sync must skip the interval and take
// t_end (Sec. V-A.3, Fig. 7), and the Fig. 6 DOF must then turn back (NegZeroPos profile).
TEST(PaperFig6, SynchronizationSkipsTheInterval) {
  otg::Input<2> in;
  in.current_position = {50, 0};
  in.current_velocity = {80, 0};
  in.target_position = {300, 9};
  in.target_velocity = {70, 0};
  in.max_velocity = {1000, 100};
  in.max_acceleration = {20, 1};  // DOF 1: PosNeg, t = 2 sqrt(9) = 6 s
  otg::Trajectory<2> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished);
  EXPECT_NEAR(tr.timing[1].t_min, 6.0, 1e-12);
  EXPECT_NEAR(tr.duration, (150 + 2 * std::sqrt(650.0)) / 20, 1e-12);
  EXPECT_STREQ(tr.profile[0], "NegZeroPos");
  for (int k = 0; k < 2; ++k) {
    const auto end = tr.dof[static_cast<std::size_t>(k)].segments[static_cast<std::size_t>(
        tr.dof[static_cast<std::size_t>(k)].count - 1)].at(tr.duration);
    EXPECT_NEAR(end.p, in.target_position[static_cast<std::size_t>(k)], 1e-9);
    EXPECT_NEAR(end.v, in.target_velocity[static_cast<std::size_t>(k)], 1e-9);
  }
}

}  // namespace
