// Safeguarded Newton's method for one monotone crossing in a bracket (cf. the paper's references
// to Anderson-Bjorck and King for robust root finding). f(x) returns Dual<T>: value and exact
// derivative. Newton steps that leave the current bracket, or do not shrink it fast enough, are
// replaced by bisection, so the iteration always converges; it stops at rounding level.
#pragma once

#include <cmath>
#include <limits>

#include <otg/numeric.hpp>
#include <otg/type4/dual.hpp>

namespace otg::type4 {

// Two Newton steps dp, dn in a row converge quadratically, with the error after dn ~ (dn / dp^2)
// dn^2: true where that is below `rounding`, so dn is the last step worth taking (dp = 0: there
// was no Newton step before).
template <class T>
bool newton_step_is_last(const T& dn, const T& dp, const T& rounding) {
  using std::abs;
  return dp != T(0) && abs(dn) < abs(dp) && abs(dn) * (dn / dp) * (dn / dp) <= rounding;
}

// Find x in [lo, hi] with f(x) = 0, given that f changes sign over the bracket: f(lo) and f(hi)
// have opposite signs, or one of them lies within `ftol` of 0 (then that end is taken when no
// sign change exists). Returns false when neither holds (no crossing in the bracket).
//
// find_root_from: the same with f already evaluated at the ends, ylo = f(Dual<T>::variable(lo))
// and yhi = f(Dual<T>::variable(hi)) (callers that looked at the ends themselves; the iteration
// starts from the end's value and derivative instead of evaluating f there again).
template <class T, class F>
bool find_root_from(const F& f, T lo, T hi, const Dual<T>& ylo, const Dual<T>& yhi, const T& ftol,
                    T& x) {
  using std::abs;
  if (!(lo <= hi) || !num::is_finite(lo) || !num::is_finite(hi)) return false;
  const T flo = ylo.x, fhi = yhi.x;
  if (!num::is_finite(flo) || !num::is_finite(fhi)) return false;
  if (flo == T(0)) { x = lo; return true; }
  if (fhi == T(0)) { x = hi; return true; }
  if ((flo < T(0)) == (fhi < T(0))) {
    // no sign change: accept an end that is on the target within the tolerance
    if (abs(flo) <= ftol && abs(flo) <= abs(fhi)) { x = lo; return true; }
    if (abs(fhi) <= ftol) { x = hi; return true; }
    return false;
  }
  const bool rising = flo < T(0);
  // start at the end with the smaller residual
  const bool from_lo = abs(flo) < abs(fhi);
  x = from_lo ? lo : hi;
  const T eps = std::numeric_limits<T>::epsilon();
  // rtsafe: bisect when Newton leaves the bracket or does not at least halve the step before
  // the last (slow convergence, e.g. next to a square-root end); otherwise keep the Newton step
  T step_old = hi - lo, step = step_old;
  T newton_old = T(0);  // the previous step, if it was Newton's (0: it was not)
  for (int it = 0; it < 200; ++it) {
    const Dual<T> y = it == 0 ? (from_lo ? ylo : yhi) : f(Dual<T>::variable(x));
    if (!num::is_finite(y.x)) return false;
    if (y.x == T(0)) return true;
    if ((y.x < T(0)) == rising) lo = x; else hi = x;
    T next = x - y.x / y.d;
    // converged: the Newton step is below rounding (it may round onto an end of the bracket)
    if (num::is_finite(next) && abs(next - x) <= T(2) * eps * abs(x)) { x = next; return true; }
    if (!num::is_finite(next) || !(next > lo && next < hi) || abs(T(2) * y.x) > abs(step_old * y.d)) {
      next = lo + (hi - lo) / 2;
      newton_old = T(0);
    } else {
      // ... or will be after this step (newton_step_is_last)
      const T dn = next - x;
      if (newton_step_is_last(dn, newton_old, T(eps * abs(next)))) {
        x = next;
        return true;
      }
      newton_old = dn;
    }
    step_old = step;
    step = next - x;
    if (abs(step) <= T(2) * eps * abs(x) || hi - lo <= T(2) * eps * (abs(lo) + abs(hi))) {
      x = next;
      return true;
    }
    x = next;
  }
  return true;  // the bracket is tiny by now
}

// The point in [a, b] where g (a plain function, no derivative) changes sign, given ga = g(a) and
// gb = g(b) of opposite signs: the Anderson-Bjorck variant of false position, which keeps the
// bracket and converges superlinearly (the retained end's value is scaled by 1 - g3/g2, or 1/2,
// so that it does not stall). Stops when the step is below rounding.
template <class T, class G>
T find_sign_change(const G& g, const T& a, const T& b, const T& ga, const T& gb) {
  using std::abs;
  const T eps = std::numeric_limits<T>::epsilon();
  T x1 = a, g1 = ga, x2 = b, g2 = gb;
  for (int it = 0; it < 100; ++it) {
    const T lo = x1 < x2 ? x1 : x2, hi = x1 < x2 ? x2 : x1;
    if (hi - lo <= T(2) * eps * (abs(lo) + abs(hi))) break;
    T x3 = x2 - g2 * (x2 - x1) / (g2 - g1);
    if (!(x3 > lo && x3 < hi)) x3 = lo + (hi - lo) / 2;
    const T g3 = g(x3);
    if (!num::is_finite(g3)) return x3;
    if (g3 == T(0) || abs(x3 - x2) <= T(2) * eps * abs(x3)) return x3;
    if ((g3 < T(0)) != (g2 < T(0))) {
      x1 = x2;
      g1 = g2;
    } else {
      const T m = T(1) - g3 / g2;
      g1 *= m > T(0) ? m : T(0.5);
    }
    x2 = x3;
    g2 = g3;
  }
  return x2;
}

template <class T, class F>
bool find_root(const F& f, T lo, T hi, const T& ftol, T& x) {
  if (!(lo <= hi) || !num::is_finite(lo) || !num::is_finite(hi)) return false;
  const Dual<T> ylo = f(Dual<T>::variable(lo)), yhi = f(Dual<T>::variable(hi));
  return find_root_from(f, lo, hi, ylo, yhi, ftol, x);
}

}  // namespace otg::type4
