// Input and output of the generator (paper Fig. 3 and eq. 14): one value per DOF.
// N > 0: fixed DOF count, std::array storage. N = 0: DOF count chosen at run time (std::vector,
// sized once at construction; nothing is allocated per cycle).
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

namespace otg {

template <class V, std::size_t N>
using DofVector = std::conditional_t<N == 0, std::vector<V>, std::array<V, N>>;

namespace detail {
template <class V, std::size_t N>
void init(DofVector<V, N>& x, std::size_t dofs, const V& value) {
  if constexpr (N == 0) x.assign(dofs, value);
  else x.fill(value);
}
}  // namespace detail

template <std::size_t N = 0, class T = double>
struct Input {
  DofVector<T, N> current_position, current_velocity, current_acceleration;
  DofVector<T, N> target_position, target_velocity;
  DofVector<T, N> max_velocity, max_acceleration;
  DofVector<T, N> max_jerk;        // +infinity (the default) = no jerk limit = Type II
  DofVector<bool, N> enabled;      // selection vector S (default: all selected)

  explicit Input(std::size_t dofs = N) { resize(dofs); }

  std::size_t dofs() const noexcept { return current_position.size(); }

  void resize(std::size_t dofs) {
    for (auto* x : {&current_position, &current_velocity, &current_acceleration, &target_position,
                    &target_velocity, &max_velocity, &max_acceleration})
      detail::init<T, N>(*x, dofs, T(0));
    detail::init<T, N>(max_jerk, dofs, std::numeric_limits<T>::infinity());
    detail::init<bool, N>(enabled, dofs, true);
  }
};

template <std::size_t N = 0, class T = double>
struct Output {
  DofVector<T, N> new_position, new_velocity, new_acceleration;
  T duration{};  // time left to the target from this cycle's input state (t_sync when calculated)
  bool new_calculation = false;  // Steps 1 and 2 ran in this cycle (else the trajectory continued)
  // Time of this cycle's input state on Generator::trajectory(): an integer count of cycles since
  // the calculation times the cycle time (0 when calculated in this cycle). The output state is
  // the trajectory's state one cycle time later.
  T time_since_calculation{};

  explicit Output(std::size_t dofs = N) {
    for (auto* x : {&new_position, &new_velocity, &new_acceleration})
      detail::init<T, N>(*x, dofs, T(0));
  }

  // Feed the output back as the next cycle's current state (paper Fig. 3, dotted part).
  void pass_to_input(Input<N, T>& in) const {
    for (std::size_t k = 0; k < in.dofs(); ++k) {
      in.current_position[k] = new_position[k];
      in.current_velocity[k] = new_velocity[k];
      in.current_acceleration[k] = new_acceleration[k];
    }
  }
};

}  // namespace otg
