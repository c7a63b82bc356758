// Forward-mode dual numbers: a value and its derivative with respect to one parameter. The Type IV
// solvers evaluate a profile family's position as a function of its parameter in Dual<T>, which
// gives Newton's method the exact derivative of the very expression being solved (no hand-derived
// formula to keep in step with the profile code). Comparisons look at the value only.
#pragma once

#include <cmath>
#include <type_traits>

// The families' slopes are closed-form (half.hpp, ramp.hpp) and enter the solvers as Dual<T>;
// the generic paths (crossings.hpp's stationary_point, dip.hpp) evaluate whole profiles in these
// operators, which GCC does not always inline by itself at -O2/-O3.
#if defined(__GNUC__)
#define OTG_DUAL_INLINE [[gnu::always_inline]] inline
#else
#define OTG_DUAL_INLINE inline
#endif

namespace otg::type4 {

template <class T>
struct Dual {
  T x{};  // value
  T d{};  // derivative
  Dual() = default;
  Dual(const T& value) : x(value) {}  // NOLINT: a constant converts implicitly
  Dual(const T& value, const T& deriv) : x(value), d(deriv) {}
  // numbers of any arithmetic type (also into nested duals, where the value is itself a Dual)
  template <class U, class = std::enable_if_t<std::is_arithmetic_v<U>>>
  explicit Dual(U value) : x(T(value)) {}
  static Dual variable(const T& value) { return {value, T(1)}; }
};

template <class T> OTG_DUAL_INLINE Dual<T> operator-(const Dual<T>& a) { return {-a.x, -a.d}; }
template <class T> OTG_DUAL_INLINE Dual<T> operator+(const Dual<T>& a, const Dual<T>& b) { return {a.x + b.x, a.d + b.d}; }
template <class T> OTG_DUAL_INLINE Dual<T> operator-(const Dual<T>& a, const Dual<T>& b) { return {a.x - b.x, a.d - b.d}; }
template <class T> OTG_DUAL_INLINE Dual<T> operator*(const Dual<T>& a, const Dual<T>& b) { return {a.x * b.x, a.d * b.x + a.x * b.d}; }
template <class T> OTG_DUAL_INLINE Dual<T> operator/(const Dual<T>& a, const Dual<T>& b) {
  // (a/b)' = (a' - (a/b) b') / b: one product fewer than (a' b - a b') / b^2, and no square
  const T q = a.x / b.x;
  return {q, (a.d - q * b.d) / b.x};
}
template <class T> OTG_DUAL_INLINE Dual<T>& operator+=(Dual<T>& a, const Dual<T>& b) { return a = a + b; }
template <class T> OTG_DUAL_INLINE Dual<T>& operator-=(Dual<T>& a, const Dual<T>& b) { return a = a - b; }
template <class T> OTG_DUAL_INLINE Dual<T>& operator*=(Dual<T>& a, const Dual<T>& b) { return a = a * b; }
template <class T> bool operator<(const Dual<T>& a, const Dual<T>& b) { return a.x < b.x; }
template <class T> bool operator>(const Dual<T>& a, const Dual<T>& b) { return a.x > b.x; }
template <class T> bool operator<=(const Dual<T>& a, const Dual<T>& b) { return a.x <= b.x; }
template <class T> bool operator>=(const Dual<T>& a, const Dual<T>& b) { return a.x >= b.x; }

// sqrt(0) has an infinite derivative; the solvers' brackets keep Newton safe there.
template <class T> OTG_DUAL_INLINE Dual<T> sqrt(const Dual<T>& a) {
  using std::sqrt;
  const T r = sqrt(a.x);
  return {r, a.d / (r + r)};
}
template <class T> OTG_DUAL_INLINE Dual<T> abs(const Dual<T>& a) { return a.x < T(0) ? -a : a; }

// The underlying floating-point type of a (nested) dual number.
template <class T> struct scalar_of { using type = T; };
template <class T> struct scalar_of<Dual<T>> { using type = typename scalar_of<T>::type; };

// Products with a floating-point constant (no derivative part): each component scaled.
template <class T>
OTG_DUAL_INLINE Dual<T> operator*(const Dual<T>& a, const typename scalar_of<T>::type& s) {
  return {a.x * s, a.d * s};
}
template <class T>
OTG_DUAL_INLINE Dual<T> operator*(const typename scalar_of<T>::type& s, const Dual<T>& a) {
  return {a.x * s, a.d * s};
}

// The floating-point value of a scalar or of a (nested) dual number.
template <class T> const T& scalar_value(const T& x) { return x; }
template <class T> const typename scalar_of<T>::type& scalar_value(const Dual<T>& x) { return scalar_value(x.x); }
// ... and its replacement (the derivative parts are left as they are)
template <class T> void set_scalar_value(T& x, const T& value) { x = value; }
template <class T, class E> void set_scalar_value(Dual<T>& x, const E& value) { set_scalar_value(x.x, value); }

// The value of a scalar or of a dual number.
template <class T> const T& value_of(const T& x) { return x; }
template <class T> const T& value_of(const Dual<T>& x) { return x.x; }

}  // namespace otg::type4

#undef OTG_DUAL_INLINE
