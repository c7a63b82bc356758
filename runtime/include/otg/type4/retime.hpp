// Retiming a trajectory of one DOF solved for one duration to end at another (t_sync), for Step 2
// and its synchronization retries (step2.hpp, step2_synced.hpp).
#pragma once

#include <cmath>

#include <otg/dof_trajectory.hpp>
#include <otg/numeric.hpp>

namespace otg::type4 {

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

}  // namespace otg::type4
