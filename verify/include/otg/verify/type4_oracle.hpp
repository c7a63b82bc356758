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

// A problem with its brake pre-trajectory (type4_brake.hpp) and the checks of the main part
// that starts at the brake's end: what both oracles, minimum-time (Type4Oracle) and
// fixed-duration (Type4Reach, type4_reach.hpp), build on.
//
// The main part is solved with the acceleration limit lowered to what a main profile can reach
// at all (main_amax): the feasible profiles are the same, and the families' tolerances (scales
// A^2 / J, A / J of MainCheck) follow the accelerations the motion can use, not a limit beyond
// them (with amax^2 / jmax = 2e16 m/s at vmax = 0.93 they would take every final position for
// reached).
template <class T>
struct BrakedProblem {
  explicit BrakedProblem(const Type4Problem<T>& q)
      : q_(q),
        brake_(brake(State<T>{q.p0, q.v0, q.a0}, q.vmax, q.amax, q.jmax)),
        check_(brake_.end, q.vf, q.vmax, main_amax(q, brake_.end), q.jmax, brake_velocity(q, brake_)) {
    q_.amax = check_.A;
    for (const auto& ph : brake_.phases) brake_time_ += ph.duration;
  }

  // An upper bound of |a| on every main profile from s0, or amax if that is lower. The
  // velocities of a main profile lie in [-W, W], W = max(vmax, |v0| + a0^2 / (2 jmax)) (inside
  // the limits it stays there; before, it is on its way back in, type4_brake.hpp). Where the
  // acceleration is alpha > 0, it returns to 0 later (the profile ends at a = 0) no sooner than
  // alpha / jmax, over which the velocity rises by alpha^2 / (2 jmax) at least; so alpha^2 /
  // (2 jmax) <= 2 W, alpha <= 2 sqrt(jmax W), and alike for alpha < 0. Twice that bound is
  // taken: no profile of the problem reaches the lowered limit.
  static T main_amax(const Type4Problem<T>& q, const State<T>& s0) {
    using std::abs;
    using std::sqrt;
    const T w0 = abs(s0.v) + s0.a * s0.a / (2 * q.jmax);
    const T W = w0 > q.vmax ? w0 : q.vmax;
    const T reach = T(4) * sqrt(T(q.jmax * W));
    return reach < q.amax ? reach : T(q.amax);
  }

  // A bound of |v| along the brake (0 without one): |v0| + a0^2 / (2 jmax). The brake's jerk
  // turns a towards 0 and beyond at full rate from the start, so v moves in the direction of a0
  // by at most a0^2 / (2 jmax) before it turns back.
  static T brake_velocity(const Type4Problem<T>& q, const Brake<T>& b) {
    using std::abs;
    return b.phases.empty() ? T(0) : T(abs(q.v0) + q.a0 * q.a0 / (2 * q.jmax));
  }

  Type4Problem<T> q_;
  Brake<T> brake_;
  MainCheck<T> check_;
  T brake_time_{0};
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
class Type4Oracle : private BrakedProblem<T> {
  using Base = BrakedProblem<T>;
  using Base::brake_;
  using Base::check_;
  using Base::q_;

 public:
  // Tolerances (relative; eps = machine epsilon of T), besides those of MainCheck
  // (type4_profile.hpp: limits and durations 1e4 eps, final v and a 1e5 eps):
  //  final p   = 1e5 eps      of the problem's position scale. Tight on purpose: the squared
  //                           equation of Tri-Tri has rounding-level values at near-tangencies of
  //                           the true one, which miss the target by ~sqrt(eps) and must be
  //                           rejected; a true root misses by rounding only (a simple root of the
  //                           polynomial is found to full precision, a root of a square is
  //                           polished on the unsquared equation, polish());
  //  merge_tol = 16 sqrt(eps) durations within merge_tol (1 + t) are one boundary (the same
  //                           profile found by two families, or both copies of a double root).
  explicit Type4Oracle(const Type4Problem<T>& q)
      : Base(q) {
    using std::sqrt;
    merge_ = T(16) * sqrt(std::numeric_limits<T>::epsilon());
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
    const State<T> s0 = brake_.end;
    Profile<T> m;
    T tsum;
    State<T> e;
    if (const char* why = check_.check(ph, s0, m, tsum, e); *why) OTG_T4_REJECT(why);
    if (abs(e.p - q_.pf) > check_.tol * check_.pscale(s0, q_.pf, tsum)) OTG_T4_REJECT("final p");
    Profile<T> prof;
    prof.name = name;
    prof.phases = brake_.phases;
    prof.brake_phases = static_cast<int>(brake_.phases.size());
    for (const auto& x : m.phases) prof.phases.push_back(x);
    out.push_back(std::move(prof));
  }

  // A root of a squared equation (Tri-Tri, (P + Q w)(P - Q w) = 0), refined by Newton on the
  // unsquared one: `f(x, fx, dfx)` gives its value and slope. Where both factors vanish at once
  // (e.g. a second half of zero displacement, vf = -vc), the square has a double root, found to
  // about sqrt(eps) only, while the unsquared equation has a simple one. A step is kept only if
  // it lowers |f|, so a root that is already exact stays, and one of the mirror factor (no root
  // of f nearby) stays a non-solution that consider() rejects.
  template <class Fn>
  static T polish(const Fn& f, T x, const T& lo, const T& hi) {
    using std::abs;
    T fx, dfx;
    f(x, fx, dfx);
    for (int it = 0; it < 32 && fx != T(0) && dfx != T(0); ++it) {
      T xn = x - fx / dfx;
      if (xn < lo) xn = lo;
      if (xn > hi) xn = hi;
      T fn, dn;
      f(xn, fn, dn);
      if (!(abs(fn) < abs(fx))) break;
      x = xn;
      fx = fn;
      dfx = dn;
    }
    return x;
  }

  // A polynomial in w plus one times u, where u^2 = U2(w) (Tri-Tri in its second peak w).
  struct InU {
    P a, b;
  };
  static InU mul(const InU& x, const InU& y, const P& U2) {
    return {x.a * y.a + x.b * y.b * U2, x.a * y.b + x.b * y.a};
  }
  static InU add(const InU& x, const InU& y) { return {x.a + y.a, x.b + y.b}; }
  static InU scale(const InU& x, const T& s) { return {x.a * s, x.b * s}; }

  // Tri-Tri solved in the second peak w instead of u. The u-pass finds w = sqrt(R(u)), which is
  // ill-conditioned where the second half vanishes (w -> 0: dw/du ~ 1/w), so a root a few ulps
  // in u from R = 0 misses the target by far more than rounding and is rejected. In w the same
  // family is smooth there: the velocity equation gives u^2 = U2(w) = w^2 + a0^2/2 + s1 J
  // (vf - v0), the position is A(w) + B(w) u after replacing u^2 by U2(w), and A + B u = 0
  // squared is A^2 - B^2 U2 = 0 (degree 6). Each root is tried with both signs of u (u < 0: the
  // partly reversed first arc), polished on A + B u; consider() keeps only valid profiles, and
  // durations that both passes find are merged in compute().
  void tri_tri_in_w(int s1, std::vector<Profile<T>>& out) const {
    using std::abs;
    using std::max;
    using std::sqrt;
    const T A = q_.amax, J = q_.jmax, S1(s1);
    const State<T> s0 = brake_.end;
    const T a0 = s0.a;
    const P w = P::x();
    const P U2 = w * w + P(a0 * a0 / 2 + S1 * J * (q_.vf - s0.v));
    InU p{P(s0.p), P()}, v{P(s0.v), P()}, a{P(a0), P()};
    auto arc = [&](const T& j, const InU& t) {  // exact phase advance, durations in (w, u)
      const InU t2 = mul(t, t, U2);
      const InU t3 = mul(t2, t, U2);
      p = add(add(add(p, mul(v, t, U2)), scale(mul(a, t2, U2), T(1) / T(2))), scale(t3, j / T(6)));
      v = add(add(v, mul(a, t, U2)), scale(t2, j / T(2)));
      a = add(a, scale(t, j));
    };
    arc(S1 * J, InU{P(-S1 * a0 / J), P(T(1) / J)});  // a0 -> s1 u
    arc(-S1 * J, InU{w / J, P(T(1) / J)});           // s1 u -> -s1 w
    arc(S1 * J, InU{w / J, P()});                     // -s1 w -> 0
    const P F = p.a - P(q_.pf);
    const P Sq = F * F - p.b * p.b * U2;
    {  // identically vanishing (the degenerate case of the u-pass): nothing to add
      const T eps = std::numeric_limits<T>::epsilon();
      const P mag = abs_coeffs(F) * abs_coeffs(F) + abs_coeffs(p.b) * abs_coeffs(p.b) * abs_coeffs(U2);
      bool vanishes = true;
      for (int i = 0; i <= Sq.deg; ++i)
        if (abs(Sq.c[static_cast<std::size_t>(i)]) > T(64) * eps * mag.c[static_cast<std::size_t>(i)]) vanishes = false;
      if (vanishes) return;
    }
    const P dF = F.derivative(), db = p.b.derivative();
    for (const T& x2 : real_roots(Sq, T(0), A)) {
      const T u2 = U2(x2);
      if (u2 < -check_.lim_tol * check_.rscale) continue;
      const T ru = sqrt(max(T(0), u2));
      for (const T& sign : {T(1), T(-1)}) {
        // A + B u with u = sign sqrt(U2(w)), and its slope (d sqrt(U2) / dw = w / u)
        auto unsquared = [&](const T& x, T& fx, T& dfx) {
          const T u = sign * sqrt(max(T(0), U2(x)));
          fx = F(x) + p.b(x) * u;
          dfx = u != T(0) ? T(dF(x) + db(x) * u + p.b(x) * x / u) : T(0);
        };
        const T w2 = ru == T(0) ? x2 : polish(unsquared, x2, T(0), A);
        const T x1 = sign * sqrt(max(T(0), U2(w2)));
        if (x1 < S1 * a0 - check_.lim_tol * A || x1 > A * (T(1) + check_.lim_tol)) continue;
        consider({{S1 * J, (x1 - S1 * a0) / J}, {-S1 * J, (x1 + w2) / J}, {S1 * J, w2 / J}},
                 std::string(half_name(s1, false)) + half_name(-s1, false), out);
        if (ru == T(0)) break;
      }
    }
  }

  // The direct velocity change to (vf, 0), one half in closed form: the member of the families
  // in which the other half vanishes (Tri-Tri at w = 0, or at u = 0 when vf = o). There the
  // squared Tri-Tri equation has a multiple root (w = |u| when vf = o), found to about sqrt(eps)
  // only and then rejected, while the closed form is exact. The sign s is that of vf - o,
  // o = v0 + a0 |a0| / (2 J) the velocity where a reaches 0 (the half rises in the frame of s).
  void direct_change(std::vector<Profile<T>>& out) const {
    using std::abs;
    using std::max;
    using std::sqrt;
    const T A = q_.amax, J = q_.jmax;
    const State<T> s0 = brake_.end;
    const T o = s0.v + s0.a * abs(s0.a) / (2 * J);
    const T S = q_.vf >= o ? T(1) : T(-1);
    const T x2 = S * J * (q_.vf - s0.v) + s0.a * s0.a / 2;  // the Tri peak, squared
    if (x2 <= A * A) {
      const T x = sqrt(max(T(0), x2));
      consider({{S * J, (x - S * s0.a) / J}, {-S * J, x / J}}, half_name(S > T(0) ? 1 : -1, false), out);
    } else {
      const T h = (q_.vf - s0.v - S * (2 * A * A - s0.a * s0.a) / (2 * J)) / (S * A);
      consider({{S * J, (A - S * s0.a) / J}, {T(0), h}, {-S * J, A / J}}, half_name(S > T(0) ? 1 : -1, true), out);
    }
  }

  void enumerate(std::vector<Profile<T>>& out) const {
    using std::abs;
    using std::max;
    using std::sqrt;
    const T A = q_.amax, V = q_.vmax, J = q_.jmax;
    const State<T> s0 = brake_.end;
    const T a0 = s0.a, v0 = s0.v, p0 = s0.p, pf = q_.pf, vf = q_.vf;
    const P u = P::x();
    direct_change(out);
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
          const P dPp = Pp.derivative(), dQ = Q.derivative(), dR = R.derivative();
          auto unsquared = [&](const T& x, T& fx, T& dfx) {  // P + Q w and its slope, w = sqrt(R)
            const T Rx = R(x);
            const T w = sqrt(max(T(0), Rx));
            fx = Pp(x) + Q(x) * w;
            dfx = w > T(0) ? T(dPp(x) + dQ(x) * w + Q(x) * dR(x) / (2 * w)) : T(0);
          };
          for (T x1 : xs) {
            x1 = polish(unsquared, x1, lo1, A);
            const T Rv = R(x1);
            if (Rv < -check_.lim_tol * check_.rscale) continue;
            const T x2 = sqrt(max(T(0), Rv));
            consider({{S1 * J, (x1 - S1 * a0) / J}, {-S1 * J, (x1 + x2) / J}, {-S2 * J, x2 / J}},
                     std::string(half_name(s1, false)) + half_name(s2, false), out);
          }
          tri_tri_in_w(s1, out);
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
          for (int trap1 = 0; trap1 < 2; ++trap1) {
            std::vector<Phase<T>> h1ph, h2ph;
            if (!check_.half_phases(v0, a0, vc, s1, trap1, h1ph)) continue;
            for (int trap2 = 0; trap2 < 2; ++trap2) {
              if (!check_.half_phases(vc, T(0), vf, s2, trap2, h2ph)) continue;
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

  T merge_;
  mutable bool solved_ = false;
  mutable Type4Result<T> result_;
};

}  // namespace otg::verify::type4

#undef OTG_T4_REJECT
