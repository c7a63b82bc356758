// The units a DOF is solved in (README "Tolerances and numeric range"): lengths in 2^len and
// times in 2^time of the caller's units, chosen from the motion itself, so that the motion's
// path and duration are of order 1 there. The solvers' rounding tolerances, stated relative to
// magnitude 1 (numeric.hpp), then mean "relative to the motion", whatever the caller's units.
//
// Both units are powers of two, so converting is exact: a problem given in units scaled by
// powers of two has the same normalized problem bit for bit, and the same trajectory. A limit
// that no profile of the problem can reach is lowered, in the normalized units, to a bound that
// is still out of reach (normalized): the trees decide the same, and the solvers' scales
// follow the motion rather than a limit ratio it does not use.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <otg/dof_trajectory.hpp>
#include <otg/problem.hpp>

namespace otg {

struct Units {
  int len = 0;   // a normalized length of 1 is 2^len caller lengths
  int time = 0;  // a normalized time of 1 is 2^time caller times
};

namespace units_detail {
// The exponent e with x = m 2^e, m in [0.5, 1) (x > 0 finite); 0 for 0, infinity or NaN.
template <class T>
int exponent_of(const T& x) {
  using std::frexp;
  using std::isfinite;
  if (!(x > T(0)) || !static_cast<bool>(isfinite(x))) return 0;
  if constexpr (std::is_same_v<T, double>) {  // a normal double: its exponent bits
    const int biased = static_cast<int>((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff);
    if (biased > 0) return biased - 1022;
  }
  int e = 0;
  (void)frexp(T(x), &e);
  return e;
}
}  // namespace units_detail

// 2^e (exact). For double by its bit pattern, in the normal range: ldexp is a library call.
template <class T>
T pow2(int e) {
  if constexpr (std::is_same_v<T, double>) {
    if (e >= -1022 && e <= 1023) return std::bit_cast<double>(std::uint64_t(e + 1023) << 52);
  }
  using std::ldexp;
  return ldexp(T(1), e);
}

// A product with a power of two rounds exactly as ldexp does: exact unless it under- or
// overflows.
template <class T>
T to_units(const T& x, int e) {
  return x * pow2<T>(-e);
}
template <class T>
T from_units(const T& x, int e) {
  return x * pow2<T>(e);
}

// The factors 2^e of length, time, velocity, acceleration and jerk of units u (sign +1: from u
// to the caller's units; -1: to u).
template <class T>
struct UnitFactors {
  T len, time, v, a, j;
  UnitFactors(const Units& u, int sign) {
    len = pow2<T>(sign * u.len);
    time = pow2<T>(sign * u.time);
    v = pow2<T>(sign * (u.len - u.time));
    a = pow2<T>(sign * (u.len - 2 * u.time));
    j = pow2<T>(sign * (u.len - 3 * u.time));
  }
};

// Time to stop from speed w (>= 0) at rest acceleration: Type II w / amax; Type IV a triangle
// of jerk 2 sqrt(w / jmax), or a trapezoid w / amax + amax / jmax once it reaches amax.
template <class T>
T stop_time(const T& w, const T& amax, const T& jmax) {
  using std::isfinite;
  using std::sqrt;
  if (!static_cast<bool>(isfinite(jmax))) return w / amax;
  return w * jmax >= amax * amax ? T(w / amax + amax / jmax) : T(2 * sqrt(T(w / jmax)));
}

// Motion scales of one DOF (caller units, homogeneous): `path` bounds the distance to the target
// plus the distances over which the current velocity (and acceleration) is taken down and the
// target velocity built up; every profile of the problem, Step 1's and Step 2's at any duration,
// travels at most a small multiple of it. `speed` is a velocity the motion reaches up to a small
// factor: the current or target speed, or the peak of a rest-to-rest motion over `path`.
template <class T>
struct MotionScale {
  T path{}, speed{};
};

template <class T>
MotionScale<T> motion_scale(const DofProblem<T>& q) {
  using std::abs;
  using std::cbrt;
  using std::isfinite;
  using std::sqrt;
  const bool jerk = static_cast<bool>(isfinite(q.jmax));
  // a current acceleration adds a^2 / (2 jmax) to the speed and takes |a| / jmax to remove
  const T w = jerk ? T(abs(q.v) + q.a * q.a / (2 * q.jmax)) : T(abs(q.v));
  const T ta = jerk ? T(abs(q.a) / q.jmax) : T(0);
  const T wt = abs(q.vt);
  MotionScale<T> m;
  m.path = abs(T(q.pt - q.p)) + w * (ta + stop_time(w, q.amax, q.jmax)) / 2 +
           wt * stop_time(wt, q.amax, q.jmax) / 2;
  // the peak speed of a rest-to-rest motion over the path: at most vmax, sqrt(amax path) and
  // (jerk) cbrt(jmax path^2). Below a path of 1e-100 the products are split into roots of their
  // factors: amax path and path^2 underflow to 0 there (a target 2e-306 from the start is a
  // motion of 1.4e-101 s, not none)
  const bool tiny = m.path < T(1e-100);
  T travel = tiny ? T(sqrt(q.amax) * sqrt(m.path)) : T(sqrt(T(q.amax * m.path)));
  if (jerk) {
    const T cp = tiny ? T(cbrt(m.path)) : T(0);
    const T by_jerk = tiny ? T(cbrt(q.jmax) * cp * cp) : T(cbrt(T(q.jmax * m.path * m.path)));
    if (by_jerk < travel) travel = by_jerk;
  }
  if (q.vmax < travel) travel = q.vmax;
  m.speed = w > wt ? w : wt;
  if (m.speed < travel) m.speed = travel;
  return m;
}

// The DOF's units: length the path, time the path over the speed (both rounded to a power of
// two), so that in them the path and the speed are of order 1. Every velocity the motion passes
// is then at most about 2, and the typical time, velocity and acceleration of the motion are at
// most its largest ones: a tolerance relative to magnitude 1 is relative to the motion.
template <class T>
Units units_of(const DofProblem<T>& q) {
  using units_detail::exponent_of;
  using std::isfinite;
  const MotionScale<T> m = motion_scale(q);
  Units u;
  // A path below 2^-1020 (9e-308, near the subnormal range) is solved in the caller's units: its
  // unit 2^len would leave the range of the factors 2^-len, and the end check's floor (min / eps
  // = 1e-292, end_check.hpp) is that of the caller's units.
  if (m.path > T(0) && !(m.path > pow2<T>(-1020))) return u;
  if (!(m.path > T(0)) || !(m.speed > T(0))) {
    // at rest at the target: no motion to scale with; the limits' own time and length (amax /
    // jmax and amax^3 / jmax^2, Type II vmax / amax and vmax^2 / amax) keep the trees' choice of
    // the (empty) profile the same in units scaled by powers of two
    const bool jerk = static_cast<bool>(isfinite(q.jmax));
    const T t = jerk ? T(q.amax / q.jmax) : T(q.vmax / q.amax);
    u.time = exponent_of(t);
    u.len = exponent_of(jerk ? T(t * t * q.amax) : T(t * q.vmax));
    return u;
  }
  u.len = exponent_of(m.path);
  u.time = exponent_of(T(m.path / m.speed));
  return u;
}

// The units to solve q in when its state continues a motion that was solved in `chain` (the
// online loop's fed-back state, Replanning::every_cycle): the chain's, as long as q's path and
// speed fit in them (q's own units are then the same or finer), else q's own. The solvers'
// tolerance floors are of order one unit; the fed-back state carries the rounding of the motion
// that produced it, on that motion's scale, and in the chain's units its decisions see that
// rounding as they saw it in the cycles before, as the motion's path shrinks to nothing.
template <class T>
Units units_for(const DofProblem<T>& q, const Units& chain) {
  const Units own = units_of(q);
  return own.len <= chain.len && own.len - own.time <= chain.len - chain.time ? chain : own;
}

// Bound of the velocities (normalized units) and factor of the accelerations that count as out
// of reach: a limit beyond is never active.
inline constexpr double kReachBound = 64;

// Bound of the velocities the profiles of a problem pass in its units (units_of, or the coarser
// ones of units_for): the speed is below 2 there, and a profile's peak is at most sqrt(2) of it
// (the current speed plus the rest-to-rest peak over the path, both within the speed). The
// precisions scale with velocities up to this, not up to a limit beyond it.
inline constexpr double kMotionSpeedBound = 4;

// q in the units u, with the limits no profile of it reaches lowered. In normalized units every
// profile's velocities stay below about 4 (twice the speed scale over twice the path), so a
// velocity limit above kReachBound is never reached; its accelerations stay below |a| and
// sqrt(jmax 16) (the largest velocity change at the jerk limit), so an acceleration limit above
// kReachBound times that is never reached. Lowered there, the trees decide the same and the
// solvers' scales follow the motion.
template <class T>
DofProblem<T> normalized(const DofProblem<T>& q, const Units& u) {
  const UnitFactors<T> f(u, -1);
  DofProblem<T> n;
  n.p = q.p * f.len;
  n.pt = q.pt * f.len;
  n.v = q.v * f.v;
  n.vt = q.vt * f.v;
  n.a = q.a * f.a;
  n.vmax = q.vmax * f.v;
  n.amax = q.amax * f.a;
  n.jmax = q.jmax * f.j;
  using std::abs;
  using std::isfinite;
  using std::sqrt;
  const T bound(kReachBound);
  if (n.vmax > bound) n.vmax = bound;
  if (static_cast<bool>(isfinite(n.jmax)) && n.amax > bound * abs(n.a)) {
    const T a_bound = bound * (abs(n.a) + 4 * sqrt(n.jmax));
    if (n.amax > a_bound) n.amax = a_bound;
  }
  return n;
}

template <class T>
DofProblem<T> normalized(const DofProblem<T>& q) {
  return normalized(q, units_of(q));
}

// Step 1's result of either family (t_min, t_begin, t_end) from the units u to the caller's
// (exact: powers of two).
template <class Step1>
Step1 step1_to_caller(Step1 r, const Units& u) {
  r.t_min = from_units(r.t_min, u.time);
  r.t_begin = from_units(r.t_begin, u.time);
  r.t_end = from_units(r.t_end, u.time);
  return r;
}

// Segments solved in units u, in the caller's units (exact: powers of two).
template <class T>
void from_units(DofTrajectory<T>& tr, const Units& u) {
  const UnitFactors<T> f(u, +1);
  for (int k = 0; k < tr.count; ++k) {
    Segment<T>& s = tr.segments[static_cast<std::size_t>(k)];
    s.t0 *= f.time;
    s.duration *= f.time;
    s.p *= f.len;
    s.v *= f.v;
    s.a *= f.a;
    s.j *= f.j;
  }
  tr.duration *= f.time;
  tr.end.p *= f.len;
  tr.end.v *= f.v;
  tr.end.a *= f.a;
}

}  // namespace otg
