// Distance thresholds of a Type IV state, computed independently of the trees (exact integration
// of the verifier's own phases, type4_profile.hpp): where the random inputs (type4_inputs.hpp)
// put targets, and the switching surfaces at which the checks (type4_checks.hpp) also solve the
// oracle.
#pragma once

#include <algorithm>
#include <cmath>

#include <otg/verify/type4_profile.hpp>

namespace otg::verify::type4 {

// Distance and duration of the time-optimal half from (v, a) to (vc, 0) under the limits
// (|a| <= amax assumed): one acceleration triangle or trapezoid, exactly integrated.
template <class T>
struct HalfMove {
  T dist{}, time{};
};

template <class T>
HalfMove<T> half_move(const T& v, const T& a, const T& vc, const T& A, const T& J) {
  using std::abs;
  using std::sqrt;
  const T o = v + a * abs(a) / (2 * J);
  const T s = vc >= o ? T(1) : T(-1);
  const T vm = s * v, am = s * a, vcm = s * vc;
  const T x2 = J * (vcm - vm) + am * am / 2;
  State<T> st{T(0), vm, am};
  T t(0);
  if (x2 <= A * A) {
    const T x = sqrt(x2 > T(0) ? x2 : T(0));
    st = advance(st, J, T((x - am) / J));
    st = advance(st, T(-J), T(x / J));
    t = (2 * x - am) / J;
  } else {
    const T h = (vcm - vm - (2 * A * A - am * am) / (2 * J)) / A;
    st = advance(st, J, T((A - am) / J));
    st = advance(st, T(0), h);
    st = advance(st, T(-J), T(A / J));
    t = (2 * A - am) / J + h;
  }
  return {s * st.p, t};
}

// The distance thresholds of a state (v, a) inside the limits (or braked: verify/type4_brake.hpp)
// to the target velocity vt: see the distribution above.
struct Thresholds {
  double direct, stop, up, down, trap[4];
  double at(int k) const {
    const double all[] = {direct, stop, up, down, trap[0], trap[1], trap[2], trap[3]};
    return all[k];
  }
};

inline Thresholds thresholds(double v, double a, double vt, double V, double A, double J) {
  Thresholds t{};
  auto pair = [&](double w) { return half_move(v, a, w, A, J).dist + half_move(w, 0.0, vt, A, J).dist; };
  t.direct = half_move(v, a, vt, A, J).dist;
  t.stop = half_move(v, a, 0.0, A, J).dist + half_move(0.0, 0.0, vt, A, J).dist;
  t.up = pair(V);
  t.down = pair(-V);
  for (int s : {1, -1}) {  // junction distances where half 1 / half 2 becomes a trapezoid
    const double vs = s * v, as = s * a, vts = s * vt;
    const double o = vs + as * std::fabs(as) / (2 * J);
    const double lo = std::max(o, vts);
    const double w1 = std::clamp(vs + (A * A - as * as / 2) / J, std::min(lo, V), V);
    const double w2 = std::clamp(vts + A * A / J, std::min(lo, V), V);
    t.trap[s > 0 ? 0 : 2] = pair(s * w1);
    t.trap[s > 0 ? 1 : 3] = pair(s * w2);
  }
  return t;
}

}  // namespace otg::verify::type4
