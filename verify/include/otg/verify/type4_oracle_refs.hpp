// The oracle's results as the Type IV checks use them (type4_checks.hpp): solved in long double or
// cpp_bin_float_50 at pt and at nearby targets, converted to double, with the readings of an
// even boundary list; and the tolerances of the checks (verify/TYPE4_INPUTS.md).
#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <otg/problem.hpp>
#include <otg/units.hpp>
#include <otg/verify/message.hpp>
#include <otg/verify/type4_inputs.hpp>
#include <otg/verify/type4_oracle.hpp>
#include <otg/verify/type4_reach.hpp>

namespace otg::verify::type4 {

inline DofProblem<double> problem(const Draw& d) {
  return {d.p, d.v, d.a, d.pt, d.vt, d.vmax, d.amax, d.jmax};
}

inline double time_tol(double t) { return 1e-9 * (1 + std::fabs(t)); }

// Failures are classified (the tag in front of the message, verify/RESULT_FORMAT.md):
// "[incomplete]" no result for a valid input; "[imprecise]" beyond time_tol but within
// loose_time_tol = 1e-6 (1 + t) (the comparison tolerance of the oracle with the reference data,
// tests/verify/type4_oracle_test.cpp: the right profile family, computed with too little
// precision); "[wrong]" beyond that, or an interval where there is none (or the reverse).
inline double loose_time_tol(double t) { return 1e-6 * (1 + std::fabs(t)); }

// The position slack of the backward-stability comparison (type4_checks.hpp): 1000 eps of the
// position scale 1 + |p| + |pt| + (v_peak + |vt| + vmax) phase, and 2000 eps of the motion's path
// (otg::motion_scale). v_peak = |v| + a^2 / (2 jmax) is the speed a state may reach before it is
// braked, phase the longest phase: a velocity change across the range with its ramps, after the
// brake (|a| / jmax + v_peak / amax), or the whole motion t when it is longer. This is the
// runtime's eps_p (type4/context.hpp) with the motion's duration added: the rounding of a
// position integrated at speed v_peak over such a phase. The runtime forms eps_p in the DOF's
// units (units.hpp), whose unit of length, at most twice the path, is its floor: 1000 eps of the
// unit (a path of 63600 m in units of 2^17 m: eps_p 2.96e-8 m where the phase term is 1.7e-8 m).
inline double position_slack(const Draw& d, double t) {
  const double v_peak = std::fabs(d.v) + d.a * d.a / (2 * d.jmax);
  const double brake = std::fabs(d.a) / d.jmax + v_peak / d.amax;
  const double phase = std::fmax(t, 2 * d.vmax / d.amax + 2 * d.amax / d.jmax + brake);
  const double path = otg::motion_scale(problem(d)).path;
  return 1000 * std::numeric_limits<double>::epsilon() *
         (1 + std::fabs(d.p) + std::fabs(d.pt) + (v_peak + std::fabs(d.vt) + d.vmax) * phase + 2 * path);
}

// The velocity slack of the same comparison: 1000 eps of the velocity scale 1 + |v| + |vt| +
// vmax + (a^2 + amax^2) / jmax, the magnitude of the terms of a half's velocity equation (v +
// (x^2 - a^2/2) / jmax, peaks x up to amax). The runtime decides velocities within its eps_v
// (1000 eps of vmax + |v| + |vt| + a^2 / jmax) or 64 eps of 2 vmax + 2 min(amax^2 / jmax,
// 4 vmax) (half_velocity_tol, type4/half.hpp), below this. Two surfaces
// are decided by that rounding: a state whose overshoot velocity o = v + a|a| / (2 jmax) lies
// within the slack of +-vmax will overshoot the limit (and is braked first) or just reach it; a
// target velocity within the slack of +-vmax is reached from the limit by a triangle of peak
// sqrt(jmax |vt -+ vmax|) or not at all. The checks accept the exact result of the problem
// moved onto the surface as well (nearby_refs).
inline double velocity_slack(const Draw& d) {
  return 1000 * std::numeric_limits<double>::epsilon() *
         (1 + std::fabs(d.v) + std::fabs(d.vt) + d.vmax + (d.a * d.a + d.amax * d.amax) / d.jmax);
}

using LD = long double;

// An oracle result in double, whatever scalar the oracle ran in.
struct Ref {
  bool ok = false, odd = true;
  bool consistent = true;  // the fixed-duration probes agree (solve_ref)
  int intervals = 0;
  double t_min = 0, t_begin = 0, t_end = 0;
  bool has_interval = false;
  std::vector<double> boundaries;  // all distinct valid profile durations, sorted
  std::string profile;             // the t_min profile's family
  const char* scalar = "";
  double target = 0;               // the target position it was solved for
  // one profile, consistent probes and at most one interval (Type IV)
  bool conclusive() const { return ok && consistent && intervals <= 1; }
};

// A result from its boundary list (t_min, then the interval ends).
inline Ref from_boundaries(const std::vector<double>& b, const Ref& like) {
  Ref r = like;
  r.boundaries = b;
  r.ok = !b.empty();
  r.odd = b.size() % 2 == 1;
  r.intervals = b.empty() ? 0 : static_cast<int>((b.size() - 1) / 2);
  r.t_min = r.ok ? b[0] : 0;
  r.has_interval = r.intervals > 0 && b[2] > b[1];
  r.t_begin = r.has_interval ? b[1] : 0;
  r.t_end = r.has_interval ? b[2] : 0;
  return r;
}

// The oracle at `target`: its boundaries, read by the fixed-duration oracle (read_boundaries,
// type4_reach.hpp), which also reads boundaries of multiplicity two.
template <class T>
Ref solve_ref(const Draw& d, const T& target, const char* scalar, const T* v0 = nullptr,
              const T* vf = nullptr) {
  auto q = oracle_problem<T>(d);
  q.pf = target;
  if (v0) q.v0 = *v0;  // a state or a target velocity moved onto a surface (nearby_refs)
  if (vf) q.vf = *vf;
  const Type4Oracle<T> oracle(q);
  const auto& x = oracle.solve();
  Ref r;
  r.profile = x.profile.name;
  r.scalar = scalar;
  r.target = static_cast<double>(target);
  for (const auto& t : x.boundaries) r.boundaries.push_back(static_cast<double>(t));
  r.odd = x.boundaries.size() % 2 == 1;
  const Reading<T> g = read_boundaries(x.boundaries, Type4Reach<T>(q));
  r.ok = g.ok;
  r.consistent = g.consistent;
  r.intervals = g.intervals;
  r.t_min = static_cast<double>(g.t_min);
  r.has_interval = g.has_interval;
  r.t_begin = static_cast<double>(g.t_begin);
  r.t_end = static_cast<double>(g.t_end);
  return r;
}

// The readings of a result with an even boundary count (a boundary missed, e.g. a tangent root
// the oracle rejected, or one too many): every boundary in turn counted twice or dropped.
inline std::vector<Ref> interpretations(const Ref& x) {
  std::vector<Ref> r;
  if (!x.ok || x.odd) return r;
  for (std::size_t i = 0; i < x.boundaries.size(); ++i) {
    auto dup = x.boundaries, drop = x.boundaries;
    dup.insert(dup.begin() + static_cast<std::ptrdiff_t>(i), x.boundaries[i]);
    drop.erase(drop.begin() + static_cast<std::ptrdiff_t>(i));
    for (const auto& b : {dup, drop}) {
      Ref y = from_boundaries(b, x);
      if (y.conclusive()) r.push_back(std::move(y));
    }
  }
  return r;
}

// The problems near d whose exact results the comparisons accept for d (backward stability,
// verify/TYPE4_INPUTS.md), in scalar T. Velocities: d's own, the initial state moved onto the
// brake surface o = +-vmax, and for each of these states the target velocity moved onto +-vmax,
// onto o_b (the braked state's o) or onto the velocities at which the direct change reaches pt,
// each where within the velocity slack (velocity_slack). For each of these, the
// targets: pt -+ s, and the switching surfaces of the direct velocity change and of coming to
// rest (from that problem's braked state) where within s of pt (the problem as well as moved
// onto a surface, e.g. a target that a bare ramp reaches when vt is moved onto o_b); for moved
// velocities also pt itself.
template <class T>
struct Nearby {
  T pt, v0, vt;
};

// The target velocities within sv of vt (and within +-vmax) at which the direct velocity change
// from the braked state b reaches pt exactly: its position is monotone in the target velocity
// on either side of o_b (b's o, where its acceleration reaches 0), so each side with a
// sign change is bisected to the scalar's precision.
template <class T>
std::vector<T> direct_change_velocities(const State<T>& b, const T& o_b, const T& pt, const T& vt,
                                        const T& sv, const T& vmax, const T& A, const T& J) {
  std::vector<T> r;
  auto miss = [&](const T& w) { return T(b.p + half_move<T>(b.v, b.a, w, A, J).dist - pt); };
  const T lo = vt - sv < -vmax ? T(-vmax) : T(vt - sv);
  const T hi = vt + sv > vmax ? T(vmax) : T(vt + sv);
  std::vector<T> cuts{lo};
  if (o_b > lo && o_b < hi) cuts.push_back(o_b);
  cuts.push_back(hi);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    T x0 = cuts[k], x1 = cuts[k + 1];
    T f0 = miss(x0);
    const T f1 = miss(x1);
    if (f0 == T(0)) { r.push_back(x0); continue; }
    if ((f0 < T(0)) == (f1 < T(0))) continue;
    for (int i = 0; i < 400; ++i) {
      const T m = (x0 + x1) / 2;
      if (!(m > x0 && m < x1)) break;
      const T fm = miss(m);
      if ((fm < T(0)) == (f0 < T(0))) { x0 = m; f0 = fm; } else { x1 = m; }
    }
    if (x0 != vt) r.push_back(x0);
  }
  return r;
}

template <class T>
std::vector<Nearby<T>> nearby_problems(const Draw& d, double s) {
  using std::abs;
  const T pt(d.pt), sl(s), A(d.amax), J(d.jmax), v0(d.v), vt(d.vt);
  const T sv(velocity_slack(d));
  // the state: d's own, and moved onto the brake surface o = +-vmax
  std::vector<T> states{v0};
  const double o = d.v + d.a * std::fabs(d.a) / (2 * d.jmax);
  for (const double side : {1.0, -1.0})
    if (std::fabs(o - side * d.vmax) <= velocity_slack(d))
      states.push_back(T(T(side * d.vmax) - T(d.a) * T(std::fabs(d.a)) / (2 * J)));
  // for each state, the target velocity: d's own, ...
  std::vector<Nearby<T>> velocities;
  for (const T& w0 : states) {
    velocities.push_back({pt, w0, vt});
    // ... moved onto the limit +-vmax: a half between vmax and vt is a triangle of peak
    // sqrt(jmax |vt -+ vmax|), which the runtime drops below its velocity precision, and with it
    // up to 2 sqrt(|vt -+ vmax| / jmax) of time
    for (const double side : {1.0, -1.0})
      if (d.vt != side * d.vmax && std::fabs(d.vt - side * d.vmax) <= velocity_slack(d))
        velocities.push_back({pt, w0, T(side * d.vmax)});
    // ... onto the velocity o_b where the braked state's acceleration reaches 0: the direct
    // change to vt is then the bare ramp of a to 0, while just beside it the half dips to a peak
    // of sqrt(jmax |vt - o_b|) (the same triangle, the other way round)
    auto q = oracle_problem<T>(d);
    q.v0 = w0;
    const State<T> b0 = Type4Oracle<T>(q).brake_part().end;
    const T o_b = b0.v + b0.a * abs(b0.a) / (2 * J);
    if (abs(T(o_b - vt)) <= sv && o_b != vt) velocities.push_back({pt, w0, o_b});
    // ... and onto a velocity vt' where the direct change from the braked state reaches pt
    // exactly: next to o_b the direct change ends with a triangle of peak sqrt(jmax |vt - o_b|),
    // whose position moves by vt / peak per unit of vt (1.4e5 m per m/s at |vt - o_b| = 1.3e-9),
    // so a target on that surface for a vt' a few ulps away lies beyond the position slack; the
    // direct change's position is monotone on either side of o_b, bisected on each
    for (const auto& vt2 : direct_change_velocities<T>(b0, o_b, pt, vt, sv, T(d.vmax), A, J))
      velocities.push_back({pt, w0, vt2});
  }
  for (std::size_t k = velocities.size(); k-- > 1;)  // the same velocities twice (o_b = vmax)
    for (std::size_t i = 0; i < k; ++i)
      if (velocities[i].v0 == velocities[k].v0 && velocities[i].vt == velocities[k].vt) {
        velocities.erase(velocities.begin() + static_cast<std::ptrdiff_t>(k));
        break;
      }
  std::vector<Nearby<T>> r;
  for (std::size_t k = 0; k < velocities.size(); ++k) {
    const Nearby<T> n = velocities[k];
    if (k > 0) r.push_back(n);
    r.push_back({T(pt - sl), n.v0, n.vt});
    r.push_back({T(pt + sl), n.v0, n.vt});
    auto q = oracle_problem<T>(d);
    q.v0 = n.v0;
    const State<T> b = Type4Oracle<T>(q).brake_part().end;
    const T direct = b.p + half_move<T>(b.v, b.a, n.vt, A, J).dist;
    const T stop = b.p + half_move<T>(b.v, b.a, T(0), A, J).dist + half_move<T>(T(0), T(0), n.vt, A, J).dist;
    for (const T& surface : {direct, stop})
      if (abs(T(surface - pt)) <= sl) r.push_back({surface, n.v0, n.vt});
  }
  return r;
}

// The oracle (scalar T) on the nearby problems; only conclusive results are kept.
template <class T>
std::vector<Ref> nearby_refs(const Draw& d, double s, const char* scalar) {
  std::vector<Ref> r;
  for (const auto& n : nearby_problems<T>(d, s)) {
    Ref x = solve_ref<T>(d, n.pt, scalar, &n.v0, &n.vt);
    if (x.conclusive()) r.push_back(std::move(x));
  }
  return r;
}

inline std::string describe(const Ref& x) {
  std::ostringstream m;
  m.precision(17);
  m << "[" << x.scalar << " at pt " << x.target << ": ";
  if (!x.ok) {
    m << "no profile]";
    return m.str();
  }
  m << "t_min " << x.t_min << " " << x.profile;
  if (x.has_interval) m << ", (" << x.t_begin << ", " << x.t_end << ")";
  else m << ", none";
  if (!x.consistent) m << ", probes inconsistent";
  if (!x.odd || !x.consistent || x.intervals > 1) {
    m << ", boundaries";
    for (double b : x.boundaries) m << " " << b;
  }
  m << "]";
  return m.str();
}

}  // namespace otg::verify::type4
