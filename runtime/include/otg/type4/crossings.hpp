// Where a one-parameter profile family reaches the target: the roots of F(x) = X(x) - d on a
// bracket on which the position X has at most one interior extremum (a junction's dip, pair.hpp),
// or on pieces cut at its extrema (a ramp's, in closed form: ramp.hpp, PieceGrid). X is a
// callable evaluated in Dual<T>: its value and slope at a variable (d = 1), its value at a
// constant (d = 0). The families give their slopes in closed form (half.hpp, ramp.hpp); Newton's
// method finds the roots, the extremum is the root of X'.
#pragma once

#include <otg/numeric.hpp>
#include <otg/type4/dual.hpp>
#include <otg/type4/root.hpp>

namespace otg::type4 {

// The root of X' in [a, b], where X' has opposite signs sa, sb at the ends (Anderson-Bjorck on
// X', root.hpp: no second derivative needed).
template <class T, class X>
bool slope_root(const X& x, const T& a, const T& b, const T& sa, const T& sb, T& out) {
  if (!num::is_finite(sa) || !num::is_finite(sb) || (sa < T(0)) == (sb < T(0))) return false;
  out = find_sign_change([&x](const T& z) { return x(Dual<T>::variable(z)).d; }, a, b, sa, sb);
  return true;
}

// X' is infinite where a phase of the family vanishes (a square root at 0), and it vanishes where
// the family touches its neighbour, with a sign left to rounding: at an end of a search it is
// tested this far inside. An extremum closer to an end than that differs from the end's value only
// at rounding level.
template <class T>
T slope_nudge(const T& lo, const T& hi) {
  return (hi - lo) * T(1e-6);
}

// The interior point of [lo, hi] where X' changes sign, if any, and if X there differs from both
// ends by more than `xtol` (an extremum at an end, within rounding, is none: X' may vanish at an
// end where the family touches its neighbour).
template <class T, class X>
bool stationary_point(const X& x, const T& lo, const T& hi, const T& xtol, T& out) {
  if (!(lo < hi)) return false;
  const T nudge = slope_nudge(lo, hi);
  const T a = lo + nudge, b = hi - nudge;
  // the signs of X' at the ends need the first derivative only (the same value as slope's .x)
  const T sa = x(Dual<T>::variable(a)).d, sb = x(Dual<T>::variable(b)).d;
  if (!num::is_finite(sa) || !num::is_finite(sb) || (sa < T(0)) == (sb < T(0))) return false;
  if (!slope_root(x, a, b, sa, sb, out)) return false;
  const T xe = value_of(x(Dual<T>(out))), xa = value_of(x(Dual<T>(lo))), xb = value_of(x(Dual<T>(hi)));
  return (xe > xa + xtol && xe > xb + xtol) || (xe < xa - xtol && xe < xb - xtol);
}

// The parameters x in [lo, hi] with X(x) = d, for X with at most one interior extremum (at most
// two roots); returns their number, in ascending order. An end within `ftol` of the target is a
// root itself (the root proper may lie a rounding further in or out, where a vanishing half, of
// duration ~ sqrt of the parameter's distance to the end, would make its time differ by far more
// than rounding); the other side of the extremum is searched all the same: a state on the boundary
// of a family (online, states travel on the direct velocity change) has the degenerate solution
// at the end and, beyond the extremum, the one that closes the inoperative interval.
//
// `extremum(e)` gives the interior extremum of X on [lo, hi] (true, e) or says there is none
// (false); it is asked only when the ends do not settle the count. Families whose extremum is
// known in closed form (pair.hpp's dip, step2's monotone cruise) pass it; `crossings` without it
// searches for it (stationary_point). An extremum that differs from an end by no more than `ftol`
// is none (it touches the neighbouring family, within rounding).
//
// crossings_from: the same for F = X - d itself, given its values and slopes at the ends.
template <class T, class F, class Extremum>
int crossings_from(const F& f, const T& lo, const T& hi, const Dual<T>& ylo, const Dual<T>& yhi,
                   const T& ftol, const Extremum& extremum, T out[2], const T* snap_tol = nullptr) {
  using std::abs;
  if (!(lo <= hi)) return 0;
  const T flo = ylo.x, fhi = yhi.x;
  if (!num::is_finite(flo) || !num::is_finite(fhi)) return 0;
  const bool lo_on = abs(flo) <= ftol, hi_on = abs(fhi) <= ftol;
  const T snap = snap_tol != nullptr && *snap_tol < ftol ? *snap_tol : ftol;
  const bool lo_snap = abs(flo) <= snap, hi_snap = abs(fhi) <= snap;
  const bool change = (flo < T(0)) != (fhi < T(0));
  // neither end on the target and a sign change: one crossing (an extremum would add a pair)
  if (change && !lo_on && !hi_on) return find_root_from(f, lo, hi, ylo, yhi, ftol, out[0]) ? 1 : 0;
  T e;
  const bool inside = lo < hi && extremum(e) && e > lo && e < hi;
  bool interior = inside;
  Dual<T> ye;
  if (interior) {
    ye = f(Dual<T>::variable(e));
    interior = num::is_finite(ye.x) && ((ye.x > flo + ftol && ye.x > fhi + ftol) ||
                                        (ye.x < flo - ftol && ye.x < fhi - ftol));
  }
  // `snap_tol` (at most ftol): an end within ftol but not within snap_tol, where F changes sign
  // on the monotone piece it ends, is no root; the crossing proper is solved for. The parameter's
  // distance to that end can be a vanishing half's, whose time grows like a square or cube root
  // of it, so the end's time can be off by far more than the motion's own tolerance allows where
  // ftol (the solvers' precision, relative to the DOF's units) is far coarser than that (a brake
  // from 487 amax with the target 2.8e-13 m away: t_min 7.8e-10 of itself early, and Step 2
  // found no profile within the motion's tolerance at it). Within snap_tol the end is the root,
  // as within ftol without a sign change: the states fed back online lie on a family's end up to
  // rounding, and their crossing proper would move the time by a cube root of that rounding.
  if (!interior) {
    // monotone (or an extremum within ftol of the ends): an end on the target is the root;
    // otherwise there is none (no sign change)
    if (change && !inside && !lo_snap && !hi_snap) return find_root_from(f, lo, hi, ylo, yhi, ftol, out[0]) ? 1 : 0;
    if (!lo_on && !hi_on) return 0;
    out[0] = lo_on && (!hi_on || abs(flo) <= abs(fhi)) ? lo : hi;
    return 1;
  }
  const T fe = ye.x;
  // tangent: the extremum touches the target from the side of the ends (a double root)
  const T fref = lo_on ? fhi : flo;
  if (abs(fe) <= ftol && (fe < T(0)) == (fref < T(0))) { out[0] = e; return 1; }
  int n = 0;
  if (!lo_snap && (flo < T(0)) != (fe < T(0)) && find_root_from(f, lo, e, ylo, ye, ftol, out[n])) ++n;
  else if (lo_on) out[n++] = lo;
  if (!hi_snap && (fhi < T(0)) != (fe < T(0)) && find_root_from(f, e, hi, ye, yhi, ftol, out[n])) ++n;
  else if (hi_on) out[n++] = hi;
  return n;
}

template <class T, class X, class Extremum>
int crossings_with(const X& x, const T& lo, const T& hi, const T& d, const T& ftol,
                   const Extremum& extremum, T out[2], const T* snap_tol = nullptr) {
  if (!(lo <= hi)) return 0;
  auto f = [&x, &d](const Dual<T>& z) { return x(z) - Dual<T>(d); };
  // the ends with their derivatives: find_root_from starts from them
  return crossings_from(f, lo, hi, f(Dual<T>::variable(lo)), f(Dual<T>::variable(hi)), ftol, extremum, out,
                        snap_tol);
}

template <class T, class X>
int crossings(const X& x, const T& lo, const T& hi, const T& d, const T& ftol, T out[2]) {
  return crossings_with(x, lo, hi, d, ftol, [&](T& e) { return stationary_point(x, lo, hi, ftol, e); }, out);
}

// X monotone on [lo, hi]: no extremum to look for.
inline constexpr auto kMonotone = [](auto&) { return false; };

// X with a few extrema at known places: [lo, hi] is cut at the given interior points (the ramps of
// ramp.hpp give theirs in closed form, ramp_cuts) into up to `MaxCuts + 1` pieces, on each of
// which X is monotone. X (with X') is evaluated once at every cut. The slope at a cut tells
// nothing about its piece: at an extremum it vanishes with a sign left to rounding; a piece's
// direction is X' at its midpoint (where the cut misses its extremum by rounding, X turns back
// within that rounding of the cut). Cuts within `merge` of an end or of the cut before are dropped:
// a dip that narrow is rounding-level deep, and a piece that narrow would give a root twice.
template <int MaxCuts, class T>
struct PieceGrid {
  T cut[MaxCuts + 2];
  Dual<T> y[MaxCuts + 2];  // X, X' at the cuts
  int pieces = 0;

  template <class X>
  PieceGrid(const X& x, const T& lo, const T& hi, const T* inner, int n_inner) {
    const T merge = (hi - lo) * T(1e-9);
    cut[0] = lo;
    int n = 1;
    for (int i = 0; i < n_inner && i < MaxCuts; ++i) {
      const T z = inner[i];
      if (!(z > lo + merge && z < hi - merge)) continue;
      int k = n;  // insertion, ascending
      while (k > 1 && cut[k - 1] > z) --k;
      if (!(z - cut[k - 1] > merge) || (k < n && !(cut[k] - z > merge))) continue;
      for (int m = n; m > k; --m) cut[m] = cut[m - 1];
      cut[k] = z;
      ++n;
    }
    cut[n] = hi;
    pieces = n;
    for (int k = 0; k <= pieces; ++k) y[k] = x(Dual<T>::variable(cut[k]));
  }

  // X' in the middle of piece k: its direction.
  template <class X>
  T direction(const X& x, int k) const {
    return x(Dual<T>::variable(T(cut[k] + (cut[k + 1] - cut[k]) / 2))).d;
  }
};

// The roots of X(x) = d on [lo, hi], ascending: up to MaxCuts + 1, one per piece.
template <int MaxCuts, class T, class X>
int crossings_pieces(const X& x, const T& lo, const T& hi, const T* inner, int n_inner, const T& d,
                     const T& ftol, T* out, const T* snap_tol = nullptr) {
  if (!(lo <= hi)) return 0;
  const PieceGrid<MaxCuts, T> g(x, lo, hi, inner, n_inner);
  auto f = [&x, &d](const Dual<T>& z) { return x(z) - Dual<T>(d); };
  int n = 0;
  for (int k = 0; k < g.pieces; ++k) {
    T r[2];
    const int m = crossings_from(f, g.cut[k], g.cut[k + 1], g.y[k] - Dual<T>(d), g.y[k + 1] - Dual<T>(d),
                                 ftol, kMonotone, r, snap_tol);
    for (int i = 0; i < m; ++i)
      if (n == 0 || r[i] > out[n - 1]) out[n++] = r[i];  // a root on a cut is found twice
  }
  return n;
}

// The largest value of X on [lo, hi] (argument): at a cut, the pieces being monotone.
template <int MaxCuts, class T, class X>
T argmax_pieces(const X& x, const T& lo, const T& hi, const T* inner, int n_inner) {
  if (!(lo < hi)) return lo;
  const PieceGrid<MaxCuts, T> g(x, lo, hi, inner, n_inner);
  int best = 0;
  for (int k = 1; k <= g.pieces; ++k)
    if (g.y[k].x > g.y[best].x) best = k;
  return g.cut[best];
}

// The first local maximum of X met walking from `from` towards `to` (either order), with the
// same pieces: `from` itself when X falls (or stays) from there, `to` when X rises all the way.
template <int MaxCuts, class T, class X>
T first_max_pieces(const X& x, const T& from, const T& to, const T* inner, int n_inner) {
  if (from == to) return from;
  const bool up = from < to;
  const T lo = up ? from : to, hi = up ? to : from;
  const PieceGrid<MaxCuts, T> g(x, lo, hi, inner, n_inner);
  for (int i = 0; i < g.pieces; ++i) {
    const int k = up ? i : g.pieces - 1 - i;
    const T slope = g.direction(x, k);
    // rising in the walking direction: X' > 0 walking up, X' < 0 walking down
    if (!(up ? slope > T(0) : slope < T(0))) return g.cut[up ? k : k + 1];
  }
  return to;
}

}  // namespace otg::type4
