// Type IV in the DOF's own units (runtime/include/otg/units.hpp), issue 21:
//  - the answer does not depend on the units: a problem whose lengths and times are scaled by
//    powers of two gives the scaled result bit for bit (Step 1's times and profiles, Step 2's
//    segments with their durations), on the verifier's hard problems (type4_inputs.hpp);
//  - the reproducers of the issue where tolerances built on the limits' ratios (vmax amax / jmax
//    ~ 1e12 m) took a far target as reached: rest to rest under the jerk limit alone, in closed
//    form T = (32 d / jmax)^(1/3) (two triangles of jerk-limited acceleration each way);
//  - reproducer 6: a target a few ulps ahead of a cruise at a far coordinate;
//  - the online loop recalculated every cycle (Replanning::every_cycle) solves each fed-back
//    state in the units of the calculation it came from (units_for): a scaled run gives the
//    scaled states bit for bit.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <otg/otg.hpp>
#include <otg/verify/type4_inputs.hpp>
#include <otg/verify/type4_oracle_refs.hpp>

namespace {

namespace t4 = otg::verify::type4;

struct Scale {
  double len, time;
  double v() const { return len / time; }
  double a() const { return len / (time * time); }
  double j() const { return len / (time * time * time); }
};

otg::DofProblem<double> scaled(const otg::DofProblem<double>& q, const Scale& s) {
  return {q.p * s.len,  q.v * s.v(),    q.a * s.a(),    q.pt * s.len,
          q.vt * s.v(), q.vmax * s.v(), q.amax * s.a(), q.jmax * s.j()};
}

RC_GTEST_PROP(Type4Units, PowerOfTwoUnitsGiveTheScaledResultBitForBit, ()) {
  // the whole documented domain too (whole_domain, verify/TYPE4_INPUTS.md), lengths and times
  // scaled by 2^-20 .. 2^20 (1e-6 .. 1e6): the invariance holds wherever no value under- or
  // overflows
  const t4::Draw d = *rc::gen::oneOf(t4::problems(), t4::whole_domain());
  const Scale s{std::ldexp(1.0, *rc::gen::inRange(-20, 21)), std::ldexp(1.0, *rc::gen::inRange(-20, 21))};
  RC_LOG() << t4::to_json(d) << " scaled by " << s.len << " (length), " << s.time << " (time)\n";
  const otg::DofProblem<double> q{d.p, d.v, d.a, d.pt, d.vt, d.vmax, d.amax, d.jmax};
  const auto qs = scaled(q, s);
  // (no value under- or overflows: every nonzero input, scaled or not, at least 1e-100, so that
  // the products units_of forms in the caller's units, such as jmax path^2, stay normal; a
  // target 8.9e-308 from the start scaled by 2^-20 is subnormal, with fewer digits)
  for (const auto* x : {&q, &qs})
    for (const double v : {x->p, x->v, x->a, x->pt, x->vt, x->vmax, x->amax, x->jmax})
      RC_PRE(v == 0 || (std::fabs(v) >= 1e-100 && std::fabs(v) <= 1e100));
  const auto r = otg::type4::step1(q), rs = otg::type4::step1(qs);
  RC_ASSERT(r.status == rs.status);
  if (r.status != otg::Status::ok) return;
  RC_ASSERT(rs.t_min == r.t_min * s.time);
  RC_ASSERT(rs.profile_min == r.profile_min);
  RC_ASSERT(rs.has_interval == r.has_interval);
  RC_ASSERT(rs.t_begin == r.t_begin * s.time);
  RC_ASSERT(rs.t_end == r.t_end * s.time);
  const double t = r.t_min * (1 + *rc::gen::element(0.0, 0.5, 3.0));
  otg::DofTrajectory<double> tr, trs;
  otg::gen::type4::Profile p{}, ps{};
  const auto st = otg::type4::step2(q, t, tr, p), sts = otg::type4::step2(qs, t * s.time, trs, ps);
  RC_ASSERT(st == sts);
  if (st != otg::Status::ok) return;
  RC_ASSERT(p == ps);
  RC_ASSERT(tr.count == trs.count);
  for (int i = 0; i < tr.count; ++i) {
    const auto& g = tr.segments[static_cast<std::size_t>(i)];
    const auto& h = trs.segments[static_cast<std::size_t>(i)];
    RC_ASSERT(h.t0 == g.t0 * s.time);
    RC_ASSERT(h.duration == g.duration * s.time);
    RC_ASSERT(h.p == g.p * s.len);
    RC_ASSERT(h.v == g.v * s.v());
    RC_ASSERT(h.a == g.a * s.a());
    RC_ASSERT(h.j == g.j * s.j());
  }
}

// Rest to rest over d with limits no profile reaches: T = (32 d / jmax)^(1/3); the velocity peaks
// at jmax (T/4)^2 and the acceleration at jmax T / 4, both below their limits here.
void expect_jerk_only_rest_to_rest(double d, double vmax, double amax, double jmax) {
  otg::Input<1> in;
  in.target_position[0] = d;
  in.max_velocity[0] = vmax;
  in.max_acceleration[0] = amax;
  in.max_jerk[0] = jmax;
  otg::Trajectory<1> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  const double T = std::cbrt(32 * d / jmax);
  ASSERT_LT(jmax * T * T / 16, vmax);
  ASSERT_LT(jmax * T / 4, amax);
  EXPECT_NEAR(tr.duration, T, 1e-12 * T);
  EXPECT_FALSE(tr.timing[0].has_interval);
  // halfway it is halfway, at the peak velocity and zero acceleration (symmetry)
  const auto mid = tr.at(0, T / 2);
  EXPECT_NEAR(mid.p, d / 2, 1e-9 * d);
  EXPECT_NEAR(mid.v, jmax * T * T / 16, 1e-9 * jmax * T * T / 16);
  EXPECT_NEAR(mid.a, 0, 1e-9 * jmax * T / 4);
  const auto end = tr.at(0, tr.duration);
  EXPECT_EQ(end.p, d);
  EXPECT_EQ(end.v, 0);
}

// Rest to rest over distances near the bottom of the double range (whole-domain draws at p = 0):
// 2e-306 is a motion of 1.4e-101 s (its path^2, formed for the speed scale, underflowed to 0,
// and the DOF was taken for at rest: `imprecise`); 4.3e-316 (subnormal) lies below a path of
// 2^-1020, which is solved in the caller's units, and within the end check's floor (min / eps,
// 1e-292) of the start: reached at once (its unit 2^-1046 had overflowed the factor 2^1046:
// `no_solution`).
TEST(Type4Units, RestToRestAtTheBottomOfTheDoubleRange) {
  expect_jerk_only_rest_to_rest(2.0138143508906024e-306, 25.638699960002164, 1.103488978895702e-08,
                                0.02244998214836829);
  otg::Input<1> in;
  in.target_position[0] = -4.2966446064194527e-316;
  in.max_velocity[0] = 60324815.178021841;
  in.max_acceleration[0] = 9.1706474911493238e-06;
  in.max_jerk[0] = 36898439.545129627;
  otg::Trajectory<1> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  EXPECT_EQ(tr.duration, 0);
}

TEST(Type4Units, FarTargetUnderATinyJerkLimitIsNotReached) {
  // issue 21, reproducer 1: 100 km with jmax = 1e-6 took 0 s (eps_p ~ vmax amax / jmax = 1e18)
  expect_jerk_only_rest_to_rest(100000, 1e6, 1e6, 1e-6);
}

TEST(Type4Units, ShortTargetUnderATinyJerkLimitIsNotReached) {
  // issue 21, reproducer 2 (215.16 s)
  expect_jerk_only_rest_to_rest(0.31125581512172013, 67.309367779600933, 112785.01474611697, 1e-6);
}

// The whole-domain sampler (otg verify --domain whole) draws only valid problems of the documented
// domain, and reaches its corners: limits below 1e-6 and above 1e6, states far beyond their
// limits, targets at +-vmax, zero distances, coordinates far from 0.
TEST(Type4Units, WholeDomainSamplerCoversTheDomain) {
  int tiny = 0, huge = 0, v_out = 0, a_out = 0, at_vmax = 0, zero = 0, far = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const t4::Draw d = t4::whole_domain()(rc::Random(static_cast<std::uint64_t>(i) + 1), rc::kNominalSize).value();
    ASSERT_TRUE(t4::detail::in_domain(d)) << t4::to_json(d);
    otg::Input<1> in;
    in.current_position = {d.p}; in.current_velocity = {d.v}; in.current_acceleration = {d.a};
    in.target_position = {d.pt}; in.target_velocity = {d.vt}; in.max_velocity = {d.vmax};
    in.max_acceleration = {d.amax}; in.max_jerk = {d.jmax};
    ASSERT_EQ(otg::validate(in).code, otg::ErrorCode::none) << t4::to_json(d);
    for (double x : {d.vmax, d.amax, d.jmax}) {
      tiny += x < 1e-6;
      huge += x > 1e6;
    }
    v_out += std::fabs(d.v) > 10 * d.vmax;
    a_out += std::fabs(d.a) > 10 * d.amax;
    at_vmax += std::fabs(d.vt) == d.vmax;
    zero += d.pt == d.p;
    far += std::fabs(d.p) > 1e6;
  }
  for (int count : {tiny, huge, v_out, a_out, at_vmax, zero, far}) EXPECT_GT(count, n / 200);
}

// Issue 21, reproducer 6: cruising at v = vt = -vmax at p = 12973.8 with the target 9.5e-11
// ahead (52 ulps of p, below the position precision of the coordinate, 1000 eps 2 |p| = 5.8e-9):
// tree 1B's family has no solution after t_min (the exact window of durations after t_min closes
// 3.6e-14 s later), and Step 1 returned no_solution. Oracle (cpp_bin_float_50, type4_oracle.hpp):
// t_min = the cruise, 1.4087743758657494e-05 s, interval (1.4087743795061018e-05,
// 26.857364517274839) s. Tolerances: t_min and t_begin 1e-12 s (a cruise; the interval opens
// 3.6e-14 s after it); t_end the position precision over the arrival speed, 5.8e-9 / 6.7e-6 =
// 8.6e-4 s (backward stable: the exact t_end of a target within that precision).
TEST(Type4Units, TargetAFewUlpsAheadOfAFarCruise) {
  const otg::DofProblem<double> q{12973.834095045728, -6.7141659164730828e-06, 0, 12973.834095045633,
                                  -6.7141659164730828e-06, 6.7141659164730828e-06, 1e-06, 0.0027974424044416224};
  const auto r = otg::type4::step1(q);
  ASSERT_EQ(r.status, otg::Status::ok) << otg::status_name(r.status);
  EXPECT_NEAR(r.t_min, 1.4087743758657494e-05, 1e-12);
  ASSERT_TRUE(r.has_interval);
  EXPECT_NEAR(r.t_begin, 1.4087743795061018e-05, 1e-12);
  EXPECT_NEAR(r.t_end, 26.857364517274839, 8.6e-4);
  otg::DofTrajectory<double> tr;
  otg::gen::type4::Profile p{};
  EXPECT_EQ(otg::type4::step2(q, r.t_min, tr, p), otg::Status::ok);
  EXPECT_EQ(otg::type4::step2(q, 30.0, tr, p), otg::Status::ok);
}

// Does tree 2 reach the target at duration t within the problem's precision (step2's `exact`)?
bool reached_exactly(const otg::DofProblem<double>& q, double t) {
  otg::DofTrajectory<double> tr;
  otg::gen::type4::Profile p{};
  otg::NoProbe probe;
  bool exact = false;
  return otg::type4::step2(otg::type4::GeneratedTrees{}, q, t, tr, p, probe, &exact) == otg::Status::ok && exact;
}

// A motion of 8.2e-13 m (about 230 ulps of its coordinate, 20 m) keeps its surfaces apart: the
// position precision counts the coordinates with 64 eps, not with the path's 1000 eps, which made
// the band 8.9e-12 m, ten times the motion. Within that band the target lay on the direct velocity
// change (7.7e-12 m away), and the trees answered that change's time, 6.9e-5 s, and no interval,
// while the surface problem has an interval up to 1.5e-4 s and the problem itself its t_min at
// 1.94e-4 s (cpp_bin_float_50 oracle: 1.940270057576871e-4 s, no interval); tree 2 found no
// profile at 1e-4 s, a duration the trees had called feasible.
TEST(Type4Units, MotionOfAFewHundredUlpsAtAFarCoordinateKeepsItsSurfacesApart) {
  const otg::DofProblem<double> q{20.02626690340905, 1.3106280414503723e-07, 0.002575185368164848,
                                  20.02626690340987, 7.363078154298571e-08, 6.499261330819368e-07,
                                  0.015465928568557769, 133.3693393857838};
  const auto r = otg::type4::step1(q);
  ASSERT_EQ(r.status, otg::Status::ok) << otg::status_name(r.status);
  EXPECT_NEAR(r.t_min, 1.940270057576871e-4, 1e-12);
  EXPECT_FALSE(r.has_interval);
  for (const double t : {r.t_min, 2e-4, 1e-3, 1.0}) {
    EXPECT_TRUE(reached_exactly(q, t)) << t;
  }
}

// After a brake from a = 1.5 amax, cruising at vt = vmax, the window of durations after t_min
// closes 2e-7 s after it (within the time precision, 2.4e-5 s), and no profile reaches the target
// until 7.45 s (cpp_bin_float_50 oracle: t_min 4.8797227301834818 s, interval (4.8797227301834871,
// 7.453757700953445)). 1B skips the solution at t_min as t_min's own and finds the interval's end,
// 1C nothing after it; the interval opens at t_min, which tree 2 confirms in the middle. Before,
// the trees reported no interval, and tree 2 found no profile at 5 s or 7 s.
TEST(Type4Units, IntervalOpeningWithinTheTimePrecisionOfTMinAfterABrake) {
  const otg::DofProblem<double> q{-625.3800170637792, 7.562077542979072e-07, -3.857164931784296e-06,
                                  -625.3800250670193, 3.8414572104962205e-07, 3.8414572104962205e-07,
                                  2.5742812886384883e-06, 1.855239575549286e-06};
  const auto r = otg::type4::step1(q);
  ASSERT_EQ(r.status, otg::Status::ok) << otg::status_name(r.status);
  const double tp = otg::time_precision(q);
  EXPECT_LT(tp, 3e-5);
  EXPECT_NEAR(r.t_min, 4.8797227301834818, tp);
  ASSERT_TRUE(r.has_interval);
  EXPECT_EQ(r.t_begin, r.t_min);
  EXPECT_NEAR(r.t_end, 7.453757700953445, tp);
  for (const double t : {5.0, 7.0, 7.46, 8.0}) {
    EXPECT_EQ(reached_exactly(q, t), t > r.t_end) << t;
  }
}

// At a coordinate 3.5e9 times the motion (p = 7.08e6 m, the target 1.6e-3 m away) the hole of
// the interval opens so slowly after t_begin = 1.54 s that the family's end stays within eps_p
// (2e-7 m) of the target for 1.7e-4 s: tree 1C took that duration as t_end, and tree 2 found no
// profile at 2 s or 3.4 s, where the target lies 3.9e-4 m and 1.4e-3 m beyond the reachable
// positions. 1C's end is probed in the middle and its next solution taken (cpp_bin_float_50
// oracle: interval (1.5397013346709063, 16.689279804032925)).
TEST(Type4Units, SlowlyOpeningHoleAtAFarCoordinateEndsAtTheCrossingBack) {
  const otg::DofProblem<double> q{7083371.178019423, -0.0008773519524740701, 3.9320243427559736e-05,
                                  7083371.176393995, -0.0012340058652579218, 0.002638128829988844,
                                  0.00023164983756073838, 3.64297339871308};
  const auto r = otg::type4::step1(q);
  ASSERT_EQ(r.status, otg::Status::ok) << otg::status_name(r.status);
  const double tp = otg::time_precision(q);
  ASSERT_TRUE(r.has_interval);
  EXPECT_NEAR(r.t_begin, 1.5397013346709063, tp);
  EXPECT_NEAR(r.t_end, 16.689279804032925, otg::verify::type4::time_tol(16.689279804032925));
  for (const double t : {2.0, 3.4, 16.0, 16.7, 20.0}) {
    EXPECT_EQ(reached_exactly(q, t), t > r.t_end) << t;
  }
}

// Velocities far larger than their changes (a cruise at 2.2e6 m/s corrected by 1e-2 m/s, at
// 13730 m/s by 1e-5 m/s, ...): the two halves meeting at a junction are solved in the junction's
// offset from the start velocity (pair.hpp, pair_at_w), and a family's end within eps_p but
// beyond eps_d of the target is no crossing (crossings.hpp). Before, t_min came out up to 5.7e-9 of
// itself early (an ulp of the junction velocity was a large part of the halves' changes), and
// tree 2 had no profile within the motion's tolerance at it: calculate() failed with
// `imprecise`. Each t_min agrees with the cpp_bin_float_50 oracle to 1e-12 of itself (both are
// exact to rounding here, ~1e-15; the errors before were 1e-10 to 6e-9), and tree 2 reaches
// the target at it within the problem's precision. The whole-domain sync check's failures (seed
// 6, cases 733372, 87312, 124774, 232011, 727017, 593131).
TEST(Type4Units, FastMotionsWithSmallVelocityChangesKeepTheirPrecision) {
  struct Case {
    otg::DofProblem<double> q;
    double t_min;  // cpp_bin_float_50 oracle
  };
  const Case cases[] = {
      {{0, 2218907.152053823, -0.024115658335165522, 6820045.321934918, 2218907.152053823,
        3895471.219099709, 0.025059707641433608, 0.32409475300933255}, 3.0736055195332841},
      {{-5.0039389212844924e-08, 2.00425048267334, -3.848672179979318e-07, 0.032108214446496405,
        2.00425048267334, 2.00425049717194, 1.1773240073353682e-06, 0.00027386466396650316}, 0.016020085682395206},
      {{0, 13730.037137421681, -2.29700687413511e-08, 32049659.794346467, 13730.037137421681,
        15920.91413098677, 2.937108566735088e-08, 4.6694314060621455e-08}, 2334.2733478141527},
      {{1.8238621052286363e-06, 15419.027263692516, 2.010262076973709e-06, 327854.3518228223,
        15419.027263705466, 217506.3797953525, 4.829342422941692e-06, 0.00015603283522550327}, 21.262972408647233},
      {{0, -59117141.426217526, -0.05544804088658898, -2899068.9301209166, -59117141.426217526,
        73473038.39899768, 0.08200795836094979, 7.412829309254228}, 0.049039396360263263},
      {{0, 0, 0.01434451932778286, 2.814321091331931e-13, 0, 1464.7921369717972, 2.945994963273307e-05,
        25334.480311743027}, 0.0001384145859057706},
  };
  for (const Case& c : cases) {
    const auto r = otg::type4::step1(c.q);
    ASSERT_EQ(r.status, otg::Status::ok) << otg::status_name(r.status);
    EXPECT_NEAR(r.t_min, c.t_min, 1e-12 * c.t_min) << c.q.v;
    EXPECT_TRUE(reached_exactly(c.q, r.t_min)) << c.q.v;
  }
}

// The online loop, recalculated every cycle, on a 2-DOF problem and the same in units 2^10
// longer and 2^-3 as fast: the scaled run's outputs are the scaled outputs, bit for bit, in
// every cycle to the end (each fed-back state solved in the units it came from).
TEST(Type4Units, EveryCycleLoopIsScaleInvariant) {
  const Scale s{std::ldexp(1.0, 10), std::ldexp(1.0, 3)};
  otg::Input<2> in;
  in.current_position = {0.2, -1.5};
  in.current_velocity = {0.3, 0.8};
  in.current_acceleration = {-0.4, 0.2};
  in.target_position = {1.7, 0.9};
  in.target_velocity = {0.25, 0.0};
  in.max_velocity = {1.0, 1.2};
  in.max_acceleration = {1.5, 0.9};
  in.max_jerk = {4.0, 2.5};
  otg::Input<2> ins = in;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto q = scaled({in.current_position[k], in.current_velocity[k], in.current_acceleration[k],
                           in.target_position[k], in.target_velocity[k], in.max_velocity[k],
                           in.max_acceleration[k], in.max_jerk[k]}, s);
    ins.current_position[k] = q.p; ins.current_velocity[k] = q.v; ins.current_acceleration[k] = q.a;
    ins.target_position[k] = q.pt; ins.target_velocity[k] = q.vt; ins.max_velocity[k] = q.vmax;
    ins.max_acceleration[k] = q.amax; ins.max_jerk[k] = q.jmax;
  }
  otg::Generator<2> gen(0.001, otg::Replanning::every_cycle), gens(0.001 * s.time, otg::Replanning::every_cycle);
  otg::Output<2> out, outs;
  otg::Result r = otg::Result::working, rs = r;
  int c = 0;
  for (; r == otg::Result::working && c < 100000; ++c) {
    r = gen.update(in, out);
    rs = gens.update(ins, outs);
    ASSERT_EQ(r, rs) << c;
    ASSERT_EQ(outs.duration, out.duration * s.time) << c;
    for (std::size_t k = 0; k < 2; ++k) {
      ASSERT_EQ(outs.new_position[k], out.new_position[k] * s.len) << c;
      ASSERT_EQ(outs.new_velocity[k], out.new_velocity[k] * s.v()) << c;
      ASSERT_EQ(outs.new_acceleration[k], out.new_acceleration[k] * s.a()) << c;
    }
    out.pass_to_input(in);
    outs.pass_to_input(ins);
  }
  EXPECT_EQ(r, otg::Result::finished);
  EXPECT_GT(c, 1000);
}

}  // namespace
