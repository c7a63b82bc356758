// The "ramp" profiles of Type IV: the acceleration a (sign -s) is first moved only part of the way
// towards 0, to u (s u <= 0, s u >= s a), then the second half of sign -s takes it to -s w (or
// holds -s amax) and back to 0 at vt. Jerk: s, -s, [0,] s. This is the paper's Tri half with a
// peak on the "wrong" side of 0 (verify/TYPE4_ORACLE.md, "Extension"): the acceleration does not
// pass 0 between the halves, so the junction-velocity parametrization of pair.hpp does not apply.
// In the frame mirrored by s (a' = s a < 0, u' = s u in [a', 0]):
//   Tri:  w^2 = u'^2 - a'^2 / 2 + jmax (v' - vt')                       (velocity equation)
//         phases  +j (u' - a')/j,  -j (u' + w)/j,  +j w/j
//   Trap: (w > amax)  h = [(2 u'^2 - a'^2 - 2 amax^2) / (2 jmax) - (vt' - v')] / amax
//         phases  +j (u' - a')/j,  -j (u' + amax)/j,  0 h,  +j amax/j
#pragma once

#include <cmath>
#include <limits>

#include <otg/type4/dual.hpp>
#include <otg/type4/half.hpp>

namespace otg::type4 {

// The ramp's position X(u) has its extrema where the slope of ramp_slope vanishes, in closed form
// (mirrored frame, c = jmax (v' - vt') - a'^2 / 2 so that w^2 = u'^2 + c, q = a'^2 - 2 jmax v'):
//   Tri:  X' w = P + Q w,  P = u' (6 u'^2 - 3 a'^2 + 6 jmax v' - 2 jmax vt') / (2 jmax^2),
//         Q = (3 u'^2 - a'^2 + 2 jmax v') / jmax^2,  and with U = u'^2
//         P^2 - Q^2 w^2 = -c (3 U^2 - (4 q + c) U + q^2) / jmax^4,
//         so the Tri branch has at most two extrema, at u' = -sqrt(U) for the roots U of that
//         quadratic (a shallow dip is the pair of them close together);
//   Trap: X' = (amax + u') (2 u'^2 + amax u' - q) / (amax jmax^2).
// Step 2's ramp then cruise at vt (step2_solvers.hpp) has X(u) - vt T(u) in place of X, with
//   Tri:  P^2 - Q^2 w^2 = -c (3 U + 4 c) (U + c) / jmax^4 for its P and Q: an extremum at
//         U = -4 c / 3 only (U = -c is w = 0, where the ramp ends);
//   Trap: (amax + u') (2 u'^2 + amax u' + 2 c) / (amax jmax^2).
// (Derived by integrating the phases of ramp(); tests/runtime/type4_slopes_test.cpp finds every
// extremum of a dense scan at one of them.) These hold for the formulas wherever w is real, also
// where a phase is negative (u' < -amax, or c < 0 on the Tri branch): a search's piece must not
// straddle an extremum there either. kRampCuts bounds the points ramp_cuts returns: these roots,
// u' = -amax, and u' = u* (w = amax), where the Tri and Trap formulas meet.
inline constexpr int kRampCuts = 6;

template <class S>
struct Ramp {
  int sign = 1;       // s: the sign of the first jerk arc (= -sign of a)
  bool trap = false;  // the second half holds amax
  bool ok = false;    // u is admissible and the phases are >= 0
  S t_up{}, t_mid{}, t_hold{}, t_end{};
  S dist{};
  S duration() const { return t_up + t_mid + t_hold + t_end; }
};

template <class S>
Ramp<S> ramp(const S& v, const S& a, const S& u, const S& vt, const S& amax, const S& jmax) {
  using std::sqrt;
  Ramp<S> r;
  r.sign = a < S(0) ? 1 : -1;
  const S s(r.sign);
  const S vm = s * v, am = s * a, um = s * u, vtm = s * vt;
  using E = typename scalar_of<S>::type;
  const E ij = E(1) / scalar_value(jmax);  // the limits are constants: multiply by 1 / jmax
  S w2 = um * um - am * am * E(0.5) + jmax * (vm - vtm);
  if (w2 < S(0)) return r;
  S w = sqrt(w2);
  r.t_up = (um - am) * ij;
  if (w <= amax) {
    r.t_mid = (um + w) * ij;
    r.t_end = w * ij;
  } else {
    r.trap = true;
    r.t_mid = (um + amax) * ij;
    r.t_hold = ((S(2) * um * um - am * am - S(2) * amax * amax) * (E(0.5) * ij) - (vtm - vm)) *
               (E(1) / scalar_value(amax));
    r.t_end = amax * ij;
  }
  // phases negative within rounding are 0 (u' = -amax, the end of a brake that stopped at a' =
  // -amax to an ulp, or w = amax at the Tri/Trap boundary): the times of acceleration changes round
  // on the scale (|a'| + amax) / jmax, the hold on that of the velocities over amax
  {
    using std::abs;
    const E eps = E(4) * std::numeric_limits<E>::epsilon();
    const E am_v = scalar_value(amax), av = abs(scalar_value(am));
    const E t_tol = eps * (av + am_v) * ij;
    const E h_tol =
        eps * (E(1) + abs(scalar_value(vm)) + abs(scalar_value(vtm)) + (av * av + am_v * am_v) * ij) / am_v;
    if (r.t_up < S(0) && scalar_value(r.t_up) >= -t_tol) r.t_up = S(0);
    if (r.t_mid < S(0) && scalar_value(r.t_mid) >= -t_tol) r.t_mid = S(0);
    if (r.t_hold < S(0) && scalar_value(r.t_hold) >= -h_tol) r.t_hold = S(0);
  }
  r.ok = !(r.t_up < S(0)) && !(r.t_mid < S(0)) && !(r.t_hold < S(0)) && um <= S(0);
  S p(0), vv = vm, aa = am;
  advance(p, vv, aa, jmax, r.t_up);
  advance(p, vv, aa, S(-1) * jmax, r.t_mid);
  advance(p, vv, aa, S(0), r.t_hold);
  advance(p, vv, aa, jmax, r.t_end);
  r.dist = s * p;
  return r;
}

// The slopes of a ramp with respect to u (dist and duration; r = ramp(v, a, u, vt, amax, jmax),
// r.ok). A profile of jerks j_k over [t_k, t_k+1] that ends at (vt, 0) covers, integrating by parts
// twice,  dist = T vt + (1/6) sum_k j_k (t_k+1^3 - t_k^3),  so
//     d dist / du = vt T' + (1/2) sum_k j_k (t_k+1^2 t_k+1' - t_k^2 t_k'),   T' = sum_k tau_k',
// with the phase derivatives (mirrored frame, u' = s u, w' = u' / w):
//   Tri:  (u' - a')/j -> 1/j,  (u' + w)/j -> (1 + u'/w)/j,  w/j -> (u'/w)/j
//   Trap: (u' - a')/j -> 1/j,  (u' + amax)/j -> 1/j,  hold -> 2 u' / (j amax),  amax/j -> 0
// (in the mirrored frame; dist = s dist' and u = s u', so d dist / du = d dist' / du' and
// d T / du = s d T / du'). At w = 0
// the second half vanishes and u'/w is taken as 0 (as half.hpp does for a vanished half).
template <class T>
struct RampSlope {
  T dist, time;
};

template <class T>
RampSlope<T> ramp_slope(const T& v, const T& a, const T& u, const T& vt, const T& amax, const T& jmax,
                        const Ramp<T>& r) {
  const T s(r.sign);
  const T vm = s * v, am = s * a, um = s * u, vtm = s * vt;
  const T ij = T(1) / jmax;
  const T w2 = um * um - am * am / 2 + jmax * (vm - vtm);
  if (w2 < T(0)) return {T(0), T(0)};  // no ramp at u (ramp() returns it empty)
  using std::sqrt;
  const T w = w2 > T(0) ? T(sqrt(w2)) : T(0);
  const T q = w > T(0) ? T(um / w) : T(0);  // w'
  T jk[4], tau[4], dtau[4];
  int n = 0;
  jk[n] = jmax; tau[n] = r.t_up; dtau[n++] = ij;
  if (!r.trap) {
    jk[n] = -jmax; tau[n] = r.t_mid; dtau[n++] = (1 + q) * ij;
    jk[n] = jmax; tau[n] = r.t_end; dtau[n++] = q * ij;
  } else {
    jk[n] = -jmax; tau[n] = r.t_mid; dtau[n++] = ij;
    jk[n] = T(0); tau[n] = r.t_hold; dtau[n++] = 2 * um * ij / amax;
    jk[n] = jmax; tau[n] = r.t_end; dtau[n++] = T(0);
  }
  T t = 0, dt = 0, sum = 0;
  for (int k = 0; k < n; ++k) {
    const T t1 = t + tau[k], dt1 = dt + dtau[k];
    sum += jk[k] * (t1 * t1 * dt1 - t * t * dt);
    t = t1;
    dt = dt1;
  }
  return {vtm * dt + sum / 2, s * dt};
}

// The ramp's distance and, scaled by du (1: u is the variable, 0: a constant), its slope in u,
// as a dual number for crossings.hpp.
template <class T>
Dual<T> ramp_dist_slope(const T& v, const T& a, const T& u, const T& vt, const T& amax, const T& jmax,
                        const T& du) {
  const Ramp<T> r = ramp(v, a, u, vt, amax, jmax);
  if (du == T(0)) return Dual<T>(r.dist);
  return {r.dist, ramp_slope(v, a, u, vt, amax, jmax, r).dist * du};
}

// The bracket of the ramp parameter in the frame of ramp() (u' in [a', 0], s = -sign(a)) where the
// second half has the named shape (trap2: a trapezoid, near the direct change): false when that
// shape does not occur or the ramp's sign is not `s1`.
template <class T>
bool ramp_bracket(const T& v, const T& a, const T& vt, const T& amax, const T& jmax, int s1,
                  bool trap2, T& lo, T& hi) {
  using std::max;
  using std::sqrt;
  const int s = a < T(0) ? 1 : -1;
  if (s != s1 || a == T(0)) return false;
  const T m(s);
  const T am = m * a, vm = m * v, vtm = m * vt;
  const T cw = jmax * (vm - vtm) - am * am / 2;                // w^2 = u'^2 + cw
  const T u_star = -sqrt(max(T(0), T(amax * amax - cw)));    // w = amax there
  lo = am;
  hi = T(0);
  if (am * am + cw > amax * amax) {  // the ramp next to the direct change is a Trap
    if (trap2) hi = u_star; else lo = u_star;
    return true;
  }
  return !trap2;
}

// The points of the ramp parameter (frame of ramp(): u' = s u) where the position (cruise: the
// position of Step 2's ramp then cruise at vt) may have an extremum or a kink, in no order; some
// may lie outside [a', 0] or on the other branch (the searches drop or tolerate them: one more
// cut costs one evaluation). Where the Tri quadratic has no real root, its vertex is a cut all the
// same: two extrema that merge within rounding leave a dip of rounding depth there.
template <class T>
int ramp_cuts(const T& v, const T& a, const T& vt, const T& amax, const T& jmax, bool cruise,
              T out[kRampCuts]) {
  using std::sqrt;
  const T m(a < T(0) ? 1 : -1);
  const T am = m * a, vm = m * v, vtm = m * vt;
  const T c = jmax * (vm - vtm) - am * am / 2;  // w^2 = u'^2 + c
  int n = 0;
  auto add_u2 = [&](const T& u2) {  // a root U = u'^2 >= 0 of the Tri branch
    if (u2 >= T(0)) out[n++] = -sqrt(u2);
  };
  // the roots of A x^2 + B x + C = 0 (A != 0) without cancellation; the vertex when none is real
  auto quadratic = [](const T& qa, const T& qb, const T& qc, T r[2]) {
    const T disc = qb * qb - 4 * qa * qc;
    if (!(disc > T(0))) {
      r[0] = -qb / (2 * qa);
      return 1;
    }
    const T h = -(qb + (qb < T(0) ? T(-sqrt(disc)) : T(sqrt(disc)))) / 2;
    r[0] = h / qa;
    if (h == T(0)) return 1;
    r[1] = qc / h;
    return 2;
  };
  T r[2];
  if (!cruise) {
    const T q = am * am - 2 * jmax * vm;
    const int k = quadratic(T(3), T(-(4 * q + c)), T(q * q), r);  // Tri: 3 U^2 - (4 q + c) U + q^2
    for (int i = 0; i < k; ++i) add_u2(r[i]);
    const int l = quadratic(T(2), amax, T(-q), r);  // Trap: 2 u'^2 + amax u' - q
    for (int i = 0; i < l; ++i) out[n++] = r[i];
  } else {
    if (c < T(0)) add_u2(T(T(-4) * c / 3));  // Tri
    const int l = quadratic(T(2), amax, T(2 * c), r);  // Trap: 2 u'^2 + amax u' + 2 c
    for (int i = 0; i < l; ++i) out[n++] = r[i];
  }
  out[n++] = -amax;
  if (amax * amax - c > T(0)) out[n++] = -sqrt(T(amax * amax - c));  // u*, w = amax
  return n;
}

}  // namespace otg::type4
