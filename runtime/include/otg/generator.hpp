// The online generator (paper Fig. 3): called once per control cycle with the current state and
// target, it returns the state one cycle ahead (Step 3, eq. 32-33). Feed the output back with
// Output::pass_to_input.
//
// Replanning::on_change (the default): a cycle whose input is the previous cycle's input with the
// current state replaced by the previous output (the output fed back; targets, limits and the
// selection vector unchanged) continues the stored trajectory: the next state is read from it at
// (n + 1) cycle times after the calculation, n an integer cycle count, and nothing is calculated.
// Any other input (a new target or limit, a DOF switched on or off, a measured state, the sensor
// event of Fig. 19) is calculated anew (Steps 1 and 2) in that same cycle. The states driven are
// then exactly those of the trajectory shown (trajectory()), and t_sync stays constant.
//
// Replanning::every_cycle: Steps 1 and 2 run in every cycle from the fed-back state (the paper's
// loop). The fed-back position carries its own rounding (up to ulp(p) / 2 per cycle), and the
// trajectory follows it, so the time left drifts by at most about cycles * ulp(p) / (2 |v|) plus
// the calculation's own time precision (README, "Online generator"). A fed-back state is solved
// in the units of the calculation it came from (units_for), so that the tolerances keep the
// scale of the motion whose rounding the state carries while its remaining path shrinks.
#pragma once

#include <cstddef>

#include <otg/calculator.hpp>

namespace otg {

enum class Replanning {
  on_change,    // continue the stored trajectory while the input is the fed-back output
  every_cycle,  // calculate in every cycle (paper Fig. 3)
};

template <std::size_t N = 0, class T = double>
class Generator {
 public:
  // N > 0: the DOF count is N. N = 0: pass the DOF count.
  explicit Generator(T cycle_time, std::size_t dofs = N, Replanning mode = Replanning::on_change)
      : cycle_(cycle_time), mode_(mode), traj_(dofs), expected_(dofs) {}
  Generator(T cycle_time, Replanning mode) requires(N > 0) : Generator(cycle_time, N, mode) {}

  T cycle_time() const noexcept { return cycle_; }
  Replanning replanning() const noexcept { return mode_; }
  // Takes effect from the next update().
  void set_replanning(Replanning mode) noexcept { mode_ = mode; }
  // The next update() calculates anew whatever its input.
  void reset() noexcept { planned_ = false; }

  // One control cycle. Returns working, finished (the target is reached within this cycle) or
  // an error (then `out` is left unchanged, diagnostic() tells why, and the next cycle calculates
  // anew). on_change: past the end of the trajectory the state moves on with the target velocity
  // (and the result stays finished) until the input changes.
  Result update(const Input<N, T>& in, Output<N, T>& out) noexcept {
    const bool fed_back = planned_ && continues(in);
    if (fed_back && mode_ == Replanning::on_change) {
      ++cycles_;
    } else {
      planned_ = false;
      // the units of the calculation fed back are traj_'s own: calculate_in reads each DOF's
      // before it writes that DOF's new ones
      const Result r = detail::calculate_in<N, T>(in, traj_, diag_, fed_back ? &traj_.units : nullptr);
      if (r != Result::finished) return r;
      cycles_ = 0;
    }
    const T elapsed = T(cycles_) * cycle_;  // time of the input state on trajectory()
    const T next = T(cycles_ + 1) * cycle_;
    for (std::size_t k = 0; k < in.dofs(); ++k) {
      const MotionState<T> s = traj_.at(k, next);
      out.new_position[k] = s.p;
      out.new_velocity[k] = s.v;
      out.new_acceleration[k] = s.a;
    }
    out.duration = traj_.duration - elapsed;
    if (!(out.duration > T(0))) out.duration = T(0);
    out.new_calculation = cycles_ == 0;
    out.time_since_calculation = elapsed;
    remember(in, out);
    // finished when the target is reached within this cycle; the time left is compared with a
    // rounding tolerance, since in every_cycle mode it is the difference of times accumulated
    // over many cycles
    return traj_.duration <= next + num::loose_tol(T(traj_.duration + next)) ? Result::finished
                                                                             : Result::working;
  }

  // The trajectory calculated in the last calculating update (time 0 = that cycle's input state).
  const Trajectory<N, T>& trajectory() const noexcept { return traj_; }
  const Diagnostic& diagnostic() const noexcept { return diag_; }

 private:
  // The input of the next cycle that continues the trajectory: this one with its output fed back.
  // Same-size assignments: no allocation, also for N = 0.
  void remember(const Input<N, T>& in, const Output<N, T>& out) noexcept {
    expected_.target_position = in.target_position;
    expected_.target_velocity = in.target_velocity;
    expected_.max_velocity = in.max_velocity;
    expected_.max_acceleration = in.max_acceleration;
    expected_.max_jerk = in.max_jerk;
    expected_.enabled = in.enabled;
    expected_.current_position = out.new_position;
    expected_.current_velocity = out.new_velocity;
    expected_.current_acceleration = out.new_acceleration;
    planned_ = true;
  }

  // Every field equal (==: +0 and -0 are the same state; a NaN never continues and is refused by
  // the calculation).
  bool continues(const Input<N, T>& in) const noexcept {
    if (in.dofs() != expected_.dofs() || in.dofs() != traj_.dofs()) return false;
    for (std::size_t k = 0; k < in.dofs(); ++k) {
      if (!(in.current_position[k] == expected_.current_position[k] &&
            in.current_velocity[k] == expected_.current_velocity[k] &&
            in.current_acceleration[k] == expected_.current_acceleration[k] &&
            in.target_position[k] == expected_.target_position[k] &&
            in.target_velocity[k] == expected_.target_velocity[k] &&
            in.max_velocity[k] == expected_.max_velocity[k] &&
            in.max_acceleration[k] == expected_.max_acceleration[k] &&
            in.max_jerk[k] == expected_.max_jerk[k] && in.enabled[k] == expected_.enabled[k]))
        return false;
    }
    return true;
  }

  T cycle_;
  Replanning mode_;
  Trajectory<N, T> traj_;
  Input<N, T> expected_;
  bool planned_ = false;
  unsigned long long cycles_ = 0;  // cycles since the calculation of traj_
  Diagnostic diag_{};
};

}  // namespace otg
