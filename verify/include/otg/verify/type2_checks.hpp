// The Type II checks, shared by the property tests (tests/verify) and `otg verify`:
// each takes one random problem (and the random choices it needs) and returns a failure
// message, or nothing when the check passes. Tolerances are stated and justified in
// tests/verify/type2_properties.cpp and README ("Tolerances").
//
// Every check is generic over the trees it runs: the first argument is a tree set (members t1a,
// t1b, t1c, t2; runtime/include/otg/type2/steps.hpp) and the probes argument has members of the
// same names, each a probe for that tree. The overloads without a tree set run the generated
// trees with CoverageProbe (Probes below); `otg verify --mutants` runs interpreted, mutated trees
// (interpreter.hpp) with DynamicProbes.
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <otg/calculator.hpp>
#include <otg/type2/steps.hpp>
#include <otg/verify/forward_check.hpp>
#include <otg/verify/message.hpp>
#include <otg/verify/probes.hpp>
#include <otg/verify/step2_times.hpp>
#include <otg/verify/type2_inputs.hpp>
#include <otg/verify/type2_oracle.hpp>

namespace otg::verify::type2 {

using Big = boost::multiprecision::cpp_bin_float_50;
using Failure = std::optional<std::string>;

struct Probes {
  CoverageProbe<gen::type2::Tree1A> t1a;
  CoverageProbe<gen::type2::Tree1B> t1b;
  CoverageProbe<gen::type2::Tree1C> t1c;
  CoverageProbe<gen::type2::Tree2> t2;
};

inline DofProblem<double> problem(const Draw& d) {
  DofProblem<double> q;
  q.p = d.p; q.v = d.v; q.a = 0; q.pt = d.pt; q.vt = d.vt; q.vmax = d.vmax; q.amax = d.amax;
  q.jmax = std::numeric_limits<double>::infinity();
  return q;
}

inline std::ostream& operator<<(std::ostream& os, const Draw& d);

// The problem as an `otg solve` input line (replays a counterexample).
inline std::string to_json(const Draw& d) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"current_position\":[%.17g],\"current_velocity\":[%.17g],"
                "\"target_position\":[%.17g],\"target_velocity\":[%.17g],"
                "\"max_velocity\":[%.17g],\"max_acceleration\":[%.17g]}",
                d.p, d.v, d.pt, d.vt, d.vmax, d.amax);
  return buf;
}

inline std::ostream& operator<<(std::ostream& os, const Draw& d) { return os << to_json(d); }

// The motion's scales (runtime/include/otg/units.hpp): its path bound and speed, and the time
// scale path / speed. Every tolerance below is relative to these, never to a limit ratio the
// motion does not use.
inline otg::MotionScale<double> scales(const Draw& d) { return otg::motion_scale(problem(d)); }
inline double time_scale(const Draw& d) {
  const auto m = scales(d);
  return m.speed > 0 ? m.path / m.speed : 0.0;
}

// Time tolerance: 1e-9 (time scale + t) for the rounding of sums of a few terms, plus the loss at
// a double root, where the time is a square root of the input: sqrt(eps S)/amax per root.
inline double position_slack(const Draw& d, double t);
inline double time_tol(const Draw& d, double t) {
  const double S = d.v * d.v + d.vt * d.vt + d.amax * std::fabs(d.pt - d.p);
  // the rounding of the positions themselves moves a time by the position slack over the speed
  // at the target (or, at a double root, by 2 sqrt(slack / amax)), as otg::time_precision states
  // ... and a profile that cruises at vmax moves its end by dp / vmax (the cruise lasts longer),
  // however it arrives: at a tiny vmax (5.7e-6 at a coordinate of 1.1e7, dp 3.1e-7) that is the
  // larger one (0.055 s against 2 sqrt(dp / amax) = 4.4e-5 s)
  const double dp = position_slack(d, t);
  const double speed = std::fmin(std::fabs(d.v), std::fabs(d.vt));  // the slower end's
  const double at_root = 2 * std::sqrt(dp / d.amax);
  const double by_position = std::fmax(dp / d.vmax, speed * at_root > dp ? dp / speed : at_root);
  return 1e-9 * (time_scale(d) + t) + by_position +
         4 * std::sqrt(std::numeric_limits<double>::epsilon() * S) / d.amax;
}

inline Type2Oracle<Big> oracle(const Draw& d) {
  return Type2Oracle<Big>(oracle_problem<Big>(d), Big(1e-30));
}

// Position slack of the precision contract (runtime/include/otg/numeric.hpp, position_precision,
// in the DOF's units): 1000 eps of twice the path bound (the unit of length is at most twice
// it) and 64 eps of the positions. The duration t is not used: a longer motion travels no
// farther.
inline double position_slack(const Draw& d, double /*t*/ = 0) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  return 2000 * eps * scales(d).path + 64 * eps * (std::fabs(d.p) + std::fabs(d.pt));
}

// Velocity slack of the precision contract: 1000 eps of the velocities the motion passes (four
// times its speed bounds the unit of velocity and every cruise velocity). The duration t is not
// used: a longer motion passes no faster velocities.
inline double velocity_slack(const Draw& d, double /*t*/ = 0) {
  return 1000 * std::numeric_limits<double>::epsilon() *
         (4 * scales(d).speed + std::fabs(d.v) + std::fabs(d.vt));
}

// 1A equals the oracle's t_min; 1B/1C equal its inoperative interval (or both have none),
// in the sense of backward stability: the trees' results must be the exact results (within the
// time tolerance) of the given problem or of a problem whose target position differs by at most
// the position precision of the contract (runtime/include/otg/numeric.hpp). This is what the
// trees promise where a switching surface is decided within eps_p (1A.007, 1B.005, 1B.009): t_min
// and the interval ends are discontinuous or square-root-like functions of pt there, so a miss
// of eps_p may move them far more than time_tol. The oracle is solved at pt - s, pt and pt + s;
// each result must lie within time_tol of the range those three give, and an interval reported
// (or not) must be reported (or not) by one of them.
template <class Trees, class P>
Failure check_step1(const Trees& trees, const Draw& d, P& pr) {
  const auto r = otg::type2::step1(trees, problem(d), pr.t1a, pr.t1b, pr.t1c);
  if (r.status != Status::ok) return message("step 1 failed: ", status_name(r.status));
  const auto base = oracle(d);
  const auto o0 = base.solve();
  if (o0.t_min < Big(0)) return message("oracle found no feasible duration");
  if (o0.intervals > 1) return message("oracle found ", o0.intervals, " intervals");
  const Big s(position_slack(d, static_cast<double>(o0.t_min) + r.t_min));
  // the sample targets: pt -+ s, and the switching surfaces of the direct velocity change and of
  // coming to rest where they lie within s (there t_min and the interval are not monotone in pt)
  const Big pt(d.pt);
  const Big shift = pt - base.inside().pt;  // the oracle's inside frame equals the input's frame
  std::vector<OracleResult<Big>> o{o0};
  for (const Big& target : {Big(pt - s), Big(pt + s), Big(base.direct_surface() + shift),
                            Big(base.stop_surface() + shift)}) {
    if (abs(target - pt) <= s) o.push_back(base.with_target(target).solve());
  }
  const double tol = time_tol(d, static_cast<double>(o0.t_min));
  auto describe_min = [&]() {
    std::string m;
    for (const auto& ok : o) m += message(" ", static_cast<double>(ok.t_min));
    return m;
  };
  auto in_range = [&](double x, auto get, bool need_interval) {
    double lo = 1e300, hi = -1e300;
    for (const auto& ok : o) {
      if (need_interval && !ok.has_interval) continue;
      lo = std::fmin(lo, static_cast<double>(get(ok)));
      hi = std::fmax(hi, static_cast<double>(get(ok)));
    }
    return lo - tol <= x && x <= hi + tol;
  };
  if (!in_range(r.t_min, [](const auto& x) { return x.t_min; }, false))
    return message("t_min ", r.t_min, " (tree 1A) != ", static_cast<double>(o0.t_min),
                   " (oracle; at pt and targets within ", s, ":", describe_min(), "), tol ", tol);
  bool some_with = false, some_without = false;
  for (const auto& ok : o) (ok.has_interval ? some_with : some_without) = true;
  auto describe = [&]() {
    std::string m;
    for (const auto& ok : o)
      m += ok.has_interval ? message(" (", static_cast<double>(ok.t_begin), ", ",
                                     static_cast<double>(ok.t_end), ")")
                           : std::string(" none");
    return m;
  };
  if (r.has_interval) {
    const bool empty = r.t_end - r.t_begin <= 2 * tol;
    // On a switching surface of the direct profile (1A.007, 1B.009) the trees report the direct
    // time as t_min and an interval from it; where the exact target lies just on the turning-back
    // side, the exact problem has no interval and its t_min is the trees' t_end (a problem whose
    // target lies on the surface has the trees' interval, up to the square-root sensitivity of
    // t_end there). So an interval that begins at the trees' t_min and ends at the t_min of an
    // exact problem without interval is the same answer.
    bool on_surface = false;
    for (const auto& ok : o)
      on_surface = on_surface || (!ok.has_interval && std::fabs(r.t_end - static_cast<double>(ok.t_min)) <= tol &&
                                  std::fabs(r.t_begin - r.t_min) <= tol);
    if (!empty && !on_surface &&
        (!some_with || !in_range(r.t_begin, [](const auto& x) { return x.t_begin; }, true) ||
         !in_range(r.t_end, [](const auto& x) { return x.t_end; }, true)))
      return message("interval (", r.t_begin, ", ", r.t_end, "), oracle at pt and nearby targets:", describe());
  } else if (!some_without) {
    bool all_empty = true;
    for (const auto& ok : o) all_empty = all_empty && static_cast<double>(ok.t_end - ok.t_begin) <= 2 * tol;
    if (!all_empty) return message("trees found no interval, oracle at pt and nearby targets:", describe());
  }
  return {};
}

inline Failure check_step1(const Draw& d, Probes& pr) {
  return check_step1(otg::type2::GeneratedTrees{}, d, pr);
}

// Check a Step 2 trajectory: contiguous segments, limits, target reached at t_sync (check_trajectory,
// which also runs forward_check).
// The reported Step 2 profile is the trajectory's: the signs of the segments' accelerations after
// the limit phase follow the profile name (Pos +, Zero 0, Neg -), zero-length phases omitted.
inline Failure check_profile_name(const Draw& d, const DofTrajectory<double>& tr,
                                  gen::type2::Profile profile) {
  const std::string name = gen::type2::profile_name(profile);
  std::vector<int> pattern;
  for (std::size_t i = 0; i < name.size();) {
    if (name.compare(i, 3, "Pos") == 0) { pattern.push_back(1); i += 3; }
    else if (name.compare(i, 3, "Neg") == 0) { pattern.push_back(-1); i += 3; }
    else if (name.compare(i, 4, "Zero") == 0) { pattern.push_back(0); i += 4; }
    else return message("unknown profile name ", name);
  }
  const bool limit_phase = d.v > d.vmax || d.v < -d.vmax;
  std::size_t next = 0;
  for (int k = limit_phase ? 1 : 0; k < tr.count; ++k) {
    const double a = tr.segments[static_cast<std::size_t>(k)].a;
    const int sign = a > 0 ? 1 : a < 0 ? -1 : 0;
    while (next < pattern.size() && pattern[next] != sign) ++next;
    if (next == pattern.size())
      return message("segments do not follow the reported profile ", name, " (segment ", k,
                     " has acceleration ", a, ")");
    ++next;
  }
  return {};
}

inline Failure check_trajectory(const Draw& d, const DofTrajectory<double>& tr, double t_sync) {
  // relative to the motion: its time scale, path and speed; segments are evaluated at absolute
  // times, whose rounding (a few ulps of t_sync) moves a position by the speed times that and a
  // velocity by amax times that
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const auto m = scales(d);
  const double t_tol = 1e-9 * (time_scale(d) + t_sync);
  const double v_tol = 1e-9 * (m.speed + std::fabs(d.v)) + 8 * eps * d.amax * t_sync;
  const double p_tol = 1e-9 * (m.path + std::fabs(d.p) + std::fabs(d.pt)) +
                       8 * eps * (m.speed + std::fabs(d.v)) * t_sync;
  const double vlim = d.vmax + velocity_slack(d, t_sync) + v_tol;
  double t = 0;
  MotionState<double> s{d.p, d.v, 0};
  for (int k = 0; k < tr.count; ++k) {
    const auto& g = tr.segments[static_cast<std::size_t>(k)];
    if (!(std::fabs(g.t0 - t) <= t_tol)) return message("segment ", k, " starts at ", g.t0);
    if (!(std::fabs(g.p - s.p) <= p_tol) || !(std::fabs(g.v - s.v) <= v_tol))
      return message("segment ", k, " is not contiguous");
    if (!(std::fabs(g.a) <= d.amax) || g.j != 0.0) return message("segment ", k, " exceeds amax");
    const double t1 = k + 1 < tr.count ? tr.segments[static_cast<std::size_t>(k) + 1].t0 : t_sync;
    if (t1 < g.t0 - t_tol) return message("segment ", k, " has negative duration");
    s = g.at(t1);
    // velocity is monotone in a segment, so checking its ends suffices; the limit phase that
    // brings an out-of-limit velocity back starts outside by definition
    if (std::fabs(g.v) <= vlim && !(std::fabs(s.v) <= vlim))
      return message("segment ", k, " exceeds vmax: ", s.v);
    t = t1;
  }
  if (!(std::fabs(t - t_sync) <= t_tol)) return message("ends at ", t, " not ", t_sync);
  // the precision contract, and the rounding of the absolute times
  if (!(std::fabs(s.p - d.pt) <= 2 * position_slack(d, t_sync) + p_tol))
    return message("final position error ", s.p - d.pt);
  if (!(std::fabs(s.v - d.vt) <= velocity_slack(d, t_sync) + v_tol))
    return message("final velocity error ", s.v - d.vt);
  // the segments as data: each integrated for its own duration (tolerances of the motion's scale;
  // the end to the precision contract above)
  const EndContract contract{2 * position_slack(d, t_sync), velocity_slack(d, t_sync)};
  if (auto m = forward_check(problem(d), tr, contract); !m.empty()) return message("forward integration: ", m);
  return {};
}

// Step 2 reaches the target exactly at every duration >= t_min outside the interval.
template <class Trees, class P>
Failure check_step2_outside(const Trees& trees, const Draw& d, int which, double u, P& pr) {
  const auto q = problem(d);
  const NoProbe n;
  const auto r = otg::type2::step1(trees, q, n, n, n);
  if (r.status != Status::ok) return message("step 1 failed: ", status_name(r.status));
  const double t = step2_time(r, which, u, otg::time_precision(q));
  if (t > otg::kMaxDuration) return {};  // refused by calculate (out_of_range on duration)
  DofTrajectory<double> tr;
  gen::type2::Profile prof{};
  const Status s = otg::type2::step2(trees, q, t, tr, prof, pr.t2);
  if (s != Status::ok) return message("step 2 at t = ", t, " failed: ", status_name(s));
  if (auto f = check_trajectory(d, tr, t)) return message("step 2 at t = ", t, ": ", *f);
  if (auto f = check_profile_name(d, tr, prof)) return message("step 2 at t = ", t, ": ", *f);
  return {};
}

inline Failure check_step2_outside(const Draw& d, int which, double u, Probes& pr) {
  return check_step2_outside(otg::type2::GeneratedTrees{}, d, which, u, pr);
}

// Strictly inside the interval Step 2 has no profile, and the oracle agrees that no motion
// exists. Returns "discard" through `applicable` when the problem has no interval of length
// > 1e-6 (time scale + t_end), or one beyond the longest duration calculate accepts.
template <class Trees, class P>
Failure check_step2_inside(const Trees& trees, const Draw& d, double u, P& pr, bool& applicable) {
  const auto q = problem(d);
  const NoProbe n;
  const auto r = otg::type2::step1(trees, q, n, n, n);
  applicable = r.status == Status::ok && r.has_interval && r.t_end <= otg::kMaxDuration &&
               r.t_end - r.t_begin > 1e-6 * (time_scale(d) + r.t_end);
  if (!applicable) return {};
  const double t = r.t_begin + (0.001 + 0.998 * u) * (r.t_end - r.t_begin);
  DofTrajectory<double> tr;
  gen::type2::Profile prof{};
  const Status s = otg::type2::step2(trees, q, t, tr, prof, pr.t2);
  const auto o = oracle(d);
  if (o.feasible(Big(t))) {
    // backward stability (as in check_step1): t must be infeasible for the problem with a target
    // within the position precision, e.g. just across the switching surface the trees decided on
    const Big sl(position_slack(d, t));
    const Big pt(d.pt), shift = pt - o.inside().pt;
    bool infeasible_nearby = false;
    for (const Big& target : {Big(pt - sl), Big(pt + sl), Big(o.direct_surface() + shift),
                              Big(o.stop_surface() + shift)})
      if (abs(target - pt) <= sl && !o.with_target(target).feasible(Big(t))) infeasible_nearby = true;
    if (!infeasible_nearby) return message("oracle finds t = ", t, " feasible");
  }
  if (s == Status::no_solution) return {};
  if (s != Status::ok) return message("step 2 inside the interval returned ", status_name(s));
  // A profile was returned: allowed only where it is one by the precision contract
  // (runtime/include/otg/numeric.hpp), i.e. the oracle reaches the target within twice the
  // position precision (position_slack); then check that profile.
  const double slack = 2 * position_slack(d, t);  // Step 2's acceptance (step2_solvers.hpp)
  if (!o.feasible(Big(t), Big(slack), Big(velocity_slack(d))))
    return message("step 2 returned a profile at t = ", t, " strictly inside (", r.t_begin, ", ",
                   r.t_end, ") where none exists within the precision ", slack);
  if (auto f = check_trajectory(d, tr, t)) return message("step 2 at t = ", t, ": ", *f);
  if (auto f = check_profile_name(d, tr, prof)) return message("step 2 at t = ", t, ": ", *f);
  return {};
}

inline Failure check_step2_inside(const Draw& d, double u, Probes& pr, bool& applicable) {
  return check_step2_inside(otg::type2::GeneratedTrees{}, d, u, pr, applicable);
}

}  // namespace otg::verify::type2
