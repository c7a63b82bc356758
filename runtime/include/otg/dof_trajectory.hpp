// The trajectory of one DOF: up to kMaxSegments polynomial segments from time 0 to `duration`,
// then the target velocity is held (a = 0). Fixed capacity: no allocation.
//
// Contract of the segments as data: segment 0 starts at the initial state; segment k, integrated
// by eq. 5 from its own start (p, v, a) for its own `duration` with its jerk j, ends at the start
// of segment k + 1, and the last one at the end state, within the precision of the problem
// (numeric.hpp); Type II segments have j = 0 and their accelerations (the controls) jump between
// segments, so only p and v join there. The durations add up to `duration` within rounding, and
// segment k starts at t0 = the sum of the durations before it, rounded to the absolute time
// scale. Zero-length phases are omitted (a cruise that retiming shortens to nothing stays, of
// duration 0). verify/include/otg/verify/forward_check.hpp checks all of this.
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
  // at() works on absolute times: segment k spans [t0_k, t0_{k+1}) (the last one up to
  // `duration`), so a phase shorter than the rounding of t0 takes no time in it.
  // The segments after the last cruise (a = 0, j = 0; all segments when there is none) are
  // evaluated backward from the end state, the target itself: online, the state fed back while
  // the DOF approaches its target is then the target minus the rest of the motion, every cycle
  // anew, instead of the sum of all the increments so far, whose correlated rounding would carry
  // the state off the switching surface it travels on (e.g. the direct velocity change).
  MotionState<T> at(const T& t) const noexcept {
    if (!(t < duration)) {
      const T tau = t - duration;
      return {end.p + end.v * tau, end.v, T(0)};
    }
    if (count == 0) return end;
    int k = 0;
    while (k + 1 < count && !(t < segments[static_cast<std::size_t>(k + 1)].t0)) ++k;
    const T tt = t < T(0) ? T(0) : t;
    int cruise = -1;
    for (int i = count - 1; i >= 0; --i) {
      const Segment<T>& s = segments[static_cast<std::size_t>(i)];
      if (s.a == T(0) && s.j == T(0)) { cruise = i; break; }
    }
    if (k <= cruise) return segments[static_cast<std::size_t>(k)].at(tt);
    // backward from the end: the state at the end of segment k, then back to tt
    T p = end.p, v = end.v;
    for (int i = count - 1; i >= k; --i) {
      const Segment<T>& s = segments[static_cast<std::size_t>(i)];
      const T seg_end = i + 1 < count ? segments[static_cast<std::size_t>(i + 1)].t0 : duration;
      // the segment's own acceleration at its end (Type II accelerations jump between segments)
      T a = s.a + s.j * (seg_end - s.t0);
      const T d = (i == k ? tt : s.t0) - seg_end;  // <= 0
      p += d * (v + d * (a / 2 + d * s.j / 6));
      v += d * (a + d * s.j / 2);
      a += d * s.j;
      if (i == k) return {p, v, a};
    }
    return {p, v, T(0)};
  }
};

}  // namespace otg
