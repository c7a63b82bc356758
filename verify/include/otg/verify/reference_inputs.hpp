// Random problems drawn as in ../shared/reference/README.md (the distribution of the reference
// files), for the benchmarks (bench/inputs.hpp) and the online property tests:
//   position ~ N(0, 4); v0, a0, vf ~ N(0, 0.8), each non-zero with probability 0.9, 0.8, 0.7
//   (else 0); af = 0; vmax = U(0.1, 12) + |vf|, amax = U(0.1, 12), jmax = U(0.1, 12).
// The current state is not forced inside the limits (v0 may exceed vmax, a0 may exceed amax), as
// in the reference. Per DOF the draws are, in this order, p0, pf, [u01, v0], [u01, a0], [u01, vf],
// vmax, amax, jmax ([u01, x]: a U(0, 1) draw decides whether x is non-zero; x is drawn only then);
// without the jerk limit (Type II) a0 and jmax are not drawn: a0 = 0, jmax = +inf.
// std::mt19937_64 with libstdc++'s distributions: a seed gives the same problems with the same
// library. The distributions are members: std::normal_distribution keeps a second value between
// calls, so one ReferenceDraw per sequence reproduces that sequence.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>

namespace otg::verify {

struct ReferenceDraw {
  std::normal_distribution<double> pos{0, 4}, vel{0, 0.8};
  std::uniform_real_distribution<double> u01{0, 1}, lim{0.1, 12};

  // DOF k of `in` (otg::Input of any size), with a finite jerk limit when `jerk`.
  template <class Input, class Rng>
  void dof(Rng& rng, Input& in, std::size_t k, bool jerk) {
    in.current_position[k] = pos(rng);
    in.target_position[k] = pos(rng);
    in.current_velocity[k] = u01(rng) < 0.9 ? vel(rng) : 0.0;
    in.current_acceleration[k] = jerk && u01(rng) < 0.8 ? vel(rng) : 0.0;
    in.target_velocity[k] = u01(rng) < 0.7 ? vel(rng) : 0.0;
    in.max_velocity[k] = lim(rng) + std::fabs(in.target_velocity[k]);
    in.max_acceleration[k] = lim(rng);
    in.max_jerk[k] = jerk ? lim(rng) : std::numeric_limits<double>::infinity();
  }
};

}  // namespace otg::verify
