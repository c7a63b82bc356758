#include "solve.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include <otg/otg.hpp>

#include "problem_json.hpp"
#include "result_json.hpp"

namespace otg::cli {

namespace {

struct SolveOptions {
  std::string input = "-";   // "-" = stdin
  std::string output = "-";  // "-" = stdout
  bool help = false;
};

// Parse the arguments; on a usage error print it and return nullopt.
std::optional<SolveOptions> parse_options(std::span<const std::string_view> args,
                                          std::ostream& err) {
  SolveOptions o;
  bool have_input = false, have_output = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "-h" || a == "--help") { o.help = true; continue; }
    std::string* target = nullptr;
    bool* seen = nullptr;
    std::string_view name = a.substr(0, a.find('='));
    if (name == "--input") { target = &o.input; seen = &have_input; }
    else if (name == "--output") { target = &o.output; seen = &have_output; }
    if (target == nullptr) {
      err << "otg solve: " << (a.starts_with("-") && a != "-" ? "unknown option '"
                                                               : "unexpected argument '")
          << a << "'\nRun 'otg solve --help' for usage.\n";
      return std::nullopt;
    }
    if (*seen) {
      err << "otg solve: " << name << " given twice\n";
      return std::nullopt;
    }
    *seen = true;
    if (name.size() < a.size()) {
      *target = std::string(a.substr(name.size() + 1));
    } else if (i + 1 < args.size()) {
      *target = std::string(args[++i]);
    } else {
      err << "otg solve: " << name << " needs a file name ('-' for standard "
          << (target == &o.input ? "input" : "output") << ")\n";
      return std::nullopt;
    }
    if (target->empty()) {
      err << "otg solve: " << name << " needs a non-empty file name\n";
      return std::nullopt;
    }
  }
  return o;
}

bool is_blank(std::string_view s) {
  return s.find_first_not_of(" \t\r\f\v") == std::string_view::npos;
}

std::string system_reason() { return std::strerror(errno); }

// Read problems from `in`, write one result line each to `out`.
int solve_stream(std::istream& in, std::ostream& out, const std::string& input_name,
                 std::ostream& err) {
  bool all_ok = true;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (is_blank(line)) continue;
    bool ok = false;
    out << solve_line(line, number, ok) << '\n' << std::flush;  // results appear as they come
    all_ok = all_ok && ok;
  }
  if (in.bad()) {
    err << "otg solve: cannot read " << input_name << "\n";
    return kExitUsage;
  }
  if (!out.flush()) {
    err << "otg solve: cannot write the output\n";
    return kExitUsage;
  }
  return all_ok ? kExitOk : kExitLineErrors;
}

}  // namespace

std::string solve_line(std::string_view text, std::size_t line_number, bool& ok) {
  ok = false;
  const std::string where = "line " + std::to_string(line_number) + ": ";
  ParsedProblem parsed = parse_problem(text);
  if (!parsed.input) {
    parsed.error.message = where + parsed.error.message;
    return format_error(parsed.error);
  }
  const DynInput& in = *parsed.input;
  DynTrajectory traj(in.dofs());
  otg::Diagnostic diag;
  if (otg::calculate(in, traj, diag) != otg::Result::finished) {
    LineError e = error_of_diagnostic(in, diag, &traj);
    e.message = where + e.message;
    return format_error(e);
  }
  ok = true;
  return format_solution(in, traj);
}

int run_solve(std::span<const std::string_view> args, Streams io) {
  const auto options = parse_options(args, io.err);
  if (!options) return kExitUsage;
  if (options->help) {
    io.out << solve_help();
    return kExitOk;
  }

  std::ifstream file_in;
  std::istream* in = &io.in;
  std::string input_name = "standard input";
  if (options->input != "-") {
    input_name = "input file '" + options->input + "'";
    std::error_code ec;
    if (std::filesystem::is_directory(options->input, ec)) {
      io.err << "otg solve: cannot read " << input_name << ": it is a directory\n";
      return kExitUsage;
    }
    file_in.open(options->input, std::ios::binary);
    if (!file_in) {
      io.err << "otg solve: cannot open " << input_name << ": " << system_reason() << "\n";
      return kExitUsage;
    }
    in = &file_in;
  }

  std::ofstream file_out;
  std::ostream* out = &io.out;
  if (options->output != "-") {
    file_out.open(options->output, std::ios::binary | std::ios::trunc);
    if (!file_out) {
      io.err << "otg solve: cannot open output file '" << options->output
             << "' for writing: " << system_reason() << "\n";
      return kExitUsage;
    }
    out = &file_out;
  }
  return solve_stream(*in, *out, input_name, io.err);
}

}  // namespace otg::cli
