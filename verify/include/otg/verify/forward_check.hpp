// The segments of one DOF's trajectory as data (the contract of
// runtime/include/otg/dof_trajectory.hpp), checked by integrating every segment in long double
// from its own start (p, v, a) for its own `duration` with its jerk, independently of at() and of
// the absolute start times t0.
//
// forward_check checks
//  - every segment's data: finite, duration >= 0, |j| <= jmax;
//  - the joints: segment 0 starts at the initial state, segment k + 1 where segment k ends (p,
//    v; a too for Type IV, where a is continuous; Type II segments have j = 0 and their
//    accelerations, the controls, jump between segments), the last one ends at the target (pt,
//    vt; a = 0 for Type IV); segment k starts at t0 = the sum of the durations before it, and
//    the durations add up to `duration`;
//  - the limits: |a| <= amax and |v| <= vmax throughout every segment (v also at its extremum,
//    where a changes sign) from the first segment that starts inside them on: the brake that
//    brings an initial state outside the limits back (|v| > vmax, |a| > amax, or a velocity
//    beyond vmax once a is brought to 0) starts outside by definition. The Type II controls keep
//    |a| <= amax on every segment.
// The joints are those of segment-wise integration, not of one integration carried from the
// initial state through all segments: a double start state (and the cruise that runs at the
// junction velocity, not at the rounded end of the half before it) differs from the exact end of
// the segment before by a rounding, which a long cruise multiplies by its duration (a velocity
// rounding of 1.3e-11 over a cruise of 7.4e5 s: 1e-5 in position, 3.6e-9 of that motion's path).
//
// Tolerances scale with the motion itself, not with ratios of its limits:
//  position      1e-9 max(|p|, |pt|, path length travelled, the integral of |v|) + 4 ulps of
//                max(|p|, |pt|);
//  velocity      1e-9 the largest |v| the motion passes;
//  acceleration  1e-9 the largest |a| it passes (Type IV);
//  limits        violated by at most 1e-9 relative;
//  the end       the same, or the family's precision contract for the final state if that is
//                larger (`EndContract`, the tolerance the family's own checks hold the end to:
//                Type II's eps_p counts the stopping distances of v and vt, which a motion that
//                does not stop, e.g. a cruise of a few ulps at vmax, does not travel);
//  time          the rounding of the absolute times: (count + 2) ulps of the duration, one
//                rounding per start time and per retiming.
// Needs the runtime only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include <otg/dof_trajectory.hpp>
#include <otg/problem.hpp>
#include <otg/verify/message.hpp>

namespace otg::verify {

inline constexpr double kForwardRel = 1e-9;

namespace forward_detail {

using Wide = long double;

struct Wstate {
  Wide p{}, v{}, a{};
};

// The motion of one segment of jerk j for tau from the state x (eq. 5).
inline Wstate advance(const Wstate& x, Wide j, Wide tau) {
  return {x.p + tau * (x.v + tau * (x.a / 2 + tau * j / 6)), x.v + tau * (x.a + tau * j / 2), x.a + tau * j};
}

// The roots of v(tau) = v + a tau + j tau^2 / 2 strictly inside (0, d), ascending; their count.
inline int velocity_roots(const Wstate& x, Wide j, Wide d, Wide out[2]) {
  Wide r[2];
  int n = 0;
  if (j == 0) {
    if (x.a != 0) r[n++] = -x.v / x.a;
  } else {
    const Wide disc = x.a * x.a - 2 * j * x.v;
    if (disc >= 0) {
      const Wide s = std::sqrt(disc);
      const Wide q = -(x.a + (x.a < 0 ? -s : s)) / 2;  // the larger-magnitude root pair form
      if (q != 0) {
        r[n++] = q / (j / 2);
        r[n++] = x.v / q;
      } else {
        r[n++] = 0;  // v = a = 0: the double root at 0
      }
    }
  }
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (r[i] > 0 && r[i] < d) out[m++] = r[i];
  if (m == 2 && out[1] < out[0]) std::swap(out[0], out[1]);
  return m;
}

// The integral of |v| over the segment: its displacement summed by pieces between the roots of v.
inline Wide path_length(const Wstate& x, Wide j, Wide d) {
  Wide cuts[4] = {0};
  Wide roots[2];
  const int n = velocity_roots(x, j, d, roots);
  for (int i = 0; i < n; ++i) cuts[1 + i] = roots[i];
  cuts[n + 1] = d;
  auto shift = [&](Wide tau) { return tau * (x.v + tau * (x.a / 2 + tau * j / 6)); };
  Wide len = 0;
  for (int i = 0; i <= n; ++i) len += std::fabs(shift(cuts[i + 1]) - shift(cuts[i]));
  return len;
}

// The largest |v| over the segment: its ends and, where a passes 0 inside, the extremum.
inline Wide velocity_peak(const Wstate& x, const Wstate& e, Wide j, Wide d) {
  Wide peak = std::max(std::fabs(x.v), std::fabs(e.v));
  if (j != 0) {
    const Wide tau = -x.a / j;
    if (tau > 0 && tau < d) peak = std::max(peak, std::fabs(advance(x, j, tau).v));
  }
  return peak;
}

// No brake needed from x: |a| <= amax, |v| <= vmax and the velocity where a is brought to 0 with
// the full jerk, v + a |a| / (2 jmax), within vmax (all relative kForwardRel).
inline bool inside_limits(const Wstate& x, double vmax, double amax, double jmax) {
  const Wide lim_v = Wide(vmax) * (1 + Wide(kForwardRel)), lim_a = Wide(amax) * (1 + Wide(kForwardRel));
  const Wide vstop = std::isinf(jmax) ? x.v : x.v + x.a * std::fabs(x.a) / (2 * Wide(jmax));
  const bool a_ok = std::isinf(jmax) || std::fabs(x.a) <= lim_a;  // Type II: a is the control
  return a_ok && std::fabs(x.v) <= lim_v && std::fabs(vstop) <= lim_v;
}

}  // namespace forward_detail

// The family's precision contract for the final state (position, velocity), in the caller's
// units: the end may miss the target by the larger of this and the motion tolerances above.
struct EndContract {
  double p = 0, v = 0;
};

// The tolerances above of the motion `tr` from `start` to (pt, vt) (its path, largest |v| and
// |a| integrated in long double), in the caller's units.
struct MotionTol {
  double p = 0, v = 0, a = 0;
};

inline MotionTol motion_tolerances(const MotionState<double>& start, double pt, double vt, bool type2,
                                   const DofTrajectory<double>& tr) {
  using namespace forward_detail;
  using std::fabs;
  Wide path = 0, v_peak = std::max(fabs(Wide(start.v)), fabs(Wide(vt))), a_peak = type2 ? Wide(0) : fabs(Wide(start.a));
  for (int k = 0; k < tr.count && k < kMaxSegments; ++k) {
    const Segment<double>& s = tr.segments[static_cast<std::size_t>(k)];
    const Wstate x{s.p, s.v, s.a};
    const Wide d = s.duration, j = s.j;
    const Wstate e = advance(x, j, d);
    path += path_length(x, j, d);
    v_peak = std::max(v_peak, velocity_peak(x, e, j, d));
    a_peak = std::max({a_peak, fabs(x.a), fabs(e.a)});
  }
  const Wide p_scale = std::max(fabs(Wide(start.p)), fabs(Wide(pt)));
  // (plus min / eps of double, 1e-292, as the runtime's end check, end_check.hpp: a DOF at rest
  // may carry subnormal rounding, 1e-315, which no scale of the motion, 0, covers, and magnitudes
  // that close to the subnormal range lose their relative precision in every product)
  const Wide tiny = Wide(std::numeric_limits<double>::min() / std::numeric_limits<double>::epsilon());
  const Wide tol_p = Wide(kForwardRel) * std::max(p_scale, path) +
                     4 * Wide(std::numeric_limits<double>::epsilon()) * p_scale + tiny;
  return {static_cast<double>(tol_p), static_cast<double>(Wide(kForwardRel) * v_peak + tiny),
          static_cast<double>(Wide(kForwardRel) * a_peak + tiny)};
}

// at(t) evaluates the segments after the last cruise backward from the end state (the target,
// dof_trajectory.hpp), the others forward from their own starts: the two differ by the joints'
// misses (each within the tolerances above) carried from the end to t, at most m (p + v dt + a
// dt^2 / 2) for m joints (the end among them) at most dt = duration - t later.
inline MotionTol carried_to(const MotionTol& tol, int joints, double dt) {
  const double m = joints;
  return {m * (tol.p + tol.v * dt + tol.a * dt * dt / 2), m * (tol.v + tol.a * dt), m * tol.a};
}

// The forward-integration check of `tr` for the initial state `start`, the limits vmax, amax,
// jmax (jmax = +inf: Type II) and the target (pt, vt). "" when all holds, else the first
// violation, naming the segment and the quantity.
inline std::string forward_check(const MotionState<double>& start, double vmax, double amax, double jmax,
                                 double pt, double vt, const DofTrajectory<double>& tr,
                                 const EndContract& contract = {}) {
  using namespace forward_detail;
  using std::fabs;
  const bool type2 = std::isinf(jmax);
  const int n = tr.count;
  if (n < 0 || n > kMaxSegments) return message("segment count ", n, " outside [0, ", kMaxSegments, "]");
  if (!std::isfinite(tr.duration) || tr.duration < 0) return message("duration ", tr.duration);

  // Pass 1: every segment integrated from its own start for its duration (Type II: with its
  // acceleration, the control), and the scales of the motion.
  Wstate from[kMaxSegments];     // segment k's own start
  Wstate reached[kMaxSegments + 1];  // reached[0]: the initial state; reached[k + 1]: segment k's end
  Wide t_before[kMaxSegments + 1];   // the sum of the durations before segment k
  reached[0] = {start.p, start.v, type2 ? Wide(0) : Wide(start.a)};
  Wide sum = 0;
  for (int k = 0; k < n; ++k) {
    const Segment<double>& s = tr.segments[static_cast<std::size_t>(k)];
    if (!std::isfinite(s.t0) || !std::isfinite(s.p) || !std::isfinite(s.v) || !std::isfinite(s.a) ||
        !std::isfinite(s.j) || !std::isfinite(s.duration))
      return message("segment ", k, ": not finite (t0 ", s.t0, ", p ", s.p, ", v ", s.v, ", a ", s.a, ", j ", s.j,
                     ", duration ", s.duration, ")");
    if (s.duration < 0) return message("segment ", k, ": duration ", s.duration, " < 0");
    if (!(fabs(s.j) <= jmax * (1 + kForwardRel)))
      return message("segment ", k, ": |j| = ", fabs(s.j), " > jmax = ", jmax);
    t_before[k] = sum;
    const Wstate x{s.p, s.v, s.a};
    const Wide d = s.duration, j = s.j;
    const Wstate e = advance(x, j, d);
    from[k] = x;
    reached[k + 1] = e;
    sum += d;
  }
  t_before[n] = sum;

  const MotionTol mt = motion_tolerances(start, pt, vt, type2, tr);
  const Wide tol_p = mt.p, tol_v = mt.v, tol_a = mt.a;
  const Wide tol_t = Wide(n + 2) * Wide(std::numeric_limits<double>::epsilon()) *
                     std::max(Wide(tr.duration), sum);
  const Wide lim_v = Wide(vmax) * (1 + Wide(kForwardRel)), lim_a = Wide(amax) * (1 + Wide(kForwardRel));

  // Pass 2: the joints (the state reached before segment k is its start; after the last one, the
  // target) and the limits.
  auto joint = [&](int k, const Wstate& at, const Wstate& want) -> std::string {
    const std::string who = k < n ? message("segment ", k, ": starts at") : std::string("end: target");
    const Wide tp = k < n ? tol_p : std::max(tol_p, Wide(contract.p));
    const Wide tv = k < n ? tol_v : std::max(tol_v, Wide(contract.v));
    if (fabs(want.p - at.p) > tp)
      return message(who, " p = ", static_cast<double>(want.p), ", integrated ", static_cast<double>(at.p), " (tol ",
                     static_cast<double>(tp), ")");
    if (fabs(want.v - at.v) > tv)
      return message(who, " v = ", static_cast<double>(want.v), ", integrated ", static_cast<double>(at.v), " (tol ",
                     static_cast<double>(tv), ")");
    if (!type2 && fabs(want.a - at.a) > tol_a)
      return message(who, " a = ", static_cast<double>(want.a), ", integrated ", static_cast<double>(at.a), " (tol ",
                     static_cast<double>(tol_a), ")");
    return "";
  };
  bool checked = false;  // the limits hold from the first segment that starts inside them on
  for (int k = 0; k < n; ++k) {
    const Segment<double>& s = tr.segments[static_cast<std::size_t>(k)];
    if (auto m = joint(k, reached[k], from[k]); !m.empty()) return m;
    if (fabs(s.t0 - t_before[k]) > tol_t)
      return message("segment ", k, ": starts at t0 = ", s.t0, ", the durations before it add up to ",
                     static_cast<double>(t_before[k]), " (tol ", static_cast<double>(tol_t), ")");
    if (type2 && !(fabs(s.a) <= lim_a)) return message("segment ", k, ": |a| = ", fabs(s.a), " > amax = ", amax);
    checked = checked || inside_limits(from[k], vmax, amax, jmax);
    if (!checked) continue;
    const Wstate& x = from[k];
    const Wstate& e = reached[k + 1];
    const Wide a_top = std::max(fabs(x.a), fabs(e.a));
    if (!(a_top <= lim_a))
      return message("segment ", k, ": |a| = ", static_cast<double>(a_top), " > amax = ", amax);
    const Wide v_top = velocity_peak(x, e, s.j, s.duration);
    if (!(v_top <= lim_v))
      return message("segment ", k, ": |v| = ", static_cast<double>(v_top), " > vmax = ", vmax);
  }
  if (auto m = joint(n, reached[n], {pt, vt, 0}); !m.empty()) return m;
  if (fabs(sum - Wide(tr.duration)) > tol_t)
    return message("the durations add up to ", static_cast<double>(sum), ", not duration = ", tr.duration, " (tol ",
                   static_cast<double>(tol_t), ")");
  return "";
}

inline std::string forward_check(const DofProblem<double>& q, const DofTrajectory<double>& tr,
                                 const EndContract& contract = {}) {
  return forward_check({q.p, q.v, q.a}, q.vmax, q.amax, q.jmax, q.pt, q.vt, tr, contract);
}

}  // namespace otg::verify
