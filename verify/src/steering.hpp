// Steered sampling for edge coverage (`otg verify`, check g): for every edge that the budget left
// unhit, find a case that reaches the edge's source node (a witness), then perturb the witness
// on all scales (relative 1e-12 .. 1e-1 in distance and velocities) until the edge is taken. The
// case that takes it is run through the ordinary check, so it is counted and checked like any
// other case. Edges still unhit after the steering budget are reported as never hit.
#pragma once

#include <bitset>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <otg/verify/type2_checks.hpp>
#include <otg/verify/type4_checks.hpp>

namespace otg::verify::steering {

// A probe of the generated trees that records the nodes visited and the edges taken by one
// evaluation (up to 256 of each; bitset::set throws std::out_of_range beyond).
struct Trace {
  std::bitset<256> nodes, edges;
  template <class Ctx>
  void node(int i, const Ctx&) { nodes.set(static_cast<std::size_t>(i)); }
  void edge(int k) { edges.set(static_cast<std::size_t>(k)); }
  void leaf(int) {}
};

struct Outcome {
  std::string tree;           // "1A", ...
  std::string edge;           // "FROM -> TO (then|else)"
  bool hit = false;           // taken by a steered case
  std::uint64_t attempts = 0; // cases evaluated
  std::string failure;        // the check's message if the steered case failed ("" otherwise)
};

// One move of a steered case: one input (or all of pt, v, a, vt) by a factor (1 + m)^(+-1),
// m = 10^U(-12, 0), the limits included (an input at 0 by that much of its limit); vt is kept
// within +-vmax. The caller checks the range (type4::detail::in_range).
type4::Draw perturb(const type4::Draw& w, std::mt19937_64& rng);

// Steers every unhit edge of the Type II trees (counted in `probes`); `seed` fixes the draws.
std::vector<Outcome> steer_type2(type2::Probes& probes, std::uint64_t seed,
                                 std::uint64_t budget_per_edge);

// Steers every unhit edge of the Type IV Step 1 trees (counted in `probes`; type4_steering.cpp).
// First, for up to a tenth of the budget, problems constructed on the trees' measure-zero
// thresholds (type4_step2_checks.hpp, step1_threshold_problem: the paths 1A.051 -> 1A.052 ->
// 1A.062 and 1B.041 -> 1B.042 -> 1B.052, whose edges draws take on other paths; 1C.022 -> 1C.025,
// 1C.023 -> 1C.026) and in the ramp families' narrow target bands
// (step1_ramp_problem: the three ramps 1B.019 -> 1B.020, 1C.019 -> 1C.020 and the edges out of
// 1B.020 and 1C.020; 1C.034 -> 1C.036), in turn; then the perturbations. Witnesses are kept per
// node and refreshed by every perturbed case that reaches the node, and the unhit edges are swept
// until a sweep hits none, so that an edge whose source node no drawn case reaches can be steered
// for after an edge into that node was. A perturbation moves one
// input (or all of pt, v, a, vt) by a factor (1 + m)^(+-1), m = 10^U(-12, 0), the limits included.
// `check` runs the ordinary check on a case that takes the edge (with `probes`, so it is counted;
// a Step 1 that fails in an earlier tree leaves the edge uncounted, and the failure is reported).
std::vector<Outcome> steer_type4(type4::Probes& probes, std::uint64_t seed, std::uint64_t budget_per_edge,
                                 const std::function<std::optional<std::string>(const type4::Draw&)>& check);

// Steers every unhit edge of tree 2 (Type IV Step 2, counted in `probes.t2`). A case is a problem
// and a duration: the problems of type4::problems() perturbed as above, and the problems
// constructed on tree 2's measure-zero thresholds (type4_step2_checks.hpp, threshold_problem: a
// state on the acceleration limit whose Tri/Trap thresholds of both halves coincide with o, the
// path 2.101 -> 2.103 -> 2.112), each at a duration of step2_times.hpp. `check(draw, which, u)`
// runs step2_outside on a case that takes the edge.
std::vector<Outcome> steer_tree2(
    type4::Probes& probes, std::uint64_t seed, std::uint64_t budget_per_edge,
    const std::function<std::optional<std::string>(const type4::Draw&, int, double)>& check);

}  // namespace otg::verify::steering
