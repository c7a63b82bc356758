// The Type IV Step 1 checks, shared by the property tests (tests/verify) and `otg verify --family
// type4`: each takes one random problem (type4_inputs.hpp) and returns a failure message, or
// nothing when the check passes.
//
//  check_step1      (a) completeness: trees 1A, 1B, 1C reach leaves whose solvers succeed
//                       (Status::ok) for every valid input;
//                   (b) t_min equals the independent oracle's (type4_oracle.hpp; long double,
//                       and cpp_bin_float_50 where long double does not decide);
//                   (c) an inoperative interval is reported iff the oracle has one, and its ends
//                       equal the oracle's;
//                   (d) the leaf-domain obligations, through the probes (probes.hpp), on every
//                       leaf reached;
//  check_precision  (g) the double path against the cpp_bin_float_50 path of the same trees
//                       (type4_precision_check.hpp).
//
// Tolerance (b, c): time_tol = 1e-9 (1 + t). Away from tangencies both sides are exact to
// rounding: the runtime's times are sums of a few phase durations whose parameter is found by
// Newton to the last bits of double (~1e-15 t), the long-double oracle's to ~1e-18 t; the
// reference comparison (TYPE4_ORACLE.md) found 2.2e-12 s between double and long double and
// 2.6e-11 s between the oracle and Ruckig over t <= 41 s; 1e-9 (1 + t) is 100 to 1000 times that,
// and far below the difference of two profile families (a wrong leaf moves a time by orders of
// magnitude more, except where two families meet, where the times agree anyway).
// Where a time is not a smooth function of the input, no time tolerance can be stated: at a
// double root (an interval closing, a tangency of the position function of a family) the time is
// a square root of the input, and at a profile coming to rest with vt = 0 a cube root (t ~
// (d/jmax)^(1/3)), so the rounding of a position (eps |p|) moves it by ~sqrt or cbrt of that.
// There the check is one of backward stability, as for Type II (type2_checks.hpp) and as the
// runtime promises (it decides a target within eps_p of a switching surface as lying on it,
// trees/type4/*.json and runtime/include/otg/type4/crossings.hpp): the trees' results must be the
// exact results (within time_tol) of the given problem or of one whose target differs by at most
// the position slack s = 1000 eps (1 + |p| + |pt| + (|v| + |vt| + vmax) max(t, 2 vmax/amax +
// 2 amax/jmax)) (the runtime's eps_p, with the motion's duration t as the longest phase when it
// is longer). Only when the comparison at pt fails, the oracle is solved at pt - s, pt + s and at
// the switching surfaces of the direct velocity change and of coming to rest when they lie
// within s (where t_min has a kink or a cusp), and each time must lie within time_tol of the
// range those give (compare() below). Where the interval closes between two sampled targets,
// no range of theirs applies, and the trees' claims are read per duration (claims_within_slack
// below). The rationale, the oracle fallbacks and the
// failure tags ([incomplete], [imprecise], [wrong]) are in verify/TYPE4_INPUTS.md.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <otg/type4/steps.hpp>
#include <otg/verify/probes.hpp>
#include <otg/verify/type4_inputs.hpp>
#include <otg/verify/type4_oracle.hpp>
#include <otg/verify/type4_oracle_refs.hpp>
#include <otg/verify/type4_reach.hpp>

namespace otg::verify::type4 {

using Big = boost::multiprecision::cpp_bin_float_50;
using Failure = std::optional<std::string>;

struct Probes {
  CoverageProbe<gen::type4::Tree1A> t1a;
  CoverageProbe<gen::type4::Tree1B> t1b;
  CoverageProbe<gen::type4::Tree1C> t1c;
  CoverageProbe<gen::type4::Tree2> t2;  // the Step 2 checks (type4_step2_checks.hpp)
};

// What the Step 1 calls of a run cost (the tree-quality figures, verify/RESULT_FORMAT.md), and
// the cases the oracle could not decide.
struct Step1Stats {
  std::uint64_t calls = 0;         // step1() calls
  std::uint64_t solves = 0;        // profile solves over them (DofStep1::solves)
  double step1_seconds = 0;        // wall time in step1() (double)
  double oracle_seconds = 0;       // wall time of the oracle at pt (long double, 40 families)
  std::uint64_t exact = 0;         // cases for which the long-double oracle did not suffice
  std::uint64_t backward = 0;      // cases that needed the nearby targets to pass
  std::uint64_t even = 0;          // cases equal to a reading of an even boundary list
  std::uint64_t inconclusive = 0;  // cases where no oracle was conclusive (discarded)
  std::uint64_t per_duration = 0;  // cases passed by claims_within_slack (below)
  std::vector<std::string> inconclusive_examples;  // the first 20: problem and reason
  // cases on which tree k (0 1A, 1 1B, 2 1C) was not evaluated: an earlier tree failed there
  // (DofStep1::stopped_at), so its edges are not "never hit" by those cases
  std::uint64_t not_evaluated[3] = {0, 0, 0};
};

// The oracle solves every one of its 40 families for every problem (type4_oracle.hpp).
inline constexpr int kOracleFamilies = 40;

// Does the Step 1 result r equal the oracle's results o at pt and nearby targets (see above)?
// "" if so. With W the results with an interval and N those without:
//  - no interval: t_min within the range of N's t_min (or every oracle interval shorter than
//    2 tol: then of all t_min);
//  - an interval: t_min within the range of W's t_min, and each end within the range of W's
//    (where the interval closes between the targets, the interval lying within the largest of
//    W's is necessary only: an interval of 2 ms inside one of 10.7 s passed so, and is read per
//    duration instead). An interval shorter than 2 tol may also be none, and
//    an interval from t_min to the t_min of a result in N is the surface where the feasible piece
//    [t_min, t_begin] vanishes.
template <class R>
std::string compare(const R& r, const std::vector<Ref>& o, double tol) {
  struct Range {
    double lo = 1e300, hi = -1e300;
    void add(double x) { lo = std::fmin(lo, x); hi = std::fmax(hi, x); }
    bool has(double x, double t) const { return lo - t <= x && x <= hi + t; }
  };
  Range all_min, w_min, n_min, w_begin, w_end;
  bool all_short = true;
  for (const auto& x : o) {
    all_min.add(x.t_min);
    if (x.has_interval) {
      w_min.add(x.t_min);
      w_begin.add(x.t_begin);
      w_end.add(x.t_end);
      all_short = all_short && x.t_end - x.t_begin <= 2 * tol;
    } else {
      n_min.add(x.t_min);
    }
  }
  const bool some_with = w_min.lo <= w_min.hi, some_without = n_min.lo <= n_min.hi;
  auto all = [&]() {
    std::ostringstream m;
    for (const auto& x : o) m << " " << describe(x);
    return m.str();
  };
  auto fail_min = [&]() {
    return message("t_min ", r.t_min, " (1A: ", gen::type4::profile_name(r.profile_min), ")",
                   r.has_interval ? message(", interval (", r.t_begin, ", ", r.t_end, ")") : std::string(", no interval"),
                   " != oracle, tol ", tol, "; oracle:", all());
  };
  const bool short_interval = r.has_interval && r.t_end - r.t_begin <= 2 * tol;
  if (!r.has_interval || short_interval) {
    if ((some_without && n_min.has(r.t_min, tol)) || (all_short && all_min.has(r.t_min, tol))) return "";
    if (!r.has_interval) return some_without || all_short ? fail_min()
                                                          : message("trees found no interval (t_min ", r.t_min, "); oracle:", all());
  }
  bool on_surface = false;
  for (const auto& x : o)
    on_surface = on_surface || (!x.has_interval && std::fabs(r.t_end - x.t_min) <= tol &&
                                std::fabs(r.t_begin - r.t_min) <= tol);
  if (on_surface && all_min.has(r.t_min, tol)) return "";
  if (some_with && w_min.has(r.t_min, tol)) {
    if (w_begin.has(r.t_begin, tol) && w_end.has(r.t_end, tol)) return "";
  }
  if (some_with && !w_min.has(r.t_min, tol)) return fail_min();
  return message("interval (", r.t_begin, ", ", r.t_end, ") (1B: ", gen::type4::profile_name(r.profile_begin),
                 ", 1C: ", gen::type4::profile_name(r.profile_end), "), t_min ", r.t_min, ", tol ", tol,
                 "; oracle:", all());
}

// Does a Step 1 result (or a reference) claim that the target is reached in exactly t?
template <class R>
bool claims_reached(const R& r, double t) {
  return t >= r.t_min && !(r.has_interval && t > r.t_begin && t < r.t_end);
}

// Backward stability per duration (TYPE4_INPUTS.md, "Claims per duration"): wherever the trees'
// result r and the reference x disagree about a duration t (t_min, the interval and its ends cut
// [0, inf) into pieces; the pieces where the two claims differ), r's claim holds at the position
// precision by the fixed-duration oracle (type4_reach.hpp) at 7 durations evenly inside each
// such piece, once time_tol is taken off either end (the tolerance of the direct comparison):
// a duration r claims has pt within the slack s(t) of the positions reachable in exactly t,
// [pmin(t), pmax(t)]; a duration r excludes has pt outside them or within s(t) of an end. A claim that differs only by a band of targets narrower than the slack (a hole that
// deep in position only, a t_min whose time is a square root of a position's rounding) passes;
// a wrong leaf or threshold moves a time so far that pt lies deep inside or far outside the
// reachable positions somewhere in the piece, by far more than s.
// "" if so, else the first duration where r's claim fails, with pt's distance to the reachable
// positions.
template <class R>
std::string claims_within_slack(const Draw& d, const R& r, const Ref& x) {
  std::vector<double> cuts{0.0, r.t_min, x.t_min};
  if (r.has_interval) cuts.insert(cuts.end(), {r.t_begin, r.t_end});
  if (x.has_interval) cuts.insert(cuts.end(), {x.t_begin, x.t_end});
  std::sort(cuts.begin(), cuts.end());
  const Type4Reach<Big> reach(oracle_problem<Big>(d));
  const Big pt(d.pt);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double tol = time_tol(cuts[i + 1]), lo = cuts[i] + tol, hi = cuts[i + 1] - tol;
    if (!(hi > lo)) continue;  // the claims agree within time_tol
    const bool claim = claims_reached(r, lo + (hi - lo) / 2);
    if (claim == claims_reached(x, lo + (hi - lo) / 2)) continue;
    for (int k = 1; k < 8; ++k) {
      const double t = lo + (hi - lo) * k / 8, m = position_slack(d, t);
      const Reach<Big> p = reach.at(Big(t));
      const bool reached = p.ok && pt >= p.pmin - m && pt <= p.pmax + m;  // within s of them
      const bool inside = p.ok && pt > p.pmin + m && pt < p.pmax - m;     // deeper than s
      if (claim ? !reached : inside)
        return p.ok ? message("at t = ", t, " (claimed ", claim ? "reached" : "not reached", ") pt - pmin ",
                              static_cast<double>(pt - p.pmin), ", pmax - pt ", static_cast<double>(p.pmax - pt),
                              ", slack ", m)
                    : message("at t = ", t, " (claimed reached) no trajectory ends at vt");
    }
  }
  return "";
}

// (a)-(d) on one problem, with the trees of `trees` (members t1a, t1b, t1c; tree_set.hpp) and the
// probes `pr` (members of the same names). The oracle runs in long double; when the trees'
// result differs or the oracle is not conclusive (no profile, an even boundary count), the
// oracle is run in cpp_bin_float_50 as well, and then at the nearby targets. Each scalar's
// results are a reference of their own (they are not mixed: the two oracles have different
// rounding, and either may miss a tangent root that the other keeps, TYPE4_INPUTS.md). When
// neither oracle is conclusive at pt, the result must equal one reading of an even boundary
// list (interpretations above); if it equals none, the case is discarded (`applicable` false)
// and counted in stats.inconclusive with an example: there is no reference to judge it by.
// The leaves a Step 1 result came from, " [leaves 1A.xxx, 1B.xxx, 1C.xxx]" ("-": none reached),
// for the failure messages: a failure names the nodes that decided it.
template <class Trees, class R>
std::string leaf_ids(const Trees& trees, const R& r) {
  auto id = [](const auto& tree, int i) {
    return i >= 0 && i < tree.node_count ? std::string(tree.nodes[i].id) : std::string("-");
  };
  return message(id(trees.t1a, r.leaf_min), ", ", id(trees.t1b, r.leaf_begin), ", ", id(trees.t1c, r.leaf_end));
}
template <class Trees, class R>
std::string leaves_of(const Trees& trees, const R& r) {
  return " [leaves " + leaf_ids(trees, r) + "]";
}

template <class Trees, class P>
Failure check_step1(const Trees& trees, const Draw& d, P& pr, Step1Stats& stats, bool& applicable) {
  using Clock = std::chrono::steady_clock;
  const auto q = problem(d);
  const auto t0 = Clock::now();
  const auto r = otg::type4::step1(trees, q, pr.t1a, pr.t1b, pr.t1c);
  const auto t1 = Clock::now();
  ++stats.calls;
  stats.solves += static_cast<std::uint64_t>(r.solves);
  for (int k = r.stopped_at + 1; r.stopped_at >= 0 && k < 3; ++k) ++stats.not_evaluated[k];
  stats.step1_seconds += std::chrono::duration<double>(t1 - t0).count();
  if (r.status != Status::ok) return message("[incomplete] step 1 failed: ", status_name(r.status), leaves_of(trees, r));
  const Ref o0 = solve_ref<LD>(d, LD(d.pt), "long double");
  stats.oracle_seconds += std::chrono::duration<double>(Clock::now() - t1).count();
  if (o0.conclusive() && compare(r, std::vector<Ref>{o0}, time_tol(o0.t_min)).empty()) return {};
  ++stats.exact;
  const Ref e0 = solve_ref<Big>(d, Big(d.pt), "cpp_bin_float_50");
  std::vector<Ref> sets[2];
  if (o0.conclusive()) sets[0].push_back(o0);
  if (e0.conclusive()) sets[1].push_back(e0);
  if (sets[0].empty() && sets[1].empty()) {
    for (const Ref* x : {&o0, &e0})
      for (const Ref& y : interpretations(*x))
        if (compare(r, std::vector<Ref>{y}, time_tol(y.t_min)).empty()) {
          ++stats.even;
          return {};
        }
    applicable = false;
    ++stats.inconclusive;
    if (stats.inconclusive_examples.size() < 20)
      stats.inconclusive_examples.push_back(message(to_json(d), ": ", describe(o0), " ", describe(e0)));
    return {};
  }
  if (!sets[1].empty() && compare(r, sets[1], time_tol(e0.t_min)).empty()) return {};
  ++stats.backward;
  const double t = std::fmax(r.t_min, sets[1].empty() ? o0.t_min : e0.t_min);
  const double s = position_slack(d, t);
  std::string f;
  bool close = false;  // within the loose tolerance of some reference
  for (int k = 0; k < 2; ++k) {
    if (sets[k].empty()) continue;
    for (auto& x : k == 0 ? nearby_refs<LD>(d, s, "long double") : nearby_refs<Big>(d, s, "cpp_bin_float_50"))
      sets[k].push_back(std::move(x));
    const std::string fk = compare(r, sets[k], time_tol(t));
    if (fk.empty()) return {};
    if (!f.empty()) f.append("; ");
    f.append(fk);
    close = close || compare(r, sets[k], loose_time_tol(t)).empty();
  }
  // the trees' claims per duration against the reference at pt (the exact one where it is
  // conclusive), at the position precision
  const std::string per_duration = claims_within_slack(d, r, sets[1].empty() ? sets[0].front() : sets[1].front());
  if (per_duration.empty()) {
    ++stats.per_duration;
    return {};
  }
  return message(close ? "[imprecise] " : "[wrong] ", f, " (position slack ", s, "); per duration: ", per_duration,
                 leaves_of(trees, r));
}

inline Failure check_step1(const Draw& d, Probes& pr, Step1Stats& stats, bool& applicable) {
  return check_step1(otg::type4::GeneratedTrees{}, d, pr, stats, applicable);
}

}  // namespace otg::verify::type4
