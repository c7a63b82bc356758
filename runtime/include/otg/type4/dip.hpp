// Step 2 profiles whose two halves go the same way (in the frame where both go up) where a cruise
// at a = 0 between them does not fit the time: the acceleration dips to a_d between the peaks. A
// dip below 0 (the velocity falls back a little between the halves) makes the profile lose the
// velocity that the fixed time would otherwise gain; a_d in [-amax, amax]. Jerk +j (a -> x1), [hold amax], -j (x1 -> a_d), +j (a_d -> x2), [hold amax], -j (x2 -> 0).
// For a given a_d the time and velocity equations fix the peaks or holds (t = time left,
// dv = vt - v, all in the frame):
//   Tri-Tri:   x1 + x2 = S = (j t + a + 2 a_d) / 2,  x1^2 + x2^2 = Q = j dv + a^2/2 + a_d^2,
//              x1,2 = (S +- sqrt(2 Q - S^2)) / 2 (both branches)
//   Trap-Tri:  x2 = amax - sqrt(amax^2 - C), h1 = t - (2 amax - a - 2 a_d + 2 x2) / j,
//   Tri-Trap:  x1 = amax - sqrt(amax^2 - C), h2 = t - (2 amax - a - 2 a_d + 2 x1) / j,
//              C = (2 amax^2 - a^2 - 2 a_d^2) / 2 + amax j t - amax (2 amax - a - 2 a_d) - j dv
// and the position equation is one equation in a_d (the Trap-Trap case has one a_d, and the
// split of the holds is linear in the position).
#pragma once

#include <cmath>
#include <limits>

#include <otg/type4/half.hpp>

namespace otg::type4 {

enum class DipShape { tri_tri_hi, tri_tri_lo, trap_tri, tri_trap };

template <class S>
struct Dip {
  bool ok = false;
  S x1{}, x2{}, ad{};
  S t1{}, h1{}, t2{}, t3{}, h2{}, t4{};
  S dist{};
  S duration() const { return t1 + h1 + t2 + t3 + h2 + t4; }
};

template <class S>
void dip_integrate(Dip<S>& d, const S& v, const S& a, const S& jmax) {
  S p(0), vv = v, aa = a;
  advance(p, vv, aa, jmax, d.t1);
  advance(p, vv, aa, S(0), d.h1);
  advance(p, vv, aa, S(-1) * jmax, d.t2);
  advance(p, vv, aa, jmax, d.t3);
  advance(p, vv, aa, S(0), d.h2);
  advance(p, vv, aa, S(-1) * jmax, d.t4);
  d.dist = p;
}

// The phases of a dip whose peaks x1, x2 (and holds) and dip acceleration ad are set: their
// times, validity (no negative phase, peaks within amax, velocities within +-vmax where the
// acceleration dips below 0) and the position change.
template <class S>
void dip_phases(Dip<S>& d, const S& v, const S& a, const S& amax, const S& jmax, const S& tol, const S& vmax) {
  const S& ad = d.ad;
  d.t1 = (d.x1 - a) / jmax;
  d.t2 = (d.x1 - ad) / jmax;
  d.t3 = (d.x2 - ad) / jmax;
  d.t4 = d.x2 / jmax;
  const S ttol = tol / jmax;
  d.ok = !(d.t1 < S(-1) * ttol) && !(d.t2 < S(-1) * ttol) && !(d.t3 < S(-1) * ttol) &&
         !(d.h1 < S(-1) * ttol) && !(d.h2 < S(-1) * ttol) && !(d.x1 > amax + tol) &&
         !(d.x2 > amax + tol) && !(ad < S(-1) * amax);
  if (d.t1 < S(0)) d.t1 = S(0);
  if (d.t2 < S(0)) d.t2 = S(0);
  if (d.t3 < S(0)) d.t3 = S(0);
  if (d.h1 < S(0)) d.h1 = S(0);
  if (d.h2 < S(0)) d.h2 = S(0);
  dip_integrate(d, v, a, jmax);
  if (ad < S(0) && d.ok) {  // the velocity peaks where a passes 0 and is lowest where it returns
    const S v_peak = v + (d.x1 * d.x1 - a * a) / (S(2) * jmax) + d.x1 * d.h1 + d.x1 * d.x1 / (S(2) * jmax);
    const S v_low = v_peak - ad * ad / jmax;
    // to the rounding of these velocities, not to `tol`, which is one of accelerations (amax +
    // jmax t: 4e-5 units where a dip's velocity left vmax by 8e-10 of it). The terms are up to
    // |v|, amax times the duration and amax^2 / jmax.
    using E = typename scalar_of<S>::type;
    using std::abs;
    const E A = scalar_value(amax), J = scalar_value(jmax);
    const E vtol = E(256) * std::numeric_limits<E>::epsilon() *
                   (E(abs(scalar_value(v))) + scalar_value(vmax) + A * scalar_value(d.duration()) + A * A / J);
    d.ok = !(scalar_value(v_peak) > scalar_value(vmax) + vtol) && !(scalar_value(v_low) < -scalar_value(vmax) - vtol);
  }
}

// The dip profile with dip acceleration ad (frame: both halves up).
template <class S>
Dip<S> dip(const S& v, const S& a, const S& vt, const S& t, const S& amax, const S& jmax,
           const S& ad, DipShape shape, const S& tol, const S& vmax) {
  using std::sqrt;
  Dip<S> d;
  d.ad = ad;
  const S dv = vt - v;
  if (shape == DipShape::tri_tri_hi || shape == DipShape::tri_tri_lo) {
    const S s = (jmax * t + a + S(2) * ad) / S(2);
    const S q = jmax * dv + a * a / S(2) + ad * ad;
    S disc = S(2) * q - s * s;
    if (disc < S(0)) {
      if (disc < S(-1) * tol) return d;
      disc = S(0);
    }
    const S r = sqrt(disc);
    d.x1 = shape == DipShape::tri_tri_hi ? (s + r) / S(2) : (s - r) / S(2);
    d.x2 = s - d.x1;
  } else {
    const S c = (S(2) * amax * amax - a * a - S(2) * ad * ad) / S(2) + amax * jmax * t -
                amax * (S(2) * amax - a - S(2) * ad) - jmax * dv;
    S disc = amax * amax - c;
    if (disc < S(0)) {
      if (disc < S(-1) * tol) return d;
      disc = S(0);
    }
    const S x = amax - sqrt(disc);
    const S hold = t - (S(2) * amax - a - S(2) * ad + S(2) * x) / jmax;
    if (shape == DipShape::trap_tri) { d.x1 = amax; d.x2 = x; d.h1 = hold; }
    else { d.x1 = x; d.x2 = amax; d.h2 = hold; }
  }
  dip_phases(d, v, a, amax, jmax, tol, vmax);
  return d;
}

// The Tri-Tri dip next to a branch point of its square root, where x1 = x2 and the hi and lo
// branches meet: in a_d the position has an infinite slope there (a root a few ulps of a_d from the
// branch point misses the target by more than the position precision), so it is parametrized by
// the split r = x1 - x2 instead (r > 0: the hi branch, r < 0: lo). With 2Q - S^2 = ad^2 + b ad + c
// (dip_ranges) = r^2, a_d = (-b + side sqrt(b^2 - 4 (c - r^2))) / 2, side +1 at the larger branch
// point, -1 at the smaller; then x1,2 = (S +- r) / 2 with S = (j t + a + 2 a_d) / 2. Smooth in r.
template <class S>
Dip<S> dip_split(const S& v, const S& a, const S& vt, const S& t, const S& amax, const S& jmax,
                 const S& r, int side, const S& tol, const S& vmax) {
  using std::sqrt;
  Dip<S> d;
  const S b = S(-1) * (jmax * t + a);
  const S c = S(2) * jmax * (vt - v) + a * a - (jmax * t + a) * (jmax * t + a) / S(4);
  S disc = b * b - S(4) * (c - r * r);
  if (disc < S(0)) {
    if (disc < S(-1) * tol) return d;
    disc = S(0);
  }
  d.ad = (S(-1) * b + S(side) * sqrt(disc)) / S(2);
  const S sum = (jmax * t + a + S(2) * d.ad) / S(2);
  d.x1 = (sum + r) / S(2);
  d.x2 = (sum - r) / S(2);
  if (d.ad < S(-1) * amax || d.ad > amax) return d;
  dip_phases(d, v, a, amax, jmax, tol, vmax);
  return d;
}

// The a_d where the shape's square root is real form [-amax, amax] minus the open interval between
// the roots of a quadratic in a_d (the discriminant above is ad^2 + b ad + c in both cases);
// returns the ranges (at most two).
template <class T>
int dip_ranges(const T& v, const T& a, const T& vt, const T& t, const T& amax, const T& jmax,
               DipShape shape, T (&out)[2][2]) {
  using std::sqrt;
  const T dv = vt - v, A = amax, J = jmax;
  T b, c;
  if (shape == DipShape::tri_tri_hi || shape == DipShape::tri_tri_lo) {
    // 2 Q - S^2 = ad^2 - (J t + a) ad + 2 J dv + a^2 - (J t + a)^2 / 4
    b = -(J * t + a);
    c = 2 * J * dv + a * a - (J * t + a) * (J * t + a) / 4;
  } else {
    // A^2 - C = ad^2 - 2 A ad + A^2 - c0,  c0 = (2A^2 - a^2)/2 + A J t - A (2A - a) - J dv
    b = -2 * A;
    c = A * A - ((2 * A * A - a * a) / 2 + A * J * t - A * (2 * A - a) - J * dv);
  }
  const T disc = b * b - 4 * c;
  int n = 0;
  if (!(disc > T(0))) { out[0][0] = -A; out[0][1] = A; return 1; }
  const T r = sqrt(disc);
  const T q = b < T(0) ? T((-b + r) / 2) : T((-b - r) / 2);  // stable roots
  T r1 = q, r2 = q == T(0) ? T(0) : T(c / q);
  if (r2 < r1) { const T x = r1; r1 = r2; r2 = x; }
  if (r1 > -A) { out[n][0] = -A; out[n][1] = r1 < A ? r1 : A; ++n; }
  if (r2 < A) { out[n][0] = r2 > -A ? r2 : -A; out[n][1] = A; ++n; }
  return n;
}

// Trap-Trap: both peaks amax; a_d follows from time and velocity, the holds from the position.
template <class T>
Dip<T> dip_trap_trap(const T& v, const T& a, const T& vt, const T& d_target, const T& t,
                     const T& amax, const T& jmax, const T& tol) {
  using std::sqrt;
  Dip<T> d;
  // (4A^2 - a^2 - 2 ad^2) / (2J) + A (t - (4A - a - 2 ad) / J) = dv  ->  ad^2 - 2 A ad + k = 0
  const T dv = vt - v;
  const T k = -(T(4) * amax * amax - a * a) / 2 - amax * jmax * t + amax * (T(4) * amax - a) + jmax * dv;
  T disc = amax * amax - k;
  if (disc < T(0)) {
    if (disc < -tol) return d;
    disc = T(0);
  }
  d.ad = amax - sqrt(disc);
  d.x1 = d.x2 = amax;
  const T holds = t - (T(4) * amax - a - T(2) * d.ad) / jmax;
  if (holds < -tol / jmax || d.ad < T(0) || amax < a) return d;  // (a dip below 0: not needed so far)
  d.t1 = (amax - a) / jmax;
  d.t2 = d.t3 = (amax - d.ad) / jmax;
  d.t4 = amax / jmax;
  // position linear in h1 (h2 = holds - h1): two evaluations give the line
  d.h1 = T(0); d.h2 = holds > T(0) ? holds : T(0);
  dip_integrate(d, v, a, jmax);
  const T p0 = d.dist;
  d.h1 = d.h2; d.h2 = T(0);
  dip_integrate(d, v, a, jmax);
  const T p1 = d.dist;
  if (p1 == p0) return d;
  T f = (d_target - p0) / (p1 - p0);
  if (f < T(0) || f > T(1)) return d;
  const T total = d.h1;
  d.h1 = f * total;
  d.h2 = total - d.h1;
  dip_integrate(d, v, a, jmax);
  d.ok = true;
  return d;
}

}  // namespace otg::type4
