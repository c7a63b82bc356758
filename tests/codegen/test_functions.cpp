// Family functions (family.json "functions", trees/FORMAT.md): loading, the checks of their
// declarations and calls, and their generated C++ and Graphviz forms.
#include <algorithm>

#include "otg/codegen/emit_cpp.hpp"
#include "otg/codegen/emit_dot.hpp"
#include "validation_fixture.hpp"

namespace {

using namespace otg::codegen;
using namespace otg_codegen_test;

Json family_with_functions() {
  Json f = tiny_family();
  f["functions"] = Json::parse(R"json({
    "reach_dist": { "args": ["vc"], "doc": "position change while v goes to vc at full acceleration" },
    "change_dist": { "args": ["vj", "vk"], "doc": "position change while the velocity goes from vj to vk" }
  })json");
  return f;
}

// tiny_tree() with a function call in a derived quantity, a predicate, a phase and a domain.
Json tree_with_calls(const std::string& computes = "t_min") {
  Json t = tiny_tree(computes);
  t["derived"][0]["expr"] = "reach_dist(vt)";
  t["nodes"][0]["if"] = "v > min(vmax, change_dist(v, vt))";
  t["nodes"][0]["then"]["actions"][0]["phase"]["duration"] = "(v - vmax) / amax + 0 * reach_dist(-vt)";
  t["nodes"][1]["domain"][0] = "change_dist(v, vt + 1) <= vmax";
  return t;
}

TEST_F(Validation, FamilyWithFunctionsLoads) {
  Diagnostics d;
  Family f = load(tree_with_calls(), family_with_functions(), d);
  EXPECT_TRUE(d.empty()) << all(d);
  ASSERT_EQ(f.functions.size(), 2u);
  EXPECT_EQ(f.functions[0].name, "reach_dist");
  EXPECT_EQ(f.functions[0].args, std::vector<std::string>{"vc"});
  EXPECT_EQ(f.functions[1].name, "change_dist");
  EXPECT_EQ(f.functions[1].arity(), 2);
  EXPECT_EQ(f.functions[1].doc, "position change while the velocity goes from vj to vk");
  ASSERT_NE(f.find_function("change_dist"), nullptr);
  EXPECT_EQ(f.find_function("sqrt"), nullptr);
}

TEST_F(Validation, FunctionsInStep1AndStep2Trees) {
  for (const char* kind : {"t_min", "t_begin", "t_end", "profile"}) {
    Json t = tree_with_calls(kind);
    if (std::string(kind) == "profile") t["nodes"][0]["if"] = "t > reach_dist(vt)";
    Diagnostics d = check(t, family_with_functions());
    EXPECT_TRUE(d.empty()) << kind << ":\n" << all(d);
  }
}

TEST_F(Validation, CallOfUndeclaredFunctionListsTheFunctions) {
  Json t = tiny_tree();
  t["nodes"][0]["if"] = "v > reach(vt)";
  expect_message(check(t, family_with_functions()), "X.json", "node X.001",
                 "if 'v > reach(vt)': unknown function 'reach' (column 5); the functions are sqrt, abs, min, max; "
                 "the family's functions are reach_dist(vc), change_dist(vj, vk)");
  // without family functions: the built-ins only
  expect_message(check(t), "X.json", "node X.001", "unknown function 'reach' (column 5); the functions are sqrt, abs, min, max");
  // a family's functions are not available to another family
  Json u = tiny_tree();
  u["derived"][0]["expr"] = "reach_dist(vt)";
  expect_message(check(u), "X.json", "field derived.d", "unknown function 'reach_dist' (column 1)");
}

TEST_F(Validation, CallWithWrongNumberOfArguments) {
  Json t = tiny_tree();
  t["nodes"][0]["if"] = "v > change_dist(vt)";
  expect_message(check(t, family_with_functions()), "X.json", "node X.001",
                 "if 'v > change_dist(vt)': function 'change_dist' takes 2 arguments (change_dist(vj, vk)), got 1 (column 5)");
  Json d = tiny_tree();
  d["derived"][0]["expr"] = "2 * reach_dist(v, vt)";
  expect_message(check(d, family_with_functions()), "X.json", "field derived.d",
                 "function 'reach_dist' takes 1 argument (reach_dist(vc)), got 2 (column 5)");
  Json a = tiny_tree();
  a["nodes"][0]["then"]["actions"][0]["phase"]["u"] = "-reach_dist()";
  expect_message(check(a, family_with_functions()), "X.json", "node X.001",
                 "edge 'then' action 1 phase u '-reach_dist()': function 'reach_dist' takes 1 argument");
  Json l = tiny_tree();
  l["nodes"][1]["domain"][1] = "pt - p >= change_dist(v, vt, p)";
  expect_message(check(l, family_with_functions()), "X.json", "node X.002", "domain[1] 'pt - p >= change_dist(v, vt, p)': "
                 "function 'change_dist' takes 2 arguments (change_dist(vj, vk)), got 3 (column 11)");
}

TEST_F(Validation, FunctionNameWithoutCall) {
  Json t = tiny_tree();
  t["nodes"][0]["if"] = "v > reach_dist";
  expect_message(check(t, family_with_functions()), "X.json", "node X.001",
                 "unknown variable or derived quantity 'reach_dist' (column 5); 'reach_dist' is a function, call it with (...)");
}

TEST_F(Validation, FunctionNameCollisions) {
  Json f = family_with_functions();
  f["functions"]["vt"] = Json::parse(R"json({ "args": ["x"], "doc": "clashes with a variable" })json");
  f["functions"]["sqrt"] = Json::parse(R"json({ "args": ["x"], "doc": "clashes with a built-in" })json");
  Diagnostics d = check(tiny_tree(), f);
  expect_message(d, "family.json", "field functions", "function 'vt': the name is a variable of the family");
  expect_message(d, "family.json", "field functions",
                 "function 'sqrt': the name is a built-in function (sqrt, abs, min, max)");
  // another function: only a repeated key can declare a name twice
  std::string text = family_with_functions().dump(2);
  std::size_t at = text.find("\"change_dist\"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"reach_dist\": { \"args\": [\"x\", \"y\"], \"doc\": \"again\" },\n    ");
  expect_message(check_family_text(tiny_tree(), text), "family.json", "field functions",
                 "'reach_dist' appears twice in 'functions'");
  // a derived quantity named like a family function
  Json t = tiny_tree();
  t["derived"][0]["name"] = "reach_dist";
  t["nodes"][1]["domain"][1] = "pt - p >= 0";
  expect_message(check(t, family_with_functions()), "X.json", "field derived.reach_dist", "the name clashes with a function");
}

TEST_F(Validation, MalformedFunctionDeclarations) {
  Json f = family_with_functions();
  f["functions"]["Reach"] = Json::parse(R"json({ "args": ["x"], "doc": "upper case" })json");
  f["functions"]["no_args"] = Json::parse(R"json({ "args": [], "doc": "no arguments" })json");
  f["functions"]["bad_arg"] = Json::parse(R"json({ "args": ["x y", "z", "z"], "doc": "bad argument names" })json");
  f["functions"]["no_doc"] = Json::parse(R"json({ "args": ["x"], "doc": "" })json");
  f["functions"]["missing"] = Json::parse(R"json({ "args": ["x"] })json");
  f["functions"]["typo"] = Json::parse(R"json({ "args": ["x"], "doc": "d", "arity": 1 })json");
  f["functions"]["not_strings"] = Json::parse(R"json({ "args": [1], "doc": "d" })json");
  Diagnostics d = check(tiny_tree(), f);
  const std::string file = "family.json", field = "field functions";
  expect_message(d, file, field, "function 'Reach': the name must match [a-z][a-z0-9_]*");
  expect_message(d, file, field, "function 'no_args': 'args' must name at least one argument");
  expect_message(d, file, field, "function 'bad_arg': argument name 'x y' is not an identifier");
  expect_message(d, file, field, "function 'bad_arg': argument 'z' is listed twice");
  expect_message(d, file, field, "function 'no_doc': 'doc' must not be empty");
  expect_message(d, file, field, "function 'missing': missing field 'doc'");
  expect_message(d, file, field, "unknown field 'arity' in function 'typo'");
  expect_message(d, file, field, "function 'not_strings': field 'args' must contain only strings");
  Json g = tiny_family();
  g["functions"] = Json::array({"reach_dist"});
  expect_message(check(tiny_tree(), g), file, field, "must be an object");
}

TEST_F(Validation, GeneratedCodeCallsTheContext) {
  Diagnostics d;
  Family f = load(tree_with_calls(), family_with_functions(), d);
  ASSERT_TRUE(d.empty()) << all(d);
  std::vector<GeneratedFile> files = generate_headers(f);
  auto tree = std::find_if(files.begin(), files.end(), [](const GeneratedFile& g) { return g.path == "tiny/tree_x.hpp"; });
  ASSERT_NE(tree, files.end());
  const std::string& h = tree->content;
  EXPECT_NE(h.find("    return T(c.reach_dist(T(c.vt)));\n"), std::string::npos) << h;  // derived d
  EXPECT_NE(h.find("if (T(c.v) > T(otg::fn::min<T>(c.vmax, c.change_dist(T(c.v), T(c.vt))))) {"), std::string::npos) << h;
  EXPECT_NE(h.find("c.reach_dist(T(-c.vt))"), std::string::npos) << h;
  EXPECT_NE(h.find("otg::holds_within<T>(T(c.change_dist(T(c.v), T(c.vt + T(1)))), T(c.vmax), true, tol)"),
            std::string::npos)
      << h;
  // the tables keep the expressions as written
  EXPECT_NE(h.find("\"v > min(vmax, change_dist(v, vt))\""), std::string::npos);

  std::string dot = to_dot(f.trees[0], f);
  EXPECT_NE(dot.find("X.001\\nv > min(vmax, change_dist(v, vt))"), std::string::npos) << dot;
  EXPECT_NE(dot.find("duration: (v - vmax) / amax + 0 * reach_dist(-vt)"), std::string::npos) << dot;
}

TEST(CppExpression, FamilyFunctionCall) {
  Tree tree;
  tree.derived.push_back({"d", "v", "", parse_expression("v")});
  auto cpp = [&](std::string_view s) { return cpp_expression(parse_expression(s), tree); };
  EXPECT_EQ(cpp("reach_dist(vt)"), "c.reach_dist(T(c.vt))");
  EXPECT_EQ(cpp("change_dist(d, 2)"), "c.change_dist(T(derived_d(c)), T(2))");
  EXPECT_EQ(cpp("change_dist(v - vt, abs(v))"), "c.change_dist(T(c.v - c.vt), T(otg::fn::abs<T>(c.v)))");
  EXPECT_EQ(cpp("sqrt(reach_dist(v))"), "otg::fn::sqrt<T>(c.reach_dist(T(c.v)))");
  EXPECT_EQ(cpp("-reach_dist(v)"), "T(-c.reach_dist(T(c.v)))");
}

}  // namespace
