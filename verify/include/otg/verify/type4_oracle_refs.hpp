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
#include <otg/verify/type4_inputs.hpp>
#include <otg/verify/type4_oracle.hpp>

namespace otg::verify::type4 {

inline DofProblem<double> problem(const Draw& d) {
  return {d.p, d.v, d.a, d.pt, d.vt, d.vmax, d.amax, d.jmax};
}

template <class... A>
std::string message(const A&... a) {
  std::ostringstream s;
  s.precision(17);
  (s << ... << a);
  return s.str();
}

inline double time_tol(double t) { return 1e-9 * (1 + std::fabs(t)); }

// Failures are classified (the tag in front of the message, verify/RESULT_FORMAT.md):
// "[incomplete]" no result for a valid input; "[imprecise]" beyond time_tol but within
// loose_time_tol = 1e-6 (1 + t) (the comparison tolerance of the oracle with the reference data,
// tests/verify/type4_oracle_test.cpp: the right profile family, computed with too little
// precision); "[wrong]" beyond that, or an interval where there is none (or the reverse).
inline double loose_time_tol(double t) { return 1e-6 * (1 + std::fabs(t)); }

// The position slack of the backward-stability comparison (see above).
inline double position_slack(const Draw& d, double t) {
  const double phase = std::fmax(t, 2 * d.vmax / d.amax + 2 * d.amax / d.jmax);
  return 1000 * std::numeric_limits<double>::epsilon() *
         (1 + std::fabs(d.p) + std::fabs(d.pt) + (std::fabs(d.v) + std::fabs(d.vt) + d.vmax) * phase);
}

using LD = long double;

// An oracle result in double, whatever scalar the oracle ran in.
struct Ref {
  bool ok = false, odd = true;
  int intervals = 0;
  double t_min = 0, t_begin = 0, t_end = 0;
  bool has_interval = false;
  std::vector<double> boundaries;  // all distinct valid profile durations, sorted
  std::string profile;             // the t_min profile's family
  const char* scalar = "";
  double target = 0;               // the target position it was solved for
  // one profile, an odd boundary count and at most one interval (Type IV)
  bool conclusive() const { return ok && odd && intervals <= 1; }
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

template <class T>
Ref solve_ref(const Draw& d, const T& target, const char* scalar) {
  auto q = oracle_problem<T>(d);
  q.pf = target;
  const Type4Oracle<T> oracle(q);
  const auto& x = oracle.solve();
  Ref like;
  like.profile = x.profile.name;
  like.scalar = scalar;
  like.target = static_cast<double>(target);
  std::vector<double> b;
  for (const auto& t : x.boundaries) b.push_back(static_cast<double>(t));
  return from_boundaries(b, like);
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

// The oracle (scalar T) at targets within s of pt: pt -+ s, and the switching surfaces of the
// direct velocity change and of coming to rest (from the oracle's braked state) where within s.
// Only conclusive results are kept.
template <class T>
std::vector<Ref> nearby_refs(const Draw& d, double s, const char* scalar) {
  std::vector<Ref> r;
  const Type4Oracle<T> base(oracle_problem<T>(d));
  const State<T> b = base.brake_part().end;
  const T pt(d.pt), sl(s), A(d.amax), J(d.jmax), vt(d.vt);
  const T direct = b.p + half_move<T>(b.v, b.a, vt, A, J).dist;
  const T stop = b.p + half_move<T>(b.v, b.a, T(0), A, J).dist + half_move<T>(T(0), T(0), vt, A, J).dist;
  std::vector<T> targets{T(pt - sl), T(pt + sl)};
  for (const T& surface : {direct, stop}) {
    using std::abs;
    if (abs(T(surface - pt)) <= sl) targets.push_back(surface);
  }
  for (const T& target : targets) {
    Ref x = solve_ref<T>(d, target, scalar);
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
  if (!x.odd || x.intervals > 1) {
    m << ", boundaries";
    for (double b : x.boundaries) m << " " << b;
  }
  m << "]";
  return m.str();
}

}  // namespace otg::verify::type4
