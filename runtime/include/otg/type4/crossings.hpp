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
// two roots); returns their number.
template <class T, class X>
int crossings(const X& x, const T& lo, const T& hi, const T& d, const T& ftol, T out[2]) {
  using std::abs;
  if (!(lo <= hi)) return 0;
  auto f = [&x, &d](const Dual<T>& z) { return x(z) - Dual<T>(d); };
  // the ends with their derivatives: find_root_from starts from them
  const Dual<T> ylo = f(Dual<T>::variable(lo)), yhi = f(Dual<T>::variable(hi));
  const T flo = ylo.x, fhi = yhi.x;
  if (!num::is_finite(flo) || !num::is_finite(fhi)) return 0;
  // An end on the target within the tolerance is taken itself for the root next to it: the root
  // proper may lie a rounding further in, where a vanishing half (duration ~ sqrt of the
  // parameter's distance to the end) would make its time differ by far more than rounding.
  const bool lo_on = abs(flo) <= ftol, hi_on = abs(fhi) <= ftol;
  if ((flo < T(0)) != (fhi < T(0)) || flo == T(0) || fhi == T(0)) {
    if (lo_on || hi_on) { out[0] = lo_on && (!hi_on || abs(flo) <= abs(fhi)) ? lo : hi; return 1; }
    return find_root_from(f, lo, hi, ylo, yhi, ftol, out[0]) ? 1 : 0;
  }
  T e;
  if (!stationary_point(x, lo, hi, ftol, e)) {
    // monotone: an end within the tolerance is a root
    if (abs(flo) <= ftol || abs(fhi) <= ftol) return find_root_from(f, lo, hi, ylo, yhi, ftol, out[0]) ? 1 : 0;
    return 0;
  }
  const Dual<T> ye = f(Dual<T>::variable(e));
  const T fe = ye.x;
  if (abs(fe) <= ftol && (fe < T(0)) == (flo < T(0))) { out[0] = e; return 1; }  // tangent
  if ((fe < T(0)) == (flo < T(0))) {
    // no crossing inside: an end on the target within the tolerance is a root (a state on the
    // boundary of the family, e.g. on the direct velocity change)
    int n = 0;
    if (abs(flo) <= ftol) out[n++] = lo;
    if (abs(fhi) <= ftol) out[n++] = hi;
    return n;
  }
  int n = 0;
  if (lo_on) out[n++] = lo;
  else if (find_root_from(f, lo, e, ylo, ye, ftol, out[n])) ++n;
  if (hi_on) out[n++] = hi;
  else if (find_root_from(f, e, hi, ye, yhi, ftol, out[n])) ++n;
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
