// Type II, Step 2: the profile named by a leaf of tree 2 for the time c.t left until t_sync
// (cf. eq. 51-64, one order lower). Every Step 2 profile is "change to a cruise velocity vc,
// cruise, change to vt"; its distance is a polynomial of degree <= 2 in vc, solved in the
// numerically stable form. The phases are applied to the context, which emits the segments, and
// the final state is checked against the precision contract (numeric.hpp).
#pragma once

#include <otg/generated/type2/profiles.hpp>
#include <otg/numeric.hpp>
#include <otg/type2/context.hpp>

namespace otg::type2 {

namespace detail {

// Root of x^2 + b x + c = 0: the larger one when `larger`, else the smaller; avoids cancellation.
// A discriminant that is negative within `tol` is taken as 0 (the tangent case at t_begin/t_end).
template <class T>
inline bool quadratic_root(const T& b, const T& c, bool larger, const T& tol, T& x) {
  using std::sqrt;
  T disc = b * b - 4 * c;
  if (!num::clamp_nonnegative(disc, tol)) return false;
  if (disc == T(0)) {  // double root (possibly by clamping, where c / q would not be a root)
    x = -b / 2;
    return true;
  }
  const T r = sqrt(disc);
  // q is the root of larger magnitude; c / q is the other one
  const T q = b < T(0) ? T((-b + r) / 2) : T((-b - r) / 2);
  const T other = q == T(0) ? T(0) : T(c / q);
  const T hi = q < other ? other : q;
  const T lo = q < other ? q : other;
  x = larger ? hi : lo;
  return true;
}

// Apply "change to vc with |a| = amax, cruise for the rest of c.t, change to vt", then check
// that the target is reached (precision contract).
template <class T>
inline bool apply_cruise_profile(Context<T>& c, const T& vc) {
  using std::abs;
  T t1 = abs(vc - c.v) / c.amax;
  T t2 = abs(c.vt - vc) / c.amax;
  T tc = c.t - t1 - t2;
  if (!num::clamp_nonnegative(tc, num::loose_tol(T(c.t + t1 + t2)))) return false;
  // a cruise clamped from below 0: take the excess from the longer phase, so that the profile
  // ends exactly at t_sync (the final check below bounds the effect on the end state)
  const T excess = t1 + t2 - c.t;
  if (tc == T(0) && excess > T(0)) {
    T& longer = t1 < t2 ? t2 : t1;
    longer = longer > excess ? T(longer - excess) : T(0);
  }
  const T u1 = vc < c.v ? T(-c.amax) : T(c.amax);
  const T u2 = c.vt < vc ? T(-c.amax) : T(c.amax);
  // scales of the contract: positions and distances, velocities and velocity changes
  const T p_scale = abs(c.p) + abs(c.pt) + (abs(c.v) + abs(c.vt) + c.vmax) * c.t;
  const T v_scale = c.vmax + abs(c.v) + abs(c.vt) + c.amax * c.t;
  if (!(c.phase(u1, t1) && c.phase(T(0), tc) && c.phase(u2, t2))) return false;
  return abs(c.p - c.pt) <= num::precision(p_scale) && abs(c.v - c.vt) <= num::precision(v_scale);
}

}  // namespace detail

// PosZeroPos (v <= vt): vc in [v, vt]; the distance is linear in vc:
//   pt - p = (vt^2 - v^2) / (2 amax) + vc * tau,  tau = t - (vt - v) / amax.
template <class T>
bool solve_pos_zero_pos(Context<T>& c) {
  using std::abs;
  const T vtol = num::loose_tol(T(c.vmax + abs(c.v) + abs(c.vt)));
  T tau = c.t - (c.vt - c.v) / c.amax;
  if (!num::clamp_nonnegative(tau, num::loose_tol(c.t))) return false;
  T vc = c.v;
  if (tau > T(0)) vc = (c.pt - c.p - (c.vt * c.vt - c.v * c.v) / (2 * c.amax)) / tau;
  // for a short cruise vc is ill-determined (a rounding of the distance over tau), but so is
  // its effect on the position: allow what moves the end by the position precision
  const T p_prec = num::precision(T(abs(c.p) + abs(c.pt) + (abs(c.v) + abs(c.vt)) * c.t));
  const T vc_tol = tau > T(0) ? T(vtol + p_prec / tau) : vtol;
  if (!(tau > T(0)) || !num::clamp_into(vc, c.v, c.vt, vc_tol)) {
    if (!(tau > T(0))) vc = c.v;
    else return false;
  }
  return detail::apply_cruise_profile(c, vc);
}

// PosZeroNeg (vc >= vt >= v) and NegZeroPos (vc <= v <= vt): with tc = t - t1 - t2 the distance
//   up:   -vc^2/amax + vc (t + (v + vt)/amax) - (v^2 + vt^2)/(2 amax)
//   down: +vc^2/amax + vc (t - (v + vt)/amax) + (v^2 + vt^2)/(2 amax)
// equals pt - p. On the valid range (tc >= 0) the distance is monotone in vc, so exactly one root
// qualifies: the smaller one going up, the larger one going down. No real root means t lies in
// an inoperative interval (a hole, eq. 29).
template <class T>
bool solve_cruise_beyond(Context<T>& c, bool up) {
  using std::abs;
  const T A = c.amax;
  const T dp = c.pt - c.p;
  const T sum2 = (c.v * c.v + c.vt * c.vt) / 2;
  const T vscale = c.vmax + abs(c.v) + abs(c.vt) + A * c.t;
  const T vtol = num::loose_tol(vscale);
  // monic form x^2 + b x + k = 0
  const T b = up ? T(-(A * c.t + c.v + c.vt)) : T(A * c.t - c.v - c.vt);
  const T k = up ? T(sum2 + A * dp) : T(sum2 - A * dp);
  T vc;
  const T disc_scale = b * b + 4 * abs(k);
  if (!detail::quadratic_root(b, k, !up, num::loose_tol(disc_scale), vc)) return false;
  // near a double root the rounding of the discriminant moves vc by its square root
  using std::sqrt;
  const T vc_tol = vtol + sqrt(T(num::tol(disc_scale) * disc_scale));
  const bool ok = up ? num::clamp_into(vc, c.vt, c.vmax, vc_tol)
                     : num::clamp_into(vc, T(-c.vmax), c.v, vc_tol);
  return ok && detail::apply_cruise_profile(c, vc);
}

// Apply profile `prof` for the time c.t; false when it has no solution there.
template <class T>
bool solve_profile(Profile prof, Context<T>& c) {
  switch (prof) {
    case Profile::PosZeroPos: return solve_pos_zero_pos(c);
    case Profile::PosZeroNeg: return solve_cruise_beyond(c, true);
    case Profile::NegZeroPos: return solve_cruise_beyond(c, false);
    default: return false;  // not a Step 2 profile of Type II
  }
}

}  // namespace otg::type2
