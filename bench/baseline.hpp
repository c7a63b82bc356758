// The enumerate-all-profiles baseline (paper footnote 1): for every DOF, Step 1 by the
// independent oracle in double precision (every extreme profile of every family in both
// directions is solved; the valid ones and a feasibility test give t_min and the inoperative
// interval), t_sync as in the trees' path, Step 2 by trying every Step 2 profile family until one
// reaches the target, Step 3 by sampling. Nothing predicts which family applies.
#pragma once

#include <otg/otg.hpp>
#include <otg/verify/type2_oracle.hpp>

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
  });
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

}  // namespace otg::bench
