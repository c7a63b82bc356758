// Random benchmark problems, drawn as in ../shared/reference/README.md with a fixed seed
// (otg::verify::ReferenceDraw, verify/include/otg/verify/reference_inputs.hpp, has the
// distribution and the order of the draws):
//  * random_inputs: Type II (no jerk limit): jmax = +inf and a0 = 0;
//  * random_type4_inputs: Type IV (finite jerk limit), every DOF.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <otg/parameters.hpp>
#include <otg/verify/reference_inputs.hpp>

namespace otg::bench {

template <std::size_t N>
std::vector<Input<N>> reference_inputs(std::size_t count, std::size_t dofs, std::uint64_t seed, bool jerk) {
  std::mt19937_64 rng(seed);
  verify::ReferenceDraw draw;
  std::vector<Input<N>> r;
  r.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    Input<N> in(dofs);
    for (std::size_t k = 0; k < dofs; ++k) draw.dof(rng, in, k, jerk);
    r.push_back(in);
  }
  return r;
}

template <std::size_t N>
std::vector<Input<N>> random_inputs(std::size_t count, std::size_t dofs, std::uint64_t seed) {
  return reference_inputs<N>(count, dofs, seed, false);
}

template <std::size_t N>
std::vector<Input<N>> random_type4_inputs(std::size_t count, std::size_t dofs, std::uint64_t seed) {
  return reference_inputs<N>(count, dofs, seed, true);
}

}  // namespace otg::bench
