// Step 1, last part (paper Sec. V-A.3, Fig. 7): the synchronization time t_sync is the smallest
// time >= every selected DOF's t_min that lies strictly inside no DOF's inoperative interval.
#pragma once

#include <cstddef>

#include <otg/numeric.hpp>

namespace otg {

template <class T>
struct DofTiming {
  bool enabled = false;
  T t_min{};
  bool has_interval = false;
  T t_begin{}, t_end{};  // open interval (t_begin, t_end): the DOF cannot reach its target then
  T t_precision{};       // a time within this of t_begin counts as t_begin (precision contract)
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
  // once left cannot contain t again, so at most `dofs` moves happen. A t above t_begin by no
  // more than the DOF's time precision (and rounding) is t_begin: online, the t_min of one DOF
  // and the t_begin of another often stand for the same instant, reached along different paths
  // of fed-back states; Step 2 reaches the target there within the position precision.
  for (bool moved = true; moved;) {
    moved = false;
    for (std::size_t k = 0; k < dofs; ++k) {
      const DofTiming<T>& d = timing(k);
      if (d.enabled && d.has_interval && d.t_begin + d.t_precision + num::tol(t) < t &&
          t < d.t_end) {
        t = d.t_end;
        moved = true;
      }
    }
  }
  return t;
}

}  // namespace otg
