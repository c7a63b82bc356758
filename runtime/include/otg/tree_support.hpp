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

// The derived quantities of one state, each evaluated at its first use (trees/FORMAT.md,
// "Generated code"): a value and a known bit per quantity. A generated evaluate() holds one for
// the tree's own quantities and clears it after every edge action (a new state).
template <class T, int N>
struct DerivedMemo {
  static constexpr int kWords = N > 0 ? (N + 63) / 64 : 1;
  T value[N > 0 ? N : 1];
  std::uint64_t known[kWords] = {};

  bool has(int k) const noexcept { return (known[k >> 6] >> (k & 63)) & 1u; }
  const T& set(int k, const T& x) {
    value[k] = x;
    known[k >> 6] |= std::uint64_t(1) << (k & 63);
    return value[k];
  }
  void clear() noexcept {
    for (std::uint64_t& w : known) w = 0;
  }
};

// The family's derived quantities (family.json "derived") for the last S states, keyed by the
// values of all K variables of the family: the trees that evaluate the same states (Type IV's
// Step 1 trees after the same prelude, one DOF) evaluate each quantity once. A hit is exact: the
// quantities are functions of the variables alone. The owner (one Step 1 call) keeps the limits
// and precisions of the states fixed; the key holds them all the same.
template <class T, int N, int K, int S = 8>
struct SharedDerived {
  struct Slot {
    bool used = false;
    T key[K];
    DerivedMemo<T, N> memo;
  };
  Slot slots[S];
  int next = 0;

  DerivedMemo<T, N>& at(const T (&key)[K]) {
    for (Slot& s : slots) {
      if (!s.used) break;  // slots fill in order
      bool same = true;
      for (int i = 0; i < K && same; ++i) same = s.key[i] == key[i];
      if (same) return s.memo;
    }
    Slot& s = slots[next];
    next = (next + 1) % S;
    s.used = true;
    for (int i = 0; i < K; ++i) s.key[i] = key[i];
    s.memo.clear();
    return s.memo;
  }
};

// What a generated evaluate() passes to the memoized derived quantities: the family's (shared,
// or its own) and the tree's own.
template <class FamilyMemo, class OwnMemo>
struct TreeMemo {
  FamilyMemo* family;
  OwnMemo own;
};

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
