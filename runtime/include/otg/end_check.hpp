// The end of a DOF's trajectory held to a tolerance of the motion itself (README "Tolerances and
// numeric range"): the last segment, integrated for its own duration, ends at the target within
//   position      kMotionRel max(|p|, |pt|, the path travelled, the integral of |v|)
//                 + 2 ulps of max(|p|, |pt|) (the rounding of that integration itself),
//   velocity      kMotionRel the largest |v| the motion passes,
//   acceleration  kMotionRel the largest |a| it passes (Type IV; Type II's a is a control),
// each also within floor_of<T>() = min / eps (1e-292 in double): magnitudes that close to the
// subnormal range lose their relative precision in every product. The verifier holds the same
// end, integrated in long double, to the same tolerances with 4 ulps (forward_check.hpp).
// A solver's own precision is relative to its DOF's units (units.hpp), which follow the state's
// limit ratios (e.g. a stopping distance of 1e20 m); where the motion planned is far smaller than
// that unit, the solver's precision is coarser than the motion, and this check is what refuses a
// trajectory that misses its target by more than the motion's own tolerance.
#pragma once

#include <cmath>
#include <limits>

#include <otg/dof_trajectory.hpp>

namespace otg {

inline constexpr double kMotionRel = 1e-9;

namespace detail {

// The absolute floor of every tolerance here.
template <class T>
T floor_of() noexcept {
  return std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon();
}

// The path (the integral of |v|) and the largest |v| and |a| of a motion.
template <class T>
struct SegmentScales {
  T path{}, speed{}, accel{};
};

// Those of one segment. v(tau) is monotone on each side of tau_x = -a / j (the extremum of v); on
// a monotone piece whose end velocities differ in sign, the root of v splits the piece, and the
// path is the sum of |displacement| over the pieces.
template <class T>
SegmentScales<T> scales_of(const Segment<T>& s) noexcept {
  using std::abs;
  using std::sqrt;
  T cuts[3] = {T(0), s.duration, s.duration};
  int n = 2;  // cuts[0..n)
  if (s.j != T(0)) {
    const T tau_x = -s.a / s.j;
    if (tau_x > T(0) && tau_x < s.duration) {
      cuts[1] = tau_x;
      n = 3;
    }
  }
  SegmentScales<T> r;
  for (int i = 0; i + 1 < n; ++i) {
    const T x0 = cuts[i], x1 = cuts[i + 1];
    const MotionState<T> e0 = s.at_local(x0), e1 = s.at_local(x1);
    r.speed = abs(e0.v) > r.speed ? T(abs(e0.v)) : r.speed;
    r.speed = abs(e1.v) > r.speed ? T(abs(e1.v)) : r.speed;
    r.accel = abs(e0.a) > r.accel ? T(abs(e0.a)) : r.accel;
    r.accel = abs(e1.a) > r.accel ? T(abs(e1.a)) : r.accel;
    if ((e0.v < T(0)) != (e1.v < T(0)) && e0.v != T(0) && e1.v != T(0)) {
      // the root of v inside (x0, x1): of v + a tau (j = 0) or of the quadratic
      T root;
      if (s.j == T(0)) {
        root = -s.v / s.a;
      } else {
        const T disc = s.a * s.a - T(2) * s.j * s.v;
        const T w = sqrt(disc > T(0) ? disc : T(0));
        const T r1 = (-s.a + w) / s.j, r2 = (-s.a - w) / s.j;
        root = r1 > x0 && r1 < x1 ? r1 : r2;
      }
      root = root < x0 ? x0 : (root > x1 ? x1 : root);
      const T pr = s.at_local(root).p;
      r.path += abs(pr - e0.p) + abs(e1.p - pr);
    } else {
      r.path += abs(e1.p - e0.p);
    }
  }
  return r;
}

}  // namespace detail

// Scales below which the motion counts as having them (caller units): 0 for a calculation from
// a state of its own; for a state fed back in the online loop (Replanning::every_cycle), the
// scales of the motion it continues (the chain's units, units.hpp), whose rounding it carries as
// the rest of the motion shrinks to nothing.
template <class T>
struct MotionFloor {
  T length{}, speed{}, accel{};
};

// The path, largest |v| and largest |a| of the whole trajectory, whose last segment ends at
// `end`. Segment k ends where segment k + 1 starts (to rounding, which a scale may carry): where
// v keeps its sign over a segment and has no extremum well inside it (a reaching 0 there, not
// only at an end up to rounding), the segment's path is the difference of its ends and its
// largest |v| and |a| are at its ends; only the others are integrated (scales_of above).
template <class T>
detail::SegmentScales<T> scales_of(const DofTrajectory<T>& tr, const MotionState<T>& end) noexcept {
  using std::abs;
  detail::SegmentScales<T> r;
  const T inside = T(1) - T(1024) * std::numeric_limits<T>::epsilon();
  for (int i = 0; i < tr.count; ++i) {
    const Segment<T>& s = tr.segments[static_cast<std::size_t>(i)];
    const bool last = i + 1 == tr.count;
    const T p1 = last ? end.p : tr.segments[static_cast<std::size_t>(i + 1)].p;
    const T v1 = last ? end.v : tr.segments[static_cast<std::size_t>(i + 1)].v;
    const bool turns = s.a * s.j < T(0) && abs(s.a) < abs(s.j) * s.duration * inside;
    const bool crosses = (s.v < T(0)) != (v1 < T(0)) && s.v != T(0) && v1 != T(0);
    if (turns || crosses) {
      const detail::SegmentScales<T> m = detail::scales_of(s);
      r.path += m.path;
      r.speed = m.speed > r.speed ? m.speed : r.speed;
      r.accel = m.accel > r.accel ? m.accel : r.accel;
      continue;
    }
    // the segment's own end acceleration (Type II accelerations jump between segments)
    const T a0 = abs(s.a), a1 = abs(s.a + s.j * s.duration);
    const T v_peak = abs(s.v) > abs(v1) ? T(abs(s.v)) : T(abs(v1));
    r.speed = v_peak > r.speed ? v_peak : r.speed;
    r.accel = a0 > r.accel ? a0 : r.accel;
    r.accel = a1 > r.accel ? a1 : r.accel;
    r.path += abs(T(p1 - s.p));
  }
  return r;
}

// True when `tr` ends at (pt, vt, 0) within the motion's tolerance above; `jerk_limited`: Type IV
// (the end acceleration 0 is checked too). `start` is the initial state, where a trajectory
// without segments ends (a DOF that Step 1 takes for on its target).
template <class T>
bool ends_within_motion(const DofTrajectory<T>& tr, const MotionState<T>& start, const T& pt, const T& vt,
                        bool jerk_limited, const MotionFloor<T>& at_least = {}) noexcept {
  using std::abs;
  const Segment<T> none{T(0), start.p, start.v, start.a, T(0), T(0)};
  const Segment<T>& last = tr.count > 0 ? tr.segments[static_cast<std::size_t>(tr.count - 1)] : none;
  const MotionState<T> e = last.at_local(last.duration);
  const T coord = abs(start.p) > abs(pt) ? T(abs(start.p)) : T(abs(pt));
  const T rel = T(kMotionRel), floor = detail::floor_of<T>();
  const T p_miss = abs(e.p - pt), v_miss = abs(e.v - vt), a_miss = jerk_limited ? T(abs(e.a)) : T(0);
  auto holds = [&](const T& path, const T& speed, const T& accel) {
    const T p_tol = rel * (coord > path ? coord : path) + T(2) * std::numeric_limits<T>::epsilon() * coord + floor;
    return p_miss <= p_tol && v_miss <= rel * speed + floor && a_miss <= rel * accel + floor;
  };
  // lower bounds of the scales first (the path is at least the distance, the speed and |a| at
  // least those at the ends and at the last segment's start): what holds with them holds
  T speed = abs(vt) > abs(start.v) ? T(abs(vt)) : T(abs(start.v));
  speed = abs(last.v) > speed ? T(abs(last.v)) : speed;
  speed = at_least.speed > speed ? at_least.speed : speed;
  T accel = abs(start.a) > abs(last.a) ? T(abs(start.a)) : T(abs(last.a));
  accel = at_least.accel > accel ? at_least.accel : accel;
  const T dist = abs(T(pt - start.p));
  if (holds(at_least.length > dist ? at_least.length : dist, speed, accel)) return true;
  const detail::SegmentScales<T> m = scales_of(tr, e);
  return holds(at_least.length > m.path ? at_least.length : m.path, m.speed > speed ? m.speed : speed,
               m.accel > accel ? m.accel : accel);
}

}  // namespace otg
