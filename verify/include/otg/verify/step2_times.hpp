// The durations at which the Step 2 checks of every family solve (type2_checks.hpp,
// type4_step2_checks.hpp), from a DOF's Step 1 result r (members t_min, has_interval, t_begin,
// t_end): which = 0 t_min, 1-2 beyond it, 3 t_begin, 4 t_end, 5 after t_end; never strictly inside
// the interval except within the time precision: 6 t_begin + u * the DOF's time precision (what
// synchronize() still takes as t_begin). u in [0, 1) moves the time within its kind.
#pragma once

#include <cmath>

namespace otg::verify {

inline constexpr int kStep2Times = 7;

template <class R>
double step2_time(const R& r, int which, double u, double time_precision = 0) {
  double t = r.t_min;
  if (which == 1) t = r.t_min + u * (1 + r.t_min);
  if (which == 2) t = r.t_min * (1 + 10 * u) + 100 * u;
  if (r.has_interval) {
    if (which == 3) t = r.t_begin;
    if (which == 4) t = r.t_end;
    if (which == 5) t = r.t_end + u * (r.t_end - r.t_begin + 1);
    if (which == 6) return std::fmin(r.t_begin + u * time_precision, r.t_end);
    if (r.t_begin < t && t < r.t_end) t = r.t_end + u;
  }
  return t;
}

}  // namespace otg::verify
