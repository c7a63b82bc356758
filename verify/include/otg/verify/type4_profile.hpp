// Type IV oracle: piecewise-constant-jerk profiles, their exact integration and limit checks.
//
// A profile is a list of phases (jerk, duration). The oracle's profiles are a brake
// pre-trajectory (type4_brake.hpp, 0..3 phases) followed by at most 7 phases
//   [s1 J, 0, -s1 J, 0, s2 J, 0, -s2 J]
// i.e. two acceleration "halves" (a triangle or trapezoid of sign s1, resp. s2, each ending at
// a = 0) around an optional constant-velocity phase (paper Fig. 9). Integration is exact
// (cubic polynomials per phase, evaluated in each phase's local time).
#pragma once

#include <string>
#include <vector>

namespace otg::verify::type4 {

template <class T>
struct State {
  T p{}, v{}, a{};
};

template <class T>
struct Phase {
  T jerk{};
  T duration{};
};

// State after a phase of constant jerk j lasting t.
template <class T>
State<T> advance(const State<T>& s, const T& j, const T& t) {
  State<T> r;
  r.p = s.p + t * (s.v + t * (s.a / 2 + t * j / 6));
  r.v = s.v + t * (s.a + t * j / 2);
  r.a = s.a + t * j;
  return r;
}

template <class T>
struct Profile {
  std::string name;               // family of the main part, e.g. "PosTrapZeroNegTri"
  std::vector<Phase<T>> phases;   // brake phases first, then the main phases
  int brake_phases = 0;           // how many leading phases belong to the brake

  T duration() const {
    T t(0);
    for (const auto& ph : phases) t += ph.duration;
    return t;
  }
  T brake_duration() const {
    T t(0);
    for (int i = 0; i < brake_phases; ++i) t += phases[static_cast<std::size_t>(i)].duration;
    return t;
  }
  State<T> integrate(const State<T>& s0) const {
    State<T> s = s0;
    for (const auto& ph : phases) s = advance(s, ph.jerk, ph.duration);
    return s;
  }
  // State at time t from the start (clamped to [0, duration]).
  State<T> at(const State<T>& s0, T t) const {
    State<T> s = s0;
    for (const auto& ph : phases) {
      if (t <= ph.duration) return advance(s, ph.jerk, t);
      s = advance(s, ph.jerk, ph.duration);
      t -= ph.duration;
    }
    return s;
  }
};

// Largest |v| and |a| over the phases [first, end) of a profile started in s0, exactly: |a| is
// extreme at phase ends, |v| at phase ends or where a crosses 0 inside a phase.
template <class T>
struct Extremes {
  T v_abs{0}, a_abs{0};
};

template <class T>
Extremes<T> extremes(const Profile<T>& prof, const State<T>& s0, int first) {
  using std::abs;
  using std::max;
  Extremes<T> e;
  State<T> s = s0;
  for (int i = 0; i < static_cast<int>(prof.phases.size()); ++i) {
    const auto& ph = prof.phases[static_cast<std::size_t>(i)];
    const State<T> n = advance(s, ph.jerk, ph.duration);
    if (i >= first) {
      e.a_abs = max(e.a_abs, max(abs(s.a), abs(n.a)));
      e.v_abs = max(e.v_abs, max(abs(s.v), abs(n.v)));
      if (ph.jerk != T(0) && ((s.a < T(0) && n.a > T(0)) || (s.a > T(0) && n.a < T(0)))) {
        const T tz = -s.a / ph.jerk;  // a(tz) = 0 inside the phase
        e.v_abs = max(e.v_abs, abs(advance(s, ph.jerk, tz).v));
      }
    }
    s = n;
  }
  return e;
}

// Velocity limit of a main profile that may start outside it (a brake leaves |v| > V only on the
// way back in, see type4_brake.hpp): before |v| first reaches V, |v| must not exceed |v(0)|;
// from then on |v| <= V. Both within the absolute slack.
template <class T>
bool velocity_ok(const Profile<T>& prof, const State<T>& s0, const T& V, const T& slack) {
  using std::abs;
  using std::sqrt;
  const T lim = V + slack;
  const T lim0 = abs(s0.v) + slack;
  bool in = abs(s0.v) <= lim;
  State<T> s = s0;
  auto vmax_on = [&](const State<T>& st, const Phase<T>& ph, const T& t0, const T& t1) {
    // max |v| over [t0, t1] of the phase started in st
    T m = abs(advance(st, ph.jerk, t0).v);
    const T e = abs(advance(st, ph.jerk, t1).v);
    if (e > m) m = e;
    if (ph.jerk != T(0)) {
      const T tz = -st.a / ph.jerk;
      if (t0 < tz && tz < t1) {
        const T z = abs(advance(st, ph.jerk, tz).v);
        if (z > m) m = z;
      }
    }
    return m;
  };
  for (const auto& ph : prof.phases) {
    T t_in(0);
    if (!in) {
      // earliest t in [0, d] with |v(t)| <= V: v(t) = v + a t + j t^2 / 2 crosses sign(v) V
      const T target = s.v > T(0) ? V : T(-V);
      const T a2 = ph.jerk / 2, b = s.a, c = s.v - target;
      T best(-1);
      auto take = [&](const T& t) {
        if (t >= T(0) && t <= ph.duration && (best < T(0) || t < best)) best = t;
      };
      if (a2 == T(0)) {
        if (b != T(0)) take(-c / b);
      } else {
        const T disc = b * b - 4 * a2 * c;
        if (disc >= T(0)) {
          const T r = sqrt(disc);
          take((-b - r) / (2 * a2));
          take((-b + r) / (2 * a2));
        }
      }
      const T until = best >= T(0) ? best : ph.duration;
      if (vmax_on(s, ph, T(0), until) > lim0) return false;
      if (best >= T(0)) { in = true; t_in = best; }
    }
    if (in && vmax_on(s, ph, t_in, ph.duration) > lim) return false;
    s = advance(s, ph.jerk, ph.duration);
  }
  return true;
}

}  // namespace otg::verify::type4
