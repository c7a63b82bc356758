// Expression and string-literal rendering for the C++ emitter.
#include <cstdint>
#include <cstdio>
#include <limits>

#include "otg/codegen/emit_cpp.hpp"

namespace otg::codegen {
namespace {

std::string integer_literal(std::uint64_t n) {
  std::string s = std::to_string(n);
  if (n > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return s + "ULL";
  if (n > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())) return s + "LL";
  return s;
}

const char* function_name(const std::string& name, int exponent) {
  if (exponent == 2) return "otg::fn::pow2<T>";
  if (exponent == 3) return "otg::fn::pow3<T>";
  if (exponent == 4) return "otg::fn::pow4<T>";
  if (name == "sqrt") return "otg::fn::sqrt<T>";
  if (name == "abs") return "otg::fn::abs<T>";
  if (name == "min") return "otg::fn::min<T>";
  if (name == "max") return "otg::fn::max<T>";
  return nullptr;
}

// A family function is a const member function of the context, taking `const T&` arguments: each
// argument is converted to T (so that expression templates of the scalar type are evaluated).
std::string family_function_call(const Expr& e, const Tree& tree, const std::string& derived_args) {
  std::string s = "c." + e.name + "(";
  for (std::size_t i = 0; i < e.args.size(); ++i)
    s += (i ? ", " : "") + as_scalar(cpp_expression(e.args[i], tree, derived_args));
  return s + ")";
}

}  // namespace

std::string as_scalar(const std::string& s) {
  if (s.size() > 3 && s.compare(0, 2, "T(") == 0 && s.back() == ')') {
    int depth = 0;
    std::size_t close = 0;
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i] == '(') ++depth;
      else if (s[i] == ')' && --depth == 0) {
        close = i;
        break;
      }
    }
    if (close == s.size() - 1) return s;
  }
  return "T(" + s + ")";
}

std::string cpp_expression(const Expr& e, const Tree& tree, const std::string& derived_args) {
  switch (e.kind) {
    case ExprKind::number:
      if (e.value.den == 1) return "T(" + integer_literal(e.value.num) + ")";
      return "(T(" + integer_literal(e.value.num) + ") / T(" + integer_literal(e.value.den) + "))";
    case ExprKind::name:
      if (tree.find_derived(e.name) >= 0) return "derived_" + e.name + "(" + derived_args + ")";
      return "c." + e.name;
    case ExprKind::negate:
      return "T(-" + cpp_expression(e.args[0], tree, derived_args) + ")";  // operand is a T or a rational literal
    case ExprKind::binary:
      return "T(" + cpp_expression(e.args[0], tree, derived_args) + " " + e.op + " " +
             cpp_expression(e.args[1], tree, derived_args) + ")";
    case ExprKind::power:
    case ExprKind::call: {
      const char* f = function_name(e.name, e.kind == ExprKind::power ? e.exponent : 0);
      if (!f) return family_function_call(e, tree, derived_args);
      std::string s = std::string(f) + "(";
      for (std::size_t i = 0; i < e.args.size(); ++i) s += (i ? ", " : "") + cpp_expression(e.args[i], tree, derived_args);
      return s + ")";
    }
  }
  return "<invalid>";
}

std::string cpp_string_literal(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (u < 0x20 || u == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\%03o", static_cast<unsigned>(u));
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

}  // namespace otg::codegen
