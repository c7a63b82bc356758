#include "otg_process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace otg::cli::test {

namespace {

const std::filesystem::path& temp_dir_path() {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("otg-cli-test-" + std::to_string(::getpid()));
  return dir;
}

void remove_temp_dir() {
  std::error_code ec;
  std::filesystem::remove_all(temp_dir_path(), ec);
}

// Created on first use, removed when the test process exits.
const std::filesystem::path& temp_dir() {
  static const bool created = [] {
    std::filesystem::create_directories(temp_dir_path());
    std::atexit(remove_temp_dir);
    return true;
  }();
  (void)created;
  return temp_dir_path();
}

std::string shell_quote(std::string_view s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::filesystem::path temp_path(std::string_view name) {
  static int counter = 0;
  return temp_dir() / (std::to_string(++counter) + "-" + std::string(name));
}

std::filesystem::path write_temp_file(std::string_view name, std::string_view content) {
  const auto p = temp_path(name);
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

RunResult run_otg(const std::vector<std::string>& args,
                  const std::optional<std::string>& stdin_text) {
  const auto in = stdin_text ? write_temp_file("stdin", *stdin_text)
                             : std::filesystem::path("/dev/null");
  const auto out = temp_path("stdout");
  const auto err = temp_path("stderr");
  std::string cmd = shell_quote(OTG_BINARY);
  const auto append = [&cmd](std::string_view separator, std::string_view word) {
    cmd += separator;
    cmd += shell_quote(word);
  };
  for (const auto& a : args) append(" ", a);
  append(" <", in.string());
  append(" >", out.string());
  append(" 2>", err.string());
  const int w = std::system(cmd.c_str());
  RunResult r;
  r.status = (w != -1 && WIFEXITED(w)) ? WEXITSTATUS(w) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

std::vector<nlohmann::json> RunResult::json_lines() const {
  std::vector<nlohmann::json> lines;
  std::istringstream s(out);
  for (std::string line; std::getline(s, line);) {
    try {
      lines.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception& e) {
      ADD_FAILURE() << "output line is not JSON: " << line << " (" << e.what() << ")";
    }
  }
  return lines;
}

}  // namespace otg::cli::test
