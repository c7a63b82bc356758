// The forward-integration checker of the segments as data (verify/include/otg/verify/
// forward_check.hpp): it rejects hand-built trajectories that break the contract of
// runtime/include/otg/dof_trajectory.hpp (a wrong duration, a jerk or acceleration above its
// limit, a velocity overshoot inside a segment, a start time off the durations, a final miss),
// and passes the trajectories of otg::calculate: a long motion whose phases are shorter than the
// rounding of its absolute times, and random problems of the verifier's Type II and Type IV
// input distributions (verify/include/otg/verify/type2_inputs.hpp, type4_inputs.hpp), one DOF
// alone and three synchronized.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <otg/otg.hpp>
#include <otg/verify/forward_check.hpp>
#include <otg/verify/type2_checks.hpp>
#include <otg/verify/type2_inputs.hpp>
#include <otg/verify/type4_inputs.hpp>

namespace {

using otg::DofTrajectory;
using otg::MotionState;
using otg::verify::forward_check;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A trajectory from `start` through phases (u, d): jerk u (Type IV) or acceleration u with j = 0
// (type2) for duration d, integrated in long double; `duration` their sum.
DofTrajectory<double> build(MotionState<double> start, std::initializer_list<std::pair<double, double>> phases,
                            bool type2 = false) {
  DofTrajectory<double> tr;
  long double p = start.p, v = start.v, a = start.a, t = 0;
  for (const auto& [u, d] : phases) {
    const long double j = type2 ? 0 : u;
    if (type2) a = u;
    otg::Segment<double> s;
    s.t0 = static_cast<double>(t);
    s.p = static_cast<double>(p); s.v = static_cast<double>(v); s.a = static_cast<double>(a);
    s.j = static_cast<double>(j); s.duration = d;
    tr.push(s);
    const long double dd = d;
    p += dd * (v + dd * (a / 2 + dd * j / 6));
    v += dd * (a + dd * j / 2);
    a += dd * j;
    t += dd;
  }
  tr.duration = static_cast<double>(t);
  tr.end = {static_cast<double>(p), static_cast<double>(v), type2 ? 0.0 : static_cast<double>(a)};
  return tr;
}

// From rest: jerk +1 for 1 s, -1 for 2 s (v peaks at 1 inside, 0.5 at both ends), +1 for 1 s;
// it ends at rest at p = 2.
const MotionState<double> kRest{0, 0, 0};
DofTrajectory<double> good_type4() { return build(kRest, {{1, 1}, {-1, 2}, {1, 1}}); }

std::string check4(const DofTrajectory<double>& tr, double vmax, double jmax = 1, double pt = 2) {
  return forward_check(kRest, vmax, 1, jmax, pt, 0, tr);
}

TEST(ForwardCheck, AcceptsTheHandBuiltTrajectory) {
  const auto tr = good_type4();
  EXPECT_NEAR(tr.end.p, 2, 1e-15);
  EXPECT_EQ(check4(tr, 1.0), "");
}

TEST(ForwardCheck, RejectsAWrongDuration) {
  auto tr = good_type4();
  tr.segments[0].duration = 0.999;  // t0 and the next segment's start as before
  const std::string m = check4(tr, 1.0);
  EXPECT_NE(m.find("segment 1: starts at"), std::string::npos) << m;
}

TEST(ForwardCheck, RejectsAJerkAboveJmax) {
  const std::string m = check4(good_type4(), 1.0, 0.999);
  EXPECT_NE(m.find("segment 0: |j|"), std::string::npos) << m;
}

TEST(ForwardCheck, RejectsAVelocityOvershootInsideASegment) {
  // vmax 0.9: every segment starts and ends within it, segment 1 passes v = 1 where a = 0
  const std::string m = check4(good_type4(), 0.9);
  EXPECT_NE(m.find("segment 1: |v|"), std::string::npos) << m;
  // the limit of 1e-9 relative: 1 + 2e-9 above vmax fails, 1 - 1e-12 below passes
  EXPECT_NE(check4(good_type4(), 1 - 2e-9), "");
  EXPECT_EQ(check4(good_type4(), 1 + 1e-12), "");
}

TEST(ForwardCheck, RejectsAFinalMiss) {
  const std::string m = check4(good_type4(), 1.0, 1, 2 + 1e-6);
  EXPECT_NE(m.find("end: target p"), std::string::npos) << m;
  // within 1e-9 of the path length (2) it passes
  EXPECT_EQ(check4(good_type4(), 1.0, 1, 2 + 1e-9), "");
}

// The end may miss by the family's contract when that is larger (EndContract), the joints not.
TEST(ForwardCheck, EndToTheFamilysContract) {
  EXPECT_NE(check4(good_type4(), 1.0, 1, 2 + 1e-6), "");
  EXPECT_EQ(forward_check(kRest, 1.0, 1, 1, 2 + 1e-6, 0, good_type4(), {2e-6, 0}), "");
  EXPECT_NE(forward_check(kRest, 1.0, 1, 1, 2 + 1e-6, 0, good_type4(), {0.5e-6, 0}), "");
  DofTrajectory<double> bad = good_type4();
  bad.segments[1].p += 1e-6;  // a joint off by more than the motion tolerance
  EXPECT_NE(forward_check(kRest, 1.0, 1, 1, 2, 0, bad, {1, 1}).find("segment 1: starts at p"), std::string::npos);
}

// A Type II draw of the verifier (type2_properties): cruising at -vmax with the target a few ulps
// of distance ahead, at a duration 3.4e-17 s past t_min, within the position precision of a
// feasible one: Step 2's PosZeroNeg misses by 6.9e-16, inside Type II's precision contract (its
// eps_p counts the stopping distances of v and vt, 3.9e-3 here) but beyond 1e-9 |p|. The
// verifier's trajectory check holds the forward-integrated end to that contract.
TEST(ForwardCheck, TypeTwoEndWithinTheContractOfAMotionThatDoesNotStop) {
  const otg::verify::type2::Draw d{-6.8813953930808408e-07, -20.356776305612559, -6.8814344566574627e-07,
                                   -20.356776305612559, 20.356776305612559, 106083.05162916775};
  const double t = 1.9192851308581911e-13;
  DofTrajectory<double> tr;
  otg::gen::type2::Profile prof{};
  ASSERT_EQ(otg::type2::step2(otg::verify::type2::problem(d), t, tr, prof), otg::Status::ok);
  EXPECT_NE(forward_check(otg::verify::type2::problem(d), tr), "");  // beyond 1e-9 |p| alone
  const auto f = otg::verify::type2::check_trajectory(d, tr, t);
  EXPECT_FALSE(f) << *f;
}

// A Type IV draw of the verifier: PosTrapZeroNegTri whose second half reaches -amax for a hold of
// zero, solved as a few ulps below zero and shortened by the retiming's rounding: the hold ends
// at duration 0, not -1.06e-18 (steps.hpp, retime).
TEST(ForwardCheck, TypeFourHoldShortenedByTheRoundingKeepsDurationZero) {
  const otg::DofProblem<double> q{3.3249999999999993, 0.4524390746991326, 0.3926076101429815, 3.348796253515708,
                                  0.6175318173881802, 1.0757119668544148, 7.0828166575198255, 1519.0917320089563};
  DofTrajectory<double> tr;
  otg::gen::type4::Profile prof{};
  ASSERT_EQ(otg::type4::step2(q, 0.041707760562015639, tr, prof), otg::Status::ok);
  for (int k = 0; k < tr.count; ++k) EXPECT_GE(tr.segments[static_cast<std::size_t>(k)].duration, 0.0) << k;
  const std::string m = forward_check(q, tr);
  EXPECT_EQ(m.find("duration"), std::string::npos) << m;
}

TEST(ForwardCheck, RejectsStartTimesAndTotalsOffTheDurations) {
  auto tr = good_type4();
  tr.segments[2].t0 += 1e-9;
  std::string m = check4(tr, 1.0);
  EXPECT_NE(m.find("segment 2: starts at t0"), std::string::npos) << m;
  tr = good_type4();
  tr.duration += 1e-9;
  m = check4(tr, 1.0);
  EXPECT_NE(m.find("durations add up"), std::string::npos) << m;
}

TEST(ForwardCheck, RejectsAStartOffTheInitialState) {
  const std::string m = forward_check({0, 1e-6, 0}, 1, 1, 1, 2, 0, good_type4());
  EXPECT_NE(m.find("segment 0: starts at v"), std::string::npos) << m;
}

TEST(ForwardCheck, TypeTwoControlsAndBrake) {
  // from v = 2 > vmax = 1: brake at -1 for 1 s (starts outside: not limit-checked), cruise at
  // v = 1 for 1 s, stop at -1 for 1 s; ends at rest at p = 1.5 + 1 + 0.5 = 3
  const MotionState<double> s0{0, 2, 0};
  const auto tr = build(s0, {{-1, 1}, {0, 1}, {-1, 1}}, true);
  EXPECT_EQ(forward_check(s0, 1, 1, kInf, 3, 0, tr), "");
  // an acceleration (a control) above amax on any segment, the brake too
  std::string m = forward_check(s0, 1, 0.5, kInf, 3, 0, tr);
  EXPECT_NE(m.find("segment 0: |a|"), std::string::npos) << m;
  // the cruise at 1 above vmax = 0.999 once inside: the brake ends at 1, which is outside, so the
  // limits are not checked from it; from v = 0.5 a cruise at 1 is
  const MotionState<double> s1{0, 0.5, 0};
  const auto up = build(s1, {{1, 0.5}, {0, 1}, {-1, 1}}, true);
  m = forward_check(s1, 0.999, 1, kInf, up.end.p, 0, up);
  EXPECT_NE(m.find("segment 0: |v|"), std::string::npos) << m;
  EXPECT_EQ(forward_check(s1, 1, 1, kInf, up.end.p, 0, up), "");
}

// The long motion (4.2e4 s) whose acceleration ramps (amax / jmax = 1.3e-12 s) are shorter than
// ulp(t): its segments start at equal times, and a segment integrated for the difference of
// start times instead of its duration leaves the acceleration far off.
TEST(ForwardCheck, LongMotionWithPhasesBelowTheTimeRounding) {
  otg::Input<1> in;
  in.current_position = {1.1129056438899341};
  in.current_velocity = {2.563592546218572};
  in.target_position = {-107722.53520288078};
  in.target_velocity = {-0.11129347779308393};
  in.max_velocity = {2.563592546218572};
  in.max_acceleration = {1.2909652295752931e-06};
  in.max_jerk = {1000000};
  otg::Trajectory<1> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished);
  const auto& dof = tr.dof[0];
  EXPECT_EQ(forward_check({in.current_position[0], in.current_velocity[0], in.current_acceleration[0]},
                          in.max_velocity[0], in.max_acceleration[0], in.max_jerk[0], in.target_position[0],
                          in.target_velocity[0], dof),
            "");
  int hidden = 0;  // phases of positive duration that start where the next one starts
  for (int k = 0; k + 1 < dof.count; ++k) hidden += dof.segments[k + 1].t0 == dof.segments[k].t0;
  EXPECT_GT(hidden, 0) << "the example no longer has phases below the time rounding";
}

// A DOF slowed down far below its limits: DOF 1 moves 5.6e-25 in the 365 s that DOF 0 sets, at
// a junction velocity of 1.5e-27 with vmax = 1e-8. Its acceleration halves (5.7e-14 s each) are
// real phases: the trajectory starts at rest, without a jump to the cruise velocity.
TEST(ForwardCheck, DofSlowedFarBelowItsLimitsKeepsItsHalves) {
  otg::Input<2> in;
  in.current_position = {1e-08, 0};
  in.current_velocity = {-0.0003846865481365005, 0};
  in.target_position = {-0.14047017755031127, 5.550830885581366e-25};
  in.target_velocity = {-0.0003846838908251449, 0};
  in.max_velocity = {0.0003846838908251449, 1e-08};
  in.max_acceleration = {1e-08, 1e-08};
  in.max_jerk = {1e-08, 1.8981739108047122};
  otg::Trajectory<2> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished);
  ASSERT_GT(tr.duration, 300.0);
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_EQ(forward_check({in.current_position[k], in.current_velocity[k], in.current_acceleration[k]},
                            in.max_velocity[k], in.max_acceleration[k], in.max_jerk[k], in.target_position[k],
                            in.target_velocity[k], tr.dof[k]),
              "")
        << "DOF " << k;
  EXPECT_EQ(tr.dof[1].segments[0].v, 0.0);
}

template <class Draw>
std::vector<Draw> draws(const rc::Gen<Draw>& gen, std::uint64_t seed, int n) {
  std::vector<Draw> r;
  rc::Random random(seed);
  for (int i = 0; i < n; ++i) {
    rc::Random split = random.split();
    r.push_back(gen(split, i % 101).value());
  }
  return r;
}

struct Tally {
  int checked = 0, unsolved = 0, failed = 0;
  std::string first;
};

// `dofs` consecutive draws synchronized in one otg::calculate; every DOF's trajectory checked.
template <std::size_t N, class Draw, class Fill>
void check_random(const std::vector<Draw>& ds, Fill&& fill, Tally& t) {
  for (std::size_t i = 0; i + N <= ds.size(); i += N) {
    otg::Input<N> in;
    for (std::size_t k = 0; k < N; ++k) fill(in, k, ds[i + k]);
    otg::Trajectory<N> tr;
    otg::Diagnostic diag;
    if (otg::calculate(in, tr, diag) != otg::Result::finished) {
      ++t.unsolved;
      continue;
    }
    for (std::size_t k = 0; k < N; ++k) {
      ++t.checked;
      const std::string m = forward_check({in.current_position[k], in.current_velocity[k], in.current_acceleration[k]},
                                          in.max_velocity[k], in.max_acceleration[k], in.max_jerk[k],
                                          in.target_position[k], in.target_velocity[k], tr.dof[k]);
      if (m.empty()) continue;
      ++t.failed;
      if (t.first.empty()) {
        char buf[400];
        std::snprintf(buf, sizeof buf, "DOF %zu of %zu (p %.17g, v %.17g, a %.17g, pt %.17g, vt %.17g, vmax %.17g, "
                      "amax %.17g, jmax %.17g): ", k, N, in.current_position[k], in.current_velocity[k],
                      in.current_acceleration[k], in.target_position[k], in.target_velocity[k], in.max_velocity[k],
                      in.max_acceleration[k], in.max_jerk[k]);
        t.first = buf + m;
      }
    }
  }
}

template <class Input>
void fill_type2(Input& in, std::size_t k, const otg::verify::type2::Draw& d) {
  in.current_position[k] = d.p; in.current_velocity[k] = d.v; in.current_acceleration[k] = 0;
  in.target_position[k] = d.pt; in.target_velocity[k] = d.vt;
  in.max_velocity[k] = d.vmax; in.max_acceleration[k] = d.amax; in.max_jerk[k] = kInf;
}

template <class Input>
void fill_type4(Input& in, std::size_t k, const otg::verify::type4::Draw& d) {
  in.current_position[k] = d.p; in.current_velocity[k] = d.v; in.current_acceleration[k] = d.a;
  in.target_position[k] = d.pt; in.target_velocity[k] = d.vt;
  in.max_velocity[k] = d.vmax; in.max_acceleration[k] = d.amax; in.max_jerk[k] = d.jmax;
}

constexpr int kRandom = 3000;

TEST(ForwardCheck, RandomTypeTwoProblems) {
  const auto ds = draws(otg::verify::type2::problems(), 20261224, kRandom);
  Tally one, three;
  check_random<1>(ds, [](auto& in, std::size_t k, const auto& d) { fill_type2(in, k, d); }, one);
  check_random<3>(ds, [](auto& in, std::size_t k, const auto& d) { fill_type2(in, k, d); }, three);
  std::printf("Type II: %d + %d trajectories checked, %d + %d calculations unsolved\n", one.checked, three.checked,
              one.unsolved, three.unsolved);
  EXPECT_EQ(one.failed, 0) << one.first;
  EXPECT_EQ(three.failed, 0) << three.first;
  EXPECT_GE(one.checked, kRandom * 99 / 100);
}

struct WholeDomainTally {
  int checked = 0, without_segments = 0, refused = 0;
};

// `ds` in calculations of 1 and then of 3 DOFs: a calculation returns trajectories whose segments
// end at their targets to the motion's own tolerance (forward_check without the family's
// contract), or refuses the duration (out_of_range); no other error. The DOFs left without
// segments (Step 1 took them for on their target) are counted: their start must be the target to
// the same tolerance.
template <class Draw, class Fill>
void whole_domain_calculations(const std::vector<Draw>& ds, Fill&& fill, WholeDomainTally& t) {
  for (std::size_t n : {std::size_t{1}, std::size_t{3}}) {
    for (std::size_t i = 0; i + n <= ds.size(); i += n) {
      otg::Input<0> in(n);
      for (std::size_t k = 0; k < n; ++k) fill(in, k, ds[i + k]);
      otg::Trajectory<0> tr(n);
      otg::Diagnostic diag;
      if (otg::calculate(in, tr, diag) != otg::Result::finished) {
        ASSERT_EQ(diag.code, otg::ErrorCode::out_of_range)
            << otg::error_code_name(diag.code) << " at DOF " << diag.dof << " of p " << in.current_position[0] << " v "
            << in.current_velocity[0] << " a " << in.current_acceleration[0] << " pt " << in.target_position[0]
            << " vt " << in.target_velocity[0] << " vmax " << in.max_velocity[0] << " amax "
            << in.max_acceleration[0] << " jmax " << in.max_jerk[0] << " (DOF 0 of " << n << ")";
        ASSERT_STREQ(diag.field, "duration");
        ++t.refused;
        continue;
      }
      for (std::size_t k = 0; k < n; ++k) {
        t.without_segments += tr.dof[k].count == 0;  // checked too: they end where they start
        ++t.checked;
        const std::string m = forward_check({in.current_position[k], in.current_velocity[k], in.current_acceleration[k]},
                                            in.max_velocity[k], in.max_acceleration[k], in.max_jerk[k],
                                            in.target_position[k], in.target_velocity[k], tr.dof[k]);
        ASSERT_EQ(m, "") << "DOF " << k << " of p " << in.current_position[k] << " v " << in.current_velocity[k]
                         << " a " << in.current_acceleration[k] << " pt " << in.target_position[k] << " vt "
                         << in.target_velocity[k] << " vmax " << in.max_velocity[k] << " amax "
                         << in.max_acceleration[k] << " jmax " << in.max_jerk[k];
      }
    }
  }
}

// Type II on the whole documented domain (type2_inputs.hpp, whole_domain()): never `imprecise`
// (221 of 200000 were, before the differences of squares in its solvers were formed as products).
TEST(ForwardCheck, TypeTwoWholeDomainCalculationsHoldTheMotionsTolerance) {
  otg::verify::sampled_domain() = otg::verify::Domain::whole;
  const auto ds = draws(otg::verify::type2::whole_domain(), 20261224, 30000);
  otg::verify::sampled_domain() = otg::verify::Domain::hard;
  WholeDomainTally t;
  whole_domain_calculations(ds, [](auto& in, std::size_t k, const auto& d) { fill_type2(in, k, d); }, t);
  std::printf("Type II whole domain: %d trajectories checked, %d DOFs without segments, %d durations refused\n",
              t.checked, t.without_segments, t.refused);
  EXPECT_GT(t.checked, 20000);
}

// Type IV on its whole domain (type4_inputs.hpp, whole_domain()): never `imprecise` (3 of 27629
// were, before tree 1C's touches, eps_p's velocity range and the units of tiny paths and of a
// DOF at rest were fixed: README "Whole-domain record (issue 21)").
TEST(ForwardCheck, TypeFourWholeDomainCalculationsHoldTheMotionsTolerance) {
  otg::verify::sampled_domain() = otg::verify::Domain::whole;
  const auto ds = draws(otg::verify::type4::whole_domain(), 20261224, 40000);
  otg::verify::sampled_domain() = otg::verify::Domain::hard;
  WholeDomainTally t;
  whole_domain_calculations(ds, [](auto& in, std::size_t k, const auto& d) { fill_type4(in, k, d); }, t);
  std::printf("Type IV whole domain: %d trajectories checked, %d DOFs without segments, %d durations refused\n",
              t.checked, t.without_segments, t.refused);
  EXPECT_GT(t.checked, 20000);
}

TEST(ForwardCheck, RandomTypeFourProblems) {
  const auto ds = draws(otg::verify::type4::problems(), 20261224, kRandom);
  Tally one, three;
  check_random<1>(ds, [](auto& in, std::size_t k, const auto& d) { fill_type4(in, k, d); }, one);
  check_random<3>(ds, [](auto& in, std::size_t k, const auto& d) { fill_type4(in, k, d); }, three);
  std::printf("Type IV: %d + %d trajectories checked, %d + %d calculations unsolved\n", one.checked, three.checked,
              one.unsolved, three.unsolved);
  EXPECT_EQ(one.failed, 0) << one.first;
  EXPECT_EQ(three.failed, 0) << three.first;
  EXPECT_GE(one.checked, kRandom * 99 / 100);
}

}  // namespace
