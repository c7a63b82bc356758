// Structural loading of family.json and tree files (JSON shape only; see validate.cpp).
#include <algorithm>
#include <initializer_list>
#include <set>

#include "otg/codegen/model.hpp"
#include "otg/codegen/suggest.hpp"
#include "otg/codegen/validate.hpp"
#include "read_json.hpp"

namespace otg::codegen {
namespace {

namespace fs = std::filesystem;

const char* json_type(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::binary: return "binary";
    case Json::value_t::discarded: return "discarded";
    default: return "a number";
  }
}

// Reads fields of one file, reporting problems with the file's display path.
class Reader {
 public:
  Reader(std::string file, Diagnostics& diags) : file_(std::move(file)), diags_(diags) {}

  void error(const std::string& subject, const std::string& problem) { diags_.push_back({file_, subject, problem}); }

  // Top-level fields are reported as "field NAME"; fields of nested objects with the subject of
  // the object and the field name in the problem ("node 1A.003: field 'then' ...").
  std::string top(const std::string& key) const { return "field " + key; }

  bool check_object(const Json& j, const std::string& subject, const std::string& what,
                    std::initializer_list<const char*> allowed) {
    if (!j.is_object()) {
      error(subject, what + " must be an object, not " + json_type(j));
      return false;
    }
    for (const auto& [key, value] : j.items()) {
      bool known = key == "$schema";
      for (const char* a : allowed) known = known || key == a;
      if (!known) error(subject, "unknown field '" + key + "' in " + what);
    }
    return true;
  }

  // Reads obj[key] as a string. subject/prefix select the message form (see top()).
  bool string(const Json& obj, const char* key, const std::string& subject, bool nested, std::string& out,
              bool required = true) {
    auto it = obj.find(key);
    std::string where = nested ? "field '" + std::string(key) + "' " : "";
    if (it == obj.end()) {
      if (required) error(subject, nested ? "missing field '" + std::string(key) + "'" : "missing");
      return false;
    }
    if (!it->is_string()) {
      error(subject, where + "must be a string, not " + json_type(*it));
      return false;
    }
    out = it->get<std::string>();
    return true;
  }

  bool string_list(const Json& j, const std::string& subject, const std::string& what,
                   std::vector<std::string>& out) {
    if (!j.is_array()) {
      error(subject, what + " must be an array of strings, not " + json_type(j));
      return false;
    }
    bool ok = true;
    for (const Json& e : j) {
      if (e.is_string()) out.push_back(e.get<std::string>());
      else {
        error(subject, what + " must contain only strings, found " + json_type(e));
        ok = false;
      }
    }
    return ok;
  }

  bool named_texts(const Json& obj, const char* key, std::vector<NamedText>& out) {
    auto it = obj.find(key);
    if (it == obj.end()) {
      error(top(key), "missing");
      return false;
    }
    if (!it->is_object()) {
      error(top(key), std::string("must be an object of name: description, not ") + json_type(*it));
      return false;
    }
    for (const auto& [name, doc] : it->items()) {
      if (!doc.is_string()) error(top(key), "the description of '" + name + "' must be a string");
      out.push_back({name, doc.is_string() ? doc.get<std::string>() : std::string()});
    }
    return true;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  Diagnostics& diags_;
};

void load_actions(Reader& r, const Json& list, const std::string& subject, const std::string& edge_name,
                  EdgeSpec& edge) {
  std::string what = "'" + edge_name + "' actions";
  if (!list.is_array()) {
    r.error(subject, what + " must be an array, not " + json_type(list));
    return;
  }
  for (const Json& a : list) {
    Action action;
    if (a.is_string()) {
      if (a.get<std::string>() != "negate") {
        r.error(subject, "unknown action '" + a.get<std::string>() + "' in " + what + " (expected \"negate\" or {\"phase\": ...})");
        continue;
      }
      action.kind = Action::Kind::negate;
    } else if (a.is_object() && a.size() == 1 && a.contains("phase")) {
      const Json& p = a["phase"];
      if (!r.check_object(p, subject, "the phase in " + what, {"u", "duration"})) continue;
      action.kind = Action::Kind::phase;
      bool ok = r.string(p, "u", subject, true, action.u_text);
      ok = r.string(p, "duration", subject, true, action.duration_text) && ok;
      if (!ok) continue;
    } else {
      r.error(subject, "malformed action in " + what + " (expected \"negate\" or {\"phase\": {\"u\": ..., \"duration\": ...}})");
      continue;
    }
    edge.actions.push_back(std::move(action));
  }
}

void load_edge(Reader& r, const Json& node, const char* key, const std::string& subject, EdgeSpec& edge) {
  auto it = node.find(key);
  if (it == node.end()) return;
  std::string what = "edge '" + std::string(key) + "'";
  if (!r.check_object(*it, subject, what, {"to", "actions"})) return;
  edge.present = true;
  auto to = it->find("to");
  if (to == it->end()) r.error(subject, what + " has no 'to'");
  else if (!to->is_string()) r.error(subject, what + ": 'to' must be a string");
  else edge.to = to->get<std::string>();
  if (auto actions = it->find("actions"); actions != it->end()) load_actions(r, *actions, subject, key, edge);
}

Node load_node(Reader& r, const Json& j, std::size_t index) {
  Node n;
  n.subject = "node #" + std::to_string(index + 1);
  if (!j.is_object()) {
    r.error(n.subject, std::string("must be an object, not ") + json_type(j));
    return n;
  }
  if (auto id = j.find("id"); id != j.end() && id->is_string()) {
    n.id = id->get<std::string>();
    n.subject = "node " + n.id;
  } else {
    r.error(n.subject, id == j.end() ? "missing field 'id'" : "field 'id' must be a string");
  }
  r.check_object(j, n.subject, "a node", {"id", "doc", "if", "then", "else", "leaf", "domain"});
  r.string(j, "doc", n.subject, true, n.doc);
  n.has_if = r.string(j, "if", n.subject, true, n.if_text, false);
  load_edge(r, j, "then", n.subject, n.then_edge);
  load_edge(r, j, "else", n.subject, n.else_edge);
  if (auto leaf = j.find("leaf"); leaf != j.end()) {
    n.has_leaf = true;
    r.string_list(*leaf, n.subject, "field 'leaf'", n.leaf);
  }
  if (auto domain = j.find("domain"); domain != j.end()) {
    n.has_domain = true;
    r.string_list(*domain, n.subject, "field 'domain'", n.domain_texts);
  }
  return n;
}

void load_derived(Reader& r, const Json& list, std::vector<Derived>& out) {
  if (!list.is_array()) {
    r.error("field derived", std::string("must be an array, not ") + json_type(list));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Json& d = list[i];
    std::string subject = "field derived[" + std::to_string(i) + "]";
    if (!r.check_object(d, subject, "a derived quantity", {"name", "expr", "doc"})) continue;
    Derived q;
    if (r.string(d, "name", subject, true, q.name)) subject = "field derived." + q.name;
    bool ok = !q.name.empty() && r.string(d, "expr", subject, true, q.expr_text);
    r.string(d, "doc", subject, true, q.doc, false);
    if (ok) out.push_back(std::move(q));
  }
}

bool is_prelude_id(const std::string& id) {
  return id.size() == 3 && std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// family.json "prelude": {"doc", "root", "nodes"}: decision nodes only, ids of three digits, edges
// to prelude nodes or to "$root" (checked here, before the expansion into every tree, so that a
// problem is reported once, with family.json and the prelude's own ids).
void load_prelude(Reader& r, const Json& j, Prelude& prelude) {
  const std::string subject = r.top("prelude");
  if (!r.check_object(j, subject, "the prelude", {"doc", "root", "nodes"})) return;
  prelude.present = true;
  r.string(j, "doc", subject, true, prelude.doc);
  r.string(j, "root", subject, true, prelude.root);
  auto nodes = j.find("nodes");
  if (nodes == j.end() || !nodes->is_array() || nodes->empty()) {
    r.error(subject, "field 'nodes' must be a non-empty array of decision nodes");
    return;
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < nodes->size(); ++i) {
    Node n = load_node(r, (*nodes)[i], i);
    n.subject = "prelude " + n.subject;
    if (!is_prelude_id(n.id)) r.error(n.subject, "a prelude node's id has three digits (\"003\"), got '" + n.id + "'");
    else if (!ids.insert(n.id).second) r.error(n.subject, "duplicate id");
    if (n.has_leaf || !n.has_if) r.error(n.subject, "a prelude node is a decision (if, then, else); the trees' own nodes end it");
    n.origin = n.id;
    prelude.nodes.push_back(std::move(n));
  }
  std::vector<std::string> known(ids.begin(), ids.end());
  known.push_back(kPreludeExit);
  for (const Node& n : prelude.nodes)
    for (const EdgeSpec* e : {&n.then_edge, &n.else_edge})
      if (e->present && !e->to.empty() && e->to != kPreludeExit && !ids.count(e->to))
        r.error(n.subject, "edge goes to '" + e->to + "', which is neither a prelude node nor '" + kPreludeExit +
                               "' (the tree's root)" + did_you_mean_text(e->to, known));
  if (!prelude.root.empty() && !ids.count(prelude.root))
    r.error(subject, "field 'root': '" + prelude.root + "' is not a prelude node" + did_you_mean_text(prelude.root, known));
}

// The family's quantities and prelude in front of the tree's own (model.hpp, Prelude): derived
// quantities as copies marked from_family, prelude nodes as "<tree>.<id>", their "$root" edges
// to the file's root, and the tree's root the prelude's.
void expand_family_parts(const Family& family, Reader& r, Tree& tree) {
  std::vector<Derived> derived;
  for (const Derived& d : family.derived) {
    Derived q = d;
    q.from_family = true;
    derived.push_back(std::move(q));
  }
  for (Derived& d : tree.derived) {
    bool again = false;
    for (const Derived& f : family.derived) again = again || f.name == d.name;
    if (again)  // reported here, and left out (not "defined twice" as well)
      r.error("field derived." + d.name, "'" + d.name + "' is a derived quantity of the family (" + family.file +
                                            ", \"derived\"): a tree uses it without declaring it again");
    else
      derived.push_back(std::move(d));
  }
  tree.derived = std::move(derived);
  tree.body_root = tree.root;
  if (!family.prelude.present || tree.name.empty()) return;
  const std::string prefix = tree.name + ".";
  auto target = [&](const std::string& to) { return to == kPreludeExit ? tree.body_root : prefix + to; };
  std::vector<Node> nodes;
  for (const Node& p : family.prelude.nodes) {
    Node n = p;
    n.id = prefix + p.id;
    n.subject = "node " + n.id + " (prelude node " + p.id + " of " + family.file + ")";
    n.then_edge.to = target(p.then_edge.to);
    n.else_edge.to = target(p.else_edge.to);
    nodes.push_back(std::move(n));
  }
  for (Node& n : tree.nodes) {
    if (n.id.size() > prefix.size() && n.id.compare(0, prefix.size(), prefix) == 0) {
      const std::string rest = n.id.substr(prefix.size());
      for (const Node& p : family.prelude.nodes)
        if (p.id == rest) r.error(n.subject, "id " + n.id + " is the prelude's node " + p.id + " in this tree (" +
                                                 family.file + ", \"prelude\"); the tree's own nodes take other numbers");
    }
    nodes.push_back(std::move(n));
  }
  tree.nodes = std::move(nodes);
  tree.root = prefix + family.prelude.root;
}

// "functions": { NAME: { "args": [...], "doc": "..." }, ... }; names are checked by validate.
void load_functions(Reader& r, const Json& obj, Family& family) {
  const std::string subject = r.top("functions");
  if (!obj.is_object()) {
    r.error(subject, std::string("must be an object of name: {\"args\": [...], \"doc\": ...}, not ") + json_type(obj));
    return;
  }
  for (const auto& [name, spec] : obj.items()) {
    std::string what = "function '" + name + "'";
    if (!r.check_object(spec, subject, what, {"args", "doc"})) continue;
    FamilyFunction f;
    f.name = name;
    bool args_ok = false;  // without usable args the arity is unknown: the function is dropped
    if (auto args = spec.find("args"); args == spec.end()) r.error(subject, what + ": missing field 'args'");
    else args_ok = r.string_list(*args, subject, what + ": field 'args'", f.args);
    if (auto doc = spec.find("doc"); doc == spec.end()) r.error(subject, what + ": missing field 'doc'");
    else if (!doc->is_string()) r.error(subject, what + ": field 'doc' must be a string, not " + json_type(*doc));
    else f.doc = doc->get<std::string>();
    if (args_ok) family.functions.push_back(std::move(f));
  }
}

bool parse_kind(const std::string& s, otg::TreeKind& kind) {
  for (otg::TreeKind k : {otg::TreeKind::t_min, otg::TreeKind::t_begin, otg::TreeKind::t_end, otg::TreeKind::profile}) {
    if (s == tree_kind_name(k)) {
      kind = k;
      return true;
    }
  }
  return false;
}

// family.json "profiles": name -> description (a profile of every tree kind), or name ->
// {"doc": description, "computes": [tree kinds]}: the kinds of tree whose leaves may name it
// (a Step 2 shape that Step 1's solvers do not solve: "computes": ["profile"]).
void load_profiles(Reader& r, const Json& j, Family& family) {
  auto it = j.find("profiles");
  if (it == j.end()) {
    r.error(r.top("profiles"), "missing");
    return;
  }
  if (!it->is_object()) {
    r.error(r.top("profiles"), std::string("must be an object of name: description, not ") + json_type(*it));
    return;
  }
  for (const auto& [name, value] : it->items()) {
    const std::string subject = "profile '" + name + "'";
    unsigned kinds = kAllTreeKinds;
    std::string doc;
    if (value.is_string()) {
      doc = value.get<std::string>();
    } else if (value.is_object()) {
      if (r.check_object(value, subject, "the profile", {"doc", "computes"})) {
        r.string(value, "doc", subject, true, doc);
        if (auto c = value.find("computes"); c != value.end()) {
          std::vector<std::string> names;
          if (r.string_list(*c, subject, "field 'computes'", names)) {
            kinds = 0;
            for (const std::string& k : names) {
              otg::TreeKind kind{};
              if (parse_kind(k, kind)) kinds |= kind_bit(kind);
              else r.error(subject, "field 'computes': unknown tree kind '" + k + "'; the kinds are " +
                                      tree_kinds_text(kAllTreeKinds));
            }
            if (names.empty()) r.error(subject, "field 'computes' must name at least one tree kind");
          }
        }
      }
    } else {
      r.error(r.top("profiles"), "the value of '" + name + "' must be a description or an object {doc, computes}, not " +
                                     json_type(value));
    }
    family.profiles.push_back({name, doc});
    family.profile_kinds.push_back(kinds);
  }
}

void load_tree(const fs::path& path, const fs::path& source_root, Family& family, Diagnostics& diags) {
  Tree tree;
  tree.path = path;
  tree.file = display_path(path, source_root);
  Json j;
  if (!read_json(path, tree.file, diags, j, tree.sha256)) return;
  Reader r(tree.file, diags);
  if (!r.check_object(j, "", "a tree file", {"format", "tree", "family", "computes", "doc", "derived", "root", "nodes"}))
    return;
  r.string(j, "format", r.top("format"), false, tree.format);
  r.string(j, "tree", r.top("tree"), false, tree.name);
  r.string(j, "family", r.top("family"), false, tree.family);
  if (r.string(j, "computes", r.top("computes"), false, tree.computes_text)) {
    tree.computes_valid = parse_kind(tree.computes_text, tree.computes);
    if (!tree.computes_valid)
      r.error(r.top("computes"), "unknown value '" + tree.computes_text + "' (expected t_min, t_begin, t_end or profile)");
  }
  r.string(j, "doc", r.top("doc"), false, tree.doc);
  if (auto d = j.find("derived"); d != j.end()) load_derived(r, *d, tree.derived);
  r.string(j, "root", r.top("root"), false, tree.root);
  auto nodes = j.find("nodes");
  if (nodes == j.end()) r.error(r.top("nodes"), "missing");
  else if (!nodes->is_array() || nodes->empty()) r.error(r.top("nodes"), "must be a non-empty array of nodes");
  else
    for (std::size_t i = 0; i < nodes->size(); ++i) tree.nodes.push_back(load_node(r, (*nodes)[i], i));
  expand_family_parts(family, r, tree);
  family.trees.push_back(std::move(tree));
}

}  // namespace

Family load_family(const fs::path& dir, const fs::path& source_root, Diagnostics& diags) {
  Family family;
  family.dir = dir;
  family.path = dir / "family.json";
  family.file = display_path(family.path, source_root);
  Json j;
  if (!read_json(family.path, family.file, diags, j, family.sha256)) return family;
  Reader r(family.file, diags);
  if (!r.check_object(j, "", "a family file",
                      {"format", "family", "doc", "control", "variables", "step2_variables", "profiles", "functions",
                       "derived", "prelude", "trees"}))
    return family;
  family.loaded = true;
  r.string(j, "format", r.top("format"), false, family.format);
  r.string(j, "family", r.top("family"), false, family.name);
  r.string(j, "doc", r.top("doc"), false, family.doc);
  r.string(j, "control", r.top("control"), false, family.control);
  r.named_texts(j, "variables", family.variables);
  if (auto s = j.find("step2_variables"); s != j.end())
    r.string_list(*s, r.top("step2_variables"), "the list", family.step2_variables);
  load_profiles(r, j, family);
  if (auto fn = j.find("functions"); fn != j.end()) load_functions(r, *fn, family);
  if (auto d = j.find("derived"); d != j.end()) load_derived(r, *d, family.derived);
  if (auto p = j.find("prelude"); p != j.end()) load_prelude(r, *p, family.prelude);
  auto trees = j.find("trees");
  if (trees == j.end()) r.error(r.top("trees"), "missing");
  else if (r.string_list(*trees, r.top("trees"), "the list", family.tree_files) && family.tree_files.empty())
    r.error(r.top("trees"), "must list at least one tree file");
  for (const std::string& f : family.tree_files) load_tree(dir / f, source_root, family, diags);
  return family;
}

Family load_checked_family(const fs::path& dir, const fs::path& source_root, Diagnostics& diags) {
  Family family = load_family(dir, source_root, diags);
  validate_family(family, diags);
  return family;
}

}  // namespace otg::codegen
