// Type II in the DOF's own units (runtime/include/otg/units.hpp), issue 21:
//  - the answer does not depend on the units: a problem whose lengths and times are scaled by
//    powers of two gives the scaled trajectory bit for bit (Step 1's times, Step 2's segments);
//    scaled by any lambda, tau in [1e-6, 1e6] the answer is held to the oracle (backward
//    stably: t_min and the interval are discontinuous in pt on the switching surfaces) by
//    type2_properties, whose problems() draws such scaled problems;
//  - the reproducers of the issue, where tolerances built on unused limit ratios made far
//    targets count as reached or lost a synchronization.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <otg/otg.hpp>
#include <otg/verify/type2_boundary_checks.hpp>
#include <otg/verify/type2_checks.hpp>

namespace {

namespace t2 = otg::verify::type2;

otg::DofProblem<double> scaled(const otg::DofProblem<double>& q, double lambda, double tau) {
  const double v = lambda / tau, a = lambda / (tau * tau);
  return {q.p * lambda, q.v * v, 0, q.pt * lambda, q.vt * v, q.vmax * v, q.amax * a, q.jmax};
}

RC_GTEST_PROP(Type2Units, PowerOfTwoUnitsGiveTheScaledTrajectoryBitForBit, ()) {
  // the whole accepted domain too: the invariance holds wherever no value under- or overflows
  const t2::Draw d = *rc::gen::oneOf(t2::problems(), t2::whole_domain());
  const int k = *rc::gen::inRange(-20, 21), m = *rc::gen::inRange(-20, 21);
  const double lambda = std::ldexp(1.0, k), tau = std::ldexp(1.0, m);
  const auto q = t2::problem(d), s = scaled(q, lambda, tau);
  const auto r = otg::type2::step1(q), rs = otg::type2::step1(s);
  RC_ASSERT(r.status == rs.status);
  if (r.status != otg::Status::ok) return;
  RC_ASSERT(rs.t_min == r.t_min * tau);
  RC_ASSERT(rs.has_interval == r.has_interval);
  RC_ASSERT(rs.t_begin == r.t_begin * tau);
  RC_ASSERT(rs.t_end == r.t_end * tau);
  const double t = r.t_min * (1 + *rc::gen::element(0.0, 0.5, 3.0));
  otg::DofTrajectory<double> tr, trs;
  otg::gen::type2::Profile p{}, ps{};
  const auto st = otg::type2::step2(q, t, tr, p), sts = otg::type2::step2(s, t * tau, trs, ps);
  RC_ASSERT(st == sts);
  if (st != otg::Status::ok) return;
  RC_ASSERT(p == ps);
  RC_ASSERT(tr.count == trs.count);
  const double v = lambda / tau, a = lambda / (tau * tau);
  for (int i = 0; i < tr.count; ++i) {
    const auto& g = tr.segments[static_cast<std::size_t>(i)];
    const auto& h = trs.segments[static_cast<std::size_t>(i)];
    RC_ASSERT(h.t0 == g.t0 * tau);
    RC_ASSERT(h.p == g.p * lambda);
    RC_ASSERT(h.v == g.v * v);
    RC_ASSERT(h.a == g.a * a);
  }
}

// One DOF of `otg solve`'s reproducer lines, through otg::calculate.
struct Outcome {
  otg::Result result;
  otg::Diagnostic diag;
  double duration;
};
Outcome solve(std::initializer_list<double> p, std::initializer_list<double> v,
        std::initializer_list<double> pt, std::initializer_list<double> vt,
        std::initializer_list<double> vmax, std::initializer_list<double> amax) {
  otg::Input<0> in(p.size());
  auto put = [](auto& dst, std::initializer_list<double> src) {
    std::size_t k = 0;
    for (double x : src) dst[k++] = x;
  };
  put(in.current_position, p);
  put(in.current_velocity, v);
  put(in.target_position, pt);
  put(in.target_velocity, vt);
  put(in.max_velocity, vmax);
  put(in.max_acceleration, amax);
  otg::Trajectory<0> tr(in.dofs());
  Outcome r;
  r.result = otg::calculate(in, tr, r.diag);
  r.duration = tr.duration;
  return r;
}

TEST(Type2Units, FarTargetUnderATinyAccelerationLimitIsNotReached) {
  // rest to rest over 1000 with amax = 1e-6 never reaches vmax = 1e6: 2 sqrt(d / amax)
  const Outcome r = solve({0}, {0}, {1000}, {0}, {1e6}, {1e-6});
  ASSERT_EQ(r.result, otg::Result::finished);
  EXPECT_NEAR(r.duration, 2 * std::sqrt(1000 / 1e-6), 1e-9 * r.duration);
}

TEST(Type2Units, FarAboveTheVelocityLimitBrakesThenCruises) {
  // brake from 1e4 to vmax = 1e-3 at amax = 1e6, cruise at vmax, stop
  const double v = 1e4, vm = 1e-3, A = 1e6, pt = 50.05;
  const Outcome r = solve({0}, {v}, {pt}, {0}, {vm}, {A});
  ASSERT_EQ(r.result, otg::Result::finished);
  const long double brake = (v - vm) / A, brake_dist = ((long double)v * v - (long double)vm * vm) / (2 * A);
  const long double stop = vm / A, stop_dist = (long double)vm * vm / (2 * A);
  const double expected = static_cast<double>(brake + (pt - brake_dist - stop_dist) / vm + stop);
  EXPECT_NEAR(r.duration, expected, 1e-9 * expected);
}

TEST(Type2Units, ADurationBeyondTheMaximumIsRefusedInBothDirections) {
  // brake from 1e3 at 100 (5000 travelled), then 2500 at vmax = 1e-6: 2.5e9 s > kMaxDuration
  for (const double pt : {7500.0, -7500.0}) {
    const Outcome r = solve({0}, {1000}, {pt}, {0}, {1e-6}, {100});
    EXPECT_EQ(r.result, otg::Result::error_invalid_input) << pt;
    EXPECT_EQ(r.diag.code, otg::ErrorCode::out_of_range) << pt;
    EXPECT_STREQ(r.diag.field, "duration");
  }
}

// Cruising at v = vt = -1.9e7 with amax = 9.8e-6, the target 8.3e6 behind (otg verify --family
// type2 --domain whole, seed 20261224, check precision): the motion has to turn back, 4 |v| /
// amax = 7.8e12 s in closed form (the peak is |v| within 1e-13), beyond the maximum duration.
// The path bound counts the stopping distance, 3.7e19, and the root of PosNeg 1e-13 below v
// (phases clamped to 0) had been a profile of duration 0.
TEST(Type2Units, ATargetBehindAFastCruiseIsNotReachedWithoutMoving) {
  const double inf = std::numeric_limits<double>::infinity();
  const otg::DofProblem<double> q{0, -1.9e7, 0, 8.3e6, -1.9e7, 2e7, 9.8e-6, inf};
  const auto r = otg::type2::step1(q);
  ASSERT_EQ(r.status, otg::Status::ok);
  const double turn = 4 * 1.9e7 / 9.8e-6;
  EXPECT_NEAR(r.t_min, turn, 1e-9 * turn);
  const Outcome o = solve({0}, {-1.9e7}, {8.3e6}, {-1.9e7}, {2e7}, {9.8e-6});
  EXPECT_EQ(o.result, otg::Result::error_invalid_input);
  EXPECT_EQ(o.diag.code, otg::ErrorCode::out_of_range);
  EXPECT_STREQ(o.diag.field, "duration");
  // the precision check of the verifier (double against cpp_bin_float_50 on the same trees)
  t2::PrecisionStats stats;
  const t2::Draw d{0, -1.9e7, 8.3e6, -1.9e7, 2e7, 9.8e-6};
  EXPECT_FALSE(t2::check_precision(d, stats).has_value());
}

TEST(Type2Units, AFarCoordinateDoesNotSwallowAnotherDofsInterval) {
  // DOF 1 sits at 1e5: its time precision follows its own motion (6e-5 m/s, 6e-9 m), not the
  // coordinate, so DOF 0's interval (0, 4) s is not taken as reached at DOF 1's t_min
  const Outcome r = solve({0, 100000}, {1, -0.00006}, {0, 100000}, {1, 0}, {1, 1}, {1, 0.3});
  ASSERT_EQ(r.result, otg::Result::finished) << otg::error_code_name(r.diag.code);
  EXPECT_NEAR(r.duration, 4.0, 1e-9);
}

}  // namespace
