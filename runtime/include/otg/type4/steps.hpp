// Type IV Step 1 for one DOF: evaluate the generated trees 1A, 1B, 1C, then solve the leaf's profile
// (step1_solvers.hpp). Like type2/steps.hpp, every function takes a *tree set* (members t1a, t1b,
// t1c with evaluate(Context<T>&, Probe&) and computes) so that the verifier can substitute trees.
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
#include <otg/type4/step2_solvers.hpp>

namespace otg::type4 {

using gen::type4::mirror;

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

struct GeneratedTrees {
  gen::type4::Tree1A t1a;
  gen::type4::Tree1B t1b;
  gen::type4::Tree1C t1c;
  gen::type4::Tree2 t2;
};

// Which time a Step 1 tree computes.
enum class Stage { t_min, t_begin, t_end };

// One Step 1 tree. Every candidate of the leaf is solved and the earliest solution from `after`
// on is taken (1A: after = -infinity; 1B: t_min; 1C: t_begin), except the previous tree's own
// solution (`previous`, the profile found at `after`): where a family reaches the target twice,
// t_begin is its second solution, while a solution of another family at t_min itself is a
// t_begin equal to t_min (the interval starts right at t_min). A finished leaf has one candidate.
// `stage` says which of the three times the tree computes (the refinements on the surfaces below);
// `lone_ramp`: in tree 1B, whether a ramp's only solution at t_min opens the interval (step1).
template <class TreeT, class T, class Probe>
TreeTime<T> run_time_tree(const TreeT& tree, const DofProblem<T>& q, Probe& probe,
                          const T& after = -std::numeric_limits<T>::infinity(),
                          Profile previous = Profile::None,
                          gen::type4::FamilyDerived::Shared<T>* shared = nullptr,
                          Stage stage = Stage::t_min, bool lone_ramp = true) {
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
    if (stage != Stage::t_end) return slack;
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
    const bool ramp_begin = stage == Stage::t_begin && shape_of(prof).ramp;
    if (ok && (own == previous || ramp_begin || stage == Stage::t_end) &&
        (c.elapsed + t <= after + slack || (stage == Stage::t_end && c.elapsed + t <= after + at_begin()))) {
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
      if (stage == Stage::t_end && shape_of(prof).ramp) {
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
      ok = next || stage == Stage::t_end || (lone && lone_ramp);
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

// Step 2 of one DOF in its own units (below); `exact`, if given, tells whether the trajectory
// returned ends on the target within the precision of the problem (otherwise it is the best
// inexact one). Either way it ends within the motion's own tolerance (end_check.hpp, with the
// scales `at_least` in the DOF's units).
template <class Trees, class T, class Probe>
Status step2_normalized(const Trees& trees, const DofProblem<T>& q, const T& t_sync,
                        DofTrajectory<T>& traj, Profile& profile, Probe& probe, bool* exact,
                        const MotionFloor<T>& at_least = {});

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
    b = run_time_tree(trees.t1b, q, pb, r.t_min, r.profile_min, &shared, Stage::t_begin, lone_ramp);
    r.solves += b.solves;
    // A leaf of 1B whose family has no solution after t_min: the window of durations after
    // t_min that reach the target closes within the solvers' precision of t_min (e.g. a target a
    // few dozen ulps ahead of a cruise at vmax at a far coordinate: the exact window is 3.6e-14
    // s, its end below the rounding of the family's parameter). The interval then opens at t_min
    // itself, t_min's profile its first member (1C finds its end after t_min, excluding it):
    // within the time precision that is where it opens.
    if (b.status == Status::no_solution) b = TreeTime<T>{Status::ok, r.profile_min, r.t_min};
    if (b.status != Status::ok) return;
    c = b.profile == Profile::None ? run_time_tree(trees.t1c, q, pc, r.t_min, r.profile_min, &shared, Stage::t_end)
                                   : run_time_tree(trees.t1c, q, pc, b.time, b.profile, &shared, Stage::t_end);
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
    // ramp's second solution") takes as t_end, had been taken as t_begin; after a brake from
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
      const auto e = run_time_tree(trees.t1c, q, quiet, r.t_end, end_profile, &shared, Stage::t_end);
      r.solves += e.solves;
      if (!(e.status == Status::ok && e.profile != Profile::None && e.time > r.t_end)) break;
      if (!no_hole && reached_midway(r.t_end, e.time, false)) break;
      (void)run_time_tree(trees.t1c, q, pc, r.t_end, end_profile, &shared, Stage::t_end);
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

// A trajectory solved for the duration `at` made to end at t_sync instead, by a cruise (a = 0,
// j = 0) lengthened (or shortened) by the shift t_sync - at, the segments after it moving along:
// its last cruise, or, to lengthen a profile without one, a cruise inserted where its
// acceleration passes 0 (between the halves, or at its end: |a| within rounding of 0). The
// end then stays at rest in acceleration and moves by the cruise velocity times the shift only
// (within the position precision where the shift is within the time precision). Without a
// cruise that can take the shift (or a point to insert one), its last hold at +-amax takes it
// (below). Otherwise the last phase is stretched, which moves the end acceleration by
// jmax |t_sync - at|. The segment that takes the shift has its duration changed by it; the
// durations of the others stay as solved.
template <class T>
void retime(DofTrajectory<T>& traj, const T& at, const T& t_sync, const T& amax) {
  using std::abs;
  const T shift = t_sync - at;
  traj.duration = t_sync;
  if (shift == T(0)) return;
  auto move_after = [&](int i, const T& v) {
    for (int k = i; k < traj.count; ++k) {
      Segment<T>& n = traj.segments[static_cast<std::size_t>(k)];
      n.t0 += shift;
      n.p += v * shift;
    }
  };
  auto end_of = [&](int i) { return i + 1 < traj.count ? traj.segments[static_cast<std::size_t>(i + 1)].t0 : at; };
  for (int i = traj.count - 1; i >= 0; --i) {
    Segment<T>& s = traj.segments[static_cast<std::size_t>(i)];
    if (s.a != T(0) || s.j != T(0)) continue;
    if (end_of(i) - s.t0 + shift >= T(0)) {
      // a cruise shorter than the rounding of its absolute times may be shortened by more than
      // its own duration: it ends at 0, the rest of the shift within that rounding
      s.duration += shift;
      if (s.duration < T(0)) s.duration = T(0);
      move_after(i + 1, s.v);
      return;
    }
    break;
  }
  // a profile without a cruise that can take the shift: its last hold at +-amax long enough,
  // which ends earlier or later by the shift at a velocity changed by a * shift (|a| |shift|,
  // within the velocity precision where the shift is the rounding of the phase times); the later
  // segments follow
  auto along_hold = [&]() {
    for (int i = traj.count - 1; i >= 0; --i) {
      Segment<T>& s = traj.segments[static_cast<std::size_t>(i)];
      const T d = end_of(i) - s.t0;
      if (s.j != T(0) || s.a == T(0) || !(d + shift >= T(0))) continue;
      const MotionState<T> old_end = s.at(end_of(i)), new_end = s.at(T(end_of(i) + shift));
      const T dv = new_end.v - old_end.v, dp = new_end.p - old_end.p;
      const T t_next = end_of(i);
      // as the cruise above: a hold shorter than the rounding of its absolute times ends at 0
      s.duration += shift;
      if (s.duration < T(0)) s.duration = T(0);
      for (int k = i + 1; k < traj.count; ++k) {
        Segment<T>& n = traj.segments[static_cast<std::size_t>(k)];
        n.p += dp + dv * (n.t0 - t_next);
        n.v += dv;
        n.t0 += shift;
      }
      return true;
    }
    return false;
  };
  // the last phase stretched: it ends at t_sync
  auto stretch_last = [&]() {
    if (traj.count == 0) return;
    T& d = traj.segments[static_cast<std::size_t>(traj.count - 1)].duration;
    d += shift;
    if (d < T(0)) d = T(0);
  };
  if (shift < T(0) || traj.count >= kMaxSegments || traj.count == 0) {
    if (!along_hold()) stretch_last();
    return;
  }
  for (int i = traj.count; i >= 1; --i) {
    // the start of segment i, or (i = count) the end of the last one, integrated for its own
    // duration: evaluated at the absolute time `at` its acceleration would carry jmax times the
    // rounding of at - t0 (5e-9 units at t = 0.15, jmax = 1.8e8), and the shift would go to the
    // last hold at amax, moving the end velocity by amax times the shift (beyond vt = vmax)
    const Segment<T>& last = traj.segments[static_cast<std::size_t>(traj.count - 1)];
    const MotionState<T> x = i < traj.count ? MotionState<T>{traj.segments[static_cast<std::size_t>(i)].p,
                                                             traj.segments[static_cast<std::size_t>(i)].v,
                                                             traj.segments[static_cast<std::size_t>(i)].a}
                                            : last.at_local(last.duration);
    if (!(abs(x.a) <= num::tol(amax))) continue;
    // (at the end: at `at`, or at the last segment's start where that lies after `at`, a phase
    // shorter than an ulp of the absolute times rounding its start past it)
    const T t0 = i < traj.count ? traj.segments[static_cast<std::size_t>(i)].t0 : (at > last.t0 ? at : last.t0);
    for (int k = traj.count; k > i; --k)
      traj.segments[static_cast<std::size_t>(k)] = traj.segments[static_cast<std::size_t>(k - 1)];
    ++traj.count;
    traj.segments[static_cast<std::size_t>(i)] = Segment<T>{t0, x.p, x.v, T(0), T(0), shift};
    move_after(i + 1, x.v);
    return;
  }
  if (!along_hold()) stretch_last();
}

// Step 2 of one DOF: the profile reaching (pt, vt, 0) exactly at t_sync, written to `traj`. The
// leaf's candidates are tried in order; the first that has a solution is taken.
template <class Trees, class T, class Probe>
Status step2_normalized(const Trees& trees, const DofProblem<T>& q, const T& t_sync,
                        DofTrajectory<T>& traj, Profile& profile, Probe& probe, bool* exact,
                        const MotionFloor<T>& at_least) {
  traj.clear();
  Context<T> c = Context<T>::from(q, t_sync);
  c.sink = &traj;
  const auto leaf = trees.t2.evaluate(c, probe);
  if (!leaf.ok()) return Status::action_failed;
  // A solver accepts phases that end off t_sync by up to loose_tol and an end off the target by
  // up to twice the position precision (states fed back online lie on the surfaces only up to
  // rounding); the trajectory is then retimed to t_sync (retime: its cruise absorbs the
  // difference c.t, which moves the end by v c.t; a hold or the last phase moves velocity or
  // acceleration too). The retimed trajectory is taken when its forward end is the target within
  // the precision of the problem (miss() <= 1: position eps_p, velocity the halves' vtol or the
  // velocity precision, acceleration precision(amax (1 + t_sync))); otherwise it is kept, the
  // best one so far, while the leaf's later candidates are tried (one may end exactly: e.g. at a
  // t_min of a ramp, the cruise family at its end vj = o takes 1.3e-10 s too long, the ramp
  // itself none; at a long motion's t_min the cruise family misses by 1e-8 where the ramp lands).
  // Every candidate is also held to the motion's own tolerance (end_check.hpp): the precision
  // above is relative to the DOF's units, which follow the limits' ratios, and where the motion
  // is far smaller than those units a candidate within it can miss the target by the motion
  // itself. A candidate that misses the motion's tolerance is never returned; when every
  // candidate that solves misses it, the status is `imprecise`.
  const Context<T> start = c;
  // the segments the tree's edges emitted (a brake): retime may move them (a hold of the brake
  // taking the shift), so a rejected candidate restores them
  const DofTrajectory<T> prefix = traj;
  using std::abs;
  // (the segments start at absolute times: the last one's duration rounds by a few ulps of t_sync,
  // dt, over which the end moves by speed dt, acceleration dt and jerk dt)
  const T dt = T(4) * std::numeric_limits<T>::epsilon() * t_sync;
  const T v_scale = num::precision(T(q.vmax + abs(q.v) + abs(q.vt) + q.amax * t_sync));
  // The end is evaluated forward through the emitted segments at the DOF's coordinates: each
  // segment's start position is rounded there (an ulp of |p| + |pt| per segment and per retiming
  // shift, up to kMaxSegments), on top of the eps_p a solver's root may miss by (its distances
  // are differences, free of the coordinates); 64 eps (|p| + |pt|) holds that rounding.
  const T p_round = T(64) * std::numeric_limits<T>::epsilon() * T(abs(q.p) + abs(q.pt));
  const T p_prec = c.eps_p + p_round + (q.vmax + abs(q.v) + abs(q.vt)) * dt;
  const T v_prec = (c.vtol > v_scale ? c.vtol : v_scale) + q.amax * dt;
  const T a_prec = num::precision(T(q.amax * (1 + t_sync))) + q.jmax * dt;
  auto miss = [&](const DofTrajectory<T>& tr) {
    const MotionState<T> e = tr.count == 0 ? MotionState<T>{q.p, q.v, q.a}
                                           : tr.segments[static_cast<std::size_t>(tr.count - 1)].at(tr.duration);
    using std::max;
    return max(T(abs(e.p - q.pt) / p_prec), max(T(abs(e.v - q.vt) / v_prec), T(abs(e.a) / a_prec)));
  };
  const MotionState<T> initial{q.p, q.v, q.a};
  std::optional<DofTrajectory<T>> fallback;  // the best inexact one (no storage touched unless kept)
  Profile fallback_profile = Profile::None;
  T fallback_miss{};
  bool solved = false;  // some candidate solved (when none is returned, each missed the tolerance)
  for (int k = 0; k < leaf.count; ++k) {
    if (!solve_profile(leaf.profiles[k], c)) continue;
    const Profile own = c.sign < T(0) ? mirror(leaf.profiles[k]) : leaf.profiles[k];
    retime(traj, T(t_sync - c.t), t_sync, q.amax);
    const T m = miss(traj);
    solved = true;
    if (!num::is_finite(m) || !ends_within_motion(traj, initial, q.pt, q.vt, true, at_least)) {
      c = start;
      traj = prefix;
      continue;
    }
    if (m <= T(1)) {
      profile = own;
      traj.end = {q.pt, q.vt, T(0)};
      if (exact != nullptr) *exact = true;
      return Status::ok;
    }
    if (!fallback || m < fallback_miss) {
      fallback = traj;
      fallback_profile = own;
      fallback_miss = m;
    }
    c = start;
    traj = prefix;
  }
  if (exact != nullptr) *exact = false;
  if (!fallback) return solved ? Status::imprecise : Status::no_solution;
  traj = *fallback;
  profile = fallback_profile;
  traj.end = {q.pt, q.vt, T(0)};
  return Status::ok;
}

// Step 2 at the synchronization time t_sync of a DOF whose Step 1 gave t_min and t_begin (0
// without an interval) and whose time precision is t_precision (otg::time_precision);
// sync_precision is that of the DOF whose t_min or t_end t_sync is (SyncTime::precision). t_sync
// a little past a t_min or t_begin that opens a hole (two DOFs on their switching surfaces,
// online; by up to both precisions, synchronize): solve at that instant and retime it to t_sync
// (its last cruise absorbs the shift); the end moves by speed * the shift, about the position
// precision. Where the feasible set is one point there
// (an isolated t_min: t_begin = t_min), rounding may put it a few ulps before the computed time:
// the instant tol(anchor) (256 ulps) earlier is tried too. Last, where Step 1's t_min (or t_end)
// lies a rounding before the exact one (the target a little beyond the positions reachable at
// t_sync), the instants tol(t_sync) and t_precision later, retimed the same way. Each retimed
// trajectory is held to the motion's tolerance again (its end moved); the status is `imprecise`
// when some attempt solved and missed only that tolerance. This is what otg::calculate runs.
template <class Trees, class T, class Probe>
Status step2_synced_normalized(const Trees& trees, const DofProblem<T>& q, const T& t_sync,
                               const T& t_min, const T& t_begin, const T& t_precision,
                               const T& sync_precision, DofTrajectory<T>& traj, Profile& profile,
                               Probe& probe, const MotionFloor<T>& at_least = {}) {
  Status s = step2_normalized(trees, q, t_sync, traj, profile, probe, nullptr, at_least);
  bool missed = s == Status::imprecise;
  auto solve_at = [&](const T& at) {
    s = step2_normalized(trees, q, at, traj, profile, probe, nullptr, at_least);
    if (s == Status::ok) {
      retime(traj, at, t_sync, q.amax);
      if (!ends_within_motion(traj, MotionState<T>{q.p, q.v, q.a}, q.pt, q.vt, true, at_least))
        s = Status::imprecise;
    }
    missed = missed || s == Status::imprecise;
  };
  const T slack = sync_within(t_precision, sync_precision) + num::tol(t_sync);
  for (const T& anchor : {t_begin, t_min}) {
    if (!(anchor > T(0)) || t_sync < anchor) continue;
    for (const T& at : {anchor, T(anchor - num::tol(anchor))})
      if (s != Status::ok && t_sync - at <= slack + num::tol(anchor) && at > T(0)) solve_at(at);
  }
  for (const T& later : {num::tol(t_sync), t_precision})
    if (s != Status::ok && later > T(0)) solve_at(T(t_sync + later));
  return s == Status::ok || !missed ? s : Status::imprecise;
}

// The trajectory of one DOF in the caller's units from the same steps in its own (units.hpp).
template <class T>
void to_caller(DofTrajectory<T>& traj, const DofProblem<T>& q_caller, const T& t_sync, const Units& u,
               Status s) {
  from_units(traj, u);
  if (s == Status::ok) {
    traj.duration = t_sync;
    traj.end = {q_caller.pt, q_caller.vt, T(0)};
  }
}

// Step 2 and step2_synced, solved in the units u (as step1_in); the segments are converted back
// exactly.
template <class Trees, class T, class Probe>
Status step2_in(const Trees& trees, const DofProblem<T>& q_caller, const Units& u, const T& t_sync,
                DofTrajectory<T>& traj, Profile& profile, Probe& probe, bool* exact = nullptr) {
  const Status s = step2_normalized(trees, normalized(q_caller, u), to_units(t_sync, u.time), traj,
                                    profile, probe, exact);
  to_caller(traj, q_caller, t_sync, u, s);
  return s;
}

template <class Trees, class T, class Probe>
Status step2(const Trees& trees, const DofProblem<T>& q, const T& t_sync, DofTrajectory<T>& traj,
             Profile& profile, Probe& probe, bool* exact = nullptr) {
  return step2_in(trees, q, units_of(q), t_sync, traj, profile, probe, exact);
}

template <class Trees, class T, class Probe>
Status step2_synced_in(const Trees& trees, const DofProblem<T>& q_caller, const Units& u,
                       const T& t_sync, const T& t_min, const T& t_begin, const T& t_precision,
                       const T& sync_precision, DofTrajectory<T>& traj, Profile& profile,
                       Probe& probe, const MotionFloor<T>& at_least = {}) {
  const MotionFloor<T> own{to_units(at_least.length, u.len), to_units(at_least.speed, u.len - u.time),
                           to_units(at_least.accel, u.len - 2 * u.time)};
  const Status s = step2_synced_normalized(
      trees, normalized(q_caller, u), to_units(t_sync, u.time), to_units(t_min, u.time),
      to_units(t_begin, u.time), to_units(t_precision, u.time), to_units(sync_precision, u.time),
      traj, profile, probe, own);
  to_caller(traj, q_caller, t_sync, u, s);
  return s;
}

template <class Trees, class T, class Probe>
Status step2_synced(const Trees& trees, const DofProblem<T>& q, const T& t_sync, const T& t_min,
                    const T& t_begin, const T& t_precision, const T& sync_precision,
                    DofTrajectory<T>& traj, Profile& profile, Probe& probe) {
  return step2_synced_in(trees, q, units_of(q), t_sync, t_min, t_begin, t_precision,
                         sync_precision, traj, profile, probe);
}

template <class T, class Probe = const NoProbe>
Status step2(const DofProblem<T>& q, const T& t_sync, DofTrajectory<T>& traj, Profile& profile,
             Probe& probe) {
  return step2(GeneratedTrees{}, q, t_sync, traj, profile, probe);
}

template <class T>
Status step2(const DofProblem<T>& q, const T& t_sync, DofTrajectory<T>& traj, Profile& profile) {
  const NoProbe n;
  return step2(q, t_sync, traj, profile, n);
}

}  // namespace otg::type4
