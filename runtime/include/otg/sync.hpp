// Step 1, last part (paper Sec. V-A.3, Fig. 7): the synchronization time t_sync is the smallest
// time >= every selected DOF's t_min that lies strictly inside no DOF's inoperative interval.
#pragma once

#include <cstddef>

namespace otg {

template <class T>
struct DofTiming {
  bool enabled = false;
  T t_min{};
  bool has_interval = false;
  T t_begin{}, t_end{};  // open interval (t_begin, t_end): the DOF cannot reach its target then
};

// `timing(k)` returns the DofTiming of DOF k, for k < dofs. With no enabled DOF, t_sync = 0.
template <class T, class Timing>
T synchronize(std::size_t dofs, Timing&& timing) {
  T t{0};
  for (std::size_t k = 0; k < dofs; ++k) {
    const DofTiming<T>& d = timing(k);
    if (d.enabled && t < d.t_min) t = d.t_min;
  }
  // Each pass moves t to the end of an interval that contains it; t only grows, and an interval
  // once left cannot contain t again, so at most `dofs` moves happen.
  for (bool moved = true; moved;) {
    moved = false;
    for (std::size_t k = 0; k < dofs; ++k) {
      const DofTiming<T>& d = timing(k);
      if (d.enabled && d.has_interval && d.t_begin < t && t < d.t_end) {
        t = d.t_end;
        moved = true;
      }
    }
  }
  return t;
}

}  // namespace otg
