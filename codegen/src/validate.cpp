#include "otg/codegen/validate.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "otg/codegen/functions.hpp"
#include "otg/codegen/suggest.hpp"

namespace otg::codegen {
namespace {

bool is_tree_name(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

std::string did_you_mean(const std::string& name, const std::vector<std::string>& known) {
  return did_you_mean_text(name, known);
}

void check_family_header(const Family& f, Diagnostics& diags) {
  auto error = [&](const std::string& subject, const std::string& problem) { diags.push_back({f.file, subject, problem}); };
  if (f.format != "otg-family/1") error("field format", "expected 'otg-family/1', got " + in_quotes(f.format));
  if (!is_identifier(f.name)) error("field family", "must be an identifier (it names a C++ namespace), got " + in_quotes(f.name));
  if (!is_identifier(f.control)) error("field control", "must name the control variable, e.g. 'a', got " + in_quotes(f.control));
  if (f.variables.empty()) error("field variables", "must declare at least one variable");
  for (const NamedText& v : f.variables) {
    if (!is_identifier(v.name)) error("field variables", "variable name " + in_quotes(v.name) + " is not an identifier");
    else if (function_arity(v.name)) error("field variables", "variable name " + in_quotes(v.name) + " is a function name");
  }
  for (const std::string& s : f.step2_variables)
    if (!f.has_variable(s)) error("field step2_variables", in_quotes(s) + " is not one of the family's variables");
  std::set<std::string> names;
  for (const NamedText& p : f.profiles) {
    if (p.name == "None") error("field profiles", "'None' is built in and must not be listed");
    else if (!is_identifier(p.name)) error("field profiles", "profile name " + in_quotes(p.name) + " is not an identifier");
    names.insert(p.name);
  }
  for (std::size_t k = 0; k < f.profiles.size(); ++k) {
    const NamedText& p = f.profiles[k];
    std::string m = mirror_profile_name(p.name);
    if (p.name != "None" && !names.count(m)) {
      error("field profiles", "profile " + in_quotes(p.name) + " has no mirror image " + in_quotes(m) +
                                  " (the profile set must be closed under swapping Pos and Neg)");
      continue;
    }
    // a DOF solved mirrored (sign < 0) takes the mirror image: both apply to the same trees
    for (std::size_t i = 0; i < f.profiles.size() && i < f.profile_kinds.size() && k < f.profile_kinds.size(); ++i)
      if (f.profiles[i].name == m && f.profile_kinds[i] != f.profile_kinds[k] && k < i)
        error("field profiles", "profile " + in_quotes(p.name) + " is for trees that compute " +
                                    tree_kinds_text(f.profile_kinds[k]) + ", its mirror image " + in_quotes(m) + " for " +
                                    tree_kinds_text(f.profile_kinds[i]) + "; they must agree");
  }
  std::set<std::string> files;
  for (const std::string& t : f.tree_files)
    if (!files.insert(t).second) error("field trees", "tree file " + in_quotes(t) + " is listed twice");
}

class TreeChecker {
 public:
  TreeChecker(const Family& family, Tree& tree, Diagnostics& diags) : family_(family), tree_(tree), diags_(diags) {}

  void run() {
    check_header();
    check_derived();
    index_nodes();
    for (Node& n : tree_.nodes) {
      // a copy of the family's prelude: its problems are the prelude's, reported once with
      // family.json under its own id (validate_family drops the repeats of the other trees)
      in_family_ = !n.origin.empty();
      const std::string subject = n.subject;
      if (in_family_) n.subject = "prelude node " + n.origin;
      check_node(n);
      n.subject = subject;
      in_family_ = false;
    }
    check_graph();
  }

 private:
  // Problems of the family's derived quantities and prelude name family.json (each is checked in
  // every tree, and validate_family reports a problem once).
  void error(const std::string& subject, const std::string& problem) {
    diags_.push_back({in_family_ ? family_.file : tree_.file, subject, problem});
  }

  void check_header() {
    if (tree_.format != "otg-tree/1") error("field format", "expected 'otg-tree/1', got " + in_quotes(tree_.format));
    std::string stem = tree_.path.stem().string();
    if (!is_tree_name(tree_.name))
      error("field tree", "must consist of letters, digits and '_', got " + in_quotes(tree_.name));
    else if (tree_.name != stem)
      error("field tree", in_quotes(tree_.name) + " does not match the file name " + in_quotes(tree_.path.filename().string()));
    if (tree_.family != family_.name)
      error("field family", in_quotes(tree_.family) + " does not match the family " + in_quotes(family_.name) + " of " + family_.file);
  }

  // Checks the names used by e. Derived quantities with index < derived_limit may be used.
  void check_references(const Expr& e, const std::string& subject, const std::string& what, int derived_limit) {
    for_each_reference(e, [&](const Expr& r) {
      std::string at = " (column " + std::to_string(r.column) + ")";
      if (r.kind == ExprKind::call) {
        std::string problem = call_problem(r, family_);
        if (problem.empty()) return;
        if (!is_function(family_, r.name)) {
          std::vector<std::string> known = {"sqrt", "abs", "min", "max"};
          for (const FamilyFunction& f : family_.functions) known.push_back(f.name);
          problem += at + did_you_mean(r.name, known) + "; the functions are " + known_functions_text(family_);
        }
        else problem += at;
        error(subject, what + ": " + problem);
        return;
      }
      if (family_.has_variable(r.name)) {
        if (family_.is_step2_variable(r.name) && tree_.computes != otg::TreeKind::profile)
          error(subject, what + ": " + in_quotes(r.name) + " is a Step 2 variable, allowed only in trees that compute 'profile'" + at);
        return;
      }
      int d = tree_.find_derived(r.name);
      if (d < 0) {
        std::string hint = is_function(family_, r.name) ? "; " + in_quotes(r.name) + " is a function, call it with (...)" : "";
        if (hint.empty()) {
          std::vector<std::string> known;
          for (const NamedText& v : family_.variables) known.push_back(v.name);
          for (int k = 0; k < derived_limit && k < static_cast<int>(tree_.derived.size()); ++k)
            known.push_back(tree_.derived[static_cast<std::size_t>(k)].name);
          hint = did_you_mean(r.name, known);
        }
        error(subject, what + ": unknown variable or derived quantity " + in_quotes(r.name) + at + hint);
      } else if (d >= derived_limit) {
        error(subject, what + ": derived quantity " + in_quotes(r.name) +
                           (d == derived_limit ? " refers to itself" : " is used before its definition") + at +
                           "; a derived quantity may only use earlier ones (no cycles)");
      }
    });
  }

  bool parse_expr(const std::string& text, const std::string& subject, const std::string& what, Expr& out,
                  int derived_limit) {
    std::string full = what + " " + in_quotes(text);
    try {
      out = parse_expression(text);
    } catch (const ParseError& e) {
      error(subject, full + ": malformed expression at column " + std::to_string(e.column()) + ": " + e.problem());
      return false;
    }
    check_references(out, subject, full, derived_limit);
    return true;
  }

  bool parse_pred(const std::string& text, const std::string& subject, const std::string& what, Predicate& out) {
    std::string full = what + " " + in_quotes(text);
    try {
      out = parse_predicate(text);
    } catch (const ParseError& e) {
      error(subject, full + ": malformed predicate at column " + std::to_string(e.column()) + ": " + e.problem());
      return false;
    }
    int all = static_cast<int>(tree_.derived.size());
    check_references(out.lhs, subject, full, all);
    check_references(out.rhs, subject, full, all);
    return true;
  }

  void check_derived() {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < tree_.derived.size(); ++i) {
      Derived& d = tree_.derived[i];
      std::string subject = "field derived." + d.name;
      in_family_ = d.from_family;
      if (!is_identifier(d.name)) error(subject, "the name is not an identifier");
      else if (family_.has_variable(d.name)) error(subject, "the name clashes with a variable of the family");
      else if (is_function(family_, d.name)) error(subject, "the name clashes with a function");
      if (!seen.insert(d.name).second) error(subject, "defined twice");
      parse_expr(d.expr_text, subject, "expr", d.expr, static_cast<int>(i));
      in_family_ = false;
    }
  }

  void index_nodes() {
    std::map<std::string, int> first;
    std::string prefix = tree_.name + ".";
    for (std::size_t i = 0; i < tree_.nodes.size(); ++i) {
      Node& n = tree_.nodes[i];
      if (n.id.empty()) continue;
      if (!first.emplace(n.id, static_cast<int>(i)).second) error(n.subject, "duplicate id (also node #" + std::to_string(first[n.id] + 1) + ")");
      std::string rest = n.id.substr(std::min(n.id.size(), prefix.size()));
      if (n.id.compare(0, prefix.size(), prefix) != 0)
        error(n.subject, "id must start with the tree name " + in_quotes(prefix));
      else if (rest.size() != 3 || !std::all_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; }))
        error(n.subject, "id must have the form " + in_quotes(prefix + "NNN") + " with three digits");
    }
  }

  void check_edge(Node& n, EdgeSpec& edge, const char* name) {
    if (!edge.present) {
      error(n.subject, std::string("decision node has no '") + name + "' edge");
      return;
    }
    if (!edge.to.empty()) {
      edge.target = tree_.find_node(edge.to);
      if (edge.target < 0)
        error(n.subject, std::string("edge '") + name + "' goes to unknown node " + in_quotes(edge.to) + did_you_mean(edge.to, node_ids()));
    }
    int all = static_cast<int>(tree_.derived.size());
    for (std::size_t k = 0; k < edge.actions.size(); ++k) {
      Action& a = edge.actions[k];
      if (a.kind != Action::Kind::phase) continue;
      std::string what = std::string("edge '") + name + "' action " + std::to_string(k + 1) + " phase";
      parse_expr(a.u_text, n.subject, what + " u", a.u, all);
      parse_expr(a.duration_text, n.subject, what + " duration", a.duration, all);
    }
  }

  std::vector<std::string> node_ids() const {
    std::vector<std::string> ids;
    for (const Node& n : tree_.nodes) ids.push_back(n.id);
    return ids;
  }

  std::string profile_kinds_text(const std::string& p) const {
    for (std::size_t k = 0; k < family_.profiles.size() && k < family_.profile_kinds.size(); ++k)
      if (family_.profiles[k].name == p) return tree_kinds_text(family_.profile_kinds[k]);
    return tree_kinds_text(kAllTreeKinds);
  }

  void check_leaf(Node& n) {
    if (!n.has_domain) error(n.subject, "leaf has no 'domain' (use [] when the profile needs no predicate)");
    if (n.leaf.empty()) error(n.subject, "leaf must list at least one profile");
    bool none_allowed = tree_.computes == otg::TreeKind::t_begin || tree_.computes == otg::TreeKind::t_end;
    for (const std::string& p : n.leaf) {
      if (!family_.has_profile(p)) {
        std::vector<std::string> known = {"None"};
        for (const NamedText& q : family_.profiles) known.push_back(q.name);
        error(n.subject, "unknown profile " + in_quotes(p) + did_you_mean(p, known));
      }
      else if (p == "None" && !none_allowed)
        error(n.subject, "profile 'None' may only be a leaf of t_begin and t_end trees, this tree computes " + tree_.computes_text);
      else if (!family_.profile_applies(p, tree_.computes))
        error(n.subject, "profile " + in_quotes(p) + " is for trees that compute " + profile_kinds_text(p) + " (" +
                             family_.file + ", its 'computes'), this tree computes " + tree_.computes_text);
    }
    n.domain.resize(n.domain_texts.size());
    for (std::size_t k = 0; k < n.domain_texts.size(); ++k)
      parse_pred(n.domain_texts[k], n.subject, "domain[" + std::to_string(k) + "]", n.domain[k]);
  }

  void check_node(Node& n) {
    bool decision = n.has_if || n.then_edge.present || n.else_edge.present;
    bool leaf = n.has_leaf || n.has_domain;
    if (decision && leaf) {
      error(n.subject, "node is both a decision (if/then/else) and a leaf (leaf/domain)");
      return;
    }
    if (!decision && !leaf) {
      error(n.subject, "node is neither a decision (if, then, else) nor a leaf (leaf, domain)");
      return;
    }
    if (leaf) {
      if (!n.has_leaf) {
        error(n.subject, "node has 'domain' but no 'leaf'");
        return;
      }
      check_leaf(n);
      return;
    }
    if (!n.has_if) error(n.subject, "decision node has no 'if'");
    else parse_pred(n.if_text, n.subject, "if", n.predicate);
    check_edge(n, n.then_edge, "then");
    check_edge(n, n.else_edge, "else");
  }

  std::vector<int> successors(int i) const {
    const Node& n = tree_.nodes[static_cast<std::size_t>(i)];
    std::vector<int> s;
    if (n.is_leaf()) return s;
    if (n.then_edge.target >= 0) s.push_back(n.then_edge.target);
    if (n.else_edge.target >= 0) s.push_back(n.else_edge.target);
    return s;
  }

  // Depth-first search from the root; reports each back edge's cycle once.
  void find_cycles(int start, std::vector<int>& state) {
    struct Frame { int node; std::vector<int> next; std::size_t pos; };
    std::vector<Frame> stack{{start, successors(start), 0}};
    state[static_cast<std::size_t>(start)] = 1;
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.pos == f.next.size()) {
        state[static_cast<std::size_t>(f.node)] = 2;
        stack.pop_back();
        continue;
      }
      int m = f.next[f.pos++];
      if (state[static_cast<std::size_t>(m)] == 1) {
        std::string path;
        bool on = false;
        for (const Frame& g : stack) {
          on = on || g.node == m;
          if (on) path += tree_.nodes[static_cast<std::size_t>(g.node)].id + " -> ";
        }
        path += tree_.nodes[static_cast<std::size_t>(m)].id;
        error(tree_.nodes[static_cast<std::size_t>(m)].subject, "is on a cycle: " + path + " (the tree must be acyclic)");
      } else if (state[static_cast<std::size_t>(m)] == 0) {
        state[static_cast<std::size_t>(m)] = 1;
        stack.push_back({m, successors(m), 0});
      }
    }
  }

  void check_graph() {
    if (tree_.root.empty()) return;  // reported by the loader
    if (!tree_.body_root.empty() && tree_.body_root != tree_.root && tree_.find_node(tree_.body_root) < 0)
      error("field root", "unknown node " + in_quotes(tree_.body_root) + did_you_mean(tree_.body_root, node_ids()) +
                              " (the family's prelude goes on to it)");
    tree_.root_index = tree_.find_node(tree_.root);
    if (tree_.root_index < 0) {
      error("field root", "unknown node " + in_quotes(tree_.root) + did_you_mean(tree_.root, node_ids()));
      return;
    }
    std::vector<int> state(tree_.nodes.size(), 0);  // 0 unseen, 1 on stack, 2 done
    find_cycles(tree_.root_index, state);
    for (std::size_t i = 0; i < tree_.nodes.size(); ++i)
      if (state[i] == 0) error(tree_.nodes[i].subject, "unreachable from the root " + in_quotes(tree_.root));
  }

  const Family& family_;
  Tree& tree_;
  Diagnostics& diags_;
  bool in_family_ = false;
};

}  // namespace

std::string mirror_profile_name(const std::string& name) {
  std::string out;
  std::size_t i = 0;
  while (i < name.size()) {
    std::size_t j = i + 1;
    while (j < name.size() && !std::isupper(static_cast<unsigned char>(name[j]))) ++j;
    std::string token = name.substr(i, j - i);
    out += token == "Pos" ? "Neg" : token == "Neg" ? "Pos" : token;
    i = j;
  }
  return out;
}

void validate_family(Family& family, Diagnostics& diags) {
  if (!family.loaded) return;
  check_family_header(family, diags);
  check_family_functions(family, diags);
  std::map<std::string, std::string> names;
  const std::size_t first = diags.size();
  for (Tree& tree : family.trees) {
    TreeChecker(family, tree, diags).run();
    // Header names are lower-case (tree_1a.hpp), so names must differ in more than case.
    std::string key = tree.name;
    for (char& ch : key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (!tree.name.empty() && !names.emplace(key, tree.file).second)
      diags.push_back({tree.file, "field tree", "tree " + in_quotes(tree.name) + " clashes with the tree of " + names[key]});
  }
  // a problem of a family part (its derived quantities) is found in every tree: reported once
  std::set<std::tuple<std::string, std::string, std::string>> seen;
  auto repeated = [&](const Diagnostic& d) { return !seen.emplace(d.file, d.subject, d.problem).second; };
  diags.erase(std::remove_if(diags.begin() + static_cast<std::ptrdiff_t>(first), diags.end(), repeated), diags.end());
}

}  // namespace otg::codegen
