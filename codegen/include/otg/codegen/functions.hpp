// The functions an expression may call (trees/FORMAT.md, "Expressions and predicates"): the
// built-ins (sqrt, abs, min, max; see function_arity() in expr.hpp) and the family's functions,
// which the family's runtime context implements (family.json "functions").
#pragma once

#include <string>

#include "otg/codegen/diagnostic.hpp"
#include "otg/codegen/expr.hpp"
#include "otg/codegen/model.hpp"

namespace otg::codegen {

// Checks the family's function declarations: names [a-z][a-z0-9_]* that are not a variable, a
// built-in or another function; non-empty args of identifiers; a non-empty doc.
void check_family_functions(const Family& family, Diagnostics& diags);

// True for a built-in function or one of the family's functions.
bool is_function(const Family& family, const std::string& name);

// The problem with a call node (ExprKind::call) of an expression in this family, or "" when the
// name is known and the number of arguments matches. Built-in arities are checked by the parser.
std::string call_problem(const Expr& call, const Family& family);

// "sqrt, abs, min, max", followed by "; the family's functions are f(x), g(x, y)" when it has any.
std::string known_functions_text(const Family& family);

}  // namespace otg::codegen
