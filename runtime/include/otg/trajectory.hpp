// The result of one calculation (paper eq. 9): the synchronized trajectory of every DOF, with
// the Step 1 figures that produced it. Fixed-size storage for N > 0.
#pragma once

#include <cstddef>

#include <otg/dof_trajectory.hpp>
#include <otg/parameters.hpp>
#include <otg/sync.hpp>
#include <otg/units.hpp>

namespace otg {

template <std::size_t N = 0, class T = double>
struct Trajectory {
  T duration{};                        // t_sync
  DofVector<DofTiming<T>, N> timing;   // t_min and inoperative interval per DOF (Step 1)
  DofVector<DofTrajectory<T>, N> dof;  // segments per DOF (Step 2)
  DofVector<const char*, N> profile;   // Step 2 profile name per DOF ("" when not selected)
  DofVector<const char*, N> profile_min;  // Step 1 (tree 1A) profile name per DOF
  DofVector<MotionState<T>, N> hold;   // state of a DOF that is not selected (kept as given)
  DofVector<Units, N> units;           // the units each selected DOF was solved in (units.hpp)

  explicit Trajectory(std::size_t dofs = N) {
    detail::init<DofTiming<T>, N>(timing, dofs, DofTiming<T>{});
    detail::init<DofTrajectory<T>, N>(dof, dofs, DofTrajectory<T>{});
    detail::init<const char*, N>(profile, dofs, "");
    detail::init<const char*, N>(profile_min, dofs, "");
    detail::init<MotionState<T>, N>(hold, dofs, MotionState<T>{});
    detail::init<Units, N>(units, dofs, Units{});
  }

  std::size_t dofs() const noexcept { return dof.size(); }

  // State of DOF k at time t after the calculation (Step 3 is this at t = cycle time, eq. 33).
  MotionState<T> at(std::size_t k, const T& t) const noexcept {
    return timing[k].enabled ? dof[k].at(t) : hold[k];
  }
};

}  // namespace otg
