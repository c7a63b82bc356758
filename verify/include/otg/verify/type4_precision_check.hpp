// Type IV Step 1, check (g) of `otg verify --family type4`: the double path of the generated
// trees against their cpp_bin_float_50 path (the runtime is templated on the scalar and compiles
// with Boost.Multiprecision). Tolerances and tags: type4_checks.hpp, verify/TYPE4_INPUTS.md.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include <otg/verify/type4_checks.hpp>

namespace otg::verify::type4 {

// Records the leaf a tree reached (node index; -1 before).
struct LeafProbe {
  int reached = -1;
  template <class Ctx>
  void node(int, const Ctx&) {}
  void edge(int) {}
  void leaf(int i) { reached = i; }
};

// Step 1 in scalar T with the leaves of the three trees.
template <class T>
struct Step1Path {
  otg::type4::DofStep1<T> r;
  LeafProbe a, b, c;
};

template <class T>
Step1Path<T> step1_path(const DofProblem<T>& q) {
  Step1Path<T> p;
  p.r = otg::type4::step1(otg::type4::GeneratedTrees{}, q, p.a, p.b, p.c);
  return p;
}

inline DofProblem<Big> big_problem(const Draw& d, const Big& pt, const Big& v, const Big& vt) {
  return {Big(d.p), v, Big(d.a), pt, vt, Big(d.vmax), Big(d.amax), Big(d.jmax)};
}
inline DofProblem<Big> big_problem(const Draw& d) { return big_problem(d, Big(d.pt), Big(d.v), Big(d.vt)); }

struct PrecisionStats {
  std::uint64_t decisions_differ = 0;  // another leaf, profile or interval presence (or status)
  double max_time_difference = 0;      // over the cases with the same decisions, within time_tol
  std::uint64_t sensitive = 0;         // same decisions, difference above time_tol, but backward
                                       // stable (within the Big results at pt -+ s)
  double max_sensitive_difference = 0; // the largest difference of those
  // the same two, each difference divided by its own tolerance time_tol(t) (1e-9 (1 + t)): an
  // absolute difference says little where t ranges over 1e-9 .. 1e37 s in the whole domain
  double max_time_ratio = 0;            // <= 1
  double max_sensitive_ratio = 0;       // > 1
};

// Where the two paths' times differ beyond the nearby problems' range, the double path's claims
// per duration against the cpp_bin_float_50 path's, by the fixed-duration oracle at the position
// slack (claims_within_slack, type4_checks.hpp): at a coordinate far beyond the motion the
// double path's positions round by an ulp of the coordinate after each phase, and where the hole
// is shallower than the slack its end moves far within that rounding (at p = 10435 with a motion
// of 2.3e-9 m, t_end 0.011670 s in double and 0.011553 s in cpp_bin_float_50, the target within
// the slack of the reachable positions between them). "" if so, else where not.
inline std::string claims_hold(const Draw& d, const otg::type4::DofStep1<double>& r,
                               const otg::type4::DofStep1<Big>& y) {
  Ref x;
  x.ok = true;
  x.t_min = static_cast<double>(y.t_min);
  x.has_interval = y.has_interval;
  x.t_begin = static_cast<double>(y.t_begin);
  x.t_end = static_cast<double>(y.t_end);
  return claims_within_slack(d, r, x);
}

// The same generated trees in double and in cpp_bin_float_50 (step1() in both scalars). A
// decision taken differently is counted (a double rounding on a boundary), not failed; with the
// same decisions every time must agree within time_tol, or (a time that is a square or cube root
// of the input, see above) lie within time_tol of the range of the cpp_bin_float_50 results on
// the problem and the nearby problems of the oracle comparison (nearby_problems: pt -+ s and the
// switching surfaces within the position and velocity slacks), or hold per duration
// (claims_hold). The double path failing where cpp_bin_float_50 succeeds is a failure.
inline Failure check_precision(const Draw& d, PrecisionStats& stats) {
  const auto x = step1_path(problem(d));
  const auto y = step1_path(big_problem(d));
  if (x.r.status != Status::ok && y.r.status == Status::ok)
    return message("[incomplete] the double path failed (", status_name(x.r.status),
                   "), cpp_bin_float_50 succeeded");
  if (x.r.status != y.r.status || x.a.reached != y.a.reached || x.b.reached != y.b.reached ||
      x.c.reached != y.c.reached || x.r.profile_min != y.r.profile_min ||
      x.r.profile_begin != y.r.profile_begin || x.r.profile_end != y.r.profile_end ||
      x.r.has_interval != y.r.has_interval) {
    ++stats.decisions_differ;
    return {};
  }
  if (x.r.status != Status::ok) return {};  // both failed: check_step1 reports it
  const int n = x.r.has_interval ? 3 : 1;
  auto times = [](const auto& r) {
    return std::array<double, 3>{static_cast<double>(r.t_min), static_cast<double>(r.t_begin),
                                 static_cast<double>(r.t_end)};
  };
  const auto td = times(x.r), tb = times(y.r);
  bool sensitive = false;
  for (int k = 0; k < n; ++k) {
    // each time against its own tolerance and slack: t_end may be 1e11 times t_min
    const double tol = time_tol(td[k]), diff = std::fabs(td[k] - tb[k]);
    if (diff <= tol) {
      stats.max_time_difference = std::fmax(stats.max_time_difference, diff);
      stats.max_time_ratio = std::fmax(stats.max_time_ratio, diff / tol);
      continue;
    }
    const double s = position_slack(d, td[k]);
    double lo = tb[k], hi = lo;
    for (const auto& n : nearby_problems<Big>(d, s)) {
      const auto z = step1_path(big_problem(d, n.pt, n.v0, n.vt));
      if (z.r.status != Status::ok || (k > 0 && !z.r.has_interval)) continue;
      lo = std::fmin(lo, times(z.r)[k]);
      hi = std::fmax(hi, times(z.r)[k]);
    }
    if (!(lo - tol <= td[k] && td[k] <= hi + tol)) {
      const std::string per_duration = claims_hold(d, x.r, y.r);
      if (!per_duration.empty())
        return message(diff <= loose_time_tol(td[k]) ? "[imprecise] " : "[wrong] ",
                       k == 0 ? "t_min" : k == 1 ? "t_begin" : "t_end", ": double ", td[k],
                       " vs cpp_bin_float_50 ", tb[k], " (range at the nearby problems, pt -+ ", s, ": ", lo,
                       " .. ", hi, "), tol ", tol, "; per duration: ", per_duration);
    }
    sensitive = true;
    stats.max_sensitive_difference = std::fmax(stats.max_sensitive_difference, diff);
    stats.max_sensitive_ratio = std::fmax(stats.max_sensitive_ratio, diff / tol);
  }
  stats.sensitive += sensitive;
  return {};
}

}  // namespace otg::verify::type4
