// Probes for the generated trees (runtime/include/otg/tree_support.hpp): count every edge and
// leaf hit, and check at every leaf that the path condition implied the leaf's declared domain.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace otg::verify {

template <class Tree>
struct CoverageProbe {
  std::array<std::uint64_t, Tree::edge_count> edges{};
  std::array<std::uint64_t, Tree::node_count> leaves{};
  std::uint64_t domain_checks = 0;
  std::vector<std::string> domain_violations;  // first few, for the failure message
  std::uint64_t domain_violation_count = 0;
  double domain_tol = 1e-9;

  template <class Ctx>
  void node(int i, const Ctx& c) {
    if (!Tree::nodes[i].is_leaf) return;
    ++domain_checks;
    const int bad = Tree::violated_domain(i, c, typename Ctx::Scalar(domain_tol));
    if (bad >= 0) {
      ++domain_violation_count;
      if (domain_violations.size() < 5)
        domain_violations.push_back(std::string(Tree::nodes[i].id) + ": " +
                                    Tree::domain_text(i, bad));
    }
  }
  void edge(int k) { ++edges[static_cast<std::size_t>(k)]; }
  void leaf(int i) { ++leaves[static_cast<std::size_t>(i)]; }

  // Edges never taken, as "FROM -> TO (then|else)".
  std::vector<std::string> unhit_edges() const {
    std::vector<std::string> r;
    for (int k = 0; k < Tree::edge_count; ++k)
      if (edges[static_cast<std::size_t>(k)] == 0)
        r.push_back(std::string(Tree::nodes[Tree::edges[k].from].id) + " -> " +
                    Tree::nodes[Tree::edges[k].to].id +
                    (Tree::edges[k].branch ? " (then)" : " (else)"));
    return r;
  }

  void print(std::FILE* out) const {
    std::fprintf(out, "tree %s (%s): edge hits\n", Tree::name, Tree::source);
    for (int k = 0; k < Tree::edge_count; ++k)
      std::fprintf(out, "  %-8s -> %-8s %-4s %12llu\n", Tree::nodes[Tree::edges[k].from].id,
                   Tree::nodes[Tree::edges[k].to].id, Tree::edges[k].branch ? "then" : "else",
                   static_cast<unsigned long long>(edges[static_cast<std::size_t>(k)]));
    std::fprintf(out, "  leaf domain checks %llu, violations %llu\n",
                 static_cast<unsigned long long>(domain_checks),
                 static_cast<unsigned long long>(domain_violation_count));
  }
};

}  // namespace otg::verify
