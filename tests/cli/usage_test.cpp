// otg's command line: help, version, dispatch, usage errors (exit status 2).
#include <string>
#include <string_view>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "line_error.hpp"
#include "otg_process.hpp"
#include "problem_json.hpp"

namespace otg::cli::test {
namespace {

bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

void expect_documents_everything(const std::string& help) {
  for (std::string_view key : kProblemKeys) EXPECT_TRUE(contains(help, key)) << key;
  for (LineErrorCode c : all_line_error_codes())
    EXPECT_TRUE(contains(help, line_error_code_name(c))) << line_error_code_name(c);
  for (std::string_view word : {"--input", "--output", "Exit status", "min_durations",
                                "inoperative", "profiles", "duration", "\"inf\""})
    EXPECT_TRUE(contains(help, word)) << word;
}

TEST(CliUsage, HelpDocumentsEverything) {
  for (const char* flag : {"--help", "-h"}) {
    const auto r = run_otg({flag});
    EXPECT_EQ(r.status, 0) << flag;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(contains(r.out, "solve"));
    expect_documents_everything(r.out);
  }
}

TEST(CliUsage, SolveHelpDocumentsEverything) {
  const auto r = run_otg({"solve", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  expect_documents_everything(r.out);
  EXPECT_EQ(run_otg({"help", "solve"}).out, r.out);
  EXPECT_EQ(run_otg({"solve", "-h"}).out, r.out);
}

// The example in `otg solve --help` is what otg solve really prints.
TEST(CliUsage, SolveHelpExampleIsTrue) {
  const std::string help = run_otg({"solve", "--help"}).out;
  const std::string marker = "$ echo '";
  const auto begin = help.find(marker);
  ASSERT_NE(begin, std::string::npos);
  const auto end = help.find("' | otg solve\n", begin);
  ASSERT_NE(end, std::string::npos);
  const std::string input = help.substr(begin + marker.size(), end - begin - marker.size());
  const auto out_begin = help.find_first_not_of(' ', help.find('\n', end) + 1);
  const std::string shown = help.substr(out_begin, help.find('\n', out_begin) - out_begin);
  const auto r = run_otg({"solve"}, input + "\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, shown + "\n");
}

TEST(CliUsage, Version) {
  const auto r = run_otg({"--version"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind(std::string("otg ") + OTG_EXPECTED_VERSION, 0), 0u) << r.out;
}

TEST(CliUsage, NoArgumentsIsAUsageError) {
  const auto r = run_otg({});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "Usage"));
  EXPECT_EQ(r.out, "");
}

TEST(CliUsage, UnknownSubcommand) {
  const auto r = run_otg({"frobnicate"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "frobnicate"));
  EXPECT_EQ(run_otg({"--frobnicate"}).status, 2);
  EXPECT_EQ(run_otg({"help", "frobnicate"}).status, 2);
}

TEST(CliUsage, SolveUnknownOptionOrArgument) {
  const auto r = run_otg({"solve", "--verbose"}, "");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "--verbose"));
  EXPECT_EQ(run_otg({"solve", "problems.jsonl"}, "").status, 2);
  EXPECT_EQ(run_otg({"solve", "--input"}, "").status, 2);
  EXPECT_EQ(run_otg({"solve", "--input="}, "").status, 2);
  const auto twice = write_temp_file("x.jsonl", "");
  EXPECT_EQ(run_otg({"solve", "--input", twice.string(), "--input", twice.string()}).status, 2);
}

TEST(CliUsage, SolveUnreadableInputNamesTheFile) {
  const std::string missing = temp_path("missing.jsonl").string();
  const auto r = run_otg({"solve", "--input", missing});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, missing)) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string dir = temp_path("a-directory").string();
  std::filesystem::create_directories(dir);
  const auto d = run_otg({"solve", "--input", dir});
  EXPECT_EQ(d.status, 2);
  EXPECT_TRUE(contains(d.err, dir)) << d.err;
}

TEST(CliUsage, SolveUnwritableOutputNamesTheFile) {
  const std::string bad = (temp_path("no-such-dir") / "out.jsonl").string();
  const auto r = run_otg({"solve", "--output", bad}, "");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, bad)) << r.err;
}

TEST(CliUsage, DashMeansStandardStreams) {
  const std::string line =
      R"({"current_position":[0],"target_position":[1],"max_velocity":[1],"max_acceleration":[1]})";
  const auto r = run_otg({"solve", "--input", "-", "--output", "-"}, line + "\n");
  EXPECT_EQ(r.status, 0);
  ASSERT_EQ(r.json_lines().size(), 1u);
  EXPECT_EQ(r.json_lines()[0].at("result"), "ok");
}

}  // namespace
}  // namespace otg::cli::test
