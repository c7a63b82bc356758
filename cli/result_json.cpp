#include "result_json.hpp"

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <otg/validate.hpp>

namespace otg::cli {

namespace {

using nlohmann::ordered_json;

// The values of the input field named `field` (as in otg::Diagnostic::field), or nullptr.
const std::vector<double>* field_values(const DynInput& in, std::string_view field) {
  if (field == "current_position") return &in.current_position;
  if (field == "current_velocity") return &in.current_velocity;
  if (field == "current_acceleration") return &in.current_acceleration;
  if (field == "target_position") return &in.target_position;
  if (field == "target_velocity") return &in.target_velocity;
  if (field == "max_velocity") return &in.max_velocity;
  if (field == "max_acceleration") return &in.max_acceleration;
  if (field == "max_jerk") return &in.max_jerk;
  return nullptr;
}

bool is_limit(std::string_view field) {
  return field == "max_velocity" || field == "max_acceleration" || field == "max_jerk";
}

// "max_velocity[1] = -2", or "max_velocity" when the DOF or the value is unknown.
std::string named_value(const DynInput& in, std::string_view field, int dof) {
  std::string s(field);
  const auto* values = field_values(in, field);
  if (dof < 0 || values == nullptr || static_cast<std::size_t>(dof) >= values->size()) return s;
  const auto k = static_cast<std::size_t>(dof);
  return s + "[" + std::to_string(k) + "] = " + format_number((*values)[k]);
}

LineError internal_failure(LineErrorCode code, const otg::Diagnostic& d) {
  std::string m = "internal failure (" + std::string(otg::error_code_name(d.code)) + ")";
  if (d.field != nullptr && *d.field != '\0') m += " in " + std::string(d.field);
  if (d.dof >= 0) m += " of DOF " + std::to_string(d.dof);
  m += ": the input is valid but the decision trees found no trajectory; please report this line";
  return {code, m};
}

}  // namespace

// "the synchronization time, 3.1e+14 s (the end of DOF 0's inoperative interval), exceeds ...":
// the figure and the DOF whose minimum time or interval end it is, when `traj` has them.
static std::string duration_refusal(const DynInput& in, const DynTrajectory* traj) {
  std::string m = "the synchronization time";
  if (traj != nullptr && std::isfinite(traj->duration) && traj->duration > otg::kMaxDuration) {
    m += ", " + format_number(traj->duration) + " s";
    for (std::size_t k = 0; k < in.dofs(); ++k) {
      if (!in.enabled[k]) continue;
      const auto& t = traj->timing[k];
      if (t.t_min == traj->duration) {
        m += " (DOF " + std::to_string(k) + "'s minimum time)";
        break;
      }
      if (t.has_interval && t.t_end == traj->duration) {
        m += " (the end of DOF " + std::to_string(k) + "'s inoperative interval, from " + format_number(t.t_begin) +
             " s)";
        break;
      }
    }
    m += ",";
  }
  return m + " exceeds the supported maximum of " + format_number(otg::kMaxDuration) +
         " s (README \"Tolerances and numeric range\"); a motion that long needs larger limits or a larger unit "
         "of time";
}

LineError error_of_diagnostic(const DynInput& in, const otg::Diagnostic& d, const DynTrajectory* traj) {
  const std::string_view field = d.field != nullptr ? d.field : "";
  const std::string what = named_value(in, field, d.dof);
  switch (d.code) {
    case otg::ErrorCode::not_finite:
      return {LineErrorCode::not_finite, what + " is not finite"};
    case otg::ErrorCode::non_positive_limit:
      return {LineErrorCode::non_positive_limit, what + " must be > 0"};
    case otg::ErrorCode::target_velocity_exceeds_limit:
      return {LineErrorCode::target_velocity_exceeds_limit,
              what + " exceeds " + named_value(in, "max_velocity", d.dof) + " in magnitude"};
    case otg::ErrorCode::out_of_range: {
      if (field == "duration") return {LineErrorCode::out_of_range, duration_refusal(in, traj)};
      const bool state = field == "current_velocity" || field == "current_acceleration";
      const double high = state ? otg::kMaxStateMagnitude : otg::kMaxMagnitude;
      const double low = is_limit(field) ? otg::kMinLimit : -high;
      std::string range = "[";
      range += format_number(low);
      range += ", ";
      range += format_number(high);
      range += "]";
      return {LineErrorCode::out_of_range,
              what + " is outside the supported range " + range + "; scale the units"};
    }
    case otg::ErrorCode::unsupported_type:
      return {LineErrorCode::unsupported_type,
              what + " is finite, but jerk-limited trajectories (Type IV) are not implemented "
                     "yet; omit max_jerk or use \"inf\""};
    case otg::ErrorCode::wrong_dof_count:
      return {LineErrorCode::wrong_length, std::string(field) + " has the wrong length"};
    case otg::ErrorCode::action_failed:
      return internal_failure(LineErrorCode::action_failed, d);
    case otg::ErrorCode::inconsistent:
      return internal_failure(LineErrorCode::inconsistent, d);
    case otg::ErrorCode::imprecise: {
      std::string m = "internal failure (imprecise)";
      if (d.field != nullptr && *d.field != '\0') m += " in " + std::string(d.field);
      if (d.dof >= 0) m += " of DOF " + std::to_string(d.dof);
      m += ": the trajectory found misses its target by more than 1e-9 of its motion (README, "
           "\"Tolerances and numeric range\"), so none is returned; please report this line";
      return {LineErrorCode::imprecise, m};
    }
    case otg::ErrorCode::no_solution:
    case otg::ErrorCode::none:
      break;
  }
  return internal_failure(LineErrorCode::no_solution, d);
}

std::string format_solution(const DynInput& in, const DynTrajectory& traj) {
  ordered_json min_durations = ordered_json::array();
  ordered_json inoperative = ordered_json::array();
  ordered_json profiles = ordered_json::array();
  for (std::size_t k = 0; k < in.dofs(); ++k) {
    const auto& t = traj.timing[k];
    if (!in.enabled[k] || !t.enabled) {
      min_durations.push_back(nullptr);
      inoperative.push_back(ordered_json::array());
      profiles.push_back(nullptr);
      continue;
    }
    min_durations.push_back(t.t_min);
    ordered_json intervals = ordered_json::array();
    if (t.has_interval) intervals.push_back(ordered_json::array({t.t_begin, t.t_end}));
    inoperative.push_back(std::move(intervals));
    profiles.push_back(traj.profile[k]);
  }
  ordered_json o;
  o["result"] = "ok";
  o["duration"] = traj.duration;
  o["min_durations"] = std::move(min_durations);
  o["inoperative"] = std::move(inoperative);
  o["profiles"] = std::move(profiles);
  return o.dump();
}

std::string format_error(const LineError& error) {
  ordered_json o;
  o["result"] = "error";
  o["code"] = line_error_code_name(error.code);
  o["message"] = error.message;
  return o.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

}  // namespace otg::cli
