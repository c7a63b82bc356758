// Types and helpers used by the code that otg-codegen generates from trees/*.json.
// This is the contract between the generator and the runtime: generated headers include this
// file and nothing else from otg, apart from their family's generated profile list.
#pragma once

#include <cmath>
#include <cstdint>

namespace otg {

// Version of the tree format (trees/FORMAT.md) and of the generated-code contract below.
// Generated headers static_assert that they were made for this version.
inline constexpr int kTreeFormatVersion = 1;

// What a tree computes (the "computes" field of a tree file).
enum class TreeKind : std::uint8_t { t_min, t_begin, t_end, profile };

// Probe that does nothing: the production instantiation of every tree. All calls vanish.
// A probe sees every node entered (with the context as it is there), every edge taken and the
// leaf reached; the verifier's probes count hits and check leaf domains.
struct NoProbe {
  template <class Ctx>
  constexpr void node(int, const Ctx&) const noexcept {}
  constexpr void edge(int) const noexcept {}
  constexpr void leaf(int) const noexcept {}
};

// Static description of a tree node (generated tables).
struct NodeInfo {
  const char* id;         // stable id, e.g. "1A.004"
  const char* doc;        // the node's doc string
  const char* text;       // predicate (decision) or leaf profiles joined by ", " (leaf)
  bool is_leaf;
};

// Static description of an edge: from a decision node to its then/else target.
struct EdgeInfo {
  int from;               // node index
  int to;                 // node index
  bool branch;            // true = "then" edge, false = "else" edge
  const char* actions;    // actions as written, joined by "; " ("" when none)
};

// Result of evaluating a tree: the leaf reached and its ordered profile candidates, or an error
// when an edge action failed (negative or non-finite phase duration).
template <class Profile>
struct LeafRef {
  int node = -1;                      // index into the tree's node table; -1 on error
  const Profile* profiles = nullptr;  // candidates, tried in order
  int count = 0;
  constexpr bool ok() const noexcept { return node >= 0; }
};

// Math used by generated expressions. The template argument is always the scalar type, so that
// arguments that are expression templates (Boost.Multiprecision) convert to T first.
namespace fn {
template <class T> inline T sqrt(const T& x) { using std::sqrt; return sqrt(x); }
template <class T> inline T abs(const T& x) { using std::abs; return abs(x); }
template <class T> inline T min(const T& x, const T& y) { return y < x ? y : x; }
template <class T> inline T max(const T& x, const T& y) { return x < y ? y : x; }
template <class T> inline T pow2(const T& x) { return x * x; }
template <class T> inline T pow3(const T& x) { return x * x * x; }
template <class T> inline T pow4(const T& x) { T y = x * x; return y * y; }
}  // namespace fn

// Tolerance test for a domain predicate "l OP r" (OP in <, <=, >, >=), used by the verifier:
// true when the predicate holds up to tol relative to max(1, |l|, |r|).
template <class T>
inline bool holds_within(const T& l, const T& r, bool less, const T& tol) {
  using std::abs;
  T scale = fn::max<T>(T(1), fn::max<T>(abs(l), abs(r)));
  T diff = less ? T(l - r) : T(r - l);  // <= 0 when the predicate holds
  return diff <= tol * scale;
}

}  // namespace otg
