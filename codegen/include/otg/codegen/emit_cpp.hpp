// C++ headers for a validated family (the contract is in runtime/include/otg/tree_support.hpp):
// <family>/profiles.hpp, <family>/tree_<name>.hpp per tree and <family>/trees.hpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "otg/codegen/generated_file.hpp"
#include "otg/codegen/model.hpp"

namespace otg::codegen {

std::vector<GeneratedFile> generate_headers(const Family& family);

std::string struct_name(const Tree& tree);       // "Tree1A"
std::string header_file_name(const Tree& tree);  // "tree_1a.hpp"

// C++ expression over a context `c` and scalar type `T`, fully parenthesized and safe for
// expression-template scalar types. Variables are `c.<name>`, derived quantities
// `derived_<name>(<derived_args>)` (`(c)`, evaluated; `(c, m)` in evaluate(), memoized per state),
// built-in functions otg::fn::<name><T>(...), and a call of any other function (a family function,
// validated before) is the context's member call `c.<name>(T(arg), ...)`.
std::string cpp_expression(const Expr& e, const Tree& tree, const std::string& derived_args = "c");

// s converted to T: s itself when it already is "T(...)", else "T(s)".
std::string as_scalar(const std::string& s);

// Double-quoted C++ string literal.
std::string cpp_string_literal(std::string_view s);

}  // namespace otg::codegen
