// Fill an otg::Input from your own containers and read an otg::Output into them, with the sizes
// checked. Standard library only. Any "DOF range" is accepted: a type with size() and
// operator[] whose elements convert to the value type — std::array, std::vector, std::span,
// and also Eigen vectors, maps, blocks and coefficient-wise expressions (see <otg/eigen.hpp> for
// reading the output as Eigen vectors).
//
//   otg::Input<0> in(dofs);                                    // or Input<N>
//   if (auto d = otg::set_current_state(in, p, v, a); d.code != otg::ErrorCode::none) ...
//   (void)otg::set_target(in, p_target);                       // target velocity 0
//   (void)otg::set_limits(in, v_max, a_max);                   // no jerk limit: Type II
//   ...
//   (void)otg::get_new_state(out, p, v);                       // into existing containers
//
// Sizes: every range must have in.dofs() (or out's DOF count) elements; otherwise the function
// changes nothing and returns {ErrorCode::wrong_dof_count, -1, "<field>"} naming the first
// mismatching field. An Input<0> is not resized: its DOF count is fixed at construction.
// A range whose size is known at compile time (std::array, std::span<T, M>, fixed-size Eigen
// vectors) and differs from N > 0 does not compile. Omitted derivatives are set to zero and an
// omitted jerk limit to +infinity, so each call sets the whole group it names.
// Nothing here allocates or throws (the ranges' size() and operator[] must not throw).
#pragma once

#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <tuple>
#include <type_traits>

#include <otg/parameters.hpp>
#include <otg/result.hpp>

namespace otg {

namespace detail {

// The element count of R if it is known at compile time, 0 otherwise.
template <class R>
constexpr std::size_t static_dof_count() noexcept {
  using U = std::remove_cvref_t<R>;
  if constexpr (requires { U::SizeAtCompileTime; }) {  // Eigen (Dynamic is negative)
    return U::SizeAtCompileTime > 0 ? static_cast<std::size_t>(U::SizeAtCompileTime) : 0;
  } else if constexpr (requires { U::extent; }) {  // std::span
    return U::extent == std::dynamic_extent ? 0 : static_cast<std::size_t>(U::extent);
  } else if constexpr (requires { std::tuple_size<U>::value; }) {  // std::array
    return std::tuple_size<U>::value;
  } else {
    return 0;
  }
}

// Eigen matrices have size() and operator[] too; operator[] is for vectors only.
template <class R>
constexpr bool vector_shaped() noexcept {
  using U = std::remove_cvref_t<R>;
  if constexpr (requires { U::IsVectorAtCompileTime; }) return bool(U::IsVectorAtCompileTime);
  else return true;
}

}  // namespace detail

// A range of per-DOF values readable as T.
template <class R, class T>
concept DofRange = detail::vector_shaped<R>() && requires(const R& r, std::size_t k) {
  { r.size() } -> std::convertible_to<std::size_t>;
  { r[k] } -> std::convertible_to<T>;
};

// A DofRange that may hold the values of an Input<N> / Output<N>: sizes known at compile time
// must equal N (N = 0: any size, checked at run time).
template <class R, class T, std::size_t N>
concept DofRangeFor = DofRange<R, T> && (N == 0 || detail::static_dof_count<R>() == 0 ||
                                         detail::static_dof_count<R>() == N);

// A range of per-DOF values that a T can be written to.
template <class R, class T, std::size_t N>
concept DofDestinationFor =
    detail::vector_shaped<R>() &&
    (N == 0 || detail::static_dof_count<R>() == 0 || detail::static_dof_count<R>() == N) &&
    requires(R& r, std::size_t k, const T& x) {
      { r.size() } -> std::convertible_to<std::size_t>;
      r[k] = x;
    };

namespace detail {

template <class R>
constexpr bool has_dofs(const R& r, std::size_t n) noexcept {
  return static_cast<std::size_t>(r.size()) == n;
}

constexpr Diagnostic wrong_size(const char* field) noexcept {
  return {ErrorCode::wrong_dof_count, -1, field};
}

template <class T, std::size_t N, class R>
constexpr void copy_from(DofVector<T, N>& dst, const R& src) noexcept {
  for (std::size_t k = 0; k < dst.size(); ++k) dst[k] = static_cast<T>(src[k]);
}

template <class T, std::size_t N>
constexpr void fill(DofVector<T, N>& dst, const T& value) noexcept {
  for (std::size_t k = 0; k < dst.size(); ++k) dst[k] = value;
}

template <class T, std::size_t N, class R>
constexpr void copy_to(R& dst, const DofVector<T, N>& src) noexcept {
  for (std::size_t k = 0; k < src.size(); ++k) dst[k] = src[k];
}

}  // namespace detail

// ---- Input -------------------------------------------------------------------------------------

// Current state of motion: position, velocity, acceleration (omitted ones are set to 0).
template <std::size_t N, class T, DofRangeFor<T, N> P, DofRangeFor<T, N> V, DofRangeFor<T, N> A>
[[nodiscard]] constexpr Diagnostic set_current_state(Input<N, T>& in, const P& p, const V& v,
                                                     const A& a) noexcept {
  const std::size_t n = in.dofs();
  if (!detail::has_dofs(p, n)) return detail::wrong_size("current_position");
  if (!detail::has_dofs(v, n)) return detail::wrong_size("current_velocity");
  if (!detail::has_dofs(a, n)) return detail::wrong_size("current_acceleration");
  detail::copy_from<T, N>(in.current_position, p);
  detail::copy_from<T, N>(in.current_velocity, v);
  detail::copy_from<T, N>(in.current_acceleration, a);
  return {};
}

template <std::size_t N, class T, DofRangeFor<T, N> P, DofRangeFor<T, N> V>
[[nodiscard]] constexpr Diagnostic set_current_state(Input<N, T>& in, const P& p,
                                                     const V& v) noexcept {
  const std::size_t n = in.dofs();
  if (!detail::has_dofs(p, n)) return detail::wrong_size("current_position");
  if (!detail::has_dofs(v, n)) return detail::wrong_size("current_velocity");
  detail::copy_from<T, N>(in.current_position, p);
  detail::copy_from<T, N>(in.current_velocity, v);
  detail::fill<T, N>(in.current_acceleration, T(0));
  return {};
}

template <std::size_t N, class T, DofRangeFor<T, N> P>
[[nodiscard]] constexpr Diagnostic set_current_state(Input<N, T>& in, const P& p) noexcept {
  if (!detail::has_dofs(p, in.dofs())) return detail::wrong_size("current_position");
  detail::copy_from<T, N>(in.current_position, p);
  detail::fill<T, N>(in.current_velocity, T(0));
  detail::fill<T, N>(in.current_acceleration, T(0));
  return {};
}

// Target position and velocity (omitted: velocity 0).
template <std::size_t N, class T, DofRangeFor<T, N> P, DofRangeFor<T, N> V>
[[nodiscard]] constexpr Diagnostic set_target(Input<N, T>& in, const P& p, const V& v) noexcept {
  const std::size_t n = in.dofs();
  if (!detail::has_dofs(p, n)) return detail::wrong_size("target_position");
  if (!detail::has_dofs(v, n)) return detail::wrong_size("target_velocity");
  detail::copy_from<T, N>(in.target_position, p);
  detail::copy_from<T, N>(in.target_velocity, v);
  return {};
}

template <std::size_t N, class T, DofRangeFor<T, N> P>
[[nodiscard]] constexpr Diagnostic set_target(Input<N, T>& in, const P& p) noexcept {
  if (!detail::has_dofs(p, in.dofs())) return detail::wrong_size("target_position");
  detail::copy_from<T, N>(in.target_position, p);
  detail::fill<T, N>(in.target_velocity, T(0));
  return {};
}

// Kinematic limits (omitted jerk limit: +infinity, i.e. Type II).
template <std::size_t N, class T, DofRangeFor<T, N> V, DofRangeFor<T, N> A, DofRangeFor<T, N> J>
[[nodiscard]] constexpr Diagnostic set_limits(Input<N, T>& in, const V& max_velocity,
                                              const A& max_acceleration,
                                              const J& max_jerk) noexcept {
  const std::size_t n = in.dofs();
  if (!detail::has_dofs(max_velocity, n)) return detail::wrong_size("max_velocity");
  if (!detail::has_dofs(max_acceleration, n)) return detail::wrong_size("max_acceleration");
  if (!detail::has_dofs(max_jerk, n)) return detail::wrong_size("max_jerk");
  detail::copy_from<T, N>(in.max_velocity, max_velocity);
  detail::copy_from<T, N>(in.max_acceleration, max_acceleration);
  detail::copy_from<T, N>(in.max_jerk, max_jerk);
  return {};
}

template <std::size_t N, class T, DofRangeFor<T, N> V, DofRangeFor<T, N> A>
[[nodiscard]] constexpr Diagnostic set_limits(Input<N, T>& in, const V& max_velocity,
                                              const A& max_acceleration) noexcept {
  const std::size_t n = in.dofs();
  if (!detail::has_dofs(max_velocity, n)) return detail::wrong_size("max_velocity");
  if (!detail::has_dofs(max_acceleration, n)) return detail::wrong_size("max_acceleration");
  detail::copy_from<T, N>(in.max_velocity, max_velocity);
  detail::copy_from<T, N>(in.max_acceleration, max_acceleration);
  detail::fill<T, N>(in.max_jerk, std::numeric_limits<T>::infinity());
  return {};
}

// Selection vector S: which DOFs are considered (paper Sec. III).
template <std::size_t N, class T, DofRangeFor<bool, N> S>
[[nodiscard]] constexpr Diagnostic set_enabled(Input<N, T>& in, const S& enabled) noexcept {
  if (!detail::has_dofs(enabled, in.dofs())) return detail::wrong_size("enabled");
  detail::copy_from<bool, N>(in.enabled, enabled);
  return {};
}

// ---- Output ------------------------------------------------------------------------------------

// Copy the new state into existing containers of the right size (they are not resized).
// Writable views such as std::span or Eigen blocks and maps may be passed as temporaries.
template <std::size_t N, class T, DofDestinationFor<T, N> P, DofDestinationFor<T, N> V,
          DofDestinationFor<T, N> A>
[[nodiscard]] constexpr Diagnostic get_new_state(const Output<N, T>& out, P&& p, V&& v,
                                                 A&& a) noexcept {
  const std::size_t n = out.new_position.size();
  if (!detail::has_dofs(p, n)) return detail::wrong_size("new_position");
  if (!detail::has_dofs(v, n)) return detail::wrong_size("new_velocity");
  if (!detail::has_dofs(a, n)) return detail::wrong_size("new_acceleration");
  detail::copy_to<T, N>(p, out.new_position);
  detail::copy_to<T, N>(v, out.new_velocity);
  detail::copy_to<T, N>(a, out.new_acceleration);
  return {};
}

template <std::size_t N, class T, DofDestinationFor<T, N> P, DofDestinationFor<T, N> V>
[[nodiscard]] constexpr Diagnostic get_new_state(const Output<N, T>& out, P&& p, V&& v) noexcept {
  const std::size_t n = out.new_position.size();
  if (!detail::has_dofs(p, n)) return detail::wrong_size("new_position");
  if (!detail::has_dofs(v, n)) return detail::wrong_size("new_velocity");
  detail::copy_to<T, N>(p, out.new_position);
  detail::copy_to<T, N>(v, out.new_velocity);
  return {};
}

template <std::size_t N, class T, DofDestinationFor<T, N> P>
[[nodiscard]] constexpr Diagnostic get_new_state(const Output<N, T>& out, P&& p) noexcept {
  if (!detail::has_dofs(p, out.new_position.size())) return detail::wrong_size("new_position");
  detail::copy_to<T, N>(p, out.new_position);
  return {};
}

}  // namespace otg
