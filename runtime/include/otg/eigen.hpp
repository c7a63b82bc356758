// Eigen 3.4 support (optional: include this header only if you have Eigen; CMake target
// otg::eigen). The setters of <otg/adapters.hpp> accept Eigen vectors directly; this header adds
// Eigen views of the generator's vectors.
//
//   otg::Input<3> in;                       // fixed DOF count: Eigen::Vector3d (Matrix<T, 3, 1>)
//   otg::Input<0> in(dofs);                 // run-time DOF count: Eigen::VectorXd
//   (void)otg::set_current_state(in, p, v, a);
//   (void)otg::set_target(in, p_target);
//   (void)otg::set_limits(in, v_max, a_max);
//   gen.update(in, out);
//   Eigen::Vector3d p = otg::new_position(out);   // or use the map in place, no copy
//
// otg::EigenVector<N, T> is Eigen::Matrix<T, N, 1> for N > 0 and Eigen::Matrix<T, Dynamic, 1>
// for N = 0 — the vector type matching Input<N, T> / Output<N, T>. otg::as_eigen(x) views any
// of their per-DOF vectors (not `enabled` of Input<0>) as an Eigen::Map, writable if x is.
// A map refers to the storage of the Input/Output and is valid as long as that object is.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <otg/adapters.hpp>
#include <otg/parameters.hpp>

namespace otg {

template <std::size_t N = 0, class T = double>
using EigenVector = Eigen::Matrix<T, N == 0 ? Eigen::Dynamic : static_cast<int>(N), 1>;

template <class T, std::size_t N>
  requires(N > 0)
Eigen::Map<EigenVector<N, T>> as_eigen(std::array<T, N>& x) noexcept {
  return Eigen::Map<EigenVector<N, T>>(x.data());
}

template <class T, std::size_t N>
  requires(N > 0)
Eigen::Map<const EigenVector<N, T>> as_eigen(const std::array<T, N>& x) noexcept {
  return Eigen::Map<const EigenVector<N, T>>(x.data());
}

template <class T>
  requires(!std::same_as<T, bool>)  // std::vector<bool> has no contiguous storage
Eigen::Map<EigenVector<0, T>> as_eigen(std::vector<T>& x) noexcept {
  return Eigen::Map<EigenVector<0, T>>(x.data(), static_cast<Eigen::Index>(x.size()));
}

template <class T>
  requires(!std::same_as<T, bool>)
Eigen::Map<const EigenVector<0, T>> as_eigen(const std::vector<T>& x) noexcept {
  return Eigen::Map<const EigenVector<0, T>>(x.data(), static_cast<Eigen::Index>(x.size()));
}

// Deleted so that a temporary is not viewed: the map would dangle.
template <class T, std::size_t N>
void as_eigen(const std::array<T, N>&&) = delete;
template <class T>
void as_eigen(const std::vector<T>&&) = delete;

// The state one cycle ahead, as read-only Eigen vectors (no copy).
template <std::size_t N, class T>
Eigen::Map<const EigenVector<N, T>> new_position(const Output<N, T>& out) noexcept {
  return as_eigen(out.new_position);
}

template <std::size_t N, class T>
Eigen::Map<const EigenVector<N, T>> new_velocity(const Output<N, T>& out) noexcept {
  return as_eigen(out.new_velocity);
}

template <std::size_t N, class T>
Eigen::Map<const EigenVector<N, T>> new_acceleration(const Output<N, T>& out) noexcept {
  return as_eigen(out.new_acceleration);
}

template <std::size_t N, class T>
void new_position(const Output<N, T>&&) = delete;
template <std::size_t N, class T>
void new_velocity(const Output<N, T>&&) = delete;
template <std::size_t N, class T>
void new_acceleration(const Output<N, T>&&) = delete;

}  // namespace otg
