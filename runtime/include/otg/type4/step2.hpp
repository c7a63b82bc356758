// Type IV Step 2 of one DOF: tree 2 decides the profile that reaches the target exactly at t_sync,
// its solver (step2_solvers.hpp) writes the segments; the result in the caller's units.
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
#include <otg/type4/retime.hpp>
#include <otg/type4/step2_solvers.hpp>
#include <otg/type4/tree_set.hpp>

namespace otg::type4 {

// Step 2 of one DOF in its own units: the profile reaching (pt, vt, 0) exactly at t_sync, written
// to `traj`. The leaf's candidates are tried in order; the first that has a solution is taken.
// `exact`, if given, tells whether the trajectory returned ends on the target within the precision
// of the problem (otherwise it is the best inexact one). Either way it ends within the motion's
// own tolerance (end_check.hpp, with the scales `at_least` in the DOF's units).
template <class Trees, class T, class Probe>
Status step2_normalized(const Trees& trees, const DofProblem<T>& q, const T& t_sync,
                        DofTrajectory<T>& traj, Profile& profile, Probe& probe, bool* exact,
                        const MotionFloor<T>& at_least = {}) {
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
