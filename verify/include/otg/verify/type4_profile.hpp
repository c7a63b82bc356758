// Type IV oracle: piecewise-constant-jerk profiles, their exact integration and limit checks.
//
// A profile is a list of phases (jerk, duration). The oracle's profiles are a brake
// pre-trajectory (type4_brake.hpp, 0..3 phases) followed by at most 7 phases
//   [s1 J, 0, -s1 J, 0, s2 J, 0, -s2 J]
// i.e. two acceleration "halves" (a triangle or trapezoid of sign s1, resp. s2, each ending at
// a = 0) around an optional constant-velocity phase (paper Fig. 9). Integration is exact
// (cubic polynomials per phase, evaluated in each phase's local time).
#pragma once

#include <limits>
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

// The checks of a main profile (after the brake) that both oracles apply, fixed-duration
// (type4_reach.hpp) and minimum-time (type4_oracle.hpp): durations >= 0, final v = vf and
// a = 0, |a| <= A and the velocity limit (velocity_ok). Tolerances, relative to the problem's
// scales (eps = machine epsilon of T): limits and negative durations lim_tol = 1e4 eps (a root
// at a family boundary, e.g. x1 = amax, is off by rounding only), final state tol = 1e5 eps
// (see type4_oracle.hpp). The final position is left to the caller. `v_brake`: the largest
// velocity of the brake that led to s0 (0 without one); s0 carries its rounding (a brake from
// 694 amax passes 7.7e4 m/s and ends at 0.16 m/s, a few eps of 7.7e4 off, and the main profile
// then peaks at vmax plus that rounding), so it is one of the velocity scales.
template <class T>
struct MainCheck {
  T vf{}, V{}, A{}, J{};
  T lim_tol{}, tol{};
  T vscale{}, tscale{}, rscale{};  // scales of velocities, durations and squared accelerations

  MainCheck(const State<T>& s0, const T& vf_, const T& V_, const T& A_, const T& J_, const T& v_brake = T(0))
      : vf(vf_), V(V_), A(A_), J(J_) {
    using std::abs;
    const T eps = std::numeric_limits<T>::epsilon();
    lim_tol = T(10000) * eps;
    tol = T(100000) * eps;
    vscale = V + abs(s0.v) + abs(vf) + A * A / J + v_brake;
    tscale = A / J + vscale / A;
    rscale = A * A + J * vscale;
  }

  // Scale of the final position of a main part of duration tsum from s0 to pf: rounding of a
  // phase-end acceleration (~eps A) propagates over the remaining time, A t in v and A t^2 in p
  // (long Zero phases after long brakes).
  T pscale(const State<T>& s0, const T& pf, const T& tsum) const {
    using std::abs;
    const T tt = tsum + tscale;
    return T(1) + abs(s0.p) + abs(pf) + vscale * tt + A * tt * tt;
  }

  // The phases of one acceleration half of sign s from velocity v and acceleration a to
  // (vt, 0): a triangle (trap = false, peak x = sqrt(s J (vt - v) + a^2/2)) or a trapezoid
  // (trap = true, peak A, constant-acceleration phase from the velocity balance). False when
  // the triangle's peak is imaginary beyond rounding; a trapezoid's negative plateau is left to
  // check().
  bool half_phases(const T& v, const T& a, const T& vt, int s, bool trap, std::vector<Phase<T>>& ph) const {
    using std::max;
    using std::sqrt;
    const T S(s);
    if (!trap) {
      const T r = S * J * (vt - v) + a * a / 2;
      if (r < -lim_tol * rscale) return false;
      const T x = sqrt(max(T(0), r));
      ph = {{S * J, (x - S * a) / J}, {-S * J, x / J}};
    } else {
      const T h = (vt - v - S * (2 * A * A - a * a) / (2 * J)) / (S * A);
      ph = {{S * J, (A - S * a) / J}, {T(0), h}, {-S * J, A / J}};
    }
    return true;
  }

  // Main phases `ph` from s0: clamps durations negative within rounding to 0 and drops empty
  // phases, writes the profile's phases, its duration and its end state; "" when valid, else
  // the reason.
  const char* check(std::vector<Phase<T>>& ph, const State<T>& s0, Profile<T>& m, T& tsum, State<T>& e) const {
    using std::abs;
    tsum = T(0);
    for (auto& x : ph) {
      if (x.duration < T(0)) {
        // a slightly negative duration is a rounding of 0; the profile is checked below anyway
        if (x.duration < -lim_tol * tscale) return "negative duration";
        x.duration = T(0);
      }
      tsum += x.duration;
    }
    m.phases.clear();
    for (const auto& x : ph)
      if (x.duration > T(0)) m.phases.push_back(x);
    e = m.integrate(s0);
    const T tt = tsum + tscale;
    if (abs(e.v - vf) > tol * (vscale + A * tt)) return "final v";
    if (abs(e.a) > tol * A) return "final a";
    const Extremes<T> x = extremes(m, s0, 0);
    if (x.a_abs > A * (T(1) + lim_tol)) return "|a| > amax";
    if (!velocity_ok(m, s0, V, T(lim_tol * (vscale + A * tt)))) return "|v| > vmax";
    return "";
  }
};

}  // namespace otg::verify::type4
