// Expression and predicate parser, and the C++ rendering of expressions.
#include <gtest/gtest.h>

#include "otg/codegen/emit_cpp.hpp"
#include "otg/codegen/expr.hpp"

namespace {

using namespace otg::codegen;

std::string parsed(std::string_view s) { return to_text(parse_expression(s)); }

// Column and problem of the ParseError thrown by f, or {-1, ""} when none is thrown.
template <class F>
std::pair<int, std::string> parse_error(F&& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return {e.column(), e.problem()};
  }
  return {-1, ""};
}

std::pair<int, std::string> expr_error(std::string_view s) {
  return parse_error([&] { parse_expression(s); });
}
std::pair<int, std::string> pred_error(std::string_view s) {
  return parse_error([&] { parse_predicate(s); });
}

TEST(ExprParser, Precedence) {
  EXPECT_EQ(parsed("a + b * c"), "(a + (b * c))");
  EXPECT_EQ(parsed("a * b + c"), "((a * b) + c)");
  EXPECT_EQ(parsed("a - b - c"), "((a - b) - c)");
  EXPECT_EQ(parsed("a / b * c"), "((a / b) * c)");
  EXPECT_EQ(parsed("(a + b) * c"), "((a + b) * c)");
  EXPECT_EQ(parsed("a * b^2"), "(a * (b^2))");
  EXPECT_EQ(parsed("(a + b)^3 / 2"), "(((a + b)^3) / 2)");
  EXPECT_EQ(parsed("abs(vt - v) * (vt + v) / (2 * amax)"), "((abs((vt - v)) * (vt + v)) / (2 * amax))");
}

TEST(ExprParser, UnaryMinus) {
  EXPECT_EQ(parsed("-a"), "(-a)");
  EXPECT_EQ(parsed("-a^2"), "(-(a^2))");  // '^' binds tighter than unary minus
  EXPECT_EQ(parsed("-a * b"), "((-a) * b)");
  EXPECT_EQ(parsed("a - -b"), "(a - (-b))");
  EXPECT_EQ(parsed("2 * -x"), "(2 * (-x))");
  EXPECT_EQ(parsed("--x"), "(-(-x))");
  EXPECT_EQ(parsed("(-vmax - v) / amax"), "(((-vmax) - v) / amax)");
}

TEST(ExprParser, PowerNeedsIntegerLiteral2To4) {
  EXPECT_EQ(parsed("x^2"), "(x^2)");
  EXPECT_EQ(parsed("x^3"), "(x^3)");
  EXPECT_EQ(parsed("x^4"), "(x^4)");
  EXPECT_EQ(expr_error("x^5").first, 3);
  EXPECT_EQ(expr_error("x^1").first, 3);
  EXPECT_EQ(expr_error("x^2.0").first, 3);
  EXPECT_EQ(expr_error("x^y").first, 3);
  EXPECT_EQ(expr_error("x ^ -2").first, 5);
  EXPECT_EQ(expr_error("x^2^2").first, 4);
  EXPECT_NE(expr_error("x^5").second.find("2, 3 or 4"), std::string::npos);
}

TEST(ExprParser, NumbersAreExactRationals) {
  auto value = [](std::string_view s) { return to_text(parse_expression(s).value); };
  EXPECT_EQ(value("3"), "3");
  EXPECT_EQ(value("0.5"), "1/2");
  EXPECT_EQ(value("2.50"), "5/2");
  EXPECT_EQ(value("0.1"), "1/10");
  EXPECT_EQ(value("1e-3"), "1/1000");
  EXPECT_EQ(value("1e3"), "1000");
  EXPECT_EQ(value("2.5E+1"), "25");
  EXPECT_EQ(value("0.000"), "0");
  EXPECT_EQ(expr_error("1e").first, 1);
  EXPECT_EQ(expr_error("123456789012345678901234567890").first, 1);
}

TEST(ExprParser, FunctionsAndArity) {
  EXPECT_EQ(parsed("sqrt(x)"), "sqrt(x)");
  EXPECT_EQ(parsed("min(a, b + 1)"), "min(a, (b + 1))");
  EXPECT_EQ(parsed("max(abs(a), -b)"), "max(abs(a), (-b))");
  auto e = expr_error("2 * sqrt(a, b)");
  EXPECT_EQ(e.first, 5);
  EXPECT_NE(e.second.find("'sqrt' takes 1 argument, got 2"), std::string::npos);
  EXPECT_EQ(expr_error("max(a)").first, 1);
  EXPECT_EQ(expr_error("abs()").first, 1);
  EXPECT_EQ(expr_error("min(a, b, c)").first, 1);
  // Unknown functions parse; the validator reports them.
  EXPECT_EQ(parsed("foo(a)"), "foo(a)");
}

TEST(ExprParser, ErrorsCarryTheColumn) {
  EXPECT_EQ(expr_error(""), (std::pair<int, std::string>{1, "empty expression"}));
  EXPECT_EQ(expr_error("a + ").first, 5);
  EXPECT_EQ(expr_error("a + * b").first, 5);
  EXPECT_EQ(expr_error("a $ b").first, 3);
  EXPECT_EQ(expr_error("(a + b").first, 7);
  EXPECT_EQ(expr_error("a b").first, 3);
  EXPECT_EQ(expr_error("min(a b)").first, 7);
  EXPECT_EQ(expr_error("a < b").first, 3);  // comparison only in predicates
  EXPECT_EQ(expr_error("a)").first, 2);
}

TEST(PredicateParser, ComparisonOperators) {
  Predicate p = parse_predicate("pt - p >= d_direct");
  EXPECT_EQ(p.op, CompareOp::greater_equal);
  EXPECT_EQ(to_text(p.lhs), "(pt - p)");
  EXPECT_EQ(to_text(p.rhs), "d_direct");
  EXPECT_EQ(parse_predicate("a<b").op, CompareOp::less);
  EXPECT_EQ(parse_predicate("a <= b").op, CompareOp::less_equal);
  EXPECT_EQ(parse_predicate("a > -b").op, CompareOp::greater);
  EXPECT_TRUE(is_less(CompareOp::less_equal));
  EXPECT_FALSE(is_less(CompareOp::greater));
}

TEST(PredicateParser, Errors) {
  auto eq = pred_error("v == vmax");
  EXPECT_EQ(eq.first, 3);
  EXPECT_NE(eq.second.find("'==' is not allowed"), std::string::npos);
  EXPECT_EQ(pred_error("v != vmax").first, 3);
  EXPECT_EQ(pred_error("v = vmax").first, 3);
  EXPECT_EQ(pred_error("a < b < c").first, 7);
  EXPECT_EQ(pred_error("a + b").first, 6);
  EXPECT_EQ(pred_error("a <").first, 4);
}

TEST(CppExpression, Rendering) {
  Tree tree;
  tree.derived.push_back({"d", "v", "", parse_expression("v")});
  auto cpp = [&](std::string_view s) { return cpp_expression(parse_expression(s), tree); };
  EXPECT_EQ(cpp("x"), "c.x");
  EXPECT_EQ(cpp("d"), "derived_d(c)");
  EXPECT_EQ(cpp("3"), "T(3)");
  EXPECT_EQ(cpp("0.5"), "(T(1) / T(2))");
  EXPECT_EQ(cpp("1e-3"), "(T(1) / T(1000))");
  EXPECT_EQ(cpp("x^2"), "otg::fn::pow2<T>(c.x)");
  EXPECT_EQ(cpp("x^4"), "otg::fn::pow4<T>(c.x)");
  EXPECT_EQ(cpp("min(x, 2)"), "otg::fn::min<T>(c.x, T(2))");
  EXPECT_EQ(cpp("-x"), "T(-c.x)");
  EXPECT_EQ(cpp("a + b * c"), "T(c.a + T(c.b * c.c))");
  EXPECT_EQ(cpp("sqrt(a - b)"), "otg::fn::sqrt<T>(T(c.a - c.b))");
  EXPECT_EQ(as_scalar("T(c.a + c.b)"), "T(c.a + c.b)");
  EXPECT_EQ(as_scalar("T(1) / T(2)"), "T(T(1) / T(2))");
  EXPECT_EQ(as_scalar("c.x"), "T(c.x)");
}

}  // namespace
