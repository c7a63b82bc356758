// Type IV Step 2 properties (issue 4), on random problems of the documented distribution
// (verify/include/otg/verify/type4_inputs.hpp, verify/TYPE4_INPUTS.md), with the fixed-duration
// oracle Type4Reach as the independent reference:
//  (a) outside the inoperative interval (t_min, t_begin, t_end, beyond, t_begin + the time
//      precision) tree 2 reaches the target exactly at t within the limits;
//  (b) strictly inside it tree 2 finds no profile, and the oracle confirms that none exists;
//  (c) on a decision boundary of tree 2 both sides give the same trajectory (eq. 31);
//  (d) 2 to 6 DOFs through otg::calculate: t_sync is the smallest common feasible time, every DOF
//      reaches its target at t_sync within its limits;
//  (e) every leaf's declared domain of tree 2 holds whenever the leaf is reached.
// The checks and their tolerances are in verify/include/otg/verify/type4_step2_checks.hpp.
// Sample count and seed: RC_PARAMS (CTest sets a fixed seed and OTG_TYPE4_STEP2_SAMPLES).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <otg/verify/type4_step2_checks.hpp>

namespace {

namespace t4 = otg::verify::type4;
t4::Probes probes;
t4::Step2Stats stats;
t4::SyncStats sync_stats;
const otg::type4::GeneratedTrees trees;

TEST(Type4Step2, OutsideTheIntervalReachesTheTarget) {
  EXPECT_TRUE(rc::check("tree 2 reaches the target outside the interval", [](const t4::Draw& d) {
    const int which = *otg::verify::uniform_int(0, otg::verify::kStep2Times);
    const double u = *otg::verify::unit();
    bool applicable = true;
    const auto f = t4::check_step2_outside(trees, d, which, u, probes, stats, applicable);
    RC_PRE(applicable);
    if (f) RC_FAIL(t4::to_json(d) + " which " + std::to_string(which) + " u " + std::to_string(u) + "\n" + *f);
  }));
}

TEST(Type4Step2, InsideTheIntervalNoProfile) {
  EXPECT_TRUE(rc::check("no profile strictly inside the interval", [](const t4::Draw& d) {
    const double u = *otg::verify::unit();
    bool applicable = true;
    const auto f = t4::check_step2_inside(trees, d, u, probes, stats, applicable);
    RC_PRE(applicable);
    if (f) RC_FAIL(t4::to_json(d) + " u " + std::to_string(u) + "\n" + *f);
  }));
}

TEST(Type4Step2, BoundariesAgree) {
  EXPECT_TRUE(rc::check("both sides of a tree 2 boundary give the same trajectory", [](const t4::Draw& d) {
    const int which = *otg::verify::uniform_int(0, otg::verify::kStep2Times);
    const double u = *otg::verify::unit();
    const double rel = *rc::gen::element(1e-6, 1e-3, 1e-1);
    bool applicable = true;
    const auto f = t4::check_boundary(trees, t4::boundary_case(trees, d, which, u, rel), probes, applicable);
    RC_PRE(applicable);
    if (f) RC_FAIL(*f);
  }));
}

TEST(Type4Step2, SynchronizedDofsReachTheirTargets) {
  EXPECT_TRUE(rc::check("t_sync is the smallest common time; every DOF reaches its target", [] {
    const t4::SyncCase c = *t4::sync_cases();
    bool applicable = true;
    const auto f = t4::check_sync(c, sync_stats, applicable);
    RC_PRE(applicable);
    if (f) RC_FAIL(*f);
  }));
}

// The measure-zero path 2.101 -> 2.103 -> 2.112 (both halves trapezoids already at the lowest
// junction: o = v_up1 = v_up2, a state on the acceleration limit): problems constructed on it
// (type4_step2_checks.hpp, threshold_problem) take both its edges, and Step 2 is right there at
// every duration kind.
TEST(Type4Step2, ThresholdProblemsTakeTheMeasureZeroPath) {
  using Tree = otg::gen::type4::Tree2;
  auto edge_index = [](const char* from, const char* to) {
    for (int k = 0; k < Tree::edge_count; ++k)
      if (std::string(Tree::nodes[Tree::edges[k].from].id) == from && std::string(Tree::nodes[Tree::edges[k].to].id) == to)
        return k;
    return -1;
  };
  const int first = edge_index("2.101", "2.103"), edge = edge_index("2.103", "2.112");
  ASSERT_GE(first, 0);
  ASSERT_GE(edge, 0);
  const auto before_first = probes.t2.edges[static_cast<std::size_t>(first)];
  const auto before = probes.t2.edges[static_cast<std::size_t>(edge)];
  for (int i = 0; i < 40; ++i) {
    const double u[5] = {0.1 + 0.02 * i, 0.9 - 0.02 * i, 0.013 * i, 0.5 + 0.01 * i, 0.025 * i};
    const t4::Draw d = t4::threshold_problem(u, i % 2 ? 1.0 : -1.0);
    for (int which = 0; which < otg::verify::kStep2Times; ++which) {
      bool applicable = true;
      const auto f = t4::check_step2_outside(trees, d, which, 0.37, probes, stats, applicable);
      EXPECT_FALSE(f.has_value()) << t4::to_json(d) << " which " << which << ": " << f.value_or("");
    }
  }
  EXPECT_GT(probes.t2.edges[static_cast<std::size_t>(first)], before_first);
  EXPECT_GT(probes.t2.edges[static_cast<std::size_t>(edge)], before);
}

// Runs after the properties above (same binary, declaration order): the counts of all of them.
TEST(Type4Step2, EveryLeafDomainHolds) {
  probes.t2.print(stdout);
  EXPECT_EQ(probes.t2.domain_violation_count, 0u)
      << (probes.t2.domain_violations.empty() ? "" : probes.t2.domain_violations[0]);
  EXPECT_GT(probes.t2.domain_checks, 0u);
  std::printf("step 2: %llu profiles, %llu durations without one (%llu within the oracle's margin of a "
              "boundary), %llu by the retry; t_sync after an interval in %llu sync cases; valid profiles "
              "the oracle rules out: %llu\n",
              static_cast<unsigned long long>(stats.solved), static_cast<unsigned long long>(stats.none),
              static_cast<unsigned long long>(stats.either), static_cast<unsigned long long>(stats.retried),
              static_cast<unsigned long long>(sync_stats.after_interval),
              static_cast<unsigned long long>(stats.oracle_disagrees + sync_stats.oracle_disagrees));
}

}  // namespace
