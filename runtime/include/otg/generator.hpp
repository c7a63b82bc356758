// The online generator (paper Fig. 3): called once per control cycle with the current state and
// target, it recalculates the whole trajectory (Steps 1 and 2) and returns the state one cycle
// ahead (Step 3, eq. 32-33). Feed the output back with Output::pass_to_input.
#pragma once

#include <cstddef>

#include <otg/calculator.hpp>

namespace otg {

template <std::size_t N = 0, class T = double>
class Generator {
 public:
  // N > 0: the DOF count is N. N = 0: pass the DOF count.
  explicit Generator(T cycle_time, std::size_t dofs = N) : cycle_(cycle_time), traj_(dofs) {}

  T cycle_time() const noexcept { return cycle_; }

  // One control cycle. Returns working, finished (the target is reached within this cycle) or
  // an error (then `out` is left unchanged and diagnostic() tells why).
  Result update(const Input<N, T>& in, Output<N, T>& out) noexcept {
    const Result r = calculate(in, traj_, diag_);
    if (r != Result::finished) return r;
    for (std::size_t k = 0; k < in.dofs(); ++k) {
      const MotionState<T> s = traj_.at(k, cycle_);
      out.new_position[k] = s.p;
      out.new_velocity[k] = s.v;
      out.new_acceleration[k] = s.a;
    }
    out.duration = traj_.duration;
    // finished when the target is reached within this cycle; the time left is compared with a
    // rounding tolerance, since it is the difference of times accumulated over many cycles
    return traj_.duration <= cycle_ + num::loose_tol(T(traj_.duration + cycle_)) ? Result::finished
                                                               : Result::working;
  }

  // The trajectory calculated in the last successful update.
  const Trajectory<N, T>& trajectory() const noexcept { return traj_; }
  const Diagnostic& diagnostic() const noexcept { return diag_; }

 private:
  T cycle_;
  Trajectory<N, T> traj_;
  Diagnostic diag_{};
};

}  // namespace otg
