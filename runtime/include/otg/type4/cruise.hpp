// The cruise family of Step 2 with halves of opposite signs (step2_solvers.hpp: <s1><X>Zero<s2><Y>,
// s2 = -s1), in the frame mirrored by s1: half 1 goes up from (v, a) to (vj, 0), a cruise at vj
// for tc = t - T1 - T2, half 2 goes down from (vj, 0) to (vt, 0). Its position in closed form:
// a half of duration T_i moves vj T_i less its velocity deficit Def_i = integral of (vj - v)
// over the half, so
//     X(vj) = vj t - Def1(vj) - Def2(vj),      X'(vj) = t - Def1' - Def2'.
// With jerk J = jmax, the limit A = amax, and the phases of half.hpp (integrated as eq. 5-7):
//   half 1, Tri of peak x1 (x1^2 = J (vj - v) + a^2 / 2):  Def1 = (x1^2 (x1 - a) + a^3 / 6) / J^2
//   half 1, Trap (up tu = (A - a) / J, hold h1):
//       Def1 = A^3 / (6 J^2) + A^2 h1 / (2 J) + A h1^2 / 2 + (A^2 / (2 J) + A h1) tu + A tu^2 / 2 - J tu^3 / 6
//   half 2, Tri of peak x2 (x2^2 = J (vj - vt)):            Def2 = x2^3 / J^2
//   half 2, Trap (hold h2):                                  Def2 = A^3 / J^2 + 3 A^2 h2 / (2 J) + A h2^2 / 2
// and Def_i' = T_i - x_i / (2 J) (x_i the peak, A on a trapezoid; half.hpp's slopes), so
//     X' = tc + (x1 + x2) / (2 J),   X'' = (x1' + x2') / (2 J) - T' < 0
// (x' = J / (2 x) on a triangle, 0 on a trapezoid; T' = 1/x1 + 1/x2): over a shape's bracket T
// rises and X is concave. Two square roots and a few products, where the halves themselves
// (half()) take their phases, clamps and three integrations each.
#pragma once

#include <cmath>
#include <limits>

#include <otg/numeric.hpp>
#include <otg/type4/root.hpp>

namespace otg::type4 {

template <class T>
struct CruisePoint {
  T x, slope;  // X(vj), X'(vj)
  T tc;        // the cruise's duration t - T1 - T2 (negative: not admissible)
};

// X, X' and tc of the cruise family (s2 = -s1, mirrored frame) at junction vj, for the time t.
template <class T>
CruisePoint<T> cruise_point(const T& v, const T& a, const T& vt, const T& amax, const T& jmax, bool trap1,
                            bool trap2, const T& t, const T& vj) {
  using std::sqrt;
  const T J = jmax, A = amax, ij = T(1) / jmax;
  T def1, ddef1, t1;
  if (!trap1) {
    const T x1s = J * (vj - v) + a * a / 2;
    const T x1 = x1s > T(0) ? T(sqrt(x1s)) : T(0);
    def1 = (x1 * x1 * (x1 - a) + a * a * a / 6) * ij * ij;
    ddef1 = (3 * x1 - 2 * a) * ij / 2;
    t1 = (2 * x1 - a) * ij;
  } else {
    const T tu = (A - a) * ij;
    const T h1 = (vj - v - (2 * A * A - a * a) * ij / 2) / A;
    def1 = A * A * A * ij * ij / 6 + A * A * h1 * ij / 2 + A * h1 * h1 / 2 + (A * A * ij / 2 + A * h1) * tu +
           A * tu * tu / 2 - J * tu * tu * tu / 6;
    ddef1 = tu + h1 + A * ij / 2;
    t1 = tu + h1 + A * ij;
  }
  T def2, ddef2, t2;
  if (!trap2) {
    const T x2s = J * (vj - vt);
    const T x2 = x2s > T(0) ? T(sqrt(x2s)) : T(0);
    def2 = x2 * x2 * x2 * ij * ij;
    ddef2 = 3 * x2 * ij / 2;
    t2 = 2 * x2 * ij;
  } else {
    const T h2 = (vj - vt - A * A * ij) / A;
    def2 = A * A * A * ij * ij + 3 * A * A * h2 * ij / 2 + A * h2 * h2 / 2;
    ddef2 = 3 * A * ij / 2 + h2;
    t2 = 2 * A * ij + h2;
  }
  return {vj * t - def1 - def2, t - ddef1 - ddef2, t - t1 - t2};
}

// The root of X(vj) = d in [lo, hi] by Newton's method from lo, for X concave and rising from lo
// (cruise_point): from a point where X < d every tangent lies above X, so each step stays short
// of the root and the iterates climb to it. The root is admissible only if every iterate is (T
// rises): an iterate with tc < -ttol ends the search. Stops where the step is below the rounding
// of the bracket's velocities, or where two steps in a row show it will be (root.hpp,
// newton_step_is_last). False (no root taken): X(lo) > d, a slope that is not positive, a step
// beyond hi, an iterate not admissible; the general search then decides.
template <class T, class X>
bool rising_root(const X& x, const T& lo, const T& hi, const T& d, const T& ttol, T& r) {
  using std::abs;
  const T rounding = std::numeric_limits<T>::epsilon() * (abs(lo) + abs(hi));
  r = lo;
  T dp(0);
  for (int it = 0; it < 40; ++it) {
    const auto y = x(r);
    if (!(y.tc >= -ttol)) return false;
    const T f = y.x - d;
    if (f >= T(0)) return it > 0 || f == T(0);  // on the root, or past it by rounding
    if (!(y.slope > T(0)) || !num::is_finite(y.slope)) return false;
    const T next = r - f / y.slope;
    if (!(next <= hi)) return false;
    const T dn = next - r;
    const bool last = !(abs(dn) > T(2) * rounding) || newton_step_is_last(dn, dp, rounding);
    dp = dn;
    r = next;
    if (last) return true;
  }
  return false;
}

}  // namespace otg::type4
