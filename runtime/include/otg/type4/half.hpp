// One "half" of a Type IV profile (paper Fig. 9): the time-optimal change of the state (v, a),
// |a| <= amax, to (vc, 0) with jerk +-jmax. It is one acceleration triangle (Tri) or trapezoid
// (Trap) of sign s: jerk s*jmax until the peak s*x, hold s*amax (Trap only), jerk -s*jmax to 0.
//
// With o = v + a|a| / (2 jmax), the velocity at which the acceleration reaches 0 directly, the sign
// is s = +1 for vc >= o and -1 otherwise. In the frame mirrored by s (v' = s v, a' = s a):
//   Tri:  x^2 = jmax (vc' - v') + a'^2 / 2          (x <= amax)                  (cf. eq. 34-36)
//         t_up = (x - a') / jmax,  t_down = x / jmax
//   Trap: t_up = (amax - a') / jmax,  t_down = amax / jmax,
//         t_hold = (vc' - v' - (2 amax^2 - a'^2) / (2 jmax)) / amax >= 0
// x >= a' holds because vc' >= o'. The position change follows by integrating the phases exactly
// (eq. 5-9). Everything is templated on the scalar S, which may be Dual<T> (derivatives in vc).
// The code multiplies by 1 / jmax and 1 / amax: the limits are constants of a solve, and a
// division costs several multiplications, twice per dual number.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include <otg/type4/dual.hpp>

namespace otg::type4 {

// The velocity precision of a half, in ulps of the problem's velocity scale (half() below).
inline constexpr int kHalfVelocityUlps = 64;

// The velocity precision of the halves of one problem: kHalfVelocityUlps ulps of its velocity
// scale 2 vmax + 2 min(amax^2 / jmax, 4 vmax) (after the brake every velocity of a half lies
// within vmax, and so does o = v + a|a| / (2 jmax), so a^2 / jmax <= min(amax^2, 4 vmax jmax) /
// jmax: amax^2 / jmax is the bound only where the limit can be reached; uncapped, a 1420 s motion
// with amax^2 / jmax = 66000 m/s and vmax 2.5 accepted an end velocity 9e-10 off, which 1200 s of
// phases turned into 1.1e-6 m between at() and the forward evaluation; no absolute floor, so
// that tiny limits keep the relative precision of ordinary ones), and not below the problem's
// velocity precision
// eps_v (context.hpp), by which the trees take two velocities as equal (e.g. vt and o in 1A.041):
// a velocity change the trees take as none must be dropped by the halves as well, or a leaf
// would be reached beyond its domain (the ramp family's p_lo apart from p_d by the triangle).
// One value for all halves of a problem: two halves that describe the same small triangle (the
// direct change to vt just below o, and the ramp to (o, 0) followed by the change from o to vt)
// must drop it alike.
template <class T>
T half_velocity_tol(const T& vmax, const T& amax, const T& jmax, const T& eps_v) {
  const T reach = amax * amax / jmax < 4 * vmax ? T(amax * amax / jmax) : T(4 * vmax);
  const T own = T(kHalfVelocityUlps) * std::numeric_limits<T>::epsilon() * (2 * vmax + 2 * reach);
  return own < eps_v ? eps_v : own;
}

template <class S>
struct Half {
  int sign = 1;      // +1: Pos (first arc +jmax), -1: Neg
  bool trap = false;  // Trap: the peak is amax and held
  S peak{};          // |peak acceleration|
  S t_up{}, t_hold{}, t_down{};
  S dist{};          // position change
  S duration() const { return t_up + t_hold + t_down; }
};

// Advance (p, v, a) by jerk j for time d (eq. 5-7).
template <class S>
void advance(S& p, S& v, S& a, const S& j, const S& d) {
  // x * 0.5 is x / 2 exactly (also the derivative parts of a Dual); d j is formed once
  const S dj = d * j;
  using E = typename scalar_of<S>::type;
  p += d * (v + d * (a * E(0.5) + dj * (E(1) / E(6))));
  v += d * (a + dj * E(0.5));
  a += dj;
}

template <class S>
S reach_velocity(const S& v, const S& a, const S& jmax) {  // o
  using std::abs;
  return v + a * abs(a) / (S(2) * jmax);
}

// The phases of a half of peak x in the frame mirrored by its sign, from acceleration am: a Tri
// while x <= amax, else the Trap that holds amax for hold().
template <class S, class Hold>
void set_phases(Half<S>& h, const S& am, const S& x, const S& amax, const typename scalar_of<S>::type& ij,
                const Hold& hold) {
  if (x <= amax) {
    h.peak = x;
    h.t_up = (x - am) * ij;
    h.t_down = x * ij;
  } else {
    h.trap = true;
    h.peak = amax;
    h.t_up = (amax - am) * ij;
    h.t_hold = hold();
    h.t_down = amax * ij;
  }
}

// The phases clamped at 0 (a' = amax within rounding after a brake), then the position change,
// integrated exactly in the frame mirrored by the half's sign from (vm, am).
template <class S>
void integrate(Half<S>& h, const S& vm, const S& am, const S& jmax) {
  if (h.t_up < S(0)) h.t_up = S(0);
  if (h.t_hold < S(0)) h.t_hold = S(0);
  S p(0), vv = vm, aa = am;
  advance(p, vv, aa, jmax, h.t_up);
  advance(p, vv, aa, S(0), h.t_hold);
  advance(p, vv, aa, S(-1) * jmax, h.t_down);
  h.dist = S(h.sign) * p;
}

// x - v = d + d_err exactly (two-sum); d_err = 0 for scalars other than the built-in floating
// types (the multiprecision types of the verifier have the digits).
template <class E>
E difference_error(const E& x, const E& v, const E& d) {
  if constexpr (std::is_floating_point_v<E>) {
    const E dx = d - x;
    return (x - (d - dx)) + (-v - dx);
  } else {
    return E(0);
  }
}

// jmax (d + d_err) + c a^2 / 2 (c = +-1), where the scalar is a built-in floating-point type: where
// the terms cancel, with the rounding errors of the product and of a^2 added back (error-free
// transformations, fma): one final rounding of the cancelling sum, whose terms are each rounded
// to ~1e-16 of themselves. Where they do not (the sum at least 1/8 of |jmax d| + a^2 / 2), those
// roundings are within 2^-49 of the sum, and the plain sum is taken: the fma is a library call
// where the target has no fma instruction (x86-64 without -mfma), and half() forms this sum in
// every call.
template <class E>
E jerk_velocity_sum(const E& jmax, const E& d, const E& d_err, const E& a, int c) {
  if constexpr (std::is_floating_point_v<E>) {
    using std::abs;
    const E aa = a * a;
    const E h(E(0.5) * E(c));
    const E jd = jmax * d;
    const E plain = (jd + h * aa) + jmax * d_err;
    if (abs(plain) >= E(0.125) * (abs(jd) + E(0.5) * aa)) return plain;
    const E aa_err = std::fma(a, a, -aa);  // a^2 = aa + aa_err exactly
    return std::fma(jmax, d, h * aa) + (h * aa_err + jmax * d_err);
  } else {
    return jmax * (d + d_err) + E(c) * a * a * E(0.5);
  }
}

// jmax (x - o) with o = v + a|a| / (2 jmax), without forming o: jmax (x - v) - a|a| / 2 with the
// rounding of x - v added back. Near x = o the terms cancel, and a rounded o (or x - v) is all of
// the difference: with o at vmax within 3e-17, the junction range [o, vmax] of a braked state was
// one point, and a target 7e-12 beyond the direct change, reached by a junction 4e-19 above o,
// had no solution.
template <class E>
E jerk_velocity_above_o(const E& jmax, const E& x, const E& v, const E& a) {
  const E d = x - v;
  return jerk_velocity_sum(jmax, d, difference_error(x, v, d), a, a < E(0) ? 1 : -1);
}

// The half from (v, a) by the velocity change dv (to vc = v + dv).
template <class S>
Half<S> half_dv(const S& v, const S& a, const S& dv, const S& amax, const S& jmax,
                const typename scalar_of<S>::type& vtol,
                const typename scalar_of<S>::type& dv_err = typename scalar_of<S>::type(0)) {
  using std::sqrt;
  Half<S> h;
  using E = typename scalar_of<S>::type;
  // decisions need values only: they are taken on the floating-point values (what the
  // comparisons of dual numbers look at), without the derivative parts
  const E& jv = scalar_value(jmax);
  const E ij = E(1) / jv, am_v = scalar_value(amax);
  {
    using std::abs;
    const E& av = scalar_value(a);
    h.sign = scalar_value(dv) >= av * abs(av) * (E(0.5) * ij) ? 1 : -1;  // vc >= o
  }
  const S s(h.sign);
  const S vm = s * v, am = s * a, dvm = s * dv;
  S x2 = jmax * dvm + am * am * E(0.5);
  // x^2 = jmax dv' + a'^2 / 2 cancels where the half's velocity change is about the ramp's
  // a^2 / (2 jmax) (vc next to o: a small triangle after the ramp of a to 0): the roundings of
  // the terms (~1e-16 of a^2 / 2) and of dv = vc - v itself are 3e-6 of an x^2 of 3e-11, and the
  // triangle's peak, time and position were 1e-6 off (1.2e-10 m between the direct change and
  // the same profile as two halves meeting at o). Its value is formed with one rounding
  // (jerk_velocity_sum, dv's rounding dv_err from half()); the derivative part of a dual number
  // keeps the plain formula.
  set_scalar_value(x2, jerk_velocity_sum(jv, scalar_value(dvm), E(h.sign * dv_err), scalar_value(am), 1));
  // x >= max(a', 0) (vc' >= o'). Where vc = o within rounding the half is the ramp of a to 0
  // itself: x = max(a', 0). Taken literally, a velocity rounding dv would add a triangle of peak
  // sqrt(jmax dv) and turn ~1e-14 of velocity into ~1e-6 of position (online, states travel on
  // exactly this surface: the acceleration ramps to 0 as the velocity reaches vt). The scale of
  // the rounding is that of the problem, not of the half: a second half from (o, 0) to vt ~ 0
  // inherits the rounding of o = v + a|a| / (2 jmax), so amax^2 / jmax (the largest such a^2 /
  // jmax inside the limits) is part of it: vtol is half_velocity_tol of the problem.
  const S x_ramp = am > S(0) ? am : S(0);
  const E& xr = scalar_value(x_ramp);
  const S x = scalar_value(x2) <= xr * xr + jv * vtol ? x_ramp : sqrt(x2);
  set_phases(h, am, x, amax, ij,
             [&] { return (dvm - (S(2) * amax * amax - am * am) * (E(0.5) * ij)) * (E(1) / am_v); });
  integrate(h, vm, am, jmax);
  return h;
}

// The half of sign s from (v, a) whose peak is x (a Tri while x <= amax; beyond, the Trap whose
// velocity change a Tri of peak x would make: hold (x^2 - amax^2) / (jmax amax)). A family near a
// vanishing half is parametrized by that peak (pair.hpp): its phases are exact where the velocity
// change x^2 / jmax is below the velocity's rounding.
template <class S>
Half<S> half_peak(int s, const S& v, const S& a, const S& x, const S& amax, const S& jmax) {
  using E = typename scalar_of<S>::type;
  Half<S> h;
  h.sign = s;
  const S sm(s);
  const S vm = sm * v, am = sm * a;
  const E ij = E(1) / scalar_value(jmax);
  set_phases(h, am, x, amax, ij, [&] { return (x * x - amax * amax) * ij / amax; });
  integrate(h, vm, am, jmax);
  return h;
}

// The half from (v, a) to (vc, 0); vtol: half_velocity_tol of the problem.
template <class S>
Half<S> half(const S& v, const S& a, const S& vc, const S& amax, const S& jmax,
             const typename scalar_of<S>::type& vtol) {
  const S dv = vc - v;
  return half_dv(v, a, dv, amax, jmax, vtol, difference_error(scalar_value(vc), scalar_value(v), scalar_value(dv)));
}

// The half from (v1, 0) to (v2, 0) that follows a half from the state (v, a) (the second half of
// a profile): where v1 is the state's own o (bitwise, as reach_velocity and the trees derive it:
// the trees' p_o, and p_lo, p_max, p_V at a junction o) its velocity change is taken from the
// exact o (jerk_velocity_above_o): from the rounded o, a change of 7.5e-12 to vt kept 1e-4 of it
// as error, and these distances missed p_d, formed without that rounding, by 1e-9 (1B then looked
// for a down-first solution short of p_d while 1A had gone up from beyond it). The cruise family
// (solve_cruise) builds its second half the same way, or a target between its p_V and the
// rounded one would reach the cruise leaf with a negative cruise.
template <class T>
Half<T> half_after(const T& v, const T& a, const T& v1, const T& v2, const T& amax, const T& jmax,
                   const T& vtol) {
  using std::abs;
  using std::sqrt;
  if (v1 != reach_velocity(v, a, jmax)) return half(v1, T(0), v2, amax, jmax, vtol);
  // from (o, 0) the peak is x = sqrt(jmax |v2 - o|), dropped below the velocity precision as in
  // half_dv
  const T jdv = jerk_velocity_above_o(jmax, v2, v, a);  // jmax (v2 - o)
  const T x = abs(jdv) <= jmax * vtol ? T(0) : T(sqrt(abs(jdv)));
  return half_peak(jdv >= T(0) ? 1 : -1, v1, T(0), x, amax, jmax);
}

// The slopes of a half with respect to its end velocity vc (sign s, peak x): in the frame mirrored
// by s a Tri's peak moves with x^2 = jmax (vc' - v') + a'^2/2, lengthening both arcs by dx / jmax;
// a Trap's hold grows by dvc / amax. Either way
//     d dist / d vc = s vc / x + x / (2 jmax),   d duration / d vc = s / x.
// A half from (vc, 0) is the reverse of the half from its end up to (vc, 0) (the same distance and
// duration, opposite sign): its slopes in its start velocity are the same with -s. A half without
// a peak (x = 0: it vanished, within half()'s velocity precision) has slopes 0, as in the dual
// numbers, where its peak is then the constant of that precision band: the true slopes there are
// infinite, with the sign of the side the search comes from, which the half's sign does not tell
// (at vc = v it is +1), and an infinite slope would stop Newton's method at the end.
template <class T>
struct HalfSlope {
  T dist, time;
};

template <class T>
HalfSlope<T> slope_at_end(const Half<T>& h, const T& vc, const T& jmax) {
  if (!(h.peak > T(0))) return {T(0), T(0)};
  const T s(h.sign), ix = T(1) / h.peak;
  return {s * vc * ix + h.peak / (2 * jmax), s * ix};
}

template <class T>
HalfSlope<T> slope_at_start(const Half<T>& h, const T& v0, const T& jmax) {
  HalfSlope<T> r = slope_at_end(h, T(-v0), jmax);  // -s v0 / x + x / (2 jmax), -s / x
  r.time = -r.time;
  return r;
}

}  // namespace otg::type4
