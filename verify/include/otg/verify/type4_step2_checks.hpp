// The Type IV Step 2 checks (paper Sec. V-B, VI-B; issue "Type IV Step 2"), shared by the
// property tests (tests/verify) and `otg verify --family type4`. Each takes one random case and
// returns a failure message, or nothing when the check passes. The independent reference is the
// fixed-duration oracle Type4Reach (type4_reach.hpp): for a duration t it gives the final
// positions [pmin(t), pmax(t)] reachable with (vt, 0) within the limits, i.e. whether t is
// feasible, without the trees or the minimum-time oracle.
//
//  check_step2_outside  for a duration t >= t_min outside the DOF's inoperative interval (t_min,
//                       t_begin, t_end, beyond them, and t_begin + u * time precision: what
//                       synchronize() still takes as t_begin; verify/step2_times.hpp), tree 2
//                       (with the calculator's retry at t_min/t_begin, type4::step2_synced) gives
//                       a trajectory that reaches the target exactly at t within the limits
//                       (check_trajectory), and the oracle reaches pt at t;
//  check_step2_inside   strictly inside the interval tree 2 reports that no profile exists (the
//                       holes, eq. 28-30), and the oracle agrees; a profile returned there must be
//                       a valid trajectory for a duration the oracle does not rule out;
//  check_boundary       on every decision boundary of tree 2 (located by bisection on a random
//                       segment of problems and durations, leaf_bisection.hpp) both sides give the
//                       same trajectory (eq. 31), up to the spread of the trajectories to targets
//                       the precision and the motion's tolerance cannot tell apart (discarded
//                       where every position reachable at t_sync is within that tolerance);
//  check_sync           N DOFs (2 to 6) through otg::calculate: t_sync is the smallest time >= every
//                       t_min in no DOF's inoperative interval (Sec. V-A.3, Fig. 7), every DOF
//                       reaches its target exactly at t_sync within its limits (its segments as
//                       data to the motion's own tolerance, without the precision contract's:
//                       calculate() refuses what misses it, `imprecise`), and at every
//                       earlier candidate (a t_min or t_end) some DOF is infeasible by the oracle.
//
// Tolerances (check_trajectory): the end state within max(1e-8, 2 s) of the target position
// (s = position_slack: 1000 eps of the problem's position scale, the runtime's eps_p with the
// motion's duration, which Step 2 accepts twice: a state off a surface by eps_p, and its own
// result), max(1e-8, velocity_slack) of its velocity and max(1e-10, 1000 eps amax (1 + t)) of
// acceleration 0 (the acceptance of step2_solvers.hpp `finish`); the absolute parts are the
// issue's 1e-8 / 1e-10 for inputs of the magnitude of the reference files, the relative parts
// the same contract for the scaled units of the inputs (type4_inputs.hpp). The limits hold to
// 1e-12 relative (type4_trajectory_checks.hpp). The segments as data (forward_check.hpp) have
// tolerances of the motion's own scale instead. The oracle's verdict needs a margin: a duration
// at the boundary of the feasible set (t_min, t_begin, t_end) reaches pt only to rounding, so t
// counts as feasible when pt lies inside [pmin + s, pmax - s] and as infeasible when it lies
// outside [pmin - s, pmax + s]; between, both answers are right (the precision contract).
// A profile that passes check_trajectory proves its duration feasible by itself (it ends within
// the end tolerance of pt); where the oracle disagrees beyond that tolerance (no member of that
// duration, or pt outside [pmin, pmax] by more than the end tolerance) the oracle missed it: such
// cases are counted (Step2Stats::oracle_disagrees, with examples), not failed.
// Failures are tagged like Step 1's: [incomplete] (no profile where one exists), [wrong] (a
// profile that misses the target or a limit, or a time the oracle contradicts).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <otg/calculator.hpp>
#include <otg/type4/steps.hpp>
#include <otg/verify/leaf_bisection.hpp>
#include <otg/verify/random_gen.hpp>
#include <otg/verify/step2_times.hpp>
#include <otg/verify/type4_checks.hpp>
#include <otg/verify/type4_reach.hpp>
#include <otg/verify/type4_trajectory_checks.hpp>

namespace otg::verify::type4 {

// The oracle's verdict on a duration t: feasible (pt inside the reachable positions by the
// margin), infeasible (outside by the margin), or either (within the margin of a boundary).
enum class Verdict { feasible, infeasible, either };

struct ReachAt {
  Verdict verdict = Verdict::infeasible;
  double pmin = 0, pmax = 0;
  bool ok = false;  // some trajectory of duration t ends at (vt, 0)
};

// The oracle in the scalar S; `margin`: the position margin of the verdict (position_slack when
// negative).
template <class S = LD>
ReachAt reach_at(const Draw& d, double t, double margin = -1) {
  const Type4Reach<S> reach(oracle_problem<S>(d));
  const Reach<S> r = reach.at(S(t));
  ReachAt x;
  x.ok = r.ok;
  if (!r.ok) {
    // no member of this duration at all: infeasible, unless one exists within the time tolerance
    // (at a boundary of the feasible set the members are valid only to rounding)
    const S dt(time_tol(t));
    if (reach.at(S(t) - dt).ok || reach.at(S(t) + dt).ok) x.verdict = Verdict::either;
    return x;
  }
  x.pmin = static_cast<double>(r.pmin);
  x.pmax = static_cast<double>(r.pmax);
  const S m(margin < 0 ? position_slack(d, t) : margin), pt(d.pt);
  if (r.pmin + m <= pt && pt <= r.pmax - m) x.verdict = Verdict::feasible;
  else if (pt < r.pmin - m || pt > r.pmax + m) x.verdict = Verdict::infeasible;
  else x.verdict = Verdict::either;
  return x;
}

inline std::string describe(const ReachAt& r) {
  if (!r.ok) return "the oracle has no trajectory of this duration";
  return message("the oracle reaches [", r.pmin, ", ", r.pmax, "]");
}

// The end-state tolerances of one DOF for a trajectory of duration t (see above).
inline trajectory::EndTol end_tol(const Draw& d, double t) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  return {std::fmax(1e-8, 2 * position_slack(d, t)), std::fmax(1e-8, velocity_slack(d)),
          std::fmax(1e-10, 1000 * eps * d.amax * (1 + t)), true};
}

// One DOF's Step 2 trajectory for duration t: it lasts t, starts at the initial state, joins,
// reaches the target and keeps the limits from the end of the brake on, and its segments pass as
// data (trajectory::segments_as_data). "" or the violation.
inline std::string check_trajectory(const Draw& d, const DofTrajectory<double>& tr, double t) {
  const auto q = problem(d);
  if (!(std::fabs(tr.duration - t) <= time_tol(t))) return message("lasts ", tr.duration, ", not ", t);
  if (auto m = trajectory::reaches_target(tr, q, nullptr, end_tol(d, t)); !m.empty()) return m;
  if (auto m = trajectory::limit_violation(tr, q, trajectory::first_checked_segment(tr, q)); !m.empty()) return m;
  // the end to the precision contract's relative parts (end_tol without its absolute floors)
  return trajectory::segments_as_data(tr, q, {2 * position_slack(d, t), velocity_slack(d)});
}

struct Step2Stats {
  std::uint64_t solved = 0;      // durations at which tree 2 gave a profile
  std::uint64_t none = 0;        // durations at which it reported none
  std::uint64_t either = 0;      // none, within the oracle's margin of a boundary
  std::uint64_t imprecise = 0;   // none within the motion's tolerance, none by the oracle either
  std::uint64_t retried = 0;     // profiles found by the retry at t_min / t_begin (step2_synced)
  std::uint64_t oracle_disagrees = 0;  // valid profiles for durations the oracle rules out (above)
  std::vector<std::string> oracle_examples;  // the first 10 of them
};

// A valid trajectory for a duration the oracle rules out beyond the end tolerance (see above).
inline void note_oracle_disagreement(const Draw& d, double t, const ReachAt& o, std::uint64_t& count,
                                     std::vector<std::string>& examples) {
  const double m = end_tol(d, t).p;
  if (o.ok && o.pmin - m <= d.pt && d.pt <= o.pmax + m) return;
  if (o.verdict == Verdict::either) return;
  ++count;
  if (examples.size() < 10) examples.push_back(message(to_json(d), " at t = ", t, ": ", describe(o)));
}

// Tree 2 at duration t, with the calculator's retries around the DOF's Step 1 times r
// (type4::step2_synced): where the oracle reaches pt with a margin a profile must exist, and every
// profile found must be a valid trajectory. `expect_none`: t lies strictly inside the interval
// of r (check_step2_inside).
template <class Trees, class P, class R>
Failure check_step2_at(const Trees& trees, const Draw& d, double t, const R& r, bool expect_none, P& pr,
                       Step2Stats& stats) {
  const auto q = problem(d);
  DofTrajectory<double> tr;
  gen::type4::Profile prof{};
  const Status s = otg::type4::step2_synced(trees, q, t, r.t_min, r.t_begin, otg::time_precision(q), 0.0, tr,
                                            prof, pr.t2);  // (one DOF: no other DOF's precision)
  if (s == Status::ok) {
    DofTrajectory<double> plain;
    gen::type4::Profile p2{};
    const NoProbe n;
    stats.retried += otg::type4::step2(trees, q, t, plain, p2, n) != Status::ok;
  }
  const ReachAt o = reach_at(d, t);
  if (s == Status::ok) {
    ++stats.solved;
    if (auto m = check_trajectory(d, tr, t); !m.empty())
      return message("[wrong] step 2 at t = ", t, " (", gen::type4::profile_name(prof), "): ", m);
    note_oracle_disagreement(d, t, o, stats.oracle_disagrees, stats.oracle_examples);
    return {};
  }
  ++stats.none;
  if (s == Status::imprecise) {
    // a profile solved but missed the motion's own tolerance (end_check.hpp): right unless the
    // oracle reaches pt by that tolerance's lower bound (kMotionRel of the coordinates and the
    // distance: the path is at least the distance), a target inside the feasible positions. The
    // oracle runs in cpp_bin_float_50: long double rounds its positions to about 1e-19 of the
    // scales of position_slack (the limits' ratios), coarser than such a motion's tolerance
    // (at vmax^2 / amax = 3.7e14 its reachable set at 1e-7 s was off by 0.01).
    const double big_rounding =
        position_slack(d, t) * static_cast<double>(std::numeric_limits<Big>::epsilon() /
                                                   std::numeric_limits<double>::epsilon());
    const double m = otg::kMotionRel * std::fmax(std::fmax(std::fabs(d.p), std::fabs(d.pt)), std::fabs(d.pt - d.p)) +
                     big_rounding;
    const ReachAt om = reach_at<Big>(d, t, m);
    if (om.verdict == Verdict::feasible)
      return message("[incomplete] step 2 at t = ", t, " missed the motion's tolerance, but ", describe(om),
                     " (target ", d.pt, ")");
    ++stats.imprecise;
    return {};
  }
  if (s != Status::no_solution)
    return message("[incomplete] step 2 at t = ", t, " returned ", status_name(s));
  if (o.verdict == Verdict::feasible)
    return message(expect_none ? "[wrong] " : "[incomplete] ", "step 2 at t = ", t, " found no profile, but ",
                   describe(o), " (target ", d.pt, ")",
                   expect_none ? message(" inside the trees' interval (", r.t_begin, ", ", r.t_end, ")") : "");
  stats.either += o.verdict == Verdict::either;
  return {};
}

// check_step2_at, its failures naming the nodes that decided them: tree 2's leaf at t (in the
// DOF's units, as step2 runs it) and the Step 1 leaves of r.
template <class Trees, class P, class R>
Failure check_step2_with(const Trees& trees, const Draw& d, double t, const R& r, bool expect_none, P& pr,
                         Step2Stats& stats) {
  Failure f = check_step2_at(trees, d, t, r, expect_none, pr, stats);
  if (!f) return f;
  const auto q = problem(d);
  const Units u = units_of(q);
  auto c = otg::type4::Context<double>::from(normalized(q, u), to_units(t, u.time));
  const NoProbe n;
  const int leaf = trees.t2.evaluate(c, n).node;
  return *f + message(" [leaf ", leaf >= 0 && leaf < trees.t2.node_count ? trees.t2.nodes[leaf].id : "-",
                      "; Step 1 leaves ", leaf_ids(trees, r), "]");
}

// Durations outside the interval (step2_times.hpp: which in [0, kStep2Times), u in [0, 1)).
template <class Trees, class P>
Failure check_step2_outside(const Trees& trees, const Draw& d, int which, double u, P& pr, Step2Stats& stats,
                            bool& applicable) {
  const auto q = problem(d);
  const NoProbe n;
  const auto r = otg::type4::step1(trees, q, n, n, n);
  // without a Step 1 result there is no duration to check (step1_oracle reports it)
  applicable = r.status == Status::ok;
  if (!applicable) return {};
  const double t = step2_time(r, which, u, otg::time_precision(q));
  // a duration beyond otg::kMaxDuration is refused by calculate (out_of_range on duration)
  applicable = t <= otg::kMaxDuration;
  if (!applicable) return {};
  return check_step2_with(trees, d, t, r, false, pr, stats);
}

// Strictly inside the interval; discarded ("applicable" false) without an interval longer than
// 1e-6 (1 + t_end).
template <class Trees, class P>
Failure check_step2_inside(const Trees& trees, const Draw& d, double u, P& pr, Step2Stats& stats,
                           bool& applicable) {
  const auto q = problem(d);
  const NoProbe n;
  const auto r = otg::type4::step1(trees, q, n, n, n);
  applicable = r.status == Status::ok && r.has_interval && r.t_end - r.t_begin > 1e-6 * (1 + r.t_end) &&
               r.t_end <= otg::kMaxDuration;
  if (!applicable) return {};
  const double t = r.t_begin + (0.001 + 0.998 * u) * (r.t_end - r.t_begin);
  return check_step2_with(trees, d, t, r, true, pr, stats);
}

// A problem on a measure-zero threshold of tree 2: the state on the acceleration limit (a = s A)
// with v = vt + s A^2 / (2 J), so that o = v_up1 = v_up2 (the junction at which both halves
// become trapezoids is the lowest one, the path 2.101 -> 2.103 -> 2.112), from the unit draws u[0..4] (limits in
// [0.5, 5], vt within the velocity range, pt from the brake's end by up to 20 units of length).
inline Draw threshold_problem(const double (&u)[5], double s) {
  Draw d{};
  d.amax = 0.5 + 4.5 * u[0];
  d.jmax = 0.5 + 4.5 * u[1];
  const double rise = d.amax * d.amax / (2 * d.jmax);
  d.vmax = 2 * rise + 0.5 + 4.5 * u[2];
  d.vt = s * (u[3] - 0.5) * (d.vmax - 2 * rise);
  d.a = s * d.amax;
  d.v = d.vt + s * rise;
  d.p = 0;
  d.pt = 40 * u[4] - 20;
  d.state = 4;
  return d;
}

// The limits of a constructed Step 1 problem, amax and jmax in [0.5, 5] from two unit draws (tagged
// as a state and a target on a threshold).
inline Draw constructed_limits(double u0, double u1) {
  Draw d{};
  d.amax = 0.5 + 4.5 * u0;
  d.jmax = 0.5 + 4.5 * u1;
  d.state = 4;
  d.dist = 3;
  return d;
}

// Problems on the measure-zero thresholds of the Step 1 trees (trees/type4/README.md, "Known
// limits"), from the unit draws u[0..4] (amax, jmax in [0.5, 5]), mirrored by s:
// * kind 0, the path 1A.051 -> 1A.052 -> 1A.062: a = A and o = vt + A^2/J (the state of
//   threshold_problem), so that v_up1 = o = v_up2 (1A.051 and 1A.052 hold with equality); the target between the
//   direct change and the profile touching vmax.
// * kind 1, the path 1B.041 -> 1B.042 -> 1B.052: the mirror image a = -A, o = vt - A^2/J =
//   v_dn1 = v_dn2, with o > A^2/(2J) so that a down-first profile passes beyond the direct change (their position falls
//   with the junction only above x1 x2 / (2J)); the target between the direct change and the
//   farthest down-first profile (the largest on a grid of its junctions).
// * kind 2, 1C.022 -> 1C.025 and 1C.023 -> 1C.026: cruising at v = vt = vmax, a = 0, at the
//   target (d = -eps_p / 2: on the direct change, where the profile down to -vmax and back travels
//   0 as well, 1C.040), with 2 vmax = amax^2 / jmax to rounding (vmax from the rounded quotient or
//   1 ulp above it), where the tests of 1C.021 (jmax (v + vmax) + a^2/2 > amax^2) and 1C.022/1C.023
//   (vt + vmax > amax^2 / jmax) may round apart.
// Whether the rounding lets a problem take its edge is for the caller to see (steering.hpp).
inline Draw step1_threshold_problem(const double (&u)[5], int kind, double s) {
  Draw d = constructed_limits(u[0], u[1]);
  const double rise = d.amax * d.amax / (2 * d.jmax);
  if (kind == 2) {
    const double q = d.amax * d.amax / d.jmax;
    d.vmax = (u[2] < 0.5 ? q : std::nextafter(q, 2 * q)) / 2;
    d.v = d.vt = s * d.vmax;
    d.p = s * (40 * u[3] - 20);
    d.pt = d.p - s * (0.25 + 0.5 * u[4]) * position_precision(d);
    return d;
  }
  d.vmax = 4 * rise + 0.5 + 4.5 * u[2];
  const double f = 0.05 + 0.9 * u[3];
  d.vt = kind == 0 ? -d.vmax + f * (2 * d.vmax - 2 * rise) : 3 * rise + f * (d.vmax - 3 * rise);
  d.a = kind == 0 ? d.amax : -d.amax;
  d.v = d.vt + (kind == 0 ? rise : -rise);
  const Thresholds t = thresholds(d.v, d.a, d.vt, d.vmax, d.amax, d.jmax);
  double far = t.up;
  if (kind == 1) {
    const double o = d.v - rise;
    far = t.direct;
    for (int i = 0; i <= 64; ++i) {
      const double w = -d.vmax + (o + d.vmax) * i / 64;
      far = std::max(far, half_move(d.v, d.a, w, d.amax, d.jmax).dist + half_move(w, 0.0, d.vt, d.amax, d.jmax).dist);
    }
  }
  d.p = 0;
  d.pt = t.direct + (0.05 + 0.9 * u[4]) * (far - t.direct);
  if (s < 0) { d.v = -d.v; d.a = -d.a; d.vt = -d.vt; d.pt = -d.pt; }
  return d;
}

// The distance of a ramp profile (runtime/include/otg/type4/ramp.hpp, verify/TYPE4_ORACLE.md
// "Extension"), integrated with the verifier's phases: the acceleration a is moved towards 0 only
// to u (between a and 0), then one triangle or trapezoid of the other sign takes it to 0 at vt.
// NaN where the velocity equation has no solution (w^2 < 0).
inline double ramp_move(double v, double a, double u, double vt, double A, double J) {
  const double m = a < 0 ? 1.0 : -1.0;  // the frame where a < 0
  const double vm = m * v, am = m * a, um = m * u, vtm = m * vt;
  const double w2 = um * um - am * am / 2 + J * (vm - vtm);
  if (w2 < 0) return std::numeric_limits<double>::quiet_NaN();
  const double w = std::sqrt(w2);
  State<double> st{0, vm, am};
  st = advance(st, J, (um - am) / J);
  if (w <= A) {
    st = advance(st, -J, (um + w) / J);
    st = advance(st, J, w / J);
  } else {
    st = advance(st, -J, (um + A) / J);
    st = advance(st, 0.0, ((2 * um * um - am * am - 2 * A * A) / (2 * J) - (vtm - vm)) / A);
    st = advance(st, J, A / J);
  }
  return m * st.p;
}

// Problems for the Step 1 edges of the ramp families that random draws reach a few times in 10^6
// cases (trees/type4/README.md, "Known limits"), from the unit draws u[0..6] (amax, jmax in
// [0.5, 5]), mirrored by s. Both need o = v + a|a|/(2 jmax) close to 0 on the side of a, relative
// to the velocity change c = |vt - o| (o = e c, e = 10^U(-2.5, 0)), which the draws rarely combine
// with a target in the narrow band the edge needs: the ramps' position (in the frame where a < 0)
// then rises from the direct change p_d (u = a), has a local maximum, dips and rises again towards
// u = 0, where the ramps meet the two-half profile through o (p_o), whose slope there has the sign
// of o. The band is found on a grid of 256 ramps (ramp_move); the grid's extrema lie within the
// true ones, so a target inside the grid's band lies inside the true band.
// * kind 0, 1B.019 -> 1B.020 -> 1B.082 (1C the same): a < 0, vt < o, o > 0; the target between
//   the lowest ramp after the first local maximum (r_low) and that maximum (r_top), and below p_o
//   (three ramps reach it).
// * kind 1, 1B.020 -> 1B.031 (1C.020 -> 1C.031): as kind 0, the target between r_top and p_o,
//   where the ramps rise beyond their first maximum again before u = 0.
// * kind 2, 1C.034 -> 1C.036: a > 0, vt > o, o < 0 (the mirror image of the up-first ramps with
//   o > 0): a down-first ramp falls from p_d to a minimum and rises again beyond both ends, and
//   the target lies between max(p_d, p_o) and the ramps' farthest (the ramp's second solution is
//   t_end; 1C.034: d > p_o).
// A kind whose grid shows no band returns its problem with the target at p_d (the caller sees
// that it takes no edge: steering.hpp).
inline Draw step1_ramp_problem(const double (&u)[7], int kind, double s) {
  Draw d = constructed_limits(u[0], u[1]);
  const double q = d.amax * d.amax / d.jmax;  // the velocity scale of the acceleration ramps
  const double m = kind == 2 ? -1.0 : 1.0;  // the frame of the ramps: m a < 0
  // |a| = amax in 3 of 10, else in [0.1, 1] amax; c = |vt - o| in [10^-2.5, 10^0.5] q
  const double am = u[2] < 0.3 ? -d.amax : -d.amax * (0.1 + 0.9 * (u[2] - 0.3) / 0.7);
  const double c = q * std::pow(10.0, -2.5 + 3 * u[3]);
  const double o = c * std::pow(10.0, -2.5 + 2.5 * u[4]);
  d.a = m * am;
  d.v = m * (o + am * am / (2 * d.jmax));
  d.vt = m * (o - c);
  const double vhi = std::max({std::fabs(d.v), std::fabs(d.vt), o});
  d.vmax = u[6] < 0.4 ? vhi : vhi * (1 + 2 * (u[6] - 0.4));
  d.p = 0;
  // the ramps' distances on a grid of u from a (the direct change) to 0 (p_o)
  constexpr int n = 256;
  double r[n + 1];
  for (int k = 0; k <= n; ++k) r[k] = ramp_move(d.v, d.a, d.a * (n - k) / n, d.vt, d.amax, d.jmax);
  const double p_d = r[0], p_o = r[n];
  double lo = p_d, hi = p_d;
  if (kind == 2) {
    lo = std::max(p_d, p_o);
    hi = *std::max_element(r, r + n + 1);
  } else {
    int i = 0;
    while (i < n && !(r[i + 1] < r[i])) ++i;  // the first local maximum
    int j = i;
    while (j < n && !(r[j + 1] > r[j])) ++j;  // the lowest ramp after it
    if (i < n && j < n) {
      if (kind == 0) lo = std::max(r[j], p_d), hi = std::min(r[i], p_o);
      else lo = std::max(r[i], p_d), hi = p_o;
    }
  }
  d.pt = d.p + (hi > lo ? lo + (0.05 + 0.9 * u[5]) * (hi - lo) : p_d);
  if (s < 0) { d.v = -d.v; d.a = -d.a; d.vt = -d.vt; d.pt = -d.pt; }
  return d;
}

// The constructed problems in one numbering, each from fresh unit draws of `u01` (the draws, then
// the mirror sign): kinds 0-2 step1_threshold_problem, 3-5 step1_ramp_problem (its kinds 0-2),
// 6 threshold_problem (tree 2). Steering takes the Step 1 kinds, the mutation test all of them.
inline constexpr int kStep1ConstructedKinds = 6, kConstructedKinds = 7;
template <class U01>
Draw constructed_problem(int kind, U01&& u01) {
  if (kind < 3 || kind == 6) {
    const double u[5] = {u01(), u01(), u01(), u01(), u01()};
    const double s = u01() < 0.5 ? 1.0 : -1.0;
    return kind == 6 ? threshold_problem(u, s) : step1_threshold_problem(u, kind, s);
  }
  const double u[7] = {u01(), u01(), u01(), u01(), u01(), u01(), u01()};
  return step1_ramp_problem(u, kind - 3, u01() < 0.5 ? 1.0 : -1.0);
}

// ---------------------------------------------------------------------------------------------
// Boundary agreement (eq. 31).

struct BoundaryCase {
  Draw a, b;      // segment ends
  double ta, tb;  // durations at the ends
};

inline Draw lerp(const Draw& a, const Draw& b, double s) {
  auto m = [s](double x, double y) { return x + s * (y - x); };
  Draw d = a;
  d.p = m(a.p, b.p); d.v = m(a.v, b.v); d.a = m(a.a, b.a); d.pt = m(a.pt, b.pt); d.vt = m(a.vt, b.vt);
  d.vmax = m(a.vmax, b.vmax); d.amax = m(a.amax, b.amax); d.jmax = m(a.jmax, b.jmax);
  return d;
}

// A segment from a random problem at a duration outside its interval to a perturbation of both
// (rel: the relative size of the move). Each quantity moves relative to the motion's own scale
// (the target by the distance and what the speeds cover in the duration, the velocities by
// theirs and what amax changes in the duration, the acceleration by its own and what jmax
// changes): the bisection resolves a boundary to a few ulps of the segment, and segments scaled
// to the limits (or of absolute length) across far smaller motions left the sides 1e-5 of the
// motion apart (a target 1e-12 m away moved by 1 + |pt - p|, v = 2.4e-7 by vmax = 2e4), with
// trajectories as different as that.
template <class Trees>
BoundaryCase boundary_case(const Trees& trees, const Draw& d, int which, double u, double rel) {
  BoundaryCase c{d, d, 0, 0};
  const NoProbe n;
  const auto r = otg::type4::step1(trees, problem(d), n, n, n);
  c.ta = r.status == Status::ok ? step2_time(r, which, u) : 1.0;
  const double dv = std::fabs(d.v) + std::fabs(d.vt) + std::fmin(d.vmax, d.amax * c.ta);
  c.b.v = d.v + rel * dv * (u - 0.5);
  c.b.a = d.a + rel * (std::fabs(d.a) + std::fmin(d.amax, d.jmax * c.ta)) * (0.7 - u);
  c.b.vt = std::clamp(d.vt + rel * dv * (0.5 - u), -d.vmax, d.vmax);
  c.b.pt = d.pt + rel * (std::fabs(d.pt - d.p) + (d.vmax + std::fabs(d.v)) * c.ta) * (u - 0.3);
  c.tb = c.ta * (1 + rel * (u - 0.5));
  return c;
}

template <class Trees>
int tree2_leaf(const Trees& trees, const Draw& d, double t) {
  auto c = otg::type4::Context<double>::from(problem(d), t);
  const NoProbe n;
  return trees.t2.evaluate(c, n).node;
}

// Tolerances of the comparison: the two sides differ in their inputs by a few ulps of the
// segment. Where a decision of tree 2 separates two families their common member is a profile
// in which a phase of one of them vanishes; its phase times are roots of the profile equations,
// at worst double roots, which move by ~sqrt(eps) relative (1.5e-8) under an ulp of the input:
// positions within 1e-7 (1 + |p| + |pt| + vmax t) (the positions along the way), velocities within 1e-7 (1 + vmax + |v|) and
// accelerations within 1e-7 (amax + jmax t) (a phase time off by dt changes an acceleration by
// jmax dt). A cruise velocity is fixed only up to the position precision over the time it
// lasts (at most t): velocities also within 2 s / t. A dropped triangle of the halves' velocity
// precision adds to velocity and acceleration (below), and the tolerances are at least twice what
// the trajectory of the low side moves by when its target moves within -+2 s (below).
template <class Trees, class P>
Failure check_boundary(const Trees& trees, const BoundaryCase& bc, P& pr, bool& applicable) {
  applicable = false;
  const auto b = solve_boundary<gen::type4::Profile>(
      bc, [&](const Draw& d, double t) { return tree2_leaf(trees, d, t); }, lerp,
      [&](const Draw& d, double t, DofTrajectory<double>& tr, gen::type4::Profile& prof) {
        return otg::type4::step2(trees, problem(d), t, tr, prof, pr.t2) == Status::ok;
      });
  // (a duration beyond otg::kMaxDuration is refused by calculate: out_of_range on duration)
  if (!b || !(b->sides.t_lo <= otg::kMaxDuration && b->sides.t_hi <= otg::kMaxDuration)) return {};
  applicable = true;
  const Draw& dl = b->sides.lo;
  const double tl = b->sides.t_lo;
  const DofTrajectory<double>&ra = b->lo, &rb = b->hi;
  double ptol = 1e-7 * (1 + std::fabs(dl.p) + std::fabs(dl.pt) + dl.vmax * tl);
  double vtol = 1e-7 * (1 + dl.vmax + std::fabs(dl.v)) + 2 * position_slack(dl, tl) / tl;
  // (a half whose velocity change lies within the halves' velocity precision vtol vanishes,
  // half.hpp: on one side of a decision a triangle of peak sqrt(jmax vtol) may be dropped that the
  // other side keeps, e.g. where half 2 changes its sign at vj = vt)
  const double vtol_half = otg::type4::Context<double>::from(problem(dl)).vtol;
  double atol = 1e-7 * (dl.amax + dl.jmax * tl) + 2 * std::sqrt(dl.jmax * vtol_half);
  vtol += 2 * vtol_half;
  // ... and the precision band of the trajectory itself: how far it moves when the target moves
  // within the position precision (up to 2 s, Step 2's acceptance). The runtime's precision is
  // relative to the problem's whole velocity range (eps_p has vmax (2 vmax / amax) in it), so for
  // a motion far shorter than that range the profile's parameters are fixed only to eps_p /
  // distance, and the two sides of a decision may differ by that much (e.g. 3.5e-6 amax in
  // acceleration for a 1.6e-4 motion with vmax = 37, eps_p = 1.6e-10). The target moves by 2 s
  // and by smaller fractions of s: where a family's position is flat within the precision over
  // its whole range (a 1.5 ms motion whose family misses the target by 3.3e-10 to 4.6e-10 at
  // every junction velocity, s = 3.3e-8), a move by 2 s leaves no solution at all, while a move
  // of a few 1e-10 shifts the junction across the range: the members the precision admits.
  // The runtime takes every target within the motion's own tolerance m of pt for reached
  // (end_check.hpp): the trajectories to those targets, inside the positions reachable at t_sync
  // (by the oracle, in cpp_bin_float_50: in long double a reachable span of 1.5e-13 m came out
  // 6.9e-8 m, its terms reaching vmax^2 / amax = 4e8 m), are as right as the one found. They are
  // tried whether or not the moves by fractions of s succeed (s, from the limits' ratios, may
  // exceed the reachable span a billion times, and all of them fail). Where the reachable
  // positions span no more than m, or than the rounding of the segments' positions at the
  // coordinates (64 eps (|p| + |pt|), type4/steps.hpp; a motion of 9 ulps, 6.7e-8 m at 4.8e7 m),
  // every member of the duration ends on the target: the target does not fix the trajectory (a
  // cruise at -vmax corrected by 3e-8 m/s, 1.5e-13 m reachable and m = 1.8e-11 m, has members with
  // a first triangle to +amax and members without one, and at the fold of the reachable positions
  // two members of a family reach the same target), eq. 31 says nothing there, and the case is
  // discarded.
  const double s_move = position_slack(dl, tl);
  std::vector<double> targets;
  for (double move : {-2.0, 2.0, -0.5, 0.5, -1.0 / 8, 1.0 / 8, -1.0 / 32, 1.0 / 32, -1.0 / 128, 1.0 / 128})
    targets.push_back(dl.pt + move * s_move);
  const double m = motion_tolerances({dl.p, dl.v, dl.a}, dl.pt, dl.vt, false, ra).p;
  {
    const ReachAt w = reach_at<Big>(dl, tl, 0.0);
    const double rounding = 64 * std::numeric_limits<double>::epsilon() * (std::fabs(dl.p) + std::fabs(dl.pt));
    if (w.ok && w.pmax - w.pmin <= std::fmax(2 * rounding, m)) {
      applicable = false;
      return {};
    }
    const double inset = 1e-3 * (w.pmax - w.pmin);
    if (w.ok && inset > 0)
      for (double f : {-1.0, -0.25, 0.25, 1.0})
        targets.push_back(std::clamp(dl.pt + f * m, w.pmin + inset, w.pmax - inset));
  }
  for (const double target : targets) {
    Draw moved = dl;
    moved.pt = target;
    DofTrajectory<double> rm;
    gen::type4::Profile pm{};
    const NoProbe none;
    if (otg::type4::step2(trees, problem(moved), tl, rm, pm, none) != Status::ok) continue;
    for (int k = 0; k <= 16; ++k) {
      const double tk = tl * k / 16;
      const auto x = ra.at(tk), y = rm.at(tk);
      ptol = std::fmax(ptol, 2 * std::fabs(x.p - y.p));
      vtol = std::fmax(vtol, 2 * std::fabs(x.v - y.v));
      atol = std::fmax(atol, 2 * std::fabs(x.a - y.a));
    }
  }
  if (const auto t = first_difference(ra, rb, tl, ptol, vtol, atol)) {
    const auto sa = ra.at(*t), sb = rb.at(*t);
    return message("[wrong] boundary ", trees.t2.nodes[b->where.leaf_lo].id, " | ",
                   trees.t2.nodes[b->where.leaf_hi].id, " (", gen::type4::profile_name(b->profile_lo), " | ",
                   gen::type4::profile_name(b->profile_hi), ") at t_sync ", tl, ": at t = ", *t, " positions ", sa.p, " / ", sb.p,
                   ", velocities ", sa.v, " / ", sb.v, ", accelerations ", sa.a, " / ", sb.a, "; problem ", to_json(dl));
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Synchronization of several DOFs through otg::calculate.

struct SyncCase {
  std::vector<Draw> dofs;
};

struct SyncStats {
  std::uint64_t after_interval = 0;  // t_sync at the end of some DOF's interval (Fig. 7)
  std::uint64_t earlier_checked = 0;  // earlier candidates ruled out by the oracle
  std::uint64_t oracle_disagrees = 0;  // as in Step2Stats
  std::vector<std::string> oracle_examples;
};

// Durations scaled by tau (positions kept): every time of the problem is multiplied by tau.
inline Draw scale_time(const Draw& d0, double tau) {
  Draw d = d0;
  d.v /= tau; d.vt /= tau; d.vmax /= tau;
  d.a /= tau * tau; d.amax /= tau * tau;
  d.jmax /= tau * tau * tau;
  d.vt = std::clamp(d.vt, -d.vmax, d.vmax);
  d.scaled = true;
  return detail::in_range(d) ? d : d0;
}

// 2 to 6 DOFs drawn by problems(); in 60% of the cases, when some DOF i has an inoperative
// interval, the next DOF's times are scaled so that its t_min falls at t_begin + w (t_end -
// t_begin) of DOF i, w uniform in [0, 1.2]: t_sync then mostly lies at t_end of DOF i (after the
// interval, Fig. 7) or just beyond it.
inline rc::Gen<SyncCase> sync_cases() {
  return rc::gen::exec([] {
    SyncCase c;
    const int n = *uniform_int(2, 7);
    for (int k = 0; k < n; ++k) c.dofs.push_back(*problems());
    if (*uniform_int(0, 100) < 60) {
      const NoProbe none;
      for (int i = 0; i < n; ++i) {
        const auto r = otg::type4::step1(problem(c.dofs[static_cast<std::size_t>(i)]), none, none, none);
        if (r.status != Status::ok || !r.has_interval) continue;
        Draw& next = c.dofs[static_cast<std::size_t>((i + 1) % n)];
        const auto rn = otg::type4::step1(problem(next), none, none, none);
        const double target = r.t_begin + 1.2 * *unit() * (r.t_end - r.t_begin);
        if (rn.status == Status::ok && rn.t_min > 0) next = scale_time(next, target / rn.t_min);
        break;
      }
    }
    return c;
  });
}

inline Input<0> sync_input(const SyncCase& c) {
  Input<0> in(c.dofs.size());
  for (std::size_t k = 0; k < c.dofs.size(); ++k) {
    const Draw& d = c.dofs[k];
    in.current_position[k] = d.p; in.current_velocity[k] = d.v; in.current_acceleration[k] = d.a;
    in.target_position[k] = d.pt; in.target_velocity[k] = d.vt;
    in.max_velocity[k] = d.vmax; in.max_acceleration[k] = d.amax; in.max_jerk[k] = d.jmax;
  }
  return in;
}

inline Failure check_sync(const SyncCase& c, SyncStats& stats, bool& applicable) {
  const std::size_t n = c.dofs.size();
  const Input<0> in = sync_input(c);
  Trajectory<0> tr(n);
  Diagnostic diag;
  const Result res = calculate(in, tr, diag);
  // a DOF without a Step 1 result is step1_oracle's failure (reported there)
  // (and t_sync beyond otg::kMaxDuration is an input error by the API's contract)
  applicable = !(res == Result::error_no_solution && std::string(diag.field) == "step1") &&
               !(diag.code == ErrorCode::out_of_range && std::string(diag.field) == "duration");
  if (!applicable) return {};
  if (res != Result::finished)
    return message("[incomplete] calculate() returned an error at DOF ", diag.dof, " (", diag.field, ") at t_sync ",
                   tr.duration);
  const double ts = tr.duration;
  double t_lo = 0;
  for (std::size_t k = 0; k < n; ++k) t_lo = std::fmax(t_lo, tr.timing[k].t_min);
  const double tol = time_tol(ts);
  if (ts < t_lo - tol) return message("[wrong] t_sync ", ts, " before the largest t_min ", t_lo);
  // the candidates: the largest t_min and every t_end after it; t_sync is the first that lies in
  // no interval (a time past a DOF's t_begin by no more than its time precision plus that of a
  // DOF whose t_min or t_end t_sync is, up to its own, counts as t_begin: otg::sync_within)
  std::vector<double> cand{t_lo};
  double set_precision = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& tk = tr.timing[k];
    if (std::fabs(ts - tk.t_min) <= tol || (tk.has_interval && std::fabs(ts - tk.t_end) <= tol))
      set_precision = std::fmax(set_precision, tk.t_precision);
  }
  bool at_end = false;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& tk = tr.timing[k];
    if (!tk.has_interval) continue;
    if (tk.t_begin + sync_within(tk.t_precision, set_precision) + tol < ts && ts < tk.t_end - tol)
      return message("[wrong] t_sync ", ts, " inside the interval (", tk.t_begin, ", ", tk.t_end, ") of DOF ", k);
    if (tk.t_end > t_lo) cand.push_back(tk.t_end);
    at_end = at_end || std::fabs(ts - tk.t_end) <= tol;
  }
  bool is_candidate = false;
  for (double x : cand) is_candidate = is_candidate || std::fabs(ts - x) <= tol;
  if (!is_candidate) return message("[wrong] t_sync ", ts, " is neither the largest t_min nor a t_end");
  stats.after_interval += at_end && std::fabs(ts - t_lo) > tol;
  for (std::size_t k = 0; k < n; ++k) {
    if (auto m = check_trajectory(c.dofs[k], tr.dof[k], ts); !m.empty())
      return message("[wrong] DOF ", k, " (", tr.profile[k], ") at t_sync ", ts, ": ", m);
    // what calculate() returns ends at the target to the motion's own tolerance, not only to the
    // precision contract of its DOF's units (runtime/include/otg/end_check.hpp)
    if (auto m = trajectory::segments_as_data(tr.dof[k], problem(c.dofs[k])); !m.empty())
      return message("[wrong] DOF ", k, " (", tr.profile[k], ") at t_sync ", ts, ": ", m);
    note_oracle_disagreement(c.dofs[k], ts, reach_at(c.dofs[k], ts), stats.oracle_disagrees, stats.oracle_examples);
  }
  // minimality, by the oracle: at every earlier candidate some DOF cannot reach its target
  for (double x : cand) {
    if (!(x < ts - tol)) continue;
    bool ruled_out = false, either = false;
    for (std::size_t k = 0; k < n && !ruled_out; ++k) {
      const Verdict v = reach_at(c.dofs[k], x).verdict;
      ruled_out = v == Verdict::infeasible;
      either = either || v == Verdict::either;
    }
    if (ruled_out) { ++stats.earlier_checked; continue; }
    if (!either) return message("[wrong] t_sync ", ts, " is not the smallest: every DOF reaches its target at ", x);
  }
  return {};
}

}  // namespace otg::verify::type4
