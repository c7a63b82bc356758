// What every family's tree context does with a phase action besides integrating its own state:
// count the time, remember the mirroring, and in Step 2 append the physical segment.
#pragma once

#include <otg/dof_trajectory.hpp>
#include <otg/numeric.hpp>

namespace otg {

template <class T>
struct PhaseLog {
  T elapsed{};               // time taken by phase actions so far
  T sign{1};                 // -1 after an odd number of negations
  DofTrajectory<T>* sink{};  // Step 2: receives the segments; nullptr in Step 1

  // A phase needs a finite control and a finite duration >= 0 (else the tree is wrong).
  static bool valid(const T& u, const T& d) noexcept {
    return num::is_finite(d) && num::is_finite(u) && !(d < T(0));
  }

  // Record a phase of duration d starting in the (mirrored) state p, v, a with jerk j: append
  // the physical segment (Step 2; zero-length phases are omitted) and advance the time.
  bool record(const T& d, const T& p, const T& v, const T& a, const T& j) noexcept {
    if (sink != nullptr && d > T(0)) {
      Segment<T> s;
      s.t0 = elapsed; s.p = sign * p; s.v = sign * v; s.a = sign * a; s.j = sign * j;
      s.duration = d;
      if (!sink->push(s)) return false;
    }
    elapsed += d;
    return true;
  }
};

}  // namespace otg
