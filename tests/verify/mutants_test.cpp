// The mutation test machinery (verify/src/mutants.hpp): enumeration, application, validation, the
// equivalence table, and a small run (one node's mutants on 300 cases; CI time stays small).
#include <set>

#include "families.hpp"
#include <gtest/gtest.h>

#include <mutants.hpp>

namespace {

namespace m = otg::verify::mutants;

const otg::codegen::Family& family() { return otg::verify::test::type2_family(); }

TEST(Mutants, EnumerationIsCompleteStableAndUnique) {
  const auto a = m::enumerate(family()), b = m::enumerate(family());
  ASSERT_EQ(a.size(), b.size());
  std::set<std::string> ids;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].id, b[k].id);
    EXPECT_TRUE(ids.insert(a[k].id).second) << "duplicate id " << a[k].id;
  }
  // per tree: 4 per decision, one per other profile (7 profiles + None) per leaf, one per action
  std::size_t expected = 0;
  for (const auto& t : family().trees)
    for (const auto& n : t.nodes)
      expected += n.is_leaf() ? 7 * n.leaf.size() : 4 + n.then_edge.actions.size() + n.else_edge.actions.size();
  EXPECT_EQ(a.size(), expected);
  EXPECT_TRUE(ids.count("1A.004:flip") && ids.count("1A.004:shift+") && ids.count("1A.004:shift-") &&
              ids.count("1A.004:swap") && ids.count("1A.005:profile=NegPos") && ids.count("1A.001:drop-then-1") &&
              ids.count("1A.003:drop-else-1") && ids.count("1B.007:profile=Direct"));
}

TEST(Mutants, ApplyChangesExactlyTheNamedPart) {
  for (const auto& mu : m::enumerate(family())) {
    otg::codegen::Diagnostics d;
    const auto f = m::apply(family(), mu, d);
    const auto& before = family().trees[static_cast<std::size_t>(mu.tree_index)].nodes[static_cast<std::size_t>(mu.node_index)];
    const auto& after = f.trees[static_cast<std::size_t>(mu.tree_index)].nodes[static_cast<std::size_t>(mu.node_index)];
    const bool none_forbidden = mu.kind == m::Kind::profile && mu.new_profile == "None" &&
                                (f.trees[static_cast<std::size_t>(mu.tree_index)].computes == otg::TreeKind::t_min ||
                                 f.trees[static_cast<std::size_t>(mu.tree_index)].computes == otg::TreeKind::profile);
    EXPECT_EQ(d.empty(), !none_forbidden) << mu.id << (d.empty() ? "" : ": " + d[0].to_string());
    switch (mu.kind) {
      case m::Kind::flip:
        EXPECT_EQ(before.predicate.lhs.kind, after.predicate.lhs.kind) << mu.id;
        EXPECT_EQ(otg::codegen::is_less(before.predicate.op), !otg::codegen::is_less(after.predicate.op)) << mu.id;
        break;
      case m::Kind::shift_up:
      case m::Kind::shift_down:
        EXPECT_EQ(before.predicate.op, after.predicate.op) << mu.id;
        EXPECT_NE(before.if_text, after.if_text) << mu.id;
        break;
      case m::Kind::swap:
        EXPECT_EQ(before.then_edge.target, after.else_edge.target) << mu.id;
        EXPECT_EQ(before.else_edge.target, after.then_edge.target) << mu.id;
        break;
      case m::Kind::profile: EXPECT_EQ(after.leaf[0], mu.new_profile) << mu.id; break;
      case m::Kind::drop:
        EXPECT_EQ((mu.then_branch ? before.then_edge : before.else_edge).actions.size(),
                  (mu.then_branch ? after.then_edge : after.else_edge).actions.size() + 1) << mu.id;
        break;
    }
  }
}

TEST(Mutants, EquivalenceTableIsReadAndMatchesMutants) {
  const auto table = m::read_equivalents(m::default_options().equivalents);
  EXPECT_GE(table.size(), 8u);
  EXPECT_TRUE(table.count("1A.002:swap"));
  std::set<std::string> ids;
  for (const auto& mu : m::enumerate(family())) ids.insert(mu.id);
  for (const auto& [id, reason] : table) {
    EXPECT_TRUE(ids.count(id)) << "table entry " << id << " is no mutant";
    EXPECT_FALSE(reason.empty()) << id;
  }
}

// Every mutant of 2.004 and 1A.004 is killed, on 300 cases (the cases on which the unmutated
// trees fail, if any, are left out by the runner).
TEST(Mutants, SmallRunKillsTheMutantsOfTwoNodes) {
  for (const char* filter : {"2.004", "1A.004"}) {
    auto o = m::default_options();
    o.samples = 300;
    o.filter = filter;
    const auto r = m::run(o);
    EXPECT_EQ(r.at("format"), "otg-mutants-result/1");
    ASSERT_EQ(r.at("trees").size(), 1u);
    const auto& t = r.at("trees")[0];
    EXPECT_EQ(t.at("total").get<int>(), 4);
    for (const auto& x : r.at("mutants")) {
      EXPECT_EQ(x.at("status"), "killed") << x.dump();
      EXPECT_EQ(x.at("id").get<std::string>().rfind(filter, 0), 0u);
    }
    EXPECT_EQ(t.at("killed").get<int>() + t.at("survived").get<int>() + t.at("invalid").get<int>(),
              t.at("total").get<int>());
  }
}

}  // namespace
