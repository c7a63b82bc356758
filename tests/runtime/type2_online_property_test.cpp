// Online property on random multi-DOF Type II problems (paper Sec. III, requirements 1-3): with
// constant target and limits and the outputs fed back, every cycle succeeds, the synchronization
// time stays constant over the whole motion, every cycle's state lies on the first cycle's
// trajectory, the limits hold, and the target is reached at t_sync.
// Inputs: the reference files' distribution (otg::verify::ReferenceDraw, ../shared/reference/README.md),
// plus a share of DOFs started beyond their velocity limit, and targets at rest or moving.
// Tolerances: time 1e-9 (1 + t_sync) s. States against the first trajectory: position
// 1e-8 (1 + |p|): re-planning from fed-back states over up to 10^5 cycles accumulates a drift of
// about 1e-10 (README "Tolerances"). Velocity 1e-6 (1 + vmax): where a cruise is about to end,
// the re-planned cruise velocity absorbs that drift over the remaining cruise time, which can be
// as short as one cycle, so it may move by drift / cycle = 1e-10 / 1e-3 = 1e-7 (seen: 5e-8);
// a wrong profile differs by orders of magnitude more. Target within 1e-9.
// These tolerances are those of Replanning::every_cycle (the paper's loop: every cycle
// recalculates from the fed-back state). In Replanning::on_change (the default) the trajectory is
// continued: every output is bitwise the first trajectory's state, no cycle after the first
// calculates, and elapsed time plus time left equals t_sync to 1e-12 t_sync (the rounding of
// c * cycle and of one subtraction).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

#include <otg/verify/reference_inputs.hpp>

namespace {

template <std::size_t K>
void run_random_online(std::uint64_t seed, int problems, double& worst_sync_drift, otg::Replanning mode) {
  const bool exact = mode == otg::Replanning::on_change;
  std::vector<otg::Input<K>> inputs(static_cast<std::size_t>(problems));
  std::mt19937_64 rng(seed);
  otg::verify::ReferenceDraw draw;
  for (auto& in : inputs)
    for (std::size_t k = 0; k < K; ++k) draw.dof(rng, in, k, false);
  rng.seed(seed);  // the perturbations below draw the same sequence again, as before
  std::uniform_real_distribution<double> u01(0, 1);
  const double cycle = 0.001;
  for (int i = 0; i < problems; ++i) {
    otg::Input<K> in = inputs[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < K; ++k)
      if (u01(rng) < 0.2) in.current_velocity[k] = in.max_velocity[k] * (1 + u01(rng)) * (u01(rng) < 0.5 ? -1 : 1);
    otg::Generator<K> gen(cycle, mode);
    otg::Output<K> out;
    otg::Result r = gen.update(in, out);
    ASSERT_TRUE(r == otg::Result::working || r == otg::Result::finished) << "problem " << i;
    const otg::Trajectory<K> first = gen.trajectory();
    const double t_sync = first.duration;
    int c = 1;
    while (r == otg::Result::working) {
      out.pass_to_input(in);
      r = gen.update(in, out);
      ASSERT_TRUE(r == otg::Result::working || r == otg::Result::finished)
          << "problem " << i << " cycle " << c << ": " << otg::error_code_name(gen.diagnostic().code)
          << " DOF " << gen.diagnostic().dof;
      const double t_now = c * cycle;
      ASSERT_EQ(out.new_calculation, !exact) << "problem " << i << " cycle " << c;
      const double drift = std::fabs(out.duration + t_now - t_sync);
      worst_sync_drift = std::max(worst_sync_drift, drift);
      ASSERT_LE(drift, exact ? 1e-12 * t_sync : 1e-9 * (1 + t_sync)) << "problem " << i << " cycle " << c;
      for (std::size_t k = 0; k < K; ++k) {
        const auto e = first.at(k, (c + 1) * cycle);
        if (exact) {
          ASSERT_EQ(out.new_position[k], e.p) << "problem " << i << " cycle " << c << " DOF " << k;
          ASSERT_EQ(out.new_velocity[k], e.v) << "problem " << i << " cycle " << c << " DOF " << k;
          ASSERT_EQ(out.new_acceleration[k], e.a) << "problem " << i << " cycle " << c << " DOF " << k;
        }
        ASSERT_NEAR(out.new_position[k], e.p, 1e-8 * (1 + std::fabs(e.p))) << "problem " << i << " cycle " << c << " DOF " << k;
        ASSERT_NEAR(out.new_velocity[k], e.v, 1e-6 * (1 + in.max_velocity[k])) << "problem " << i << " cycle " << c << " DOF " << k;
        ASSERT_LE(std::fabs(out.new_acceleration[k]), in.max_acceleration[k]);
      }
      ++c;
      ASSERT_LT(c, 2000000) << "problem " << i << " does not finish";
    }
    for (std::size_t k = 0; k < K; ++k) {
      const double late = c * cycle - t_sync;  // after t_sync the target velocity is held
      EXPECT_NEAR(out.new_position[k], in.target_position[k] + in.target_velocity[k] * late, 1e-9 * (1 + std::fabs(in.target_position[k])));
      EXPECT_NEAR(out.new_velocity[k], in.target_velocity[k], 1e-9);
    }
  }
}

TEST(Type2OnlineProperty, RandomThreeDof) {
  for (const auto mode : {otg::Replanning::on_change, otg::Replanning::every_cycle}) {
    double drift = 0;
    run_random_online<3>(11, 150, drift, mode);
    std::printf("largest t_sync drift over all cycles: %.3g s\n", drift);
  }
}

TEST(Type2OnlineProperty, RandomSixDof) {
  for (const auto mode : {otg::Replanning::on_change, otg::Replanning::every_cycle}) {
    double drift = 0;
    run_random_online<6>(20261212 + 106, 100, drift, mode);
    std::printf("largest t_sync drift over all cycles: %.3g s\n", drift);
  }
}

}  // namespace
