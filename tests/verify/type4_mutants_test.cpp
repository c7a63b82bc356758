// Mutation testing of the Type IV trees (verify/src/mutants.hpp, verify/MUTANTS_TYPE4.md): the
// equivalence table names real mutants, each a swap of two edges with the same target; running
// only the cases that reach a mutant's node gives the verdicts of running every case; the case
// lists hold the constructed problems; and the mutants of the cruise leaves (a leaf's profile
// names the halves' shapes, which the cruise solver once ignored) are killed.
#include <algorithm>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "families.hpp"

#include <otg/codegen/model.hpp>

#include <mutants.hpp>
#include <type4_directed.hpp>

#include <otg/generated/type4/trees.hpp>
#include <otg/verify/interpreter.hpp>

namespace {

namespace m = otg::verify::mutants;

const otg::codegen::Family& family() { return otg::verify::test::type4_family(); }

m::Options options(const std::string& filter, std::uint64_t samples) {
  auto o = m::default_options("type4");
  o.samples = samples;
  o.filter = filter;
  return o;
}

TEST(Type4Mutants, DefaultsAreTheFamilysFiles) {
  const auto o = m::default_options("type4");
  EXPECT_EQ(o.trees_dir.filename(), "type4");
  EXPECT_EQ(o.equivalents.filename(), "MUTANTS_TYPE4.md");
}

TEST(Type4Mutants, EquivalentsAreSwapsOfEdgesWithOneTarget) {
  const auto table = m::read_equivalents(m::default_options("type4").equivalents);
  EXPECT_GE(table.size(), 7u);
  std::map<std::string, const m::Mutant*> by_id;
  const auto all = m::enumerate(family());
  for (const auto& mu : all) by_id[mu.id] = &mu;
  for (const auto& [id, reason] : table) {
    ASSERT_TRUE(by_id.count(id)) << "table entry " << id << " is no mutant";
    const m::Mutant& mu = *by_id[id];
    ASSERT_EQ(mu.kind, m::Kind::swap) << id;
    const auto& n = family().trees[static_cast<std::size_t>(mu.tree_index)].nodes[static_cast<std::size_t>(mu.node_index)];
    EXPECT_EQ(n.then_edge.to, n.else_edge.to) << id;
    EXPECT_FALSE(reason.empty()) << id;
  }
}

// The brake prelude is declared once (family.json "prelude"): each of its mutants changes the
// node in all four trees, and no tree's copy is mutated on its own.
TEST(Type4Mutants, APreludeMutantChangesEveryTreesCopy) {
  const auto all = m::enumerate(family());
  std::size_t prelude = 0;
  for (const auto& mu : all) {
    const auto& n = family().trees[static_cast<std::size_t>(mu.tree_index)].nodes[static_cast<std::size_t>(mu.node_index)];
    EXPECT_EQ(n.origin.empty(), mu.tree != m::kPreludeTree) << mu.id << ": a tree's copy of the prelude mutated alone";
    prelude += mu.tree == m::kPreludeTree;
  }
  EXPECT_GT(prelude, 10u);
  const auto it = std::find_if(all.begin(), all.end(), [](const m::Mutant& mu) { return mu.id == "prelude.003:flip"; });
  ASSERT_NE(it, all.end());
  otg::codegen::Diagnostics d;
  const auto f = m::apply(family(), *it, d);
  ASSERT_TRUE(d.empty());
  for (std::size_t t = 0; t < f.trees.size(); ++t) {
    const auto& n = f.trees[t].nodes[2];
    EXPECT_EQ(n.id, f.trees[t].name + ".003");
    EXPECT_EQ(n.if_text, "o > -vmax") << f.trees[t].name;
    EXPECT_EQ(family().trees[t].nodes[2].if_text, "o < -vmax");
  }
}

// Skipping the cases that do not reach the mutated node changes no verdict (evaluations are
// deterministic): the same status, check and case for every mutant of a few nodes, on both paths.
TEST(Type4Mutants, RunningOnlyTheCasesThatReachTheNodeGivesTheSameVerdicts) {
  for (const char* filter : {"1A.04", "1C.02", "2.10"}) {
    auto fast = options(filter, 600), slow = options(filter, 600);
    slow.skip_unreached = false;
    const auto a = m::run(fast), b = m::run(slow);
    ASSERT_EQ(a.at("mutants").size(), b.at("mutants").size()) << filter;
    std::size_t killed = 0, skipped = 0;
    for (std::size_t k = 0; k < a.at("mutants").size(); ++k) {
      const auto& x = a.at("mutants")[k];
      const auto& y = b.at("mutants")[k];
      ASSERT_EQ(x.at("id"), y.at("id"));
      EXPECT_EQ(x.at("status"), y.at("status")) << x.at("id");
      if (x.at("status") == "killed" && y.at("status") == "killed") {
        ++killed;
        EXPECT_EQ(x.at("killed_by"), y.at("killed_by")) << x.at("id");
        EXPECT_EQ(x.at("case_index"), y.at("case_index")) << x.at("id");
      }
      skipped += x.at("cases_run").get<std::uint64_t>() < y.at("cases_run").get<std::uint64_t>();
    }
    EXPECT_GT(killed, 0u) << filter;
    EXPECT_GT(skipped, 0u) << filter << ": no mutant ran fewer cases";
  }
}

TEST(Type4Mutants, CaseListsHoldConstructedProblems) {
  const auto r = m::run(options("prelude.001:flip", 500));
  EXPECT_EQ(r.at("family"), "type4");
  EXPECT_TRUE(r.at("baseline").at("passed").get<bool>()) << r.at("baseline").dump();
  const auto& c = r.at("cases");
  EXPECT_EQ(c.at("drawn_cases_per_check"), 500);
  EXPECT_EQ(c.at("constructed_cases_per_check"), 50);
  EXPECT_TRUE(c.at("steering").get<bool>());
  ASSERT_EQ(r.at("mutants").size(), 1u);
  EXPECT_EQ(r.at("mutants")[0].at("status"), "killed");
}

// A cruise leaf's profile names the halves' shapes: every other cruise shape at 1A.033 - 1A.036
// is killed (step1_solvers.hpp, solve_cruise), as is every other valid profile.
TEST(Type4Mutants, TheCruiseLeavesMeanTheirShapes) {
  const auto r = m::run(options("1A.03", 2000));
  std::size_t shape_mutants = 0;
  for (const auto& x : r.at("mutants")) {
    if (x.at("mutation") != "profile" || x.at("status") == "invalid") continue;
    EXPECT_EQ(x.at("status"), "killed") << x.dump();
    shape_mutants += x.at("description").get<std::string>().find("Zero") != std::string::npos &&
                     x.at("id").get<std::string>().find("Zero") != std::string::npos;
  }
  EXPECT_GE(shape_mutants, 12u);
}

// A failure names the nodes that decided it: the Step 1 leaves, and tree 2's leaf for a Step 2
// check (type4_checks.hpp leaves_of, type4_step2_checks.hpp check_step2_with).
TEST(Type4Mutants, AKillNamesTheLeaves) {
  const auto a = m::run(options("1A.033:profile=PosTriZeroNegTri", 2000));
  ASSERT_EQ(a.at("mutants").size(), 1u);
  EXPECT_EQ(a.at("mutants")[0].at("status"), "killed");
  EXPECT_NE(a.at("mutants")[0].at("message").get<std::string>().find("[leaves 1A.033, "), std::string::npos)
      << a.at("mutants")[0].dump();
  const auto b = m::run(options("2.110:profile=PosTriZeroNegTrap", 2000));
  ASSERT_EQ(b.at("mutants").size(), 1u);
  EXPECT_EQ(b.at("mutants")[0].at("status"), "killed");
  EXPECT_NE(b.at("mutants")[0].at("message").get<std::string>().find("[leaf 2.110; Step 1 leaves 1A."),
            std::string::npos)
      << b.at("mutants")[0].dump();
}

// A mutant that survives the common cases gets directed ones (verify/src/type4_directed.hpp):
// 1C.024 (NegTrapZeroPosTrap, the cruise at -vmax) named NegTriPosTri is reached by about a
// hundred constructed cases on 2 vmax = amax^2 / jmax, where the cruise has no length and both
// profiles agree; the search moves them off that surface until the results differ, and the
// checks kill it there. Without the search it survives.
TEST(Type4Mutants, ASurvivorOfTheCommonCasesGetsDirectedCases) {
  auto without = options("1C.024:profile=NegTriPosTri", 2000);
  without.directed_budget = 0;
  const auto a = m::run(without);
  ASSERT_EQ(a.at("mutants").size(), 1u);
  EXPECT_EQ(a.at("mutants")[0].at("status"), "survived") << a.at("mutants")[0].dump();
  EXPECT_FALSE(a.at("mutants")[0].contains("directed"));
  const auto b = m::run(options("1C.024:profile=NegTriPosTri", 2000));
  EXPECT_TRUE(b.at("baseline").at("passed").get<bool>()) << b.at("baseline").dump();
  EXPECT_EQ(b.at("directed_budget"), 20000);
  ASSERT_EQ(b.at("mutants").size(), 1u);
  const auto& x = b.at("mutants")[0];
  EXPECT_EQ(x.at("status"), "killed") << x.dump();
  ASSERT_TRUE(x.contains("directed")) << x.dump();
  EXPECT_TRUE(x.at("directed").at("killed").get<bool>());
  EXPECT_GT(x.at("directed").at("cases").get<std::uint64_t>(), 0u);
  EXPECT_GT(x.at("directed").at("largest_gap").get<double>(), 1.0);
  EXPECT_EQ(x.at("directed").at("base_failures"), 0);
}

// The search takes only cases on which the two tree sets' results differ: the unmutated trees
// against themselves give none, from witnesses that reach the node.
TEST(Type4Mutants, TheDirectedSearchTakesOnlyCasesThatDiffer) {
  const auto trees = otg::verify::Type4InterpretedTrees::from(family());
  std::vector<otg::verify::type4::Draw> witnesses;
  for (int i = 0; i < 64; ++i) {
    otg::verify::type4::Draw d{};
    d.p = 0;
    d.pt = 0.5 + 0.1 * i;
    d.v = 0.01 * i - 0.3;
    d.a = 0.02 * i - 0.6;
    d.vt = 0.2;
    d.vmax = 1.5;
    d.amax = 1.2;
    d.jmax = 2;
    witnesses.push_back(d);
  }
  otg::verify::directed::Search s;
  s.tree = 0;
  s.node = otg::gen::type4::Tree1A::root;
  s.budget = 500;
  const auto f = otg::verify::directed::search(trees, trees, s, witnesses, {});
  EXPECT_EQ(f.witnesses, 64u);
  EXPECT_GE(f.attempts, 500u);  // (a bisection step evaluates its point and the point with the target moved)
  EXPECT_LE(f.attempts, 501u);
  EXPECT_TRUE(f.step1.empty());
  EXPECT_EQ(f.largest_gap, 0.0);
}

}  // namespace
