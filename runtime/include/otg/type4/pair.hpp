// Two halves meeting at a junction velocity vj (half.hpp): the profile family behind most Type IV
// leaves. In a frame mirrored so that the first half goes up (Frame), the position change is
//     P(vj) = reach(v, a -> vj) + change(vj -> vt)                                  (cf. eq. 46-50)
// and the velocity and acceleration equations hold by construction. P is not monotone: it has one
// minimum vj* (the "dip") on [max(o, vt), vmax]. In the frame of a down-then-up profile (trees 1B,
// 1C) the target lies above the dip's value, and vj* separates the faster solution (t_begin, no
// deeper than needed) from the slower one (t_end).
#pragma once

#include <cmath>
#include <limits>

#include <otg/generated/type4/profiles.hpp>
#include <otg/type4/dual.hpp>
#include <otg/type4/half.hpp>
#include <otg/type4/crossings.hpp>

namespace otg::type4 {

// The problem in the frame mirrored by s: the first half of the profile goes up.
// eps_v: the velocity precision of the problem (context.hpp), also the rounding a state braked
// from far outside the limits carries into the junction range's ends.
// vtol: the velocity precision of the halves (half_velocity_tol).
template <class T>
struct Frame {
  using Scalar = T;  // a frame evaluates the family's derived quantities (FamilyDerived)
  T v, a, vt, d, vmax, amax, jmax, eps_p, eps_v, vtol;
  static Frame make(int s, const T& v, const T& a, const T& vt, const T& d, const T& vmax,
                    const T& amax, const T& jmax, const T& eps_p, const T& eps_v) {
    const T m(s);
    return {m * v, m * a, m * vt, m * d, vmax, amax, jmax,
            eps_p, eps_v, half_velocity_tol(vmax, amax, jmax, eps_v)};
  }
};

// The junction velocities at which the halves of a pair whose first half goes up become
// trapezoids, the family's v_up1 (half 1 from (v, a) up to (vj, 0) peaks at amax at and above it),
// and v_up2 where half 2 goes down to vt (a trapezoid at and above it) or v_dn2 where it goes up
// (a trapezoid at and below it): trees/type4/family.json, the quantities the trees decide with.
template <class T>
struct TrapThresholds {
  T half1, half2;
};
template <class T>
TrapThresholds<T> trap_thresholds(const Frame<T>& f, bool second_down = true) {
  using D = gen::type4::FamilyDerived;
  return {D::derived_v_up1(f), second_down ? D::derived_v_up2(f) : D::derived_v_dn2(f)};
}

// Position change of the two halves meeting at vj.
template <class T>
T pair_dist(const Frame<T>& f, const T& vj) {
  return half(f.v, f.a, vj, f.amax, f.jmax, f.vtol).dist + half(vj, T(0), f.vt, f.amax, f.jmax, f.vtol).dist;
}

// P(vj) and P'(vj) (half.hpp's slopes), for Newton's method: two halves in T, no dual arithmetic.
template <class T>
Dual<T> pair_dist_slope(const Frame<T>& f, const T& vj) {
  const Half<T> h1 = half(f.v, f.a, vj, f.amax, f.jmax, f.vtol);
  const Half<T> h2 = half(vj, T(0), f.vt, f.amax, f.jmax, f.vtol);
  return {h1.dist + h2.dist, slope_at_end(h1, vj, f.jmax).dist + slope_at_start(h2, vj, f.jmax).dist};
}

// A junction velocity with the two halves that meet there.
template <class T>
struct PairZ {
  T vj;
  Half<T> h1, h2;
};

// The two halves at the junction vj = v + w, given as its offset w from the frame's start
// velocity: half 1 changes the velocity by w, half 2 by (vt - v) - w, each formed without the
// rounding of vj (with their own roundings added back, half_dv). Where the velocities are far
// larger than their changes, an ulp of vj is a large part of those (a cruise at 2.2e6 m/s
// corrected by 1e-2 m/s: in vj, t_min came out 4e-9 s early, the target 8.8e-3 m out of reach
// at it, 1.3 times the motion's tolerance); vj itself enters only as the velocity the second
// half starts from and in the slopes, where its rounding is relative to the distances.
template <class T>
PairZ<T> pair_at_w(const Frame<T>& f, const T& w) {
  const T vj = f.v + w;
  const T dvt = f.vt - f.v, dv2 = dvt - w;
  const T dv2_err = difference_error(f.vt, f.v, dvt) + difference_error(dvt, w, dv2);
  return {vj, half_dv(f.v, f.a, w, f.amax, f.jmax, f.vtol),
          half_dv(vj, T(0), dv2, f.amax, f.jmax, f.vtol, dv2_err)};
}

// P and P' at the offset w (P' in w is P' in vj).
template <class T>
Dual<T> pair_dist_slope_w(const Frame<T>& f, const T& w) {
  const PairZ<T> p = pair_at_w(f, w);
  return {p.h1.dist + p.h2.dist,
          slope_at_end(p.h1, p.vj, f.jmax).dist + slope_at_start(p.h2, p.vj, f.jmax).dist};
}

template <class T>
T pair_time_w(const Frame<T>& f, const T& w) {
  const PairZ<T> p = pair_at_w(f, w);
  return p.h1.duration() + p.h2.duration();
}

// At the lower end of the junction range a half may vanish: half 2 at vj = vt (when vt >= o),
// half 1 at vj = o when a <= 0 (its peak max(a, 0) is 0 there). P(vj) rises like the square root
// of vj's distance to that end, and a junction a few ulps above it is a triangle of peak
// sqrt(jmax dvj): in vj neither the root nor its time can be resolved. There the family is
// parametrized by the vanishing half's peak z, vj = end + z^2 / jmax, and that half is built from
// z itself (half_peak): P(z) is smooth at z = 0 and the phases are exact.
// Half 1 at vj = o with a > 0 does not vanish (it is the ramp of a to 0, peak a), but half()
// drops a velocity change above o within its precision vtol, which is a jump of P by about
// vj vtol / a where a is small and vj large (6e-5 m at a = 0.0027, vj = 517, 3000 times the
// position precision: a target inside the jump got a t_min 3.9e-8 s early). The same
// parametrization holds there with half 1's peak x = sqrt(z^2 + a^2) (vj = o + z^2 / jmax):
// z = 0 is the ramp, and P(z) is exact and smooth.
enum class Vanishing { half1, half2 };

template <class T>
PairZ<T> pair_at_z(const Frame<T>& f, Vanishing which, const T& z) {
  using std::sqrt;
  const T dv = z * z / f.jmax;
  const T o = reach_velocity(f.v, f.a, f.jmax);
  // Where both halves vanish at the same end (vt = o within the velocity precision: a state
  // travelling at its target velocity, or ramping onto it), the other half is built from its
  // peak as well, as if vt = o exactly: x^2 = z^2 + xr^2, xr = max(a, 0) the ramp of half 1
  // (half 2 has none). Through half() it would be dropped while z^2 / jmax < vtol and appear
  // beyond: P would jump there, and a target inside the jump would be "reached" at the jump.
  // Otherwise the other half's velocity change stays above vtol on the whole range, and half()
  // builds it (the same values the trees' thresholds use), or, for half 2 after half 1's ramp,
  // its peak from the exact velocity difference (below).
  const bool both = which == Vanishing::half2 ? f.vt - o <= f.vtol : o - f.vt <= f.vtol;
  if (which == Vanishing::half2) {
    const T vj = f.vt + dv;
    const T xr = f.a > T(0) ? f.a : T(0);
    // half 1 changes the velocity by (vt - v) + dv, formed without the rounding of vj (as in
    // pair_at_w)
    const T dvt = f.vt - f.v, dv1 = dvt + dv;
    const T dv1_err = difference_error(f.vt, f.v, dvt) + difference_error(dvt, T(-dv), dv1);
    const Half<T> h1 = both ? half_peak(1, f.v, f.a, T(sqrt(z * z + xr * xr)), f.amax, f.jmax)
                            : half_dv(f.v, f.a, dv1, f.amax, f.jmax, f.vtol, dv1_err);
    return {vj, h1, half_peak(-1, vj, T(0), z, f.amax, f.jmax)};
  }
  const T vj = o + dv;
  // Half 2 falls from vj by vj - vt = (o - vt) + z^2 / jmax, its peak^2 jmax (o - vt) + z^2 with
  // jmax (o - vt) formed without rounding o (jerk_velocity_above_o, half.hpp): through the
  // rounded o, a small half 2 (o - vt = 2.7e-11) had its peak 8e-6 off that of the direct
  // change to vt (the same profile at z = 0) and missed the trees' p_d by 4 eps_p.
  const T x2sq = z * z - jerk_velocity_above_o(f.jmax, f.vt, f.v, f.a);
  const T x2 = both ? z : T(sqrt(x2sq > T(0) ? x2sq : T(0)));
  const Half<T> h2 = half_peak(-1, vj, T(0), x2, f.amax, f.jmax);
  const T x1 = f.a > T(0) ? T(sqrt(z * z + f.a * f.a)) : z;
  return {vj, half_peak(1, f.v, f.a, x1, f.amax, f.jmax), h2};
}

// The end of the range where half `which` vanishes.
template <class T>
T vanishing_end(const Frame<T>& f, Vanishing which) {
  return which == Vanishing::half2 ? f.vt : reach_velocity(f.v, f.a, f.jmax);
}

// P(z) and dP/dz = P'(vj) 2z / jmax (half.hpp's slopes). The vanishing half's term,
// (vj / x + x / (2 jmax)) 2z / jmax with z / x = 1 (Tri; z / sqrt(z^2 + a^2) for half 1 from
// a > 0) or z / amax (Trap), has no singularity.
template <class T>
Dual<T> pair_dist_slope_z(const Frame<T>& f, Vanishing which, const T& z) {
  const PairZ<T> p = pair_at_z(f, which, z);
  const T dz = 2 * z / f.jmax;  // dvj / dz
  const Half<T>& hv = which == Vanishing::half2 ? p.h2 : p.h1;
  const T r = hv.trap ? T(z / f.amax) : (hv.peak > z ? T(z / hv.peak) : T(1));  // z / x
  const T sv = 2 * p.vj * r / f.jmax + hv.peak * z / (f.jmax * f.jmax);
  const T so = (which == Vanishing::half2 ? slope_at_end(p.h1, p.vj, f.jmax).dist
                                          : slope_at_start(p.h2, p.vj, f.jmax).dist) * dz;
  return {p.h1.dist + p.h2.dist, sv + so};
}

template <class T>
T pair_time(const Frame<T>& f, const T& vj) {
  return half(f.v, f.a, vj, f.amax, f.jmax, f.vtol).duration() +
         half(vj, T(0), f.vt, f.amax, f.jmax, f.vtol).duration();
}

// The slope of P, in closed form. A half of peak x ending at (vc, 0) has d dist / d vc =
// vc / x + x / (2 jmax) (Tri: x^2 = jmax (vc - c) moves both arcs; Trap: x = amax, the hold grows),
// and half 2 is half 1 run backwards (the same distance). So, with the peaks
//     x1 = min(amax, sqrt(jmax (vj - c1))),  c1 = v - a^2 / (2 jmax),
//     x2 = min(amax, sqrt(jmax (vj - vt))),
//     P'(vj) = (1/x1 + 1/x2) g(vj),   g(vj) = vj + x1 x2 / (2 jmax).
// g rises with vj (for vj < 0 both terms rise; for vj >= 0 it is positive): P falls while g < 0
// and rises after, its one minimum (the dip) is the root of g.
template <class T>
T dip_slope_sign(const Frame<T>& f, const T& vj) {  // g(vj)
  using std::sqrt;
  const T c1 = f.v - f.a * f.a / (2 * f.jmax);
  const T r1 = f.jmax * (vj - c1), r2 = f.jmax * (vj - f.vt);
  const T x1 = r1 <= T(0) ? T(0) : (r1 >= f.amax * f.amax ? f.amax : T(sqrt(r1)));
  const T x2 = r2 <= T(0) ? T(0) : (r2 >= f.amax * f.amax ? f.amax : T(sqrt(r2)));
  return vj + x1 * x2 / (2 * f.jmax);
}

// The root of g on each piece where the halves keep their shapes (the one in its piece is the dip):
//   Tri-Tri:   4 vj^2 = (vj - c1)(vj - vt),  the negative root of 3 vj^2 + (c1 + vt) vj - c1 vt
//   Trap-Tri:  vj = -amax x2 / (2 jmax),  x2^2 + (amax/2) x2 + jmax vt = 0
//   Tri-Trap:  the same with c1 for vt
//   Trap-Trap: vj = -amax^2 / (2 jmax)
// (each root in the form without cancellation). The dip is the candidate where |g| is smallest:
// the others lie outside their pieces, where g, with the true shapes, is far from 0. Returns the
// junction velocity in [lo, hi] where P is smallest: the dip, or an end.
template <class T>
T dip_junction(const Frame<T>& f, const T& lo, const T& hi) {
  using std::abs;
  using std::sqrt;
  // an empty bracket (lo above hi by rounding: o beyond vmax after a brake) is the one point lo,
  // as in solve_junction; the nearer end vmax, whose first half drops o's excess, was 1.1e-9 m
  // off the profile through o with vt 7.5e-12 from it, and 1B took a family reaching the target
  // that the solver then could not find
  if (!(lo < hi)) return lo;
  if (!(dip_slope_sign(f, lo) < T(0))) return lo;
  if (!(dip_slope_sign(f, hi) > T(0))) return hi;
  const T A = f.amax, J = f.jmax;
  const T c1 = f.v - f.a * f.a / (2 * J), c2 = f.vt;
  T cand[4];
  int n = 0;
  cand[n++] = -A * A / (2 * J);
  auto trap_tri = [&](const T& c) {  // the positive root x of x^2 + (A/2) x + J c = 0 (c < 0)
    if (!(c < T(0))) return;
    const T x = -2 * J * c / (A / 2 + sqrt(A * A / 4 - 4 * J * c));
    cand[n++] = -A * x / (2 * J);
  };
  trap_tri(c2);
  trap_tri(c1);
  const T b = c1 + c2;
  if (b < T(0)) {
    const T q = -b + sqrt(b * b + 12 * c1 * c2);  // 6 times the positive root
    if (q > T(0)) cand[n++] = -2 * c1 * c2 / q;
  }
  T best = lo;
  T gbest = std::numeric_limits<T>::infinity();
  for (int k = 0; k < n; ++k) {
    if (!(cand[k] > lo && cand[k] < hi)) continue;
    const T g = abs(dip_slope_sign(f, cand[k]));
    if (g < gbest) { gbest = g; best = cand[k]; }
  }
  if (gbest < std::numeric_limits<T>::infinity()) return best;
  // every candidate rounded out of (lo, hi): the root lies next to an end; bisect g
  T a = lo, z = hi;
  for (int it = 0; it < 200 && a < z; ++it) {
    const T m = a + (z - a) / 2;
    if (!(m > a && m < z)) break;
    (dip_slope_sign(f, m) < T(0) ? a : z) = m;
  }
  return a + (z - a) / 2;
}

}  // namespace otg::type4
