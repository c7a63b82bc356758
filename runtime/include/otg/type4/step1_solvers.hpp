// Type IV, Step 1: the time of the profile named by a leaf of tree 1A, 1B or 1C, from the leaf's
// (transformed) state. Three mechanisms cover every profile of trees/type4/family.json:
//
//  * two halves meeting at a junction velocity vj (PosTriNegTrap, ...; half.hpp). In the frame
//    mirrored by s1 the first half rises from (v, a) to (vj, 0), the second falls to (vt, 0):
//        P(vj) = reach(v, a -> vj) + change(vj -> vt) = pt - p                    (cf. eq. 46-50)
//    The velocity and acceleration equations hold by construction; the position equation is one
//    equation in vj, solved by safeguarded Newton (root.hpp) in the bracket where the named shape
//    applies:  vj >= max(o, vt),  Tri/Trap of half 1 at vj = v + (amax^2 - a^2/2)/jmax,
//    of half 2 at vj = vt + amax^2/jmax, |vj| <= vmax. P is not monotone over the whole bracket:
//    in the mirrored frame of 1B/1C the target lies below P(0) (no stop-and-go reaches it), so
//    vj = 0 separates the slower root that does not turn back (t_begin: vj <= 0) from the one that
//    does (t_end: vj >= 0). t_min takes the whole bracket, where P crosses pt - p once. P's slope
//    and its one extremum (the dip) are closed-form (pair.hpp); where the bracket starts at an end
//    at which a half vanishes (vj = vt, or vj = o with a <= 0) or half 1 is the ramp of a > 0 to
//    0 (vj = o), the equation is solved in that half's peak z, vj = end + z^2 / jmax, in which P
//    is smooth and the half exact.
//  * Zero: both halves at vj = s1 vmax, cruise for (pt - p - P(vmax)) / vmax (closed form).
//  * Ramp (ramp.hpp): the parameter is the first arc's end acceleration u in [a, 0].
// Every solution is checked: its position equation within the position precision eps_p.
#pragma once

#include <otg/generated/type4/profiles.hpp>
#include <limits>
#include <type_traits>

#include <otg/numeric.hpp>
#include <otg/tree_support.hpp>
#include <otg/type4/context.hpp>
#include <otg/type4/half.hpp>
#include <otg/type4/pair.hpp>
#include <otg/type4/ramp.hpp>
#include <otg/type4/root.hpp>
#include <otg/type4/shape.hpp>

namespace otg::type4 {

using gen::type4::Profile;

// The smallest time after `after` among the solutions of a one-parameter family: roots xs (at most
// two, crossings.hpp), each timed by `time_of`.
template <class T, class TimeOf>
bool earliest(const T* xs, int n, const T& after, const TimeOf& time_of, T& time) {
  bool found = false;
  for (int k = 0; k < n; ++k) {
    const T t = time_of(xs[k]);
    if (!(t > after) || !num::is_finite(t)) continue;
    if (!found || t < time) time = t;
    found = true;
  }
  return found;
}

// Two halves at a junction velocity, in the frame where the first half goes up.
template <class T>
bool solve_junction(const Frame<T>& f, const Shape& sh, const T& after, T& time, const T& snap) {
  using std::abs;
  using std::max;
  using std::min;
  using std::sqrt;
  T lo = max(reach_velocity(f.v, f.a, f.jmax), f.vt);
  T hi = f.vmax;
  const TrapThresholds<T> trap = trap_thresholds(f);
  if (sh.trap1) lo = max(lo, trap.half1); else hi = min(hi, trap.half1);
  if (sh.trap2) lo = max(lo, trap.half2); else hi = min(hi, trap.half2);
  if (lo > hi) {
    // the ends are velocities reached from v by a|a| / (2 jmax), v maybe the end of a brake from
    // far outside the limits: they round on the scale of the problem's velocities
    if (lo - hi > f.eps_v) return false;
    hi = lo;  // a shape boundary: the bracket is one point
  }
  T xs[2];
  // a half vanishing at lo, within the velocity precision (pair.hpp): solve in its peak z. lo
  // is max(o, vt); where o and vt agree within vtol either may be the larger by rounding, and
  // the junction just above lo is then unresolvable in vj (a few ulps of vj are the whole
  // triangle), so the z range starts at the vanishing end itself, vt or o.
  const bool half2_vanishes = lo - f.vt <= f.vtol;
  // (half 1 at o: vanishing for a <= 0, the ramp of a to 0 for a > 0; either way solved in z)
  const bool half1_vanishes = !half2_vanishes && lo - reach_velocity(f.v, f.a, f.jmax) <= f.vtol;
  if ((half2_vanishes || half1_vanishes) && hi >= lo) {
    const Vanishing which = half2_vanishes ? Vanishing::half2 : Vanishing::half1;
    // the peak z of the vanishing half at junction x: z^2 = jmax (x - end), end = vt or o. Near
    // o the difference is formed without rounding o (jerk_velocity_above_o, half.hpp): x - o
    // would keep the rounding of o relative to the small term a|a| / (2 jmax) (a bracket of a few
    // 1e-12 wide keeps 1e-4 of it, and P's end at hi moves by more than eps_p), and a bracket
    // [o, vmax] of 1 ulp holds junctions whose triangle is all of the position still to go
    auto peak_at = [&](const T& x) {
      const T jdv = half2_vanishes ? T(f.jmax * (x - f.vt)) : jerk_velocity_above_o(f.jmax, x, f.v, f.a);
      return jdv > T(0) ? T(sqrt(jdv)) : T(0);
    };
    const T zhi = peak_at(hi);
    auto p = [&f, which](const Dual<T>& z) {
      const Dual<T> r = pair_dist_slope_z(f, which, z.x);
      return z.d == T(0) ? Dual<T>(r.x) : Dual<T>(r.x, r.d * z.d);
    };
    auto dip = [&](T& e) {
      const T vd = dip_junction(f, lo, hi);
      e = vd <= lo ? T(0) : (vd >= hi ? zhi : peak_at(vd));
      return true;
    };
    const int n = crossings_with(p, T(0), zhi, f.d, f.eps_p, dip, xs, &snap);
    return earliest(xs, n, after, [&f, which](const T& z) {
      const PairZ<T> q = pair_at_z(f, which, z);
      return q.h1.duration() + q.h2.duration();
    }, time);
  }
  // Solved in the junction's offset w = vj - v (pair.hpp, pair_dist_slope_w), the bracket's ends
  // as offsets formed from the same terms as lo and hi, without v: o - v = a|a| / (2 jmax),
  // vt - v, the thresholds' velocity changes, vmax - v.
  const T dvt = f.vt - f.v;
  T wlo = max(T(f.a * abs(f.a) / (2 * f.jmax)), dvt);
  T whi = f.vmax - f.v;
  const T w_trap1 = (f.amax * f.amax - f.a * f.a / 2) / f.jmax;
  const T w_trap2 = dvt + f.amax * f.amax / f.jmax;
  if (sh.trap1) wlo = max(wlo, w_trap1); else whi = min(whi, w_trap1);
  if (sh.trap2) wlo = max(wlo, w_trap2); else whi = min(whi, w_trap2);
  if (wlo > whi) whi = wlo;  // one point, as the bracket in vj above
  // crossings evaluates P in Dual<T>: a variable (d = 1) or a constant (d = 0)
  auto p = [&f](const Dual<T>& w) {
    const Dual<T> r = pair_dist_slope_w(f, w.x);
    return w.d == T(0) ? Dual<T>(r.x) : Dual<T>(r.x, r.d * w.d);
  };
  // P's one extremum is the dip, in closed form (pair.hpp), found in vj: it lies where vj + x1
  // x2 / (2 jmax) = 0, inside the bracket only where the velocities are of the order of their
  // changes, so that vj - v keeps their precision
  auto dip = [&](T& e) {
    const T vd = dip_junction(f, lo, hi);
    e = vd <= lo ? wlo : (vd >= hi ? whi : T(vd - f.v));
    return true;
  };
  const int n = crossings_with(p, wlo, whi, f.d, f.eps_p, dip, xs, &snap);
  return earliest(xs, n, after, [&f](const T& w) { return pair_time_w(f, w); }, time);
}

// Ramp: the end acceleration u of the first arc, in the frame of ramp.hpp (u' in [a', 0]).
template <class T>
bool solve_ramp(const Context<T>& c, const Shape& sh, const T& after, T& time) {
  T lo, hi;
  if (!ramp_bracket(c.v, c.a, c.vt, c.amax, c.jmax, sh.s1, sh.trap2, lo, hi)) return false;
  const T m(sh.s1);
  auto x = [&c, m](const Dual<T>& um) {
    return ramp_dist_slope(c.v, c.a, T(m * um.x), c.vt, c.amax, c.jmax, T(m * um.d));
  };
  T cuts[kRampCuts];
  const int nc = ramp_cuts(c.v, c.a, c.vt, c.amax, c.jmax, false, cuts);
  T xs[2 * (kRampCuts + 1)];
  const int n = crossings_pieces<kRampCuts>(x, lo, hi, cuts, nc, T(c.pt - c.p), c.eps_p, xs, &c.eps_d);
  return earliest(xs, n, after, [&](const T& um) {
    const Ramp<T> r = ramp(c.v, c.a, T(m * um), c.vt, c.amax, c.jmax);
    return r.ok ? r.duration() : std::numeric_limits<T>::quiet_NaN();
  }, time);
}

// Zero: cruise at s1 vmax between the two halves. The name fixes the halves' shapes as it does
// for the junction profiles (the trees decide them, e.g. 1A.030-032): half 1 a trapezoid at vmax
// where vmax is at or above its trap_thresholds (its peak reaches amax), half 2 likewise. Within
// the velocity precision of a threshold both names are the one profile whose hold is 0.
template <class T>
bool solve_cruise(const Frame<T>& f, const Shape& sh, const T& after, T& time) {
  const TrapThresholds<T> trap = trap_thresholds(f);
  auto named = [&f](bool is_trap, const T& threshold) {
    return is_trap ? !(f.vmax < threshold - f.eps_v) : !(f.vmax > threshold + f.eps_v);
  };
  if (!named(sh.trap1, trap.half1) || !named(sh.trap2, trap.half2)) return false;
  const Half<T> h1 = half(f.v, f.a, f.vmax, f.amax, f.jmax, f.vtol);
  const Half<T> h2 = half_after(f.v, f.a, f.vmax, f.vt, f.amax, f.jmax, f.vtol);
  T tc = (f.d - h1.dist - h2.dist) / f.vmax;
  if (!num::clamp_nonnegative(tc, T(f.eps_p / f.vmax))) return false;
  time = h1.duration() + tc + h2.duration();
  return time > after;
}

// The earliest time later than `after` at which profile `prof` reaches the target from the
// context's state (after = -infinity: its fastest solution); false when there is none. Trees 1B
// and 1C pass the previous tree's time (minus the context's elapsed time): t_begin is the first
// solution after t_min, t_end the first after t_begin (paper Sec. VI-A.2).
template <class T>
bool solve_time(Profile prof, const Context<T>& c, const T& after, T& time) {
  const Shape sh = shape_of(prof);
  if (!sh.valid) return false;
  if (sh.ramp) return solve_ramp(c, sh, after, time);
  const Frame<T> f =
      Frame<T>::make(sh.s1, c.v, c.a, c.vt, T(c.pt - c.p), c.vmax, c.amax, c.jmax, c.eps_p, c.eps_v);
  if (sh.zero) return solve_cruise(f, sh, after, time);
  return solve_junction(f, sh, after, time, c.eps_d);
}

}  // namespace otg::type4
