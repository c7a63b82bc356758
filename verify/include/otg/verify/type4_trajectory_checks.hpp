// Checks of one DOF's Type IV trajectory (otg::DofTrajectory), shared by the Type IV runtime tests
// and the Step 2 checks of `otg verify --family type4` (type4_step2_checks.hpp): the segments
// evaluated forward from the initial state reach the target, at() agrees with them, and velocity,
// acceleration and jerk stay within the limits (from the end of a brake on); `otg verify` also
// checks the segments as data (segments_as_data, forward_check.hpp). Needs the runtime only.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>

#include <otg/otg.hpp>
#include <otg/verify/forward_check.hpp>

namespace otg::verify::trajectory {

// Final position and velocity within 1e-8, acceleration within 1e-10 (absolute): the accuracy the
// reference itself reaches when its trajectories are stepped to their end
// (../shared/reference/README.md); the runtime's precision contract (README "Tolerances") is
// ~1e-11 for the reference's magnitudes.
inline constexpr double kEndTolPV = 1e-8;
inline constexpr double kEndTolA = 1e-10;
// Limits: relative 1e-12 (rounding of a phase that ends exactly on a limit, a few ulps).
inline constexpr double kLimitRel = 1e-12;

// Absolute tolerances of the end state (and of the joints between segments): position, velocity,
// acceleration. The defaults are the ones above; problems of other magnitudes (the scaled units of
// otg::verify's inputs) pass the precision contract of their own scale.
// `loose_start`: the first segment may start off the initial state by these tolerances too (else
// by 1e-12 relative): a half whose velocity change lies within the velocity precision vanishes
// (type4/half.hpp), so a profile may begin at a velocity that far from the initial one.
struct EndTol {
  double p = kEndTolPV, v = kEndTolPV, a = kEndTolA;
  bool loose_start = false;
};

// Evaluating a segment at an absolute time t (the start of the next segment, the end of the
// trajectory) rounds its duration, formed from absolute times, by a few ulps of t; over that
// duration the state moves by speed dt, acceleration dt and jerk dt. The comparisons between
// segments and the limits allow this on top of their own tolerances.
inline double time_rounding(double t) { return 4 * std::numeric_limits<double>::epsilon() * std::fabs(t); }

inline EndTol widened(const EndTol& tol, const DofProblem<double>& q, double t) {
  const double dt = time_rounding(t);
  const double speed = std::fmax(q.vmax, std::fabs(q.v) + q.a * q.a / (2 * q.jmax));
  const double accel = std::fmax(q.amax, std::fabs(q.a));
  return {tol.p + speed * dt, tol.v + accel * dt, tol.a + q.jmax * dt, tol.loose_start};
}

using State = MotionState<double>;

template <std::size_t N>
DofProblem<double> problem_of(const Input<N>& in, std::size_t k) {
  return {in.current_position[k], in.current_velocity[k], in.current_acceleration[k],
          in.target_position[k],  in.target_velocity[k],  in.max_velocity[k],
          in.max_acceleration[k], in.max_jerk[k]};
}

// The state needs no brake: |a| <= amax, |v| <= vmax and the velocity reached when a is brought
// to 0 with the full jerk, v + a |a| / (2 jmax), within +-vmax (all relative `rel`).
inline bool inside_limits(const State& s, const DofProblem<double>& q, double rel = kLimitRel) {
  const double vstop = s.v + s.a * std::fabs(s.a) / (2 * q.jmax);
  return std::fabs(s.a) <= q.amax * (1 + rel) && std::fabs(s.v) <= q.vmax * (1 + rel) &&
         std::fabs(vstop) <= q.vmax * (1 + rel);
}

// The end time of segment i.
inline double segment_end_time(const DofTrajectory<double>& tr, int i) {
  return i + 1 < tr.count ? tr.segments[static_cast<std::size_t>(i + 1)].t0 : tr.duration;
}

// The state at the end of the trajectory evaluated forward (the last segment from its start).
inline State forward_end(const DofTrajectory<double>& tr) {
  if (tr.count == 0) return tr.end;
  return tr.segments[static_cast<std::size_t>(tr.count - 1)].at(tr.duration);
}

inline std::string fmt_state(const char* what, const State& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s (p %.17g, v %.17g, a %.17g)", what, s.p, s.v, s.a);
  return buf;
}

inline bool near_state(const State& x, const State& y, const EndTol& tol) {
  return std::fabs(x.p - y.p) <= tol.p && std::fabs(x.v - y.v) <= tol.v && std::fabs(x.a - y.a) <= tol.a;
}

// The segments start at the initial state, join (each ends where the next starts) and end at
// the target (pt, vt, 0); at() at the end and at 7 interior times agrees with the forward
// evaluation. "" when all holds, else what failed. `end_error` receives the largest |forward
// end - target| of p and v.
inline std::string reaches_target(const DofTrajectory<double>& tr, const DofProblem<double>& q,
                                  double* end_error = nullptr, const EndTol& tol = {}) {
  const State target{q.pt, q.vt, 0};
  const State start{q.p, q.v, q.a};
  if (tr.count == 0) {
    return near_state(start, target, tol) ? "" : "no segments, but not at the target";
  }
  const Segment<double>& s0 = tr.segments[0];
  const double pv0 = 1e-12 * (1 + std::fabs(q.p) + std::fabs(q.v));
  const EndTol start_tol = tol.loose_start ? tol : EndTol{pv0, pv0, 1e-12 * (1 + std::fabs(q.a))};
  if (s0.t0 != 0 || !near_state({s0.p, s0.v, s0.a}, start, start_tol))
    return fmt_state("the first segment does not start at the initial state", {s0.p, s0.v, s0.a});
  const EndTol along = widened(tol, q, tr.duration);
  for (int i = 0; i + 1 < tr.count; ++i) {
    const Segment<double>& n = tr.segments[static_cast<std::size_t>(i + 1)];
    const State e = tr.segments[static_cast<std::size_t>(i)].at(n.t0);
    if (!(n.t0 >= tr.segments[static_cast<std::size_t>(i)].t0))
      return "segment " + std::to_string(i + 1) + " starts before segment " + std::to_string(i);
    if (!near_state(e, {n.p, n.v, n.a}, along))
      return fmt_state(("segment " + std::to_string(i) + " ends off the start of the next").c_str(), e);
  }
  const State fe = forward_end(tr);
  if (end_error) *end_error = std::fmax(std::fabs(fe.p - q.pt), std::fabs(fe.v - q.vt));
  if (!near_state(fe, target, along)) return fmt_state("forward end off the target", fe);
  if (!near_state(tr.at(tr.duration), target, tol))
    return fmt_state("at(duration) off the target", tr.at(tr.duration));
  // (at() and the forward evaluation differ by the joints' misses carried from the end, within
  // the motion's tolerances: forward_check.hpp, carried_to)
  const MotionTol mt = motion_tolerances(start, q.pt, q.vt, !std::isfinite(q.jmax), tr);
  for (int i = 1; i < 8; ++i) {
    const double t = tr.duration * i / 8;
    int k = 0;
    while (k + 1 < tr.count && !(t < tr.segments[static_cast<std::size_t>(k + 1)].t0)) ++k;
    const State f = tr.segments[static_cast<std::size_t>(k)].at(t), b = tr.at(t);
    const MotionTol c = carried_to(mt, tr.count - k, tr.duration - t);
    if (!near_state(f, b, {along.p + c.p, along.v + c.v, along.a + c.a, false}))
      return fmt_state(("at(" + std::to_string(t) + ") differs from the forward evaluation").c_str(), b) +
             fmt_state(" vs", f);
  }
  return "";
}

// The segments as data (forward_check.hpp): each integrated in long double for its own duration
// joins the next, the limits hold, the end is the target, with tolerances of the motion's own
// scale (stricter than the absolute ones above for small motions, and than the precision
// contract where that scales with vmax^2 / amax). "" or the violation.
inline std::string segments_as_data(const DofTrajectory<double>& tr, const DofProblem<double>& q,
                                    const EndContract& contract = {}) {
  if (std::string m = forward_check(q, tr, contract); !m.empty()) return "forward integration: " + m;
  return "";
}

// The first segment from whose start on the limits must hold: 0 when the initial state is
// inside them, else the first segment that starts inside (the end of the brake), or count when
// none does.
inline int first_checked_segment(const DofTrajectory<double>& tr, const DofProblem<double>& q) {
  for (int i = 0; i < tr.count; ++i) {
    const Segment<double>& s = tr.segments[static_cast<std::size_t>(i)];
    if (inside_limits({s.p, s.v, s.a}, q)) return i;
  }
  return tr.count;
}

// |j| <= jmax on every segment; |a| <= amax and |v| <= vmax (relative kLimitRel) on every segment
// from `first` on (v at the ends and at its extremum inside the segment), the ends evaluated at
// absolute times: up to the time rounding dt (above) times jmax for a, and for v what the segment
// moves by over dt, amax dt + jmax dt^2 / 2 (a segment of 2.9e-15 s at t = 2.7e6 s, whose end in
// absolute times lies up to an ulp of t, 4.7e-10 s, beyond it: 3.5e-12 m/s at jmax = 3.3e7).
// "" or the violation.
inline std::string limit_violation(const DofTrajectory<double>& tr, const DofProblem<double>& q,
                                   int first) {
  char buf[200];
  for (int i = 0; i < tr.count; ++i) {
    const Segment<double>& s = tr.segments[static_cast<std::size_t>(i)];
    if (std::fabs(s.j) > q.jmax * (1 + kLimitRel)) {
      std::snprintf(buf, sizeof buf, "segment %d: |j| = %.17g > jmax = %.17g", i, std::fabs(s.j), q.jmax);
      return buf;
    }
    if (i < first) continue;
    const double d = segment_end_time(tr, i) - s.t0;
    const State e = s.at(s.t0 + d);
    const double dt = time_rounding(segment_end_time(tr, i));
    if (std::fmax(std::fabs(s.a), std::fabs(e.a)) > q.amax * (1 + kLimitRel) + q.jmax * dt) {
      std::snprintf(buf, sizeof buf, "segment %d: |a| = %.17g > amax = %.17g", i,
                    std::fmax(std::fabs(s.a), std::fabs(e.a)), q.amax);
      return buf;
    }
    double vpeak = std::fmax(std::fabs(s.v), std::fabs(e.v));
    if (s.j != 0) {
      const double tau = -s.a / s.j;  // where the acceleration passes 0
      if (tau > 0 && tau < d) vpeak = std::fmax(vpeak, std::fabs(s.at(s.t0 + tau).v));
    }
    if (vpeak > q.vmax * (1 + kLimitRel) + q.amax * dt + q.jmax * dt * dt / 2) {
      std::snprintf(buf, sizeof buf, "segment %d: |v| = %.17g > vmax = %.17g", i, vpeak, q.vmax);
      return buf;
    }
  }
  return "";
}

}  // namespace otg::verify::trajectory
