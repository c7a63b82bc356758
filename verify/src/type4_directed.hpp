// Directed cases of the Type IV mutation test (`otg verify --mutants --family type4`): for a
// mutant that survives the common cases, cases on which it decides differently from the
// unmutated trees, searched near its node. A mutant changes a result only on cases that reach its
// node and take another path or profile there: a threshold shift only within the shift's band
// (1e-3 relative) of its decision, which random draws reach a few times in 10^4 cases, and a
// profile at a rarely reached leaf only on the few cases that reach it. The search starts from
// the cases that reach the node (witnesses) and moves them:
//  - a decision node: bisection between a witness of each branch (inputs interpolated, the limits
//    geometrically), which ends on the decision's surface and passes through its bands at every
//    scale; at each point also the target moved by a factor (1 + m)^(+-1), m = 10^U(-12, 0),
//    for a second condition downstream (the target between two close thresholds);
//  - every node: the perturbations of the steering (steering.hpp), kept while they reach the node.
// A case is taken when the two trees' results differ (Step 1: status, t_min, the interval and the
// profiles; tree 2: status, profile and the segments); the search keeps the cases whose results
// lie farthest apart, perturbs them further (climbing towards larger differences) and stops when
// `want` of them differ beyond the checks' time tolerance, or at the budget. The mutant is then
// run through the checks on the cases kept (mutants.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include <otg/verify/interpreter.hpp>
#include <otg/verify/type4_inputs.hpp>

namespace otg::verify::directed {

using StepTwoCase = std::tuple<type4::Draw, int, double>;  // a problem, a duration kind, u

struct Found {
  std::vector<type4::Draw> step1;   // a mutant of 1A, 1B, 1C or the prelude
  std::vector<StepTwoCase> step2;   // a mutant of tree 2
  std::uint64_t attempts = 0;       // cases evaluated on both tree sets
  std::uint64_t witnesses = 0;      // the cases it started from
  // the largest difference of the results: 0 none; a time in units of the checks' tolerance
  // 1e-9 (1 + t) (at least 1e-6 where they differ at all); another status 1e12
  double largest_gap = 0;
};

struct Search {
  int tree = 0;        // the mutated node's tree: 0 1A, 1 1B, 2 1C, 3 tree 2 (the prelude: 0)
  int node = 0;        // its index in that tree
  bool decision = true;
  std::uint64_t seed = 1;
  std::uint64_t budget = 20000;  // attempts
  std::size_t want = 24;        // cases to find
};

// Cases on which `mutant` and `original` differ, from the witnesses (cases whose evaluation of
// `original` reaches the node: step1_witnesses for Step 1 trees, step2_witnesses for tree 2).
Found search(const Type4InterpretedTrees& original, const Type4InterpretedTrees& mutant, const Search& s,
             const std::vector<type4::Draw>& step1_witnesses, const std::vector<StepTwoCase>& step2_witnesses);

}  // namespace otg::verify::directed
