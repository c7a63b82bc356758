// Graphviz drawing of a validated tree.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "otg/codegen/generated_file.hpp"
#include "otg/codegen/model.hpp"

namespace otg::codegen {

// The tree as a dot digraph. With edge_hits (indexed like edge_list(), one count per edge) every
// edge is labelled with its hit count and coloured: never hit = red and bold, otherwise a shade
// of blue that darkens with log(count).
std::string to_dot(const Tree& tree, const Family& family, const std::vector<std::uint64_t>* edge_hits = nullptr);

// One "<family>/<tree>.dot" file per tree, without hit counts.
std::vector<GeneratedFile> generate_dot_files(const Family& family);

}  // namespace otg::codegen
