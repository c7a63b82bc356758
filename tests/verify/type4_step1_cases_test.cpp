// Type IV Step 1 on fixed problems that the random properties once failed (issue 3), each with
// the reason it failed, checked like every random case (check_step1: completeness, t_min and the
// inoperative interval against the oracle, leaf domains), and, where the answer is known in
// closed form or was established by both oracles, against that number directly.
//
// Time tolerance of the direct checks: 1e-9 (1 + t), the time_tol of the properties
// (verify/TYPE4_INPUTS.md); the expected times are the long-double oracle's (17 digits).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <otg/verify/type4_checks.hpp>
#include <otg/calculator.hpp>
#include <otg/verify/type4_reach.hpp>

namespace {

namespace t4 = otg::verify::type4;

struct Case {
  const char* why;
  t4::Draw d;  // p, v, a, pt, vt, vmax, amax, jmax
};

// clang-format off
const std::vector<Case> kCases = {
  {"1C took a shape-boundary sibling (PosTrapNegTrap with a zero plateau = PosTrapNegTri) at "
   "t_begin for t_end",
   {-2.13182, -6.0370226293459304, -0.23253412823969605, -125.74884250927114, -3.034603818723657,
    3.034603818723657, 0.11080567405693005, 6.1518820479101333}},
  {"tiny distance at vt = v: the junction's vanishing half solved in its peak z (a tolerance, "
   "not exact equality, selects it)",
   {-4.8596599999999999, 0.21259458376500906, 0, -4.8596580792850128, 0.21259458376500906,
    0.42466258592347295, 4.15554509946144, 0.21959072875196406}},
  {"isolated t_min: at the target already, cruising at vmax; every other duration below 6 s "
   "is infeasible (boundaries 0 and 6, an even list the parity rule misreads)",
   {0, 1, 0, 0, 1, 1, 1, 1}},
  {"1B/1C: the ramps' position rises, dips below the target and rises again: three ramps reach "
   "it (t_min, t_begin, t_end), the dip past the farthest ramp (1B.019/1C.019: r_low)",
   {9.3153199999999998, 0.031570958375062574, -0.072046262834308705, 9.1414462706422128,
    -0.15768921819620685, 0.15768921819620685, 0.23092343019791756, 0.10965135429937951}},
  {"the same, the dip before the farthest ramp (the ramp at u = 0): r_top, r_low from the first "
   "local maximum",
   {6.7107199999999985, 0.037796097511464795, -0.041351896061190385, 6.3459658569834447,
    -0.16816817582923907, 0.34741614743239202, 0.10029978451983318, 0.029730171295909515}},
  {"verifier: vt within the velocity slack of vmax = o_b after an overshoot brake, the target at "
   "the bare ramp's end: accepted as the problem with vt on o_b and the target on the ramp surface",
   {8.1136800000000022, -0.64830403138354287, -2.3775125135328974, -25.9311004967511,
    0.87614099171302406, 0.87614099171508342, 2.66791506876833, 0.55562528361897245}},
};
// clang-format on

double time_tol(double t) { return 1e-9 * (1 + std::fabs(t)); }

TEST(Type4Step1Cases, EachPassesTheOracleCheck) {
  t4::Probes probes;
  t4::Step1Stats stats;
  for (const auto& c : kCases) {
    bool applicable = true;
    const auto f = t4::check_step1(c.d, probes, stats, applicable);
    EXPECT_TRUE(applicable) << c.why;
    EXPECT_FALSE(f) << c.why << ": " << (f ? *f : std::string());
  }
  EXPECT_EQ(probes.t1a.domain_violation_count + probes.t1b.domain_violation_count +
                probes.t1c.domain_violation_count,
            0u);
}

// Step 1 of case k: t_min and the interval (t_begin, t_end), each within time_tol.
void expect_times(int k, double t_min, double t_begin, double t_end) {
  const auto r = otg::type4::step1(t4::problem(kCases[k].d));
  ASSERT_EQ(r.status, otg::Status::ok) << kCases[k].why;
  EXPECT_NEAR(r.t_min, t_min, time_tol(t_min)) << kCases[k].why;
  ASSERT_TRUE(r.has_interval) << kCases[k].why;
  EXPECT_NEAR(r.t_begin, t_begin, time_tol(t_begin)) << kCases[k].why;
  EXPECT_NEAR(r.t_end, t_end, time_tol(t_end)) << kCases[k].why;
}

TEST(Type4Step1Cases, KnownResults) {
  expect_times(0, 27.245747470419449, 27.245762531846623, 136.68456705331471);
  // case 1: the tiny move, an isolated t_min
  expect_times(1, 9.0346374448379406e-06, 9.0346374448379406e-06, 5.5660068263445588);
  // case 2, in closed form: t_min = 0 (at the target already). Ending at (0, 1) after T > 0
  // needs an average velocity of 0, so v must go below 0 and back; with v >= -1 the fastest
  // way is v: 1 -> -1 -> 1, two trapezoids of dv / amax + amax / jmax = 3 s, each of zero
  // displacement (v antisymmetric about the middle of each): t_end = 6, and no T in (0, 6)
  expect_times(2, 0.0, 0.0, 6.0);
  // case 3: the three PosTriNegTri solutions
  expect_times(3, 2.1303669993121019, 2.4439692547304213, 3.0910817641394908);
}

// A junction just above o with a small a > 0 (half 1 the ramp of a to 0 plus a triangle): half()
// drops a velocity change above o within its precision vtol, a jump of the family's position by
// about vj vtol / a (6e-5 m in the first problem, 3000 eps_p). A target inside the jump was
// "reached" there: t_min 3.9e-8 s before the exact one (first problem, sync case 991970 of the
// 10^6 run: Step 2 found no profile at that t_sync), 2.8e-10 s after it (second, case 374317:
// past the 6.9e-11 s wide feasible set [t_min, t_begin]), t_min 0.97 s for 3.82 s (third, a
// crossing at the jump where there is none, step1_oracle case 563043), t_begin 3e-8 s late
// (fourth, precision case 180392). Solved in the triangle's peak (pair.hpp), the times are those of
// the cpp_bin_float_50 oracle within the runtime's time precision (otg::time_precision: the slack
// by which Step 2 retries at a t_min).
TEST(Type4Step1Cases, JunctionJustAboveTheRampEnd) {
  using Big = boost::multiprecision::cpp_bin_float_50;
  const t4::Draw draws[] = {
      {1336.6340380587073, -516.8690022811844, -0.0027102796031011358, -18682.607019059076,
       -99.30749154704087, 870.1337219027669, 6.530794224340107, 6.274368187008786},
      {-9.20968, 3.813241198734428, 0.006366109240603751, 31.430578345722644, 1.8700011199123867,
       3.8216947876046095, 0.14106783461717246, 0.28449327187296797},
      {-1.7023799999999998, 0.26781352835747385, -1.2002975614522255, -1.8188545172648904,
       -0.3140884743390957, 0.3140884743390957, 3.7555539052840867, 1.2379354507385478},
      {6.054179999999999, -0.05002981116099298, 2.2783125094739685e-06, 5.982909043754877,
       -0.12051797713240471, 0.14573034733353815, 0.1084910718794609, 0.5830583241175787},
  };
  for (const auto& d : draws) {
    const auto q = t4::problem(d);
    const auto r = otg::type4::step1(q);
    ASSERT_EQ(r.status, otg::Status::ok);
    const t4::Type4Oracle<Big> oracle(t4::Type4Problem<Big>{d.p, d.v, d.a, d.pt, d.vt, d.vmax, d.amax, d.jmax});
    const auto& o = oracle.solve();
    ASSERT_TRUE(o.ok);
    const double tp = otg::time_precision(q);
    EXPECT_NEAR(r.t_min, static_cast<double>(o.t_min), tp) << "p " << d.p;
    ASSERT_EQ(r.has_interval, o.has_interval) << "p " << d.p;
    if (!o.has_interval) continue;
    EXPECT_NEAR(r.t_begin, static_cast<double>(o.t_begin), tp) << "p " << d.p;
    EXPECT_NEAR(r.t_end, static_cast<double>(o.t_end), tp) << "p " << d.p;
  }
}

// The fixed-duration oracle (type4_reach.hpp) against closed forms.
TEST(Type4Reach, ClosedForms) {
  using LD = long double;
  {  // rest to rest with only the jerk limit active: the extremal PosTriNegTri of duration T
     // travels J T^3 / 32 (peak J T / 4 = 1 < A, peak velocity J T^2 / 16 = 0.5 < V at T = 2)
    const LD J = 2, A = 10, V = 10;
    const t4::Type4Reach<LD> reach({0, 0, 0, 1, 0, V, A, J});
    const auto r = reach.at(2);
    ASSERT_TRUE(r.ok);
    EXPECT_NEAR(static_cast<double>(r.pmax), 0.5, 1e-15);
    EXPECT_NEAR(static_cast<double>(r.pmin), -0.5, 1e-15);
    const LD t_min = std::cbrt(LD(32) / J);  // pmax(t_min) = d = 1
    EXPECT_NEAR(static_cast<double>(reach.at(t_min).pmax), 1.0, 1e-15);
    EXPECT_TRUE(reach.feasible(t_min * LD(1.001)));
    EXPECT_FALSE(reach.feasible(t_min * LD(0.999)));
  }
  {  // case 2 above: only 0 and [6, inf)
    const t4::Type4Reach<LD> reach({0, 1, 0, 0, 1, 1, 1, 1});
    EXPECT_TRUE(reach.feasible(0));
    for (LD t : {0.5L, 3.0L, 5.99L}) EXPECT_FALSE(reach.feasible(t)) << static_cast<double>(t);
    for (LD t : {6.0L, 6.5L, 20.0L}) EXPECT_TRUE(reach.feasible(t)) << static_cast<double>(t);
    const t4::Type4Oracle<LD> oracle({0, 1, 0, 0, 1, 1, 1, 1});
    const auto g = t4::read_boundaries(oracle.solve().boundaries, reach);
    EXPECT_TRUE(g.consistent);
    EXPECT_EQ(g.intervals, 1);
    EXPECT_NEAR(static_cast<double>(g.t_min), 0.0, 1e-15);
    EXPECT_NEAR(static_cast<double>(g.t_end), 6.0, 1e-12);
  }
}

}  // namespace
