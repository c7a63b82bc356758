// Steered sampling for edge coverage (`otg verify`, check g): for every edge that the budget left
// unhit, find a case that reaches the edge's source node (a witness), then perturb the witness
// on all scales (relative 1e-12 .. 1e-1 in distance and velocities) until the edge is taken. The
// case that takes it is run through the ordinary check, so it is counted and checked like any
// other case. Edges still unhit after the steering budget are reported as never hit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <otg/verify/type2_checks.hpp>

namespace otg::verify::steering {

struct Outcome {
  std::string tree;           // "1A", ...
  std::string edge;           // "FROM -> TO (then|else)"
  bool hit = false;           // taken by a steered case
  std::uint64_t attempts = 0; // cases evaluated
  std::string failure;        // the check's message if the steered case failed ("" otherwise)
};

// Steers every unhit edge of the Type II trees (counted in `probes`); `seed` fixes the draws.
std::vector<Outcome> steer_type2(type2::Probes& probes, std::uint64_t seed,
                                 std::uint64_t budget_per_edge);

}  // namespace otg::verify::steering
