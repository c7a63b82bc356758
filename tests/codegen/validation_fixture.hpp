// The tiny family of the validation tests (test_validate.cpp, test_functions.cpp): written to a
// temporary directory per test, loaded and validated; messages are matched by file and subject.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "otg/codegen/model.hpp"

namespace otg_codegen_test {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using otg::codegen::Diagnostic;
using otg::codegen::Diagnostics;
using otg::codegen::Family;

inline Json tiny_family() {
  return Json::parse(R"json({
    "format": "otg-family/1", "family": "tiny", "doc": "test family", "control": "a",
    "variables": { "p": "", "v": "", "pt": "", "vt": "", "vmax": "", "amax": "", "t": "" },
    "step2_variables": ["t"],
    "profiles": { "PosNeg": "up, down", "NegPos": "down, up", "PosZeroNeg": "", "NegZeroPos": "" },
    "trees": ["X.json"]
  })json");
}

// X.001 decides, X.002 and X.003 are leaves.
inline Json tiny_tree(const std::string& computes = "t_min") {
  Json t = Json::parse(R"json({
    "format": "otg-tree/1", "tree": "X", "family": "tiny", "computes": "t_min", "doc": "test tree",
    "derived": [ { "name": "d", "expr": "v^2 / (2 * amax)", "doc": "stopping distance" } ],
    "root": "X.001",
    "nodes": [
      { "id": "X.001", "doc": "above the limit?", "if": "v > vmax",
        "then": { "actions": [ { "phase": { "u": "-amax", "duration": "(v - vmax) / amax" } } ], "to": "X.002" },
        "else": { "actions": ["negate"], "to": "X.003" } },
      { "id": "X.002", "doc": "leaf", "leaf": ["PosNeg"], "domain": ["v <= vmax", "pt - p >= d"] },
      { "id": "X.003", "doc": "leaf", "leaf": ["NegPos"], "domain": [] }
    ]
  })json");
  t["computes"] = computes;
  return t;
}

class Validation : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("otg_codegen_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write(const fs::path& p, const Json& j) { std::ofstream(p, std::ios::binary) << j.dump(2) << "\n"; }

  // Writes the family and its tree(s), loads and validates; paths are relative to the temp dir.
  Family load(const Json& tree, const Json& family, Diagnostics& diags) {
    write(dir_ / "family.json", family);
    write(dir_ / "X.json", tree);
    return otg::codegen::load_checked_family(dir_, dir_, diags);
  }

  Diagnostics check(const Json& tree, const Json& family = tiny_family()) {
    Diagnostics diags;
    load(tree, family, diags);
    return diags;
  }

  // As check(), with family.json given as text (for what a Json value cannot hold: repeated keys).
  Diagnostics check_family_text(const Json& tree, const std::string& family_text) {
    std::ofstream(dir_ / "family.json", std::ios::binary) << family_text;
    write(dir_ / "X.json", tree);
    Diagnostics diags;
    otg::codegen::load_checked_family(dir_, dir_, diags);
    return diags;
  }

  fs::path dir_;
};

inline std::string all(const Diagnostics& diags) {
  std::string s;
  for (const Diagnostic& d : diags) s += "  " + d.to_string() + "\n";
  return s.empty() ? "  (no messages)\n" : s;
}

// Asserts that some message is "FILE: SUBJECT: ...FRAGMENT...".
inline void expect_message(const Diagnostics& diags, const std::string& file, const std::string& subject,
                           const std::string& fragment) {
  for (const Diagnostic& d : diags) {
    std::string line = d.to_string();
    if (d.file == file && d.subject == subject && line.find(fragment) != std::string::npos &&
        line.rfind(file + ": " + subject + ": ", 0) == 0)
      return;
  }
  ADD_FAILURE() << "expected a message '" << file << ": " << subject << ": ..." << fragment << "...', got:\n" << all(diags);
}

}  // namespace otg_codegen_test
