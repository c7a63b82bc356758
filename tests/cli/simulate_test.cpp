// otg simulate: the online loop for a scenario with events (cli/SCENARIO_FORMAT.md), through the
// built binary: the paper's Fig. 19 scenario, its CSV, summary and plot, and bad scenarios.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "otg_process.hpp"
#include "problem_json.hpp"
#include "simulate.hpp"

namespace otg::cli::test {
namespace {

using nlohmann::json;

const std::string kFig19Type2 = std::string(OTG_SOURCE_DIR) + "/examples/scenarios/fig19_type2.json";
const std::string kFig19 = std::string(OTG_SOURCE_DIR) + "/examples/scenarios/fig19.json";
constexpr double kCycle = 0.001;

bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(std::string_view text, std::string_view part) {
  std::size_t n = 0;
  for (auto i = text.find(part); i != std::string_view::npos; i = text.find(part, i + 1)) ++n;
  return n;
}

struct CsvRow {
  double t = 0;
  std::vector<double> p, v, a;
  std::string duration;  // empty on error
  std::string result;
  bool calculated = false;
  std::string since;     // time since the calculation; empty on error
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// The rows of a CSV written by otg simulate for `dofs` DOFs (checks the header).
std::vector<CsvRow> parse_csv(const std::string& text, std::size_t dofs) {
  std::stringstream s(text);
  std::string line;
  std::getline(s, line);
  std::string header = "t";
  for (std::size_t k = 0; k < dofs; ++k)
    header += ",p" + std::to_string(k) + ",v" + std::to_string(k) + ",a" + std::to_string(k);
  EXPECT_EQ(line, header + ",duration,result,calculated,time_since_calculation");
  std::vector<CsvRow> rows;
  while (std::getline(s, line)) {
    const auto c = split(line);
    if (c.size() != 3 * dofs + 5 || (c[3 * dofs + 3] != "0" && c[3 * dofs + 3] != "1")) {
      ADD_FAILURE() << "bad CSV row: " << line;
      break;
    }
    CsvRow r;
    r.t = std::stod(c[0]);
    for (std::size_t k = 0; k < dofs; ++k) {
      r.p.push_back(std::stod(c[1 + 3 * k]));
      r.v.push_back(std::stod(c[2 + 3 * k]));
      r.a.push_back(std::stod(c[3 + 3 * k]));
    }
    r.duration = c[3 * dofs + 1];
    r.result = c[3 * dofs + 2];
    r.calculated = c[3 * dofs + 3] == "1";
    r.since = c[3 * dofs + 4];
    rows.push_back(std::move(r));
  }
  return rows;
}

void expect_near_all(const json& actual, const std::vector<double>& expected, double tol,
                     const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(actual[k].get<double>(), expected[k], tol) << what << "[" << k << "]";
}

// One run of a scenario file with every output in a file.
struct Simulation {
  RunResult run;
  json summary;
  std::string csv_text;
  std::string svg;
  std::vector<CsvRow> rows;
};

Simulation simulate(const std::string& scenario, std::size_t dofs, bool recompute = false) {
  Simulation s;
  const auto csv = temp_path("run.csv"), summary = temp_path("summary.json"),
             svg = temp_path("plot.svg");
  std::vector<std::string> args = {"simulate", scenario, "--csv", csv.string(),
                                   "--summary", summary.string(), "--plot", svg.string()};
  if (recompute) args.emplace_back("--recompute");
  s.run = run_otg(args);
  s.csv_text = read_text(csv);
  const std::string summary_text = read_text(summary);
  if (!summary_text.empty()) s.summary = json::parse(summary_text);
  s.svg = read_text(svg);
  if (!s.csv_text.empty()) s.rows = parse_csv(s.csv_text, dofs);
  return s;
}

const Simulation& fig19_type2() {
  static const Simulation s = simulate(kFig19Type2, 2);
  return s;
}

TEST(CliSimulate, Fig19Type2Runs) {
  const Simulation& s = fig19_type2();
  ASSERT_EQ(s.run.status, 0) << s.run.err;
  EXPECT_EQ(s.run.err, "");
  EXPECT_EQ(s.run.out, "");  // every output went to its file
  EXPECT_EQ(s.summary.at("format"), "otg-simulate-summary/1");
  EXPECT_EQ(s.summary.at("scenario"), "fig19_type2");
  EXPECT_EQ(s.summary.at("end"), "completed");
  EXPECT_EQ(s.summary.at("dofs"), 2);
  EXPECT_TRUE(s.summary.at("errors").empty());
  ASSERT_EQ(s.summary.at("cycles").get<std::size_t>(), s.rows.size());
  EXPECT_GT(s.rows.size(), 3000u);
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    ASSERT_NEAR(s.rows[i].t, static_cast<double>(i) * kCycle, 1e-12) << i;
    ASSERT_TRUE(s.rows[i].result == "working" || s.rows[i].result == "finished") << i;
    // within the limits of Fig. 19: Vmax = (300, 200), Amax = (200, 300)
    ASSERT_LE(std::abs(s.rows[i].v[0]), 300 + 1e-9) << i;
    ASSERT_LE(std::abs(s.rows[i].v[1]), 200 + 1e-9) << i;
    ASSERT_LE(std::abs(s.rows[i].a[0]), 200) << i;
    ASSERT_LE(std::abs(s.rows[i].a[1]), 300) << i;
  }
  EXPECT_EQ(s.rows.front().p, (std::vector<double>{100, 200}));
}

TEST(CliSimulate, EventAtFiresInTheCycleAtItsTime) {
  const Simulation& s = fig19_type2();
  ASSERT_EQ(s.run.status, 0) << s.run.err;
  const json& ev = s.summary.at("events").at(0);
  EXPECT_EQ(ev.at("at"), 1.674);
  ASSERT_TRUE(ev.at("fired").get<bool>());
  const double time = ev.at("time").get<double>();
  EXPECT_GE(time, 1.674 - 1e-12);
  EXPECT_LT(time, 1.674 + kCycle);  // within one cycle
  const auto cycle = ev.at("cycle").get<std::size_t>();
  EXPECT_EQ(cycle, 1674u);
  ASSERT_LT(cycle + 1, s.rows.size());
  EXPECT_NEAR(s.rows[cycle].t, time, 1e-12);
  // the new target is planned in that very cycle: before it, the time left falls by one cycle
  // per cycle; in it, it jumps
  const auto left = [&](std::size_t i) { return std::stod(s.rows[i].duration); };
  EXPECT_NEAR(left(cycle - 2) - left(cycle - 1), kCycle, 1e-9);
  EXPECT_GT(std::abs(left(cycle - 1) - left(cycle) - kCycle), 1e-3);
  EXPECT_NEAR(left(cycle) - left(cycle + 1), kCycle, 1e-9);
}

TEST(CliSimulate, IntermediateAndFinalTargetsAreReached) {
  const Simulation& s = fig19_type2();
  ASSERT_EQ(s.run.status, 0) << s.run.err;
  const json& reached = s.summary.at("targets_reached");
  // the input's target (800, 850) is not reached before the event at 1.674 s
  ASSERT_EQ(reached.size(), 2u) << reached.dump();
  const json& mid = reached[0];
  EXPECT_EQ(mid.at("after_event"), 0);
  expect_near_all(mid.at("target_position"), {800, 600}, 0, "target_position");
  expect_near_all(mid.at("target_velocity"), {100, 100}, 0, "target_velocity");
  expect_near_all(mid.at("position"), {800, 600}, 1e-9, "position when reached");
  expect_near_all(mid.at("velocity"), {100, 100}, 1e-9, "velocity when reached");
  const json& last = reached[1];
  EXPECT_EQ(last.at("after_event"), 1);
  expect_near_all(last.at("position"), {800, 850}, 1e-9, "position when reached");
  expect_near_all(last.at("velocity"), {0, 0}, 1e-9, "velocity when reached");
  EXPECT_GT(last.at("time").get<double>(), mid.at("time").get<double>());

  // the sampled states: at the first cycle after the intermediate target was reached the DOFs
  // move on with the target velocity; the last row is the final target at rest
  const auto after = mid.at("cycle").get<std::size_t>() + 1;
  const double dt = s.rows[after].t - mid.at("time").get<double>();
  ASSERT_GT(dt, 0);
  ASSERT_LE(dt, kCycle + 1e-12);
  EXPECT_NEAR(s.rows[after].p[0], 800 + 100 * dt, 1e-9);
  EXPECT_NEAR(s.rows[after].p[1], 600 + 100 * dt, 1e-9);
  EXPECT_NEAR(s.rows[after].v[0], 100, 1e-9);
  EXPECT_NEAR(s.rows[after].v[1], 100, 1e-9);
  const CsvRow& end = s.rows.back();
  EXPECT_NEAR(end.p[0], 800, 1e-9);
  EXPECT_NEAR(end.p[1], 850, 1e-9);
  EXPECT_NEAR(end.v[0], 0, 1e-9);
  EXPECT_NEAR(end.v[1], 0, 1e-9);
  const json& final_state = s.summary.at("final_state");
  expect_near_all(final_state.at("position"), {800, 850}, 1e-9, "final position");
  expect_near_all(final_state.at("velocity"), {0, 0}, 1e-9, "final velocity");
  expect_near_all(final_state.at("acceleration"), {0, 0}, 1e-9, "final acceleration");
}

TEST(CliSimulate, SummaryTimesAgreeWithTheCsv) {
  const Simulation& s = fig19_type2();
  ASSERT_EQ(s.run.status, 0) << s.run.err;
  for (const json& r : s.summary.at("targets_reached")) {
    const auto cycle = r.at("cycle").get<std::size_t>();
    ASSERT_LT(cycle, s.rows.size());
    const CsvRow& row = s.rows[cycle];
    EXPECT_EQ(row.result, "finished") << r.dump();
    EXPECT_EQ(s.rows[cycle - 1].result, "working") << r.dump();  // the first finished cycle
    EXPECT_NEAR(row.t + std::stod(row.duration), r.at("time").get<double>(), 1e-12);
    EXPECT_GE(r.at("time").get<double>(), row.t);
    EXPECT_LE(r.at("time").get<double>(), row.t + kCycle + 1e-12);
  }
  // "when": "target_reached" fires in the cycle after the intermediate target was reached
  const json& when = s.summary.at("events").at(1);
  EXPECT_EQ(when.at("when"), "target_reached");
  EXPECT_EQ(when.at("cycle").get<std::size_t>(),
            s.summary.at("targets_reached")[0].at("cycle").get<std::size_t>() + 1);
  EXPECT_NEAR(when.at("time").get<double>(), s.rows[when.at("cycle").get<std::size_t>()].t, 1e-12);
  // the final state is the last row
  const json& f = s.summary.at("final_state");
  EXPECT_EQ(f.at("time").get<double>(), s.rows.back().t);
  EXPECT_EQ(s.summary.at("duration").get<double>(), s.rows.back().t);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(f.at("position")[k].get<double>(), s.rows.back().p[k]);
    EXPECT_EQ(f.at("velocity")[k].get<double>(), s.rows.back().v[k]);
  }
}

// Paper Fig. 19 with its jerk limits (Type IV-A, Sec. VIII-B), examples/scenarios/fig19.json.
// Paper: the intermediate target (800, 600) with V = (100, 100) is reached "at t = 3879 ms", when
// the second switching occurs, and the final target "at t = 6 s" (the figure: 5998-5999 ms).
// Tolerances: times against the paper at its 1 ms resolution; limits on the CSV rows (the exact
// doubles of the run) relative 1e-12 for |v|, |a| (rounding of a phase ending on a limit) and
// |a(t + T) - a(t)| <= jmax T (1 + 1e-9) for the jerk (a finite difference of accelerations of
// ~300, whose rounding is ~1e-13).
// Both replanning modes: by default the trajectory is calculated in cycle 0 and in the two event
// cycles and continued in between (each row's time_since_calculation is the cycles since then
// times the cycle time); --recompute calculates in every row.
void fig19_type4(bool recompute) {
  const Simulation s = simulate(kFig19, 2, recompute);
  ASSERT_EQ(s.run.status, 0) << s.run.err;
  EXPECT_EQ(s.run.err, "");
  EXPECT_EQ(s.summary.at("end"), "completed");
  EXPECT_EQ(s.summary.at("replanning"), recompute ? "every_cycle" : "on_change");
  std::size_t calculated_in = 0, calculations = 0;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const bool expected = recompute || i == 0 || i == 1674 || i == 3879;
    ASSERT_EQ(s.rows[i].calculated, expected) << "row " << i;
    if (expected) calculated_in = i;
    calculations += expected;
    ASSERT_EQ(std::stod(s.rows[i].since), static_cast<double>(i - calculated_in) * kCycle) << "row " << i;
  }
  EXPECT_EQ(s.summary.at("calculations").get<std::size_t>(), calculations);
  EXPECT_TRUE(s.summary.at("errors").empty());
  ASSERT_EQ(s.summary.at("cycles").get<std::size_t>(), s.rows.size());
  const json& events = s.summary.at("events");
  EXPECT_EQ(events[0].at("cycle"), 1674);
  EXPECT_NEAR(events[0].at("time").get<double>(), 1.674, 1e-12);
  const json& reached = s.summary.at("targets_reached");
  ASSERT_EQ(reached.size(), 2u) << reached.dump();

  // the intermediate target: reached in (3.878, 3.879] s, the second switching at cycle 3879
  const json& mid = reached[0];
  EXPECT_EQ(mid.at("after_event"), 0);
  const double t_mid = mid.at("time").get<double>();
  EXPECT_GT(t_mid, 3.878);
  EXPECT_LE(t_mid, 3.879);
  EXPECT_EQ(events[1].at("cycle"), 3879);
  expect_near_all(mid.at("position"), {800, 600}, 1e-9, "mid position");
  expect_near_all(mid.at("velocity"), {100, 100}, 1e-9, "mid velocity");
  expect_near_all(mid.at("acceleration"), {0, 0}, 1e-9, "mid acceleration");
  // both DOFs pass their target position within that one cycle, and one cycle later both have
  // moved on with V = (100, 100) from the same instant: time-synchronized
  const auto c_mid = mid.at("cycle").get<std::size_t>();
  ASSERT_LT(c_mid + 1, s.rows.size());
  const double dt = s.rows[c_mid + 1].t - t_mid;
  ASSERT_GT(dt, 0);
  const double mid_target[2] = {800, 600};
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT(s.rows[c_mid].p[k], mid_target[k]) << "DOF " << k;
    EXPECT_GT(s.rows[c_mid + 1].p[k], mid_target[k]) << "DOF " << k;
    EXPECT_NEAR(s.rows[c_mid + 1].p[k], mid_target[k] + 100 * dt, 1e-9) << "DOF " << k;
    EXPECT_NEAR(s.rows[c_mid + 1].v[k], 100, 1e-9) << "DOF " << k;
  }

  // the final target: reached in [5.998, 5.999] s, by both DOFs in the same cycle
  const json& last = reached[1];
  EXPECT_EQ(last.at("after_event"), 1);
  const double t_last = last.at("time").get<double>();
  EXPECT_GE(t_last, 5.998);
  EXPECT_LE(t_last, 5.999);
  expect_near_all(s.summary.at("final_state").at("position"), {800, 850}, 1e-9, "final");
  expect_near_all(s.summary.at("final_state").at("velocity"), {0, 0}, 1e-9, "final");
  expect_near_all(s.summary.at("final_state").at("acceleration"), {0, 0}, 1e-9, "final");
  const double final_target[2] = {800, 850};
  std::size_t at_target[2] = {s.rows.size(), s.rows.size()};  // first row from which on at rest there
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t i = s.rows.size(); i-- > 0;) {
      const CsvRow& r = s.rows[i];
      if (std::abs(r.p[k] - final_target[k]) > 1e-9 || std::abs(r.v[k]) > 1e-9 || std::abs(r.a[k]) > 1e-9) break;
      at_target[k] = i;
    }
  EXPECT_EQ(at_target[0], at_target[1]);
  EXPECT_EQ(at_target[0], last.at("cycle").get<std::size_t>() + 1);
  EXPECT_EQ(at_target[0], s.rows.size() - 1);

  // within the limits of Fig. 19 in every cycle: Vmax = (300, 200), Amax = (200, 300),
  // Jmax = (400, 500)
  const double vmax[2] = {300, 200}, amax[2] = {200, 300}, jmax[2] = {400, 500};
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    ASSERT_TRUE(s.rows[i].result == "working" || s.rows[i].result == "finished") << i;
    for (std::size_t k = 0; k < 2; ++k) {
      ASSERT_LE(std::abs(s.rows[i].v[k]), vmax[k] * (1 + 1e-12)) << "row " << i << " DOF " << k;
      ASSERT_LE(std::abs(s.rows[i].a[k]), amax[k] * (1 + 1e-12)) << "row " << i << " DOF " << k;
      if (i > 0) {
        ASSERT_LE(std::abs(s.rows[i].a[k] - s.rows[i - 1].a[k]), jmax[k] * kCycle * (1 + 1e-9))
            << "row " << i << " DOF " << k;
      }
    }
  }
  EXPECT_EQ(count(s.svg, "class='panel"), 7u);  // 3 quantities x 2 DOFs + the path
}

TEST(CliSimulate, Fig19TypeIV) { fig19_type4(false); }

TEST(CliSimulate, Fig19TypeIVRecompute) { fig19_type4(true); }

TEST(CliSimulate, PlotHasAPanelPerQuantityAndDofAndThePath) {
  const Simulation& s = fig19_type2();
  ASSERT_EQ(s.run.status, 0) << s.run.err;
  ASSERT_TRUE(s.svg.starts_with("<svg")) << s.svg.substr(0, 100);
  EXPECT_TRUE(s.svg.ends_with("</svg>\n"));
  EXPECT_EQ(count(s.svg, "class='panel"), 7u);  // 3 quantities x 2 DOFs + the path
  EXPECT_EQ(count(s.svg, "class='panel time-panel'"), 6u);
  // readable: value and time ticks with gridlines in every time panel, and the limits drawn
  // (+-vmax in the velocity panels, +-amax in the acceleration panels, of both DOFs)
  EXPECT_GE(count(s.svg, "class='tick'"), 6u * 6u);
  EXPECT_EQ(count(s.svg, "t [s]"), 6u);
  EXPECT_EQ(count(s.svg, "class='limit'"), 8u);
  EXPECT_EQ(count(s.svg, ">+vmax<"), 2u);
  EXPECT_EQ(count(s.svg, ">-amax<"), 2u);
  EXPECT_EQ(count(s.svg, "class='panel xy-panel'"), 1u);
  for (std::string_view title : {"DOF 0 position", "DOF 0 velocity", "DOF 0 acceleration",
                                 "DOF 1 position", "DOF 1 velocity", "DOF 1 acceleration"})
    EXPECT_TRUE(contains(s.svg, "data-title='" + std::string(title) + "'")) << title;
  // 2 events and 2 targets reached, marked in each of the 6 time panels
  EXPECT_EQ(count(s.svg, "class='marker'"), 4u * 6u);

  // one DOF: 3 panels, no path
  const auto one = write_temp_file("one.json", R"({"format": "otg-scenario/1", "cycle_time": 0.01,
    "input": {"current_position": [0], "target_position": [1], "max_velocity": [1],
              "max_acceleration": [1]}})");
  const Simulation s1 = simulate(one.string(), 1);
  ASSERT_EQ(s1.run.status, 0) << s1.run.err;
  EXPECT_EQ(count(s1.svg, "class='panel"), 3u);
  EXPECT_EQ(count(s1.svg, "class='panel xy-panel'"), 0u);
}

std::string scenario_with(std::string_view events, std::string_view extra = "") {
  return std::string(R"({"format": "otg-scenario/1", "cycle_time": 0.001, )") +
         std::string(extra) +
         R"("input": {"current_position": [0, 0], "target_position": [1, 2],
                      "max_velocity": [1, 1], "max_acceleration": [1, 1]}, "events": )" +
         std::string(events) + "}";
}

struct BadScenario {
  const char* what;
  std::string text;
  const char* message;  // a part of the message
};

TEST(CliSimulate, BadScenariosAreUsageErrorsNamingTheProblem) {
  const std::string input =
      R"("input": {"current_position": [0], "target_position": [1], "max_velocity": [1], "max_acceleration": [1]})";
  const std::vector<BadScenario> cases = {
      {"malformed", "{\"format\": \"otg-scenario/1\",\n  \"cycle_time\": }", "line 2"},
      {"not an object", "[1, 2]", "must be a JSON object"},
      {"no format", R"({"cycle_time": 0.001, )" + input + "}", "missing field \"format\""},
      {"wrong format", R"({"format": "otg-scenario/9", "cycle_time": 0.001, )" + input + "}",
       "otg-scenario/9"},
      {"unknown key", scenario_with("[]", R"("cycle_tim": 1, )"),
       "unknown field \"cycle_tim\" (did you mean \"cycle_time\"?)"},
      {"duplicate key", scenario_with("[]", R"("name": "a", "name": "b", )"),
       "duplicate field \"name\""},
      {"no cycle time", R"({"format": "otg-scenario/1", )" + input + "}",
       "missing field \"cycle_time\""},
      {"bad cycle time", R"({"format": "otg-scenario/1", "cycle_time": -1, )" + input + "}",
       "cycle_time = -1 must be > 0"},
      {"too many cycles", scenario_with("[]", R"("duration_limit": 1e6, )"), "cycles"},
      {"no input", R"({"format": "otg-scenario/1", "cycle_time": 0.001})",
       "missing field \"input\""},
      {"input wrong length",
       R"({"format": "otg-scenario/1", "cycle_time": 0.001, "input": {"current_position": [0], "target_position": [1, 2], "max_velocity": [1], "max_acceleration": [1]}})",
       "input: target_position has 2 entries but current_position has 1 entry"},
      {"input bad limit",
       R"({"format": "otg-scenario/1", "cycle_time": 0.001, "input": {"current_position": [0], "target_position": [1], "max_velocity": [0], "max_acceleration": [1]}})",
       "input: max_velocity[0] = 0 must be > 0"},
      {"events not an array", scenario_with("{}"), "events must be an array"},
      {"event not an object", scenario_with("[3]"), "events[0]: an event must be an object"},
      {"event without trigger", scenario_with(R"([{"set": {"target_position": [3, 3]}}])"),
       "events[0]: needs a trigger"},
      {"event with both triggers",
       scenario_with(R"([{"at": 1, "when": "target_reached", "set": {"target_position": [3, 3]}}])"),
       "events[0]: has both \"at\" and \"when\""},
      {"unknown condition",
       scenario_with(R"([{"when": "arrived", "set": {"target_position": [3, 3]}}])"),
       "events[0]: when = \"arrived\" is not a known condition"},
      {"unknown event key",
       scenario_with(R"([{"at": 1, "sets": {"target_position": [3, 3]}}])"),
       "events[0]: unknown field \"sets\" (did you mean \"set\"?)"},
      {"times not increasing",
       scenario_with(R"([{"at": 2, "set": {"target_position": [3, 3]}},
                         {"when": "target_reached", "set": {"target_position": [4, 4]}},
                         {"at": 1.5, "set": {"target_position": [5, 5]}}])"),
       "events[2]: at = 1.5 is not after events[0].at = 2"},
      {"negative time", scenario_with(R"([{"at": -1, "set": {"target_position": [3, 3]}}])"),
       "events[0]: at = -1 must be >= 0"},
      {"time beyond the limit",
       scenario_with(R"([{"at": 100, "set": {"target_position": [3, 3]}}])"),
       "events[0]: at = 100 is beyond duration_limit = 60"},
      {"no set", scenario_with(R"([{"at": 1}])"), "events[0]: missing field \"set\""},
      {"empty set", scenario_with(R"([{"at": 1, "set": {}}])"), "events[0]: set must be an object"},
      {"unknown set key",
       scenario_with(R"([{"at": 1, "set": {"target_positon": [3, 3]}}])"),
       "events[0]: set: unknown field \"target_positon\" (did you mean \"target_position\"?)"},
      {"set wrong length", scenario_with(R"([{"at": 1, "set": {"target_position": [3]}}])"),
       "events[0]: set: target_position has 1 entry but input.current_position has 2 entries"},
      {"set wrong type", scenario_with(R"([{"at": 1, "set": {"enabled": [1, 0]}}])"),
       "events[0]: set: enabled[0] must be true or false"},
      {"set bad value",
       scenario_with(R"([{"at": 1, "set": {"target_position": [3, 3]}},
                         {"at": 2, "set": {"target_velocity": [0, 5]}}])"),
       "events[1]: after this event, target_velocity[1] = 5 exceeds max_velocity[1] = 1"},
  };
  for (const BadScenario& c : cases) {
    const auto file = write_temp_file("bad.json", c.text);
    const auto csv = temp_path("bad.csv");
    const auto r = run_otg({"simulate", file.string(), "--csv", csv.string()});
    EXPECT_EQ(r.status, 2) << c.what << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << c.what << ": " << r.err;
    EXPECT_TRUE(contains(r.err, file.string())) << c.what << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(csv)) << c.what << ": nothing is written";
    EXPECT_EQ(r.out, "") << c.what;
  }
}

TEST(CliSimulate, DurationLimitIsExitStatusOne) {
  const auto file = write_temp_file(
      "slow.json", scenario_with(R"([{"at": 0.5, "set": {"target_position": [5, 5]}}])",
                                 R"("duration_limit": 2, )"));
  const auto r = run_otg({"simulate", file.string(), "--csv", "/dev/null", "--summary", "-"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "duration_limit")) << r.err;
  const json summary = json::parse(r.out);
  EXPECT_EQ(summary.at("end"), "duration_limit");
  ASSERT_EQ(summary.at("errors").size(), 1u);
  EXPECT_EQ(summary.at("errors")[0].at("code"), "duration_limit");
  EXPECT_TRUE(contains(summary.at("errors")[0].at("message").get<std::string>(), "not reached"));
  EXPECT_EQ(summary.at("cycles"), 2001);  // t = 0 ... 2 s
  EXPECT_TRUE(summary.at("events")[0].at("fired").get<bool>());
}

TEST(CliSimulate, EventsChangeLimitsSelectionAndTheCurrentState) {
  // a sensor-guided phase hands over at 0.3 s: the current state jumps; DOF 1 is deselected
  // at 0.5 s and holds its state; when the target is reached, DOF 1 is selected again with a
  // higher velocity limit and a new target
  const auto file = write_temp_file("handover.json", scenario_with(R"([
      {"at": 0.3, "set": {"current_position": [0.5, 0.25], "current_velocity": [0, 0],
                          "current_acceleration": [0, 0]}},
      {"at": 0.5, "set": {"enabled": [true, false]}},
      {"when": "target_reached", "set": {"enabled": [true, true], "max_velocity": [1, 2],
                                         "target_position": [1, -1]}}])"));
  const auto csv = temp_path("handover.csv");
  const auto r = run_otg({"simulate", file.string(), "--csv", csv.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const json summary = json::parse(r.out);  // to stdout: the CSV went to a file
  const auto rows = parse_csv(read_text(csv), 2);
  EXPECT_EQ(rows[300].p, (std::vector<double>{0.5, 0.25}));
  const auto held = rows[500].p[1];
  for (std::size_t i = 500; i < summary.at("events")[2].at("cycle").get<std::size_t>(); ++i)
    ASSERT_EQ(rows[i].p[1], held) << i;
  EXPECT_EQ(summary.at("targets_reached").size(), 2u);
  EXPECT_NEAR(rows.back().p[0], 1, 1e-9);
  EXPECT_NEAR(rows.back().p[1], -1, 1e-9);
  double vmax = 0;
  for (const CsvRow& row : rows) vmax = std::max(vmax, std::abs(row.v[1]));
  EXPECT_GT(vmax, 1.01);  // the raised limit was used
}

TEST(CliSimulate, DefaultStreams) {
  const auto file = write_temp_file("one.json", R"({"format": "otg-scenario/1", "name": "tiny",
    "cycle_time": 0.1, "input": {"current_position": [0], "target_position": [1],
                                 "max_velocity": [1], "max_acceleration": [1]}})");
  // CSV to stdout, summary to stderr
  const auto r = run_otg({"simulate", file.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.starts_with("t,p0,v0,a0,duration,result,calculated,time_since_calculation\n0,0,0,0,")) << r.out;
  EXPECT_EQ(json::parse(r.err).at("scenario"), "tiny");
  // the scenario from stdin
  const auto in = run_otg({"simulate", "-", "--csv", "/dev/null", "--summary", "-"},
                          read_text(file));
  ASSERT_EQ(in.status, 0) << in.err;
  EXPECT_EQ(json::parse(in.out).at("end"), "completed");
}

// --plot without --csv writes no CSV to the terminal (the plot was asked for), the summary to
// standard output; with --csv - as well, the CSV is there.
TEST(CliSimulate, PlotWithoutCsvPrintsNoRows) {
  const auto svg = temp_path("quiet.svg");
  const auto r = run_otg({"simulate", kFig19Type2, "--plot", svg.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("t,p0,v0,a0"), std::string::npos) << r.out.substr(0, 200);
  EXPECT_EQ(json::parse(r.out).at("end"), "completed");
  EXPECT_TRUE(read_text(svg).starts_with("<svg"));
  const auto both = run_otg({"simulate", kFig19Type2, "--plot", svg.string(), "--csv", "-"});
  ASSERT_EQ(both.status, 0) << both.err;
  EXPECT_TRUE(both.out.starts_with("t,p0,v0,a0")) << both.out.substr(0, 200);
}

TEST(CliSimulate, UsageErrors) {
  EXPECT_EQ(run_otg({"simulate"}).status, 2);
  const auto missing = temp_path("missing.json").string();
  const auto r = run_otg({"simulate", missing});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, missing)) << r.err;
  EXPECT_EQ(run_otg({"simulate", kFig19Type2, "--frobnicate"}).status, 2);
  EXPECT_EQ(run_otg({"simulate", kFig19Type2, kFig19Type2}).status, 2);
  EXPECT_EQ(run_otg({"simulate", kFig19Type2, "--csv"}).status, 2);
  EXPECT_EQ(run_otg({"simulate", kFig19Type2, "--csv", "-", "--summary", "-"}).status, 2);
  EXPECT_EQ(run_otg({"simulate", kFig19Type2, "--csv", "/dev/null", "--csv", "/dev/null"}).status, 2);
  EXPECT_EQ(run_otg({"simulate", kFig19Type2, "--csv", "/dev/null", "--recompute", "--recompute"}).status, 2);
  const auto unwritable = (temp_path("no-such-dir") / "x.csv").string();
  const auto w = run_otg({"simulate", kFig19Type2, "--csv", unwritable});
  EXPECT_EQ(w.status, 2);
  EXPECT_TRUE(contains(w.err, unwritable)) << w.err;
  const auto csv = temp_path("before-plot.csv");
  const auto unwritable_svg = (temp_path("no-such-dir") / "x.svg").string();
  const auto p = run_otg({"simulate", kFig19Type2, "--csv", csv.string(), "--plot", unwritable_svg});
  EXPECT_EQ(p.status, 2);
  EXPECT_TRUE(contains(p.err, unwritable_svg)) << p.err;
  EXPECT_EQ(read_text(csv), "") << "the plot file is checked before the run";
  EXPECT_EQ(run_otg({"simulate", kFig19Type2, "--csv", "/dev/null", "--plot", "-"}).status, 2);
}

TEST(CliSimulate, HelpDocumentsEverything) {
  const auto r = run_otg({"simulate", "--help"});
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  for (std::string_view key : kScenarioKeys) EXPECT_TRUE(contains(r.out, key)) << key;
  for (std::string_view key : kEventKeys) EXPECT_TRUE(contains(r.out, key)) << key;
  for (std::string_view key : kProblemKeys) EXPECT_TRUE(contains(r.out, key)) << key;
  for (std::string_view word :
       {"--csv", "--summary", "--plot", "--recompute", "t,p0,v0,a0,p1,v1,a1,...,duration,result,calculated,time_since_calculation",
        "target_reached", "replanning", "calculations",
        "targets_reached", "final_state", "Exit status", "unsupported_type", "duration_limit",
        "SCENARIO_FORMAT.md", "otg-scenario/1", "otg-simulate-summary/1"})
    EXPECT_TRUE(contains(r.out, word)) << word;
  EXPECT_EQ(run_otg({"help", "simulate"}).out, r.out);
  EXPECT_TRUE(contains(run_otg({"--help"}).out, "simulate"));
}

// The scenario format document shows the Fig. 19 scenario files as they are.
TEST(CliSimulate, FormatDocumentShowsTheExampleFiles) {
  const std::string doc = read_text(std::string(OTG_SOURCE_DIR) + "/cli/SCENARIO_FORMAT.md");
  for (const std::string& file : {kFig19, kFig19Type2})
    EXPECT_TRUE(contains(doc, read_text(file))) << file << " differs from its copy in the doc";
  for (std::string_view key : kScenarioKeys) EXPECT_TRUE(contains(doc, key)) << key;
  for (std::string_view key : kEventKeys) EXPECT_TRUE(contains(doc, key)) << key;
}

}  // namespace
}  // namespace otg::cli::test
