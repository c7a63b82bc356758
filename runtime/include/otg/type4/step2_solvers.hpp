// Type IV, Step 2: a profile that reaches (pt, vt, 0) exactly when the time c.t left until t_sync
// has passed (paper Sec. VI-B, Fig. 13). Every Step 1 family gets one extra constant-velocity phase:
//
//  * cruise family <s1><X>Zero<s2><Y>: half 1 to a junction velocity vj, cruise at vj for
//        tc(vj) = t - T1(vj) - T2(vj) >= 0,  half 2 to vt;
//    position X(vj) = D1 + vj tc + D2 = pt - p                                      (cf. eq. 51-64)
//    (in the frame of half 1 going up; s2 = -s1: vj >= max(o, vt); s2 = s1: o <= vj <= vt).
//  * ramp family <s1>Ramp<s2><Y>Zero: the ramp of ramp.hpp reaches vt early, then cruises at vt:
//        X(u) = R(u) + vt (t - T_ramp(u)).
// The admissible parameters (tc >= 0) form at most two pieces (T has at most one extremum in a
// shape's bracket); in each, X is found by the same safeguarded Newton as Step 1 (crossings.hpp).
// With halves of opposite signs the cruise family is first solved on its closed form, where X is
// concave over the whole bracket (cruise.hpp): Newton's method climbs from the bracket's start.
// Step 2 needs any solution, not the fastest: the first one found is applied to the context, which
// emits the segments, and the final state is checked against the precision contract.
#pragma once

#include <limits>
#include <type_traits>

#include <otg/end_check.hpp>
#include <otg/generated/type4/profiles.hpp>
#include <otg/numeric.hpp>
#include <otg/type4/context.hpp>
#include <otg/type4/crossings.hpp>
#include <otg/type4/cruise.hpp>
#include <otg/type4/dip.hpp>
#include <otg/type4/half.hpp>
#include <otg/type4/pair.hpp>
#include <otg/type4/ramp.hpp>
#include <otg/type4/shape.hpp>

namespace otg::type4 {

using gen::type4::Profile;

namespace step2_detail {

// Pieces of [lo, hi] where time(x) <= t (time with at most one extremum); returns their number.
// `extremum` as in crossings_with. A piece is admissible where time - t <= ttol (loose: online
// states lie on the surfaces only up to the rounding of many cycles); its ends are the roots of
// time = t, where an end of [lo, hi] within `root_tol` of t counts as a root itself. The solvers
// try root_tol = ttol first (an online state whose T(lo) exceeds t by rounding has its solution
// at lo itself; the profile found there is the one of the cycles before), then, when that finds
// no profile, root_tol = tol (rounding): with the loose ttol an end taken as the root drops the
// piece between it and the true root, e.g. [lo, lo + 1.4e-9] at t_min when T(lo) = t - 1.1e-8
// (the t_min profile's junction just above a Tri/Trap threshold).
template <class T, class Time, class Extremum>
int admissible(const Time& time, const T& lo, const T& hi, const T& t, const T& ttol, const T& root_tol,
               const Extremum& extremum, T (&out)[2][2]) {
  if (!(lo <= hi)) return 0;
  T r[2];
  const int n = crossings_with(time, lo, hi, t, root_tol, extremum, r);
  // the breakpoints lo, roots, hi split [lo, hi]; keep the parts whose midpoint is admissible
  T pts[4];
  int m = 0;
  pts[m++] = lo;
  for (int k = 0; k < n; ++k) pts[m++] = r[k];
  pts[m++] = hi;
  int pieces = 0;
  for (int k = 0; k + 1 < m; ++k) {
    // time - t has one sign all over a piece; it is evaluated at an end of [lo, hi] where the
    // piece has one, not at a root: a time with an infinite slope (a half that vanishes there)
    // is off by far more than ttol a rounding away from its root
    const T probe = k == 0 ? pts[0] : (k + 2 == m ? pts[m - 1] : T(pts[k] + (pts[k + 1] - pts[k]) / 2));
    if (value_of(time(Dual<T>(probe))) > t + ttol) continue;
    if (pieces > 0 && out[pieces - 1][1] == pts[k]) { out[pieces - 1][1] = pts[k + 1]; continue; }
    if (pieces == 2) break;
    out[pieces][0] = pts[k];
    out[pieces][1] = pts[k + 1];
    ++pieces;
  }
  return pieces;
}

// A root r of X in an admissible piece [lo, hi] where the phases take longer than t (tc < 0: the
// pieces end where T(r) = t within the loose tolerance ttol). Clamping tc to 0 would move the end
// by r |tc| (the cruise velocity times the excess, e.g. 3.6e-10 at vj = 6.7 with tc = -5.4e-11
// at t_min, where the admissible set is the one point T(r) = t). Newton on T(r) = t moves r there
// instead, which moves the position by X' dr only. Steps are kept while they reduce |T - t|; a
// step beyond [lo, hi] goes to that end instead, kept only while X stays within eps of the
// distance d there: where X is flat within eps over the piece (a long motion whose piece is a
// few ulps of velocity wide) every point of it is a root of X, and the one that ends on time is
// the end where T = t (the Newton step cannot reach it: T is steep there, or has a kink).
template <class T, class Time, class X>
T onto_time(const Time& time, const X& x, const T& d, const T& eps, T r, const T& t, const T& lo, const T& hi) {
  using std::abs;
  Dual<T> y = time(Dual<T>::variable(r));
  for (int k = 0; k < 4 && y.x > t; ++k) {
    if (!(y.d != T(0)) || !num::is_finite(y.d)) break;
    T next = r - (y.x - t) / y.d;
    if (!(next >= lo && next <= hi)) {
      if (!num::is_finite(next)) break;
      next = next < lo ? lo : hi;
      if (next == r || !(abs(value_of(x(Dual<T>(next))) - d) <= eps)) break;
    }
    const Dual<T> yn = time(Dual<T>::variable(next));
    if (!(abs(yn.x - t) < abs(y.x - t))) break;
    r = next;
    y = yn;
  }
  return r;
}

template <class T>
T scale_p(const Context<T>& c) {
  using std::abs;
  return abs(c.p) + abs(c.pt) + (abs(c.v) + abs(c.vt) + c.vmax) * (c.t + c.amax / c.jmax);
}

// The two halves of the cruise family at the last few junction velocities, keyed by vj exactly:
// a solve evaluates T and X at the same points (the bracket's ends for T = t and again for X, the
// roots of T = t as ends of the pieces, the final junction after onto_time), and the halves are
// most of the cost of an evaluation.
template <class T, int N = 4>
struct PairMemo {
  T key[N]{};
  Half<T> h1[N], h2[N];
  int size = 0, next = 0;
  template <class Make>
  void get(const T& vj, Half<T>& a, Half<T>& b, const Make& make) {
    for (int i = 0; i < size; ++i)
      if (key[i] == vj) {
        a = h1[i];
        b = h2[i];
        return;
      }
    make(vj, a, b);
    key[next] = vj;
    h1[next] = a;
    h2[next] = b;
    next = (next + 1) % N;
    if (size < N) ++size;
  }
};

// Apply phases (own-frame jerks) and check the precision contract at the end. The velocity is
// accepted within the halves' velocity precision c.vtol as well: a half whose velocity change
// lies below it vanishes (half.hpp), which leaves up to vtol (the problem's eps_v, from the state
// before a brake) of the velocity undone, more than precision(v_scale) of the braked state.
template <class T>
bool finish(Context<T>& c, const T& p_scale, const T& v_scale) {
  using std::abs;
  const T p_prec = 2 * c.eps_p > num::precision(p_scale) ? T(2 * c.eps_p) : num::precision(p_scale);
  const T v_prec = c.vtol > num::precision(v_scale) ? c.vtol : num::precision(v_scale);
  return abs(c.p - c.pt) <= p_prec && abs(c.v - c.vt) <= v_prec &&
         abs(c.a) <= num::precision(T(c.amax * (1 + c.t))) && abs(c.t) <= num::loose_tol(T(1 + c.elapsed));
}

template <class T>
bool apply_half(Context<T>& c, const T& s, const Half<T>& h) {
  const T j = s * T(h.sign) * c.jmax;
  return c.phase(j, h.t_up) && c.phase(T(0), h.t_hold) && c.phase(T(-j), h.t_down);
}

// Cruise family in the frame mirrored by s1 (half 1 goes up); s2f = s1 * s2.
template <class T>
bool solve_cruise_family(Context<T>& c, const Shape& sh) {
  using std::abs;
  using std::max;
  using std::min;
  const Frame<T> f =
      Frame<T>::make(sh.s1, c.v, c.a, c.vt, T(c.pt - c.p), c.vmax, c.amax, c.jmax, c.eps_p, c.eps_v);
  const int s2f = sh.s1 * sh.s2;
  const T o = reach_velocity(f.v, f.a, f.jmax);
  T lo = o, hi = f.vmax;
  if (s2f < 0) lo = max(lo, f.vt); else hi = min(hi, f.vt);
  const TrapThresholds<T> trap = trap_thresholds(f, s2f < 0);
  if (sh.trap1) lo = max(lo, trap.half1); else hi = min(hi, trap.half1);
  if ((s2f < 0) == sh.trap2) lo = max(lo, trap.half2); else hi = min(hi, trap.half2);
  if (lo > hi) {
    // the ends are velocities reached from v by a|a| / (2 jmax), v maybe the end of a brake from
    // far outside the limits: they round on the scale of the problem's velocities
    if (lo - hi > f.eps_v) return false;
    hi = lo;
  }
  const T t = c.t;
  // The time T(vj) of the halves and the position X(vj) = pair_dist(f, vj) + vj * (t - T(vj)),
  // evaluated in Dual<T> (a variable, d = 1, or a constant, d = 0) with the slopes of half.hpp:
  //   T' = T1' + T2',  X' = D1' + D2' + (t - T) - vj T'
  PairMemo<T> memo;
  auto halves = [&f](const T& vj, Half<T>& h1, Half<T>& h2) {
    h1 = half(f.v, f.a, vj, f.amax, f.jmax, f.vtol);
    h2 = half(vj, T(0), f.vt, f.amax, f.jmax, f.vtol);
  };
  auto slopes = [&f, &memo, &halves](const T& vj, Half<T>& h1, Half<T>& h2) {
    memo.get(vj, h1, h2, halves);
    const HalfSlope<T> s1 = slope_at_end(h1, vj, f.jmax), s2 = slope_at_start(h2, vj, f.jmax);
    return HalfSlope<T>{s1.dist + s2.dist, s1.time + s2.time};
  };
  auto time = [&slopes](const Dual<T>& vj) {
    Half<T> h1, h2;
    const HalfSlope<T> s = slopes(vj.x, h1, h2);
    const T value = h1.duration() + h2.duration();
    return vj.d == T(0) ? Dual<T>(value) : Dual<T>(value, s.time * vj.d);
  };
  auto x = [&slopes, t](const Dual<T>& vj) {
    Half<T> h1, h2;
    const HalfSlope<T> s = slopes(vj.x, h1, h2);
    const T tc = t - (h1.duration() + h2.duration());
    const T value = (h1.dist + h2.dist) + vj.x * tc;
    return vj.d == T(0) ? Dual<T>(value) : Dual<T>(value, (s.dist + tc - vj.x * s.time) * vj.d);
  };
  // The slopes in closed form (half.hpp: a half of peak x has d dist / d vc = vc/x + x/(2 jmax)
  // and d time / d vc = 1/x; half 2 is half 1 run backwards):
  //   s2 = -s1: T' = 1/x1 + 1/x2 > 0, X' = tc + (x1 + x2) / (2 jmax) > 0
  //   s2 = s1:  T' = 1/x1 - 1/x2 (falls as x1 rises and x2 falls: T's one maximum is where
  //             x1 = x2, at vj = (c1 + vt) / 2, c1 = v - a^2 / (2 jmax)),
  //             X' = tc + x1 / (2 jmax) + x2 / (2 jmax) > 0
  // so X is monotone on the admissible pieces and T has at most the one maximum.
  const T t_max_at = (f.v - f.a * f.a / (2 * f.jmax) + f.vt) / 2;
  auto time_extremum = [&](T& e) { e = t_max_at; return s2f > 0; };
  const T p_scale = scale_p(c), v_scale = c.vmax + abs(c.v) + abs(c.vt) + c.amax * c.t;
  const T ttol = num::loose_tol(T(1 + t));
  // The profile of a root r of X found in the admissible piece [plo, phi], applied to the
  // context (true), or the context left as it was (false).
  auto take = [&](T r, const T& plo, const T& phi) {
    r = onto_time(time, x, f.d, f.eps_p, r, t, plo, phi);
    Half<T> h1, h2;
    memo.get(r, h1, h2, halves);
    T tc = t - h1.duration() - h2.duration();
    // A half next to vanishing (vj within ~1e-11 of vt, or of o): its time ~ 2 sqrt(|dv| /
    // jmax) moves by more than |tc| per ulp of vj, so onto_time cannot reach T = t. Its peak then
    // follows from the time left (tc = 0), as in Step 1's z-parametrization (pair.hpp): half 2,
    // x2 = jmax (t - T1) / 2; half 1 (up, from a'), x1 = (jmax (t - T2) + a') / 2. Taken when the
    // half's velocity change is the one to vj within the halves' velocity precision.
    if (tc < T(0) && !h2.trap) {
      const T x2 = f.jmax * (t - h1.duration()) / 2;
      const Half<T> g2 = half_peak(s2f, r, T(0), x2, f.amax, f.jmax);
      if (x2 >= T(0) && !g2.trap && abs(r + T(s2f) * x2 * x2 / f.jmax - f.vt) <= f.vtol) {
        h2 = g2;
        tc = T(0);
      }
    }
    if (tc < T(0) && !h1.trap && h1.sign > 0) {
      const T x1 = (f.jmax * (t - h2.duration()) + f.a) / 2;
      const Half<T> g1 = half_peak(1, f.v, f.a, x1, f.amax, f.jmax);
      if (x1 >= f.a && x1 >= T(0) && !g1.trap &&
          abs(f.v + (x1 * x1 - f.a * f.a / 2) / f.jmax - r) <= f.vtol) {
        h1 = g1;
        tc = T(0);
      }
    }
    if (!num::clamp_nonnegative(tc, num::loose_tol(T(1 + t)))) return false;
    const Context<T> start = c;
    const int segs = c.sink ? c.sink->count : 0;
    const T s(sh.s1);
    // The rounding of the velocities on the scale of this motion (a velocity change above it is
    // a change of the profile, not a rounding).
    const T o1 = reach_velocity(f.v, f.a, f.jmax);
    const T own = num::relative_precision(T(abs(r) + abs(f.v) + abs(f.vt) + f.a * f.a / f.jmax));
    // A jump of the velocity within an eighth of kMotionRel of the motion's largest |v| so far
    // (the segments emitted before, a brake's among them, and the pair) is invisible to the
    // motion's own tolerance (end_check.hpp), which holds the segments' joints as well; looked
    // at only where the jump is above the rounding `own`.
    auto within_motion = [&](const T& jump) {
      T speed = abs(r) + abs(f.vt);
      if (c.sink)
        for (int k = 0; k < c.sink->count; ++k) {
          const T vk = abs(c.sink->segments[static_cast<std::size_t>(k)].v);
          if (vk > speed) speed = vk;
        }
      return jump <= T(kMotionRel / 8) * speed;
    };
    // A cruise runs at the junction velocity itself where the first half ends on it within that
    // jump, not at the half's rounded end state: over a long cruise a rounding of the velocity
    // would carry the position off the target, and a junction at the velocity limit keeps the
    // cruise within it. Otherwise the cruise (or the second half) starts where the first half
    // ends, as the segments integrate: a half dropped within the halves' precision vtol
    // (half.hpp), or one whose peak follows from the time left (above), ends within vtol of the
    // junction, not on it, and a junction set there would be a jump of the velocity beyond the
    // motion's tolerance where the motion is far slower than vtol's scale (finish() holds the end
    // to the target as before).
    auto join = [&](const T& cruise) {
      const T jump = abs(c.v - s * r);
      if (jump <= own || within_motion(jump)) {
        c.v = s * r;
        c.a = T(0);
      }
      return c.phase(T(0), cruise);
    };
    auto build = [&](const Half<T>& g1, const Half<T>& g2, const T& cruise) {
      if (apply_half(c, s, g1) && join(cruise) && apply_half(c, s, g2) && finish(c, p_scale, v_scale))
        return true;
      c = start;
      if (c.sink) c.sink->count = segs;
      return false;
    };
    // A half whose velocity change lies within the halves' precision vtol is dropped (half.hpp),
    // as the trees drop it. Beside a long cruise it can be a real change all the same: a DOF
    // slowed far below its limits cruises at a junction velocity below vtol (vtol scales with
    // vmax), and without its halves the trajectory would jump from rest to the cruise and back.
    // Where the change is above the rounding of the velocities the profile itself passes (not a
    // state on the surface up to rounding, as online), the halves are built exactly: they take
    // their time from the cruise, and the profile is checked as every other.
    const T dv1 = abs(r - o1), dv2 = abs(f.vt - r);
    if ((dv1 <= f.vtol && dv1 > own) || (dv2 <= f.vtol && dv2 > own)) {
      const Half<T> e1 = half(f.v, f.a, r, f.amax, f.jmax, T(0));
      const Half<T> e2 = half(r, T(0), f.vt, f.amax, f.jmax, T(0));
      const T etc = T(t - e1.duration() - e2.duration());
      if ((e1.duration() != h1.duration() || e2.duration() != h2.duration()) && etc >= T(0) &&
          build(e1, e2, etc))
        return true;
    }
    return build(h1, h2, tc);
  };
  // Halves of opposite signs: X is concave and T rises over the bracket (cruise.hpp), so Newton's
  // method on X in closed form climbs from lo to the root; its profile, built from the halves and
  // checked like every other, is taken when it ends on the target. Otherwise (a root beyond the
  // admissible piece, a bracket of one point, the roundings next to a vanishing half) the
  // general search below decides.
  if (s2f < 0 && lo < hi) {
    auto point = [&f, &sh, t](const T& vj) {
      return cruise_point(f.v, f.a, f.vt, f.amax, f.jmax, sh.trap1, sh.trap2, t, vj);
    };
    T r;
    if (rising_root(point, lo, hi, f.d, ttol, r) && take(r, lo, hi)) return true;
  }
  for (const T& root_tol : {ttol, num::tol(T(1 + t))}) {
    T pieces[2][2];
    const int np = admissible(time, lo, hi, t, ttol, root_tol, time_extremum, pieces);
    for (int k = 0; k < np; ++k) {
      T r[2];
      // (an end within eps_p but not within eps_d of the target is no crossing where X changes
      // sign on the piece, crossings_from: a cruise of 3920 s after a brake from 487 amax took
      // the end and missed the motion's tolerance by 1.6 times)
      const int n = crossings_with(x, pieces[k][0], pieces[k][1], f.d, f.eps_p, kMonotone, r, &c.eps_d);
      for (int i = 0; i < n; ++i)
        if (take(r[i], pieces[k][0], pieces[k][1])) return true;
    }
  }
  return false;
}

// Ramp, then cruise at vt.
template <class T>
bool solve_ramp_cruise(Context<T>& c, const Shape& sh) {
  using std::abs;
  T lo, hi;
  if (!ramp_bracket(c.v, c.a, c.vt, c.amax, c.jmax, sh.s1, sh.trap2, lo, hi)) return false;
  const T m(sh.s1);
  const T t = c.t;
  // the ramp's time T(u) and X(u) = R(u) + vt (t - T(u)), with the slopes of ramp.hpp, in Dual<T>
  auto time = [&c, m](const Dual<T>& um) {
    const T u = m * um.x;
    const Ramp<T> r = ramp(c.v, c.a, u, c.vt, c.amax, c.jmax);
    if (um.d == T(0)) return Dual<T>(r.duration());
    return Dual<T>(r.duration(), ramp_slope(c.v, c.a, u, c.vt, c.amax, c.jmax, r).time * m * um.d);
  };
  auto x = [&c, m, t](const Dual<T>& um) {
    const T u = m * um.x;
    const Ramp<T> r = ramp(c.v, c.a, u, c.vt, c.amax, c.jmax);
    const T value = r.dist + c.vt * (t - r.duration());
    if (um.d == T(0)) return Dual<T>(value);
    const RampSlope<T> sl = ramp_slope(c.v, c.a, u, c.vt, c.amax, c.jmax, r);
    return Dual<T>(value, (sl.dist - c.vt * sl.time) * m * um.d);
  };
  const T ttol = num::loose_tol(T(1 + t));
  auto time_extremum = [&](T& e) { return stationary_point(time, lo, hi, ttol, e); };
  const T p_scale = scale_p(c), v_scale = c.vmax + abs(c.v) + abs(c.vt) + c.amax * c.t;
  T cuts[kRampCuts];
  const int nc = ramp_cuts(c.v, c.a, c.vt, c.amax, c.jmax, true, cuts);
  for (const T& root_tol : {ttol, num::tol(T(1 + t))}) {
  T pieces[2][2];
  const int np = admissible(time, lo, hi, t, ttol, root_tol, time_extremum, pieces);
  for (int k = 0; k < np; ++k) {
    T r[2 * (kRampCuts + 1)];
    const int n = crossings_pieces<kRampCuts>(x, pieces[k][0], pieces[k][1], cuts, nc, T(c.pt - c.p),
                                              c.eps_p, r);
    for (int i = 0; i < n; ++i) {
      r[i] = onto_time(time, x, T(c.pt - c.p), c.eps_p, r[i], t, pieces[k][0], pieces[k][1]);
      const Ramp<T> rp = ramp(c.v, c.a, T(m * r[i]), c.vt, c.amax, c.jmax);
      if (!rp.ok) continue;
      T tc = t - rp.duration();
      if (!num::clamp_nonnegative(tc, num::loose_tol(T(1 + t)))) continue;
      const Context<T> start = c;
      const int segs = c.sink ? c.sink->count : 0;
      const T j = m * c.jmax;
      if (c.phase(j, rp.t_up) && c.phase(T(-j), rp.t_mid) && c.phase(T(0), rp.t_hold) &&
          c.phase(j, rp.t_end) && (c.v = c.vt, c.a = T(0), c.phase(T(0), tc)) &&
          finish(c, p_scale, v_scale))
        return true;
      c = start;
      if (c.sink) c.sink->count = segs;
    }
  }
  }
  return false;
}

// Dip family: both halves of sign s1 (s2 = s1) without a = 0 between them (dip.hpp). The dip
// acceleration a_d is found on a grid of the range where the shape's square root is real
// (dip_ranges), refined by safeguarded Newton; the grid finds every piece of that range where the
// position crosses the target, also when the peaks' limits make only part of it valid.
// The grid (fractions of the range) is dense at both ends, where the two Tri-Tri branches meet and
// where the peaks reach their limits.
inline constexpr double kDipGrid[] = {0, 1e-6, 1e-4, 1e-3, 0.01, 0.03, 0.07, 0.15, 0.25, 0.375, 0.5,
                                      0.625, 0.75, 0.85, 0.93, 0.97, 0.99, 0.999, 0.9999, 0.999999, 1};
inline constexpr int kDipGridSize = sizeof(kDipGrid) / sizeof(kDipGrid[0]);

template <class T>
bool solve_dip(Context<T>& c, const Shape& sh) {
  using std::abs;
  if (sh.s2 != sh.s1) return false;
  const T m(sh.s1);
  const T v = m * c.v, a = m * c.a, vt = m * c.vt, d = m * (c.pt - c.p), t = c.t;
  const T A = c.amax, J = c.jmax;
  const T tol = num::tol(T(A + J * t));
  const T p_scale = scale_p(c), v_scale = c.vmax + abs(c.v) + abs(c.vt) + c.amax * c.t;
  auto apply = [&](const Dip<T>& x) {
    const Context<T> start = c;
    const int segs = c.sink ? c.sink->count : 0;
    const T j = m * J;
    if (c.phase(j, x.t1) && c.phase(T(0), x.h1) && c.phase(T(-j), x.t2) && c.phase(j, x.t3) &&
        c.phase(T(0), x.h2) && c.phase(T(-j), x.t4) && finish(c, p_scale, v_scale))
      return true;
    c = start;
    if (c.sink) c.sink->count = segs;
    return false;
  };
  if (sh.trap1 && sh.trap2) {
    const Dip<T> x = dip_trap_trap(v, a, vt, d, t, A, J, tol);
    return x.ok && apply(x);
  }
  DipShape shapes[2];
  int ns = 0;
  if (!sh.trap1 && !sh.trap2) { shapes[ns++] = DipShape::tri_tri_hi; shapes[ns++] = DipShape::tri_tri_lo; }
  else if (sh.trap1) shapes[ns++] = DipShape::trap_tri;
  else shapes[ns++] = DipShape::tri_trap;
  for (int k = 0; k < ns; ++k) {
    const DipShape shape = shapes[k];
    auto f = [&](const auto& ad) {
      using S = std::decay_t<decltype(ad)>;
      const Dip<S> x = dip(S(v), S(a), S(vt), S(t), S(A), S(J), ad, shape, S(tol), S(c.vmax));
      return x.ok ? S(x.dist - S(d)) : S(std::numeric_limits<T>::quiet_NaN());
    };
    T ranges[2][2];
    const int nr = dip_ranges(v, a, vt, t, A, J, shape, ranges);
    auto try_root = [&](const T& x0, const T& x1) {
      T r;
      auto fd = [&f](const Dual<T>& z) { return f(z); };
      if (!find_root(fd, x0, x1, c.eps_p, r)) return false;
      const Dip<T> x = dip(v, a, vt, t, A, J, r, shape, tol, c.vmax);
      return x.ok && abs(x.dist - d) <= 2 * c.eps_p && apply(x);
    };
    for (int q = 0; q < nr; ++q) {
      const T lo = ranges[q][0], hi = ranges[q][1];
      T prev_x = lo, prev_f = f(lo);
      for (int i = 1; i < kDipGridSize; ++i) {
        const T xi = i + 1 == kDipGridSize ? hi : T(lo + (hi - lo) * T(kDipGrid[i]));
        const T fi = f(xi);
        const bool v0 = num::is_finite(prev_f), v1 = num::is_finite(fi);
        if (v0 && v1) {
          if (((prev_f < T(0)) != (fi < T(0)) || fi == T(0)) && try_root(prev_x, xi)) return true;
        } else if (v0 != v1) {
          // a validity boundary in between: find it, then look for a crossing on the valid side
          T good = v0 ? prev_x : xi, bad = v0 ? xi : prev_x;
          for (int it = 0; it < 48; ++it) {
            const T mid = good + (bad - good) / 2;
            if (num::is_finite(f(mid))) good = mid; else bad = mid;
          }
          const T fg = f(good), fe = v0 ? prev_f : fi;
          if (((fg < T(0)) != (fe < T(0)) || fg == T(0)) &&
              try_root(v0 ? prev_x : good, v0 ? good : xi))
            return true;
        }
        prev_x = xi;
        prev_f = fi;
      }
    }
  }
  if (sh.trap1 || sh.trap2) return false;
  // Tri-Tri next to a branch point of its square root (x1 = x2): in the split r = x1 - x2
  // (dip_split), on a grid of [-R, R], R the split 1% of 2 amax into the real range of a_d
  const T b = -(J * t + a), cq = 2 * J * (vt - v) + a * a - (J * t + a) * (J * t + a) / 4;
  const T disc0 = b * b - 4 * cq;
  if (!(disc0 > T(0))) return false;
  using std::sqrt;
  for (int side : {1, -1}) {
    const T ad_e = (-b + T(side) * sqrt(disc0)) / 2;
    if (!(ad_e > -A && ad_e < A)) continue;
    const T ad_r = ad_e + T(side) * T(0.02) * A;
    const T r2 = ad_r * ad_r + b * ad_r + cq;
    if (!(r2 > T(0))) continue;
    const T R = sqrt(r2);
    auto g = [&](const auto& r) {
      using S = std::decay_t<decltype(r)>;
      const Dip<S> x = dip_split(S(v), S(a), S(vt), S(t), S(A), S(J), r, side, S(tol), S(c.vmax));
      return x.ok ? S(x.dist - S(d)) : S(std::numeric_limits<T>::quiet_NaN());
    };
    constexpr double kSplitGrid[] = {-1, -0.5, -0.1, -0.01, -1e-3, -1e-4, -1e-6, -1e-9, 0,
                                     1e-9, 1e-6, 1e-4, 1e-3, 0.01, 0.1, 0.5, 1};
    T prev_r = R * T(kSplitGrid[0]), prev_g = g(prev_r);
    for (std::size_t i = 1; i < sizeof(kSplitGrid) / sizeof(kSplitGrid[0]); ++i) {
      const T ri = R * T(kSplitGrid[i]), gi = g(ri);
      if (num::is_finite(prev_g) && num::is_finite(gi) && ((prev_g < T(0)) != (gi < T(0)) || gi == T(0))) {
        T root;
        auto gd = [&g](const Dual<T>& z) { return g(z); };
        if (find_root(gd, prev_r, ri, c.eps_p, root)) {
          const Dip<T> x = dip_split(v, a, vt, t, A, J, root, side, tol, c.vmax);
          if (x.ok && abs(x.dist - d) <= 2 * c.eps_p && apply(x)) return true;
        }
      }
      prev_r = ri;
      prev_g = gi;
    }
  }
  return false;
}

}  // namespace step2_detail

// Apply profile `prof` for the time c.t; false (context unchanged) when it has no solution.
template <class T>
bool solve_profile(Profile prof, Context<T>& c) {
  const Shape sh = shape_of(prof);
  if (!sh.valid) return false;
  if (sh.ramp) return sh.end_zero && step2_detail::solve_ramp_cruise(c, sh);
  if (sh.dip) return step2_detail::solve_dip(c, sh);
  if (!sh.zero) return false;  // every other Step 2 profile has a constant-velocity phase
  return step2_detail::solve_cruise_family(c, sh);
}

}  // namespace otg::type4
