#include "otg/codegen/model.hpp"

#include <algorithm>
#include <system_error>

namespace otg::codegen {

int Tree::find_node(const std::string& id) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id == id) return static_cast<int>(i);
  return -1;
}

int Tree::find_derived(const std::string& derived_name) const {
  for (std::size_t i = 0; i < derived.size(); ++i)
    if (derived[i].name == derived_name) return static_cast<int>(i);
  return -1;
}

bool Family::has_variable(const std::string& v) const {
  return std::any_of(variables.begin(), variables.end(), [&](const NamedText& n) { return n.name == v; });
}

bool Family::is_step2_variable(const std::string& v) const {
  return std::find(step2_variables.begin(), step2_variables.end(), v) != step2_variables.end();
}

bool Family::has_profile(const std::string& p) const {
  return p == "None" ||
         std::any_of(profiles.begin(), profiles.end(), [&](const NamedText& n) { return n.name == p; });
}

bool Family::profile_applies(const std::string& p, otg::TreeKind kind) const {
  if (p == "None") return true;
  for (std::size_t k = 0; k < profiles.size(); ++k)
    if (profiles[k].name == p) return k >= profile_kinds.size() || (profile_kinds[k] & kind_bit(kind)) != 0;
  return false;
}

std::string tree_kinds_text(unsigned kinds) {
  std::string out;
  for (otg::TreeKind k : {otg::TreeKind::t_min, otg::TreeKind::t_begin, otg::TreeKind::t_end, otg::TreeKind::profile})
    if (kinds & kind_bit(k)) out += (out.empty() ? "" : ", ") + std::string(tree_kind_name(k));
  return out;
}

const FamilyFunction* Family::find_function(const std::string& name) const {
  for (const FamilyFunction& f : functions)
    if (f.name == name) return &f;
  return nullptr;
}

std::vector<EdgeRef> edge_list(const Tree& tree) {
  std::vector<EdgeRef> edges;
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Node& n = tree.nodes[i];
    if (n.is_leaf()) continue;
    int from = static_cast<int>(i);
    edges.push_back({from, n.then_edge.target, true, &n.then_edge});
    edges.push_back({from, n.else_edge.target, false, &n.else_edge});
  }
  return edges;
}

std::string node_text(const Node& node) {
  if (!node.is_leaf()) return node.if_text;
  std::string s;
  for (std::size_t i = 0; i < node.leaf.size(); ++i) s += (i ? ", " : "") + node.leaf[i];
  return s;
}

std::string actions_text(const EdgeSpec& edge) {
  std::string s;
  for (std::size_t i = 0; i < edge.actions.size(); ++i) {
    const Action& a = edge.actions[i];
    if (i) s += "; ";
    if (a.kind == Action::Kind::negate) s += "negate";
    else s += "phase(u: " + a.u_text + ", duration: " + a.duration_text + ")";
  }
  return s;
}

const char* tree_kind_name(otg::TreeKind kind) noexcept {
  switch (kind) {
    case otg::TreeKind::t_min: return "t_min";
    case otg::TreeKind::t_begin: return "t_begin";
    case otg::TreeKind::t_end: return "t_end";
    case otg::TreeKind::profile: return "profile";
  }
  return "?";
}

std::string display_path(const std::filesystem::path& path, const std::filesystem::path& source_root) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(fs::absolute(path, ec), ec);
  fs::path root = fs::weakly_canonical(fs::absolute(source_root, ec), ec);
  fs::path rel = abs.lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..") return abs.generic_string();
  return rel.generic_string();
}

}  // namespace otg::codegen
