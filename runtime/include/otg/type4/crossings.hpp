// Where a one-parameter profile family reaches the target: the roots of F(x) = X(x) - d on a
// bracket on which the position X has at most one interior extremum (a junction's dip, pair.hpp;
// a ramp's peak, ramp.hpp). X is a generic callable, evaluated in Dual<T> for Newton's method and
// in Dual<Dual<T>> for the extremum (the root of X', with X'' for Newton).
#pragma once

#include <otg/numeric.hpp>
#include <otg/type4/dual.hpp>
#include <otg/type4/root.hpp>

namespace otg::type4 {

// The interior point of [lo, hi] where X' changes sign, if any, and if X there differs from both
// ends by more than `xtol` (an extremum at an end, within rounding, is none: X' may vanish at an
// end where the family touches its neighbour).
template <class T, class X>
bool stationary_point(const X& x, const T& lo, const T& hi, const T& xtol, T& out) {
  auto slope = [&x](const Dual<T>& z) {
    using DD = Dual<Dual<T>>;
    const DD r = x(DD(Dual<T>(z.x, T(1)), Dual<T>(T(1), T(0))));
    return Dual<T>(r.d.x, r.d.d);  // X', X''
  };
  if (!(lo < hi)) return false;
  // X' is infinite where a phase of the family vanishes (a square root at 0), and it vanishes
  // where the family touches its neighbour, with a sign left to rounding: test it just inside.
  // An extremum closer to an end than that differs from the end's value only at rounding level.
  const T nudge = (hi - lo) * T(1e-6);
  const T a = lo + nudge, b = hi - nudge;
  // the signs of X' at the ends need the first derivative only (the same value as slope's .x)
  const T sa = x(Dual<T>::variable(a)).d, sb = x(Dual<T>::variable(b)).d;
  if (!num::is_finite(sa) || !num::is_finite(sb) || (sa < T(0)) == (sb < T(0))) return false;
  if (!find_root(slope, a, b, T(0), out)) return false;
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
template <class T, class X>
int crossings(const X& x, const T& lo, const T& hi, const T& d, const T& ftol, T out[2]) {
  using std::abs;
  if (!(lo <= hi)) return 0;
  auto f = [&x, &d](const Dual<T>& z) { return x(z) - Dual<T>(d); };
  // the ends with their derivatives: find_root_from starts from them
  const Dual<T> ylo = f(Dual<T>::variable(lo)), yhi = f(Dual<T>::variable(hi));
  const T flo = ylo.x, fhi = yhi.x;
  if (!num::is_finite(flo) || !num::is_finite(fhi)) return 0;
  const bool lo_on = abs(flo) <= ftol, hi_on = abs(fhi) <= ftol;
  const bool change = (flo < T(0)) != (fhi < T(0));
  // neither end on the target and a sign change: one crossing (an extremum would add a pair)
  if (change && !lo_on && !hi_on) return find_root_from(f, lo, hi, ylo, yhi, ftol, out[0]) ? 1 : 0;
  T e;
  if (!stationary_point(x, lo, hi, ftol, e)) {
    // monotone: an end on the target is the root; otherwise there is none (no sign change)
    if (!lo_on && !hi_on) return 0;
    out[0] = lo_on && (!hi_on || abs(flo) <= abs(fhi)) ? lo : hi;
    return 1;
  }
  const Dual<T> ye = f(Dual<T>::variable(e));
  const T fe = ye.x;
  // tangent: the extremum touches the target from the side of the ends (a double root)
  const T fref = lo_on ? fhi : flo;
  if (abs(fe) <= ftol && (fe < T(0)) == (fref < T(0))) { out[0] = e; return 1; }
  int n = 0;
  if (lo_on) out[n++] = lo;
  else if ((flo < T(0)) != (fe < T(0)) && find_root_from(f, lo, e, ylo, ye, ftol, out[n])) ++n;
  if (hi_on) out[n++] = hi;
  else if ((fhi < T(0)) != (fe < T(0)) && find_root_from(f, e, hi, ye, yhi, ftol, out[n])) ++n;
  return n;
}

// The same for X with a few extrema: [lo, hi] is cut into `Pieces` equal parts, each assumed to
// hold at most one extremum (the ramps of ramp.hpp have up to two). Returns up to 2 * Pieces roots.
template <int Pieces, class T, class X>
int crossings_pieces(const X& x, const T& lo, const T& hi, const T& d, const T& ftol, T* out) {
  int n = 0;
  for (int k = 0; k < Pieces; ++k) {
    const T a = lo + (hi - lo) * T(k) / T(Pieces);
    const T b = k + 1 == Pieces ? hi : T(lo + (hi - lo) * T(k + 1) / T(Pieces));
    T r[2];
    const int m = crossings(x, a, b, d, ftol, r);
    for (int i = 0; i < m; ++i)
      if (n == 0 || r[i] > out[n - 1]) out[n++] = r[i];  // a root on a cut is found twice
  }
  return n;
}

// The largest value of X on [lo, hi] (argument), with the same pieces.
template <int Pieces, class T, class X>
T argmax_pieces(const X& x, const T& lo, const T& hi, const T& xtol) {
  T best = lo;
  T vbest = value_of(x(Dual<T>(lo)));
  for (int k = 0; k < Pieces; ++k) {
    const T a = lo + (hi - lo) * T(k) / T(Pieces);
    const T b = k + 1 == Pieces ? hi : T(lo + (hi - lo) * T(k + 1) / T(Pieces));
    T e;
    if (stationary_point(x, a, b, xtol, e)) {
      const T ve = value_of(x(Dual<T>(e)));
      if (ve > vbest) { best = e; vbest = ve; }
    }
    const T vb = value_of(x(Dual<T>(b)));
    if (vb > vbest) { best = b; vbest = vb; }
  }
  return best;
}

}  // namespace otg::type4
