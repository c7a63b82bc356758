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

// Find x in [lo, hi] with f(x) = 0, given that f changes sign over the bracket: f(lo) and f(hi)
// have opposite signs, or one of them lies within `ftol` of 0 (then that end is taken when no
// sign change exists). Returns false when neither holds (no crossing in the bracket).
template <class T, class F>
bool find_root(const F& f, T lo, T hi, const T& ftol, T& x) {
  using std::abs;
  if (!(lo <= hi) || !num::is_finite(lo) || !num::is_finite(hi)) return false;
  T flo = f(Dual<T>(lo)).x, fhi = f(Dual<T>(hi)).x;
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
  x = abs(flo) < abs(fhi) ? lo : hi;
  const T eps = std::numeric_limits<T>::epsilon();
  for (int it = 0; it < 200; ++it) {
    const Dual<T> y = f(Dual<T>::variable(x));
    if (!num::is_finite(y.x)) return false;
    if (y.x == T(0)) return true;
    if ((y.x < T(0)) == rising) lo = x; else hi = x;
    T next = x - y.x / y.d;
    // bisect when Newton leaves the bracket, and every other step after 16 (slow convergence)
    if (!num::is_finite(next) || !(next > lo && next < hi) || (it >= 16 && it % 2 == 1))
      next = lo + (hi - lo) / 2;
    if (abs(next - x) <= T(2) * eps * abs(x) || hi - lo <= T(2) * eps * (abs(lo) + abs(hi))) {
      x = next;
      return true;
    }
    x = next;
  }
  return true;  // the bracket is tiny by now
}

}  // namespace otg::type4
