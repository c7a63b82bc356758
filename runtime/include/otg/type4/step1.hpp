// Type IV Step 1 for one DOF: evaluate the generated trees 1A, 1B, 1C, then solve the leaf's
// profile (step1_solvers.hpp). Tree 2 (step2.hpp) confirms an interval that opens at t_min.
#pragma once

#include <algorithm>
#include <limits>
#include <optional>

#include <otg/generated/type4/trees.hpp>
#include <otg/end_check.hpp>
#include <otg/status.hpp>
#include <otg/sync.hpp>
#include <otg/tree_support.hpp>
#include <otg/type4/context.hpp>
#include <otg/units.hpp>
#include <otg/type4/step1_solvers.hpp>
#include <otg/type4/step2.hpp>
#include <otg/type4/tree_set.hpp>

namespace otg::type4 {

template <class T>
struct TreeTime {
  Status status = Status::ok;
  Profile profile = Profile::None;
  T time{};
  int leaf = -1;    // node index of the leaf reached
  int solves = 0;   // profile solvers called
  // tree 1B: the time is `after` itself, a ramp's only solution there (it opens the interval)
  bool lone_ramp_root = false;
};

// One Step 1 tree. Every candidate of the leaf is solved and the earliest solution from `after`
// on is taken (1A: after = -infinity; 1B: t_min; 1C: t_begin), except the previous tree's own
// solution (`previous`, the profile found at `after`): where a family reaches the target twice,
// t_begin is its second solution, while a solution of another family at t_min itself is a
// t_begin equal to t_min (the interval starts right at t_min). A finished leaf has one candidate.
// The tree's `computes` says which of the three times it computes (the refinements on the
// surfaces below); `lone_ramp`: in tree 1B, whether a ramp's only solution at t_min opens the
// interval (step1).
template <class TreeT, class T, class Probe>
TreeTime<T> run_time_tree(const TreeT& tree, const DofProblem<T>& q, Probe& probe,
                          const T& after = -std::numeric_limits<T>::infinity(),
                          Profile previous = Profile::None,
                          gen::type4::FamilyDerived::Shared<T>* shared = nullptr, bool lone_ramp = true) {
  // the tree file's "computes" selects the rule by which the leaf's solution is taken
  // (trees/FORMAT.md, "Rules that stay in C++")
  const TreeKind stage = tree.computes;
  TreeTime<T> r;
  Context<T> c = Context<T>::from(q);
  c.shared_derived = shared;
  const auto leaf = tree.evaluate(c, probe);
  if (!leaf.ok()) { r.status = Status::action_failed; return r; }
  r.leaf = leaf.node;
  // solutions within `slack` of `after` are at `after` (double roots, rounding)
  const T slack = num::loose_tol(T(1 + (after < T(0) ? T(0) : after)));
  // ... and so are those up to `below` before it: a half whose velocity change lies within the
  // velocity precision of half() vanishes there, which shortens a solution next to t_min by up
  // to the triangle it drops, 2 sqrt(dv / jmax) (a window [t_min, t_begin] that closes within it)
  using std::sqrt;
  const T below = slack + 4 * sqrt(T(c.vtol / q.jmax));
  // Tree 1C: a solution within the DOF's time precision of t_begin is at t_begin as well. The
  // end of a duration that much longer moves by no more than the position precision, so no
  // interval opens there (synchronize takes such a time as t_begin). E.g. on its target at a
  // coordinate far beyond the motion (0.25 m, the motion 4e-12 m), the down-and-up family's
  // shortest member (5.8e-9 s) ends below an ulp of the coordinate from the target; the interval
  // ends at the turn back (6.8e-3 s), the family's next solution, and no profile reaches the
  // target between. Formed only for a solution that may be that close (a square root).
  auto at_begin = [&, memo_tp = T(-1)]() mutable {
    using std::abs;
    if (stage != TreeKind::t_end) return slack;
    if (memo_tp < T(0))
      memo_tp = std::max(slack, num::time_precision(c.eps_p, T(std::max(abs(q.v), abs(q.vt))), q.amax));
    return memo_tp;
  };
  bool found = false;
  for (int k = 0; k < leaf.count; ++k) {
    const Profile prof = leaf.profiles[k];
    if (prof == Profile::None) { r.profile = Profile::None; return r; }
    const Profile own = c.sign < T(0) ? mirror(prof) : prof;
    bool lone = false;
    T t;
    ++r.solves;
    bool ok = solve_time(prof, c, T(after - below - c.elapsed), t);
    // The previous tree's own solution, or, in tree 1B, a ramp's solution at t_min: a ramp leaf of
    // 1B stands for the ramp's second solution when it has two (the first is t_min's: on the
    // direct velocity change the ramp's end u = a is that change itself, t_min's profile under
    // another name); a ramp with only the one at t_min opens the interval there. In tree 1C any
    // candidate's solution at t_begin counts as 1B's: on a shape boundary the sibling family is
    // the same profile (PosTrapNegTrap with a zero plateau is PosTrapNegTri).
    const bool ramp_begin = stage == TreeKind::t_begin && shape_of(prof).ramp;
    if (ok && (own == previous || ramp_begin || stage == TreeKind::t_end) &&
        (c.elapsed + t <= after + slack || (stage == TreeKind::t_end && c.elapsed + t <= after + at_begin()))) {
      // look for the family's next solution; in tree 1C, without one the solution at `after` is
      // a double root: the interval closes where it opens (t_end = t_begin, no interval)
      ++r.solves;
      T later;
      bool next = solve_time(prof, c, T(after + at_begin() - c.elapsed), later);
      // In tree 1C the ramps are one family in their first-arc end u across the Tri/Trap cut of
      // the second half (u_star): before t_begin is taken as a double root, the family's next
      // solution is looked for in the sibling's part too (a ramp position that rises, dips and
      // rises again: a trapezoid ramp at t_begin, the triangle ramp after the dip at t_end). Not
      // within `below` after t_begin: on the cut the sibling is t_begin's profile itself, its time
      // off by rounding (5.7e-9 s seen in tree 1B, whose t_begin then closed at once).
      if (stage == TreeKind::t_end && shape_of(prof).ramp) {
        T other;
        const Profile sibling = second_half_sibling(prof);
        ++r.solves;
        if (sibling != Profile::None && solve_time(sibling, c, T(after + below - c.elapsed), other) &&
            (!next || other < later)) {
          later = other;
          next = true;
        }
      }
      if (next) t = later;
      lone = !next && ramp_begin && own != previous;
      ok = next || stage == TreeKind::t_end || (lone && lone_ramp);
    }
    if (ok && (!found || c.elapsed + t < r.time)) {
      r.profile = own;
      r.time = c.elapsed + t < after ? after : T(c.elapsed + t);
      r.lone_ramp_root = lone;
      found = true;
    }
  }
  if (!found) r.status = Status::no_solution;
  return r;
}

template <class T>
struct DofStep1 {
  Status status = Status::ok;
  T t_min{};
  bool has_interval = false;
  T t_begin{}, t_end{};
  Profile profile_min = Profile::None;
  Profile profile_begin = Profile::None, profile_end = Profile::None;
  int solves = 0;  // profile solvers called by the three trees
  // the leaves (node indices of trees 1A, 1B, 1C) whose solutions these are; -1: none reached
  int leaf_min = -1, leaf_begin = -1, leaf_end = -1;
  // the tree (0: 1A, 1: 1B, 2: 1C) whose failure ended Step 1 before the later trees ran; -1: none
  int stopped_at = -1;
};

template <class Trees, class T, class P1A, class P1B, class P1C>
DofStep1<T> step1_normalized(const Trees& trees, const DofProblem<T>& q, P1A& pa, P1B& pb, P1C& pc) {
  DofStep1<T> r;
  // the family's derived quantities of the states the trees share (the prelude's, the frame's)
  gen::type4::FamilyDerived::Shared<T> shared;
  const auto a = run_time_tree(trees.t1a, q, pa, -std::numeric_limits<T>::infinity(), Profile::None, &shared);
  r.solves += a.solves;
  r.leaf_min = a.leaf;
  if (a.status != Status::ok || a.profile == Profile::None) {
    r.status = a.status != Status::ok ? a.status : Status::inconsistent;
    r.stopped_at = 0;
    return r;
  }
  r.t_min = a.time;
  r.profile_min = a.profile;
  TreeTime<T> b, c;
  auto run_bc = [&](bool lone_ramp) {
    b = run_time_tree(trees.t1b, q, pb, r.t_min, r.profile_min, &shared, lone_ramp);
    r.solves += b.solves;
    // A leaf of 1B whose family has no solution after t_min: the window of durations after
    // t_min that reach the target closes within the solvers' precision of t_min (e.g. a target a
    // few dozen ulps ahead of a cruise at vmax at a far coordinate: the exact window is 3.6e-14
    // s, its end below the rounding of the family's parameter). The interval then opens at t_min
    // itself, t_min's profile its first member (1C finds its end after t_min, excluding it):
    // within the time precision that is where it opens.
    if (b.status == Status::no_solution) b = TreeTime<T>{Status::ok, r.profile_min, r.t_min};
    if (b.status != Status::ok) return;
    c = b.profile == Profile::None ? run_time_tree(trees.t1c, q, pc, r.t_min, r.profile_min, &shared)
                                   : run_time_tree(trees.t1c, q, pc, b.time, b.profile, &shared);
    r.solves += c.solves;
  };
  run_bc(true);
  // An interval opened at t_min by a ramp's root there (run_time_tree: a ramp's only solution at
  // t_min, or, below, its solution at t_min when 1B took its later one and 1C found none after
  // that) holds where the window after t_min closes at once (the direct change under the ramp's
  // name, the cruise at vt = vmax for a moment). It is confirmed by tree 2 in its middle, where no
  // profile may reach the target: on the direct change with a beyond amax, PosRampNegTri's root at
  // t_min was t_min's own profile (PosRampNegTrap, its hold 0), and an interval of 1.17 s was
  // reported where the oracle, and tree 2, reach the target all along.
  // (`exact`: within the precision of the problem; otherwise within the motion's tolerance, as
  // synchronize accepts it)
  auto reached_midway = [&](const T& t0, const T& t1, bool need_exact = true) {
    DofTrajectory<T> traj;
    Profile prof{};
    const NoProbe n;
    bool exact = false;
    return step2_normalized(trees, q, T(t0 + (t1 - t0) / 2), traj, prof, n, &exact) == Status::ok &&
           (exact || !need_exact);
  };
  if (b.status == Status::ok && c.status == Status::ok && b.lone_ramp_root && c.profile != Profile::None &&
      c.time > b.time && reached_midway(b.time, c.time))
    run_bc(false);
  r.leaf_begin = b.leaf;
  r.leaf_end = c.leaf;
  if (b.status != Status::ok) { r.status = b.status; r.stopped_at = 1; return r; }
  if (c.status != Status::ok) { r.status = c.status; r.stopped_at = 2; return r; }
  if ((b.profile == Profile::None) != (c.profile == Profile::None)) {
    r.status = Status::inconsistent;
    return r;
  }
  if (b.profile != Profile::None) {
    // t_min <= t_begin <= t_end (paper Sec. VI-A.2), up to rounding where two of them meet
    const T slack = num::loose_tol(c.time);
    if (b.time < r.t_min - slack || c.time < b.time - slack) {
      r.status = Status::inconsistent;
      return r;
    }
    r.t_begin = b.time < r.t_min ? r.t_min : b.time;
    r.t_end = c.time < r.t_begin ? r.t_begin : c.time;
    // 1C finds no solution after 1B's (t_end = t_begin, a double root), and t_begin lies after
    // t_min: either the window [t_min, t_begin] is feasible and t_begin a tangency, or the
    // interval opened at t_min itself and 1B's solution is its end. The solution opening it is
    // then t_min's own within the solvers' precision (the window after t_min closes below it),
    // which 1B skips as the previous tree's, or a ramp's solution at t_min taken as t_min's. Tree
    // 2 decides in the middle of [t_min, t_begin]. E.g. a target within eps_p of the direct change
    // with vt = vmax: the window after t_min (the cruise at vmax of (d - p_d) / vmax going on for
    // a moment) closes within 1e-9 s, and the ramp's later solution 4e-3 s on, which 1C.036 ("the
    // ramp's second solution", its leaves 1C.037/1C.038) takes as t_end, had been taken as t_begin; after a brake from
    // 1.5 amax at vt = vmax, the window closes 2e-7 s after t_min (time precision 2.4e-5 s) and
    // 1B's NegTriPosTri finds the interval's end, 7.45 s, 2.6 s later. (Where 1C finds a later
    // solution, the window up to 1B's solution is feasible: the Fig. 17 state of cycle 3697.)
    const bool reopened = !(r.t_end > r.t_begin) && r.t_begin > r.t_min &&
                          !reached_midway(r.t_min, r.t_begin);
    if (reopened) {
      r.t_end = r.t_begin;
      r.t_begin = r.t_min;
    }
    // 1C's end is the interval's end where tree 2 confirms it on both sides; otherwise the
    // interval goes on to 1C's next solution (a few times at most):
    // - before it, in the middle of an interval shorter than 1e-3 of its end: a hole that opens so
    //   slowly that the family's end stays within eps_p of the target for that long, where 1C's
    //   search takes the first duration the end comes back within eps_p, not the one where it
    //   crosses back (at a coordinate 3.5e9 times the motion: 1C's end 1.7e-4 s after t_begin =
    //   1.54 s, the hole 1.7e-7 m deep there, eps_p 2e-7 m, and its end at 16.7 s). A real hole that
    //   short is infeasible in its middle; longer ones are left unprobed, at no cost.
    // - after it, midway to 1C's next solution: a family whose end comes within eps_p of the
    //   target and turns away again, the target out of reach right after it. In exact arithmetic
    //   a Type IV DOF has one interval and every duration after its end reaches the target (at a
    //   coordinate of 1.5e6 m, eps_p 4.1e-8 m, a pair family's member 3.1e-8 m short of the target
    //   7e-4 s after t_begin, then out of reach up to 1.6 s). Intervals are rare (0.5% of the
    //   reference rows' DOFs have one).
    // The probe records a run of 1C only where its solution becomes the end: coverage counts the
    // runs that decide.
    Profile end_profile = reopened ? b.profile : c.profile;
    int end_leaf = reopened ? b.leaf : c.leaf;
    for (int k = 0; k < 4 && r.t_end > r.t_begin; ++k) {
      const bool no_hole = k == 0 && !reopened && r.t_end - r.t_begin <= T(1e-3) * r.t_end &&
                           reached_midway(r.t_begin, r.t_end);
      const NoProbe quiet;
      const auto e = run_time_tree(trees.t1c, q, quiet, r.t_end, end_profile, &shared);
      r.solves += e.solves;
      if (!(e.status == Status::ok && e.profile != Profile::None && e.time > r.t_end)) break;
      if (!no_hole && reached_midway(r.t_end, e.time, false)) break;
      (void)run_time_tree(trees.t1c, q, pc, r.t_end, end_profile, &shared);
      r.t_end = e.time;
      end_profile = e.profile;
      end_leaf = e.leaf;
    }
    r.has_interval = r.t_end > r.t_begin;
    r.profile_begin = reopened ? r.profile_min : b.profile;
    r.profile_end = end_profile;
    r.leaf_begin = reopened ? -1 : b.leaf;  // (reopened: t_min's own solution opens it)
    r.leaf_end = end_leaf;
  }
  return r;
}

// The trees run on the problem in the units u (units.hpp: its own, units_of, or coarser ones,
// units_for); the times are converted back.
template <class Trees, class T, class P1A, class P1B, class P1C>
DofStep1<T> step1_in(const Trees& trees, const DofProblem<T>& q_caller, const Units& u, P1A& pa,
                     P1B& pb, P1C& pc) {
  return step1_to_caller(step1_normalized(trees, normalized(q_caller, u), pa, pb, pc), u);
}

template <class Trees, class T, class P1A, class P1B, class P1C>
DofStep1<T> step1(const Trees& trees, const DofProblem<T>& q, P1A& pa, P1B& pb, P1C& pc) {
  return step1_in(trees, q, units_of(q), pa, pb, pc);
}

template <class T, class P1A = const NoProbe, class P1B = const NoProbe, class P1C = const NoProbe>
DofStep1<T> step1(const DofProblem<T>& q, P1A& pa, P1B& pb, P1C& pc) {
  return step1(GeneratedTrees{}, q, pa, pb, pc);
}

template <class T>
DofStep1<T> step1(const DofProblem<T>& q) {
  const NoProbe n;
  return step1(q, n, n, n);
}

}  // namespace otg::type4
