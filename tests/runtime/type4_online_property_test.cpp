// Online property on random multi-DOF Type IV problems (paper Sec. III, requirements 1-3), like
// type2_online_property_test.cpp: with constant target and limits and the outputs fed back at
// 1 kHz until finished, every cycle succeeds, t_sync stays constant, every cycle's state lies on
// the first cycle's trajectory, velocity, acceleration and jerk stay within the limits once the
// state is inside them, and the last trajectory ends at the target. Both replanning modes:
//   on_change (the default): the trajectory is calculated once and continued. Exact: every output
//     is bitwise the first trajectory's state at (c + 1) cycle times; no cycle after the first
//     calculates; elapsed time plus time left equals t_sync to 1e-12 t_sync (the rounding of
//     c * cycle and of one subtraction); the first trajectory ends exactly on the target state.
//   every_cycle (the paper's loop): every cycle recalculates from the fed-back state, whose
//     position carries its own rounding (up to ulp(p) / 2 per cycle, README "Online generator").
//     The time left drifts by up to the bound of the README, 1e-9 s + the sum over the cycles of
//     ulp(p) / (2 |v|) of the DOF that sets t_sync (the time its target moves away per ulp).
// Inputs: the distribution of the reference files (../shared/reference/README.md), seeded:
//   p0, pf ~ N(0, 4); v0, a0, vf ~ N(0, 0.8), non-zero with probability 0.9, 0.8, 0.7;
//   vmax = U(0.1, 12) + |vf|, amax = U(0.1, 12), jmax = U(0.1, 12)
// (states beyond the limits included: the brake is part of the trajectory).
// Tolerances (every_cycle):
//   states against the first trajectory: position 1e-8 (1 + |p|), velocity 1e-7 (1 + vmax),
//     acceleration 1e-6 (1 + amax). Each cycle re-plans from a fed-back state that carries the
//     rounding of the cycles before (~1e-13 per cycle over up to ~10^4 cycles); where a phase is
//     about to end, the re-planned phase times absorb that drift over the remaining phase time,
//     which can be a fraction of a cycle, so velocity and acceleration may move by drift / time;
//     a wrong profile differs by orders of magnitude more. The largest deviations are printed.
// Both modes:
//   limits: |v| <= vmax, |a| <= amax relative 1e-12; jerk |a(t+T) - a(t)| <= jmax T (1 + 1e-9)
//     (a finite difference of accelerations, rounding ~1e-15 amax); checked for a DOF from the
//     first cycle whose input state is inside its limits (otg::verify::trajectory::inside_limits) on.
//   target: the last trajectory reaches it (type4_trajectory_checks.hpp: 1e-8 p, v / 1e-10 a), and
//     the output of the last cycle is the target (moving on with the target velocity).
// CI time: on_change, 1000 + 1000 problems, ~3 s; every_cycle ~20 s for its 200 + 100 problems
// (1.4e6 + 1.2e6 cycles; 40 + 25 did not reach problems 45 and 29, where a crossing-finder change
// once failed) and ~5 s for the two long regression problems. The printed figures are over the cycles before a
// problem's first failure.
// Longer runs (nightly, closing notes): OTG_ONLINE_PROBLEMS=N sets the problem count of the
// random tests (same seeds: the first problems are those of the CI run).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <otg/otg.hpp>
#include <otg/verify/reference_inputs.hpp>

#include <otg/verify/type4_trajectory_checks.hpp>

namespace {

constexpr double kCycle = 0.001;
constexpr int kReported = 10;

template <std::size_t K>
otg::Input<K> random_input(std::mt19937_64& rng) {
  otg::verify::ReferenceDraw draw;  // the distribution of ../shared/reference
  otg::Input<K> in;
  for (std::size_t k = 0; k < K; ++k) draw.dof(rng, in, k, true);
  return in;
}

template <std::size_t K>
std::string describe(const otg::Input<K>& in) {
  std::string s = "{";
  auto arr = [&](const char* key, const auto& x) {
    if (s.size() > 1) s += ",";
    s += std::string("\"") + key + "\":[";
    for (std::size_t k = 0; k < K; ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.17g", k ? "," : "", x[k]);
      s += buf;
    }
    s += "]";
  };
  arr("current_position", in.current_position);
  arr("current_velocity", in.current_velocity);
  arr("current_acceleration", in.current_acceleration);
  arr("target_position", in.target_position);
  arr("target_velocity", in.target_velocity);
  arr("max_velocity", in.max_velocity);
  arr("max_acceleration", in.max_acceleration);
  arr("max_jerk", in.max_jerk);
  return s + "}";
}

struct Stats {
  int problems = 0, cycles = 0, failures = 0;
  double drift = 0, drift_of_bound = 0, dev_p = 0, dev_v = 0, dev_a = 0;
  std::vector<std::string> failed;  // one line per failed problem
  void fail(const std::string& what) {
    ++failures;
    failed.push_back(what);
    if (failures <= kReported) ADD_FAILURE() << what;
  }
};

// The DOF whose t_min or interval end is t_sync (sync.hpp): its time left is the trajectory's.
template <std::size_t K>
std::size_t setting_dof(const otg::Trajectory<K>& tr) {
  std::size_t best = 0;
  double gap = INFINITY;
  for (std::size_t k = 0; k < K; ++k) {
    const auto& t = tr.timing[k];
    if (!t.enabled) continue;
    double g = std::fabs(t.t_min - tr.duration);
    if (t.has_interval) g = std::fmin(g, std::fabs(t.t_end - tr.duration));
    if (g < gap) { gap = g; best = k; }
  }
  return best;
}

// One problem; false (and a failure recorded) at its first violation.
template <std::size_t K>
bool run_one(const otg::Input<K>& start, int id, Stats& st, otg::Replanning mode) {
  const bool exact = mode == otg::Replanning::on_change;
  const std::string tag = std::string(exact ? "[on_change] " : "[every_cycle] ") + "problem " +
                          std::to_string(id) + " " + describe(start);
  otg::Input<K> in = start;
  otg::Generator<K> gen(kCycle, mode);
  otg::Output<K> out;
  otg::Result r = gen.update(in, out);
  if (r != otg::Result::working && r != otg::Result::finished) {
    st.fail(tag + ": cycle 0: " + otg::error_code_name(gen.diagnostic().code));
    return false;
  }
  const otg::Trajectory<K> first = gen.trajectory();
  const double t_sync = first.duration;
  if (!out.new_calculation || out.time_since_calculation != 0 || out.duration != t_sync) {
    st.fail(tag + ": cycle 0 does not report its calculation");
    return false;
  }
  bool inside[K];
  double prev_a[K];
  for (std::size_t k = 0; k < K; ++k) {
    inside[k] = otg::verify::trajectory::inside_limits({in.current_position[k], in.current_velocity[k], in.current_acceleration[k]},
                                         otg::verify::trajectory::problem_of(in, k));
    prev_a[k] = in.current_acceleration[k];
  }
  double bound = 1e-9;  // every_cycle: the drift bound so far
  char buf[400];
  for (int c = 0;; ++c) {
    const double t_next = (c + 1) * kCycle;
    for (std::size_t k = 0; k < K; ++k) {
      const auto q = otg::verify::trajectory::problem_of(in, k);
      const auto e = first.at(k, t_next);
      const double dp = std::fabs(out.new_position[k] - e.p), dv = std::fabs(out.new_velocity[k] - e.v),
                   da = std::fabs(out.new_acceleration[k] - e.a);
      st.dev_p = std::fmax(st.dev_p, dp / (1 + std::fabs(e.p)));
      st.dev_v = std::fmax(st.dev_v, dv / (1 + q.vmax));
      st.dev_a = std::fmax(st.dev_a, da / (1 + q.amax));
      const bool on = exact ? out.new_position[k] == e.p && out.new_velocity[k] == e.v && out.new_acceleration[k] == e.a
                            : dp <= 1e-8 * (1 + std::fabs(e.p)) && dv <= 1e-7 * (1 + q.vmax) && da <= 1e-6 * (1 + q.amax);
      if (!on) {
        std::snprintf(buf, sizeof buf, ": cycle %d DOF %zu off the first trajectory: (%.17g, %.17g, %.17g) vs (%.17g, %.17g, %.17g)",
                      c, k, out.new_position[k], out.new_velocity[k], out.new_acceleration[k], e.p, e.v, e.a);
        st.fail(tag + buf);
        return false;
      }
      if (inside[k]) {
        const bool ok = std::fabs(out.new_velocity[k]) <= q.vmax * (1 + otg::verify::trajectory::kLimitRel) &&
                        std::fabs(out.new_acceleration[k]) <= q.amax * (1 + otg::verify::trajectory::kLimitRel) &&
                        std::fabs(out.new_acceleration[k] - prev_a[k]) <= q.jmax * kCycle * (1 + 1e-9);
        if (!ok) {
          std::snprintf(buf, sizeof buf, ": cycle %d DOF %zu beyond the limits: v %.17g, a %.17g (before: %.17g)",
                        c, k, out.new_velocity[k], out.new_acceleration[k], prev_a[k]);
          st.fail(tag + buf);
          return false;
        }
      }
      prev_a[k] = out.new_acceleration[k];
    }
    ++st.cycles;
    if (r == otg::Result::finished) {
      // the last trajectory ends at the target; the output is the target, moved on with vt
      for (std::size_t k = 0; k < K; ++k) {
        const auto q = otg::verify::trajectory::problem_of(in, k);
        // on_change: the trajectory is the first one, planned from the start state
        const std::string reach = otg::verify::trajectory::reaches_target(
            gen.trajectory().dof[k], exact ? otg::verify::trajectory::problem_of(start, k) : q);
        // past the last trajectory's end (every_cycle: that end carries the drift checked above)
        const double late = out.time_since_calculation + kCycle - gen.trajectory().duration;
        const auto end = first.at(k, t_sync);
        if (!reach.empty() || (exact && !(end.p == q.pt && end.v == q.vt && end.a == 0)) ||
            std::fabs(out.new_position[k] - (q.pt + q.vt * late)) > otg::verify::trajectory::kEndTolPV ||
            std::fabs(out.new_velocity[k] - q.vt) > otg::verify::trajectory::kEndTolPV ||
            std::fabs(out.new_acceleration[k]) > otg::verify::trajectory::kEndTolA) {
          std::snprintf(buf, sizeof buf, ": cycle %d DOF %zu does not end at the target: ", c, k);
          st.fail(tag + buf + reach);
          return false;
        }
      }
      return true;
    }
    out.pass_to_input(in);
    for (std::size_t k = 0; k < K; ++k)
      if (!inside[k])
        inside[k] = otg::verify::trajectory::inside_limits({in.current_position[k], in.current_velocity[k], in.current_acceleration[k]},
                                             otg::verify::trajectory::problem_of(in, k));
    if (!exact) {
      // this cycle's fed-back position of the setting DOF moved its target by up to ulp / (2 |v|)
      const std::size_t s = setting_dof(gen.trajectory());
      const double p = in.current_position[s], v = in.current_velocity[s];
      if (v != 0) bound += (std::nextafter(std::fabs(p), INFINITY) - std::fabs(p)) / (2 * std::fabs(v));
    }
    r = gen.update(in, out);
    if (r != otg::Result::working && r != otg::Result::finished) {
      const auto& d = gen.diagnostic();
      std::snprintf(buf, sizeof buf, ": cycle %d: %s (DOF %d, %s); that cycle's input: ", c + 1,
                    otg::error_code_name(d.code), d.dof, d.field);
      st.fail(tag + buf + describe(in));
      return false;
    }
    if (out.new_calculation == exact || out.time_since_calculation != (exact ? (c + 1) * kCycle : 0.0)) {
      std::snprintf(buf, sizeof buf, ": cycle %d: new_calculation %d, time since the calculation %.17g", c + 1,
                    int(out.new_calculation), out.time_since_calculation);
      st.fail(tag + buf);
      return false;
    }
    const double drift = std::fabs(out.time_since_calculation + out.duration - t_sync + (exact ? 0 : t_next));
    const double allowed = exact ? 1e-12 * t_sync : bound;
    if (drift <= allowed) {
      st.drift = std::fmax(st.drift, drift);  // the largest accepted one
      st.drift_of_bound = std::fmax(st.drift_of_bound, drift / allowed);
    } else {
      std::snprintf(buf, sizeof buf, ": cycle %d: t_sync drifted by %.3g s (allowed %.3g s)", c + 1, drift, allowed);
      st.fail(tag + buf);
      return false;
    }
    if (c > 2000000) { st.fail(tag + ": does not finish"); return false; }
  }
}

// Problem i of the seeded sequence of random_input.
template <std::size_t K>
otg::Input<K> nth_input(std::uint64_t seed, int i) {
  std::mt19937_64 rng(seed);
  for (int j = 0; j < i; ++j) (void)random_input<K>(rng);
  return random_input<K>(rng);
}

template <std::size_t K>
void run_random_online(std::uint64_t seed, int problems, otg::Replanning mode) {
  if (const char* n = std::getenv("OTG_ONLINE_PROBLEMS")) {
    problems = std::atoi(n);
    ASSERT_GT(problems, 0) << "OTG_ONLINE_PROBLEMS must be a positive count, not '" << n << "'";
  }
  std::mt19937_64 rng(seed);
  Stats st;
  for (int i = 0; i < problems; ++i) {
    ++st.problems;
    run_one(random_input<K>(rng), i, st, mode);
  }
  std::printf("[%zu DOFs, %s] %d problems, %d cycles; largest t_sync drift (accepted cycles) %.3g s (%.3g of the "
              "bound); largest deviation from the first trajectory: p %.3g (relative to 1 + |p|), v %.3g (to 1 + vmax), "
              "a %.3g (to 1 + amax); %d failed\n", K, mode == otg::Replanning::on_change ? "on_change" : "every_cycle",
              st.problems, st.cycles, st.drift, st.drift_of_bound, st.dev_p, st.dev_v, st.dev_a, st.failures);
  for (const auto& f : st.failed) std::printf("    FAILED %s\n", f.c_str());
  EXPECT_EQ(st.failures, 0);
}

constexpr std::uint64_t kSeed3 = 20261214, kSeed6 = 20261215;

TEST(Type4OnlineProperty, RandomThreeDof) { run_random_online<3>(kSeed3, 1000, otg::Replanning::on_change); }

TEST(Type4OnlineProperty, RandomSixDof) { run_random_online<6>(kSeed6, 1000, otg::Replanning::on_change); }

TEST(Type4OnlineProperty, RandomThreeDofEveryCycle) { run_random_online<3>(kSeed3, 200, otg::Replanning::every_cycle); }

TEST(Type4OnlineProperty, RandomSixDofEveryCycle) { run_random_online<6>(kSeed6, 100, otg::Replanning::every_cycle); }

// Problems 653 (3 DOFs, 463 s) and 303 (6 DOFs, 883 s) of the 1000-problem runs: the DOF that sets
// t_sync cruises for hundreds of seconds at |p| ~ 100, where each fed-back position rounds by the
// same fraction of an ulp; recalculating every cycle, t_sync follows that rounding (1.4e-9 s after
// 3.2e5 cycles in 653, 1.7e-8 s after 5.9e5 in 303), within the bound; continuing, it cannot.
TEST(Type4OnlineProperty, LongCruiseRoundingContinued) {
  Stats st;
  EXPECT_TRUE(run_one(nth_input<3>(kSeed3, 653), 653, st, otg::Replanning::on_change));
  EXPECT_TRUE(run_one(nth_input<6>(kSeed6, 303), 303, st, otg::Replanning::on_change));
  EXPECT_GT(st.cycles, 1300000);
}

TEST(Type4OnlineProperty, LongCruiseRoundingEveryCycle) {
  Stats st;
  EXPECT_TRUE(run_one(nth_input<3>(kSeed3, 653), 653, st, otg::Replanning::every_cycle));
  EXPECT_TRUE(run_one(nth_input<6>(kSeed6, 303), 303, st, otg::Replanning::every_cycle));
  std::printf("largest drift %.3g s (%.3g of the bound)\n", st.drift, st.drift_of_bound);
  EXPECT_GT(st.drift, 1e-9);  // the rounding the bound counts is there
}

// Problems 532 and 747 of the 1000-problem 6-DOF run: recalculating every cycle, DOF 5 (not the
// one that sets t_sync) re-plans its final cruise at a t_sync that drifted by 1.7e-8 s; the
// cruise family's profile ends on the target up to the rounding of the segments' start positions
// at |p| = 4.7 and 9.3. Step 2 accepts that rounding (64 eps (|p| + |pt|), steps.hpp) on top of
// the position precision; without it the cruise was refused and a dip profile of -jmax taken,
// 1.9e-6 m/s off the first trajectory.
TEST(Type4OnlineProperty, CruiseEndRoundedAtItsCoordinatesEveryCycle) {
  Stats st;
  EXPECT_TRUE(run_one(nth_input<6>(kSeed6, 532), 532, st, otg::Replanning::every_cycle));
  EXPECT_TRUE(run_one(nth_input<6>(kSeed6, 747), 747, st, otg::Replanning::every_cycle));
  EXPECT_EQ(st.failures, 0);
}

}  // namespace

// Problem 872 of the 1000-problem 6-DOF run: 1.0075 s before the end, DOFs 0 and 1 each have an
// inoperative interval that opens at the instant DOF 2's t_min stands for (each time off it by up
// to its DOF's precision); t_sync jumped by 18 s when synchronize() allowed one DOF's precision
// only (sync.hpp). Cycle 0's input.
TEST(Type4OnlineProperty, IntervalsOpeningAtTheSyncInstant) {
  otg::Input<6> in;
  in.current_position = {3.8791781939767769, 7.8994754149048187, -4.1335036618682581,
                         6.0535900236267608, 0.077758206347172509, 3.1199963670356725};
  in.current_velocity = {0.32997596853767347, 1.4146605961908687, 0.14394765070824356,
                         -0.12029531749931882, 0, 0.35744718040093398};
  in.current_acceleration = {-0.23528567450008664, -0.8411416825452428, 0.22626753427539584,
                             0.013043984727674133, 1.2707668751676264, -0.70184437980904424};
  in.target_position = {3.9025249966562532, 4.5997117480032159, -1.0809576803318417,
                        -5.813096372770846, 4.5162955814298131, 5.9780842723533132};
  in.target_velocity = {1.6465592714542414, 1.2726037743180285, -0.062645968285655163,
                        -0.020651849519283512, 0, -0.2054468231801968};
  in.max_velocity = {5.4598166765862697, 5.5985591945818349, 2.1484374055597342,
                     0.1619961708800419, 10.124955531056106, 2.6378811101275921};
  in.max_acceleration = {0.30523204292959893, 11.727429845658955, 6.8609210562550915,
                         2.6791389238548504, 3.8837246940865904, 6.4166349911649831};
  in.max_jerk = {3.86365307261813, 1.8594283633322786, 0.40299051354221138,
                 1.6157324619538942, 10.628052694235564, 9.1465572332051455};
  for (const auto mode : {otg::Replanning::on_change, otg::Replanning::every_cycle}) {
    Stats st;
    EXPECT_TRUE(run_one(in, 872, st, mode));
    EXPECT_EQ(st.failures, 0);
  }
}
