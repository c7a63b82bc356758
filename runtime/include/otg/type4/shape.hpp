// The structure of a Type IV profile, read from its name (trees/type4/family.json):
//   <s1><Tri|Trap|Ramp>[Zero|Dip]<s2><Tri|Trap>[Zero],  s1, s2 in {Pos, Neg}
// e.g. PosTrapZeroNegTri; a trailing Zero is a cruise at vt after the second half (Step 2 ramps).
// Parsed at compile time from the generated profile_name() into a table indexed by Profile, so the
// solvers need no hand-written table that could drift from the family file, and no parsing at run
// time.
#pragma once

#include <array>
#include <cstddef>

#include <otg/generated/type4/profiles.hpp>

namespace otg::type4 {

struct Shape {
  bool valid = false;
  int s1 = 1, s2 = -1;  // signs of the two halves
  bool ramp = false;    // first half is a ramp (ramp.hpp)
  bool trap1 = false, trap2 = false;
  bool zero = false;    // a constant-velocity phase between the halves
  bool dip = false;     // the acceleration only dips between same-sign halves (Step 2, dip.hpp)
  bool end_zero = false;  // a constant-velocity phase at vt after the second half
};

namespace shape_detail {
constexpr bool starts(const char*& s, const char* w) {
  const char* p = s;
  for (; *w != '\0'; ++w, ++p)
    if (*p != *w) return false;
  s = p;
  return true;
}
constexpr bool sign(const char*& s, int& out) {
  if (starts(s, "Pos")) { out = 1; return true; }
  if (starts(s, "Neg")) { out = -1; return true; }
  return false;
}
}  // namespace shape_detail

constexpr Shape shape_of(const char* name) {
  using namespace shape_detail;
  Shape r;
  const char* s = name;
  if (!sign(s, r.s1)) return r;
  if (starts(s, "Trap")) r.trap1 = true;
  else if (starts(s, "Tri")) r.trap1 = false;
  else if (starts(s, "Ramp")) r.ramp = true;
  else return r;
  r.zero = starts(s, "Zero");
  if (!r.zero) r.dip = starts(s, "Dip");
  if (!sign(s, r.s2)) return r;
  if (starts(s, "Trap")) r.trap2 = true;
  else if (!starts(s, "Tri")) return r;
  r.end_zero = starts(s, "Zero");
  r.valid = *s == '\0';
  return r;
}

// The shapes of the family's profiles, indexed by Profile (None: not valid).
inline constexpr auto kShapes = [] {
  std::array<Shape, gen::type4::kProfileCount> t{};
  for (int i = 0; i < gen::type4::kProfileCount; ++i)
    t[static_cast<std::size_t>(i)] = shape_of(gen::type4::profile_name(static_cast<gen::type4::Profile>(i)));
  return t;
}();

constexpr const Shape& shape_of(gen::type4::Profile p) { return kShapes[static_cast<std::size_t>(p)]; }

// The profile of the same shape with the other second half (Tri <-> Trap), None if there is none;
// a table indexed by Profile, found at compile time.
inline constexpr auto kSecondHalfSiblings = [] {
  std::array<gen::type4::Profile, gen::type4::kProfileCount> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Shape& a = kShapes[i];
    t[i] = gen::type4::Profile::None;
    for (std::size_t k = 0; a.valid && k < t.size(); ++k) {
      const Shape& b = kShapes[k];
      if (b.valid && b.s1 == a.s1 && b.s2 == a.s2 && b.ramp == a.ramp && b.trap1 == a.trap1 &&
          b.trap2 != a.trap2 && b.zero == a.zero && b.dip == a.dip && b.end_zero == a.end_zero)
        t[i] = static_cast<gen::type4::Profile>(k);
    }
  }
  return t;
}();

constexpr gen::type4::Profile second_half_sibling(gen::type4::Profile p) {
  return kSecondHalfSiblings[static_cast<std::size_t>(p)];
}

}  // namespace otg::type4
