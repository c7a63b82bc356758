// Type II properties (issue 2), on random problems (verify/include/otg/verify/type2_inputs.hpp):
//  - 1A's t_min equals the independent oracle's (verify/.../type2_oracle.hpp, cpp_bin_float_50);
//  - 1B/1C bound exactly the durations for which no profile exists;
//  - at every duration >= t_min outside that interval Step 2 reaches the target exactly then,
//    within the limits; strictly inside it Step 2 reports that no profile exists;
//  - every leaf's declared domain holds whenever the leaf is reached (all properties);
//  - every edge of every tree is hit (the counts are printed).
// The checks are in verify/.../type2_checks.hpp. Sample count and seed: RC_PARAMS (CTest sets
// max_success from OTG_PROPERTY_SAMPLES and a fixed seed).
//
// Tolerances (absolute, for the inputs drawn: |p| <~ 1e3, limits in [0.05, 50]):
//  time      1e-9 (1 + t) + 4 sqrt(eps S) / amax, S = v^2 + vt^2 + amax |pt - p|: rounding of sums
//            of a few terms, plus the loss at a double root, where the time is a square root of
//            the input and a rounding of eps S in the radicand moves it by sqrt(eps S) / amax.
//  position  1e-8, velocity 1e-9: at most 5 segments evaluated in local time; rounding is ~1e-13
//            at these magnitudes, and ~1e-10 at a tangent (clamped discriminant).
//  accel.    exact: Type II accelerations are +-amax or 0.
//  limits    |v| <= vmax (1 + 1e-12) after the limit phase; |a| <= amax exactly.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <otg/verify/type2_boundary_checks.hpp>

namespace {

namespace t2 = otg::verify::type2;
t2::Probes probes;

TEST(Type2, Step1MatchesOracle) {
  EXPECT_TRUE(rc::check("1A/1B/1C equal the oracle", [](const t2::Draw& d) {
    RC_TAG(d.v > d.vmax || d.v < -d.vmax ? "v outside limits" : "v inside limits");
    const auto f = t2::check_step1(d, probes);
    if (f) RC_FAIL(t2::to_json(d) + "\n" + *f);
  }));
}

TEST(Type2, Step2ReachesTargetOutsideInterval) {
  EXPECT_TRUE(rc::check("Step 2 exact at any t outside the interval", [](const t2::Draw& d) {
    const int which = *t2::uniform_int(0, 7);
    const double u = *t2::unit();
    RC_TAG(which);
    const auto f = t2::check_step2_outside(d, which, u, probes);
    if (f) RC_FAIL(t2::to_json(d) + "\n" + *f);
  }));
}

TEST(Type2, Step2HasNoProfileInsideInterval) {
  EXPECT_TRUE(rc::check("Step 2 fails strictly inside the interval", [](const t2::Draw& d) {
    const double u = *t2::unit();
    bool applicable = false;
    const auto f = t2::check_step2_inside(d, u, probes, applicable);
    RC_PRE(applicable);
    if (f) RC_FAIL(t2::to_json(d) + "\n" + *f);
  }));
}

TEST(Type2, Tree2BoundariesAgree) {
  int located = 0;
  EXPECT_TRUE(rc::check("both sides of every tree 2 boundary give the same trajectory",
                        [&](const t2::Draw& d) {
    const int which = *t2::uniform_int(0, 7);
    const double u = *t2::unit();
    const double rel = *rc::gen::element(1e-6, 1e-3, 1e-1);
    bool applicable = false;
    const auto f = t2::check_boundary(t2::boundary_case(d, which, u, rel), probes, applicable);
    located += applicable;  // (most segments cross no boundary: not a failure, not counted)
    if (f) RC_FAIL(*f);
  }));
  std::printf("boundary points located and compared: %d\n", located);
  EXPECT_GT(located, 1000);
}

TEST(Type2, DoubleAgreesWithCppBinFloat50) {
  t2::PrecisionStats stats;
  EXPECT_TRUE(rc::check("double and cpp_bin_float_50 paths agree", [&](const t2::Draw& d) {
    const auto f = t2::check_precision(d, stats);
    if (f) RC_FAIL(t2::to_json(d) + "\n" + *f);
  }));
  std::printf("precision: decisions taken differently in %llu cases; largest time difference "
              "with the same decisions %.3g s\n",
              static_cast<unsigned long long>(stats.decisions_differ), stats.max_time_difference);
}

template <class Probe>
void expect_complete(const Probe& p) {
  p.print(stdout);
  EXPECT_EQ(p.domain_violation_count, 0u)
      << (p.domain_violations.empty() ? "" : p.domain_violations[0]);
  for (const auto& e : p.unhit_edges()) ADD_FAILURE() << "edge never hit: " << e;
}

// Runs after the properties above (same binary, declaration order): the counts of all of them.
TEST(Type2, EveryEdgeHitAndEveryDomainHolds) {
  expect_complete(probes.t1a);
  expect_complete(probes.t1b);
  expect_complete(probes.t1c);
  expect_complete(probes.t2);
}

}  // namespace
