// Type II Steps 1 and 2 for one DOF: evaluate the generated trees, then solve the leaf's profile.
//
// Every function has an overload taking a *tree set* first: an object with members t1a, t1b, t1c
// (Step 1: computes t_min, t_begin, t_end) and t2 (Step 2: profile), each with
//   LeafRef<Profile> evaluate(Context<T>&, Probe&)   and   TreeKind computes
// (members or static members). The production path passes GeneratedTrees, whose members are the
// empty generated structs: the calls resolve statically to the generated code, exactly as before.
// The verifier passes interpreted trees (verify/include/otg/verify/interpreter.hpp) to run the
// same steps on mutated copies of the JSON trees.
#pragma once

#include <otg/generated/type2/trees.hpp>
#include <otg/status.hpp>
#include <otg/tree_support.hpp>
#include <otg/type2/context.hpp>
#include <otg/type2/step1_solvers.hpp>
#include <otg/type2/step2_solvers.hpp>

namespace otg::type2 {

using gen::type2::mirror;

// Result of one Step 1 tree: the time (edge-action time included) and the profile in the DOF's
// own frame, or Profile::None (1B/1C: no inoperative interval).
template <class T>
struct TreeTime {
  Status status = Status::ok;
  Profile profile = Profile::None;
  T time{};
  int leaf = -1;  // node index of the leaf reached
};

// The generated trees of Type II as a tree set (see the top of this file); empty.
struct GeneratedTrees {
  gen::type2::Tree1A t1a;
  gen::type2::Tree1B t1b;
  gen::type2::Tree1C t1c;
  gen::type2::Tree2 t2;
};

// One Step 1 tree (any tree type with evaluate() and computes, e.g. gen::type2::Tree1A{}).
template <class TreeT, class T, class Probe>
TreeTime<T> run_time_tree(const TreeT& tree, const DofProblem<T>& q, Probe& probe) {
  TreeTime<T> r;
  Context<T> c = Context<T>::from(q);
  const auto leaf = tree.evaluate(c, probe);
  if (!leaf.ok()) { r.status = Status::action_failed; return r; }
  r.leaf = leaf.node;
  for (int k = 0; k < leaf.count; ++k) {
    const Profile prof = leaf.profiles[k];
    if (prof == Profile::None) { r.profile = Profile::None; return r; }
    T t;
    if (solve_time(prof, tree.computes, c, t)) {
      r.profile = c.sign < T(0) ? mirror(prof) : prof;
      r.time = c.elapsed + t;
      return r;
    }
  }
  r.status = Status::no_solution;
  return r;
}

template <class Tree, class T, class Probe>
TreeTime<T> run_time_tree(const DofProblem<T>& q, Probe& probe) {
  return run_time_tree(Tree{}, q, probe);
}

// Step 1 of one DOF: t_min (tree 1A) and the inoperative interval (trees 1B, 1C).
template <class T>
struct DofStep1 {
  Status status = Status::ok;
  T t_min{};
  bool has_interval = false;
  T t_begin{}, t_end{};
  Profile profile_min = Profile::None;
};

template <class Trees, class T, class P1A, class P1B, class P1C>
DofStep1<T> step1_normalized(const Trees& trees, const DofProblem<T>& q, P1A& pa, P1B& pb, P1C& pc) {
  DofStep1<T> r;
  const auto a = run_time_tree(trees.t1a, q, pa);
  if (a.status != Status::ok) { r.status = a.status; return r; }
  if (a.profile == Profile::None) { r.status = Status::inconsistent; return r; }
  r.t_min = a.time;
  r.profile_min = a.profile;
  const auto b = run_time_tree(trees.t1b, q, pb);
  if (b.status != Status::ok) { r.status = b.status; return r; }
  const auto c = run_time_tree(trees.t1c, q, pc);
  if (c.status != Status::ok) { r.status = c.status; return r; }
  if ((b.profile == Profile::None) != (c.profile == Profile::None)) {
    r.status = Status::inconsistent;
    return r;
  }
  if (b.profile != Profile::None) {
    // t_min <= t_begin <= t_end (paper Sec. VI-A.2), up to rounding where two of them meet
    // (e.g. t_begin = t_min when the target lies where the direct velocity change ends)
    const T slack = num::loose_tol(c.time);
    if (b.time < r.t_min - slack || c.time < b.time - slack) {
      r.status = Status::inconsistent;
      return r;
    }
    r.t_begin = b.time < r.t_min ? r.t_min : b.time;
    r.t_end = c.time < r.t_begin ? r.t_begin : c.time;
    r.has_interval = r.t_end > r.t_begin;  // equal ends: an empty interval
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

// Step 2 of one DOF: the profile reaching (pt, vt) exactly at t_sync, written to `traj`.
template <class Trees, class T, class Probe>
Status step2_normalized(const Trees& trees, const DofProblem<T>& q, const T& t_sync,
                        DofTrajectory<T>& traj, Profile& profile, Probe& probe) {
  traj.clear();
  Context<T> c = Context<T>::from(q, t_sync);
  c.sink = &traj;
  const auto leaf = trees.t2.evaluate(c, probe);
  if (!leaf.ok()) return Status::action_failed;
  const Context<T> at_leaf = c;
  const int segments_before = traj.count;
  for (int k = 0; k < leaf.count; ++k) {
    Profile solved = leaf.profiles[k];  // the family actually solved (a neighbour on a boundary)
    if (solve_profile(leaf.profiles[k], c, &solved)) {
      profile = c.sign < T(0) ? mirror(solved) : solved;
      traj.duration = t_sync;
      traj.end = {q.pt, q.vt, T(0)};
      return Status::ok;
    }
    c = at_leaf;  // undo a failed candidate
    traj.count = segments_before;
  }
  return Status::no_solution;
}

// Solved in the units u (as step1_in); the segments are converted back exactly.
template <class Trees, class T, class Probe>
Status step2_in(const Trees& trees, const DofProblem<T>& q_caller, const Units& u, const T& t_sync,
                DofTrajectory<T>& traj, Profile& profile, Probe& probe) {
  const Status s = step2_normalized(trees, normalized(q_caller, u), to_units(t_sync, u.time), traj,
                                    profile, probe);
  from_units(traj, u);
  if (s == Status::ok) {
    traj.duration = t_sync;
    traj.end = {q_caller.pt, q_caller.vt, T(0)};
  }
  return s;
}

template <class Trees, class T, class Probe>
Status step2(const Trees& trees, const DofProblem<T>& q, const T& t_sync, DofTrajectory<T>& traj,
             Profile& profile, Probe& probe) {
  return step2_in(trees, q, units_of(q), t_sync, traj, profile, probe);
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

}  // namespace otg::type2
