#include <charconv>
#include <fstream>
#include <iostream>

#include <run.hpp>

#include "option_parser.hpp"
#include "tool_commands.hpp"

namespace otg::cli {

namespace {

template <class N>
bool parse_number(std::string_view s, N& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

std::string_view verify_help() noexcept {
  return R"(Usage: otg verify [--family NAME] [--samples N | --time SECONDS] [--seed S]
                  [--shard I/N] [--output FILE] [--quiet]

Runs every check of a tree family on random inputs and writes the result document (JSON,
format otg-verify-result/1, documented in verify/RESULT_FORMAT.md):
  step1_oracle   completeness and optimality: trees 1A/1B/1C reach a leaf whose solver
                 succeeds; t_min and the inoperative interval equal the independent oracle's
  step2_outside  tree 2 reaches the target exactly, within the limits, at t_min, t_begin,
                 t_end and beyond, outside the inoperative interval
  step2_inside   strictly inside the interval tree 2 finds no profile (the holes, eq. 29)
  boundary       on every decision boundary of tree 2 (located by bisection on random
                 segments) both sides give the same trajectory (eq. 31)
  precision      the double path against the cpp_bin_float_50 path: decisions taken
                 differently (counted) and the largest difference of the results
and, on every case, the leaf-domain obligations (the path condition implies the leaf's declared
domain) and the hit count of every edge of every tree.

Options:
  --family NAME    tree family (default type2; known: type2)
  --samples N      cases per check over all shards (default 10000)
  --time SECONDS   stop each check after its share of SECONDS (the budget of the whole run)
  --seed S         seed of the random inputs (default 1); the same seed draws the same cases
  --shard I/N      run only the cases i with i % N == I (0 <= I < N); the N shards of a run
                   together draw exactly the cases of the unsharded run. Merge their results
                   with 'otg report merge' or pass them all to 'otg report html'.
  --output FILE    write the result to FILE (default: standard output)
  --quiet          no progress line on standard error
  -h, --help       print this help

Every failure in the result carries a replay command (the problem as an 'otg solve' line).

Exit status: 0 no failure (and, for an unsharded run, every edge hit); 1 failures or edges never
hit; 2 usage error.

Example:
  otg verify --samples 100000 --seed 7 --output nightly.json
)";
}

int run_verify(std::span<const std::string_view> args, Streams io) {
  verify::RunOptions o;
  std::string output;
  bool quiet = false;
  OptionParser p("verify", args, io.err);
  const std::string_view with_value[] = {"--family", "--samples", "--time", "--seed", "--shard",
                                         "--output"};
  const std::string_view flags[] = {"--quiet", "--help", "-h"};
  bool help = false;
  const bool ok = p.parse(with_value, flags, [&](std::string_view name, std::string_view value) {
    if (name == "--help" || name == "-h") help = true;
    else if (name == "--quiet") quiet = true;
    else if (name == "--family") o.family = value;
    else if (name == "--output") output = value;
    else if (name == "--samples") {
      if (!parse_number(value, o.samples) || o.samples == 0)
        return p.fail("--samples needs a positive integer, not '" + std::string(value) + "'");
    } else if (name == "--time") {
      if (!parse_number(value, o.seconds) || !(o.seconds > 0))
        return p.fail("--time needs a positive number of seconds, not '" + std::string(value) + "'");
      o.samples = ~std::uint64_t{0} >> 1;  // the time budget decides
    } else if (name == "--seed") {
      if (!parse_number(value, o.seed))
        return p.fail("--seed needs a non-negative integer, not '" + std::string(value) + "'");
    } else if (name == "--shard") {
      const auto slash = value.find('/');
      if (slash == std::string_view::npos || !parse_number(value.substr(0, slash), o.shard) ||
          !parse_number(value.substr(slash + 1), o.shards) || o.shards == 0 || o.shard >= o.shards)
        return p.fail("--shard needs I/N with 0 <= I < N, not '" + std::string(value) + "'");
    }
    return true;
  });
  if (!ok) return kExitUsage;
  if (help) {
    io.out << verify_help();
    return kExitOk;
  }
  if (!p.positional().empty()) {
    p.fail("unexpected argument '" + p.positional().front() + "'");
    return kExitUsage;
  }
  if (!verify::known_family(o.family)) {
    p.fail("unknown family '" + o.family + "' (known: type2)");
    return kExitUsage;
  }
  std::ofstream file;
  if (!output.empty()) {
    file.open(output);
    if (!file) {
      p.fail("cannot write '" + output + "'");
      return kExitUsage;
    }
  }
  if (!quiet) o.progress = [&](const std::string& line) { io.err << "\r" << line << "   " << std::flush; };
  const nlohmann::json result = verify::run_checks(o);
  if (!quiet) io.err << "\n";
  (output.empty() ? io.out : file) << result.dump(2) << "\n";

  std::uint64_t failed = 0, unhit = 0;
  for (const auto& c : result.at("checks")) {
    failed += c.at("failed").get<std::uint64_t>();
    io.err << c.at("name").get<std::string>() << ": " << c.at("cases") << " cases, "
           << c.at("failed") << " failed, " << c.at("discarded") << " discarded\n";
  }
  for (const auto& t : result.at("trees")) {
    std::uint64_t u = 0;
    for (const auto& e : t.at("edges")) u += e.at("hits").get<std::uint64_t>() == 0;
    unhit += u;
    failed += t.at("domain_violations").get<std::uint64_t>();
    io.err << "tree " << t.at("tree").get<std::string>() << ": " << t.at("edges").size()
           << " edges, " << u << " never hit, " << t.at("domain_violations")
           << " leaf-domain violations\n";
  }
  return failed > 0 || (o.shards == 1 && unhit > 0) ? kExitLineErrors : kExitOk;
}

}  // namespace otg::cli
