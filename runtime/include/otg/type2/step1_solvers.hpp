// Type II, Step 1: the time of each profile named by the leaves of trees 1A, 1B and 1C, from the
// transformed state of the leaf's context. Each profile's system (cf. eq. 34-50, one order lower)
// reduces to a quadratic in the peak or cruise velocity; all roots are formed, the physically
// valid ones kept, and the tree's kind chooses: the smallest for t_min and t_begin, the largest
// for t_end (paper Sec. VI-A.2).
#pragma once

#include <otg/generated/type2/profiles.hpp>
#include <otg/numeric.hpp>
#include <otg/tree_support.hpp>
#include <otg/type2/context.hpp>

namespace otg::type2 {

using gen::type2::Profile;

template <class T>
struct TimeChoice {
  TreeKind kind;
  bool found = false;
  T best{};
  void offer(const T& t) {
    if (!found || (kind == TreeKind::t_end ? best < t : t < best)) best = t;
    found = true;
  }
};

// Whether the two phases of velocity changes d1, d2 (>= 0) through vx end at the target within
// the precision of their own path.
template <class T>
bool two_phase_reaches(const Context<T>& c, const T& vx, const T& d1, const T& d2) {
  using std::abs;
  const T t1 = d1 / c.amax, t2 = d2 / c.amax;
  const T x1 = t1 * (c.v + vx) / 2, x2 = t2 * (vx + c.vt) / 2;
  const T prec = num::relative_precision(T(abs(x1) + abs(x2))) +
                 T(64) * std::numeric_limits<T>::epsilon() * T(abs(c.p) + abs(c.pt));
  return abs(T(c.pt - c.p - (x1 + x2))) <= prec;
}

// sigma r - w for r = sqrt(r2) >= 0, sigma = +-1, given r2 - w^2 (formed without cancellation):
// where sigma r and w have one sign, the difference of the two is (r2 - w^2) / (r + |w|), which
// keeps its relative precision when r and |w| agree to many digits (a velocity bump of 1e-10
// relative on a cruise at 1.5e7: the direct difference loses 10 digits).
template <class T>
T root_minus(bool sigma_up, const T& r, const T& w, const T& r2_minus_w2) {
  using std::abs;
  const bool same = sigma_up ? w > T(0) : w < T(0);
  if (!same) return sigma_up ? T(r - w) : T(-r - w);
  const T diff = r2_minus_w2 / (r + abs(w));  // r - |w|
  return sigma_up ? diff : T(-diff);
}

// Direct: one phase from v to vt, t = |vt - v| / amax (the leaves' domain puts pt there).
// PosNeg: +amax from v to the peak vp, -amax from vp to vt.
//   amax * (pt - p) = (2 vp^2 - v^2 - vt^2) / 2,  t = (vp - v)/amax + (vp - vt)/amax.
// NegPos: the same with the lowest velocity vl and the signs of the phases exchanged.
template <class T>
void offer_two_phase(const Context<T>& c, bool peak_up, TimeChoice<T>& choice) {
  using std::abs;
  using std::sqrt;
  const T dp = c.pt - c.p;
  // the velocities of the profile: v, vt and the peak (at most sqrt of s, below); vmax is not
  // one of them unless the peak reaches it
  const T vscale = abs(c.v) + abs(c.vt);
  const T vtol = num::tol(vscale);
  T s = peak_up ? T(c.amax * dp + (c.v * c.v + c.vt * c.vt) / 2)
                : T((c.v * c.v + c.vt * c.vt) / 2 - c.amax * dp);
  if (!num::clamp_nonnegative(s, T(vtol * vscale))) return;
  const T r = sqrt(s);
  // s - v^2 and s - vt^2 with the difference of the squares as a product
  const T half_sq = (c.vt - c.v) * (c.vt + c.v) / 2;  // (vt^2 - v^2) / 2
  const T ad = peak_up ? T(c.amax * dp) : T(-c.amax * dp);
  const T s_v = ad + half_sq, s_vt = ad - half_sq;
  for (int k = 0; k < 2; ++k) {
    const T vx = k == 0 ? r : T(-r);
    const T vx_v = root_minus(k == 0, r, c.v, s_v), vx_vt = root_minus(k == 0, r, c.vt, s_vt);
    T d1 = peak_up ? vx_v : T(-vx_v);
    T d2 = peak_up ? vx_vt : T(-vx_vt);
    const bool clamped = d1 < T(0) || d2 < T(0);
    if (!num::clamp_nonnegative(d1, vtol) || !num::clamp_nonnegative(d2, vtol)) continue;
    if (abs(vx) > c.vmax + vtol) continue;
    // A phase clamped from a negative duration moves the profile's end: kept while that end is
    // the target within the precision of the profile's own path (and a few ulps of the
    // positions). The path bound of the problem counts the distances over which v and vt would
    // be taken down, and a profile of two vanishing phases travels none of them (e.g. v = vt =
    // -1.9e7, amax = 9.8e-6, the target 8.3e6 behind: the root vx = -r lies 1e-13 below v, its
    // profile of duration 0 is not the target's; the turn back, 7.7e12 s, is).
    if (clamped && !two_phase_reaches(c, vx, d1, d2)) continue;
    choice.offer(T((d1 + d2) / c.amax));
  }
}

// PosZeroNeg / NegZeroPos: change to the cruise velocity vc = +vmax (resp. -vmax), cruise, change
// to vt. The cruise time follows from the remaining distance.
template <class T>
void offer_cruise(const Context<T>& c, bool up, TimeChoice<T>& choice) {
  using std::abs;
  const T vc = up ? T(c.vmax) : T(-c.vmax);
  const T dp = c.pt - c.p;
  const T vtol = num::tol(T(c.vmax + abs(c.v) + abs(c.vt)));
  T d1 = up ? T(vc - c.v) : T(c.v - vc);
  T d2 = up ? T(vc - c.vt) : T(c.vt - vc);
  if (!num::clamp_nonnegative(d1, vtol) || !num::clamp_nonnegative(d2, vtol)) return;
  // distance of the two acceleration phases, then the cruise covers the rest at vc
  // (differences of squares as products: at v or vt within a few ulps of vc, the squares
  // themselves would round to more than the phase's distance)
  const T d_acc = (vc - c.v) * (vc + c.v) / (2 * (up ? c.amax : T(-c.amax))) +
                  (c.vt - vc) * (c.vt + vc) / (2 * (up ? T(-c.amax) : c.amax));
  T tc = (dp - d_acc) / vc;
  if (!num::clamp_nonnegative(tc, num::tol(T(abs(dp) / c.vmax + (d1 + d2) / c.amax)))) return;
  choice.offer(T((d1 + d2) / c.amax + tc));
}

// Time of profile `prof` for the tree kind `kind`; false when the profile has no valid solution.
template <class T>
bool solve_time(Profile prof, TreeKind kind, const Context<T>& c, T& time) {
  using std::abs;
  TimeChoice<T> choice{kind};
  switch (prof) {
    case Profile::Direct: choice.offer(T(abs(c.vt - c.v) / c.amax)); break;
    case Profile::PosNeg: offer_two_phase(c, true, choice); break;
    case Profile::NegPos: offer_two_phase(c, false, choice); break;
    case Profile::PosZeroNeg: offer_cruise(c, true, choice); break;
    case Profile::NegZeroPos: offer_cruise(c, false, choice); break;
    default: return false;  // not a Step 1 profile of Type II
  }
  if (!choice.found) return false;
  time = choice.best;
  return true;
}

}  // namespace otg::type2
