// Independent oracle for Type IV (jerk-limited, one DOF, target acceleration 0).
// Written apart from any decision tree; see verify/TYPE4_ORACLE.md for the mathematics.
//
// Method: after the brake pre-trajectory (type4_brake.hpp) the state is inside the limits. Every
// extremal profile is then one of the families
//   [s1-half: Tri | Trap] [Zero at +-vmax]? [s2-half: Tri | Trap]      (paper Fig. 9)
// where a half of sign s moves the acceleration from its start value to a peak s*x (x <= amax),
// holds it for h (Trap: x = amax, h >= 0; Tri: h = 0) and returns to 0, with jerk +-jmax.
// Without a Zero phase s2 = -s1 and the first Tri peak may lie on the "wrong" side of 0 (the
// acceleration then never returns to 0 between the halves: jerk s1, -s1, s1 with a0 -> s1 u ->
// -s1 x2 -> 0, u in [s1 a0, 0)); 40 families in all. Every family is solved for ALL its
// solutions (closed form with a Zero phase, otherwise one univariate
// polynomial of degree <= 6 whose roots in the admissible range are all found by
// type4_roots.hpp). Each solution is turned into phases, integrated exactly and kept if it
// reaches the target and respects the limits. The distinct durations of the kept profiles are
// exactly the boundaries of the set of feasible durations (every kept profile maximizes or
// minimizes the final position among all trajectories of its duration): sorted, they are
// t_min, then (t_begin, t_end) of the inoperative interval(s).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <otg/verify/type4_brake.hpp>
#include <otg/verify/type4_profile.hpp>
#include <otg/verify/type4_roots.hpp>

// Define OTG_TYPE4_ORACLE_TRACE to print why candidate roots are rejected.
#ifdef OTG_TYPE4_ORACLE_TRACE
#include <cstdio>
#define OTG_T4_REJECT(why)                                                              \
  do {                                                                                 \
    std::printf("reject %s: %s\n", name.c_str(), why);                                 \
    return;                                                                            \
  } while (0)
#else
#define OTG_T4_REJECT(why) return
#endif

namespace otg::verify::type4 {

template <class T>
struct Type4Problem {
  T p0{}, v0{}, a0{};
  T pf{}, vf{};
  T vmax{}, amax{}, jmax{};
};

template <class T>
struct Type4Result {
  bool ok = false;           // a profile was found (always, for valid inputs)
  T t_min{};
  bool has_interval = false;
  T t_begin{}, t_end{};      // first inoperative interval (open)
  int intervals = 0;         // number of inoperative intervals (Type IV: <= 1)
  Profile<T> profile;        // the t_min solution (brake + main phases)
  std::vector<T> boundaries; // all distinct valid profile durations, sorted (incl. brake time)
  std::vector<Profile<T>> candidates;  // one valid profile per boundary
  bool odd = true;           // boundary count is odd, as it must be
};

template <class T>
class Type4Oracle {
 public:
  // Tolerances (relative; eps = machine epsilon of T):
  //  lim_tol   = 1e4 eps      limits |a| <= amax, |v| <= vmax and durations >= 0 (a root at a
  //                           family boundary, e.g. x1 = amax, is off by rounding only);
  //  state_tol = 1e5 eps      final state (p, v, a) of a root, relative to the scales of the
  //                           problem. Tight on purpose: the squared equation of Tri-Tri has
  //                           rounding-level values at near-tangencies of the true one, which
  //                           miss the target by ~sqrt(eps) and must be rejected; a true root
  //                           misses by rounding only (a simple root of the polynomial is found
  //                           to full precision; at a double root the residual is quadratic in
  //                           the ~sqrt(eps) error of the root);
  //  merge_tol = 16 sqrt(eps) durations within merge_tol (1 + t) are one boundary (the same
  //                           profile found by two families, or both copies of a double root).
  explicit Type4Oracle(const Type4Problem<T>& q) : q_(q) {
    using std::sqrt;
    const T eps = std::numeric_limits<T>::epsilon();
    lim_tol_ = T(10000) * eps;
    tol_ = T(100000) * eps;
    merge_ = T(16) * sqrt(eps);
    brake_ = brake(State<T>{q.p0, q.v0, q.a0}, q.vmax, q.amax, q.jmax);
    using std::abs;
    const T A = q.amax, V = q.vmax, J = q.jmax;
    vscale_ = V + abs(brake_.end.v) + abs(q.vf) + A * A / J;
    tscale_ = A / J + vscale_ / A;
    rscale_ = A * A + J * vscale_;
  }

  const Brake<T>& brake_part() const { return brake_; }
  const Type4Problem<T>& problem() const { return q_; }

  // Is a trajectory of exactly this duration (counted from the original state) possible?
  // Decided from the boundaries: feasible iff t >= t_min and t is in no open interval.
  bool feasible(const T& duration) const {
    const auto& r = solve();
    if (!r.ok || duration < r.t_min) return false;
    for (std::size_t i = 1; i + 1 < r.boundaries.size(); i += 2)
      if (r.boundaries[i] < duration && duration < r.boundaries[i + 1]) return false;
    return true;
  }

  // All valid profiles (cached after the first call).
  const Type4Result<T>& solve() const {
    if (!solved_) { result_ = compute(); solved_ = true; }
    return result_;
  }

 private:
  Type4Result<T> compute() const {
    using std::abs;
    std::vector<Profile<T>> all;
    enumerate(all);
    std::sort(all.begin(), all.end(),
              [](const Profile<T>& a, const Profile<T>& b) { return a.duration() < b.duration(); });
    Type4Result<T> r;
    for (auto& p : all) {
      const T t = p.duration();
      if (!r.boundaries.empty() && t - r.boundaries.back() <= merge_ * (T(1) + abs(t))) continue;
      r.boundaries.push_back(t);
      r.candidates.push_back(p);
    }
    if (r.boundaries.empty()) return r;
    r.ok = true;
    r.t_min = r.boundaries[0];
    r.profile = r.candidates[0];
    r.odd = (r.boundaries.size() % 2) == 1;
    r.intervals = static_cast<int>((r.boundaries.size() - 1) / 2);
    if (r.intervals > 0) {
      r.has_interval = true;
      r.t_begin = r.boundaries[1];
      r.t_end = r.boundaries[2];
    }
    return r;
  }

  using P = Poly<T>;
  struct PState { P p, v, a; };

  static P abs_coeffs(P p) {
    using std::abs;
    for (int i = 0; i <= p.deg; ++i) p.c[static_cast<std::size_t>(i)] = abs(p.c[static_cast<std::size_t>(i)]);
    return p;
  }

  static PState padvance(const PState& s, const T& j, const P& t) {
    PState r;
    r.p = s.p + t * (s.v + t * (s.a / T(2) + t * (j / T(6))));
    r.v = s.v + t * (s.a + t * (j / T(2)));
    r.a = s.a + t * j;
    return r;
  }

  static const char* half_name(int s, bool trap) {
    if (s > 0) return trap ? "PosTrap" : "PosTri";
    return trap ? "NegTrap" : "NegTri";
  }

  // Turn numeric phases into a profile and keep it if it is a valid solution.
  void consider(std::vector<Phase<T>> ph, const std::string& name, std::vector<Profile<T>>& out) const {
    using std::abs;
    using std::max;
    const T A = q_.amax, V = q_.vmax;
    const State<T> s0 = brake_.end;
    T tsum(0);
    for (auto& x : ph) {
      if (x.duration < T(0)) {
        // a slightly negative duration is a rounding of 0; the profile is checked below anyway
        if (x.duration < -lim_tol_ * tscale_) OTG_T4_REJECT("negative duration");
        x.duration = T(0);
      }
      tsum += x.duration;
    }
    Profile<T> prof;
    prof.name = name;
    prof.phases = brake_.phases;
    prof.brake_phases = static_cast<int>(brake_.phases.size());
    for (const auto& x : ph)
      if (x.duration > T(0)) prof.phases.push_back(x);
    // checks on the main part
    Profile<T> m;
    for (std::size_t i = static_cast<std::size_t>(prof.brake_phases); i < prof.phases.size(); ++i)
      m.phases.push_back(prof.phases[i]);
    const State<T> e = m.integrate(s0);
    // rounding of a phase-end acceleration (~eps A) propagates over the remaining time: A t in
    // v and A t^2 in p (long Zero phases after long brakes)
    const T tt = tsum + tscale_;
    const T pscale = T(1) + abs(s0.p) + abs(q_.pf) + vscale_ * tt + A * tt * tt;
    if (abs(e.p - q_.pf) > tol_ * pscale) OTG_T4_REJECT("final p");
    if (abs(e.v - q_.vf) > tol_ * (vscale_ + A * tt)) OTG_T4_REJECT("final v");
    if (abs(e.a) > tol_ * A) OTG_T4_REJECT("final a");
    const Extremes<T> x = extremes(m, s0, 0);
    if (x.a_abs > A * (T(1) + lim_tol_)) OTG_T4_REJECT("|a| > amax");
    if (!velocity_ok(m, s0, V, T(lim_tol_ * (vscale_ + A * tt)))) OTG_T4_REJECT("|v| > vmax");
    out.push_back(std::move(prof));
  }

  void enumerate(std::vector<Profile<T>>& out) const {
    using std::abs;
    using std::max;
    using std::sqrt;
    const T A = q_.amax, V = q_.vmax, J = q_.jmax;
    const State<T> s0 = brake_.end;
    const T a0 = s0.a, v0 = s0.v, p0 = s0.p, pf = q_.pf, vf = q_.vf;
    const P u = P::x();
    for (int s1 : {1, -1}) {
      const T S1(s1);
      // signed peak u = s1 * a_peak1 of the first arc: u >= s1 a0 (jerk s1 J moves a from a0 to
      // s1 u). Without a Zero phase u may be negative (a does not return to 0 between the arcs:
      // jerk pattern s1, -s1, s1 with the middle arc from s1 u to -s1 x2); with one, u >= 0.
      const T lo1 = S1 * a0;
      // ---------------- no Zero phase: s2 = -s1 ----------------
      {
        const int s2 = -s1;
        const T S2(s2);
        // Tri-Tri: u = x1, w = x2 = sqrt(R(u))
        {
          PState st{P(p0), P(v0), P(a0)};
          st = padvance(st, S1 * J, (u - P(S1 * a0)) / J);
          st = padvance(st, -S1 * J, u / J);
          const P R = (P(vf) - st.v) * (S2 * J);
          const P Pp = st.p - P(pf);
          const P Q = st.v * (T(2) / J) + R * (S2 / (J * J));
          const P Sq = Pp * Pp - Q * Q * R;
          // P + Q w = 0 squared: (P + Q w)(P - Q w) = P^2 - Q^2 R. When that product vanishes
          // identically one factor does (e.g. rest to rest over distance 0, where the mirror
          // branch w = -sqrt(R) solves for every u); then the physical branch P + Q w = 2 Q w
          // vanishes only at roots of Q or R, which are the candidates instead.
          std::vector<T> xs = real_roots(Sq, lo1, A);
          bool vanishes = true;  // every coefficient of Sq at the rounding level of its terms
          {
            const P aP = abs_coeffs(Pp), aQ = abs_coeffs(Q), aR = abs_coeffs(R);
            const P mag = aP * aP + aQ * aQ * aR;
            const T eps = std::numeric_limits<T>::epsilon();
            for (int i = 0; i <= Sq.deg; ++i)
              if (abs(Sq.c[static_cast<std::size_t>(i)]) > T(64) * eps * mag.c[static_cast<std::size_t>(i)]) vanishes = false;
          }
          if (vanishes) {
            for (const T& x : real_roots(Q, lo1, A)) xs.push_back(x);
            for (const T& x : real_roots(R, lo1, A)) xs.push_back(x);
            xs.push_back(lo1);
            xs.push_back(A);
          }
          for (const T& x1 : xs) {
            const T Rv = R(x1);
            if (Rv < -lim_tol_ * rscale_) continue;
            const T x2 = sqrt(max(T(0), Rv));
            consider({{S1 * J, (x1 - S1 * a0) / J}, {-S1 * J, (x1 + x2) / J}, {-S2 * J, x2 / J}},
                     std::string(half_name(s1, false)) + half_name(s2, false), out);
          }
        }
        // Trap-Tri: x1 = A, u = x2 in [0, A], h1 from the velocity equation
        if (A >= S1 * a0) {
          const P h1 = (P(vf - v0 - S1 * (2 * A * A - a0 * a0) / (2 * J)) - u * u * (S2 / J)) / (S1 * A);
          PState st{P(p0), P(v0), P(a0)};
          st = padvance(st, S1 * J, P((A - S1 * a0) / J));
          st = padvance(st, T(0), h1);
          st = padvance(st, -S1 * J, P(A / J));
          st = padvance(st, S2 * J, u / J);
          st = padvance(st, -S2 * J, u / J);
          for (const T& x2 : real_roots(st.p - P(pf), T(0), A)) {
            consider({{S1 * J, (A - S1 * a0) / J}, {T(0), h1(x2)}, {-S1 * J, (A + x2) / J}, {-S2 * J, x2 / J}},
                     std::string(half_name(s1, true)) + half_name(s2, false), out);
          }
        }
        // Tri-Trap: u = x1, x2 = A, h2 from the velocity equation
        {
          PState st{P(p0), P(v0), P(a0)};
          st = padvance(st, S1 * J, (u - P(S1 * a0)) / J);
          st = padvance(st, -S1 * J, u / J);
          const P h2 = (P(vf - S2 * A * A / J) - st.v) / (S2 * A);
          st = padvance(st, S2 * J, P(A / J));
          st = padvance(st, T(0), h2);
          st = padvance(st, -S2 * J, P(A / J));
          for (const T& x1 : real_roots(st.p - P(pf), lo1, A)) {
            consider({{S1 * J, (x1 - S1 * a0) / J}, {-S1 * J, (x1 + A) / J}, {T(0), h2(x1)}, {-S2 * J, A / J}},
                     std::string(half_name(s1, false)) + half_name(s2, true), out);
          }
        }
        // Trap-Trap: u = h1, h2 linear in h1
        if (A >= S1 * a0) {
          const T c = vf - v0 - S1 * (2 * A * A - a0 * a0) / (2 * J) - S2 * A * A / J;
          const P h2 = (P(c) - u * (S1 * A)) / (S2 * A);
          PState st{P(p0), P(v0), P(a0)};
          st = padvance(st, S1 * J, P((A - S1 * a0) / J));
          st = padvance(st, T(0), u);
          st = padvance(st, -S1 * J, P(A / J));
          st = padvance(st, S2 * J, P(A / J));
          st = padvance(st, T(0), h2);
          st = padvance(st, -S2 * J, P(A / J));
          const P f = st.p - P(pf);
          // h1 >= 0 and h2 = h1 + const >= 0; the roots of a quadratic are bounded by Cauchy
          T bound(0);
          for (int i = 0; i < f.deg; ++i) bound = max(bound, T(abs(f.c[i]) / abs(f.c[f.deg])));
          if (f.deg >= 1) {
            for (const T& h1 : real_roots(f, T(0), T(1 + bound))) {
              consider({{S1 * J, (A - S1 * a0) / J}, {T(0), h1}, {-S1 * J, 2 * A / J}, {T(0), h2(h1)}, {-S2 * J, A / J}},
                       std::string(half_name(s1, true)) + half_name(s2, true), out);
            }
          }
        }
      }
      // ---------------- with a Zero phase at vc = +-V (closed form) ----------------
      for (const T& vc : {V, T(-V)}) {
        for (int s2 : {1, -1}) {
          const T S2(s2);
          for (int trap1 = 0; trap1 < 2; ++trap1) {
            std::vector<Phase<T>> h1ph;
            if (!trap1) {
              const T r = S1 * J * (vc - v0) + a0 * a0 / 2;
              if (r < -lim_tol_ * rscale_) continue;
              const T x1 = sqrt(max(T(0), r));
              h1ph = {{S1 * J, (x1 - S1 * a0) / J}, {-S1 * J, x1 / J}};
            } else {
              const T h1 = (vc - v0 - S1 * (2 * A * A - a0 * a0) / (2 * J)) / (S1 * A);
              h1ph = {{S1 * J, (A - S1 * a0) / J}, {T(0), h1}, {-S1 * J, A / J}};
            }
            for (int trap2 = 0; trap2 < 2; ++trap2) {
              std::vector<Phase<T>> h2ph;
              if (!trap2) {
                const T r = S2 * J * (vf - vc);
                if (r < -lim_tol_ * rscale_) continue;
                const T x2 = sqrt(max(T(0), r));
                h2ph = {{S2 * J, x2 / J}, {-S2 * J, x2 / J}};
              } else {
                const T h2 = (vf - vc - S2 * A * A / J) / (S2 * A);
                h2ph = {{S2 * J, A / J}, {T(0), h2}, {-S2 * J, A / J}};
              }
              // position without the Zero phase
              State<T> s = s0;
              for (const auto& x : h1ph) s = advance(s, x.jerk, x.duration);
              for (const auto& x : h2ph) s = advance(s, x.jerk, x.duration);
              const T tc = (pf - s.p) / vc;
              std::vector<Phase<T>> ph = h1ph;
              ph.push_back({T(0), tc});
              for (const auto& x : h2ph) ph.push_back(x);
              consider(ph, std::string(half_name(s1, trap1)) + "Zero" + half_name(s2, trap2), out);
            }
          }
        }
      }
    }
  }

  Type4Problem<T> q_;
  Brake<T> brake_;
  T lim_tol_, tol_, merge_;
  T vscale_, tscale_, rscale_;  // scales of velocities, durations and squared accelerations
  mutable bool solved_ = false;
  mutable Type4Result<T> result_;
};

}  // namespace otg::verify::type4

#undef OTG_T4_REJECT
