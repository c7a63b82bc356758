// Type IV oracle: the brake pre-trajectory for states outside the limits.
//
// Convention (derived from the reference data, shared/reference/README.md; it reproduces all
// 20000 + 60000 reference durations, see verify/TYPE4_ORACLE.md):
//
//  1. Acceleration: if |a0| > amax, apply jerk -sign(a0) jmax until |a| = amax.
//  2. Velocity: let o = v + a|a| / (2 jmax) be the velocity at which the state comes to a = 0
//     under full jerk. If o > vmax or v > vmax (else mirrored: o < -vmax or v < -vmax; the side
//     of o is checked first), apply jerk -jmax, and hold a = -amax once it is reached, until the
//     EARLIER of
//       (i)  v = vmax                                 (the velocity is inside again), or
//       (ii) v - a^2 / (2 jmax) = -vmax with a < 0    (braking any longer would make the state
//                                                      overshoot the opposite limit -vmax).
//     A brake may therefore end at |v| > vmax (case ii, or |a| small): the velocity is then on
//     its way back in, and the main profile starts from there (type4_profile.hpp:velocity_ok).
//  3. Everything else is planned time-optimally from the state after the brake; the brake time
//     is part of t_min and of the interval ends.
//
// At most three phases: [-J to amax] [-J] [hold -amax] (the first two merge when both apply).
#pragma once

#include <cmath>
#include <vector>

#include <otg/verify/type4_profile.hpp>

namespace otg::verify::type4 {

enum class BrakeKind {
  none,          // state inside the limits
  accel,         // only step 1
  velocity,      // step 2 ended by (i) v = vmax
  overshoot,     // step 2 ended by (ii)
};

template <class T>
struct Brake {
  std::vector<Phase<T>> phases;
  State<T> end;                 // state after the brake (start of the main profile)
  BrakeKind kind = BrakeKind::none;
  bool hold = false;            // step 2 reached -amax and held it
};

template <class T>
Brake<T> brake(const State<T>& s0, const T& V, const T& A, const T& J) {
  using std::abs;
  using std::sqrt;
  Brake<T> b;
  auto overshoot = [&](const State<T>& x) { return x.v + x.a * abs(x.a) / (2 * J); };
  // mirror so that the velocity brake (if any) acts downwards: sg = -1 for the lower limit
  T sg(1);
  {
    const T o = overshoot(s0);
    if (o < -V || (!(o > V) && s0.v < -V)) sg = T(-1);
  }
  State<T> s{sg * s0.p, sg * s0.v, sg * s0.a};
  auto push = [&](const T& j, const T& t) {
    if (t > T(0)) {
      b.phases.push_back({j == T(0) ? T(0) : T(sg * j), t});
      s = advance(s, j, t);
    }
  };
  // 1. acceleration beyond the limit: full jerk towards zero until |a| = A
  if (s.a > A) {
    push(-J, (s.a - A) / J);
    s.a = A;  // exactly (the rounding of the division must not leave a > A)
    b.kind = BrakeKind::accel;
  } else if (s.a < -A) {
    push(J, (-A - s.a) / J);
    s.a = -A;
    b.kind = BrakeKind::accel;
  }
  // 2. velocity beyond +V or bound to overshoot it
  if (overshoot(s) > V || s.v > V) {
    auto root = [](const T& d) { return d > T(0) ? T(sqrt(d)) : T(0); };
    const T t_amin = (s.a + A) / J;                               // -J until a = -A
    const T t_v = (s.a + root(s.a * s.a + 2 * J * (s.v - V))) / J;  // -J until v = V (falling)
    const T d_o = s.a * s.a / 2 + J * (s.v + V);
    const bool has_o = d_o >= T(0);  // always here (v > V, or a > 0 and v > V - a^2/2J)
    const T t_o = has_o ? T((s.a + sqrt(d_o)) / J) : T(0);          // -J until v - a^2/2J = -V
    const bool by_o = has_o && t_o < t_v;
    const T t_stop = by_o ? t_o : t_v;
    if (t_stop <= t_amin) {
      push(-J, t_stop);
    } else {
      push(-J, t_amin);
      s.a = -A;
      b.hold = true;
      const T h_v = (s.v - V) / A;                       // hold until v = V
      const T h_o = (s.v - A * A / (2 * J) + V) / A;     // hold until v - A^2/2J = -V
      const bool ho = h_o < h_v;
      push(T(0), ho ? h_o : h_v);
      b.kind = ho ? BrakeKind::overshoot : BrakeKind::velocity;
    }
    if (!b.hold) b.kind = by_o ? BrakeKind::overshoot : BrakeKind::velocity;
  }
  b.end = State<T>{sg * s.p, sg * s.v, sg * s.a};
  return b;
}

}  // namespace otg::verify::type4
