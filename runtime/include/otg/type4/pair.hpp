// Two halves meeting at a junction velocity vj (half.hpp): the profile family behind most Type IV
// leaves. In a frame mirrored so that the first half goes up (Frame), the position change is
//     P(vj) = reach(v, a -> vj) + change(vj -> vt)                                  (cf. eq. 46-50)
// and the velocity and acceleration equations hold by construction. P is not monotone: it has one
// minimum vj* (the "dip") on [max(o, vt), vmax]. In the frame of a down-then-up profile (trees 1B,
// 1C) the target lies above the dip's value, and vj* separates the faster solution (t_begin, no
// deeper than needed) from the slower one (t_end).
#pragma once

#include <otg/type4/dual.hpp>
#include <otg/type4/half.hpp>
#include <otg/type4/crossings.hpp>

namespace otg::type4 {

// The problem in the frame mirrored by s: the first half of the profile goes up.
template <class T>
struct Frame {
  T v, a, vt, d, vmax, amax, jmax, eps_p;
  static Frame make(int s, const T& v, const T& a, const T& vt, const T& d, const T& vmax,
                    const T& amax, const T& jmax, const T& eps_p) {
    const T m(s);
    return {m * v, m * a, m * vt, m * d, vmax, amax, jmax, eps_p};
  }
};

// Position change of the two halves meeting at vj; derivatives when S is a Dual.
template <class S, class T>
S pair_dist(const Frame<T>& f, const S& vj) {
  return half(S(f.v), S(f.a), vj, S(f.amax), S(f.jmax)).dist +
         half(vj, S(T(0)), S(f.vt), S(f.amax), S(f.jmax)).dist;
}

template <class T>
T pair_time(const Frame<T>& f, const T& vj) {
  return half(f.v, f.a, vj, f.amax, f.jmax).duration() +
         half(vj, T(0), f.vt, f.amax, f.jmax).duration();
}

// The junction velocity in [lo, hi] where P is smallest: the dip, or an end.
template <class T>
T dip_junction(const Frame<T>& f, const T& lo, const T& hi) {
  T e;
  auto p = [&f](const auto& vj) { return pair_dist(f, vj); };
  const T best = pair_dist(f, lo) <= pair_dist(f, hi) ? lo : hi;
  if (stationary_point(p, lo, hi, f.eps_p, e) && pair_dist(f, e) < pair_dist(f, best)) return e;
  return best;
}

}  // namespace otg::type4
