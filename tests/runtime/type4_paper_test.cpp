// The paper's Type IV examples through the library (Sec. VIII): Fig. 17 (4 DOFs from an arbitrary
// state of motion) and Figs. 18/19 (2 DOFs, with and without the sensor event).
// Closed forms (derived by hand, independent of the code) for Fig. 19 without the event: both
// DOFs start and end at rest and reach amax; a DOF that also reaches vmax needs the acceleration
// time Ta = vmax / amax + amax / jmax and covers vmax Ta / 2 in it, so t_min = Ta + dp / vmax:
//   DOF 0: 300/200 + 200/400 + 700/300 = 13/3 s;  DOF 1: 200/300 + 300/500 + 650/200 = 4.51666.. s.
// Tolerance 1e-12 s for these (a few ulps of ~5 s). Against the paper's printed figures: its
// resolution (1 ms, 1 mm). The paper's cycle counts for Fig. 17 (5340) and Fig. 19 without the
// event (4518 ms) are each one cycle more than ceil(t_sync / 1 ms) = 5339 and 4517: the paper
// counts the cycle that outputs the target state as well; the tests allow 2 ms for them.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

#include "paper_inputs.hpp"
#include <otg/verify/type4_trajectory_checks.hpp>

namespace {

constexpr double kCycle = 0.001;

using otg::examples::fig17_input;
using otg::examples::fig19_input;

// Every DOF of `tr` reaches its target at t_sync, within the limits (after a brake).
template <std::size_t N>
void expect_reaches_target_within_limits(const otg::Input<N>& in, const otg::Trajectory<N>& tr,
                                         const char* what) {
  for (std::size_t k = 0; k < N; ++k) {
    const auto q = otg::verify::trajectory::problem_of(in, k);
    EXPECT_EQ(tr.dof[k].duration, tr.duration) << what << " DOF " << k;
    EXPECT_EQ(otg::verify::trajectory::reaches_target(tr.dof[k], q), "") << what << " DOF " << k;
    const int first = otg::verify::trajectory::first_checked_segment(tr.dof[k], q);
    EXPECT_LT(first, tr.dof[k].count) << what << " DOF " << k;
    EXPECT_EQ(otg::verify::trajectory::limit_violation(tr.dof[k], q, first), "") << what << " DOF " << k;
  }
}

TEST(PaperFig19, WithoutEventClosedForms) {
  const auto in = fig19_input();
  otg::Trajectory<2> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  EXPECT_NEAR(tr.timing[0].t_min, 13.0 / 3, 1e-12);
  EXPECT_NEAR(tr.timing[1].t_min, 200.0 / 300 + 300.0 / 500 + 650.0 / 200, 1e-12);
  EXPECT_FALSE(tr.timing[0].has_interval);
  EXPECT_FALSE(tr.timing[1].has_interval);
  // t_sync = DOF 1's t_min; the paper: both reach the target at 4518 ms
  EXPECT_EQ(tr.duration, tr.timing[1].t_min);
  EXPECT_NEAR(tr.duration, 4.5167, 0.00005);
  EXPECT_NEAR(tr.duration, 4.518, 0.002);
  // "both DOFs are transferred into their target positions by trapezoidal acceleration profiles
  // ... with symmetrical velocity profiles"
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_STREQ(tr.profile[k], "PosTrapZeroNegTrap") << k;
    for (const double t : {0.3, 1.0, 1.7, 2.2})
      EXPECT_NEAR(tr.at(k, t).v, tr.at(k, tr.duration - t).v, 1e-9) << "DOF " << k << " t " << t;
  }
  expect_reaches_target_within_limits(in, tr, "Fig. 19 without event");
  // the sensor detects the obstacle at 1674 ms, where the paper reads 1P = 300 mm (DOF 0)
  EXPECT_NEAR(tr.at(0, 1.674).p, 300, 1);
}

// The online run of Fig. 19 with the sensor event, as examples/scenarios/fig19.json describes it:
// at cycle 1674 the target becomes (800, 600) with V = (100, 100); in the cycle after it was
// reached, (800, 850) at rest again. Paper: reached at 3879 ms (the second switching) and
// "finally reached at t = 6 s" (the figure: 5998-5999 ms).
// Both replanning modes: on_change calculates in cycle 0 and in the two event cycles only.
void fig19_online(otg::Replanning mode) {
  otg::Input<2> in = fig19_input();
  otg::Generator<2> gen(kCycle, mode);
  otg::Input<2> planned_from = in;
  int calculations = 0;
  otg::Output<2> out;
  int phase = 0;              // 0: first target, 1: the intermediate, 2: back to the first
  double reached[3] = {-1, -1, -1};
  int reached_cycle[3] = {-1, -1, -1};
  double previous_a[2] = {0, 0};
  for (int cycle = 0; cycle < 60000; ++cycle) {
    if (phase == 0 && cycle == 1674) {
      in.target_position = {800, 600};
      in.target_velocity = {100, 100};
      phase = 1;
    } else if (phase == 1 && reached_cycle[1] >= 0) {
      in.target_position = {800, 850};
      in.target_velocity = {0, 0};
      phase = 2;
      EXPECT_EQ(cycle, 3879) << "the second switching";
    }
    const otg::Result r = gen.update(in, out);
    ASSERT_TRUE(r == otg::Result::working || r == otg::Result::finished)
        << "cycle " << cycle << ": " << otg::error_code_name(gen.diagnostic().code);
    calculations += out.new_calculation;
    if (out.new_calculation) planned_from = in;  // trajectory() starts at this input's state
    if (mode == otg::Replanning::on_change) {
      EXPECT_EQ(out.new_calculation, cycle == 0 || cycle == 1674 || cycle == 3879) << cycle;
    } else {
      EXPECT_TRUE(out.new_calculation) << cycle;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      ASSERT_LE(std::fabs(out.new_velocity[k]), in.max_velocity[k] * (1 + 1e-12)) << cycle;
      ASSERT_LE(std::fabs(out.new_acceleration[k]), in.max_acceleration[k] * (1 + 1e-12)) << cycle;
      // jerk: a finite difference of accelerations of ~300 (rounding ~1e-13)
      ASSERT_LE(std::fabs(out.new_acceleration[k] - previous_a[k]), in.max_jerk[k] * kCycle * (1 + 1e-9)) << cycle;
      previous_a[k] = out.new_acceleration[k];
    }
    if (r == otg::Result::finished && reached_cycle[phase] < 0) {
      reached_cycle[phase] = cycle;
      reached[phase] = cycle * kCycle + out.duration;
      // both DOFs reach their target at the same instant, the end of the synchronized trajectory
      expect_reaches_target_within_limits(planned_from, gen.trajectory(), phase == 1 ? "intermediate" : "final");
      if (phase == 1) {
        for (std::size_t k = 0; k < 2; ++k) {  // both pass their target position in this cycle
          EXPECT_LT(in.current_position[k], in.target_position[k]) << k;
          EXPECT_GT(out.new_position[k], in.target_position[k]) << k;
        }
      }
      if (phase == 2) break;
    }
    out.pass_to_input(in);
  }
  EXPECT_EQ(reached_cycle[0], -1) << "the first target is replaced before it is reached";
  std::printf("Fig. 19 online (%s): intermediate target reached at %.6f s (cycle %d), final at %.6f s (cycle %d); "
              "%d calculations\n", mode == otg::Replanning::on_change ? "on_change" : "every_cycle",
              reached[1], reached_cycle[1], reached[2], reached_cycle[2], calculations);
  if (mode == otg::Replanning::on_change) {
    EXPECT_EQ(calculations, 3);
  }
  EXPECT_GT(reached[1], 3.878);
  EXPECT_LE(reached[1], 3.879);
  EXPECT_GE(reached[2], 5.998);
  EXPECT_LE(reached[2], 5.999);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(out.new_position[k], in.target_position[k], otg::verify::trajectory::kEndTolPV) << k;
    EXPECT_NEAR(out.new_velocity[k], 0, otg::verify::trajectory::kEndTolPV) << k;
    EXPECT_NEAR(out.new_acceleration[k], 0, otg::verify::trajectory::kEndTolA) << k;
  }
}

TEST(PaperFig19, OnlineWithSensorEvent) { fig19_online(otg::Replanning::on_change); }

TEST(PaperFig19, OnlineWithSensorEventEveryCycle) { fig19_online(otg::Replanning::every_cycle); }

// Fig. 17 (Sec. VIII-A): t_sync = 5340 ms in the paper, determined by DOF 3 (1-based: index 2);
// the Step 2 profiles NegTrapZeroPosTri, PosTriZeroNegTri, NegTrapZeroPosTri, NegTriZeroNegTrap.
TEST(PaperFig17, SynchronizationAndProfiles) {
  const auto in = fig17_input();
  otg::Trajectory<4> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  EXPECT_NEAR(tr.duration, 5.3381, 0.0005);
  EXPECT_NEAR(tr.duration, 5.340, 0.002);
  EXPECT_EQ(tr.duration, tr.timing[2].t_min);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_LE(tr.timing[k].t_min, tr.timing[2].t_min) << k;
    EXPECT_FALSE(tr.timing[k].has_interval && tr.timing[k].t_begin < tr.duration &&
                 tr.duration < tr.timing[k].t_end) << k;
  }
  const char* expected[] = {"NegTrapZeroPosTri", "PosTriZeroNegTri", "NegTrapZeroPosTri",
                            "NegTriZeroNegTrap"};
  for (std::size_t k = 0; k < 4; ++k) EXPECT_STREQ(tr.profile[k], expected[k]) << "DOF " << k;
  expect_reaches_target_within_limits(in, tr, "Fig. 17");
}

// "The input parameters remained constant during the whole execution time": online, t_sync stays
// the same in every cycle (1e-9 s) and the loop finishes at t_sync.
void fig17_online(otg::Replanning mode) {
  otg::Input<4> in = fig17_input();
  otg::Generator<4> gen(kCycle, mode);
  otg::Output<4> out;
  otg::Result r = gen.update(in, out);
  ASSERT_EQ(r, otg::Result::working);
  const double t_sync = out.duration;
  int cycle = 0;
  double drift = 0;
  while (r == otg::Result::working && cycle < 10000) {
    out.pass_to_input(in);
    r = gen.update(in, out);
    ++cycle;
    ASSERT_TRUE(r == otg::Result::working || r == otg::Result::finished)
        << "cycle " << cycle << ": " << otg::error_code_name(gen.diagnostic().code);
    drift = std::fmax(drift, std::fabs(cycle * kCycle + out.duration - t_sync));
  }
  ASSERT_EQ(r, otg::Result::finished);
  std::printf("Fig. 17 online: finished in cycle %d; largest t_sync drift %.3g s\n", cycle, drift);
  EXPECT_LE(drift, 1e-9);
  EXPECT_EQ(cycle + 1, static_cast<int>(std::ceil(t_sync / kCycle)));  // cycles 0 .. cycle
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(out.new_position[k], in.target_position[k] + in.target_velocity[k] * ((cycle + 1) * kCycle - t_sync),
                otg::verify::trajectory::kEndTolPV) << k;
    EXPECT_NEAR(out.new_velocity[k], in.target_velocity[k], otg::verify::trajectory::kEndTolPV) << k;
    EXPECT_NEAR(out.new_acceleration[k], 0, otg::verify::trajectory::kEndTolA) << k;
  }
}

TEST(PaperFig17, OnlineConstantInputs) { fig17_online(otg::Replanning::on_change); }

TEST(PaperFig17, OnlineConstantInputsEveryCycle) { fig17_online(otg::Replanning::every_cycle); }

// The state of DOF 3 (index 3) fed back in cycle 3697 of the online run above (a = -amax exactly:
// the hold phase of its NegTrap; the target lies on the direct velocity change within eps_p), as
// one problem. The independent oracle (verify/, Type4Oracle in long double and cpp_bin_float_50)
// gives t_min 1.6411328159510395 s and the interval (1.6487202619015306, 3.4023474395297922) s
// (t_begin family PosTriNegTrap); tolerance 1e-6 s + 1e-6 t as for the reference files. Step 2
// confirms the window: it finds a profile at 1.645 s and none at 1.65 s. (Tree 1B once took the
// ramp's end u = a, the direct change itself, for t_begin: step1.hpp, run_time_tree.)
TEST(PaperFig17, FedBackStateOfCycle3697) {
  const otg::DofProblem<double> q{-36.959450361963917, 17.33984478531141, -300, -400, -400, 600, 300, 600};
  const auto s1 = otg::type4::step1(q);
  ASSERT_EQ(s1.status, otg::Status::ok) << otg::status_name(s1.status);
  const auto tol = [](double t) { return 1e-6 + 1e-6 * t; };
  EXPECT_NEAR(s1.t_min, 1.6411328159510395, tol(1.64));
  ASSERT_TRUE(s1.has_interval);
  EXPECT_NEAR(s1.t_begin, 1.6487202619015306, tol(1.65));
  EXPECT_NEAR(s1.t_end, 3.4023474395297922, tol(3.4));
  // inside the window [t_min, t_begin] Step 2 has a profile, inside the interval none (eq. 29)
  otg::DofTrajectory<double> traj;
  otg::gen::type4::Profile prof{};
  EXPECT_EQ(otg::type4::step2(q, 1.645, traj, prof), otg::Status::ok);
  EXPECT_EQ(otg::type4::step2(q, 1.65, traj, prof), otg::Status::no_solution);
}

}  // namespace
