// Type IV Step 2 held to the motion's own tolerance (end_check.hpp): no profile that misses its
// target by more than 1e-9 of max(|p|, |pt|, path) is returned, and the decisions between a
// triangle and a trapezoid half are taken to that tolerance (eps_d, trees/type4/family.json).
#include <algorithm>
#include <cmath>
#include <limits>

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

// Every segment starts where the one before ends (integrated for its duration), to 1e-9 of the
// largest |v| and |a| the motion passes (verify/include/otg/verify/forward_check.hpp).
void expect_segments_join(const otg::DofTrajectory<double>& tr) {
  double vmax = 0, amax = 0;
  for (int k = 0; k < tr.count; ++k) {
    const auto& s = tr.segments[static_cast<std::size_t>(k)];
    vmax = std::max({vmax, std::fabs(s.v), std::fabs(s.at_local(s.duration).v)});
    amax = std::max({amax, std::fabs(s.a), std::fabs(s.at_local(s.duration).a)});
  }
  for (int k = 0; k + 1 < tr.count; ++k) {
    const auto& s = tr.segments[static_cast<std::size_t>(k)];
    const auto& next = tr.segments[static_cast<std::size_t>(k + 1)];
    const auto e = s.at_local(s.duration);
    EXPECT_NEAR(next.v, e.v, 1e-9 * vmax) << "segment " << k + 1;
    EXPECT_NEAR(next.a, e.a, 1e-9 * amax) << "segment " << k + 1;
  }
}

// At t_min of a motion of 1.9e-8 s and 3e-16 m/s (v = -2.7e-15, a = 4.6e-8, vmax 1.57): the
// cruise family's junction lies 3.8e-21 above o, the velocity where the acceleration's ramp to 0
// ends, within the halves' precision vtol: the first half is dropped (only the ramp is left) and
// the cruise ran at the junction, a jump of 2.5e-6 of the motion's velocity after the ramp. The
// cruise (or the second half) now starts where the ramp ends. (Directed cases of the mutation
// test, seed 1, `1A.012:shift-`.)
TEST(Step2Motion, TheCruiseStartsWhereADroppedHalfEnds) {
  struct Case {
    otg::DofProblem<double> q;
    double t;
  };
  const Case cases[] = {
      {{-15.79804378050152, -2.6986170381893364e-15, 4.531777993334612e-08, -15.798043780501617,
        -2.382188077307366e-15, 1.5746229853834786, 3.8670570450536985, 4.587247354916174},
       1.8863667676800576e-08},
      {{-15.79804378050152, -2.699545210061707e-15, 4.642691362662956e-08, -15.798043780501617,
        -2.382030046099538e-15, 1.5746229853834786, 5.329442405013032, 4.587247354916174},
       1.8606080313059513e-08},
  };
  for (const Case& c : cases) {
    otg::DofTrajectory<double> tr;
    otg::gen::type4::Profile prof{};
    ASSERT_EQ(otg::type4::step2(c.q, c.t, tr, prof), otg::Status::ok);
    expect_segments_join(tr);
    const auto e = end_of(tr);
    EXPECT_NEAR(e.p, c.q.pt, position_tol(c.q));
  }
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

// A profile solved at t_begin and retimed to a t_sync 1.2e-7 s (1.2e-9 s) later, within the
// DOF's time precision (whole-domain step2_outside cases of seed 7): it has no cruise, so the
// shift goes to a cruise inserted where its acceleration is 0, at its end. That end, evaluated at
// the absolute time t_begin, carried jmax times the rounding of t_begin - t0 in acceleration,
// which was not taken for 0: the shift stretched the last hold at amax instead, and the end left
// vt = vmax by amax times the shift (1.75e-11 m/s, segment velocities above vmax; 1.9e-8 m/s off
// vt). Integrated for their own durations the segments end at vt to a few ulps and stay at or
// below vmax to a few ulps.
TEST(Step2Motion, ARetimedProfileWithoutACruiseKeepsItsEndVelocity) {
  struct Case {
    otg::DofProblem<double> q;
    double t_sync, t_begin, t_precision;
  };
  const Case cases[] = {
      {{-50.070738855862764, 9.145580030022414, 0.00014385335661724614, 213379.69542656848, 12.027517570006909,
        12.027517570006909, 0.00014294994743600225, 0.08480080988896915},
       20160.466738008712, 20160.466737885999, 1.43e-7},
      {{0, -8715.946706906901, -3.5834898981164263, -3128112.6605812013, -13088.834803071462, 13626.991969948675,
        15.24136978392124, 1182.1484033803438},
       286.9193447781924, 286.91934477696134, 1.42e-9},
  };
  for (const Case& c : cases) {
    otg::DofTrajectory<double> tr;
    otg::gen::type4::Profile prof{};
    const otg::NoProbe none;
    ASSERT_EQ(otg::type4::step2_synced(otg::type4::GeneratedTrees{}, c.q, c.t_sync, c.t_begin, c.t_begin,
                                       c.t_precision, c.t_precision, tr, prof, none),
              otg::Status::ok);
    const double ulps = 8 * std::numeric_limits<double>::epsilon() * c.q.vmax;
    EXPECT_NEAR(end_of(tr).v, c.q.vt, ulps);
    for (int k = 0; k < tr.count; ++k) {
      const auto& g = tr.segments[static_cast<std::size_t>(k)];
      EXPECT_LE(std::fabs(g.at_local(g.duration).v), c.q.vmax + ulps) << "segment " << k;
    }
    EXPECT_NEAR(end_of(tr).p, c.q.pt, position_tol(c.q));
  }
}

}  // namespace
