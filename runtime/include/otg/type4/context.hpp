// The state a Type IV tree works on (trees/FORMAT.md, family "type4", control "j"): the DOF's
// problem transformed by the edge actions taken so far. `phase` applies a constant jerk for a
// duration and, in Step 2, emits the segment; `negate` mirrors the problem. The Type IV trees
// themselves are the next milestone (issue 3); this context is their runtime side.
#pragma once

#include <otg/numeric.hpp>
#include <otg/phase_log.hpp>
#include <otg/problem.hpp>

namespace otg::type4 {

template <class T>
struct Context : PhaseLog<T> {
  using Scalar = T;

  // Tree variables.
  T p{}, v{}, a{}, pt{}, vt{}, vmax{}, amax{}, jmax{};
  T t{};      // Step 2: time left until t_sync
  T eps_p{};  // position precision (numeric.hpp), fixed by the original problem

  static Context from(const DofProblem<T>& q, const T& t_left = T(0)) {
    Context c;
    c.p = q.p; c.v = q.v; c.a = q.a; c.pt = q.pt; c.vt = q.vt;
    c.vmax = q.vmax; c.amax = q.amax; c.jmax = q.jmax;
    c.t = t_left;
    // the longest phase: a velocity change across the whole range, with the acceleration ramps
    c.eps_p = num::position_precision(q.p, q.pt, q.v, q.vt, q.vmax,
                                      T(2 * q.vmax / q.amax + 2 * q.amax / q.jmax));
    return c;
  }

  void negate() noexcept {
    p = -p; v = -v; a = -a; pt = -pt; vt = -vt;
    this->sign = -this->sign;
  }

  // Apply jerk u for duration d (>= 0), integrating eq. 5 exactly.
  bool phase(const T& u, const T& d) noexcept {
    if (!this->valid(u, d) || !this->record(d, p, v, a, u)) return false;
    p += d * (v + d * (a / 2 + d * u / 6));
    v += d * (a + d * u / 2);
    a += d * u;
    t -= d;
    return true;
  }
};

}  // namespace otg::type4
