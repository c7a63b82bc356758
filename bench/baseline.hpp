// The enumerate-all-profiles baselines (paper footnote 1): a complete calculation (Steps 1-3) in
// which no decision tree predicts the profile of Step 1.
//
// Type II (enumerate_all): for every DOF, Step 1 by the independent oracle in double precision
// (every extreme profile of every family in both directions is solved; the valid ones and a
// feasibility test give t_min and the inoperative interval), t_sync as in the trees' path, Step 2
// by trying every Step 2 profile family until one reaches the target, Step 3 by sampling. Nothing
// predicts which family applies.
//
// Type IV (enumerate_all_type4): exactly what otg::calculate + Generator::update do, except
// Step 1:
//   validate(in) as calculate();
//   Step 1: per DOF otg::verify::type4::Type4Oracle<double> (verify/include/otg/verify/
//     type4_oracle.hpp): the brake pre-trajectory, then ALL 40 profile families solved for all
//     their solutions (closed forms with a cruise phase, otherwise every root of a polynomial of
//     degree <= 6), each solution integrated and kept if it reaches the target within the limits;
//     the sorted distinct durations are t_min and (t_begin, t_end). The oracle allocates
//     (std::vector, std::string): it is a reference, not a real-time implementation;
//   t_sync: otg::synchronize (sync.hpp) with the same t_precision (otg::time_precision);
//   Step 2: the same as the tree version, otg::type4::step2_synced (tree 2 and its solvers at
//     t_sync, with calculate()'s retry at a t_min / t_begin just before t_sync). Step 2 needs one
//     profile of one duration, which tree 2 names; enumerating its families instead would need
//     tree 2's edge actions (brake, mirroring) re-implemented, so the baseline keeps Step 2 fixed
//     and the ratio measures the Step 1 decision trees against enumerating every family;
//   Step 3: the state one cycle ahead, DofTrajectory::at(cycle), as Generator::update.
#pragma once

#include <otg/otg.hpp>
#include <otg/verify/type2_oracle.hpp>
#include <otg/verify/type4_oracle.hpp>

namespace otg::bench {

template <std::size_t N>
Result enumerate_all(const Input<N>& in, Trajectory<N>& out, double cycle, Output<N>& o) {
  const std::size_t n = in.dofs();
  using gen::type2::Profile;
  for (std::size_t k = 0; k < n; ++k) {
    const verify::type2::Type2Oracle<double> oracle(
        {in.current_position[k], in.current_velocity[k], in.target_position[k],
         in.target_velocity[k], in.max_velocity[k], in.max_acceleration[k]},
        1e-12);
    const auto r = oracle.solve();
    auto& t = out.timing[k];
    t.enabled = true;
    t.t_min = r.t_min;
    t.has_interval = r.has_interval;
    t.t_begin = r.t_begin;
    t.t_end = r.t_end;
  }
  const double t_sync = synchronize<double>(n, [&](std::size_t k) -> const DofTiming<double>& {
    return out.timing[k];
  }).t;
  out.duration = t_sync;
  constexpr Profile all[] = {Profile::PosZeroPos, Profile::PosZeroNeg, Profile::NegZeroPos,
                             Profile::NegZeroNeg};
  for (std::size_t k = 0; k < n; ++k) {
    const DofProblem<double> q{in.current_position[k], in.current_velocity[k], 0,
                               in.target_position[k],  in.target_velocity[k], in.max_velocity[k],
                               in.max_acceleration[k], in.max_jerk[k]};
    bool found = false;
    // the limit phase, the mirror cases and every family: try them all
    for (const bool mirrored : {false, true}) {
      for (const Profile prof : all) {
        auto c = type2::Context<double>::from(q, t_sync);
        out.dof[k].clear();
        c.sink = &out.dof[k];
        if (c.v > c.vmax && !c.phase(-c.amax, (c.v - c.vmax) / c.amax)) continue;
        if (c.v < -c.vmax && !c.phase(c.amax, (-c.vmax - c.v) / c.amax)) continue;
        if (mirrored) c.negate();
        if (type2::solve_profile(prof, c)) { found = true; break; }
      }
      if (found) break;
    }
    if (!found) return Result::error_no_solution;
    out.dof[k].duration = t_sync;
    out.dof[k].end = {q.pt, q.vt, 0};
    const auto s = out.dof[k].at(cycle);
    o.new_position[k] = s.p;
    o.new_velocity[k] = s.v;
    o.new_acceleration[k] = s.a;
  }
  return Result::working;
}

// Type IV, see the header comment. Returns working / finished like Generator::update (finished:
// the target is reached within this cycle), or an error.
template <std::size_t N>
Result enumerate_all_type4(const Input<N>& in, Trajectory<N>& out, double cycle, Output<N>& o) {
  if (validate(in).code != ErrorCode::none) return Result::error_invalid_input;
  const std::size_t n = in.dofs();
  for (std::size_t k = 0; k < n; ++k) {
    const DofProblem<double> q = detail::problem_of(in, k);
    const verify::type4::Type4Oracle<double> oracle(
        {q.p, q.v, q.a, q.pt, q.vt, q.vmax, q.amax, q.jmax});
    const auto& r = oracle.solve();
    if (!r.ok) return Result::error_no_solution;
    DofTiming<double>& t = out.timing[k];
    t.enabled = true;
    t.t_min = r.t_min;
    t.has_interval = r.has_interval;
    t.t_begin = r.t_begin;
    t.t_end = r.t_end;
    t.t_precision = time_precision(q);
  }
  const SyncTime<double> sync = synchronize<double>(n, [&](std::size_t k) -> const DofTiming<double>& {
    return out.timing[k];
  });
  const double t_sync = sync.t;
  out.duration = t_sync;
  if (t_sync > kMaxDuration) return Result::error_invalid_input;
  for (std::size_t k = 0; k < n; ++k) {
    const DofProblem<double> q = detail::problem_of(in, k);
    gen::type4::Profile prof{};
    out.dof[k].clear();
    // as calculate(): with the retry at a t_min or t_begin just before t_sync
    const DofTiming<double>& tk = out.timing[k];
    const NoProbe none;
    const Status s = type4::step2_synced(type4::GeneratedTrees{}, q, t_sync, tk.t_min, tk.t_begin, tk.t_precision,
                                         sync.precision, out.dof[k], prof, none);
    if (s != Status::ok) return Result::error_no_solution;
    const MotionState<double> st = out.dof[k].at(cycle);
    o.new_position[k] = st.p;
    o.new_velocity[k] = st.v;
    o.new_acceleration[k] = st.a;
  }
  o.duration = t_sync;
  return t_sync <= cycle + num::loose_tol(t_sync + cycle) ? Result::finished : Result::working;
}

}  // namespace otg::bench
