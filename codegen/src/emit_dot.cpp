#include "otg/codegen/emit_dot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace otg::codegen {
namespace {

std::string dot_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') out += "\\n";
    else out += ch;
  }
  return out + "\"";
}

// Blue from light (#b0c8f0, few hits) to dark (#08306b, most hits) by log(1 + count).
std::string hit_colour(std::uint64_t count, std::uint64_t max_count) {
  double f = max_count <= 1 ? 1.0 : std::log1p(static_cast<double>(count)) / std::log1p(static_cast<double>(max_count));
  auto mix = [f](int lo, int hi) { return static_cast<int>(std::lround(lo + (hi - lo) * f)); };
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", mix(0xb0, 0x08), mix(0xc8, 0x30), mix(0xf0, 0x6b));
  return buf;
}

}  // namespace

std::string to_dot(const Tree& tree, const Family& family, const std::vector<std::uint64_t>* edge_hits) {
  std::vector<EdgeRef> edges = edge_list(tree);
  std::uint64_t max_count = 0;
  if (edge_hits)
    for (std::size_t k = 0; k < edges.size() && k < edge_hits->size(); ++k) max_count = std::max(max_count, (*edge_hits)[k]);

  std::ostringstream out;
  out << "// Tree " << tree.name << " of family " << family.name << ", drawn by otg-codegen from " << tree.file
      << " (sha256 " << tree.sha256 << ").\n"
      << "digraph " << dot_string("tree_" + tree.name) << " {\n"
      << "  label=" << dot_string(family.name + " / " + tree.name + " (computes " + tree.computes_text + ")") << ";\n"
      << "  labelloc=t;\n  fontname=\"Helvetica\";\n"
      << "  node [fontname=\"Helvetica\", fontsize=11];\n  edge [fontname=\"Helvetica\", fontsize=10];\n";
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Node& n = tree.nodes[i];
    out << "  n" << i << " [label=" << dot_string(n.id + "\n" + node_text(n)) << ", tooltip=" << dot_string(n.doc);
    if (n.is_leaf()) out << ", shape=box, style=\"rounded,filled\", fillcolor=\"#e8f4e0\"";
    else out << ", shape=box";
    if (static_cast<int>(i) == tree.root_index) out << ", penwidth=2";
    out << "];\n";
  }
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const EdgeRef& e = edges[k];
    std::string label = e.branch ? "then" : "else";
    std::string actions = actions_text(*e.spec);
    if (!actions.empty()) label += "\n" + actions;
    out << "  n" << e.from << " -> n" << e.to << " [";
    if (edge_hits && k < edge_hits->size()) {
      std::uint64_t count = (*edge_hits)[k];
      label += "\n" + std::to_string(count) + (count == 1 ? " hit" : " hits");
      if (count == 0) out << "color=red, fontcolor=red, style=bold, penwidth=3, ";
      else out << "color=" << dot_string(hit_colour(count, max_count)) << ", penwidth=1.5, ";
    } else if (!e.branch) {
      out << "style=dashed, ";
    }
    out << "label=" << dot_string(label) << "];\n";
  }
  out << "}\n";
  return out.str();
}

std::vector<GeneratedFile> generate_dot_files(const Family& family) {
  std::vector<GeneratedFile> files;
  for (const Tree& t : family.trees) files.push_back({family.name + "/" + t.name + ".dot", to_dot(t, family)});
  return files;
}

}  // namespace otg::codegen
