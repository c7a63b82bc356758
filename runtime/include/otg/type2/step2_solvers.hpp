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

// Root of x^2 + b x + c = 0 with discriminant `disc` = b^2 - 4 c (formed by the caller without
// cancellation): the larger one when `larger`, else the smaller; avoids cancellation. A
// discriminant that is negative within `tol` is taken as 0 (the tangent case at t_begin/t_end);
// `disc` returns the discriminant used.
template <class T>
inline bool quadratic_root(const T& b, const T& c, bool larger, const T& tol, T& x, T& disc) {
  using std::sqrt;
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
  // the velocities the phases pass: their rounding is relative to these
  const T v_scale = abs(c.v) + abs(c.vt) + 2 * abs(vc);
  // the first phase ends at vc by definition: the cruise runs at vc itself, not at v + u1 t1,
  // whose rounding (relative to |v|, not to |vc|) the cruise would multiply by its duration
  if (!c.phase(u1, t1)) return false;
  c.v = vc;
  if (!(c.phase(T(0), tc) && c.phase(u2, t2))) return false;
  // a state within eps_p of a surface counts as on it, and a t_sync within the time precision of
  // t_begin as t_begin (calculator.hpp), each worth up to eps_p of the final position; eps_p
  // covers the rounding of the phases' distances (numeric.hpp)
  return abs(c.p - c.pt) <= 2 * c.eps_p && abs(c.v - c.vt) <= num::precision(v_scale);
}

// The cruise velocity of each Step 2 family (v <= vt, as tree 2 arranges by mirroring), or false
// when the family's equation has no root in its own range [lo, hi] (within rounding, clamped).
//
// PosZeroPos: vc in [v, vt]; the distance is linear in vc:
//   pt - p = (vt^2 - v^2) / (2 amax) + vc * tau,  tau = t - (vt - v) / amax,
// with vt^2 - v^2 formed as (vt - v) (vt + v) (v and vt a few ulps apart at a limit).
template <class T>
bool cruise_between(const Context<T>& c, T& vc, T& outside) {
  using std::abs;
  const T vtol = num::tol(T(c.vmax + abs(c.v) + abs(c.vt)));
  T tau = c.t - (c.vt - c.v) / c.amax;
  if (!num::clamp_nonnegative(tau, num::loose_tol(c.t))) return false;
  outside = T(0);
  if (!(tau > T(0))) {
    vc = c.v;
    return true;
  }
  vc = (c.pt - c.p - (c.vt - c.v) * (c.vt + c.v) / (2 * c.amax)) / tau;
  outside = vc < c.v ? T(c.v - vc) : vc > c.vt ? T(vc - c.vt) : T(0);
  // for a short cruise vc is ill-determined (a rounding of the distance over tau), but so is
  // its effect on the position: allow what moves the end by the position precision
  return num::clamp_into(vc, c.v, c.vt, T(vtol + c.eps_p / tau));
}

// PosZeroNeg (vc >= vt >= v, `up`) and NegZeroPos (vc <= v <= vt): with tc = t - t1 - t2 the
// distance
//   up:   -vc^2/amax + vc (t + (v + vt)/amax) - (v^2 + vt^2)/(2 amax)
//   down: +vc^2/amax + vc (t - (v + vt)/amax) + (v^2 + vt^2)/(2 amax)
// equals pt - p. On the valid range (tc >= 0) the distance is monotone in vc, so exactly one root
// qualifies: the smaller one going up, the larger one going down. No real root means t lies in
// an inoperative interval (a hole, eq. 29).
template <class T>
bool cruise_beyond(const Context<T>& c, bool up, T& vc, T& outside) {
  using std::abs;
  using std::sqrt;
  const T A = c.amax;
  const T dp = c.pt - c.p;
  const T sum2 = (c.v * c.v + c.vt * c.vt) / 2;
  const T vtol = num::tol(T(c.vmax + abs(c.v) + abs(c.vt) + A * c.t));
  // monic form x^2 + b x + k = 0
  const T b = up ? T(-(A * c.t + c.v + c.vt)) : T(A * c.t - c.v - c.vt);
  const T k = up ? T(sum2 + A * dp) : T(sum2 - A * dp);
  // the discriminant b^2 - 4k = A (A t^2 +- 2 (t (v + vt) - 2 (pt - p))) - (v - vt)^2 (+ going
  // up): formed so, the squares of the velocities cancel exactly, and what is left is a
  // difference of distances (t (v + vt) against 2 (pt - p)), rounded on their own scale; b^2 - 4k
  // itself would round on the scale of (v + vt)^2 (a bump of 1e-3 on a cruise of 5.7e6 at 1.5e7:
  // 0.2 against a discriminant of 5e-5)
  const T travel = c.t * (c.v + c.vt) - 2 * dp;
  const T dv = c.v - c.vt;
  T disc = A * (A * c.t * c.t + (up ? T(2 * travel) : T(-2 * travel))) - dv * dv;
  const T disc_scale = A * (A * c.t * c.t + 2 * (abs(c.t * (c.v + c.vt)) + 2 * abs(dp))) + dv * dv;
  const T disc_err = 256 * std::numeric_limits<T>::epsilon() * disc_scale;
  // a discriminant within its own rounding of 0 is the tangent: its square root would put the
  // root sqrt(disc_err) / 2 off the vertex (5e-9 of the peak velocity for disc = 1e-16), a
  // velocity error that the every-cycle online loop would see as a jump
  if (abs(disc) <= disc_err) disc = T(0);
  // A negative discriminant is clamped to 0 (the tangent, vc at the vertex) within rounding, or
  // where the vertex profile misses the target by at most the Step 2 precision: the miss of the
  // vertex profile is -disc / (4 amax) (2 eps_p, as apply_cruise_profile accepts).
  const T rounding = num::loose_tol(T(1)) * disc_scale;
  const T by_position = 8 * A * c.eps_p;
  outside = std::numeric_limits<T>::infinity();
  if (!quadratic_root(b, k, !up, rounding > by_position ? rounding : by_position, vc, disc))
    return false;
  outside = up ? (vc < c.vt ? T(c.vt - vc) : vc > c.vmax ? T(vc - c.vmax) : T(0))
               : (vc > c.v ? T(vc - c.v) : vc < -c.vmax ? T(-c.vmax - vc) : T(0));
  // the rounding of the discriminant moves the root by disc_err / (2 sqrt(disc)), at most by
  // sqrt(disc_err) / 2 at a double root
  const T root_tol = vtol + disc_err / sqrt(disc > disc_err ? disc : disc_err);
  return up ? num::clamp_into(vc, c.vt, c.vmax, root_tol)
            : num::clamp_into(vc, T(-c.vmax), c.v, root_tol);
}

}  // namespace detail

// Apply profile `prof` for the time c.t; false when it has no solution there. `solved` (if given)
// receives the family whose equation gave the profile.
// The three families are one shape, "change to vc, cruise, change to vt", with vc above, between
// or below v and vt. The tree picks the family; on a decision boundary, where rounding may have
// put the state on the wrong side, the neighbouring family's equation is tried next (both give
// the same trajectory there, eq. 31), so a boundary case never fails for a rounding.
template <class T>
bool solve_profile(Profile prof, Context<T>& c, Profile* solved = nullptr) {
  using detail::cruise_beyond;
  using detail::cruise_between;
  Profile order[3];
  switch (prof) {
    case Profile::PosZeroPos: order[0] = prof; order[1] = Profile::PosZeroNeg; order[2] = Profile::NegZeroPos; break;
    case Profile::PosZeroNeg: order[0] = prof; order[1] = Profile::PosZeroPos; order[2] = Profile::None; break;
    case Profile::NegZeroPos: order[0] = prof; order[1] = Profile::PosZeroPos; order[2] = Profile::None; break;
    default: return false;  // not a Step 2 profile of Type II
  }
  const Context<T> start = c;
  const int segments = c.sink ? c.sink->count : 0;
  // the neighbours only where the tree's family misses its range by little: a state near the
  // decision boundary (1e-6 of the velocities: far above rounding, far below any real error of a
  // tree, which the verifier would then see as a failure)
  using std::abs;
  const T near = T(1e-6) * (c.vmax + abs(c.v) + abs(c.vt));
  for (const Profile f : order) {
    if (f == Profile::None) break;
    T vc{}, outside{};
    const bool root = f == Profile::PosZeroPos   ? cruise_between(c, vc, outside)
                      : f == Profile::PosZeroNeg ? cruise_beyond(c, true, vc, outside)
                                                 : cruise_beyond(c, false, vc, outside);
    if (root && detail::apply_cruise_profile(c, vc)) {
      if (solved) *solved = f;
      return true;
    }
    c = start;
    if (c.sink) c.sink->count = segments;
    if (f == prof && !(outside <= near)) break;  // far from a boundary: no neighbour
  }
  // No family reaches the target exactly: the state lies beyond a switching surface by no more
  // than rounding (online, fed-back states do), and the families' common limits, a cruise at v or
  // at vt, are the best profiles; they count when they reach the target within the precision.
  for (const T& vc : {T(start.v), T(start.vt)}) {
    if (detail::apply_cruise_profile(c, vc)) {
      if (solved) *solved = Profile::PosZeroPos;  // v <= vc <= vt
      return true;
    }
    c = start;
    if (c.sink) c.sink->count = segments;
  }
  return false;
}

}  // namespace otg::type2
