// `otg verify --mutants`: mutation testing of the checks. Seeded faults are applied to copies of
// the JSON trees of a family (the loaded model, not the files), each mutant is validated like a
// tree file, interpreted (otg/verify/interpreter.hpp) and run through the checks of
// `otg verify`; a mutant is killed when a check fails or a leaf domain is violated. Survivors
// that are provably equivalent are listed, with the proof, in verify/MUTANTS.md.
// Result document: verify/RESULT_FORMAT.md, "Mutation result".
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <otg/codegen/diagnostic.hpp>
#include <otg/codegen/model.hpp>

namespace otg::verify::mutants {

// The mutation operators (verify/MUTANTS.md, "Operators").
enum class Kind { flip, shift_up, shift_down, swap, profile, drop };
const char* kind_name(Kind k) noexcept;  // "flip", "shift+", "shift-", "swap", "profile", "drop"

// The tree name of a mutant of the family's prelude (family.json "prelude"): one declaration,
// changed in every tree at once ("prelude.003:flip").
inline constexpr const char* kPreludeTree = "prelude";

struct Mutant {
  std::string id;           // stable, e.g. "1A.004:flip", "1A.005:profile=NegPos", "1A.001:drop-then-1"
  std::string tree;         // tree name, "1A" ("prelude" for a prelude node)
  std::string node;         // node id, "1A.004" ("prelude.003")
  std::string origin;       // the prelude node's own id ("003"), "" for a tree's own node
  Kind kind = Kind::flip;
  std::string description;  // what changes, in the tree's own terms
  // where and what
  int tree_index = -1;      // into Family::trees (a prelude node: the first tree holding it)
  int node_index = -1;      // into Tree::nodes
  std::string new_if;       // flip, shift: the new predicate text
  int leaf_position = 0;    // profile: index into Node::leaf
  std::string new_profile;  // profile
  bool then_branch = true;  // drop: which edge
  int action_index = 0;     // drop: index into EdgeSpec::actions
};

// Every mutant of a validated family, in a fixed order (trees in family order, nodes in file
// order, operators in the order of Kind, profiles in family order). Deterministic: no operator
// makes a random choice.
std::vector<Mutant> enumerate(const codegen::Family& family);

// Whether m changes node node_index of tree tree_index (of Family::trees): its own node, or every
// copy of its prelude node.
bool mutates(const Mutant& m, const codegen::Tree& tree, int tree_index, int node_index);

// A copy of the family with the mutant applied, validated again (diags empty: a valid mutant).
codegen::Family apply(const codegen::Family& family, const Mutant& m, codegen::Diagnostics& diags);

// The equivalence table of verify/MUTANTS.md: mutant id -> reason. Rows of a Markdown table in the
// section "## Equivalent mutants" whose first cell is one mutant id in backticks; other lines are
// ignored.
std::map<std::string, std::string> read_equivalents(const std::filesystem::path& file);

struct Options {
  std::filesystem::path trees_dir;    // the family's folder, e.g. trees/type2 (type2 or type4)
  std::filesystem::path source_root;  // for display paths
  std::filesystem::path equivalents;  // verify/MUTANTS.md
  std::uint64_t samples = 2000;       // cases per check
  std::uint64_t seed = 1;
  std::string domain = "hard";        // the drawn inputs: hard or whole (as otg verify --domain)
  std::string filter;                 // run only mutants whose id starts with this ("" = all)
  unsigned jobs = 0;                  // worker threads; 0 = hardware concurrency
  // a mutant runs only the cases on which the unmutated trees reach its node (the others give
  // the unmutated result); false runs every case (the same verdicts, slower: the tests compare)
  bool skip_unreached = true;
  // Type IV: a mutant that survives the common cases gets directed cases (type4_directed.hpp):
  // up to this many cases near its node evaluated on both tree sets, those on which it decides
  // differently run through the checks; 0: none
  std::uint64_t directed_budget = 20000;
  std::function<void(const std::string&)> progress;  // may be empty; called from one thread at a time
  // a case (of the baseline or of a mutant) that runs longer than this many seconds is a hang: it
  // is reported on standard error with the mutant, the check, the case and the command that
  // replays it, and the process exits with status 1 (watchdog.hpp); 0: no watchdog
  double case_timeout = 0;
};

// Defaults for this source tree and a family: trees/<family> and its equivalence table,
// verify/MUTANTS.md for type2, verify/MUTANTS_TYPE4.md for type4.
Options default_options(const std::string& family = "type2");

// Loads the family, runs the baseline (the unmutated trees, interpreted) and every selected mutant,
// and returns the result document (format otg-mutants-result/1). Throws std::runtime_error when
// the family or the equivalence file cannot be read.
nlohmann::json run(const Options& options);

// True when the document passes: the baseline passed and every valid mutant was killed or is
// listed as equivalent.
bool passed(const nlohmann::json& result);

}  // namespace otg::verify::mutants
