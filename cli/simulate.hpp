// `otg simulate`: run the online loop (paper Fig. 3) for a scenario with events, write every
// cycle's state as CSV, a JSON summary and optionally an SVG plot. The scenario format is
// cli/SCENARIO_FORMAT.md.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "problem_json.hpp"

namespace otg::cli {

int run_simulate(std::span<const std::string_view> args, Streams io);

// The text of `otg simulate --help` (simulate_help.cpp).
std::string_view simulate_help() noexcept;

inline constexpr std::string_view kScenarioFormat = "otg-scenario/1";

// The keys of a scenario object and of one event.
inline constexpr std::string_view kScenarioKeys[] = {
    "format", "name", "description", "cycle_time", "duration_limit", "input", "events"};
inline constexpr std::string_view kEventKeys[] = {"at", "when", "set", "name"};

// At most this many cycles are simulated (duration_limit / cycle_time).
inline constexpr double kMaxCycles = 1e6;
inline constexpr double kDefaultDurationLimit = 60;

struct ScenarioEvent {
  enum class Trigger { at, target_reached };
  Trigger trigger = Trigger::at;
  double at = 0;        // trigger == at: the time [s]
  std::string name;     // optional label ("" when none)
  nlohmann::json set;   // the input keys it changes (checked: applies without error)
};

struct Scenario {
  std::string name;
  std::string description;
  double cycle_time = 0;
  double duration_limit = kDefaultDurationLimit;
  DynInput input;
  std::vector<ScenarioEvent> events;
};

// Parse and check a scenario document. `default_name` is the name when the document has none.
// On failure returns nullopt and sets `error` to a message naming the field or event.
std::optional<Scenario> parse_scenario(std::string_view text, std::string_view default_name,
                                       std::string& error);

}  // namespace otg::cli
