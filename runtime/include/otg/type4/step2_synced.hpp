// Type IV Step 2 at the synchronization time: the retries at the DOF's t_min and t_begin and just
// after t_sync where t_sync lies within the time precision of a boundary of its feasible set.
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
#include <otg/type4/step2.hpp>

namespace otg::type4 {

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

}  // namespace otg::type4
