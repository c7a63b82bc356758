#include "otg/codegen/functions.hpp"

#include <algorithm>
#include <set>

namespace otg::codegen {
namespace {

bool is_function_name(const std::string& s) {
  return !s.empty() && s[0] >= 'a' && s[0] <= 'z' &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

std::string signature(const FamilyFunction& f) {
  std::string s = f.name + "(";
  for (std::size_t i = 0; i < f.args.size(); ++i) s += (i ? ", " : "") + f.args[i];
  return s + ")";
}

std::string arguments(int n) { return std::to_string(n) + (n == 1 ? " argument" : " arguments"); }

}  // namespace

void check_family_functions(const Family& family, Diagnostics& diags) {
  auto error = [&](const std::string& problem) { diags.push_back({family.file, "field functions", problem}); };
  std::set<std::string> seen;
  for (const FamilyFunction& f : family.functions) {
    std::string what = "function '" + f.name + "'";
    if (!is_function_name(f.name)) error(what + ": the name must match [a-z][a-z0-9_]*");
    else if (function_arity(f.name)) error(what + ": the name is a built-in function (sqrt, abs, min, max)");
    else if (family.has_variable(f.name)) error(what + ": the name is a variable of the family");
    if (!seen.insert(f.name).second) error(what + ": declared twice");
    if (f.args.empty()) error(what + ": 'args' must name at least one argument");
    std::set<std::string> args;
    for (const std::string& a : f.args) {
      if (!is_identifier(a)) error(what + ": argument name '" + a + "' is not an identifier");
      else if (!args.insert(a).second) error(what + ": argument '" + a + "' is listed twice");
    }
    if (f.doc.empty()) error(what + ": 'doc' must not be empty");
  }
}

bool is_function(const Family& family, const std::string& name) {
  return function_arity(name).has_value() || family.find_function(name) != nullptr;
}

std::string call_problem(const Expr& call, const Family& family) {
  if (function_arity(call.name)) return "";
  const FamilyFunction* f = family.find_function(call.name);
  if (!f) return "unknown function '" + call.name + "'";
  int given = static_cast<int>(call.args.size());
  if (given == f->arity()) return "";
  return "function '" + f->name + "' takes " + arguments(f->arity()) + " (" + signature(*f) + "), got " +
         std::to_string(given);
}

std::string known_functions_text(const Family& family) {
  std::string s = "sqrt, abs, min, max";
  if (family.functions.empty()) return s;
  s += "; the family's functions are ";
  for (std::size_t i = 0; i < family.functions.size(); ++i) s += (i ? ", " : "") + signature(family.functions[i]);
  return s;
}

}  // namespace otg::codegen
