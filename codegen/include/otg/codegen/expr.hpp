// Expressions and predicates of the tree format (trees/FORMAT.md, "Expressions and predicates"):
// tokenizer + recursive-descent parser producing a small AST. Errors carry a 1-based column.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace otg::codegen {

// Exact value of a numeric literal, reduced (den > 0, gcd(num, den) == 1).
struct Rational {
  std::uint64_t num = 0;
  std::uint64_t den = 1;
};

enum class ExprKind {
  number,   // value
  name,     // variable or derived quantity: name
  negate,   // unary minus: args[0]
  binary,   // op in + - * /: args[0] op args[1]
  power,    // args[0] ^ exponent (2..4)
  call,     // name(args...)
};

struct Expr {
  ExprKind kind = ExprKind::number;
  int column = 0;          // 1-based column where the expression starts
  Rational value;          // number
  std::string name;        // name, call
  char op = 0;             // binary
  int exponent = 0;        // power
  std::vector<Expr> args;  // negate, binary, power, call
};

enum class CompareOp { less, less_equal, greater, greater_equal };

struct Predicate {
  Expr lhs;
  CompareOp op = CompareOp::less;
  Expr rhs;
};

// Thrown by the parser. what() is "column N: <problem>".
class ParseError : public std::runtime_error {
 public:
  ParseError(int column, const std::string& problem);
  int column() const noexcept { return column_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  int column_;
  std::string problem_;
};

// Parse an expression (no comparison) or a predicate (EXPR OP EXPR). Throw ParseError.
// Calls of known functions are arity-checked; unknown function names are kept in the AST (the
// validator reports them, as it does unknown names).
Expr parse_expression(std::string_view text);
Predicate parse_predicate(std::string_view text);

// True for an identifier of the expression language: [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(std::string_view s) noexcept;

// Number of arguments of a built-in function (sqrt, abs, min, max), or nullopt if unknown.
std::optional<int> function_arity(std::string_view name);

const char* compare_op_text(CompareOp op) noexcept;
// True for < and <= (the predicate holds when lhs is the smaller side).
bool is_less(CompareOp op) noexcept;

// Fully parenthesized canonical text, e.g. "(a + (b * c))"; used by tests and diagnostics.
std::string to_text(const Expr& e);
std::string to_text(const Rational& r);

// Visit every name and call node of the expression (pre-order).
template <class F>
void for_each_reference(const Expr& e, F&& f) {
  if (e.kind == ExprKind::name || e.kind == ExprKind::call) f(e);
  for (const Expr& a : e.args) for_each_reference(a, f);
}

}  // namespace otg::codegen
