#include "otg/codegen/expr.hpp"

#include <cctype>
#include <numeric>

namespace otg::codegen {

ParseError::ParseError(int column, const std::string& problem)
    : std::runtime_error("column " + std::to_string(column) + ": " + problem),
      column_(column),
      problem_(problem) {}

namespace {

enum class Tok {
  number, identifier, plus, minus, star, slash, caret, lparen, rparen, comma,
  less, less_equal, greater, greater_equal, equal_equal, not_equal, assign, end
};

struct Token {
  Tok kind = Tok::end;
  std::string text;
  int column = 0;
  bool integer = false;  // number written with digits only
};

bool is_ident_start(char ch) { return std::isalpha(static_cast<unsigned char>(ch)) || ch == '_'; }
bool is_ident_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; }
bool is_digit(char ch) { return std::isdigit(static_cast<unsigned char>(ch)) != 0; }

Token lex_number(std::string_view s, std::size_t& i) {
  Token t{Tok::number, "", static_cast<int>(i) + 1, true};
  std::size_t start = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  if (i < s.size() && s[i] == '.') {
    t.integer = false;
    ++i;
    while (i < s.size() && is_digit(s[i])) ++i;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    t.integer = false;
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    if (digits == i) throw ParseError(t.column, "malformed number '" + std::string(s.substr(start, i - start)) + "'");
  }
  t.text = std::string(s.substr(start, i - start));
  if (t.text == ".") throw ParseError(t.column, "malformed number '.'");
  return t;
}

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    char ch = s[i];
    int col = static_cast<int>(i) + 1;
    if (ch == ' ' || ch == '\t') { ++i; continue; }
    if (is_digit(ch) || (ch == '.' && i + 1 < s.size() && is_digit(s[i + 1]))) {
      out.push_back(lex_number(s, i));
      continue;
    }
    if (is_ident_start(ch)) {
      std::size_t start = i;
      while (i < s.size() && is_ident_char(s[i])) ++i;
      out.push_back({Tok::identifier, std::string(s.substr(start, i - start)), col});
      continue;
    }
    auto two = [&](char next) { return i + 1 < s.size() && s[i + 1] == next; };
    Tok kind;
    std::size_t len = 1;
    switch (ch) {
      case '+': kind = Tok::plus; break;
      case '-': kind = Tok::minus; break;
      case '*': kind = Tok::star; break;
      case '/': kind = Tok::slash; break;
      case '^': kind = Tok::caret; break;
      case '(': kind = Tok::lparen; break;
      case ')': kind = Tok::rparen; break;
      case ',': kind = Tok::comma; break;
      case '<': kind = two('=') ? (len = 2, Tok::less_equal) : Tok::less; break;
      case '>': kind = two('=') ? (len = 2, Tok::greater_equal) : Tok::greater; break;
      case '=': kind = two('=') ? (len = 2, Tok::equal_equal) : Tok::assign; break;
      case '!':
        if (!two('=')) throw ParseError(col, "unexpected character '!'");
        kind = Tok::not_equal;
        len = 2;
        break;
      default:
        throw ParseError(col, std::string("unexpected character '") + ch + "'");
    }
    out.push_back({kind, std::string(s.substr(i, len)), col});
    i += len;
  }
  out.push_back({Tok::end, "", static_cast<int>(s.size()) + 1});
  return out;
}

std::uint64_t checked_mul(std::uint64_t a, std::uint64_t b, int column) {
  std::uint64_t r = 0;
  if (__builtin_mul_overflow(a, b, &r)) throw ParseError(column, "number has too many digits");
  return r;
}

Rational literal_value(const Token& t) {
  Rational r{0, 1};
  std::size_t i = 0;
  const std::string& s = t.text;
  bool fraction = false;
  for (; i < s.size() && s[i] != 'e' && s[i] != 'E'; ++i) {
    if (s[i] == '.') { fraction = true; continue; }
    r.num = checked_mul(r.num, 10, t.column);
    std::uint64_t digit = static_cast<std::uint64_t>(s[i] - '0');
    if (__builtin_add_overflow(r.num, digit, &r.num)) throw ParseError(t.column, "number has too many digits");
    if (fraction) r.den = checked_mul(r.den, 10, t.column);
  }
  if (i < s.size()) {
    ++i;
    bool negative = s[i] == '-';
    if (s[i] == '-' || s[i] == '+') ++i;
    int exp = 0;
    for (; i < s.size(); ++i) {
      exp = exp * 10 + (s[i] - '0');
      if (exp > 40) throw ParseError(t.column, "exponent of number too large");
    }
    for (int k = 0; k < exp; ++k) {
      if (negative) r.den = checked_mul(r.den, 10, t.column);
      else r.num = checked_mul(r.num, 10, t.column);
    }
  }
  std::uint64_t g = std::gcd(r.num, r.den);
  if (g > 1) { r.num /= g; r.den /= g; }
  if (r.num == 0) r.den = 1;
  return r;
}

std::string describe(const Token& t) {
  return t.kind == Tok::end ? std::string("end of expression") : "'" + t.text + "'";
}

bool is_comparison(Tok k) {
  return k == Tok::less || k == Tok::less_equal || k == Tok::greater || k == Tok::greater_equal ||
         k == Tok::equal_equal || k == Tok::not_equal || k == Tok::assign;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : tokens_(tokenize(text)) {
    if (tokens_.size() == 1) throw ParseError(1, "empty expression");
  }

  Expr expression() { return sum(); }

  Predicate predicate() {
    Predicate p;
    p.lhs = sum();
    const Token& t = peek();
    switch (t.kind) {
      case Tok::less: p.op = CompareOp::less; break;
      case Tok::less_equal: p.op = CompareOp::less_equal; break;
      case Tok::greater: p.op = CompareOp::greater; break;
      case Tok::greater_equal: p.op = CompareOp::greater_equal; break;
      case Tok::equal_equal:
      case Tok::not_equal:
        throw ParseError(t.column, "'" + t.text + "' is not allowed, use <, <=, > or >= (ties go to the else edge for < and >)");
      case Tok::assign:
        throw ParseError(t.column, "'=' is not a comparison, use <, <=, > or >=");
      default:
        throw ParseError(t.column, "expected a comparison (<, <=, >, >=), found " + describe(t));
    }
    ++pos_;
    p.rhs = sum();
    return p;
  }

  void expect_end(bool in_predicate) {
    const Token& t = peek();
    if (t.kind == Tok::end) return;
    if (is_comparison(t.kind)) {
      if (t.kind == Tok::equal_equal || t.kind == Tok::not_equal)
        throw ParseError(t.column, "'" + t.text + "' is not allowed, use <, <=, > or >=");
      throw ParseError(t.column, in_predicate ? "a predicate has exactly one comparison"
                                              : "unexpected " + describe(t) + " (a comparison is only allowed in a predicate)");
    }
    throw ParseError(t.column, "unexpected " + describe(t));
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() { return tokens_[pos_++]; }
  bool accept(Tok k) {
    if (peek().kind != k) return false;
    ++pos_;
    return true;
  }

  static Expr make_binary(char op, Expr lhs, Expr rhs) {
    Expr e;
    e.kind = ExprKind::binary;
    e.column = lhs.column;
    e.op = op;
    e.args.push_back(std::move(lhs));
    e.args.push_back(std::move(rhs));
    return e;
  }

  Expr sum() {
    Expr lhs = product();
    for (;;) {
      if (accept(Tok::plus)) lhs = make_binary('+', std::move(lhs), product());
      else if (accept(Tok::minus)) lhs = make_binary('-', std::move(lhs), product());
      else return lhs;
    }
  }

  Expr product() {
    Expr lhs = unary();
    for (;;) {
      if (accept(Tok::star)) lhs = make_binary('*', std::move(lhs), unary());
      else if (accept(Tok::slash)) lhs = make_binary('/', std::move(lhs), unary());
      else return lhs;
    }
  }

  // Unary minus binds weaker than '^' (-x^2 is -(x^2)) and stronger than '*' and '/'.
  Expr unary() {
    if (peek().kind == Tok::minus) {
      Expr e;
      e.kind = ExprKind::negate;
      e.column = next().column;
      e.args.push_back(unary());
      return e;
    }
    return power();
  }

  Expr power() {
    Expr base = primary();
    if (peek().kind != Tok::caret) return base;
    ++pos_;
    const Token& t = next();
    if (t.kind != Tok::number || !t.integer || (t.text != "2" && t.text != "3" && t.text != "4"))
      throw ParseError(t.column, "the exponent after '^' must be the integer literal 2, 3 or 4, found " + describe(t));
    Expr e;
    e.kind = ExprKind::power;
    e.column = base.column;
    e.exponent = t.text[0] - '0';
    e.args.push_back(std::move(base));
    if (peek().kind == Tok::caret) throw ParseError(peek().column, "'^' cannot be chained; use parentheses");
    return e;
  }

  Expr primary() {
    const Token& t = next();
    Expr e;
    e.column = t.column;
    switch (t.kind) {
      case Tok::number:
        e.kind = ExprKind::number;
        e.value = literal_value(t);
        return e;
      case Tok::identifier:
        e.name = t.text;
        if (peek().kind != Tok::lparen) {
          e.kind = ExprKind::name;
          return e;
        }
        e.kind = ExprKind::call;
        call_arguments(e);
        return e;
      case Tok::lparen: {
        Expr inner = sum();
        if (!accept(Tok::rparen)) throw ParseError(peek().column, "expected ')', found " + describe(peek()));
        return inner;
      }
      default:
        throw ParseError(t.column, "expected a number, a name or '(', found " + describe(t));
    }
  }

  void call_arguments(Expr& e) {
    ++pos_;  // '('
    if (peek().kind != Tok::rparen) {
      do e.args.push_back(sum());
      while (accept(Tok::comma));
    }
    if (!accept(Tok::rparen)) throw ParseError(peek().column, "expected ',' or ')', found " + describe(peek()));
    std::optional<int> arity = function_arity(e.name);
    if (arity && *arity != static_cast<int>(e.args.size())) {
      throw ParseError(e.column, "'" + e.name + "' takes " + std::to_string(*arity) +
                                     (*arity == 1 ? " argument" : " arguments") + ", got " +
                                     std::to_string(e.args.size()));
    }
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

}  // namespace

Expr parse_expression(std::string_view text) {
  Parser p(text);
  Expr e = p.expression();
  p.expect_end(false);
  return e;
}

Predicate parse_predicate(std::string_view text) {
  Parser p(text);
  Predicate pred = p.predicate();
  p.expect_end(true);
  return pred;
}

bool is_identifier(std::string_view s) noexcept {
  if (s.empty() || !is_ident_start(s[0])) return false;
  for (char ch : s)
    if (!is_ident_char(ch)) return false;
  return true;
}

std::optional<int> function_arity(std::string_view name) {
  if (name == "sqrt" || name == "abs") return 1;
  if (name == "min" || name == "max") return 2;
  return std::nullopt;
}

const char* compare_op_text(CompareOp op) noexcept {
  switch (op) {
    case CompareOp::less: return "<";
    case CompareOp::less_equal: return "<=";
    case CompareOp::greater: return ">";
    case CompareOp::greater_equal: return ">=";
  }
  return "?";
}

bool is_less(CompareOp op) noexcept { return op == CompareOp::less || op == CompareOp::less_equal; }

std::string to_text(const Rational& r) {
  return r.den == 1 ? std::to_string(r.num) : std::to_string(r.num) + "/" + std::to_string(r.den);
}

namespace {
std::string parenthesized(const std::string& inner) {
  std::string r;
  r.reserve(inner.size() + 2);
  r.append(1, '(').append(inner).append(1, ')');
  return r;
}
}  // namespace

std::string to_text(const Expr& e) {
  switch (e.kind) {
    // (built with append: g++ 12 warns falsely (-Wrestrict) on "literal" + std::string)
    case ExprKind::number: return e.value.den == 1 ? to_text(e.value) : parenthesized(to_text(e.value));
    case ExprKind::name: return e.name;
    case ExprKind::negate: return parenthesized(std::string(1, '-').append(to_text(e.args[0])));
    case ExprKind::binary:
      return parenthesized(to_text(e.args[0]).append(" ").append(1, e.op).append(" ").append(to_text(e.args[1])));
    case ExprKind::power:
      return parenthesized(to_text(e.args[0]).append("^").append(std::to_string(e.exponent)));
    case ExprKind::call: {
      std::string s = e.name + "(";
      for (std::size_t i = 0; i < e.args.size(); ++i) s += (i ? ", " : "") + to_text(e.args[i]);
      return s + ")";
    }
  }
  return "?";
}

}  // namespace otg::codegen
