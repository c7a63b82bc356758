#include "problem_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <otg/codegen/suggest.hpp>

namespace otg::cli {

namespace {

using nlohmann::json;
using Failure = std::optional<LineError>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// JSON text of `v`, shortened for messages.
std::string excerpt(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  constexpr std::size_t kMax = 40;
  if (s.size() > kMax) s = s.substr(0, kMax) + "...";
  return s;
}

std::string json_string(std::string_view s) {
  return json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}

// "the number 5", "the string \"x\"", "an object", ...
std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "the number " + excerpt(v);
    case json::value_t::string: return "the string " + excerpt(v);
    case json::value_t::boolean: return "the boolean " + excerpt(v);
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    default: return v.type_name();
  }
}

std::string element(std::string_view key, std::size_t k) {
  return std::string(key) + "[" + std::to_string(k) + "]";
}

// The strings that stand for the numbers JSON cannot write.
std::optional<double> non_finite_literal(const json& v) {
  if (!v.is_string()) return std::nullopt;
  const auto& s = v.get_ref<const std::string&>();
  if (s == "nan") return kNaN;
  if (s == "inf") return kInf;
  if (s == "-inf") return -kInf;
  return std::nullopt;
}

bool is_known_key(std::string_view key) {
  return std::find(std::begin(kProblemKeys), std::end(kProblemKeys), key) !=
         std::end(kProblemKeys);
}

LineError unknown_key_error(std::string_view key) {
  return {LineErrorCode::unknown_field, unknown_field_message(key, kProblemKeys)};
}

// Parse the text; on success `out` is the value. Duplicate top-level keys are rejected: the
// last one would silently win.
Failure parse_json(std::string_view text, json& out) {
  std::string duplicate;
  std::set<std::string> seen;
  const json::parser_callback_t on_event = [&](int depth, json::parse_event_t event, json& v) {
    if (event == json::parse_event_t::key && depth == 1 && v.is_string() &&
        !seen.insert(v.get<std::string>()).second && duplicate.empty())
      duplicate = v.get<std::string>();
    return true;
  };
  try {
    out = json::parse(text.begin(), text.end(), on_event);
  } catch (const json::parse_error& e) {
    // what(): "[json.exception.parse_error.101] parse error at line 1, column 7: <reason>"
    std::string reason = e.what();
    const auto column = reason.find("column ");
    const auto colon = reason.find(": ", column == std::string::npos ? 0 : column);
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    return LineError{LineErrorCode::malformed_json,
                     "malformed JSON at column " + std::to_string(e.byte) + ": " + reason};
  } catch (const json::out_of_range& e) {
    // 406: a number such as 1e400 overflows a double.
    std::string reason = e.what();
    const auto bracket = reason.find("] ");
    if (bracket != std::string::npos) reason = reason.substr(bracket + 2);
    return LineError{LineErrorCode::not_finite, reason + ": not a finite double"};
  } catch (const json::exception& e) {
    return LineError{LineErrorCode::malformed_json, std::string("malformed JSON: ") + e.what()};
  }
  if (!duplicate.empty())
    return LineError{LineErrorCode::malformed_json, "duplicate field " + json_string(duplicate)};
  return std::nullopt;
}

Failure check_keys(const json& obj) {
  for (const auto& item : obj.items())
    if (!is_known_key(item.key())) return unknown_key_error(item.key());
  for (std::string_view key : kRequiredKeys)
    if (!obj.contains(key)) return LineError{LineErrorCode::missing_field,
                                             "missing field " + json_string(key)};
  return std::nullopt;
}

std::string entries(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " entry" : " entries");
}

// What fixes the DOF count, for length messages: "current_position has 2 entries".
std::string dof_source_of(std::string_view source, std::size_t dofs) {
  return std::string(source) + " has " + entries(dofs);
}

// `value` must be an array of `dofs` entries (dofs = the length of current_position).
Failure check_array(const json& value, std::string_view key, std::size_t dofs,
                    std::string_view entry_kind,
                    std::string_view dof_source = "current_position") {
  if (!value.is_array()) {
    std::string m = std::string(key) + " must be an array of " + std::string(entry_kind) +
                    ", one per DOF; got " + describe(value);
    if (value.is_number() || value.is_boolean())
      m += " (write [" + excerpt(value) + "] for a single DOF)";
    return LineError{LineErrorCode::wrong_type, m};
  }
  if (value.size() != dofs)
    return LineError{LineErrorCode::wrong_length,
                     std::string(key) + " has " + entries(value.size()) + " but " +
                         dof_source_of(dof_source, dofs) + " (one per DOF)"};
  return std::nullopt;
}

// One number; `allow_inf`: the string "inf" is +infinity (max_jerk).
Failure read_number(const json& v, std::string_view key, std::size_t k, bool allow_inf,
                    double& out) {
  if (v.is_number()) {
    out = v.get<double>();
    return std::nullopt;
  }
  if (const auto x = non_finite_literal(v)) {
    if (allow_inf && *x == kInf) {
      out = kInf;
      return std::nullopt;
    }
    return LineError{LineErrorCode::not_finite,
                     element(key, k) + " = " + excerpt(v) + " is not finite" +
                         (allow_inf ? " (only \"inf\" is accepted here)" : "")};
  }
  return LineError{LineErrorCode::wrong_type,
                   element(key, k) + " must be a number" + (allow_inf ? " or \"inf\"" : "") +
                       ", got " + describe(v)};
}

Failure read_numbers(const json& obj, std::string_view key, std::size_t dofs, bool allow_inf,
                     std::string_view dof_source, std::vector<double>& out) {
  const auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;  // keep the default
  if (auto f = check_array(*it, key, dofs, allow_inf ? "numbers or \"inf\"" : "numbers",
                           dof_source))
    return f;
  for (std::size_t k = 0; k < dofs; ++k)
    if (auto f = read_number((*it)[k], key, k, allow_inf, out[k])) return f;
  return std::nullopt;
}

// max_jerk: absent or "inf" = no jerk limit (Type II) for every DOF, or one entry per DOF.
Failure read_max_jerk(const json& obj, std::size_t dofs, std::string_view dof_source,
                      std::vector<double>& out) {
  const auto it = obj.find("max_jerk");
  if (it == obj.end()) return std::nullopt;
  if (it->is_string()) {
    if (it->get_ref<const std::string&>() == "inf") {
      std::fill(out.begin(), out.end(), kInf);
      return std::nullopt;
    }
    if (non_finite_literal(*it))
      return LineError{LineErrorCode::not_finite,
                       "max_jerk = " + excerpt(*it) + " is not allowed (only \"inf\" is)"};
  }
  return read_numbers(obj, "max_jerk", dofs, true, dof_source, out);
}

Failure read_enabled(const json& obj, std::size_t dofs, std::string_view dof_source,
                     std::vector<bool>& out) {
  const auto it = obj.find("enabled");
  if (it == obj.end()) return std::nullopt;
  if (auto f = check_array(*it, "enabled", dofs, "booleans", dof_source)) return f;
  for (std::size_t k = 0; k < dofs; ++k) {
    const json& v = (*it)[k];
    if (!v.is_boolean())
      return LineError{LineErrorCode::wrong_type,
                       element("enabled", k) + " must be true or false, got " + describe(v)};
    out[k] = v.get<bool>();
  }
  return std::nullopt;
}

// Read every key of `obj` that is present into `in` (whose DOF count is fixed); keys that are
// absent keep their values in `in`.
Failure read_fields(const json& obj, std::string_view dof_source, DynInput& in) {
  const std::size_t dofs = in.dofs();
  struct Field { std::string_view key; std::vector<double>& values; };
  const Field fields[] = {
      {"current_position", in.current_position}, {"current_velocity", in.current_velocity},
      {"current_acceleration", in.current_acceleration},
      {"target_position", in.target_position},   {"target_velocity", in.target_velocity},
      {"max_velocity", in.max_velocity},         {"max_acceleration", in.max_acceleration}};
  for (const Field& f : fields)
    if (auto e = read_numbers(obj, f.key, dofs, false, dof_source, f.values)) return e;
  if (auto e = read_max_jerk(obj, dofs, dof_source, in.max_jerk)) return e;
  if (auto e = read_enabled(obj, dofs, dof_source, in.enabled)) return e;
  return std::nullopt;
}

Failure read_problem(const json& obj, std::optional<DynInput>& result) {
  if (auto f = check_keys(obj)) return f;
  const json& position = obj["current_position"];
  if (!position.is_array()) return check_array(position, "current_position", 0, "numbers");
  const std::size_t dofs = position.size();
  if (dofs == 0)
    return LineError{LineErrorCode::wrong_length,
                     "current_position has 0 entries but at least 1 DOF is required"};
  DynInput in(dofs);
  if (auto e = read_fields(obj, "current_position", in)) return e;
  result = std::move(in);
  return std::nullopt;
}

Failure not_an_object_error(const json& value) {
  return LineError{LineErrorCode::not_an_object,
                   "expected a JSON object {\"current_position\": [...], ...}, got " +
                       describe(value)};
}

ParsedProblem parsed_problem(const json& value, Failure f) {
  ParsedProblem r;
  if (!f && !value.is_object()) f = not_an_object_error(value);
  if (!f) f = read_problem(value, r.input);
  if (f) {
    r.input.reset();
    r.error = std::move(*f);
  }
  return r;
}

}  // namespace

std::string unknown_field_message(std::string_view key, std::span<const std::string_view> known) {
  std::string m = "unknown field " + json_string(key);
  // suggest only close matches: up to 3 edits
  const std::string_view best = otg::codegen::closest_name(key, {known.begin(), known.end()}, 4);
  if (!best.empty()) return m + " (did you mean \"" + std::string(best) + "\"?)";
  m += " (known fields: ";
  for (std::size_t i = 0; i < known.size(); ++i) m += (i ? ", " : "") + std::string(known[i]);
  return m + ")";
}

ParsedProblem parse_problem(std::string_view text) {
  json value;
  Failure f = parse_json(text, value);
  return parsed_problem(value, std::move(f));
}

ParsedProblem parse_problem(const nlohmann::json& value) { return parsed_problem(value, {}); }

std::optional<LineError> update_problem(const nlohmann::json& changes,
                                        std::string_view dof_source, DynInput& in) {
  if (!changes.is_object()) return not_an_object_error(changes);
  for (const auto& item : changes.items())
    if (!is_known_key(item.key())) return unknown_key_error(item.key());
  DynInput updated = in;  // `in` stays unchanged on failure
  if (auto e = read_fields(changes, dof_source, updated)) return e;
  in = std::move(updated);
  return std::nullopt;
}

}  // namespace otg::cli
