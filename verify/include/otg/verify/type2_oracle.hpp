// Independent oracle for Type II (written apart from trees/type2 and runtime/otg/type2).
//
// It knows nothing of decision trees. It rests on two facts:
//  1. Feasibility of a duration T is decided exactly by reachability: the double integrator with
//     |a| <= amax, |v| <= vmax is linear with convex constraints, so the positions reachable at T
//     with final velocity vt form an interval [d_min(T), d_max(T)]. Every reachable position is
//     reached by "change to a velocity vc, hold it, change to vt" (vc in an interval), whose
//     distance is a continuous, piecewise quadratic function of vc; its extremes over the valid
//     vc are found at the ends of that interval, at the break points v, vt and at the vertices.
//  2. Every boundary of the feasible set of durations is the duration of one of finitely many
//     extreme profiles, all enumerated here (every sign pattern, every root).
// t_min is the smallest feasible candidate; an inoperative interval is a maximal run of
// infeasible durations between two candidates, found by testing midpoints.
//
// Convention shared with the runtime (README "States outside the limits"): a velocity beyond
// +-vmax is first brought to the limit with full acceleration; that time is part of every
// duration.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace otg::verify::type2 {

template <class T>
struct OracleProblem {
  T p, v, pt, vt, vmax, amax;
};

template <class T>
struct OracleResult {
  T t_min{};
  bool has_interval = false;
  T t_begin{}, t_end{};
  int intervals = 0;  // number of inoperative intervals found (Type II: at most 1)
};

template <class T>
class Type2Oracle {
 public:
  // tol: relative tolerance of the feasibility test (far below the double precision of the
  // runtime, far above the rounding of T).
  Type2Oracle(const OracleProblem<T>& q, const T& tol) : tol_(tol) {
    using std::abs;
    q_ = q;
    // bring the velocity inside the limits with full acceleration
    if (q_.v > q_.vmax) {
      t0_ = (q_.v - q_.vmax) / q_.amax;
      q_.p += (q_.v * q_.v - q_.vmax * q_.vmax) / (2 * q_.amax);
      q_.v = q_.vmax;
    } else if (q_.v < -q_.vmax) {
      t0_ = (-q_.vmax - q_.v) / q_.amax;
      q_.p -= (q_.v * q_.v - q_.vmax * q_.vmax) / (2 * q_.amax);
      q_.v = -q_.vmax;
    }
  }

  // The problem after the limit phase (velocity within the limits), and that phase's duration.
  const OracleProblem<T>& inside() const { return q_; }
  const T& limit_time() const { return t0_; }

  // Target positions on the two switching surfaces of the inside problem: where the direct
  // velocity change from v to vt ends, and where "come to rest, then reach vt" ends.
  T direct_surface() const {
    using std::abs;
    return q_.p + abs(q_.vt - q_.v) * (q_.vt + q_.v) / (2 * q_.amax);
  }
  T stop_surface() const {
    return q_.p + (q_.v < T(0) ? T(-1) : T(1)) * (q_.v * q_.v + q_.vt * q_.vt) / (2 * q_.amax);
  }

  // The same problem with another target position (for the backward-stability checks).
  Type2Oracle with_target(const T& pt) const {
    Type2Oracle o = *this;
    o.q_.pt = pt;
    return o;
  }

  // Is the target reachable in exactly T (T counted from the original state), with a final
  // position within `slack_p` and a final velocity within `slack_v` of the target?
  bool feasible(const T& T_total, const T& slack_p = T(0), const T& slack_v = T(0)) const {
    return feasible_inside(T(T_total - t0_), slack_p, slack_v);
  }

  OracleResult<T> solve() const {
    std::vector<T> c = candidates();
    std::sort(c.begin(), c.end());
    OracleResult<T> r;
    std::size_t first = c.size();
    for (std::size_t i = 0; i < c.size(); ++i)
      if (feasible_inside(c[i])) { first = i; break; }
    if (first == c.size()) { r.t_min = T(-1); return r; }  // cannot happen; reported by tests
    r.t_min = t0_ + c[first];
    // walk the open intervals between candidates after t_min
    bool in_gap = false;
    T gap_begin{};
    for (std::size_t i = first; i + 1 < c.size(); ++i) {
      if (!(c[i] < c[i + 1])) continue;
      const bool ok = feasible_inside(T((c[i] + c[i + 1]) / 2));
      if (!ok && !in_gap) { in_gap = true; gap_begin = c[i]; }
      if (ok && in_gap) {
        in_gap = false;
        record(r, gap_begin, c[i]);
      }
    }
    if (in_gap) record(r, gap_begin, c.back());  // closed by the last candidate
    return r;
  }

 private:
  void record(OracleResult<T>& r, const T& b, const T& e) const {
    if (r.intervals++ == 0) {
      r.has_interval = true;
      r.t_begin = t0_ + b;
      r.t_end = t0_ + e;
    }
  }

  // distance of "change v -> vc, hold vc, change vc -> vt" within T (tc may be any sign here;
  // callers keep vc inside the valid interval, where tc >= 0)
  T distance(const T& vc, const T& T_in) const {
    using std::abs;
    const T A = q_.amax;
    const T t1 = abs(vc - q_.v) / A, t2 = abs(q_.vt - vc) / A;
    const T tc = T_in - t1 - t2;
    return (q_.v + vc) / 2 * t1 + vc * tc + (vc + q_.vt) / 2 * t2;
  }

  bool feasible_inside(const T& T_in, const T& slack_p = T(0), const T& slack_v = T(0)) const {
    using std::abs;
    using std::max;
    using std::min;
    const T A = q_.amax, V = q_.vmax, v = q_.v, vt = q_.vt;
    const T dp = q_.pt - q_.p;
    // the motion's own distances: the velocities within T_in stay within |v| + |vt| + A |T_in|
    const T scale = abs(dp) + (abs(v) + abs(vt) + A * abs(T_in)) * abs(T_in);
    T Tn = T_in;
    T slack = slack_p;
    if (Tn < T(0)) {
      // ends before the limit phase does: allowed only within the velocity slack (the velocity
      // changes by amax per second there), at a cost of up to 3 vmax per second in position
      if (A * -Tn > slack_v + tol_ * scale * A) return false;
      slack += 3 * V * -Tn;
      Tn = T(0);
    }
    if (A * Tn < abs(vt - v)) {
      // too short to change the velocity: allowed only within the velocity slack, which buys the
      // missing time at the cost of up to vmax times it in position
      const T missing = (abs(vt - v) - A * Tn) / A;
      if (A * missing > slack_v + tol_ * scale * A) return false;
      Tn += missing;
      slack += V * missing;
    }
    T lo = max(T(-V), T((v + vt - A * Tn) / 2));
    T hi = min(V, T((v + vt + A * Tn) / 2));
    if (hi < lo) { const T m = (hi + lo) / 2; lo = m; hi = m; }  // empty only by rounding
    std::array<T, 4> pts{lo, hi, v, vt};
    T dmin = distance(lo, Tn), dmax = dmin;
    for (const T& x : pts) {
      if (x < lo || hi < x) continue;
      const T d = distance(x, Tn);
      dmin = min(dmin, d);
      dmax = max(dmax, d);
    }
    return dmin - tol_ * scale - slack <= dp && dp <= dmax + tol_ * scale + slack;
  }

  std::vector<T> candidates() const {
    using std::abs;
    using std::sqrt;
    const T A = q_.amax, V = q_.vmax, v = q_.v, vt = q_.vt;
    const T dp = q_.pt - q_.p;
    std::vector<T> c;
    auto add = [&](const T& t) { if (t >= T(0)) c.push_back(t); };
    add(T(0));
    add(T(abs(vt - v) / A));  // direct change
    // two phases without a hold, peak (+) or valley (-), both roots
    const T s_up = A * dp + (v * v + vt * vt) / 2;
    const T s_dn = (v * v + vt * vt) / 2 - A * dp;
    for (const T& s : {s_up, s_dn}) {
      if (s < T(0)) continue;
      const T r = sqrt(s);
      for (const T& vc : {r, T(-r)})
        if (abs(vc) <= V * (1 + tol_)) add(T((abs(vc - v) + abs(vt - vc)) / A));
    }
    // holds at +-vmax, at v and at vt
    for (const T& vc : {V, T(-V), v, vt}) {
      if (vc == T(0)) continue;
      const T t1 = abs(vc - v) / A, t2 = abs(vt - vc) / A;
      const T d_acc = (v + vc) / 2 * t1 + (vc + vt) / 2 * t2;
      add(T(t1 + t2 + (dp - d_acc) / vc));
    }
    return c;
  }

  OracleProblem<T> q_{};
  T t0_{0};
  T tol_;
};

}  // namespace otg::verify::type2
