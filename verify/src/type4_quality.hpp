// The tree-quality figures of a Type IV run (verify/RESULT_FORMAT.md, "quality"): per tree its
// size, the leaves that list more than one candidate profile (all of them are solved on every
// visit, otg/type4/step1.hpp) and the profile solves they cost; per Step 1 call the solves of the
// trees against the 40 families the enumerating oracle solves.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <otg/verify/probes.hpp>
#include <otg/verify/type4_checks.hpp>

namespace otg::verify::type4_run {

// The candidate profiles of a leaf (its text lists them, joined by ", "); "None" solves nothing.
inline std::vector<std::string> leaf_candidates(const char* text) {
  std::vector<std::string> r;
  std::string s(text);
  for (std::size_t i = 0; i <= s.size();) {
    const auto e = s.find(", ", i);
    r.push_back(s.substr(i, e == std::string::npos ? std::string::npos : e - i));
    if (e == std::string::npos) break;
    i = e + 2;
  }
  return r;
}

// Per tree: its size, the leaves with several candidates (with their hits), the leaf visits
// (calls) and the mean number of candidates of the leaves reached (each is solved, some twice
// when it is the previous tree's own family: the measured total is DofStep1::solves).
template <class Tree>
nlohmann::json tree_quality_json(const CoverageProbe<Tree>& p) {
  int leaves = 0;
  std::uint64_t calls = 0, candidates = 0;
  nlohmann::json multi = nlohmann::json::array();
  for (int n = 0; n < Tree::node_count; ++n) {
    if (!Tree::nodes[n].is_leaf) continue;
    ++leaves;
    const auto c = leaf_candidates(Tree::nodes[n].text);
    const std::uint64_t hits = p.leaves[static_cast<std::size_t>(n)];
    const std::uint64_t per_visit = c.size() == 1 && c[0] == "None" ? 0 : c.size();
    calls += hits;
    candidates += hits * per_visit;
    if (c.size() > 1) multi.push_back({{"node", Tree::nodes[n].id}, {"profiles", c}, {"hits", hits}});
  }
  return {{"tree", Tree::name},
          {"nodes", Tree::node_count},
          {"decisions", Tree::node_count - leaves},
          {"leaves", leaves},
          {"edges", Tree::edge_count},
          {"multi_candidate_leaves", multi},
          {"calls", calls},
          {"candidates", candidates},
          {"mean_candidates_per_call", calls ? static_cast<double>(candidates) / static_cast<double>(calls) : 0.0}};
}

inline nlohmann::json quality_json(const type4::Probes& p, const type4::Step1Stats& s) {
  const double n = s.calls ? static_cast<double>(s.calls) : 1.0;
  return {{"step1_calls", s.calls},
          {"step1_solves", s.solves},
          {"mean_solves_per_step1", static_cast<double>(s.solves) / n},
          {"oracle_families_per_step1", type4::kOracleFamilies},
          {"step1_seconds", s.step1_seconds},
          {"oracle_seconds", s.oracle_seconds},
          {"mean_step1_microseconds", 1e6 * s.step1_seconds / n},
          {"mean_oracle_microseconds", 1e6 * s.oracle_seconds / n},
          {"trees", {tree_quality_json(p.t1a), tree_quality_json(p.t1b), tree_quality_json(p.t1c),
                     tree_quality_json(p.t2)}}};
}

}  // namespace otg::verify::type4_run
