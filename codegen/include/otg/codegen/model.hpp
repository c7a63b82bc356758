// In-memory model of a tree family (trees/FORMAT.md) and its loader.
//
// load_family() reads family.json and the tree files it lists and reports structural problems
// (unreadable file, invalid JSON, missing or mistyped fields). validate_family() (validate.hpp)
// then parses expressions, resolves node references and checks everything else; only a family
// that passed both may be handed to the emitters. load_checked_family() does both.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <otg/tree_support.hpp>

#include "otg/codegen/diagnostic.hpp"
#include "otg/codegen/expr.hpp"

namespace otg::codegen {

struct NamedText {
  std::string name;
  std::string doc;
};

// A primitive function of a family (family.json "functions"): a const member function of the
// family's runtime context otg::<family>::Context<T>, taking `const T&` arguments and returning T.
struct FamilyFunction {
  std::string name;
  std::vector<std::string> args;  // argument names, for documentation; the arity is their number
  std::string doc;

  int arity() const noexcept { return static_cast<int>(args.size()); }
};

struct Action {
  enum class Kind { negate, phase };
  Kind kind = Kind::negate;
  std::string u_text;         // phase only, as written
  std::string duration_text;  // phase only, as written
  Expr u;                     // parsed by validate_family
  Expr duration;
};

struct EdgeSpec {
  bool present = false;
  std::string to;             // target node id
  std::vector<Action> actions;
  int target = -1;            // node index, resolved by validate_family
};

struct Node {
  std::string id;
  std::string doc;
  std::string subject;        // "node <id>" (or "node #<n>" without a usable id), for messages

  bool has_if = false;
  std::string if_text;
  Predicate predicate;        // parsed by validate_family
  EdgeSpec then_edge;
  EdgeSpec else_edge;

  // "" for the tree's own nodes; for a node of the family's prelude (family.json "prelude"),
  // expanded into every tree by the loader, the prelude's own id ("003"): one declaration, so the
  // mutation test changes every copy at once
  std::string origin;

  bool has_leaf = false;
  std::vector<std::string> leaf;  // profile names, in order
  bool has_domain = false;
  std::vector<std::string> domain_texts;
  std::vector<Predicate> domain;  // parsed by validate_family

  bool is_leaf() const noexcept { return has_leaf; }
};

struct Derived {
  std::string name;
  std::string expr_text;
  std::string doc;
  Expr expr;                  // parsed by validate_family
  bool from_family = false;   // declared in family.json "derived", copied into every tree
};

// The family's prelude (family.json "prelude"): decision nodes every tree of the family begins
// with. Ids are three digits ("001"); an edge goes to a prelude node or to "$root", the tree's
// own root. The loader expands it into every tree as nodes "<tree>.<id>" in front of the tree's
// nodes; the tree's root becomes the prelude's root.
struct Prelude {
  bool present = false;
  std::string doc;
  std::string root;
  std::vector<Node> nodes;
};
inline constexpr const char* kPreludeExit = "$root";

struct Tree {
  std::filesystem::path path;  // as opened
  std::string file;            // display path
  std::string sha256;          // of the file bytes
  std::string format;
  std::string name;
  std::string family;
  std::string computes_text;
  otg::TreeKind computes = otg::TreeKind::t_min;
  bool computes_valid = false;
  std::string doc;
  std::vector<Derived> derived;
  std::string root;            // the entry node: the prelude's root when the family has one
  std::string body_root;       // the file's "root" (the node the prelude goes on to)
  int root_index = -1;         // resolved by validate_family
  std::vector<Node> nodes;     // file order

  int find_node(const std::string& id) const;
  int find_derived(const std::string& derived_name) const;
};

struct Family {
  bool loaded = false;         // family.json was read and is a JSON object
  std::filesystem::path dir;
  std::filesystem::path path;  // family.json as opened
  std::string file;            // display path of family.json
  std::string sha256;
  std::string format;
  std::string name;
  std::string doc;
  std::string control;
  std::vector<NamedText> variables;  // file order
  std::vector<std::string> step2_variables;
  std::vector<NamedText> profiles;   // file order, without the built-in None
  // per profile (same order), the tree kinds whose leaves may name it: a bit per otg::TreeKind
  // (kind_bit); every kind unless family.json restricts it ("computes")
  std::vector<unsigned> profile_kinds;
  std::vector<FamilyFunction> functions;  // file order; optional in family.json
  std::vector<Derived> derived;      // family.json "derived": quantities every tree may use
  Prelude prelude;
  std::vector<std::string> tree_files;
  std::vector<Tree> trees;           // in tree_files order (files that could be read)

  bool has_variable(const std::string& v) const;
  bool is_step2_variable(const std::string& v) const;
  bool has_profile(const std::string& p) const;  // None included
  // Whether a leaf of a tree computing `kind` may name profile p (None: as has_profile).
  bool profile_applies(const std::string& p, otg::TreeKind kind) const;
  const FamilyFunction* find_function(const std::string& name) const;  // nullptr when not declared
};

// Edge of a decision node, in the order of the generated edge table: for every decision node in
// file order its then edge, then its else edge.
struct EdgeRef {
  int from = -1;
  int to = -1;
  bool branch = true;
  const EdgeSpec* spec = nullptr;
};
std::vector<EdgeRef> edge_list(const Tree& tree);

// Texts of the generated tables.
std::string node_text(const Node& node);       // predicate, or leaf profiles joined by ", "
std::string actions_text(const EdgeSpec& edge);  // actions joined by "; ", "" when none
const char* tree_kind_name(otg::TreeKind kind) noexcept;
constexpr unsigned kind_bit(otg::TreeKind kind) noexcept { return 1u << static_cast<unsigned>(kind); }
inline constexpr unsigned kAllTreeKinds = kind_bit(otg::TreeKind::t_min) | kind_bit(otg::TreeKind::t_begin) |
                                          kind_bit(otg::TreeKind::t_end) | kind_bit(otg::TreeKind::profile);
// The kinds of a bit set, joined by ", " ("t_min, t_begin").
std::string tree_kinds_text(unsigned kinds);

// Path relative to source_root with '/' separators (the absolute path when it is not below it).
std::string display_path(const std::filesystem::path& path, const std::filesystem::path& source_root);

// Structural loading; problems are appended to diags.
Family load_family(const std::filesystem::path& dir, const std::filesystem::path& source_root,
                   Diagnostics& diags);

// load_family + validate_family. The family may be used only when diags stayed empty.
Family load_checked_family(const std::filesystem::path& dir, const std::filesystem::path& source_root,
                           Diagnostics& diags);

}  // namespace otg::codegen
