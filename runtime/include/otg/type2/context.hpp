// The state a Type II tree works on: the DOF's problem, transformed by the edge actions taken so
// far (trees/FORMAT.md). `phase` applies a constant acceleration (the Type II control) and, in
// Step 2, emits the segment; `negate` mirrors the problem.
#pragma once

#include <otg/dof_trajectory.hpp>
#include <otg/numeric.hpp>
#include <otg/problem.hpp>

namespace otg::type2 {

template <class T>
struct Context {
  using Scalar = T;

  // Tree variables (names as in trees/type2/family.json).
  T p{}, v{}, pt{}, vt{}, vmax{}, amax{};
  T t{};  // Step 2: time left until t_sync
  T eps_p{};  // position precision (numeric.hpp), fixed by the original problem

  T elapsed{};               // time taken by phase actions so far
  T sign{1};                 // -1 after an odd number of negations
  DofTrajectory<T>* sink{};  // Step 2: receives the segments; nullptr in Step 1

  static Context from(const DofProblem<T>& q, const T& t_left = T(0)) {
    Context c;
    c.p = q.p; c.v = q.v; c.pt = q.pt; c.vt = q.vt; c.vmax = q.vmax; c.amax = q.amax;
    c.t = t_left;
    using std::abs;
    c.eps_p = num::position_precision(q.p, q.pt, q.v, q.vt, q.vmax, T(2 * q.vmax / q.amax));
    return c;
  }

  void negate() noexcept {
    p = -p; v = -v; pt = -pt; vt = -vt;
    sign = -sign;
  }

  // Apply acceleration u for duration d (>= 0).
  bool phase(const T& u, const T& d) noexcept {
    if (!num::is_finite(d) || !num::is_finite(u) || d < T(0)) return false;
    if (!emit(u, d)) return false;
    p += d * (v + d * u / 2);
    v += d * u;
    elapsed += d;
    t -= d;
    return true;
  }

  // Append a segment of acceleration u and duration d starting at the current state (Step 2).
  bool emit(const T& u, const T& d) noexcept {
    if (sink == nullptr || !(d > T(0))) return true;
    Segment<T> s;
    s.t0 = elapsed; s.p = sign * p; s.v = sign * v; s.a = sign * u; s.j = T(0);
    return sink->push(s);
  }
};

}  // namespace otg::type2
