// Type IV Step 1 properties (issue 3), on random problems of the documented distribution
// (verify/include/otg/verify/type4_inputs.hpp, verify/TYPE4_INPUTS.md):
//  (a) completeness: trees 1A, 1B, 1C give a result (Status::ok) for every valid input;
//  (b) 1A's t_min equals the independent oracle's (verify/.../type4_oracle.hpp);
//  (c) 1B/1C report an inoperative interval iff the oracle has one, with the oracle's ends;
//  (d) every leaf's declared domain holds whenever the leaf is reached.
// The checks and their tolerance (1e-9 (1 + t), backward stable within the position precision
// where a time is a root of the input) are in verify/.../type4_checks.hpp. Cases for which no
// oracle is conclusive are discarded (RC_PRE), as `otg verify --family type4` discards them.
// Sample count and seed: RC_PARAMS (CTest sets a fixed seed and OTG_TYPE4_PROPERTY_SAMPLES).
#include <cstdio>

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <otg/verify/type4_checks.hpp>

namespace {

namespace t4 = otg::verify::type4;
t4::Probes probes;
t4::Step1Stats stats;

void step1_property(const t4::Draw& d) {
  RC_TAG(t4::state_kind_name(d.state), t4::dist_kind_name(d.dist));
  bool applicable = true;
  const auto f = t4::check_step1(d, probes, stats, applicable);
  RC_PRE(applicable);
  if (f) RC_FAIL(t4::to_json(d) + "\n" + *f);
}

TEST(Type4Step1, ReferenceDistributionMatchesOracle) {
  EXPECT_TRUE(rc::check("1A/1B/1C equal the oracle on the reference distribution",
                        [] { step1_property(*t4::reference_problems()); }));
}

TEST(Type4Step1, MatchesOracle) {
  EXPECT_TRUE(rc::check("1A/1B/1C equal the oracle", [](const t4::Draw& d) { step1_property(d); }));
}

template <class Probe>
void expect_domains_hold(const Probe& p) {
  p.print(stdout);
  EXPECT_EQ(p.domain_violation_count, 0u) << (p.domain_violations.empty() ? "" : p.domain_violations[0]);
}

// Runs after the properties above (same binary, declaration order): the counts of both.
TEST(Type4Step1, EveryLeafDomainHolds) {
  expect_domains_hold(probes.t1a);
  expect_domains_hold(probes.t1b);
  expect_domains_hold(probes.t1c);
  std::printf("%llu Step 1 calls, %.4f profile solves per call (the oracle solves %d families); "
              "oracle: %llu cases also in cpp_bin_float_50, %llu with nearby targets, %llu inconclusive\n",
              static_cast<unsigned long long>(stats.calls),
              stats.calls ? static_cast<double>(stats.solves) / static_cast<double>(stats.calls) : 0.0,
              t4::kOracleFamilies, static_cast<unsigned long long>(stats.exact),
              static_cast<unsigned long long>(stats.backward), static_cast<unsigned long long>(stats.inconclusive));
  for (const auto* p : {&probes.t1a.domain_checks, &probes.t1b.domain_checks, &probes.t1c.domain_checks})
    EXPECT_GT(*p, 0u);
}

}  // namespace
