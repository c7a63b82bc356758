// Run the built `otg` binary in a child process and collect its output and exit status.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace otg::cli::test {

struct RunResult {
  int status = -1;  // exit status; -1 if the process did not exit normally
  std::string out;  // stdout
  std::string err;  // stderr

  // stdout split into lines, each parsed as JSON (a line that is not JSON fails the test).
  std::vector<nlohmann::json> json_lines() const;
};

// Run `otg args...` with `stdin_text` as standard input (nothing when absent).
RunResult run_otg(const std::vector<std::string>& args,
                  const std::optional<std::string>& stdin_text = std::nullopt);

// A fresh file with `content`, in a directory private to this test process.
std::filesystem::path write_temp_file(std::string_view name, std::string_view content);

// A path in that directory that does not exist yet.
std::filesystem::path temp_path(std::string_view name);

}  // namespace otg::cli::test
