// Type IV oracle: dense univariate polynomials and all their real roots in an interval.
//
// The profile families of the oracle (type4_oracle.hpp) reduce to one polynomial equation in one
// unknown of degree <= 6. Its real roots in [lo, hi] are isolated by the derivative cascade: the
// roots of p' (found recursively) split [lo, hi] into pieces on which p is monotone, so each piece
// holds at most one root, found by a safeguarded Newton/bisection iteration wherever p changes
// sign. A critical point where |p| is within its rounding bound is reported as a (double) root:
// tangent roots are exactly the boundaries between families and must not be lost. The method
// needs nothing but +, -, *, / and comparisons, so it runs unchanged in double, long double and
// boost::multiprecision::cpp_bin_float_50 (the precision of the roots follows that of T).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace otg::verify::type4 {

// Polynomial sum c[i] x^i of degree < N (fixed capacity, no allocation).
template <class T, std::size_t N = 13>
struct Poly {
  std::array<T, N> c{};
  int deg = -1;  // -1: the zero polynomial

  Poly() = default;
  Poly(const T& c0) { c[0] = c0; deg = 0; }  // NOLINT (implicit: constants)
  static Poly x() { Poly p; p.c[1] = T(1); p.deg = 1; return p; }
  static Poly linear(const T& c0, const T& c1) { Poly p; p.c[0] = c0; p.c[1] = c1; p.deg = 1; return p; }

  T operator()(const T& x) const {
    T r(0);
    for (int i = deg; i >= 0; --i) r = r * x + c[i];
    return r;
  }
  // sum |c_i| |x|^i: scale of the rounding error of operator()(x)
  T magnitude(const T& x) const {
    using std::abs;
    T r(0);
    const T ax = abs(x);
    for (int i = deg; i >= 0; --i) r = r * ax + abs(c[i]);
    return r;
  }
  Poly derivative() const {
    Poly d;
    for (int i = 1; i <= deg; ++i) d.c[i - 1] = c[i] * T(i);
    d.deg = deg - 1;
    if (d.deg < -1) d.deg = -1;
    return d;
  }
  void normalize() { while (deg >= 0 && c[deg] == T(0)) --deg; }

  friend Poly operator+(Poly a, const Poly& b) {
    for (int i = 0; i <= b.deg; ++i) a.c[i] += b.c[i];
    a.deg = std::max(a.deg, b.deg);
    a.normalize();
    return a;
  }
  friend Poly operator-(Poly a, const Poly& b) {
    for (int i = 0; i <= b.deg; ++i) a.c[i] -= b.c[i];
    a.deg = std::max(a.deg, b.deg);
    a.normalize();
    return a;
  }
  friend Poly operator-(Poly a) {
    for (int i = 0; i <= a.deg; ++i) a.c[i] = -a.c[i];
    return a;
  }
  friend Poly operator*(const Poly& a, const Poly& b) {
    Poly r;
    if (a.deg < 0 || b.deg < 0) return r;
    r.deg = a.deg + b.deg;  // callers stay below N (asserted by construction: degree <= 12)
    for (int i = 0; i <= a.deg; ++i)
      for (int j = 0; j <= b.deg; ++j) r.c[i + j] += a.c[i] * b.c[j];
    r.normalize();
    return r;
  }
  friend Poly operator*(Poly a, const T& s) {
    for (int i = 0; i <= a.deg; ++i) a.c[i] *= s;
    a.normalize();
    return a;
  }
  friend Poly operator*(const T& s, Poly a) { return a * s; }
  friend Poly operator/(Poly a, const T& s) {
    for (int i = 0; i <= a.deg; ++i) a.c[i] /= s;
    return a;
  }
};

namespace detail {

// Root of p in [a, b] where p(a), p(b) have opposite signs (fa = p(a)): Newton steps kept inside
// the bracket, bisection otherwise; stops when the bracket no longer shrinks.
template <class T, std::size_t N>
T bracketed_root(const Poly<T, N>& p, const Poly<T, N>& dp, T a, T b, T fa) {
  using std::abs;
  T x = (a + b) / 2;
  for (int it = 0; it < 400; ++it) {
    const T fx = p(x);
    if (fx == T(0)) return x;
    if ((fx < T(0)) == (fa < T(0))) { a = x; fa = fx; } else { b = x; }
    const T d = dp(x);
    T xn = (d != T(0)) ? T(x - fx / d) : T((a + b) / 2);
    // Newton only while it stays strictly inside the bracket; else bisect
    if (!(a < xn && xn < b)) xn = (a + b) / 2;
    if (xn == x || !(a < b)) return x;
    const T mid = (a + b) / 2;
    if (mid == a || mid == b) return abs(p(a)) < abs(p(b)) ? a : b;  // bracket at rounding level
    x = xn;
  }
  return x;
}

}  // namespace detail

// All real roots of p in [lo, hi] (sorted, near-duplicates merged). Tangent roots are reported
// when |p| at a critical point is within `slack` times its rounding bound.
template <class T, std::size_t N>
std::vector<T> real_roots(Poly<T, N> p, const T& lo, const T& hi, const T& slack = T(64)) {
  using std::abs;
  using std::max;
  std::vector<T> out;
  p.normalize();
  if (p.deg < 1 || !(lo <= hi)) return out;
  const T eps = std::numeric_limits<T>::epsilon();
  // drop leading coefficients below the rounding level everywhere on [lo, hi]
  {
    const T X = max(T(1), max(abs(lo), abs(hi)));
    while (p.deg >= 1) {
      T lead = abs(p.c[p.deg]);
      for (int i = 0; i < p.deg; ++i) lead *= X;
      if (lead <= eps * p.magnitude(X)) { p.c[p.deg] = T(0); p.normalize(); } else break;
    }
    if (p.deg < 1) return out;
  }
  if (p.deg == 1) {
    const T r = -p.c[0] / p.c[1];
    if (lo <= r && r <= hi) out.push_back(r);
    return out;
  }
  const Poly<T, N> dp = p.derivative();
  std::vector<T> pts{lo};
  for (const T& c : real_roots(dp, lo, hi, slack)) pts.push_back(c);
  pts.push_back(hi);
  std::vector<T> f(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) f[i] = p(pts[i]);
  auto tiny = [&](std::size_t i) { return abs(f[i]) <= slack * T(p.deg + 1) * eps * p.magnitude(pts[i]); };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (f[i] == T(0) || tiny(i)) out.push_back(pts[i]);
    if (i + 1 < pts.size() && f[i] != T(0) && f[i + 1] != T(0) && ((f[i] < T(0)) != (f[i + 1] < T(0))))
      out.push_back(detail::bracketed_root(p, dp, pts[i], pts[i + 1], f[i]));
  }
  std::sort(out.begin(), out.end());
  std::vector<T> merged;
  for (const T& r : out)
    if (merged.empty() || abs(r - merged.back()) > T(16) * eps * max(T(1), abs(r))) merged.push_back(r);
  return merged;
}

}  // namespace otg::verify::type4
