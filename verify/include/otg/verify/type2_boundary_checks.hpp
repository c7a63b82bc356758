// Two more Type II checks, shared by the property tests and `otg verify`:
//  - boundary agreement (paper eq. 31): on every decision boundary of tree 2 both sides give
//    the same trajectory. A boundary is located by bisection on a short random segment between
//    two problems (all inputs and t_sync move along it) whose Step 2 paths end in different
//    leaves; the trajectories on the two sides of the located point (one ulp apart in the
//    segment parameter) are compared at 17 times.
//  - precision: the double path against the cpp_bin_float_50 path of the same generated trees:
//    how often a decision is taken differently, and the largest difference of the results.
#pragma once

#include <algorithm>
#include <cmath>

#include <otg/verify/leaf_bisection.hpp>
#include <otg/verify/type2_checks.hpp>

namespace otg::verify::type2 {

// Tolerances of the boundary check: the two sides differ in their inputs by about one ulp of
// the segment; the worst conditioning of Type II is a square root (a double root), under which
// such a change moves a velocity by up to ~sqrt(eps S) = 1.5e-8 sqrt(S). So: positions within
// 1e-7 (path + |p| + |pt|), velocities within 1e-7 (speed + |v|) (the motion's scales).
inline double boundary_position_tol(const Draw& d) { return 1e-7 * (scales(d).path + std::fabs(d.p) + std::fabs(d.pt)); }
inline double boundary_velocity_tol(const Draw& d) { return 1e-7 * (scales(d).speed + std::fabs(d.v)); }

struct BoundaryCase {
  Draw a, b;       // segment ends
  double ta, tb;   // t_sync at the ends
};

inline Draw lerp(const Draw& a, const Draw& b, double s) {
  auto m = [s](double x, double y) { return x + s * (y - x); };
  return {m(a.p, b.p), m(a.v, b.v), m(a.pt, b.pt), m(a.vt, b.vt), m(a.vmax, b.vmax), m(a.amax, b.amax)};
}

// The leaf of tree 2 reached for problem d at t_sync t (-1 when an action fails).
// (Trees: a tree set, see type2_checks.hpp.)
template <class Trees>
int tree2_leaf(const Trees& trees, const Draw& d, double t) {
  const otg::Units u = otg::units_of(problem(d));  // as step2 solves it
  auto c = otg::type2::Context<double>::from(otg::normalized(problem(d), u), otg::to_units(t, u.time));
  NoProbe n;
  return trees.t2.evaluate(c, n).node;
}

inline int tree2_leaf(const Draw& d, double t) { return tree2_leaf(otg::type2::GeneratedTrees{}, d, t); }

// A segment from a random problem to a perturbation of it, t_sync chosen outside the interval
// of the first end.
template <class Trees>
BoundaryCase boundary_case(const Trees& trees, const Draw& d, int which, double u, double rel) {
  BoundaryCase c;
  c.a = d;
  const NoProbe n;
  const auto r = otg::type2::step1(trees, problem(d), n, n, n);
  c.ta = step2_time(r, which, u);
  c.b = d;
  c.b.v = d.v + rel * (d.vmax + std::fabs(d.v)) * (u - 0.5);
  c.b.vt = std::clamp(d.vt + rel * d.vmax * (0.5 - u), -d.vmax, d.vmax);
  c.b.pt = d.pt + rel * scales(d).path * (u - 0.3);
  c.tb = c.ta * (1 + rel * (u - 0.5));
  return c;
}

inline BoundaryCase boundary_case(const Draw& d, int which, double u, double rel) {
  return boundary_case(otg::type2::GeneratedTrees{}, d, which, u, rel);
}

template <class Trees, class P>
Failure check_boundary(const Trees& trees, const BoundaryCase& bc, P& pr, bool& applicable) {
  applicable = false;
  // durations calculate refuses (out_of_range) are outside the domain
  if (!(bc.ta <= otg::kMaxDuration && bc.tb <= otg::kMaxDuration)) return {};
  const auto b = solve_boundary<gen::type2::Profile>(
      bc, [&](const Draw& d, double t) { return tree2_leaf(trees, d, t); }, lerp,
      [&](const Draw& d, double t, DofTrajectory<double>& tr, gen::type2::Profile& prof) {
        return otg::type2::step2(trees, problem(d), t, tr, prof, pr.t2) == Status::ok;
      });
  if (!b) return {};
  applicable = true;
  const Draw& dl = b->sides.lo;
  const double tl = b->sides.t_lo;
  const DofTrajectory<double>&ra = b->lo, &rb = b->hi;
  // (a cruise velocity is fixed only up to the position precision over the time it lasts, at
  // most t_sync: for very short motions the velocities may differ by ptol / t_sync; and both are
  // compared at the same absolute times, whose rounding, 8 eps t_sync as in check_trajectory, and
  // the sides' own end times, t_hi - t_lo apart, shift a phase at +-amax by amax dt in velocity
  // and by the speed times dt in position: amax 1.3e5 at t_sync 1.5e4 s makes that 2.4e-7)
  constexpr double eps = std::numeric_limits<double>::epsilon();
  // The sides' inputs differ too (one ulp of the segment parameter times the segment, whose
  // velocity part is scaled by vmax): by that much their states may differ from the start.
  const Draw& dh = b->sides.hi;
  const double dt = std::fabs(b->sides.t_hi - tl) + 8 * eps * tl;
  const double ptol = boundary_position_tol(dl) + (scales(dl).speed + std::fabs(dl.v)) * dt +
                      std::fabs(dh.p - dl.p) + std::fabs(dh.pt - dl.pt) + std::fabs(dh.v - dl.v) * tl;
  const double vtol = boundary_velocity_tol(dl) + ptol / tl + dl.amax * dt + std::fabs(dh.v - dl.v) +
                      std::fabs(dh.vt - dl.vt);
  if (const auto t = first_difference(ra, rb, tl, ptol, vtol, std::numeric_limits<double>::infinity())) {
    const auto sa = ra.at(*t), sb = rb.at(*t);
    return message("boundary ", trees.t2.nodes[b->where.leaf_lo].id, " | ", trees.t2.nodes[b->where.leaf_hi].id, " (",
                   gen::type2::profile_name(b->profile_lo), " | ", gen::type2::profile_name(b->profile_hi), ") at t_sync ", tl, ": at t = ", *t,
                   " positions ", sa.p, " / ", sb.p, ", velocities ", sa.v, " / ", sb.v, "; problem ", to_json(dl));
  }
  return {};
}

inline Failure check_boundary(const BoundaryCase& bc, Probes& pr, bool& applicable) {
  return check_boundary(otg::type2::GeneratedTrees{}, bc, pr, applicable);
}

// Precision statistics over a run.
struct PrecisionStats {
  std::uint64_t decisions_differ = 0;  // cases where some tree reached another leaf in Big
  double max_time_difference = 0;      // over the cases with the same leaves
};

// The same generated trees in double and in cpp_bin_float_50. A decision taken differently is
// counted (a double rounding on a boundary), not failed; with the same leaves every time must
// agree within time_tol.
inline Failure check_precision(const Draw& d, PrecisionStats& stats) {
  NoProbe n;
  // both in the DOF's units, as step1 runs them (the units are powers of two: the same in both)
  const otg::Units u = otg::units_of(problem(d));
  const auto qd = otg::normalized(problem(d), u);
  const DofProblem<Big> qb = otg::normalized(
      DofProblem<Big>{Big(d.p), Big(d.v), Big(0), Big(d.pt), Big(d.vt), Big(d.vmax), Big(d.amax),
                      std::numeric_limits<Big>::infinity()}, u);
  using namespace otg::type2;
  auto a1 = run_time_tree<gen::type2::Tree1A>(qd, n);
  auto b1 = run_time_tree<gen::type2::Tree1A>(qb, n);
  auto a2 = run_time_tree<gen::type2::Tree1B>(qd, n);
  auto b2 = run_time_tree<gen::type2::Tree1B>(qb, n);
  auto a3 = run_time_tree<gen::type2::Tree1C>(qd, n);
  auto b3 = run_time_tree<gen::type2::Tree1C>(qb, n);
  for (auto* r : {&a1, &a2, &a3}) r->time = otg::from_units(r->time, u.time);
  for (auto* r : {&b1, &b2, &b3}) r->time = otg::from_units(r->time, u.time);
  if (a1.leaf != b1.leaf || a2.leaf != b2.leaf || a3.leaf != b3.leaf) {
    ++stats.decisions_differ;
    return {};
  }
  const double tol = time_tol(d, a1.time);
  const std::pair<double, Big> times[] = {{a1.time, b1.time}, {a2.time, b2.time}, {a3.time, b3.time}};
  const bool present[] = {true, a2.profile != gen::type2::Profile::None,
                          a3.profile != gen::type2::Profile::None};
  for (int k = 0; k < 3; ++k) {
    if (!present[k]) continue;
    if (a1.status != Status::ok || b1.status != Status::ok) return message("a solver failed");
    const double diff = std::fabs(times[k].first - static_cast<double>(times[k].second));
    stats.max_time_difference = std::max(stats.max_time_difference, diff);
    if (!(diff <= tol))
      return message("tree ", k == 0 ? "1A" : k == 1 ? "1B" : "1C", ": double ", times[k].first,
                     " vs cpp_bin_float_50 ", static_cast<double>(times[k].second), ", tol ", tol);
  }
  return {};
}

}  // namespace otg::verify::type2
