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

template <class T, class F>
bool find_root(const F& f, T lo, T hi, const T& ftol, T& x) {
  if (!(lo <= hi) || !num::is_finite(lo) || !num::is_finite(hi)) return false;
  const Dual<T> ylo = f(Dual<T>::variable(lo)), yhi = f(Dual<T>::variable(hi));
  return find_root_from(f, lo, hi, ylo, yhi, ftol, x);
}

}  // namespace otg::type4
