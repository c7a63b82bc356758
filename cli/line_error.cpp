#include "line_error.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace otg::cli {

namespace {
constexpr std::array kAllCodes = {
    LineErrorCode::malformed_json,     LineErrorCode::not_an_object,
    LineErrorCode::missing_field,      LineErrorCode::unknown_field,
    LineErrorCode::wrong_type,         LineErrorCode::wrong_length,
    LineErrorCode::not_finite,         LineErrorCode::non_positive_limit,
    LineErrorCode::target_velocity_exceeds_limit, LineErrorCode::out_of_range,
    LineErrorCode::unsupported_type,   LineErrorCode::no_solution,
    LineErrorCode::action_failed,      LineErrorCode::inconsistent,
    LineErrorCode::imprecise,
};
}  // namespace

const char* line_error_code_name(LineErrorCode code) noexcept {
  switch (code) {
    case LineErrorCode::malformed_json: return "malformed_json";
    case LineErrorCode::not_an_object: return "not_an_object";
    case LineErrorCode::missing_field: return "missing_field";
    case LineErrorCode::unknown_field: return "unknown_field";
    case LineErrorCode::wrong_type: return "wrong_type";
    case LineErrorCode::wrong_length: return "wrong_length";
    case LineErrorCode::not_finite: return "not_finite";
    case LineErrorCode::non_positive_limit: return "non_positive_limit";
    case LineErrorCode::target_velocity_exceeds_limit: return "target_velocity_exceeds_limit";
    case LineErrorCode::out_of_range: return "out_of_range";
    case LineErrorCode::unsupported_type: return "unsupported_type";
    case LineErrorCode::no_solution: return "no_solution";
    case LineErrorCode::action_failed: return "action_failed";
    case LineErrorCode::inconsistent: return "inconsistent";
    case LineErrorCode::imprecise: return "imprecise";
  }
  return "unknown";
}

std::span<const LineErrorCode> all_line_error_codes() noexcept { return kAllCodes; }

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
}

}  // namespace otg::cli
