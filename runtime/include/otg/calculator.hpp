// One complete calculation (paper Fig. 5): Step 1 per selected DOF, t_sync, Step 2 per DOF.
// The family of each DOF follows from its limits: no jerk limit (max_jerk = +inf) = Type II,
// a finite jerk limit = Type IV; DOFs of both families synchronize with each other.
#pragma once

#include <cmath>
#include <cstddef>

#include <otg/end_check.hpp>
#include <otg/parameters.hpp>
#include <otg/problem.hpp>
#include <otg/result.hpp>
#include <otg/status.hpp>
#include <otg/sync.hpp>
#include <otg/trajectory.hpp>
#include <otg/type2/steps.hpp>
#include <otg/type4/steps.hpp>
#include <otg/validate.hpp>

namespace otg {

namespace detail {
constexpr ErrorCode error_of(Status s) noexcept {
  switch (s) {
    case Status::ok: return ErrorCode::none;
    case Status::action_failed: return ErrorCode::action_failed;
    case Status::no_solution: return ErrorCode::no_solution;
    case Status::inconsistent: return ErrorCode::inconsistent;
    case Status::imprecise: return ErrorCode::imprecise;
  }
  return ErrorCode::no_solution;
}

// Copy one DOF's Step 1 result (either family) into its timing; returns its status.
template <class Step1, class T>
Status take_step1(const Step1& s1, DofTiming<T>& tk, const char*& profile_min) noexcept {
  tk.t_min = s1.t_min;
  tk.has_interval = s1.has_interval;
  tk.t_begin = s1.t_begin;
  tk.t_end = s1.t_end;
  profile_min = profile_name(s1.profile_min);  // found by ADL in the family's gen namespace
  return s1.status;
}

template <std::size_t N, class T>
DofProblem<T> problem_of(const Input<N, T>& in, std::size_t k) noexcept {
  return {in.current_position[k], in.current_velocity[k], in.current_acceleration[k],
          in.target_position[k],  in.target_velocity[k],  in.max_velocity[k],
          in.max_acceleration[k], in.max_jerk[k]};
}
}  // namespace detail

// Time precision of a DOF at the begin of its inoperative interval: a duration longer than
// t_begin by dt moves the end of the motion by up to max(|v|, |vt|) dt, or, where the
// velocities vanish (a double root), by amax dt^2 / 4; both are kept within the position
// precision, which Step 2 allows on top of the eps_p a state may lie off a surface. Each DOF is
// solved in its own units (units.hpp), and so is its precision.
// q: the problem in the units u it is solved in (normalized); the precision is in the caller's.
template <class T>
T time_precision_normalized(const DofProblem<T>& q, const Units& u) noexcept {
  using std::abs;
  const T eps_p = num::is_finite(q.jmax) ? type4::Context<T>::position_precision(q)
                                         : type2::Context<T>::from(q).eps_p;
  const T speed = abs(q.v) > abs(q.vt) ? T(abs(q.v)) : T(abs(q.vt));
  return from_units(num::time_precision(eps_p, speed, q.amax), u.time);
}

template <class T>
T time_precision(const DofProblem<T>& q) noexcept {
  const Units u = units_of(q);
  return time_precision_normalized(normalized(q, u), u);
}

namespace detail {
// Step 1 of DOF q in the units u: its timing (the caller's units) and the name of its t_min
// profile; the status of the tree run.
template <class T>
Status step1_in_units(const DofProblem<T>& q, const Units& u, DofTiming<T>& tk, const char*& profile_min) noexcept {
  const DofProblem<T> qn = normalized(q, u);
  const NoProbe none;
  const Status status =
      num::is_finite(q.jmax)
          ? take_step1(step1_to_caller(type4::step1_normalized(type4::GeneratedTrees{}, qn, none, none, none), u),
                       tk, profile_min)
          : take_step1(step1_to_caller(type2::step1_normalized(type2::GeneratedTrees{}, qn, none, none, none), u),
                       tk, profile_min);
  if (status != Status::ok) {
    tk = DofTiming<T>{};
    profile_min = "";
    return status;
  }
  tk.enabled = true;
  tk.t_precision = time_precision_normalized(qn, u);
  return status;
}

// calculate() below; with `chain` (per DOF, the units of the calculation whose output `in`'s state
// is), each DOF is solved in units_for(q, chain[k]) instead of its own units. `chain` may be
// &out.units: DOF k's entry is read before it is overwritten.
template <std::size_t N, class T>
Result calculate_in(const Input<N, T>& in, Trajectory<N, T>& out, Diagnostic& diag,
                    const DofVector<Units, N>* chain) noexcept {
  diag = validate(in);
  if (diag.code == ErrorCode::unsupported_type) return Result::error_unsupported;
  if (diag.code != ErrorCode::none) return Result::error_invalid_input;
  const std::size_t n = in.dofs();
  if (out.dofs() != n) {
    diag = {ErrorCode::wrong_dof_count, -1, "trajectory"};
    return Result::error_invalid_input;
  }

  // Step 1
  for (std::size_t k = 0; k < n; ++k) {
    DofTiming<T>& tk = out.timing[k];
    tk = DofTiming<T>{};
    out.profile[k] = "";
    out.profile_min[k] = "";
    out.dof[k].clear();
    if (!in.enabled[k]) {
      out.hold[k] = {in.current_position[k], in.current_velocity[k], in.current_acceleration[k]};
      continue;
    }
    const DofProblem<T> q = detail::problem_of(in, k);
    const Units u = chain && k < chain->size() ? units_for(q, (*chain)[k]) : units_of(q);
    out.units[k] = u;
    const Status status = detail::step1_in_units(q, u, tk, out.profile_min[k]);
    if (status != Status::ok) {
      diag = {detail::error_of(status), static_cast<int>(k), "step1"};
      return Result::error_no_solution;
    }
  }
  // Synchronization and Step 2. A t_sync that synchronize takes for a DOF's t_begin within the
  // time precisions (sync.hpp) is one that DOF reaches by its t_begin profile retimed; where it
  // has no profile there (a t_sync set by a DOF whose own time precision is far coarser), its
  // interval holds strictly (DofTiming::strict) and synchronization runs again. Every profile is
  // held to the motion's own tolerance (end_check.hpp): the solvers' precision is relative to
  // their DOF's units, which follow the limits' ratios, so where the motion is far smaller than
  // that unit a profile can miss its target by the motion itself. Such a miss inside the interval
  // makes it strict, one at t_begin itself closes it ([t_begin, t_end), DofTiming::closed), as
  // does one in a window [t_min, t_begin] within the DOF's time precision (then [t_min, t_end)),
  // and anywhere else the calculation fails with `imprecise`: no trajectory is returned that
  // misses its target. Each retry makes one DOF stricter, so there are at most 2 n.
  for (;;) {
    const SyncTime<T> sync = synchronize<T>(n, [&](std::size_t k) -> const DofTiming<T>& {
      return out.timing[k];
    });
    const T t_sync = sync.t;
    out.duration = t_sync;
    if (t_sync > T(kMaxDuration)) {
      diag = {ErrorCode::out_of_range, -1, "duration"};
      return Result::error_invalid_input;
    }

    bool retry = false;
    for (std::size_t k = 0; k < n && !retry; ++k) {
      if (!in.enabled[k]) continue;
      const DofProblem<T> q = detail::problem_of(in, k);
      const bool jerk_limited = num::is_finite(q.jmax);
      MotionFloor<T> floor{};
      if (chain) {
        const Units& u = out.units[k];
        floor = {from_units(T(1), u.len), from_units(T(1), u.len - u.time), from_units(T(1), u.len - 2 * u.time)};
      }
      Status s;
      if (jerk_limited) {
        gen::type4::Profile prof{};
        // with the retry at t_min or t_begin when t_sync lies a few ulps past one (type4/step2_synced.hpp);
        // Step 2 takes only profiles within the motion's tolerance (`imprecise` when every one
        // that solves misses it)
        const DofTiming<T>& tk = out.timing[k];
        const NoProbe none;
        s = type4::step2_synced_in(type4::GeneratedTrees{}, q, out.units[k], t_sync, tk.t_min, tk.t_begin,
                                   tk.t_precision, sync.precision, out.dof[k], prof, none, floor);
        out.profile[k] = gen::type4::profile_name(prof);
      } else {
        gen::type2::Profile prof{};
        const NoProbe none;
        s = type2::step2_in(type2::GeneratedTrees{}, q, out.units[k], t_sync, out.dof[k], prof, none);
        out.profile[k] = gen::type2::profile_name(prof);
      }
      // (Type IV Step 2 has held its result to this tolerance already, in the DOF's units, whose
      // conversion is exact: powers of two)
      const bool missed =
          s == Status::imprecise ||
          (s == Status::ok && !jerk_limited && !ends_within_motion(out.dof[k], {q.p, q.v, q.a}, q.pt, q.vt, false, floor));
      if (s != Status::ok || missed) {
        out.profile[k] = "";
        DofTiming<T>& tk = out.timing[k];
        if (tk.has_interval && t_sync < tk.t_end) {
          if (!tk.strict && tk.t_begin < t_sync) {
            tk.strict = true;
            retry = true;
            continue;
          }
          if (missed && !tk.closed && !(t_sync < tk.t_begin)) {
            tk.closed = true;
            retry = true;
            continue;
          }
          // a window [t_min, t_begin] within the DOF's time precision whose profile misses: the
          // target touches the positions reachable there within the solvers' precision only
          // (the reachable set at its closest 2.8e-4 m short, eps_p 7.6e-4 m, the motion's
          // tolerance 1.1e-4 m); the window is part of the interval, [t_min, t_end)
          if (missed && !tk.closed && !(t_sync < tk.t_min) && tk.t_begin - tk.t_min <= tk.t_precision) {
            tk.t_begin = tk.t_min;
            tk.closed = true;
            retry = true;
            continue;
          }
        }
        diag = missed ? Diagnostic{ErrorCode::imprecise, static_cast<int>(k), "step2"}
                      : Diagnostic{detail::error_of(s), static_cast<int>(k), "step2"};
        return Result::error_no_solution;
      }
    }
    if (!retry) break;
  }
  return Result::finished;
}
}  // namespace detail

// Calculate the trajectory for `in`. On success returns Result::finished and fills `out`; on
// failure returns an error and describes it in `diag`. Allocates nothing; throws nothing.
template <std::size_t N, class T>
Result calculate(const Input<N, T>& in, Trajectory<N, T>& out, Diagnostic& diag) noexcept {
  return detail::calculate_in<N, T>(in, out, diag, nullptr);
}

}  // namespace otg
