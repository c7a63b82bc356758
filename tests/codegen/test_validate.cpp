// One test per validation error. Each builds a tiny family in a temporary directory, breaks one
// thing and asserts that a message names the file and the node (or field) and the problem.
// (Family functions: test_functions.cpp.)
#include "validation_fixture.hpp"

namespace {

using namespace otg::codegen;
using namespace otg_codegen_test;

TEST_F(Validation, TinyFamilyIsValid) {
  Diagnostics d = check(tiny_tree());
  EXPECT_TRUE(d.empty()) << all(d);
}

TEST_F(Validation, UnknownEdgeTarget) {
  Json t = tiny_tree();
  t["nodes"][0]["then"]["to"] = "X.099";
  expect_message(check(t), "X.json", "node X.001", "edge 'then' goes to unknown node 'X.099'");
  // a typo of a node id is named (one edit in a third of the name), another id is not
  const Diagnostics far = check(t);
  EXPECT_EQ(all(far).find("did you mean"), std::string::npos) << all(far);
  t["nodes"][0]["then"]["to"] = "X.02";
  expect_message(check(t), "X.json", "node X.001", "edge 'then' goes to unknown node 'X.02'; did you mean 'X.002'?");
}

TEST_F(Validation, UnknownVariable) {
  Json t = tiny_tree();
  t["nodes"][0]["if"] = "v > vmx";
  expect_message(check(t), "X.json", "node X.001",
                 "unknown variable or derived quantity 'vmx' (column 5); did you mean 'vmax'?");
}

TEST_F(Validation, UnknownDerived) {
  Json t = tiny_tree();
  t["nodes"][1]["domain"][1] = "pt - p >= d_stop";
  expect_message(check(t), "X.json", "node X.002", "unknown variable or derived quantity 'd_stop'");
  t["derived"][0]["name"] = "d_brake";
  t["nodes"][1]["domain"][1] = "pt - p >= d_brak";
  expect_message(check(t), "X.json", "node X.002",
                 "unknown variable or derived quantity 'd_brak' (column 11); did you mean 'd_brake'?");
}

TEST_F(Validation, UnknownFunction) {
  Json t = tiny_tree();
  t["nodes"][0]["then"]["actions"][0]["phase"]["duration"] = "sqr(v - vmax) / amax";
  expect_message(check(t), "X.json", "node X.001", "unknown function 'sqr' (column 1); did you mean 'sqrt'?");
}

TEST_F(Validation, UnknownProfile) {
  Json t = tiny_tree();
  t["nodes"][2]["leaf"] = Json::array({"NegPos", "PosPos"});
  expect_message(check(t), "X.json", "node X.003", "unknown profile 'PosPos'");
  t["nodes"][2]["leaf"] = Json::array({"NegPos", "PosNg"});
  expect_message(check(t), "X.json", "node X.003", "unknown profile 'PosNg'; did you mean 'PosNeg'?");
}

TEST_F(Validation, Step2VariableInStep1Tree) {
  Json t = tiny_tree("t_begin");
  t["nodes"][0]["if"] = "t > 0";
  expect_message(check(t), "X.json", "node X.001", "'t' is a Step 2 variable");
  Json d = tiny_tree("t_min");
  d["derived"][0]["expr"] = "v * t";
  expect_message(check(d), "X.json", "field derived.d", "'t' is a Step 2 variable");
}

TEST_F(Validation, Step2VariableInProfileTreeIsFine) {
  Json t = tiny_tree("profile");
  t["nodes"][0]["if"] = "t > 0";
  Diagnostics d = check(t);
  EXPECT_TRUE(d.empty()) << all(d);
}

TEST_F(Validation, NoneLeafInTminTree) {
  Json t = tiny_tree("t_min");
  t["nodes"][2]["leaf"] = Json::array({"None"});
  expect_message(check(t), "X.json", "node X.003", "profile 'None' may only be a leaf of t_begin and t_end trees");
}

TEST_F(Validation, NoneLeafInProfileTree) {
  Json t = tiny_tree("profile");
  t["nodes"][2]["leaf"] = Json::array({"None"});
  expect_message(check(t), "X.json", "node X.003", "profile 'None' may only be a leaf");
}

// A profile restricted to Step 2 ("computes": ["profile"] in family.json) at a leaf of a Step 1
// tree: Step 1's solvers do not solve that shape (a leaf must mean what it says).
Json family_with_step2_only_zero() {
  Json f = tiny_family();
  for (const char* p : {"PosZeroNeg", "NegZeroPos"})
    f["profiles"][p] = Json{{"doc", "Step 2 only"}, {"computes", Json::array({"profile"})}};
  return f;
}

TEST_F(Validation, Step2OnlyProfileInAStep1Tree) {
  for (const char* kind : {"t_min", "t_begin", "t_end"}) {
    Json t = tiny_tree(kind);
    t["nodes"][2]["leaf"] = Json::array({"NegZeroPos"});
    expect_message(check(t, family_with_step2_only_zero()), "X.json", "node X.003",
                   std::string("profile 'NegZeroPos' is for trees that compute profile (family.json, its 'computes'), "
                               "this tree computes ") + kind);
  }
}

TEST_F(Validation, Step2OnlyProfileInAProfileTreeIsFine) {
  Json t = tiny_tree("profile");
  t["nodes"][2]["leaf"] = Json::array({"NegZeroPos"});
  Diagnostics d = check(t, family_with_step2_only_zero());
  EXPECT_TRUE(d.empty()) << all(d);
}

TEST_F(Validation, ProfileComputesMustAgreeWithItsMirrorAndNameKnownKinds) {
  Json f = tiny_family();
  f["profiles"]["PosZeroNeg"] = Json{{"doc", ""}, {"computes", Json::array({"profile"})}};
  expect_message(check(tiny_tree(), f), "family.json", "field profiles",
                 "profile 'PosZeroNeg' is for trees that compute profile, its mirror image 'NegZeroPos' for t_min, "
                 "t_begin, t_end, profile; they must agree");
  f["profiles"]["NegZeroPos"] = Json{{"doc", ""}, {"computes", Json::array({"profiles"})}};
  expect_message(check(tiny_tree(), f), "family.json", "profile 'NegZeroPos'",
                 "field 'computes': unknown tree kind 'profiles'; the kinds are t_min, t_begin, t_end, profile");
  f["profiles"]["NegZeroPos"] = Json{{"doc", ""}, {"computes", Json::array()}};
  expect_message(check(tiny_tree(), f), "family.json", "profile 'NegZeroPos'",
                 "field 'computes' must name at least one tree kind");
  f["profiles"]["NegZeroPos"] = 3;
  expect_message(check(tiny_tree(), f), "family.json", "field profiles",
                 "the value of 'NegZeroPos' must be a description or an object {doc, computes}, not a number");
  f["profiles"]["NegZeroPos"] = Json{{"doc", ""}, {"kinds", Json::array({"profile"})}};
  expect_message(check(tiny_tree(), f), "family.json", "profile 'NegZeroPos'", "unknown field 'kinds' in the profile");
}

TEST_F(Validation, NoneLeafInTbeginAndTendTreesIsFine) {
  for (const char* kind : {"t_begin", "t_end"}) {
    Json t = tiny_tree(kind);
    t["nodes"][2]["leaf"] = Json::array({"None"});
    Diagnostics d = check(t);
    EXPECT_TRUE(d.empty()) << kind << ":\n" << all(d);
  }
}

TEST_F(Validation, UnreachableNode) {
  Json t = tiny_tree();
  t["nodes"].push_back(Json::parse(R"json({ "id": "X.004", "doc": "orphan", "leaf": ["PosNeg"], "domain": [] })json"));
  expect_message(check(t), "X.json", "node X.004", "unreachable from the root 'X.001'");
}

TEST_F(Validation, Cycle) {
  Json t = tiny_tree();
  t["nodes"][1] = Json::parse(R"json({ "id": "X.002", "doc": "loops back", "if": "v < 0",
                                   "then": { "to": "X.001" }, "else": { "to": "X.003" } })json");
  Diagnostics d = check(t);
  bool named = false;
  for (const Diagnostic& m : d)
    named = named || ((m.subject == "node X.001" || m.subject == "node X.002") && m.problem.find("cycle") != std::string::npos);
  EXPECT_TRUE(named) << all(d);
  expect_message(d, "X.json", "node X.001", "is on a cycle: X.001 -> X.002 -> X.001");
}

TEST_F(Validation, MissingThen) {
  Json t = tiny_tree();
  t["nodes"][0].erase("then");
  expect_message(check(t), "X.json", "node X.001", "decision node has no 'then' edge");
}

TEST_F(Validation, MissingElse) {
  Json t = tiny_tree();
  t["nodes"][0].erase("else");
  expect_message(check(t), "X.json", "node X.001", "decision node has no 'else' edge");
}

TEST_F(Validation, MissingIf) {
  Json t = tiny_tree();
  t["nodes"][0].erase("if");
  expect_message(check(t), "X.json", "node X.001", "decision node has no 'if'");
}

TEST_F(Validation, MissingLeafDomain) {
  Json t = tiny_tree();
  t["nodes"][2].erase("domain");
  expect_message(check(t), "X.json", "node X.003", "leaf has no 'domain'");
}

TEST_F(Validation, NodeBothDecisionAndLeaf) {
  Json t = tiny_tree();
  t["nodes"][0]["leaf"] = Json::array({"PosNeg"});
  expect_message(check(t), "X.json", "node X.001", "both a decision");
}

TEST_F(Validation, MalformedExpression) {
  Json t = tiny_tree();
  t["nodes"][0]["if"] = "v > (vmax";
  expect_message(check(t), "X.json", "node X.001", "malformed predicate at column 10");
  Json d = tiny_tree();
  d["derived"][0]["expr"] = "v^2 / (2 * amax";
  expect_message(check(d), "X.json", "field derived.d", "malformed expression at column 16");
  Json a = tiny_tree();
  a["nodes"][0]["then"]["actions"][0]["phase"]["u"] = "-amax *";
  expect_message(check(a), "X.json", "node X.001", "edge 'then' action 1 phase u '-amax *': malformed expression at column 8");
}

TEST_F(Validation, EqualityComparison) {
  Json t = tiny_tree();
  t["nodes"][1]["domain"][0] = "v == vmax";
  expect_message(check(t), "X.json", "node X.002", "malformed predicate at column 3: '==' is not allowed");
}

TEST_F(Validation, DuplicateId) {
  Json t = tiny_tree();
  t["nodes"][2]["id"] = "X.002";
  expect_message(check(t), "X.json", "node X.002", "duplicate id");
}

TEST_F(Validation, IdNotPrefixedWithTreeName) {
  Json t = tiny_tree();
  t["nodes"][2]["id"] = "Y.003";
  t["nodes"][0]["else"]["to"] = "Y.003";
  expect_message(check(t), "X.json", "node Y.003", "id must start with the tree name 'X.'");
}

TEST_F(Validation, MalformedId) {
  Json t = tiny_tree();
  t["nodes"][2]["id"] = "X.3";
  t["nodes"][0]["else"]["to"] = "X.3";
  expect_message(check(t), "X.json", "node X.3", "id must have the form 'X.NNN'");
}

TEST_F(Validation, DerivedForwardReference) {
  Json t = tiny_tree();
  t["derived"] = Json::parse(R"json([ { "name": "a", "expr": "b + 1" }, { "name": "b", "expr": "v" } ])json");
  expect_message(check(t), "X.json", "field derived.a", "derived quantity 'b' is used before its definition");
}

TEST_F(Validation, DerivedCycle) {
  Json t = tiny_tree();
  t["derived"] = Json::parse(R"json([ { "name": "a", "expr": "b + 1" }, { "name": "b", "expr": "a * 2" } ])json");
  expect_message(check(t), "X.json", "field derived.a", "'b' is used before its definition");
  Json s = tiny_tree();
  s["derived"] = Json::parse(R"json([ { "name": "a", "expr": "a + 1" } ])json");
  expect_message(check(s), "X.json", "field derived.a", "derived quantity 'a' refers to itself");
}

TEST_F(Validation, WrongTreeFormat) {
  Json t = tiny_tree();
  t["format"] = "otg-tree/2";
  expect_message(check(t), "X.json", "field format", "expected 'otg-tree/1', got 'otg-tree/2'");
}

TEST_F(Validation, WrongFamilyFormat) {
  Json f = tiny_family();
  f["format"] = "otg-family/9";
  expect_message(check(tiny_tree(), f), "family.json", "field format", "expected 'otg-family/1'");
}

TEST_F(Validation, FamilyMismatch) {
  Json t = tiny_tree();
  t["family"] = "type9";
  expect_message(check(t), "X.json", "field family", "'type9' does not match the family 'tiny'");
}

TEST_F(Validation, TreeNameMustMatchFileName) {
  Json t = tiny_tree();
  t["tree"] = "Y";
  expect_message(check(t), "X.json", "field tree", "'Y' does not match the file name 'X.json'");
}

TEST_F(Validation, UnknownRoot) {
  Json t = tiny_tree();
  t["root"] = "X.000";
  expect_message(check(t), "X.json", "field root", "unknown node 'X.000'; did you mean 'X.001'?");
}

TEST_F(Validation, UnknownField) {
  Json t = tiny_tree();
  t["nodes"][0]["than"] = t["nodes"][0]["then"];
  expect_message(check(t), "X.json", "node X.001", "unknown field 'than'");
}

TEST_F(Validation, ProfilesNotClosedUnderMirror) {
  Json f = tiny_family();
  f["profiles"].erase("NegZeroPos");
  expect_message(check(tiny_tree(), f), "family.json", "field profiles",
                 "profile 'PosZeroNeg' has no mirror image 'NegZeroPos'");
}

TEST_F(Validation, UnknownStep2Variable) {
  Json f = tiny_family();
  f["step2_variables"] = Json::array({"tau"});
  expect_message(check(tiny_tree(), f), "family.json", "field step2_variables", "'tau' is not one of");
}

TEST_F(Validation, InvalidJson) {
  std::ofstream(dir_ / "family.json") << tiny_family().dump();
  std::ofstream(dir_ / "X.json") << "{ \"format\": ";
  Diagnostics d;
  load_checked_family(dir_, dir_, d);
  ASSERT_EQ(d.size(), 1u) << all(d);
  EXPECT_EQ(d[0].file, "X.json");
  EXPECT_NE(d[0].problem.find("invalid JSON"), std::string::npos);
}

TEST_F(Validation, RepeatedKey) {
  Json t = tiny_tree();
  write(dir_ / "family.json", tiny_family());
  std::string text = t.dump(2);
  std::size_t at = text.find("\"if\": \"v > vmax\"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"if\": \"v < vmax\", ");
  std::ofstream(dir_ / "X.json", std::ios::binary) << text;
  Diagnostics d;
  load_checked_family(dir_, dir_, d);
  expect_message(d, "X.json", "field nodes", "'if' appears twice in 'nodes' (a JSON object must not repeat a key)");
  std::ofstream(dir_ / "X.json", std::ios::binary) << "{ \"doc\": \"a\", " << t.dump().substr(1);
  Diagnostics top;
  load_checked_family(dir_, dir_, top);
  ASSERT_EQ(top.size(), 1u) << all(top);
  EXPECT_EQ(top[0].to_string(), "X.json: field 'doc' appears twice");
}

TEST_F(Validation, ReportsAllErrors) {
  Json t = tiny_tree();
  t["nodes"][0]["if"] = "v == vmax";
  t["nodes"][1]["leaf"] = Json::array({"Nope"});
  t["nodes"][2]["domain"] = Json::array({"q > 0"});
  Diagnostics d = check(t);
  EXPECT_EQ(d.size(), 3u) << all(d);
  expect_message(d, "X.json", "node X.001", "'=='");
  expect_message(d, "X.json", "node X.002", "unknown profile 'Nope'");
  expect_message(d, "X.json", "node X.003", "'q'");
}

}  // namespace
