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
  T t_precision{};       // its times are this precise: a time within this (plus the precision of
                         // the DOF that sets it) of t_begin counts as t_begin (synchronize)
  bool strict = false;   // set by calculate where the DOF had no profile at such a time: then
                         // only t_begin itself is t_begin
  bool closed = false;   // set by calculate where the DOF's profile at t_begin itself misses the
                         // target beyond the motion's tolerance (end_check.hpp), or one in a
                         // window [t_min, t_begin] within t_precision (t_begin then is t_min):
                         // the interval is [t_begin, t_end), and t_end the first time reached
                         // precisely after it
};

// t_sync and the time precision of the DOF whose t_min or t_end it is (0 with no enabled DOF).
template <class T>
struct SyncTime {
  T t{};
  T precision{};
};

// How far past a DOF's t_begin a time set by another DOF is still t_begin (synchronize): the
// DOF's own time precision and the other's, the latter up to the former.
template <class T>
T sync_within(const T& own_precision, const T& setting_precision) {
  return own_precision + (setting_precision < own_precision ? setting_precision : own_precision);
}

// `timing(k)` returns the DofTiming of DOF k, for k < dofs. With no enabled DOF, t_sync = 0.
template <class T, class Timing>
SyncTime<T> synchronize(std::size_t dofs, Timing&& timing) {
  SyncTime<T> s;
  for (std::size_t k = 0; k < dofs; ++k) {
    const DofTiming<T>& d = timing(k);
    if (d.enabled && s.t < d.t_min) s = {d.t_min, d.t_precision};
  }
  // Each pass moves t to the end of an interval that contains it; t only grows, and an interval
  // once left cannot contain t again, so at most `dofs` moves happen. A t above t_begin by no
  // more than the two time precisions involved (this DOF's, for its t_begin, and that of the DOF
  // whose t_min or t_end t is), and rounding, is t_begin: online, the t_min of one DOF and the
  // t_begin of another often stand for the same instant, reached along different paths of
  // fed-back states, each computed within its own DOF's precision (two DOFs whose intervals both
  // open at the instant t_min of a third: 2.8e-11 s and 6.9e-12 s off it, one DOF's precision
  // 2.1e-11 s). Step 2 solves at t_begin and retimes to t (type4::step2_synced), which moves
  // the end by its speed times the shift: the other DOF's precision counts up to this DOF's own
  // (sync_within), so that the end stays within twice its position precision. (A DOF at a far
  // coordinate and barely moving has a time precision of seconds, eps_p / |v|, while its t_min is
  // a velocity change that takes exactly that long.)
  for (bool moved = true; moved;) {
    moved = false;
    for (std::size_t k = 0; k < dofs; ++k) {
      const DofTiming<T>& d = timing(k);
      const T within = d.strict ? T(0) : sync_within(d.t_precision, s.precision);
      const bool past_begin = d.closed ? !(s.t < d.t_begin) : d.t_begin + within + num::rounding(s.t) < s.t;
      if (d.enabled && d.has_interval && past_begin && s.t < d.t_end) {
        s = {d.t_end, d.t_precision};
        moved = true;
      }
    }
  }
  return s;
}

}  // namespace otg
