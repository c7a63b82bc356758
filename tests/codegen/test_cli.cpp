// The otg-codegen command line: exit codes, messages, output layout.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
const fs::path kSource = OTG_SOURCE_DIR;

struct RunResult {
  int status;
  std::string output;  // stdout and stderr
};

RunResult run(const std::string& args) {
  fs::path log = fs::temp_directory_path() / ("otg_codegen_cli_" + std::to_string(::getpid()) + ".log");
  std::string cmd = std::string("'") + OTG_CODEGEN_EXE + "' " + args + " > '" + log.string() + "' 2>&1";
  int raw = std::system(cmd.c_str());
  std::ifstream in(log);
  std::ostringstream s;
  s << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, s.str()};
}

TEST(Cli, HelpPrintsUsage) {
  RunResult r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("usage: otg-codegen [--check] [--out DIR] [--dot DIR] [--source-root DIR] FAMILY_DIR..."),
            std::string::npos);
  EXPECT_NE(r.output.find("--source-root"), std::string::npos);
}

TEST(Cli, UsageErrorsExitWith2) {
  RunResult unknown = run("--frobnicate trees/type2");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.output.find("unknown option '--frobnicate'"), std::string::npos) << unknown.output;
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("--out").status, 2);
  EXPECT_EQ(run("--check --out /tmp/x '" + (kSource / "trees/type2").string() + "'").status, 2);
}

TEST(Cli, CheckRealFamily) {
  RunResult r = run("--check --source-root '" + kSource.string() + "' '" + (kSource / "trees/type2").string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
}

TEST(Cli, ValidationErrorsExitWith1AndNameTheFile) {
  fs::path dir = fs::temp_directory_path() / ("otg_codegen_cli_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir / "fam");
  std::ofstream(dir / "fam" / "family.json")
      << R"json({"format": "otg-family/1", "family": "fam", "doc": "", "control": "a", "variables": {"v": ""},
             "profiles": {"PosNeg": "", "NegPos": ""}, "trees": ["Q.json"]})json";
  std::ofstream(dir / "fam" / "Q.json")
      << R"json({"format": "otg-tree/1", "tree": "Q", "family": "fam", "computes": "t_min", "doc": "", "root": "Q.001",
             "nodes": [ {"id": "Q.001", "doc": "", "if": "v > w", "then": {"to": "Q.002"}, "else": {"to": "Q.009"}},
                        {"id": "Q.002", "doc": "", "leaf": ["PosNeg"], "domain": []} ]})json";
  RunResult r = run("--out '" + (dir / "out").string() + "' --source-root '" + dir.string() + "' '" + (dir / "fam").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("fam/Q.json: node Q.001: if 'v > w': unknown variable or derived quantity 'w' (column 5)\n"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fam/Q.json: node Q.001: edge 'else' goes to unknown node 'Q.009'; did you mean 'Q.001'?\n"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing may be written when validation fails";
  fs::remove_all(dir);
}

TEST(Cli, WritesHeadersAndDotFiles) {
  fs::path dir = fs::temp_directory_path() / ("otg_codegen_cli_out_" + std::to_string(::getpid()));
  RunResult r = run("--out '" + (dir / "inc").string() + "' --dot '" + (dir / "dot").string() + "' --source-root '" +
              kSource.string() + "' '" + (kSource / "trees/type2").string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* f : {"profiles.hpp", "tree_1a.hpp", "tree_1b.hpp", "tree_1c.hpp", "tree_2.hpp", "trees.hpp"})
    EXPECT_TRUE(fs::exists(dir / "inc" / "type2" / f)) << f;
  for (const char* f : {"1A.dot", "1B.dot", "1C.dot", "2.dot"}) EXPECT_TRUE(fs::exists(dir / "dot" / "type2" / f)) << f;
  fs::remove_all(dir);
}

}  // namespace
