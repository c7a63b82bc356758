// Type IV oracle, fixed duration: the final positions reachable in exactly a given time.
//
// For a duration T (counted from the original state, brake included) the final positions
// reachable with final (vf, 0) within the limits form an interval [pmin(T), pmax(T)] (linear
// dynamics, convex constraints; verify/TYPE4_ORACLE.md), and T is feasible iff pf lies in it.
// pmax(T) is attained by a maximizer, pmin(T) by a minimizer, and both are members of the
// minimum-time oracle's 40 families (type4_oracle.hpp) with the duration fixed instead of the
// position: every family then has two unknowns for two equations (duration and velocity), in
// closed form. So pmin(T) and pmax(T) are the smallest and largest final positions among the
// valid family members of duration T. This gives an independent answer to "is T feasible?",
// which the minimum-time oracle, knowing only the boundaries of the feasible set, cannot give
// where a boundary is double (an isolated feasible duration, a hole of width 0).
//
// Families after the brake, main duration tau, state (p0, v0, a0), signs s1 (first half) and
// s2 (second half); C = a0^2/2 + s1 J (vf - v0):
//   Tri-Tri   (s2 = -s1): u + w = K = (J tau + s1 a0) / 2 and u^2 - w^2 = C, so
//             u - w = C / K (linear);
//   Trap-Tri  (s2 = -s1): h1 = (E + s1 w^2 / J) / (s1 A), E = vf - v0 - s1 (2A^2 - a0^2)/(2J),
//             and the duration give w^2 + 2 A w + A J ((2A - s1 a0)/J + s1 E / A - tau) = 0;
//   Tri-Trap  (s2 = -s1): h2 = (2u^2 - a0^2)/(2JA) - A/J - s1 (vf - v0)/A and the duration
//             give 2u^2 + 4Au + 2A^2 - 2 s1 A a0 - 2 s1 J (vf - v0) - a0^2 - 2 J A tau = 0;
//   Trap-Trap (s2 = -s1): h2 = h1 - s1 c / A (c of type4_oracle.hpp), the duration gives h1;
//   Zero at vc = +-V (s1, s2 free): both halves fixed (closed forms), tc = tau - their durations.
// Each member is validated like the minimum-time oracle's profiles (MainCheck) and its final
// position taken.
#pragma once

#include <cmath>
#include <vector>

#include <otg/verify/type4_brake.hpp>
#include <otg/verify/type4_oracle.hpp>
#include <otg/verify/type4_profile.hpp>

namespace otg::verify::type4 {

template <class T>
struct Reach {
  bool ok = false;  // some trajectory of this duration ends at (vf, 0)
  T pmin{}, pmax{};
};

template <class T>
class Type4Reach : private BrakedProblem<T> {
  using Base = BrakedProblem<T>;
  using Base::brake_;
  using Base::brake_time_;
  using Base::check_;
  using Base::q_;

 public:
  explicit Type4Reach(const Type4Problem<T>& q) : Base(q) {}

  // [pmin(T), pmax(T)] for the duration T counted from the original state.
  Reach<T> at(const T& duration) const {
    Reach<T> r;
    const T tau = duration - brake_time_;
    if (tau < T(0)) return r;
    auto take = [&](std::vector<Phase<T>> ph) {
      Profile<T> m;
      T tsum;
      State<T> e;
      if (*check_.check(ph, brake_.end, m, tsum, e)) return;
      using std::abs;
      // the duration must be tau (a phase clamped from a negative rounding keeps it so)
      if (abs(tsum - tau) > check_.lim_tol * (check_.tscale + tau)) return;
      if (!r.ok || e.p < r.pmin) r.pmin = e.p;
      if (!r.ok || e.p > r.pmax) r.pmax = e.p;
      r.ok = true;
    };
    members(tau, take);
    return r;
  }

  // Is pf reachable in exactly this duration? Within the final-position tolerance of the
  // minimum-time oracle (1e5 eps of the position scale): at a boundary of the feasible set
  // pf = pmin(T) or pmax(T), decided by rounding.
  bool feasible(const T& duration) const {
    const Reach<T> r = at(duration);
    if (!r.ok) return false;
    const T tol = check_.tol * check_.pscale(brake_.end, q_.pf, T(duration - brake_time_));
    return r.pmin - tol <= q_.pf && q_.pf <= r.pmax + tol;
  }

  const T& brake_time() const { return brake_time_; }
  // The problem's time scale (MainCheck::tscale): amax / jmax + velocity scale / amax.
  const T& time_scale() const { return check_.tscale; }

 private:
  template <class Take>
  void members(const T& tau, const Take& take) const {
    using std::max;
    using std::sqrt;
    const T A = q_.amax, V = q_.vmax, J = q_.jmax, vf = q_.vf;
    const State<T> s0 = brake_.end;
    const T a0 = s0.a, v0 = s0.v;
    auto roots = [](const T& b, const T& c, T out[2]) {  // x^2 + b x + c = 0, real roots
      const T disc = b * b / 4 - c;
      if (disc < T(0)) return 0;
      const T r = sqrt(disc);
      out[0] = -b / 2 - r;
      out[1] = -b / 2 + r;
      return 2;
    };
    take({});  // no phase: the braked state is the target state (tau = 0 only)
    for (int s1 : {1, -1}) {
      const T S1(s1);
      // ---------------- no Zero phase: s2 = -s1 ----------------
      {  // Tri-Tri
        const T K = (J * tau + S1 * a0) / 2;
        const T C = a0 * a0 / 2 + S1 * J * (vf - v0);
        if (K > T(0)) {
          const T d = C / K;
          const T u = (K + d) / 2, w = (K - d) / 2;
          take({{S1 * J, (u - S1 * a0) / J}, {-S1 * J, (u + w) / J}, {S1 * J, w / J}});
        }
      }
      const T E = vf - v0 - S1 * (2 * A * A - a0 * a0) / (2 * J);
      {  // Trap-Tri
        T ws[2];
        const int n = roots(2 * A, A * J * ((2 * A - S1 * a0) / J + S1 * E / A - tau), ws);
        for (int k = 0; k < n; ++k) {
          const T w = ws[k];
          const T h1 = (E + S1 * w * w / J) / (S1 * A);
          take({{S1 * J, (A - S1 * a0) / J}, {T(0), h1}, {-S1 * J, (A + w) / J}, {S1 * J, w / J}});
        }
      }
      {  // Tri-Trap
        T us[2];
        const T c0 = 2 * A * A - 2 * S1 * A * a0 - 2 * S1 * J * (vf - v0) - a0 * a0 - 2 * J * A * tau;
        const int n = roots(2 * A, c0 / 2, us);
        for (int k = 0; k < n; ++k) {
          const T u = us[k];
          const T h2 = (2 * u * u - a0 * a0) / (2 * J * A) - A / J - S1 * (vf - v0) / A;
          take({{S1 * J, (u - S1 * a0) / J}, {-S1 * J, (u + A) / J}, {T(0), h2}, {S1 * J, A / J}});
        }
      }
      {  // Trap-Trap
        const T c = E + S1 * A * A / J;  // vf - v0 - s1 (2A^2 - a0^2)/(2J) - s2 A^2/J
        const T h1 = (tau - (4 * A - S1 * a0) / J + S1 * c / A) / 2;
        const T h2 = h1 - S1 * c / A;
        take({{S1 * J, (A - S1 * a0) / J}, {T(0), h1}, {-S1 * J, 2 * A / J}, {T(0), h2}, {S1 * J, A / J}});
      }
      // ---------------- with a Zero phase at vc = +-V ----------------
      for (const T& vc : {V, T(-V)}) {
        for (int s2 : {1, -1}) {
          for (int trap1 = 0; trap1 < 2; ++trap1) {
            std::vector<Phase<T>> ph, h2;
            if (!check_.half_phases(v0, a0, vc, s1, trap1, ph)) continue;
            T t1(0);
            for (const auto& x : ph) t1 += x.duration;
            for (int trap2 = 0; trap2 < 2; ++trap2) {
              if (!check_.half_phases(vc, T(0), vf, s2, trap2, h2)) continue;
              T t2(0);
              for (const auto& x : h2) t2 += x.duration;
              std::vector<Phase<T>> all = ph;
              all.push_back({T(0), T(tau - t1 - t2)});
              for (const auto& x : h2) all.push_back(x);
              take(all);
            }
          }
        }
      }
    }
  }

};

// The feasible set of durations from the minimum-time oracle's boundaries, read by probing the
// gaps between them (the feasibility is constant on each gap). Unlike the parity of the
// boundary list, this also reads a boundary of multiplicity two: an isolated feasible t_min
// (feasible set {t_min} u [t_end, inf), e.g. a target exactly at the end of a forced brake) or
// a hole of width 0 (a tangency). Each gap is probed at 1/4, 1/2 and 3/4 of its width, the
// durations after the last boundary at twice it (at least one time scale after it): probes
// that disagree (a boundary missed), or an infeasible tail, make the reading inconsistent.
template <class T>
struct Reading {
  bool ok = false;          // some profile (t_min exists)
  bool consistent = true;   // the probes agree with the boundaries
  int intervals = 0;        // infeasible gaps (Type IV: at most one)
  T t_min{}, t_begin{}, t_end{};  // t_min, and the first inoperative interval
  bool has_interval = false;
};

template <class T>
Reading<T> read_boundaries(const std::vector<T>& b, const Type4Reach<T>& reach) {
  Reading<T> r;
  const std::size_t n = b.size();
  r.ok = n > 0;
  if (!r.ok) return r;
  r.t_min = b[0];
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const T w = b[k + 1] - b[k];
    const bool f = reach.feasible(T(b[k] + w / 2));
    if (reach.feasible(T(b[k] + w / 4)) != f || reach.feasible(T(b[k] + 3 * w / 4)) != f) r.consistent = false;
    if (f) continue;
    if (++r.intervals == 1) {
      r.has_interval = true;
      r.t_begin = b[k];
      r.t_end = b[k + 1];
    }
  }
  using std::max;
  if (!reach.feasible(T(b[n - 1] + max(b[n - 1], reach.time_scale())))) r.consistent = false;
  return r;
}

}  // namespace otg::verify::type4
