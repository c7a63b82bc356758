#include <filesystem>
#include <fstream>

#include <report.hpp>

#include "option_parser.hpp"
#include "tool_commands.hpp"

namespace otg::cli {

namespace {

bool read_results(const std::vector<std::string>& files, std::vector<nlohmann::json>& out,
                  OptionParser& p) {
  for (const auto& f : files) {
    std::error_code ec;
    if (std::filesystem::is_directory(f, ec)) return p.fail("cannot read '" + f + "': it is a folder");
    std::ifstream in(f);
    if (!in) return p.fail("cannot read '" + f + "'");
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) return p.fail("'" + f + "' is not valid JSON");
    if (!j.is_object() || !j.contains("format") || j.at("format") != "otg-verify-result/1")
      return p.fail("'" + f + "' is not a result document of otg verify (\"format\": \"otg-verify-result/1\")");
    out.push_back(std::move(j));
  }
  return true;
}

}  // namespace

std::string_view report_help() noexcept {
  return R"(Usage: otg report merge RESULT.json... --output MERGED.json
       otg report html RESULT.json... --output DIR [--source-root DIR]

Turns the result documents of 'otg verify' into one report.
  merge   adds the counts of several results of one family (e.g. the shards of a nightly run,
          'otg verify --shard I/N') into one result document.
  html    merges the results and writes DIR/index.html (summary per check and per tree,
          per-edge coverage, failures with their replay commands), DIR/result.json and every
          tree drawn with Graphviz as DIR/trees/<family>/<tree>.svg, edges coloured by hit
          count and never-hit edges in red.

Options:
  --output PATH       the merged document (merge) or the report folder (html); required
  --source-root DIR   the folder the trees' source paths are relative to (default: .)
  -h, --help          print this help

Exit status: 0 written; 1 the inputs do not fit together, a result document is malformed, a
tree cannot be drawn or the output cannot be written; 2 usage error (an input that cannot be
read, is a folder, is not JSON or is no result document of otg verify; missing --output).
)";
}

int run_report(std::span<const std::string_view> args, Streams io) {
  OptionParser p("report", args, io.err);
  std::string output, source_root = ".";
  bool help = false;
  const std::string_view with_value[] = {"--output", "-o", "--source-root"};
  const std::string_view flags[] = {"--help", "-h"};
  if (!p.parse(with_value, flags, [&](std::string_view n, std::string_view v) {
        if (n == "--help" || n == "-h") help = true;
        else if (n == "--output" || n == "-o") output = v;
        else source_root = v;
        return true;
      }))
    return kExitUsage;
  if (help) {
    io.out << report_help();
    return kExitOk;
  }
  const auto& pos = p.positional();
  if (pos.empty() || (pos[0] != "merge" && pos[0] != "html")) {
    p.fail("expected 'merge' or 'html' and result files");
    return kExitUsage;
  }
  if (pos.size() < 2) {
    p.fail("no result files given");
    return kExitUsage;
  }
  if (output.empty()) {
    p.fail("--output is required");
    return kExitUsage;
  }
  std::vector<nlohmann::json> results;
  if (!read_results({pos.begin() + 1, pos.end()}, results, p)) return kExitUsage;
  nlohmann::json merged;
  std::string error;
  if (!reports::merge_results(results, merged, error)) {
    // results that do not fit together (families, trees), or a malformed result document
    io.err << "otg report: " << error << "\n";
    return kExitLineErrors;
  }
  if (pos[0] == "merge") {
    std::ofstream f(output, std::ios::binary | std::ios::trunc);
    f << merged.dump(2) << "\n";
    f.close();
    if (!f) {
      io.err << "otg report: cannot write '" << output << "'\n";
      return kExitLineErrors;
    }
    return kExitOk;
  }
  if (!reports::write_report(merged, source_root, output, error)) {
    io.err << "otg report: " << error << "\n";
    return kExitLineErrors;
  }
  io.err << "otg report: wrote " << output << "/index.html\n";
  return kExitOk;
}

std::string_view plot_tree_help() noexcept {
  return R"(Usage: otg plot-tree TREE.json [--coverage RESULT.json] --output FILE.svg
                     [--source-root DIR]

Draws one decision tree with Graphviz. Decision nodes show their predicate, leaves their
profiles and edges their actions. With --coverage (a result of 'otg verify' or of
'otg report merge') every edge is labelled with its hit count and coloured by it; edges never
hit are red and bold. The coverage must have been made from this version of the tree (its
SHA-256 is compared).

Options:
  --coverage FILE     result document with the edge hit counts
  --output FILE       the SVG to write; required
  --source-root DIR   the folder tree paths are relative to in messages (default: .)
  -h, --help          print this help

Exit status: 0 written; 1 the tree is invalid, the coverage does not match or Graphviz failed;
2 usage error.
)";
}

int run_plot_tree(std::span<const std::string_view> args, Streams io) {
  OptionParser p("plot-tree", args, io.err);
  std::string output, coverage_file, source_root = ".";
  bool help = false;
  const std::string_view with_value[] = {"--output", "-o", "--coverage", "--source-root"};
  const std::string_view flags[] = {"--help", "-h"};
  if (!p.parse(with_value, flags, [&](std::string_view n, std::string_view v) {
        if (n == "--help" || n == "-h") help = true;
        else if (n == "--output" || n == "-o") output = v;
        else if (n == "--coverage") coverage_file = v;
        else source_root = v;
        return true;
      }))
    return kExitUsage;
  if (help) {
    io.out << plot_tree_help();
    return kExitOk;
  }
  if (p.positional().size() != 1) {
    p.fail("expected exactly one tree file");
    return kExitUsage;
  }
  if (output.empty()) {
    p.fail("--output is required");
    return kExitUsage;
  }
  const std::filesystem::path tree = p.positional()[0];
  if (!std::filesystem::is_regular_file(tree)) {
    p.fail("cannot read '" + tree.string() + "'");
    return kExitUsage;
  }
  nlohmann::json coverage;
  if (!coverage_file.empty()) {
    std::vector<nlohmann::json> r;
    if (!read_results({coverage_file}, r, p)) return kExitUsage;
    coverage = r[0];
  }
  std::string error;
  if (!reports::plot_tree(tree, coverage_file.empty() ? nullptr : &coverage, source_root, output,
                          error)) {
    io.err << "otg plot-tree: " << error << "\n";
    return kExitLineErrors;
  }
  return kExitOk;
}

}  // namespace otg::cli
