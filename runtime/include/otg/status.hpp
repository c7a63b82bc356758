// Outcome of one DOF's Step 1 or Step 2, and of a whole calculation.
#pragma once

#include <cstdint>

namespace otg {

enum class Status : std::uint8_t {
  ok,
  action_failed,   // an edge action of a tree had a negative or non-finite duration
  no_solution,     // the leaf's profile solver found no solution (a hole, or a tree error)
  inconsistent,    // Step 1 trees disagree (e.g. 1B found an interval and 1C did not)
  imprecise,       // Step 2: a profile solves to the solver's precision but its end misses the
                   // target beyond the motion's own tolerance (end_check.hpp)
};

constexpr const char* status_name(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::action_failed: return "action_failed";
    case Status::no_solution: return "no_solution";
    case Status::inconsistent: return "inconsistent";
    case Status::imprecise: return "imprecise";
  }
  return "unknown";
}

}  // namespace otg
