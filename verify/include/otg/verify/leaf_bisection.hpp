// Locating a decision boundary of a tree on a segment of problems (the boundary checks of eq. 31,
// type2_boundary_checks.hpp and type4_step2_checks.hpp): leaf_at(s) is the leaf a tree reaches
// for the problem at parameter s in [0, 1] (-1 when an edge action fails). Bisection keeps the
// leaf of s = 0 on the low side until the two sides are 4 ulps of the parameter apart.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include <otg/dof_trajectory.hpp>

namespace otg::verify {

struct LocatedBoundary {
  double lo = 0, hi = 1;        // parameters on the two sides
  int leaf_lo = -1, leaf_hi = -1;  // the leaves there (different)
};

// The boundary between the leaves of the ends, or nothing when the ends reach the same leaf, an
// action fails, or the bisection ends on one leaf (several boundaries on the segment).
template <class LeafAt>
std::optional<LocatedBoundary> locate_boundary(const LeafAt& leaf_at) {
  const int la = leaf_at(0.0), lb = leaf_at(1.0);
  if (la < 0 || lb < 0 || la == lb) return std::nullopt;
  double lo = 0, hi = 1;
  for (int i = 0; i < 200 && hi - lo > 4 * std::numeric_limits<double>::epsilon(); ++i) {
    const double mid = (lo + hi) / 2;
    if (leaf_at(mid) == la) lo = mid;
    else hi = mid;
  }
  LocatedBoundary b{lo, hi, leaf_at(lo), leaf_at(hi)};
  if (b.leaf_lo < 0 || b.leaf_hi < 0 || b.leaf_lo == b.leaf_hi) return std::nullopt;
  return b;
}

// The problems and durations on the two sides of a located boundary of the segment bc (members
// a, b: the end problems, ta, tb: their durations), lerp(a, b, s) the problem at parameter s.
template <class Draw>
struct BoundarySides {
  Draw lo, hi;
  double t_lo, t_hi;
};

template <class Case, class Lerp>
auto boundary_sides(const Case& bc, const LocatedBoundary& b, const Lerp& lerp) {
  using Draw = decltype(lerp(bc.a, bc.b, 0.0));
  return BoundarySides<Draw>{lerp(bc.a, bc.b, b.lo), lerp(bc.a, bc.b, b.hi), bc.ta + b.lo * (bc.tb - bc.ta),
                             bc.ta + b.hi * (bc.tb - bc.ta)};
}

// A boundary of a tree on the segment bc, located and solved on both sides: leaf_at(problem, t)
// is the leaf the tree reaches, solve(problem, t, trajectory, profile) the family's Step 2
// (false: no profile; the segment may leave the feasible durations). Nothing when the segment
// crosses no boundary or a side has no profile.
template <class Draw, class Profile>
struct SolvedBoundary {
  LocatedBoundary where;
  BoundarySides<Draw> sides;
  DofTrajectory<double> lo, hi;
  Profile profile_lo{}, profile_hi{};
};

template <class Profile, class Case, class LeafAt, class Lerp, class Solve>
auto solve_boundary(const Case& bc, const LeafAt& leaf_at, const Lerp& lerp, const Solve& solve)
    -> std::optional<SolvedBoundary<decltype(lerp(bc.a, bc.b, 0.0)), Profile>> {
  const auto located = locate_boundary([&](double s) {
    return leaf_at(lerp(bc.a, bc.b, s), bc.ta + s * (bc.tb - bc.ta));
  });
  if (!located) return std::nullopt;
  SolvedBoundary<decltype(lerp(bc.a, bc.b, 0.0)), Profile> r{*located, boundary_sides(bc, *located, lerp), {}, {}};
  if (!solve(r.sides.lo, r.sides.t_lo, r.lo, r.profile_lo) || !solve(r.sides.hi, r.sides.t_hi, r.hi, r.profile_hi))
    return std::nullopt;
  return r;
}

// The first of 17 equally spaced times in [0, t] at which the trajectories x and y (at(t): p, v,
// a) differ beyond the tolerances of position, velocity and acceleration, or nothing.
template <class Traj>
std::optional<double> first_difference(const Traj& x, const Traj& y, double t, double ptol, double vtol,
                                       double atol) {
  for (int k = 0; k <= 16; ++k) {
    const double tk = t * k / 16;
    const auto sx = x.at(tk), sy = y.at(tk);
    if (!(std::fabs(sx.p - sy.p) <= ptol) || !(std::fabs(sx.v - sy.v) <= vtol) || !(std::fabs(sx.a - sy.a) <= atol))
      return tk;
  }
  return std::nullopt;
}

}  // namespace otg::verify
