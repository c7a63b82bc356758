// Random benchmark problems, drawn as in ../shared/reference/README.md (the distribution of the
// reference files), with a fixed seed (std::mt19937_64; std::normal_distribution and
// std::uniform_real_distribution of libstdc++, so a run is reproducible with the same library):
//   position ~ N(0, 4); v0, a0, vf ~ N(0, 0.8), each non-zero with probability 0.9, 0.8, 0.7
//   (else 0); af = 0; vmax = U(0.1, 12) + |vf|, amax = U(0.1, 12), jmax = U(0.1, 12).
// The current state is not forced inside the limits (v0 may exceed vmax, a0 may exceed amax), as
// in the reference.
//
//  * random_inputs: Type II (no jerk limit): jmax = +inf and a0 = 0; per DOF the draws are, in
//    this order, p0, pf, [u01, v0], [u01, vf], vmax, amax.
//  * random_type4_inputs: Type IV (finite jerk limit), every DOF; per DOF the draws are, in this
//    order, p0, pf, [u01, v0], [u01, a0], [u01, vf], vmax, amax, jmax ([u01, x]: a U(0, 1) draw
//    decides whether x is non-zero; x is drawn only then).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <otg/parameters.hpp>

namespace otg::bench {

template <std::size_t N>
std::vector<Input<N>> random_inputs(std::size_t count, std::size_t dofs, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> pos(0, 4), vel(0, 0.8);
  std::uniform_real_distribution<double> u01(0, 1), lim(0.1, 12);
  std::vector<Input<N>> r;
  r.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    Input<N> in(dofs);
    for (std::size_t k = 0; k < dofs; ++k) {
      in.current_position[k] = pos(rng);
      in.target_position[k] = pos(rng);
      in.current_velocity[k] = u01(rng) < 0.9 ? vel(rng) : 0.0;
      in.target_velocity[k] = u01(rng) < 0.7 ? vel(rng) : 0.0;
      in.max_velocity[k] = lim(rng) + std::fabs(in.target_velocity[k]);
      in.max_acceleration[k] = lim(rng);
      in.max_jerk[k] = std::numeric_limits<double>::infinity();
    }
    r.push_back(in);
  }
  return r;
}

template <std::size_t N>
std::vector<Input<N>> random_type4_inputs(std::size_t count, std::size_t dofs, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> pos(0, 4), vel(0, 0.8);
  std::uniform_real_distribution<double> u01(0, 1), lim(0.1, 12);
  std::vector<Input<N>> r;
  r.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    Input<N> in(dofs);
    for (std::size_t k = 0; k < dofs; ++k) {
      in.current_position[k] = pos(rng);
      in.target_position[k] = pos(rng);
      in.current_velocity[k] = u01(rng) < 0.9 ? vel(rng) : 0.0;
      in.current_acceleration[k] = u01(rng) < 0.8 ? vel(rng) : 0.0;
      in.target_velocity[k] = u01(rng) < 0.7 ? vel(rng) : 0.0;
      in.max_velocity[k] = lim(rng) + std::fabs(in.target_velocity[k]);
      in.max_acceleration[k] = lim(rng);
      in.max_jerk[k] = lim(rng);
    }
    r.push_back(in);
  }
  return r;
}

}  // namespace otg::bench
