// One polynomial piece of a DOF's trajectory (paper eq. 5-9): constant jerk j from time t0 on for
// `duration`, with position p, velocity v and acceleration a at t0. Evaluated in segment-local
// time.
#pragma once

namespace otg {

template <class T>
struct MotionState {
  T p{}, v{}, a{};
};

template <class T>
struct Segment {
  T t0{};  // start time, relative to the start of the trajectory
  T p{}, v{}, a{}, j{};
  // The phase's own duration as solved (> 0; a cruise retimed to zero length keeps 0). It is
  // exact where the difference of absolute start times is not: a phase shorter than the rounding
  // of t0 leaves consecutive start times equal, or one a few ulps off. Integrating eq. 5 from
  // (p, v, a) with j for `duration` gives the start of the next segment (dof_trajectory.hpp).
  T duration{};

  // State at absolute time t (t >= t0), integrating eq. 5 in local time tau = t - t0.
  MotionState<T> at(const T& t) const noexcept { return at_local(T(t - t0)); }

  // State at local time tau from the start (at_local(duration): the end of the phase).
  MotionState<T> at_local(const T& tau) const noexcept {
    return {p + tau * (v + tau * (a / 2 + tau * j / 6)), v + tau * (a + tau * j / 2), a + tau * j};
  }
};

}  // namespace otg
