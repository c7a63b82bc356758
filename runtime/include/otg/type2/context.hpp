// The state a Type II tree works on: the DOF's problem, transformed by the edge actions taken so
// far (trees/FORMAT.md). `phase` applies a constant acceleration (the Type II control) and, in
// Step 2, emits the segment; `negate` mirrors the problem.
#pragma once

#include <otg/numeric.hpp>
#include <otg/phase_log.hpp>
#include <otg/problem.hpp>
#include <otg/units.hpp>

namespace otg::type2 {

template <class T>
struct Context : PhaseLog<T> {
  using Scalar = T;

  // Tree variables (names as in trees/type2/family.json). The steps run them on the problem in
  // its own units (units.hpp), where the motion's path and speed are of order 1.
  T p{}, v{}, pt{}, vt{}, vmax{}, amax{};
  T t{};  // Step 2: time left until t_sync
  T eps_p{};  // position precision (numeric.hpp), fixed by the original problem

  static Context from(const DofProblem<T>& q, const T& t_left = T(0)) {
    Context c;
    c.p = q.p; c.v = q.v; c.pt = q.pt; c.vt = q.vt; c.vmax = q.vmax; c.amax = q.amax;
    c.t = t_left;
    c.eps_p = num::position_precision(q.p, q.pt, motion_scale(q).path);
    return c;
  }

  void negate() noexcept {
    p = -p; v = -v; pt = -pt; vt = -vt;
    this->sign = -this->sign;
  }

  // Apply acceleration u for duration d (>= 0).
  bool phase(const T& u, const T& d) noexcept {
    if (!this->valid(u, d) || !this->record(d, p, v, u, T(0))) return false;
    p += d * (v + d * u / 2);
    v += d * u;
    t -= d;
    return true;
  }
};

}  // namespace otg::type2
