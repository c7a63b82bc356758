// Reports of verification runs (format of the inputs: verify/RESULT_FORMAT.md): merging the
// results of shards, drawing trees with their edge coverage, and the HTML page.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace otg::reports {

// Merge result documents of one family (e.g. the shards of a nightly run): counts are added,
// failures concatenated. Returns false and sets `error` when they do not fit together.
bool merge_results(const std::vector<nlohmann::json>& results, nlohmann::json& merged,
                   std::string& error);

// Draw one tree file as SVG with Graphviz `dot`; with `coverage` (a result document), edges are
// coloured by hit count and never-hit edges drawn red. `source_root` is the folder the tree's
// source paths are relative to (the repository).
bool plot_tree(const std::filesystem::path& tree_file, const nlohmann::json* coverage,
               const std::filesystem::path& source_root, const std::filesystem::path& svg_out,
               std::string& error);

// Write `out_dir/index.html`, `out_dir/result.json` and one SVG per tree under
// `out_dir/trees/<family>/`.
bool write_report(const nlohmann::json& merged, const std::filesystem::path& source_root,
                  const std::filesystem::path& out_dir, std::string& error);

}  // namespace otg::reports
