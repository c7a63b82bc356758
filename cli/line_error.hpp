// The error of one input line of `otg solve`, reported as {"result":"error","code":...}.
#pragma once

#include <span>
#include <string>

namespace otg::cli {

// Documented in `otg solve --help`.
enum class LineErrorCode {
  malformed_json,
  not_an_object,
  missing_field,
  unknown_field,
  wrong_type,
  wrong_length,
  not_finite,
  non_positive_limit,
  target_velocity_exceeds_limit,
  out_of_range,
  unsupported_type,
  no_solution,
  action_failed,
  inconsistent,
  imprecise,
};

const char* line_error_code_name(LineErrorCode code) noexcept;

// Every code, in declaration order.
std::span<const LineErrorCode> all_line_error_codes() noexcept;

// `message` does not name the line; the caller prefixes "line N: ".
struct LineError {
  LineErrorCode code;
  std::string message;
};

// Shortest text that reads back as the same double: "-2", "0.1", "1e+300", "nan", "inf".
std::string format_number(double x);

}  // namespace otg::cli
