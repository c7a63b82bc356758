// The trajectory of one DOF: up to kMaxSegments polynomial segments from time 0 to `duration`,
// then the target velocity is held (a = 0). Fixed capacity: no allocation.
#pragma once

#include <array>
#include <cstdint>

#include <otg/segment.hpp>

namespace otg {

inline constexpr int kMaxSegments = 16;

template <class T>
struct DofTrajectory {
  std::array<Segment<T>, kMaxSegments> segments{};
  int count = 0;
  T duration{};          // end of the last segment (t_sync for a synchronized DOF)
  MotionState<T> end{};  // state at `duration`

  void clear() noexcept { count = 0; duration = T(0); end = {}; }

  // Append a segment that starts at the current end; false when the capacity is exhausted.
  bool push(const Segment<T>& s) noexcept {
    if (count >= kMaxSegments) return false;
    segments[static_cast<std::size_t>(count++)] = s;
    return true;
  }

  // State at time t (clamped to t >= 0); after `duration` the end velocity is held.
  // The last segment is evaluated backward from the end state, the target itself: online, the
  // state fed back during the last phase is then the target minus the rest of the phase, every
  // cycle anew, instead of the sum of all the increments so far, whose correlated rounding
  // would carry the state off the switching surface it travels on.
  MotionState<T> at(const T& t) const noexcept {
    if (!(t < duration)) {
      const T tau = t - duration;
      return {end.p + end.v * tau, end.v, T(0)};
    }
    if (count == 0) return end;
    int k = 0;
    while (k + 1 < count && !(t < segments[static_cast<std::size_t>(k + 1)].t0)) ++k;
    const T tt = t < T(0) ? T(0) : t;
    const Segment<T>& s = segments[static_cast<std::size_t>(k)];
    if (k + 1 < count) return s.at(tt);
    const T tau = tt - duration;                      // <= 0
    const T a_end = s.a + s.j * (duration - s.t0);     // acceleration at the end of the segment
    return {end.p + tau * (end.v + tau * (a_end / 2 + tau * s.j / 6)),
            end.v + tau * (a_end + tau * s.j / 2), a_end + tau * s.j};
  }
};

}  // namespace otg
