// Type IV Step 2 held to the motion's own tolerance (end_check.hpp): no profile that misses its
// target by more than 1e-9 of max(|p|, |pt|, path) is returned, and the decisions between a
// triangle and a trapezoid half are taken to that tolerance (eps_d, trees/type4/family.json).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

namespace {

// The end of one DOF's last segment, integrated for its own duration.
otg::MotionState<double> end_of(const otg::DofTrajectory<double>& tr) {
  const auto& last = tr.segments[static_cast<std::size_t>(tr.count - 1)];
  return last.at_local(last.duration);
}

// 1e-9 of the coordinates and the distance (the path is at least the distance), the lower bound
// of the motion's position tolerance.
double position_tol(const otg::DofProblem<double>& q) {
  return 1e-9 * std::max({std::fabs(q.p), std::fabs(q.pt), std::fabs(q.pt - q.p)});
}

// Cruising at v = vt = 8.6e6 (vmax 8.6e6, amax 1.1e-7) with the target 5.3e-13 m ahead, in
// 1.5e-12 s: the cruise alone moves the DOF 1.3e-5 m, no profile of that duration reaches the
// target. The leaf's profile solves to the DOF's position precision (its units are 2^70 m) and
// its end lies 1.6e9 m off; Step 2 reports `imprecise` instead of that trajectory.
TEST(Step2Motion, AProfileThatMissesByTheMotionIsNotReturned) {
  const otg::DofProblem<double> q{-2.8770274131925385e-05, -8616760.0626578256, -1.026600670195627e-07,
                                  -2.8770273605340503e-05, -8616760.0626635645, 8616760.0626635645,
                                  1.1098901572672807e-07,  68150.963476034274};
  otg::DofTrajectory<double> tr;
  otg::gen::type4::Profile prof{};
  EXPECT_EQ(otg::type4::step2(q, 1.5063626658144384e-12, tr, prof), otg::Status::imprecise);
}

// Cruising at v = -1669.94 with vt 9.8e-10 m/s faster, the target 53.9 m ahead in 0.0323 s: both
// halves of the profile are trapezoids that hold amax for a moment, the target less than the
// position precision eps_p (3.1e-12 of the DOF's units, 2^26 m) beyond the triangles' cruise
// distance. Decided with eps_p, the triangles were taken and missed the target by 1.6e-5 m (2.4e-13
// units); decided to the motion's tolerance (eps_d), the trapezoids reach it.
TEST(Step2Motion, TriangleOrTrapezoidIsDecidedToTheMotionsTolerance) {
  const otg::DofProblem<double> q{2.2354244668529655e-05, -1669.9394164622126, 0.05992998635673451,
                                  -53.88219152346897,     -1669.9394164612306, 3437.9851779627706,
                                  0.06191216627210213,    1828504.3590140108};
  otg::DofTrajectory<double> tr;
  otg::gen::type4::Profile prof{};
  ASSERT_EQ(otg::type4::step2(q, 0.03226595961097722, tr, prof), otg::Status::ok);
  EXPECT_STREQ(otg::gen::type4::profile_name(prof), "NegTrapZeroPosTrap");
  const auto e = end_of(tr);
  EXPECT_NEAR(e.p, q.pt, position_tol(q));
  EXPECT_NEAR(e.v, q.vt, 1e-9 * std::fabs(q.v));
  EXPECT_NEAR(e.a, 0.0, 1e-9 * q.amax);
}

// The same DOF with a second one whose minimum time is that t_sync: otg::calculate returned
// `imprecise` at DOF 0; it now finishes, each DOF within its motion's tolerance.
TEST(Step2Motion, CalculateSynchronizesToATrapezoidDecidedToTheMotion) {
  otg::Input<2> in;
  in.current_position = {2.2354244668529655e-05, -0.17752683074310371};
  in.current_velocity = {-1669.9394164622126, 1.2124954526532552e-07};
  in.current_acceleration = {0.05992998635673451, 2.3405192287477936e-05};
  in.target_position = {-53.88219152346897, -0.17752683043324227};
  in.target_velocity = {-1669.9394164612306, -1.4063474493058607e-08};
  in.max_velocity = {3437.9851779627706, 1.3093507460392722e-07};
  in.max_acceleration = {0.06191216627210213, 2.3405180783395107e-05};
  in.max_jerk = {1828504.3590140108, 244.52316023089355};
  otg::Trajectory<2> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  EXPECT_NEAR(tr.duration, 0.03226595961097722, 1e-12);
  for (std::size_t k = 0; k < 2; ++k) {
    const otg::DofProblem<double> q{in.current_position[k], in.current_velocity[k], in.current_acceleration[k],
                                    in.target_position[k],  in.target_velocity[k],  in.max_velocity[k],
                                    in.max_acceleration[k], in.max_jerk[k]};
    EXPECT_TRUE(otg::ends_within_motion(tr.dof[k], {q.p, q.v, q.a}, q.pt, q.vt, true)) << "DOF " << k;
    EXPECT_NEAR(end_of(tr.dof[k]).p, q.pt, position_tol(q) + 1e-9 * std::fabs(q.v) * tr.duration) << "DOF " << k;
  }
}

}  // namespace
