// Numeric helpers and the precision contract of the solvers, templated on the scalar type.
//
// Precision contract: a profile returned by a solver reaches the target position within
// position_precision() and the target velocity within velocity_precision() of the target, and
// its times are exact to rounding. Inside the solvers, quantities that must be >= 0 and are
// negative by rounding are clamped to 0 when they lie within tol() (tight, a few hundred ulps)
// or, in Step 2, loose_tol() (the state fed back from the previous cycle lies on a switching
// surface only up to rounding accumulated over many cycles); the final state of every Step 2
// profile is then checked against the contract, so a loose clamp can never hide a wrong profile.
#pragma once

#include <cmath>
#include <limits>

namespace otg::num {

// The solvers of both families run in the units of their DOF (units.hpp), where the motion's
// path, speed and duration are of order 1: the floor of 1 in scale_of, tol, loose_tol and
// precision is "of order the motion" there. Code that works in the caller's units
// (synchronization) uses rounding(), which has no floor.

// Rounding tolerance relative to |x| alone (256 ulps), for quantities in the caller's units.
template <class T>
inline T rounding(const T& x) {
  using std::abs;
  return T(256) * std::numeric_limits<T>::epsilon() * T(abs(x));
}

template <class T>
inline T scale_of(const T& x) {
  using std::abs;
  return abs(x) > T(1) ? T(abs(x)) : T(1);
}

// Rounding tolerance for quantities of magnitude `scale`: 256 ulps (double: 5.7e-14 relative).
template <class T>
inline T tol(const T& scale) {
  return T(256) * std::numeric_limits<T>::epsilon() * scale_of(scale);
}

// Tolerance for the states fed back online (double: 2.2e-9 relative).
template <class T>
inline T loose_tol(const T& scale) {
  return T(10000000) * std::numeric_limits<T>::epsilon() * scale_of(scale);
}

// Precision relative to `scale` itself (double: 2.2e-13 relative), for a quantity whose every
// value is formed on that scale (Type IV velocities of a problem: vmax, |v|, |vt|, a^2 / jmax),
// so that tiny limits (vmax ~ 1e-3) keep the relative precision of ordinary ones.
template <class T>
inline T relative_precision(const T& scale) {
  using std::abs;
  return T(1000) * std::numeric_limits<T>::epsilon() * T(abs(scale));
}

// Target precision of a profile for positions / velocities of magnitude `scale`: the relative
// one, not below that of magnitude 1 (2.2e-11 at a position of 100, 2.2e-13 below 1).
template <class T>
inline T precision(const T& scale) {
  return relative_precision(scale_of(scale));
}

// Position precision of one DOF: what a state may miss a switching surface or a target by and
// still count as on it. The solvers form every distance from the difference pt - p and the
// phases' own distances, each at most the path a profile travels (units.hpp, motion_scale), so
// their rounding is relative to that path; the positions themselves add a few ulps per phase
// action. Online, fed-back states travel on a switching surface during the last phase;
// DofTrajectory::at evaluates that phase from the target backward, so their rounding does not
// accumulate there.
template <class T>
inline T position_precision(const T& p, const T& pt, const T& path) {
  using std::abs;
  return relative_precision(scale_of(path)) +
         T(64) * std::numeric_limits<T>::epsilon() * T(abs(p) + abs(pt));
}

// Time precision of a motion whose end lies within eps_p: a duration longer by dt moves the end
// by up to speed dt (speed = max(|v|, |vt|)), or, where the velocities vanish (a double root),
// by amax dt^2 / 4 (calculator.hpp, time_precision).
template <class T>
inline T time_precision(const T& eps_p, const T& speed, const T& amax) {
  using std::sqrt;
  const T at_root = T(2) * T(sqrt(T(eps_p / amax)));
  return speed * at_root > eps_p ? T(eps_p / speed) : at_root;
}

template <class T>
inline bool is_finite(const T& x) {
  using std::isfinite;
  return static_cast<bool>(isfinite(x));
}

// Clamp a value that must be >= 0 but may be slightly negative from rounding.
// Returns false when it is negative beyond the tolerance (or not finite).
template <class T>
inline bool clamp_nonnegative(T& x, const T& tolerance) {
  if (!is_finite(x)) return false;
  if (x < T(0)) {
    if (x < -tolerance) return false;
    x = T(0);
  }
  return true;
}

// Clamp x into [lo, hi] when it lies outside by at most `tolerance`; false when farther out.
template <class T>
inline bool clamp_into(T& x, const T& lo, const T& hi, const T& tolerance) {
  if (!is_finite(x) || x < lo - tolerance || x > hi + tolerance) return false;
  if (x < lo) x = lo;
  if (x > hi) x = hi;
  return true;
}

template <class T>
inline T square(const T& x) { return x * x; }

}  // namespace otg::num
