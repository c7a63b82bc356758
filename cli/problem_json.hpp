// One problem of `otg solve` as one JSON object (the text of one input line).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include <otg/parameters.hpp>

#include "line_error.hpp"

namespace otg::cli {

using DynInput = otg::Input<0, double>;

// The keys of a problem object, in the order they are checked.
inline constexpr std::string_view kProblemKeys[] = {
    "current_position", "current_velocity", "current_acceleration", "target_position",
    "target_velocity",  "max_velocity",     "max_acceleration",     "max_jerk",
    "enabled"};

// Keys that must be present; the others default to 0 (max_jerk: "inf", enabled: true).
inline constexpr std::string_view kRequiredKeys[] = {
    "current_position", "target_position", "max_velocity", "max_acceleration"};

// Either the parsed input or the reason it was rejected.
struct ParsedProblem {
  std::optional<DynInput> input;
  LineError error{LineErrorCode::malformed_json, ""};  // meaningful when !input
};

// Parse one JSON object into an Input. Checks the syntax, the keys, the types and the lengths,
// and rejects the strings "nan", "inf", "-inf" with not_finite (except max_jerk "inf", which
// means no jerk limit). Value checks (limits > 0, ranges, ...) are otg::validate's, done by
// otg::calculate.
ParsedProblem parse_problem(std::string_view text);

// The same for a value already parsed (e.g. the "input" object of an `otg simulate` scenario).
ParsedProblem parse_problem(const nlohmann::json& value);

// "unknown field \"kee\" (did you mean \"key\"?)", or the list of the `known` fields when none
// is close.
std::string unknown_field_message(std::string_view key, std::span<const std::string_view> known);

// Apply the keys present in the object `changes` (any of kProblemKeys, none required) to `in`,
// whose DOF count stays as it is; checked like parse_problem. `dof_source` names what fixed the
// DOF count, for length messages ("max_velocity has 3 entries but <dof_source> has 2
// entries"). On failure `in` is unchanged.
std::optional<LineError> update_problem(const nlohmann::json& changes,
                                        std::string_view dof_source, DynInput& in);

}  // namespace otg::cli
