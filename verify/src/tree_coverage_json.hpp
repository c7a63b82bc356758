// The coverage part of a result document for one generated tree (verify/RESULT_FORMAT.md).
#pragma once

#include <nlohmann/json.hpp>

#include <otg/verify/probes.hpp>

namespace otg::verify {

template <class Tree>
nlohmann::json tree_coverage_json(const CoverageProbe<Tree>& p) {
  nlohmann::json edges = nlohmann::json::array();
  for (int k = 0; k < Tree::edge_count; ++k)
    edges.push_back({{"from", Tree::nodes[Tree::edges[k].from].id},
                     {"to", Tree::nodes[Tree::edges[k].to].id},
                     {"branch", Tree::edges[k].branch ? "then" : "else"},
                     {"hits", p.edges[static_cast<std::size_t>(k)]}});
  nlohmann::json leaves = nlohmann::json::array();
  for (int n = 0; n < Tree::node_count; ++n)
    if (Tree::nodes[n].is_leaf)
      leaves.push_back({{"node", Tree::nodes[n].id},
                        {"profiles", Tree::nodes[n].text},
                        {"hits", p.leaves[static_cast<std::size_t>(n)]}});
  return {{"tree", Tree::name},
          {"source", Tree::source},
          {"sha256", Tree::sha256},
          {"edges", edges},
          {"leaves", leaves},
          {"domain_checks", p.domain_checks},
          {"domain_violations", p.domain_violation_count},
          {"domain_violation_examples", p.domain_violations}};
}

}  // namespace otg::verify
