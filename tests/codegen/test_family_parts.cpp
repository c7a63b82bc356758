// The family's shared parts (trees/FORMAT.md, "Family parts"): derived quantities and a prelude
// declared once in family.json, expanded by the loader into every tree, emitted once
// (FamilyDerived), and their problems reported once, with family.json and the prelude's own ids.
#include "validation_fixture.hpp"

#include "otg/codegen/emit_cpp.hpp"

namespace {

using namespace otg::codegen;
using namespace otg_codegen_test;

// tiny_family() with a family quantity and a one-node prelude that mirrors a negative velocity.
Json family_with_parts() {
  Json f = tiny_family();
  f["derived"] = Json::parse(R"json([ { "name": "dist", "expr": "pt - p", "doc": "to the target" } ])json");
  f["prelude"] = Json::parse(R"json({
    "doc": "mirror a negative velocity", "root": "001",
    "nodes": [ { "id": "001", "doc": "moving down", "if": "v < 0",
                 "then": { "actions": ["negate"], "to": "$root" }, "else": { "to": "$root" } } ]
  })json");
  return f;
}

// tiny_tree() with its nodes numbered after the prelude's (X.010 - X.012), using the family's
// quantity in a domain.
Json tree_using_parts() {
  std::string text = tiny_tree().dump();
  for (const char* n : {"1", "2", "3"})
    for (std::size_t at; (at = text.find(std::string("X.00") + n)) != std::string::npos;)
      text.replace(at, 5, std::string("X.01") + std::to_string(std::stoi(n) - 1));
  Json t = Json::parse(text);
  t["nodes"][1]["domain"][1] = "dist >= d";
  return t;
}

class FamilyParts : public Validation {};

TEST_F(FamilyParts, ThePreludeAndTheQuantitiesAreExpandedIntoTheTree) {
  Diagnostics d;
  const Family f = load(tree_using_parts(), family_with_parts(), d);
  ASSERT_TRUE(d.empty()) << all(d);
  const Tree& t = f.trees.at(0);
  ASSERT_EQ(t.nodes.size(), 4u);
  EXPECT_EQ(t.nodes[0].id, "X.001");
  EXPECT_EQ(t.nodes[0].origin, "001");
  EXPECT_EQ(t.nodes[0].then_edge.to, "X.010") << "the prelude's $root edge goes to the file's root";
  EXPECT_EQ(t.nodes[0].else_edge.to, "X.010");
  EXPECT_TRUE(t.nodes[1].origin.empty());
  EXPECT_EQ(t.root, "X.001");
  EXPECT_EQ(t.root_index, 0);
  EXPECT_EQ(t.body_root, "X.010");
  ASSERT_EQ(t.derived.size(), 2u);
  EXPECT_EQ(t.derived[0].name, "dist");
  EXPECT_TRUE(t.derived[0].from_family);
  EXPECT_FALSE(t.derived[1].from_family);
}

TEST_F(FamilyParts, TheQuantitiesAreEmittedOnceAsTheTreesBase) {
  Diagnostics d;
  const Family f = load(tree_using_parts(), family_with_parts(), d);
  ASSERT_TRUE(d.empty()) << all(d);
  const auto files = generate_headers(f);
  ASSERT_EQ(files.size(), 3u);
  const std::string& profiles = files[0].content;
  const std::string& tree = files[1].content;
  EXPECT_NE(profiles.find("struct FamilyDerived {"), std::string::npos);
  EXPECT_NE(profiles.find("derived_dist(const Ctx& c)"), std::string::npos);
  EXPECT_NE(tree.find("struct TreeX : FamilyDerived {"), std::string::npos);
  EXPECT_EQ(tree.find("derived_dist(const Ctx& c)"), std::string::npos) << "emitted again in the tree";
  EXPECT_NE(tree.find("derived_dist(c)"), std::string::npos);  // a domain: the value
  // evaluate(): memoized per state, the memo renewed after every action (a new state)
  EXPECT_NE(tree.find("m{FamilyDerived::memo_for(c, family_local), {}};"), std::string::npos);
  EXPECT_NE(profiles.find("derived_dist(const Ctx& c, M& m)"), std::string::npos);
  EXPECT_NE(tree.find("      c.negate();\n      m.family = FamilyDerived::memo_for(c, family_local);\n      m.own.clear();\n"),
            std::string::npos);
  EXPECT_NE(tree.find(" with the prelude and derived quantities of family.json (sha256 " + f.sha256 + ")"),
            std::string::npos)
      << tree.substr(0, 300);
}

TEST_F(FamilyParts, ATreeMustNotDeclareAFamilyQuantityAgain) {
  Json t = tree_using_parts();
  t["derived"].push_back(Json::parse(R"json({ "name": "dist", "expr": "p - pt" })json"));
  const Diagnostics d = check(t, family_with_parts());
  expect_message(d, "X.json", "field derived.dist", "'dist' is a derived quantity of the family (family.json, \"derived\")");
  EXPECT_EQ(d.size(), 1u) << all(d);
}

TEST_F(FamilyParts, AProblemOfAFamilyQuantityIsReportedOnceWithFamilyJson) {
  Json f = family_with_parts();
  f["derived"][0]["expr"] = "pt - q";
  f["trees"] = Json::array({"X.json", "Y.json"});
  Json y = tree_using_parts();
  std::string text = y.dump();
  for (std::size_t at; (at = text.find("X.0")) != std::string::npos;) text[at] = 'Y';
  y = Json::parse(text);
  y["tree"] = "Y";
  write(dir_ / "Y.json", y);
  Diagnostics d;
  load(tree_using_parts(), f, d);
  expect_message(d, "family.json", "field derived.dist", "unknown variable or derived quantity 'q'");
  std::size_t n = 0;
  for (const Diagnostic& x : d) n += x.problem.find("'q'") != std::string::npos;
  EXPECT_EQ(n, 1u) << all(d);
}

TEST_F(FamilyParts, AProblemOfThePreludeIsReportedOnceWithFamilyJson) {
  Json f = family_with_parts();
  f["prelude"]["nodes"][0]["if"] = "v < vmx";
  f["trees"] = Json::array({"X.json", "Y.json"});
  std::string text = tree_using_parts().dump();
  for (std::size_t at; (at = text.find("X.0")) != std::string::npos;) text[at] = 'Y';
  Json y = Json::parse(text);
  y["tree"] = "Y";
  write(dir_ / "Y.json", y);
  Diagnostics d;
  load(tree_using_parts(), f, d);
  expect_message(d, "family.json", "prelude node 001", "unknown variable or derived quantity 'vmx'");
  EXPECT_EQ(d.size(), 1u) << all(d);
}

TEST_F(FamilyParts, APreludeEdgeGoesToAPreludeNodeOrToTheRoot) {
  Json f = family_with_parts();
  f["prelude"]["nodes"][0]["else"]["to"] = "$roots";
  expect_message(check(tree_using_parts(), f), "family.json", "prelude node 001",
                 "edge goes to '$roots', which is neither a prelude node nor '$root' (the tree's root); did you mean '$root'?");
  f = family_with_parts();
  f["prelude"]["root"] = "002";
  expect_message(check(tree_using_parts(), f), "family.json", "field prelude", "field 'root': '002' is not a prelude node");
}

TEST_F(FamilyParts, APreludeNodeIsADecisionWithAThreeDigitId) {
  Json f = family_with_parts();
  f["prelude"]["nodes"][0]["id"] = "X.001";
  expect_message(check(tree_using_parts(), f), "family.json", "prelude node X.001", "a prelude node's id has three digits");
  f = family_with_parts();
  f["prelude"]["nodes"][0] = Json::parse(R"json({ "id": "001", "doc": "", "leaf": ["PosNeg"], "domain": [] })json");
  expect_message(check(tree_using_parts(), f), "family.json", "prelude node 001", "a prelude node is a decision");
}

TEST_F(FamilyParts, ATreesOwnNodeMustNotTakeAPreludeNumber) {
  expect_message(check(tiny_tree(), family_with_parts()), "X.json", "node X.001",
                 "id X.001 is the prelude's node 001 in this tree");
}

TEST_F(FamilyParts, TheTreesRootIsWhereThePreludeGoesOn) {
  Json t = tree_using_parts();
  t["root"] = "X.011x";
  expect_message(check(t, family_with_parts()), "X.json", "field root",
                 "unknown node 'X.011x'; did you mean 'X.011'? (the family's prelude goes on to it)");
}

}  // namespace
