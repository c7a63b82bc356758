// otg solve on bad lines: one line per error code, a mix of good and bad lines.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <otg/otg.hpp>

#include "line_error.hpp"
#include "otg_process.hpp"
#include "result_json.hpp"

namespace otg::cli::test {
namespace {

using nlohmann::json;

// A valid one-DOF problem without the closing brace, to append keys to.
const std::string kBase =
    R"({"current_position":[0],"target_position":[1],"max_velocity":[1],"max_acceleration":[1])";
const std::string kGood = kBase + "}";

struct BadLine {
  std::string name;
  std::string line;
  std::string code;
  std::vector<std::string> message_parts;  // each must occur in the message
};

std::ostream& operator<<(std::ostream& os, const BadLine& b) { return os << b.name; }

const BadLine kBadLines[] = {
    {"MalformedJson", R"({"current_position":[0],)", "malformed_json", {"column 25"}},
    {"MalformedLiteral", R"({"current_position":[nan]})", "malformed_json", {"column"}},
    {"DuplicateKey", kBase + R"(,"max_velocity":[2]})", "malformed_json",
     {"duplicate", "max_velocity"}},
    {"NotAnObject", "[1, 2, 3]", "not_an_object", {"object", "array"}},
    {"NotAnObjectNumber", "42", "not_an_object", {"object"}},
    {"MissingField", R"({"current_position":[0],"max_velocity":[1],"max_acceleration":[1]})",
     "missing_field", {"target_position"}},
    {"UnknownField", kBase + R"(,"max_accel":[1]})", "unknown_field", {"\"max_accel\""}},
    {"WrongTypeBareNumber", R"({"current_position":[0],"target_position":[1],"max_velocity":1,)"
                            R"("max_acceleration":[1]})",
     "wrong_type", {"max_velocity", "array", "[1]"}},
    {"WrongTypeEntry", kBase + R"(,"current_velocity":[true]})", "wrong_type",
     {"current_velocity[0]", "number"}},
    {"WrongTypeString", kBase + R"(,"target_velocity":["fast"]})", "wrong_type",
     {"target_velocity[0]"}},
    {"WrongTypeEnabled", kBase + R"(,"enabled":[1]})", "wrong_type", {"enabled[0]"}},
    {"WrongTypeMaxJerk", kBase + R"(,"max_jerk":"none"})", "wrong_type", {"max_jerk"}},
    {"WrongLength", R"({"current_position":[0,0],"target_position":[1,1],"max_velocity":[1],)"
                    R"("max_acceleration":[1,1]})",
     "wrong_length", {"max_velocity", "1 entry", "current_position", "2 entries"}},
    {"WrongLengthEmpty", R"({"current_position":[],"target_position":[],"max_velocity":[],)"
                         R"("max_acceleration":[]})",
     "wrong_length", {"current_position", "0 entries"}},
    {"NotFiniteNan", kBase + R"(,"current_velocity":["nan"]})", "not_finite",
     {"current_velocity[0]"}},
    {"NotFiniteInf", R"({"current_position":["inf"],"target_position":[1],"max_velocity":[1],)"
                     R"("max_acceleration":[1]})",
     "not_finite", {"current_position[0]"}},
    {"NotFiniteMinusInf", kBase + R"(,"max_jerk":["-inf"]})", "not_finite", {"max_jerk[0]"}},
    {"NotFiniteInfLimit", R"({"current_position":[0],"target_position":[1],)"
                          R"("max_velocity":["inf"],"max_acceleration":[1]})",
     "not_finite", {"max_velocity[0]"}},
    {"NotFiniteOverflow", R"({"current_position":[0],"target_position":[1e400],)"
                          R"("max_velocity":[1],"max_acceleration":[1]})",
     "not_finite", {"1e400"}},
    {"NonPositiveLimit", R"({"current_position":[0,0],"target_position":[1,1],)"
                         R"("max_velocity":[1,-2],"max_acceleration":[1,1]})",
     "non_positive_limit", {"max_velocity[1] = -2 must be > 0"}},
    {"NonPositiveJerk", kBase + R"(,"max_jerk":[0]})", "non_positive_limit", {"max_jerk[0]"}},
    {"TargetVelocityExceedsLimit", kBase + R"(,"target_velocity":[-1.5]})",
     "target_velocity_exceeds_limit", {"target_velocity[0] = -1.5", "max_velocity[0] = 1"}},
    {"OutOfRangeValue", R"({"current_position":[0],"target_position":[2e8],)"
                        R"("max_velocity":[1],"max_acceleration":[1]})",
     "out_of_range", {"target_position[0]"}},
    {"OutOfRangeLimit", R"({"current_position":[0],"target_position":[1],)"
                        R"("max_velocity":[1],"max_acceleration":[1e-9]})",
     "out_of_range", {"max_acceleration[0]"}},
    {"OutOfRangeJerkLow", kBase + R"(,"max_jerk":[1e-9]})", "out_of_range",
     {"max_jerk[0] = 1e-09", "[1e-08, 1e+08]"}},
    {"OutOfRangeJerkHigh", kBase + R"(,"max_jerk":[2e8]})", "out_of_range",
     {"max_jerk[0] = 2e+08", "[1e-08, 1e+08]"}},
    // a synchronization time beyond 1e7 s: its figure and the DOF that sets it (Type II rest to
    // rest over 1e8 m at vmax = 1: 1e8 + 1 s)
    {"OutOfRangeDurationMinimumTime", R"({"current_position":[0,0],"target_position":[1,1e8],)"
                                      R"("max_velocity":[1,1],"max_acceleration":[1,1]})",
     "out_of_range", {"the synchronization time, 100000001 s (DOF 1's minimum time), exceeds the supported "
                      "maximum of 1e+07 s"}},
    // cruising at v = vt = -vmax = -8.6e6 on its target: its interval (0, 3.1e14 s) holds
    {"OutOfRangeDurationIntervalEnd", R"({"current_position":[0,0],"current_velocity":[-8.6e6,0],)"
                                      R"("target_position":[0,1],"target_velocity":[-8.6e6,0],)"
                                      R"("max_velocity":[8.6e6,1],"max_acceleration":[1.1e-7,1],)"
                                      R"("max_jerk":[6.8e4,1]})",
     "out_of_range", {"s (the end of DOF 0's inoperative interval, from 0 s), exceeds the supported maximum"}},
};

class CliSolveBadLine : public ::testing::TestWithParam<BadLine> {};

TEST_P(CliSolveBadLine, ReportsCodeAndMessage) {
  const BadLine& b = GetParam();
  const auto r = run_otg({"solve"}, b.line + "\n");
  EXPECT_EQ(r.status, 1);
  const auto lines = r.json_lines();
  ASSERT_EQ(lines.size(), 1u) << r.out;
  const json& o = lines[0];
  EXPECT_EQ(o.size(), 3u) << o;
  EXPECT_EQ(o.at("result"), "error");
  EXPECT_EQ(o.at("code"), b.code) << o;
  const std::string message = o.at("message");
  EXPECT_EQ(message.rfind("line 1: ", 0), 0u) << message;
  for (const auto& part : b.message_parts)
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

INSTANTIATE_TEST_SUITE_P(EveryCode, CliSolveBadLine, ::testing::ValuesIn(kBadLines),
                         [](const auto& info) { return info.param.name; });

// Every code a line can produce from its input is covered above (the internal ones below).
// unsupported_type is no longer produced: a finite max_jerk is planned (Type IV).
TEST(CliSolveErrors, TableCoversEveryInputCode) {
  for (LineErrorCode c : all_line_error_codes()) {
    const std::string name = line_error_code_name(c);
    if (name == "no_solution" || name == "action_failed" || name == "inconsistent" || name == "imprecise")
      continue;
    if (name == "unsupported_type") continue;
    bool found = false;
    for (const auto& b : kBadLines) found = found || b.code == name;
    EXPECT_TRUE(found) << name;
  }
}

// The internal failures cannot be provoked by a valid input (they are defects); check the mapping
// of the library's diagnostic in-process.
TEST(CliSolveErrors, InternalFailuresMapToTheirCodes) {
  otg::Input<0, double> in(2);
  const struct { otg::ErrorCode lib; const char* code; } cases[] = {
      {otg::ErrorCode::no_solution, "no_solution"},
      {otg::ErrorCode::action_failed, "action_failed"},
      {otg::ErrorCode::inconsistent, "inconsistent"},
      {otg::ErrorCode::imprecise, "imprecise"}};
  for (const auto& c : cases) {
    const LineError e = error_of_diagnostic(in, {c.lib, 1, "step2"});
    EXPECT_STREQ(line_error_code_name(e.code), c.code);
    EXPECT_NE(e.message.find("step2"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("DOF 1"), std::string::npos) << e.message;
    const json o = json::parse(format_error(e));
    EXPECT_EQ(o.at("result"), "error");
    EXPECT_EQ(o.at("code"), c.code);
  }
}

// Line 6 is jerk-limited (Type IV): rest to rest over 1 with vmax = amax = 1, jmax = 3 reaches
// amax (a / j = 1/3 s) but not vmax: two trapezoids of peak velocity vp, 1 = vp (vp + 1/3), and
// the duration 2 (vp + 1/3) = (1 + sqrt(37)) / 3.
TEST(CliSolveErrors, MixedFileKeepsOrderAndCount) {
  const std::string input = kGood + "\n" +                          // line 1
                            "{oops\n" +                              // line 2
                            "\n" +                                   // line 3 (blank)
                            kGood + "\n" +                           // line 4
                            kBase + R"(,"max_velocity_":[1]})" "\n" +  // line 5
                            kBase + R"(,"max_jerk":[3]})" "\n" +     // line 6
                            kBase + R"(,"max_jerk":[1e-9]})" "\n" +  // line 7
                            kGood + "\n";                            // line 8
  const auto file = write_temp_file("mixed.jsonl", input);
  const auto r = run_otg({"solve", "--input", file.string()});
  EXPECT_EQ(r.status, 1);
  const auto lines = r.json_lines();
  ASSERT_EQ(lines.size(), 7u) << r.out;
  const char* expected[] = {"ok", "malformed_json", "ok", "unknown_field", "ok", "out_of_range",
                            "ok"};
  const char* line_numbers[] = {"", "line 2: ", "", "line 5: ", "", "line 7: ", ""};
  const double durations[] = {2.0, 0, 2.0, 0, (1 + std::sqrt(37.0)) / 3, 0, 2.0};
  for (std::size_t i = 0; i < 7; ++i) {
    const json& o = lines[i];
    if (std::string(expected[i]) == "ok") {
      EXPECT_EQ(o.at("result"), "ok") << i;
      EXPECT_NEAR(o.at("duration").get<double>(), durations[i], 1e-12) << i;
    } else {
      EXPECT_EQ(o.at("result"), "error") << i;
      EXPECT_EQ(o.at("code"), expected[i]) << i;
      EXPECT_EQ(o.at("message").get<std::string>().rfind(line_numbers[i], 0), 0u) << o;
    }
  }
}

TEST(CliSolveErrors, BlankLinesCountForLineNumbers) {
  const auto r = run_otg({"solve"}, "\n\n" + kBase + R"(,"enabled":"yes"})" + "\n");
  EXPECT_EQ(r.status, 1);
  const auto lines = r.json_lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].at("message").get<std::string>().rfind("line 3: ", 0), 0u) << lines[0];
}

}  // namespace
}  // namespace otg::cli::test
