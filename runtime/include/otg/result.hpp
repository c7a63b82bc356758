// Result of a calculation or of one online cycle, with a diagnostic naming the DOF and field.
#pragma once

#include <cstdint>

namespace otg {

enum class Result : std::int8_t {
  working = 0,            // online: the target is not reached within this cycle
  finished = 1,           // online: the target is reached within this cycle; offline: success
  error_invalid_input = -1,
  error_unsupported = -2,  // a valid input this version cannot plan yet (finite jerk: Type IV)
  error_no_solution = -3,  // a tree or solver failed: a defect, found by the verifier
};

enum class ErrorCode : std::uint8_t {
  none,
  wrong_dof_count,          // an input vector's length differs from the DOF count
  not_finite,               // NaN or infinity where a finite number is required
  non_positive_limit,       // max_velocity / max_acceleration / max_jerk <= 0
  target_velocity_exceeds_limit,  // |target_velocity| > max_velocity (paper eq. 15)
  out_of_range,             // a value or a duration outside the supported numeric range
  unsupported_type,         // finite max_jerk (Type IV) is not implemented yet
  action_failed,            // see Status
  no_solution,
  inconsistent,
  imprecise,                // the profile found misses its target beyond the motion's tolerance
                            // (end_check.hpp): refused rather than returned
};

constexpr const char* error_code_name(ErrorCode c) noexcept {
  switch (c) {
    case ErrorCode::none: return "none";
    case ErrorCode::wrong_dof_count: return "wrong_dof_count";
    case ErrorCode::not_finite: return "not_finite";
    case ErrorCode::non_positive_limit: return "non_positive_limit";
    case ErrorCode::target_velocity_exceeds_limit: return "target_velocity_exceeds_limit";
    case ErrorCode::out_of_range: return "out_of_range";
    case ErrorCode::unsupported_type: return "unsupported_type";
    case ErrorCode::action_failed: return "action_failed";
    case ErrorCode::no_solution: return "no_solution";
    case ErrorCode::inconsistent: return "inconsistent";
    case ErrorCode::imprecise: return "imprecise";
  }
  return "unknown";
}

struct Diagnostic {
  ErrorCode code = ErrorCode::none;
  int dof = -1;              // the DOF concerned, -1 if none
  const char* field = "";    // the input field concerned, "" if none
};

}  // namespace otg
