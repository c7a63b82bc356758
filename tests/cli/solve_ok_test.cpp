// otg solve on valid problems: values against closed forms, disabled DOFs, the stream format.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <otg/otg.hpp>

#include "otg_process.hpp"

namespace otg::cli::test {
namespace {

using nlohmann::json;

// Paper Fig. 6 (Type II, one DOF): a = 20, p = 50, v = 80, pt = 300, vt = 70, vmax = 1000.
const std::string kFig6 =
    R"({"current_position":[50],"current_velocity":[80],"target_position":[300],)"
    R"("target_velocity":[70],"max_velocity":[1000],"max_acceleration":[20]})";

struct Fig6Closed {
  double t_min, t_begin, t_end;
};

// t_min: +a up to the peak velocity vp, then -a down to vt, with vp^2 = a dp + (v^2 + vt^2) / 2.
// Inoperative interval: -a down to vl, then +a up to vt, with vl^2 = (v^2 + vt^2) / 2 - a dp;
// vl = +root gives t_begin, vl = -root gives t_end.
Fig6Closed fig6_closed_form() {
  const double a = 20, p = 50, v = 80, pt = 300, vt = 70;
  const double vp = std::sqrt(a * (pt - p) + (v * v + vt * vt) / 2);
  const double root = std::sqrt((v * v + vt * vt) / 2 - a * (pt - p));
  return {(2 * vp - v - vt) / a, (v + vt - 2 * root) / a, (v + vt + 2 * root) / a};
}

TEST(CliSolveOk, PaperFig6TypeII) {
  const auto r = run_otg({"solve"}, kFig6 + "\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = r.json_lines();
  ASSERT_EQ(lines.size(), 1u);
  const json& o = lines[0];
  const Fig6Closed c = fig6_closed_form();
  EXPECT_EQ(o.at("result"), "ok");
  EXPECT_NEAR(o.at("duration").get<double>(), 2.8198, 1e-4);
  EXPECT_NEAR(o.at("duration").get<double>(), c.t_min, 1e-12);
  ASSERT_EQ(o.at("min_durations").size(), 1u);
  EXPECT_NEAR(o.at("min_durations")[0].get<double>(), c.t_min, 1e-12);
  ASSERT_EQ(o.at("inoperative").size(), 1u);
  ASSERT_EQ(o.at("inoperative")[0].size(), 1u);
  const json& interval = o.at("inoperative")[0][0];
  ASSERT_EQ(interval.size(), 2u);
  EXPECT_NEAR(interval[0].get<double>(), 4.9505, 1e-4);
  EXPECT_NEAR(interval[1].get<double>(), 10.0495, 1e-4);
  EXPECT_NEAR(interval[0].get<double>(), c.t_begin, 1e-12);
  EXPECT_NEAR(interval[1].get<double>(), c.t_end, 1e-12);
  EXPECT_EQ(o.at("profiles"), json::array({"PosZeroNeg"}));
}

TEST(CliSolveOk, KeysInDocumentedOrder) {
  const auto r = run_otg({"solve"}, kFig6 + "\n");
  EXPECT_EQ(r.out.rfind(R"({"result":"ok","duration":)", 0), 0u) << r.out;
  const auto md = r.out.find("\"min_durations\"");
  const auto in = r.out.find("\"inoperative\"");
  const auto pr = r.out.find("\"profiles\"");
  EXPECT_LT(md, in);
  EXPECT_LT(in, pr);
  EXPECT_NE(pr, std::string::npos);
}

// The numbers written read back as exactly the doubles the library calculated.
TEST(CliSolveOk, NumbersRoundTrip) {
  otg::Input<0, double> in(1);
  in.current_position = {50};
  in.current_velocity = {80};
  in.target_position = {300};
  in.target_velocity = {70};
  in.max_velocity = {1000};
  in.max_acceleration = {20};
  otg::Trajectory<0, double> traj(1);
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, traj, diag), otg::Result::finished);

  const auto lines = run_otg({"solve"}, kFig6 + "\n").json_lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].at("duration").get<double>(), traj.duration);
  EXPECT_EQ(lines[0].at("min_durations")[0].get<double>(), traj.timing[0].t_min);
  EXPECT_EQ(lines[0].at("inoperative")[0][0][0].get<double>(), traj.timing[0].t_begin);
  EXPECT_EQ(lines[0].at("inoperative")[0][0][1].get<double>(), traj.timing[0].t_end);
}

// Rest to rest: t_min = d / vmax + vmax / amax when the cruise is reached (d >= vmax^2 / amax).
// DOF 1 is disabled; its values (even a negative limit) are not checked.
TEST(CliSolveOk, ThreeDofsOneDisabled) {
  const std::string line =
      R"({"current_position":[0,5,1],"target_position":[1,7,3],"max_velocity":[1,-1,1],)"
      R"("max_acceleration":[1,1,2],"enabled":[true,false,true]})";
  const auto r = run_otg({"solve"}, line + "\n");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto lines = r.json_lines();
  ASSERT_EQ(lines.size(), 1u);
  const json& o = lines[0];
  EXPECT_EQ(o.at("result"), "ok");
  const double t0 = 1.0 / 1 + 1.0 / 1;  // 2
  const double t2 = 2.0 / 1 + 1.0 / 2;  // 2.5
  EXPECT_NEAR(o.at("duration").get<double>(), t2, 1e-12);
  ASSERT_EQ(o.at("min_durations").size(), 3u);
  EXPECT_NEAR(o.at("min_durations")[0].get<double>(), t0, 1e-12);
  EXPECT_TRUE(o.at("min_durations")[1].is_null());
  EXPECT_NEAR(o.at("min_durations")[2].get<double>(), t2, 1e-12);
  EXPECT_EQ(o.at("inoperative"), json::parse("[[],[],[]]"));
  ASSERT_EQ(o.at("profiles").size(), 3u);
  EXPECT_TRUE(o.at("profiles")[0].is_string());
  EXPECT_TRUE(o.at("profiles")[1].is_null());
  EXPECT_TRUE(o.at("profiles")[2].is_string());
}

TEST(CliSolveOk, AllDisabledHasZeroDuration) {
  const auto r = run_otg({"solve"}, R"({"current_position":[0],"target_position":[1],)"
                                    R"("max_velocity":[1],"max_acceleration":[1],)"
                                    R"("enabled":[false]})"
                                    "\n");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto lines = r.json_lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].at("duration").get<double>(), 0.0);
  EXPECT_EQ(lines[0].at("min_durations"), json::parse("[null]"));
  EXPECT_EQ(lines[0].at("profiles"), json::parse("[null]"));
}

TEST(CliSolveOk, OptionalKeysAndInfiniteJerk) {
  const std::string base =
      R"({"current_position":[0],"target_position":[1],"max_velocity":[1],"max_acceleration":[1])";
  const std::string input = base + "}\n" + base + R"(,"max_jerk":"inf"})" + "\n" + base +
                            R"(,"max_jerk":["inf"],"current_velocity":[0],)"
                            R"("current_acceleration":[0],"target_velocity":[0],"enabled":[true]})" +
                            "\n";
  const auto r = run_otg({"solve"}, input);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto lines = r.json_lines();
  ASSERT_EQ(lines.size(), 3u);
  for (const json& o : lines) {
    EXPECT_EQ(o.at("result"), "ok");
    EXPECT_NEAR(o.at("duration").get<double>(), 2.0, 1e-12);  // 2 sqrt(d / a), peak v = vmax
  }
}

TEST(CliSolveOk, InputFileOutputFileBlankLinesAndCrlf) {
  const auto in = write_temp_file("in.jsonl", "\n" + kFig6 + "\r\n   \n" + kFig6);  // no final \n
  const auto out = temp_path("out.jsonl");
  const auto r = run_otg({"solve", "--input", in.string(), "--output=" + out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  RunResult written;
  written.out = run_otg({"solve", "--input=" + in.string()}).out;
  const auto lines = written.json_lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], lines[1]);
  std::ifstream f(out);
  std::string first, second, third;
  ASSERT_TRUE(std::getline(f, first));
  ASSERT_TRUE(std::getline(f, second));
  EXPECT_FALSE(std::getline(f, third));
  EXPECT_EQ(json::parse(first), lines[0]);
}

TEST(CliSolveOk, EmptyInputGivesNoOutput) {
  const auto r = run_otg({"solve"}, "");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
  const auto blank = run_otg({"solve"}, "\n \n\t\n");
  EXPECT_EQ(blank.status, 0);
  EXPECT_EQ(blank.out, "");
}

}  // namespace
}  // namespace otg::cli::test
