// The input of one DOF, as the trees and solvers see it (paper eq. 14, one row of W_i).
#pragma once

namespace otg {

template <class T>
struct DofProblem {
  T p{}, v{}, a{};      // current state of motion
  T pt{}, vt{};         // target position and velocity (target acceleration 0)
  T vmax{}, amax{}, jmax{};  // limits (> 0); jmax = +inf selects Type II
};

}  // namespace otg
