// Reading and checking an `otg simulate` scenario (cli/SCENARIO_FORMAT.md). The "input" object
// and every event's "set" object are read by problem_json (the keys of `otg solve`).
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <otg/validate.hpp>

#include "line_error.hpp"
#include "result_json.hpp"
#include "simulate.hpp"

namespace otg::cli {

namespace {

using nlohmann::json;

std::string json_quoted(std::string_view s) {
  return json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string shown(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 40) s = s.substr(0, 40) + "...";
  return s;
}

// Parse the whole text; a key repeated in one object is an error (the last would silently win).
bool parse_document(std::string_view text, json& out, std::string& error) {
  std::vector<std::set<std::string>> keys;  // one set per open object
  std::string duplicate;
  const json::parser_callback_t on_event = [&](int, json::parse_event_t event, json& v) {
    switch (event) {
      case json::parse_event_t::object_start: keys.emplace_back(); break;
      case json::parse_event_t::object_end: if (!keys.empty()) keys.pop_back(); break;
      case json::parse_event_t::key:
        if (!keys.empty() && v.is_string() && !keys.back().insert(v.get<std::string>()).second &&
            duplicate.empty())
          duplicate = v.get<std::string>();
        break;
      default: break;
    }
    return true;
  };
  try {
    out = json::parse(text.begin(), text.end(), on_event);
  } catch (const json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 3, column 7: ..." -> from "parse"
    std::string reason = e.what();
    if (const auto b = reason.find("] "); b != std::string::npos) reason = reason.substr(b + 2);
    error = "malformed JSON: " + reason;
    return false;
  }
  if (!duplicate.empty()) {
    error = "duplicate field " + json_quoted(duplicate) + " (each key may appear once per object)";
    return false;
  }
  return true;
}

bool check_known(const json& obj, std::span<const std::string_view> known, std::string_view where,
                 std::string& error) {
  for (const auto& item : obj.items()) {
    bool ok = false;
    for (auto k : known) ok = ok || k == item.key();
    if (!ok) {
      error = std::string(where) + unknown_field_message(item.key(), known);
      return false;
    }
  }
  return true;
}

// A finite number at obj[key]; `positive`: > 0, else >= 0.
bool read_time(const json& obj, std::string_view key, std::string_view where, bool positive,
               double& out, std::string& error) {
  const json& v = obj.at(std::string(key));
  if (!v.is_number()) {
    error = std::string(where) + std::string(key) + " must be a number of seconds, got " + shown(v);
    return false;
  }
  out = v.get<double>();
  if (!std::isfinite(out) || (positive ? !(out > 0) : !(out >= 0))) {
    error = std::string(where) + std::string(key) + " = " + shown(v) + " must be " +
            (positive ? "> 0" : ">= 0") + " and finite";
    return false;
  }
  return true;
}

bool read_string(const json& obj, std::string_view key, std::string_view where, std::string& out,
                 std::string& error) {
  const auto it = obj.find(std::string(key));
  if (it == obj.end()) return true;
  if (!it->is_string()) {
    error = std::string(where) + std::string(key) + " must be a string, got " + shown(*it);
    return false;
  }
  out = it->get<std::string>();
  return true;
}

// otg::validate's verdict on the values of `in` (the input as the file gives it after an event).
// A finite max_jerk is a valid input this version cannot plan yet: the run reports it
// (unsupported_type, exit status 1), so it is not a defect of the file; the other DOFs are still
// checked.
bool check_values(DynInput in, std::string_view where, std::string& error) {
  for (std::size_t round = 0; round <= in.dofs(); ++round) {
    const otg::Diagnostic d = otg::validate(in);
    if (d.code == otg::ErrorCode::none) return true;
    if (d.code == otg::ErrorCode::unsupported_type && d.dof >= 0) {
      in.max_jerk[static_cast<std::size_t>(d.dof)] = std::numeric_limits<double>::infinity();
      continue;
    }
    const LineError e = error_of_diagnostic(in, d);
    error = std::string(where) + e.message + " (" + line_error_code_name(e.code) + ")";
    return false;
  }
  return true;
}

bool read_event(const json& ev, std::size_t index, double& last_at, std::size_t& last_at_index,
                const Scenario& s, DynInput& cumulative, ScenarioEvent& out, std::string& error) {
  const std::string where = "events[" + std::to_string(index) + "]: ";
  if (!ev.is_object()) {
    error = where + "an event must be an object {\"at\": T or \"when\": \"target_reached\", "
                    "\"set\": {...}}, got " + shown(ev);
    return false;
  }
  if (!check_known(ev, kEventKeys, where, error)) return false;
  if (!read_string(ev, "name", where, out.name, error)) return false;
  const bool has_at = ev.contains("at"), has_when = ev.contains("when");
  if (has_at == has_when) {
    error = where + (has_at ? "has both \"at\" and \"when\"; give one"
                            : "needs a trigger: \"at\": a time in s, or \"when\": \"target_reached\"");
    return false;
  }
  if (has_at) {
    out.trigger = ScenarioEvent::Trigger::at;
    if (!read_time(ev, "at", where, false, out.at, error)) return false;
    if (last_at_index != std::size_t(-1) && !(out.at > last_at)) {
      error = where + "at = " + format_number(out.at) + " is not after events[" +
              std::to_string(last_at_index) + "].at = " + format_number(last_at) +
              " (event times must increase)";
      return false;
    }
    if (out.at > s.duration_limit) {
      error = where + "at = " + format_number(out.at) + " is beyond duration_limit = " +
              format_number(s.duration_limit) + ": the event could never fire";
      return false;
    }
    last_at = out.at;
    last_at_index = index;
  } else {
    const json& w = ev.at("when");
    if (!w.is_string() || w.get<std::string>() != "target_reached") {
      error = where + "when = " + shown(w) + " is not a known condition (known: \"target_reached\")";
      return false;
    }
    out.trigger = ScenarioEvent::Trigger::target_reached;
  }
  const auto set = ev.find("set");
  if (set == ev.end()) {
    error = where + "missing field \"set\" (the input keys the event changes)";
    return false;
  }
  if (!set->is_object() || set->empty()) {
    error = where + "set must be an object with at least one input key (e.g. "
                    "{\"target_position\": [...]}), got " + shown(*set);
    return false;
  }
  if (auto e = update_problem(*set, "input.current_position", cumulative)) {
    error = where + "set: " + e->message;
    return false;
  }
  // the values as the file leaves them; the current state only as far as this event sets it
  // (in the run, the state the event meets is the generator's)
  DynInput probe = cumulative;
  if (!set->contains("current_position")) probe.current_position = s.input.current_position;
  if (!set->contains("current_velocity")) probe.current_velocity.assign(probe.dofs(), 0.0);
  if (!set->contains("current_acceleration"))
    probe.current_acceleration.assign(probe.dofs(), 0.0);
  if (!check_values(probe, where + "after this event, ", error)) return false;
  out.set = *set;
  return true;
}

}  // namespace

std::optional<Scenario> parse_scenario(std::string_view text, std::string_view default_name,
                                       std::string& error) {
  json doc;
  if (!parse_document(text, doc, error)) return std::nullopt;
  if (!doc.is_object()) {
    error = "a scenario must be a JSON object {\"format\": \"" + std::string(kScenarioFormat) +
            "\", ...}, got " + shown(doc);
    return std::nullopt;
  }
  if (!check_known(doc, kScenarioKeys, "", error)) return std::nullopt;
  for (std::string_view key : {"format", "cycle_time", "input"})
    if (!doc.contains(key)) {
      error = "missing field " + json_quoted(key) +
              (key == "format" ? " (write \"format\": \"" + std::string(kScenarioFormat) + "\")"
                               : std::string());
      return std::nullopt;
    }
  const json& format = doc.at("format");
  if (!format.is_string() || format.get<std::string>() != kScenarioFormat) {
    error = "format = " + shown(format) + " is not supported (this otg reads \"" +
            std::string(kScenarioFormat) + "\")";
    return std::nullopt;
  }
  Scenario s;
  s.name = std::string(default_name);
  if (!read_string(doc, "name", "", s.name, error)) return std::nullopt;
  if (!read_string(doc, "description", "", s.description, error)) return std::nullopt;
  if (!read_time(doc, "cycle_time", "", true, s.cycle_time, error)) return std::nullopt;
  if (doc.contains("duration_limit") &&
      !read_time(doc, "duration_limit", "", true, s.duration_limit, error))
    return std::nullopt;
  if (s.duration_limit / s.cycle_time > kMaxCycles) {
    error = "duration_limit / cycle_time = " + format_number(s.duration_limit / s.cycle_time) +
            " cycles, more than the " + format_number(kMaxCycles) +
            " simulated at most: lower duration_limit or raise cycle_time";
    return std::nullopt;
  }

  const json& input = doc.at("input");
  if (!input.is_object()) {
    error = "input must be an object with the keys of otg solve, got " + shown(input);
    return std::nullopt;
  }
  ParsedProblem parsed = parse_problem(input);
  if (!parsed.input) {
    error = "input: " + parsed.error.message;
    return std::nullopt;
  }
  s.input = std::move(*parsed.input);
  if (!check_values(s.input, "input: ", error)) return std::nullopt;

  if (const auto events = doc.find("events"); events != doc.end()) {
    if (!events->is_array()) {
      error = "events must be an array of events, got " + shown(*events);
      return std::nullopt;
    }
    DynInput cumulative = s.input;  // the input as the file leaves it after each event
    double last_at = 0;
    std::size_t last_at_index = std::size_t(-1);
    for (std::size_t i = 0; i < events->size(); ++i) {
      ScenarioEvent ev;
      if (!read_event((*events)[i], i, last_at, last_at_index, s, cumulative, ev, error))
        return std::nullopt;
      s.events.push_back(std::move(ev));
    }
  }
  return s;
}

}  // namespace otg::cli
