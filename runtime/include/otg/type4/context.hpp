// The state a Type IV tree works on (trees/FORMAT.md, family "type4", control "j"): the DOF's
// problem transformed by the edge actions taken so far. `phase` applies a constant jerk for a
// duration and, in Step 2, emits the segment; `negate` mirrors the problem. The family functions of
// trees/type4/family.json (reach_dist, change_dist, ramp_dist, ramp_peak, ramp_first_peak,
// ramp_low, dip_junction, turn_junction, pair_time, cruise_dist) are its const members.
#pragma once

#include <limits>
#include <type_traits>

#include <otg/end_check.hpp>
#include <otg/numeric.hpp>
#include <otg/phase_log.hpp>
#include <otg/problem.hpp>
#include <otg/type4/half.hpp>
#include <otg/type4/pair.hpp>
#include <otg/type4/ramp.hpp>
#include <otg/units.hpp>

namespace otg::type4 {

template <class T>
struct Context : PhaseLog<T> {
  using Scalar = T;

  // Tree variables.
  T p{}, v{}, a{}, pt{}, vt{}, vmax{}, amax{}, jmax{};
  T t{};      // Step 2: time left until t_sync
  T eps_p{};  // position precision (numeric.hpp), fixed by the original problem
  T eps_v{};  // velocity precision
  T vtol{};   // velocity precision of the halves (half_velocity_tol)
  T eps_d{};  // Step 2's decisions between a triangle and a trapezoid (trees/type4/family.json)
  // Step 1: the family's derived quantities of the states the three trees of one DOF evaluate
  // (trees/FORMAT.md, "Generated code"; nullptr: each evaluation keeps its own)
  gen::type4::FamilyDerived::Shared<T>* shared_derived{};

  static Context from(const DofProblem<T>& q, const T& t_left = T(0)) {
    Context c;
    c.p = q.p; c.v = q.v; c.a = q.a; c.pt = q.pt; c.vt = q.vt;
    c.vmax = q.vmax; c.amax = q.amax; c.jmax = q.jmax;
    c.t = t_left;
    using std::abs;
    // relative to the problem's own velocity scale: with the floor of num::precision, tiny limits
    // (jmax 3.9e-4, vmax 4e-3) took velocities 5e-11 relative apart as equal, and the halves
    // dropped triangles that move t_min by 2.5e-8 s
    c.eps_v = num::relative_precision(T(q.vmax + abs(q.v) + abs(q.vt) + q.a * q.a / q.jmax));
    c.vtol = half_velocity_tol(q.vmax, q.amax, q.jmax, c.eps_v);
    c.eps_p = position_precision(q);
    c.eps_d = decision_precision(q, c.eps_p);
    return c;
  }

  // eps_d: the finer of eps_p and an eighth of the motion's own tolerance (end_check.hpp, whose
  // path is at least the distance |pt - p|), above the rounding of the coordinates. A target
  // within eps_d of a half's triangle/trapezoid threshold takes the triangle, which then misses
  // it by up to eps_d; eps_p counts the stopping distances of the DOF's units, which a motion
  // that dips below a cruise does not travel (8e-7 units long, eps_p 3.1e-12: its tolerance is
  // 8e-16). The cruise distances compared with it are sums of that motion's own phases, rounded
  // on its scale, far below kMotionRel of it.
  static T decision_precision(const DofProblem<T>& q, const T& eps_p) {
    using std::abs;
    T scale = abs(q.p) > abs(q.pt) ? T(abs(q.p)) : T(abs(q.pt));
    const T dist = abs(T(q.pt - q.p));
    scale = dist > scale ? dist : scale;
    const T motion = T(kMotionRel / 8) * scale + T(64) * std::numeric_limits<T>::epsilon() * T(abs(q.p) + abs(q.pt)) +
                     detail::floor_of<T>();
    return motion < eps_p ? motion : eps_p;
  }

  // The position precision of q (num::position_precision): relative to the path of the longest
  // phase, a velocity change across the whole range with the acceleration ramps, after the brake
  // of a state outside the limits (its time and its peak velocity), plus a few ulps of the
  // coordinates. The coordinates enter with 64 eps, not with the path's 1000: the solvers' distances
  // are differences pt - p, and a motion of a few hundred ulps at a far coordinate keeps its
  // surfaces apart. q is in the DOF's own units (units.hpp), where the limits out of the motion's
  // reach are lowered: each ratio is bounded by the motion's own scales, none by an unused limit.
  // The velocity range is that of the profiles, up to vmax and kMotionSpeedBound (units.hpp):
  // vmax lowered to kReachBound is still 16 times that, and the range enters squared (with it, a
  // stop over 9.4e7 m whose vmax is 150 times its speed would have eps_p 0.67 m, 7 times the
  // motion's tolerance, and a target 0.19 m short of the stop would count as reached).
  static T position_precision(const DofProblem<T>& q) {
    using std::abs;
    const T v_peak = abs(q.v) + q.a * q.a / (2 * q.jmax);
    const T brake = abs(q.a) / q.jmax + v_peak / q.amax;
    const T range = q.vmax < T(kMotionSpeedBound) ? T(q.vmax) : T(kMotionSpeedBound);
    return num::position_precision(q.p, q.pt, T((v_peak + abs(q.vt) + range) *
                                                (2 * range / q.amax + 2 * q.amax / q.jmax + brake)));
  }

  void negate() noexcept {
    p = -p; v = -v; a = -a; pt = -pt; vt = -vt;
    this->sign = -this->sign;
  }

  // Family functions (trees/type4/family.json), on the current state.
  T reach_dist(const T& vc) const { return half(v, a, vc, amax, jmax, vtol).dist; }
  T change_dist(const T& v1, const T& v2) const { return half_after(v, a, v1, v2, amax, jmax, vtol).dist; }
  T ramp_dist(const T& u) const { return ramp(v, a, u, vt, amax, jmax).dist; }
  // Step 2: duration of the two halves meeting at vj, and the position change of the cruise
  // family (step2_solvers.hpp): the halves with a cruise at vj for the rest of the time t.
  T pair_time(const T& vj) const {
    const Pair& h = pair_at(vj);
    return h.h1.duration() + h.h2.duration();
  }
  // = reach_dist(vj) + change_dist(vj, vt) + vj * (t - pair_time(vj)), each half evaluated once
  T cruise_dist(const T& vj) const {
    const Pair& h = pair_at(vj);
    return h.h1.dist + h.h2.dist + vj * (t - (h.h1.duration() + h.h2.duration()));
  }
  // The first-arc end acceleration between u0 and 0 where the ramp profile reaches farthest (its
  // position may have two interior extrema, in closed form: ramp_cuts).
  T ramp_peak(const T& u0) const {
    auto x = [this](const Dual<T>& u) { return ramp_dist_slope(v, a, u.x, vt, amax, jmax, u.d); };
    const T lo = u0 < T(0) ? u0 : T(0), hi = u0 < T(0) ? T(0) : u0;
    T cuts[kRampCuts];
    const int nc = ramp_cuts_here(cuts);
    return argmax_pieces<kRampCuts>(x, lo, hi, cuts, nc);
  }
  // The first-arc end acceleration between u0 and 0 where the ramp profile falls shortest, and
  // the first one, walking from u0 towards 0, where it has a local maximum: the ramp's position
  // may rise, dip and rise again (ramp_cuts), so a target can be reached three times by ramps.
  T ramp_low(const T& u0) const {
    auto x = [this](const Dual<T>& u) { return -ramp_dist_slope(v, a, u.x, vt, amax, jmax, u.d); };
    const T lo = u0 < T(0) ? u0 : T(0), hi = u0 < T(0) ? T(0) : u0;
    T cuts[kRampCuts];
    const int nc = ramp_cuts_here(cuts);
    return argmax_pieces<kRampCuts>(x, lo, hi, cuts, nc);
  }
  T ramp_first_peak(const T& u0) const {
    auto x = [this](const Dual<T>& u) { return ramp_dist_slope(v, a, u.x, vt, amax, jmax, u.d); };
    T cuts[kRampCuts];
    const int nc = ramp_cuts_here(cuts);
    return first_max_pieces<kRampCuts>(x, u0, T(0), cuts, nc);
  }
  // ramp_cuts in this frame (u = s u', s = -sign(a) as in ramp())
  int ramp_cuts_here(T out[kRampCuts]) const {
    const int n = ramp_cuts(v, a, vt, amax, jmax, false, out);
    if (!(a < T(0)))
      for (int i = 0; i < n; ++i) out[i] = -out[i];
    return n;
  }
  // The junction velocity in [vlo, vmax] where the up-then-down profile falls shortest (closed
  // form, pair.hpp).
  T dip_junction(const T& vlo) const {
    const auto f = Frame<T>::make(1, v, a, vt, T(pt - p), vmax, amax, jmax, eps_p, eps_v);
    return type4::dip_junction(f, vlo, vmax);
  }
  // The junction velocity in [-vmax, vtop] where the down-then-up profile reaches farthest.
  T turn_junction(const T& vtop) const {
    const auto f = Frame<T>::make(-1, v, a, vt, T(pt - p), vmax, amax, jmax, eps_p, eps_v);
    return -type4::dip_junction(f, T(-vtop), vmax);
  }

  // The two halves at junction vj from the current state, the last ones remembered: tree 2 asks
  // for pair_time and then cruise_dist at the same junction (2.010/2.011, 2.121/2.102, ...).
  struct Pair {
    bool valid = false;
    T v, a, vt, vj;
    Half<T> h1, h2;
  };
  mutable Pair last_pair_{};
  const Pair& pair_at(const T& vj) const {
    Pair& m = last_pair_;
    if (!(m.valid && m.vj == vj && m.v == v && m.a == a && m.vt == vt)) {
      m.h1 = half(v, a, vj, amax, jmax, vtol);
      m.h2 = half(vj, T(0), vt, amax, jmax, vtol);
      m.v = v;
      m.a = a;
      m.vt = vt;
      m.vj = vj;
      m.valid = true;
    }
    return m;
  }

  // Apply jerk u for duration d (>= 0), integrating eq. 5 exactly. A jerk phase that ends on an
  // acceleration limit within the rounding of a + d u ends exactly on it: its duration was
  // (+-amax - a) / u, and what follows (a hold at +-amax, in the trajectory and in every solver
  // that continues from this state alike) must not run at amax (1 + 1e-12) (after a brake from
  // 0.036 down to amax = 1.3e-6: 7e5 s at amax (1 + 6.5e-13), 6e-13 above vmax at its end).
  bool phase(const T& u, const T& d) noexcept {
    if (!this->valid(u, d) || !this->record(d, p, v, a, u)) return false;
    using std::abs;
    const T rounding = 4 * std::numeric_limits<T>::epsilon() * (abs(a) + amax);
    p += d * (v + d * (a / 2 + d * u / 6));
    v += d * (a + d * u / 2);
    a += d * u;
    if (u != T(0) && abs(abs(a) - amax) <= rounding) a = a < T(0) ? T(-amax) : amax;
    t -= d;
    return true;
  }
};

}  // namespace otg::type4
