// The paper's Type IV examples through the built `otg` binary: Figs. 17 and 18/19 through
// `otg solve` (the online run of Fig. 19 with its sensor event is CliSimulate.Fig19TypeIV in
// simulate_test.cpp), and Sec. VII's Fig. 15 through `otg simulate examples/scenarios/fig15.json`.
// Values and tolerances as in tests/runtime/type4_paper_test.cpp (closed forms 1e-12 s; the
// paper's printed figures at their resolution).
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "otg_process.hpp"

namespace otg::cli::test {
namespace {

using nlohmann::json;

const std::string kFig17 =
    R"({"current_position":[100,-200,400,-800],"current_velocity":[300,-200,-50,200],)"
    R"("current_acceleration":[-350,-300,-50,350],"target_position":[-800,-500,-300,-400],)"
    R"("target_velocity":[-50,-50,-100,-400],"max_velocity":[800,750,150,600],)"
    R"("max_acceleration":[400,400,100,300],"max_jerk":[200,400,100,600]})";

const std::string kFig19 =
    R"({"current_position":[100,200],"target_position":[800,850],"max_velocity":[300,200],)"
    R"("max_acceleration":[200,300],"max_jerk":[400,500]})";

json solve_one(const std::string& line) {
  const auto r = run_otg({"solve"}, line + "\n");
  EXPECT_EQ(r.status, 0) << r.err;
  const auto lines = r.json_lines();
  EXPECT_EQ(lines.size(), 1u) << r.out;
  return lines.empty() ? json::object() : lines[0];
}

// Fig. 17: t_sync 5.3381 s (paper: 5340 cycles of 1 ms, see type4_paper_test.cpp), determined by
// DOF 3 (1-based; index 2), Step 2 profiles as printed in the paper.
TEST(CliType4Paper, Fig17) {
  const json o = solve_one(kFig17);
  ASSERT_EQ(o.at("result"), "ok") << o;
  const double t_sync = o.at("duration").get<double>();
  EXPECT_NEAR(t_sync, 5.3381, 0.0005);
  EXPECT_NEAR(t_sync, 5.340, 0.002);
  const json& md = o.at("min_durations");
  ASSERT_EQ(md.size(), 4u);
  EXPECT_EQ(md[2].get<double>(), t_sync);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LE(md[k].get<double>(), md[2].get<double>()) << k;
  for (std::size_t k = 0; k < 4; ++k)
    for (const json& iv : o.at("inoperative")[k])
      EXPECT_FALSE(iv[0].get<double>() < t_sync && t_sync < iv[1].get<double>()) << k;
  EXPECT_EQ(o.at("profiles"), json::parse(R"(["NegTrapZeroPosTri","PosTriZeroNegTri",)"
                                          R"("NegTrapZeroPosTri","NegTriZeroNegTrap"])"));
}

// Fig. 19 without the sensor event: t_min = Ta + dp / vmax with Ta = vmax / amax + amax / jmax
// (13/3 s and 4.51666.. s), t_sync = DOF 1's (paper: 4518 ms), trapezoidal acceleration profiles.
TEST(CliType4Paper, Fig19WithoutEvent) {
  const json o = solve_one(kFig19);
  ASSERT_EQ(o.at("result"), "ok") << o;
  const double t1 = 200.0 / 300 + 300.0 / 500 + 650.0 / 200;
  EXPECT_NEAR(o.at("duration").get<double>(), t1, 1e-12);
  EXPECT_NEAR(o.at("duration").get<double>(), 4.5167, 0.00005);
  EXPECT_NEAR(o.at("min_durations")[0].get<double>(), 13.0 / 3, 1e-12);
  EXPECT_NEAR(o.at("min_durations")[1].get<double>(), t1, 1e-12);
  EXPECT_EQ(o.at("inoperative"), json::parse("[[],[]]"));
  EXPECT_EQ(o.at("profiles"), json::parse(R"(["PosTrapZeroNegTrap","PosTrapZeroNegTrap"])"));
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Sec. VII, Fig. 15: from (50, 50) through the seven intermediate states the paper lists to
// (700, 300) at rest; every target is reached in order (each 'when target_reached' event fires
// in the cycle after), at its position and velocity (1e-9: the summary's state is the trajectory's
// end).
// Both replanning modes (--recompute: every cycle calculates).
void fig15_waypoints(bool recompute) {
  const auto summary = temp_path("fig15.json"), csv = temp_path("fig15.csv");
  std::vector<std::string> args = {"simulate", std::string(OTG_SOURCE_DIR) + "/examples/scenarios/fig15.json",
                                   "--csv", csv.string(), "--summary", summary.string()};
  if (recompute) args.emplace_back("--recompute");
  const auto r = run_otg(args);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string text = read_text(summary);
  ASSERT_FALSE(text.empty()) << r.err;
  const json s = json::parse(text);
  EXPECT_EQ(s.at("end"), "completed") << s.at("errors").dump();
  const std::vector<std::vector<double>> p = {{300, 100}, {500, 300}, {400, 450}, {400, 600},
                                              {500, 800}, {650, 850}, {800, 800}, {700, 300}};
  const std::vector<std::vector<double>> v = {{80, 30}, {-30, 100}, {-10, 100}, {-50, 80},
                                              {60, 40}, {120, 0},   {150, -70}, {0, 0}};
  const json& reached = s.at("targets_reached");
  ASSERT_EQ(reached.size(), p.size()) << reached.dump();
  // on_change: cycle 0 and the cycle of each of the 7 events calculate, no other
  EXPECT_EQ(s.at("calculations").get<std::size_t>(), recompute ? s.at("cycles").get<std::size_t>() : 8u);
  double last_time = 0;
  for (std::size_t h = 0; h < p.size(); ++h) {
    const json& t = reached[h];
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(t.at("target_position")[k].get<double>(), p[h][k]) << h;
      EXPECT_NEAR(t.at("position")[k].get<double>(), p[h][k], 1e-9) << h;
      EXPECT_NEAR(t.at("velocity")[k].get<double>(), v[h][k], 1e-9) << h;
    }
    EXPECT_GT(t.at("time").get<double>(), last_time) << h;
    last_time = t.at("time").get<double>();
    if (h > 0) {
      EXPECT_EQ(t.at("after_event"), h - 1);
    }
  }
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(s.at("final_state").at("position")[k].get<double>(), p.back()[k], 1e-9);
    EXPECT_NEAR(s.at("final_state").at("velocity")[k].get<double>(), 0, 1e-9);
  }
}

TEST(CliType4Paper, Fig15Waypoints) { fig15_waypoints(false); }

TEST(CliType4Paper, Fig15WaypointsRecompute) { fig15_waypoints(true); }

}  // namespace
}  // namespace otg::cli::test
