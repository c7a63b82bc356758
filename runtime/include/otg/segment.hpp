// One polynomial piece of a DOF's trajectory (paper eq. 5-9): constant jerk j from time t0 on,
// with position p, velocity v and acceleration a at t0. Evaluated in segment-local time.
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

  // State at absolute time t (t >= t0), integrating eq. 5 in local time tau = t - t0.
  MotionState<T> at(const T& t) const noexcept {
    const T tau = t - t0;
    return {p + tau * (v + tau * (a / 2 + tau * j / 6)), v + tau * (a + tau * j / 2), a + tau * j};
  }
};

}  // namespace otg
