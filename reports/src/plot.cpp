#include <cstdlib>
#include <fstream>
#include <system_error>
#include <map>

#include <otg/codegen/emit_dot.hpp>
#include <otg/codegen/model.hpp>

#include "report.hpp"

namespace otg::reports {

namespace {

std::string shell_quote(const std::string& s) {
  std::string r = "'";
  for (char ch : s) r += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return r + "'";
}

// Hit counts in the order of codegen::edge_list(tree), from a result document's tree entry.
bool hits_for(const codegen::Tree& tree, const nlohmann::json& entry, std::vector<std::uint64_t>& hits,
              std::string& error) {
  std::map<std::string, std::uint64_t> by_key;
  for (const auto& e : entry.at("edges"))
    by_key[e.at("from").get<std::string>() + ">" + e.at("to").get<std::string>() + ":" +
           e.at("branch").get<std::string>()] = e.at("hits").get<std::uint64_t>();
  hits.clear();
  for (const auto& e : codegen::edge_list(tree)) {
    const std::string key = tree.nodes[static_cast<std::size_t>(e.from)].id + ">" +
                            tree.nodes[static_cast<std::size_t>(e.to)].id + ":" +
                            (e.branch ? "then" : "else");
    const auto it = by_key.find(key);
    if (it == by_key.end()) {
      error = "coverage of tree " + tree.name + " has no edge " + key + " (made from another tree version?)";
      return false;
    }
    hits.push_back(it->second);
  }
  return true;
}

}  // namespace

bool plot_tree(const std::filesystem::path& tree_file, const nlohmann::json* coverage,
               const std::filesystem::path& source_root, const std::filesystem::path& svg_out,
               std::string& error) {
  codegen::Diagnostics diags;
  const codegen::Family family =
      codegen::load_checked_family(tree_file.parent_path(), source_root, diags);
  if (!diags.empty()) {
    error = diags.front().to_string();
    return false;
  }
  const codegen::Tree* tree = nullptr;
  for (const auto& t : family.trees)
    if (std::filesystem::equivalent(t.path, tree_file)) tree = &t;
  if (!tree) {
    error = tree_file.string() + ": not a tree listed in " + family.file;
    return false;
  }
  std::vector<std::uint64_t> hits;
  const std::vector<std::uint64_t>* hits_ptr = nullptr;
  if (coverage) {
    const nlohmann::json* entry = nullptr;
    for (const auto& t : coverage->at("trees"))
      if (t.at("tree") == tree->name) entry = &t;
    if (!entry) {
      error = "the coverage document has no tree " + tree->name;
      return false;
    }
    if (entry->at("sha256") != tree->sha256) {
      error = tree->file + ": the coverage was made from another version of the tree (sha256 differs)";
      return false;
    }
    if (!hits_for(*tree, *entry, hits, error)) return false;
    hits_ptr = &hits;
  }
  const std::string dot = codegen::to_dot(*tree, family, hits_ptr);
  const std::filesystem::path folder = svg_out.parent_path().empty() ? "." : svg_out.parent_path();
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder)) {
    error = "cannot write " + svg_out.string() + ": cannot create the folder " + folder.string() +
            (ec ? " (" + ec.message() + ")" : " (not a folder)");
    return false;
  }
  const std::filesystem::path dot_file = svg_out.string() + ".dot";
  {
    std::ofstream f(dot_file);
    f << dot;
    if (!f) { error = "cannot write " + dot_file.string(); return false; }
  }
  const std::string cmd = "dot -Tsvg " + shell_quote(dot_file.string()) + " -o " +
                          shell_quote(svg_out.string());
  const int rc = std::system(cmd.c_str());
  std::filesystem::remove(dot_file);
  if (rc != 0) {
    error = "Graphviz failed (" + cmd + "); is the graphviz package installed?";
    return false;
  }
  return true;
}

}  // namespace otg::reports
