// What the interpreter tests compare between an interpreted tree and the generated one: bit
// patterns of doubles and of emitted segments, and the tree tables (node ids, texts, docs, leaf
// domains, edges, hashes).
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include <otg/dof_trajectory.hpp>

namespace otg::verify::test {

inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Every segment's fields, then the duration.
inline std::vector<std::uint64_t> segments(const otg::DofTrajectory<double>& tr) {
  std::vector<std::uint64_t> r;
  for (int k = 0; k < tr.count; ++k) {
    const auto& s = tr.segments[static_cast<std::size_t>(k)];
    for (double x : {s.t0, s.p, s.v, s.a, s.j, s.duration}) r.push_back(bits(x));
  }
  r.push_back(bits(tr.duration));
  return r;
}

template <class Generated, class Interpreted>
void expect_same_tables(const Interpreted& t) {
  EXPECT_STREQ(t.name, Generated::name);
  EXPECT_STREQ(t.sha256, Generated::sha256) << "the generated header is stale";
  EXPECT_EQ(t.computes, Generated::computes);
  ASSERT_EQ(t.node_count, Generated::node_count);
  ASSERT_EQ(t.edge_count, Generated::edge_count);
  EXPECT_EQ(t.root, Generated::root);
  for (int i = 0; i < t.node_count; ++i) {
    EXPECT_STREQ(t.nodes[i].id, Generated::nodes[i].id);
    EXPECT_STREQ(t.nodes[i].doc, Generated::nodes[i].doc);
    EXPECT_STREQ(t.nodes[i].text, Generated::nodes[i].text);
    EXPECT_EQ(t.nodes[i].is_leaf, Generated::nodes[i].is_leaf);
    ASSERT_EQ(t.domain_size(i), Generated::domain_size(i));
    for (int k = 0; k < t.domain_size(i); ++k) EXPECT_STREQ(t.domain_text(i, k), Generated::domain_text(i, k));
  }
  for (int k = 0; k < t.edge_count; ++k) {
    EXPECT_EQ(t.edges[k].from, Generated::edges[k].from);
    EXPECT_EQ(t.edges[k].to, Generated::edges[k].to);
    EXPECT_EQ(t.edges[k].branch, Generated::edges[k].branch);
    EXPECT_STREQ(t.edges[k].actions, Generated::edges[k].actions);
  }
}

}  // namespace otg::verify::test
