// Type IV Step 1 on fixed problems that the random properties once failed (issue 3), each with
// the reason it failed, checked like every random case (check_step1: completeness, t_min and the
// inoperative interval against the oracle, leaf domains), and, where the answer is known in
// closed form or was established by both oracles, against that number directly.
//
// Time tolerance of the direct checks: 1e-9 (1 + t), the time_tol of the properties
// (verify/TYPE4_INPUTS.md); the expected times are the long-double oracle's (17 digits).
#include <algorithm>
#include <iterator>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <otg/verify/type4_checks.hpp>
#include <otg/verify/type4_precision_check.hpp>
#include <otg/calculator.hpp>
#include <otg/verify/type4_reach.hpp>
#include <otg/verify/type4_step2_checks.hpp>
#include <otg/type4/ramp.hpp>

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
  {"no_solution: o = vmax exactly and vt 2.7e-11 below it, the target on the direct change within "
   "eps_p; the junction range of PosTriNegTri is the one point o, where half 2 (a triangle of "
   "peak 5.4e-6) built from the rounded o missed the trees' p_d by 4 eps_p (half 2's peak is "
   "formed from the exact velocity difference now, pair.hpp; the direct change's x^2 with one "
   "rounding, half.hpp)",
   {-5.0129600000000005, 2.9915570181263913, 1.1661723878061174, -1.3462237440719698,
    3.618611841166544, 3.6186118411939043, 1.409288798421875, 1.08440122621862}},
  {"the same kind: o at vmax, vt 2.3e-11 below (the double path of the precision check failed)",
   {-0.4461000000000013, 2.2735671678186122, 0.4108865204649086, -0.22035145432553785,
    2.2938446389569247, 2.2938446389797575, 0.48448685683398696, 4.162938547861452}},
  {"the same after a brake from v above vmax (vt 6.5e-13 below vmax)",
   {-1.7748799999999996, 0.28409049833598077, -1.0073525974601318, -3.029207773182468,
    0.2112613253429881, 0.21126132534364075, 0.7200721264939937, 0.5322136390111462}},
  {"the same after an overshoot brake downwards (vt 7.3e-13 below vmax)",
   {-1.4813200000000002, -0.03211419960064073, -1.9458232701867015, -1.8916872608379292,
    0.12572799793464484, 0.12572799793537354, 4.0746470905020304, 3.5330680303995914}},
  {"no_solution: braked onto o = vmax within 3e-17 (one ulp), vt 8e-13 inside; the junction range "
   "[o, vmax] was one point in double, but the target 7.3e-12 beyond the direct change is reached "
   "by a junction 4e-19 above o (the vanishing half's peak z from jmax (x - o) formed without "
   "rounding o, half.hpp jerk_velocity_above_o)",
   {7.63982, -0.3118540661821672, 2.050426372466958, 8.526579199632682, -0.2024967232651926,
    0.20249672326598717, 1.3694368182693006, 1.9011745850417132}},
  {"the same with o and vmax 1 ulp apart and the target at the junction vj = vmax itself",
   {9.62108, -1.1364693575292166, 0.5286307109894344, 8.537240178521795, 0.2606669677653117,
    0.2606669677666636, 2.6376672071562877, 0.10000828964990727}},
  {"braked (overshoot) onto o = -vmax 2e-15 beyond it, vt 7.5e-12 inside: 1B's p_max took the "
   "junction at the nearer end -vmax of the empty range, 1.1e-9 m off the profile through o (a "
   "down-first leaf the solver could not solve: no_solution); the empty range is the point o now, "
   "and the half from o takes its change from the exact o (half_after)",
   {-2.89546, -1.632917999021301, 2.300992515914611, 52.104213700038365, -0.82984312433411,
    0.8298431243415939, 2.0225068444457315, 0.32232945954551484}},
  {"the same, smaller",
   {-2.89546, -1.527609590023577, 1.326237202177551, 80.61677905146763, -0.7763257651103335,
    0.7763257651144367, 1.1822082888375434, 0.11446270368043605}},
  {"verifier: an isolated t_min on the direct change after a brake whose end has o 1.3e-9 from "
   "vt = -vmax: the change ends in a triangle whose position moves by 1.4e5 m per m/s of vt, so "
   "the exact surface lies 5.7e-11 from pt (beyond the position slack) and 4e-16 away in vt; "
   "accepted as the problem with vt moved onto that surface within the velocity slack",
   {-8.47402, -0.8414084613373987, -0.4480045686331153, -14.102564073647265, -1.7233440934276338,
    1.7233440934276338, 1.1732106589111124, 0.11378840241849884}},
  {"the same on large scaled limits (vt = vmax = 251)",
   {-17.687837919885425, 135.93170864694613, 2055.3497351354363, 6.0785610797140786,
    250.8453183574435, 250.8453183574435, 6307.888383599937, 18381.036607953207}},
  {"the target within eps_p of the direct change with vt = vmax (frame), a > 0: the window after "
   "t_min closes within 1e-9 s and the down-first ramp's far solution 4e-3 s on ends the "
   "interval; 1B had taken the ramp's solution at t_min (its end u = a) as t_min's own and the far "
   "one as t_begin, and 1C (1C.036) found it again: no interval (steps.hpp, step1: reopened)",
   {-0.01, 0.0006166000000000006, -0.226944, -0.01009532873385891, -0.010000000000000002,
    0.010000000000000002, 1, 103.82678031747831}},
  {"the same, unscaled",
   {9.39872, 0.19809188210115392, -1.2013534269586141, 8.145733591308062, -2.652613649282973,
    2.652613649282973, 5.293635084398347, 11.119008288903935}},
  {"verifier: the same where the state itself lies on the brake surface (o 4e-16 inside -vmax: "
   "the double path does not brake, the exact one does) and vt 1e-13 inside the limit: accepted "
   "as the problem with the state moved onto o = -vmax and vt onto the direct change's surface",
   {-10, 5.8143361456194995, -1.0875969975702857, 10.353783764066673, -0.0999999999999, 0.1,
    1.0875969975702857, 0.1}},
  {"verifier (seed 20261220): on the direct change after a brake from a beyond amax (v = vt = "
   "-vmax), 1B's PosRampNegTri had its only solution at t_min and opened the interval there, to "
   "1C's 7.2787; but it was t_min's own profile (PosRampNegTrap, its hold 0), and the oracle, and "
   "tree 2, reach the target all along (its interval is (7.27870, 7.27872), or none within the "
   "position slack): tree 2 in the middle of the interval now rules it out (steps.hpp, step1)",
   {-5.2149600000000005, -0.1, 0.244977982929723, -4.786872489222542, -0.1, 0.1,
    0.14142135623707697, 0.1}},
  {"the same as drawn (before shrinking)",
   {-5.2149600000000005, -0.034027977970113886, 1.4007862112043863, 61.906318008955324,
    -0.1809305902532747, 0.1809305902532747, 0.27137697543283734, 0.20351855010317715}},
  // Three ramp solutions (step1_ramp_problem's bands; trees/type4/README.md, "Three ramp
  // solutions"): the ramp position rises, dips and rises again.
  {"a dip narrower than an eighth of [a, 0]: the equal pieces of the ramp's search held the first "
   "maximum and the dip in one, ramp_first_peak returned 0 and no interval was found (the pieces "
   "are graded towards both ends now; today the searches cut at the ramp's extrema, ramp_cuts)",
   {0, -0.054373598809471908, 0.54413396705987926, -0.0034113872189290356, 0.0049838509464864506,
    0.054928522028520596, 2.0155519265921882, 2.7239773760459212}},
  {"the first ramp to reach the target is a trapezoid on the first rise while the farthest ramp "
   "(u_pk, after the dip) is a triangle: 1A.043 chose by u_pk and took the third solution (8.21 "
   "s) as t_min (5.99 s), and 1B then found none (no_solution); 1A.043 now compares with the "
   "first maximum u_p1 and u_star",
   {0, -1.745986639504723, 1.4709288661937412, 24.059551553699244, 8.224485495298568,
    12.17216505773991, 2.679105626648338, 0.80750555159161763}},
  {"t_begin a trapezoid ramp on the falling side, t_end the triangle ramp after the dip: 1C took "
   "the trapezoid's solution at t_begin without a later one of its own as a double root (no "
   "interval); the ramps' next solution is now looked for across the Tri/Trap cut as well",
   {0, -0.081590837030975166, 0.60090885048556952, 0.028737211921280228, 0.14796913401914613,
    0.14796913401914613, 0.60090885048556952, 2.3557182181191925}},
  {"verifier (seed 20261221): the target on the down-first ramps' end p_o (2e-16 short of it): "
   "1C.034 (d > p_o) sent it past the ramp's second solution, at that end u = 0 (the two-half "
   "profile through o), and 1C found no t_end after 1B's t_begin: inconsistent; within eps_p the "
   "end belongs to the ramp leaf 1C.036",
   {-7.13658, 0.0545016494514196, -0.551767822089001, -8.46142706803402, -1.8164098622325398,
    1.8213356988176543, 2.4733524086738283, 3.3762357448827465}},
  {"the same for the down-first ramps (1C.036)",
   {0, 0.10321259692323312, -0.66196678601173975, -0.45727739511692922, -0.93478253412046908,
    0.93478253412046908, 1.8940644959717945, 3.5557051586142654}},
  // The measure-zero paths and edges of the Step 1 trees that no random draw takes
  // (trees/type4/README.md, "Known limits"; steering builds such problems:
  // step1_threshold_problem), each checked to take its path or edge below (MeasureZeroEdges).
  {"1A.051 -> 1A.052 -> 1A.062 (both halves trapezoids already at the lowest junction): "
   "v_up1 <= vj_up and v_up2 <= vj_up hold together only with a = amax (v_up2 > vt, so vj_up = o; "
   "v_up1 <= o is amax^2 - a^2/2 <= a|a|/2) and then o = v_up1 = v_up2 = vt + amax^2/jmax; here "
   "o = 1 = 0 + 1, the target between the direct change (1.83) and the profile touching vmax (5.83)",
   {0, 0.5, 1, 3.5, 0, 2, 1, 1}},
  {"1B.041 -> 1B.042 -> 1B.052, the mirror image: a = -amax and o = v_dn1 = v_dn2 = vt - amax^2/jmax "
   "(o = 1.5 = 2.5 - 1); o > amax^2/(2 jmax), so a down-first profile passes beyond the direct "
   "change (5.67; the farthest 6.67 at the junction 0.5), the target between them",
   {0, 2, -1, 6.2, 2.5, 3, 1, 1}},
  {"1C.022 -> 1C.025: cruising at v = vt = vmax at the target (1e-13 short of it, within eps_p: "
   "the profile down to -vmax and back travels 0 as well, 1C.040) with 2 vmax = amax^2/jmax, "
   "vmax half the rounded quotient: jmax (v + vmax) rounds above amax^2 (1C.021: a trapezoid "
   "down), vt + vmax is not above amax^2/jmax (1C.022: a triangle up); both halves are the "
   "triangle of peak amax, t_end = 4 amax/jmax",
   {0, 1.1569996805111822, 0, -1e-13, 1.1569996805111822, 1.1569996805111822, 1.903, 1.565}},
  {"1C.023 -> 1C.026: the same with vmax 1 ulp of the quotient above: jmax (v + vmax) does not "
   "round above amax^2 (1C.021: a triangle down), vt + vmax is above amax^2/jmax (1C.023)",
   {0, 0.9167963187702266, 0, -1e-13, 0.9167963187702266, 0.9167963187702266, 2.129, 2.472}},
};
// clang-format on

double time_tol(double t) { return 1e-9 * (1 + std::fabs(t)); }

// Every case applies to the oracle check (check_step1) and passes it, with no leaf-domain
// violation.
void expect_oracle_check_passes(const std::vector<Case>& cases) {
  t4::Probes probes;
  t4::Step1Stats stats;
  for (const auto& c : cases) {
    bool applicable = true;
    const auto f = t4::check_step1(c.d, probes, stats, applicable);
    EXPECT_TRUE(applicable) << c.why;
    EXPECT_FALSE(f) << c.why << ": " << (f ? *f : std::string());
  }
  EXPECT_EQ(probes.t1a.domain_violation_count + probes.t1b.domain_violation_count +
                probes.t1c.domain_violation_count,
            0u);
}

TEST(Type4Step1Cases, EachPassesTheOracleCheck) { expect_oracle_check_passes(kCases); }

// The double path against the cpp_bin_float_50 path (check_precision) on every case, and on the
// cases where only the double path once failed (no_solution; cpp_bin_float_50 succeeded).
const std::vector<Case> kPrecisionCases = {
  {"braked for 26 s from above vmax onto o = vmax (1 ulp below), vt 9.4e-12 under the limit, the "
   "target on the junction vj = vmax: the double path's junction range [o, vmax] of 1 ulp had no "
   "root in z until z at vmax was formed without rounding o (jerk_velocity_above_o)",
   {-2.0473600000000003, 4.460864572507456, -2.139111149795202, -204.9337699720354,
    2.2158277654422283, 2.215827765451636, 3.452740984916554, 0.138053048114889}},
  {"on its target cruising at v = vt = 8038 (vmax 85126, amax 1.1e-7): t_min 0, the interval "
   "ends at the turn back, 2.97e11 s, where double and cpp_bin_float_50 differ by 2 ulps (6e-5 s); "
   "each time is held to its own time_tol, not to t_min's (1e-9 s)",
   {0, 8038.310749107632, 0, 0, 8038.310749107632, 85126.34757812975, 1.0809957835983797e-07,
    1.7614568141606092e-07}},
};

TEST(Type4Step1Cases, EachPassesThePrecisionCheck) {
  t4::PrecisionStats stats;
  for (const auto* list : {&kCases, &kPrecisionCases})
    for (const auto& c : *list) {
      const auto f = t4::check_precision(c.d, stats);
      EXPECT_FALSE(f) << c.why << ": " << (f ? *f : std::string());
    }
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

// Tree 1C's end where a family only touches the target within eps_p (whole-domain cases of seed
// 6): at a coordinate of 1.5e6 m (eps_p 4.1e-8 m) a pair family's member ends 3.1e-8 m short of
// the target 7e-4 s after t_begin and turns away; the target is out of reach up to 1.6057 s, the
// long-double oracle's t_end (cpp_bin_float_50 has the touch 3.1e-8 m beyond reach, no window
// at all before 1.6057 s). 1C's touch was taken for the end: a t_sync in between had no profile.
const std::vector<Case> kTouchCases = {
  {"a touch 7e-4 s after t_begin at 1.5e6 m",
   {1455700.3955082793, -3.67908497440033e-05, 4.364102166909525e-05, 1455700.3954745377,
    -0.00010118217054780764, 0.00010118217250351559, 0.00013175284442145204, 0.42207730415700473}},
  {"a touch 2e-5 s after t_begin at 1.5e4 m",
   {-15307.772527049769, -1.5495182931017332e-05, -0.0009405928939378698, -15307.772527359848,
    -3.9717989169115886e-05, 4.1330627596683274e-05, 0.0021575854265263204, 329.5732843789001}},
  {"a touch 1.5e-7 s after t_begin at 7 m",
   {-6.9903029842534785, -3.466150167376521e-07, -0.011588651506998374, -6.99030298442578,
    -2.027794776505582e-06, 2.027794776505582e-06, 0.011588627411717121, 226585.4403184538}},
};

TEST(Type4Step1Cases, ATouchOfTheTargetDoesNotEndTheInterval) {
  expect_oracle_check_passes(kTouchCases);
  const auto r = otg::type4::step1(t4::problem(kTouchCases[0].d));
  ASSERT_EQ(r.status, otg::Status::ok);
  ASSERT_TRUE(r.has_interval);
  EXPECT_NEAR(r.t_begin, 0.48916079966924209, time_tol(0.49));
  EXPECT_NEAR(r.t_end, 1.6057137792774914, time_tol(1.6057));
}

// Each measure-zero edge of the Step 1 trees (the last four cases) is taken by its case, and by
// problems constructed on its threshold (step1_threshold_problem, as steering builds them).
template <class Tree>
int edge_index(const char* from, const char* to) {
  for (int k = 0; k < Tree::edge_count; ++k)
    if (std::string(Tree::nodes[Tree::edges[k].from].id) == from && std::string(Tree::nodes[Tree::edges[k].to].id) == to)
      return k;
  return -1;
}

TEST(Type4Step1Cases, MeasureZeroEdges) {
  namespace gen = otg::gen::type4;
  // 1A and 1B: the path's two edges (one evaluation per tree: both counted means the path)
  const int e1a0 = edge_index<gen::Tree1A>("1A.051", "1A.052"), e1a = edge_index<gen::Tree1A>("1A.052", "1A.062"),
            e1b0 = edge_index<gen::Tree1B>("1B.041", "1B.042"), e1b = edge_index<gen::Tree1B>("1B.042", "1B.052"),
            e25 = edge_index<gen::Tree1C>("1C.022", "1C.025"), e26 = edge_index<gen::Tree1C>("1C.023", "1C.026");
  ASSERT_TRUE(e1a0 >= 0 && e1a >= 0 && e1b0 >= 0 && e1b >= 0 && e25 >= 0 && e26 >= 0);
  const std::size_t n = kCases.size();
  auto path = [](const auto& edges, int first, int second) {
    return std::min(edges[static_cast<std::size_t>(first)], edges[static_cast<std::size_t>(second)]);
  };
  const std::pair<std::size_t, std::function<std::uint64_t(const t4::Probes&)>> edges[] = {
      {n - 4, [&](const t4::Probes& p) { return path(p.t1a.edges, e1a0, e1a); }},
      {n - 3, [&](const t4::Probes& p) { return path(p.t1b.edges, e1b0, e1b); }},
      {n - 2, [&](const t4::Probes& p) { return p.t1c.edges[static_cast<std::size_t>(e25)]; }},
      {n - 1, [&](const t4::Probes& p) { return p.t1c.edges[static_cast<std::size_t>(e26)]; }}};
  for (const auto& [k, hits] : edges) {
    t4::Probes probes;
    t4::Step1Stats stats;
    bool applicable = true;
    EXPECT_FALSE(t4::check_step1(kCases[k].d, probes, stats, applicable));
    EXPECT_EQ(hits(probes), 1u) << kCases[k].why;
  }
  // t_end in closed form: the two triangles of peak amax
  for (std::size_t k : {n - 2, n - 1}) {
    const auto& d = kCases[k].d;
    const auto r = otg::type4::step1(t4::problem(d));
    ASSERT_EQ(r.status, otg::Status::ok);
    EXPECT_EQ(r.t_min, 0.0);
    ASSERT_TRUE(r.has_interval);
    EXPECT_NEAR(r.t_end, 4 * d.amax / d.jmax, time_tol(4 * d.amax / d.jmax));
  }
  // constructed problems: 200 of each kind, every check passing (the precision check on every
  // fifth), each path or edge taken by some problem (counted per problem: both edges of a path
  // in the evaluations of that one problem)
  t4::Step1Stats stats;
  t4::PrecisionStats precision;
  std::size_t taken[std::size(edges)] = {};
  for (int i = 0; i < 200; ++i)
    for (int kind = 0; kind < 3; ++kind) {
      const double u[5] = {std::fmod(0.37 * i, 1.0), std::fmod(0.61 * i + 0.2, 1.0), std::fmod(0.5 * i + 0.1, 1.0),
                           std::fmod(0.23 * i + 0.4, 1.0), std::fmod(0.71 * i, 1.0)};
      const t4::Draw d = t4::step1_threshold_problem(u, kind, i % 2 ? -1.0 : 1.0);
      t4::Probes probes;
      bool applicable = true;
      const auto f = t4::check_step1(d, probes, stats, applicable);
      EXPECT_FALSE(f) << t4::to_json(d) << ": " << f.value_or("");
      for (std::size_t e = 0; e < std::size(edges); ++e) taken[e] += edges[e].second(probes) > 0;
      if (i % 5 != 0) continue;
      const auto g = t4::check_precision(d, precision);
      EXPECT_FALSE(g) << t4::to_json(d) << ": " << g.value_or("");
    }
  for (std::size_t e = 0; e < std::size(edges); ++e) EXPECT_GT(taken[e], 0u) << kCases[edges[e].first].why;
}

// The Step 1 edges of the ramp families that random draws reach a few times in 10^6 cases (the
// three ramps and the down-first ramp's second solution; trees/type4/README.md, "Known limits"),
// in problems constructed in their target bands (step1_ramp_problem, as steering builds them):
// each edge is taken by a good share of its kind's problems, and the first problem taking it (the
// one steering checks) passes the oracle and precision checks.
struct EdgeTrace {
  std::vector<int> edges;
  template <class Ctx>
  void node(int, const Ctx&) {}
  void edge(int k) { edges.push_back(k); }
  void leaf(int) {}
};

// splitmix64, uniform in [0, 1): the same draws on every platform
struct SplitMix {
  std::uint64_t x;
  double unit() {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1p-53;
  }
};

template <class Tree>
bool takes(const t4::Draw& d, int edge) {
  EdgeTrace tr;
  auto c = otg::type4::Context<double>::from(t4::problem(d));
  (void)Tree::evaluate(c, tr);
  return std::find(tr.edges.begin(), tr.edges.end(), edge) != tr.edges.end();
}

// Shallow ramp dips (trees/type4/README.md, "Three ramp solutions"): ramp bands whose maximum
// and minimum lie so close (a ratio of 1.22 between their distances to u = 0 in the first, the dip
// 5e-8 m deep) that they shared one piece of the graded grid the ramp searches used before, which
// found no interval where the oracle has one of about 0.01 s. 1 of the 1200 problems of
// RampBandEdges, 3 of 4000 kind-0 problems of another seed. The searches now cut at the ramp's
// extrema in closed form (ramp_cuts).
const std::vector<t4::Draw> kShallowDips = {
    {0, -0.16636740306584191, 0.6570295503315513, -0.026112454049681568, 0.018794704313027932,
     0.2832392041710784, 1.485909788965698, 1.307898354024601},
    {0, -3.2622667294683376, 4.7787539550086224, -1.2141932281717507, 0.68348406256358252,
     3.2622667294683376, 4.7787539550086224, 3.5528578522148089},
    {0, 0.45256463315356793, -1.2712365228810074, 0.10712766726759165, -0.006626118854342067,
     0.89594334713380985, 1.2712365228810074, 1.7872739768250057},
    {0, 0.43729537599977414, -1.7078573880649215, 0.061048778333380786, -0.091574339201551558,
     0.43729537599977414, 1.7078573880649215, 3.3849645373079795}};

// The per-duration comparison (claims_within_slack) accepts only claims that hold at the
// position precision: on these problems (limits of order 1, |p| <= 1.3, slack ~1e-12 m) each end
// of the exact answer moved by 1e-6 (1 + t), the loose tolerance of an [imprecise] failure, puts
// pt about v * 1e-6 s outside or inside the reachable positions, orders of magnitude beyond it.
TEST(Type4Step1Cases, PerDurationClaimsFailWhenAnEndMovesBeyondThePositionPrecision) {
  for (const auto& d : kShallowDips) {
    const auto x = t4::solve_ref<long double>(d, static_cast<long double>(d.pt), "long double");
    ASSERT_TRUE(x.conclusive() && x.has_interval) << t4::to_json(d);
    for (const double sign : {-1.0, 1.0}) {
      for (double t4::Ref::*end : {&t4::Ref::t_min, &t4::Ref::t_begin, &t4::Ref::t_end}) {
        t4::Ref y = x;
        y.*end += sign * t4::loose_time_tol(x.*end);
        if (end == &t4::Ref::t_begin && y.t_begin < y.t_min) continue;  // an interval from t_min
        EXPECT_NE(t4::claims_within_slack(d, y, x), "") << t4::to_json(d) << " end moved by " << sign;
      }
    }
  }
}

// An interval nested in the oracle's is no proof: at p = -1.64e6 (the motion 1.4e-3 m) tree 1C
// had ended the interval 2.1e-3 s after t_begin, inside the oracle's (18.1101464, 28.8409427),
// and the nearby targets' comparison passed it as nested while the target lies 2.1e-5 m (30
// slacks) beyond the reachable positions at 19.45 s. The per-duration reading fails it; the trees
// now end the interval at the crossing back.
TEST(Type4Step1Cases, AnIntervalNestedInTheOraclesIsReadPerDuration) {
  const t4::Draw d{-1641587.3621318762, 0.000136511110625719, 0.0002453917738552605, -1641587.3607031193,
                   1.803202562477249e-05, 0.000136511110625719, 6.721589720241445e-06, 0.009786062835459053};
  const auto x = t4::solve_ref<t4::Big>(d, t4::Big(d.pt), "cpp_bin_float_50");
  ASSERT_TRUE(x.conclusive() && x.has_interval);
  t4::Ref nested = x;
  nested.t_begin = 18.110139516348877;
  nested.t_end = 18.112200076300287;
  EXPECT_NE(t4::claims_within_slack(d, nested, x), "");
  t4::Probes probes;
  t4::Step1Stats stats;
  bool applicable = true;
  const auto f = t4::check_step1(d, probes, stats, applicable);
  EXPECT_FALSE(f) << f.value_or("");
  const auto r = otg::type4::step1(t4::problem(d));
  ASSERT_TRUE(r.has_interval);
  EXPECT_GT(r.t_end, 28.0);
}

TEST(Type4Step1Cases, ShallowRampDipsPassTheOracleCheck) {
  t4::Probes probes;
  t4::Step1Stats stats;
  for (const auto& d : kShallowDips) {
    bool applicable = true;
    const auto f = t4::check_step1(d, probes, stats, applicable);
    EXPECT_FALSE(f) << t4::to_json(d) << ": " << f.value_or("");
  }
}

TEST(Type4Step1Cases, RampBandEdges) {
  namespace gen = otg::gen::type4;
  struct Edge {
    int kind;
    bool in_1c;
    int index;
    const char* name;
  };
  const Edge edges[] = {
      {0, false, edge_index<gen::Tree1B>("1B.019", "1B.020"), "1B.019 -> 1B.020"},
      {0, false, edge_index<gen::Tree1B>("1B.020", "1B.082"), "1B.020 -> 1B.082"},
      {1, false, edge_index<gen::Tree1B>("1B.020", "1B.031"), "1B.020 -> 1B.031"},
      {0, true, edge_index<gen::Tree1C>("1C.019", "1C.020"), "1C.019 -> 1C.020"},
      {0, true, edge_index<gen::Tree1C>("1C.020", "1C.082"), "1C.020 -> 1C.082"},
      {1, true, edge_index<gen::Tree1C>("1C.020", "1C.031"), "1C.020 -> 1C.031"},
      {2, true, edge_index<gen::Tree1C>("1C.034", "1C.036"), "1C.034 -> 1C.036"},
      // the shape of the second half of those ramps (trees/type4/README.md, "Known limits")
      {0, false, edge_index<gen::Tree1B>("1B.082", "1B.085"), "1B.082 -> 1B.085"},
      {0, false, edge_index<gen::Tree1B>("1B.082", "1B.086"), "1B.082 -> 1B.086"},
      {0, true, edge_index<gen::Tree1C>("1C.082", "1C.085"), "1C.082 -> 1C.085"},
      {0, true, edge_index<gen::Tree1C>("1C.082", "1C.086"), "1C.082 -> 1C.086"},
      {2, true, edge_index<gen::Tree1C>("1C.036", "1C.037"), "1C.036 -> 1C.037"},
      {2, true, edge_index<gen::Tree1C>("1C.036", "1C.038"), "1C.036 -> 1C.038"}};
  // the share of its kind's problems that take the edge, at least (measured: 26%, 26%, 4%, 26%,
  // 26%, 4%, 9%; the shapes 1.25%, 36%, 1.25%, 36%, 3.5%, 5%)
  const double share[] = {0.1, 0.1, 0.01, 0.1, 0.1, 0.01, 0.03, 0.005, 0.1, 0.005, 0.1, 0.01, 0.02};
  constexpr int n = 400;
  SplitMix rng{0x9e3779b97f4a7c15u};
  auto unit = [&rng] { return rng.unit(); };
  // every problem passes the oracle check (the three ramp solutions of the bands: before the
  // finer ramp searches, 1A.043 by u_p1 and 1C's ramp siblings, about 11% of kind 0 failed; with
  // a graded grid in place of ramp_cuts, one shallow dip, kShallowDips)
  t4::Probes all_probes;
  t4::Step1Stats all_stats;
  int failed = 0, checked = 0;
  for (int kind = 0; kind < 3; ++kind) {
    std::vector<t4::Draw> draws;
    for (int i = 0; i < n; ++i) {
      const double u[7] = {unit(), unit(), unit(), unit(), unit(), unit(), unit()};
      draws.push_back(t4::step1_ramp_problem(u, kind, i % 2 ? -1.0 : 1.0));
      bool applicable = true;
      const auto f = t4::check_step1(draws.back(), all_probes, all_stats, applicable);
      checked += applicable;
      if (f && ++failed <= 5)
        ADD_FAILURE() << "kind " << kind << ": " << t4::to_json(draws.back()) << ": " << *f;
    }
    for (std::size_t k = 0; k < std::size(edges); ++k) {
      const Edge& e = edges[k];
      if (e.kind != kind) continue;
      ASSERT_GE(e.index, 0) << e.name;
      int hits = 0;
      const t4::Draw* first = nullptr;
      for (const auto& d : draws) {
        if (!(e.in_1c ? takes<gen::Tree1C>(d, e.index) : takes<gen::Tree1B>(d, e.index))) continue;
        ++hits;
        if (first == nullptr) first = &d;
      }
      EXPECT_GE(hits, share[k] * n) << e.name;
      if (first == nullptr) continue;
      // (the oracle check ran on every problem above) the double path against cpp_bin_float_50
      // on the first that takes the edge, the one steering checks
      t4::PrecisionStats precision;
      const auto g = t4::check_precision(*first, precision);
      EXPECT_FALSE(g) << e.name << ": " << t4::to_json(*first) << ": " << g.value_or("");
    }
  }
  EXPECT_EQ(failed, 0) << "of " << checked;
  EXPECT_GE(checked, 1100);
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
// Random states (inside the limits, either sign of a) whose ramp position has two extrema in
// [a, 0] (found in closed form, ramp_cuts, and confirmed by the position on both sides), with
// targets in every band between the sorted positions at a, at the extrema and at 0: at the middle
// of each band and 1% from either end. Each problem passes the oracle check. About 1 state in
// 7800 of the draws has a dip: 3e6 draws give 191 such states (1719 problems). With the ramp
// searches' cuts at the extrema removed, it fails.
TEST(Type4Step1Cases, RampDipBandsPassTheOracleCheck) {
  SplitMix rng{0x2545f4914f6cdd1du};
  auto unit = [&rng] { return rng.unit(); };
  t4::Probes probes;
  t4::Step1Stats stats;
  int states = 0, problems = 0, failed = 0;
  for (int i = 0; i < 3000000; ++i) {
    const double vmax = 0.1 + 12 * unit(), amax = 0.1 + 12 * unit(), jmax = 0.1 + 12 * unit();
    const double v = (2 * unit() - 1) * vmax, a = (2 * unit() - 1) * amax, vt = (2 * unit() - 1) * vmax;
    const double o = v + a * std::abs(a) / (2 * jmax);
    if (a == 0 || (a < 0) != (vt < o)) continue;  // ramps exist: vt - o and a of opposite signs
    double cuts[otg::type4::kRampCuts];
    const int nc = otg::type4::ramp_cuts(v, a, vt, amax, jmax, false, cuts);
    const double m = a < 0 ? 1 : -1, am = m * a;  // the frame of the cuts: u' = m u
    auto at = [&](double um) { return otg::type4::ramp(v, a, m * um, vt, amax, jmax); };
    std::vector<double> ends = {at(am).dist, at(0.0).dist};
    for (int k = 0; k < nc; ++k) {
      const double u = cuts[k], h = 1e-7 * std::abs(am);
      if (!(u > am && u < 0)) continue;
      const auto r0 = at(u - h), r1 = at(u), r2 = at(u + h);
      const double tol = 1e-14 * (1 + std::abs(r1.dist));
      if (r0.ok && r1.ok && r2.ok &&
          ((r1.dist > r0.dist + tol && r1.dist > r2.dist + tol) || (r1.dist < r0.dist - tol && r1.dist < r2.dist - tol)))
        ends.push_back(r1.dist);
    }
    if (ends.size() < 4) continue;
    ++states;
    std::sort(ends.begin(), ends.end());
    for (std::size_t k = 0; k + 1 < ends.size(); ++k)
      for (const double f : {0.5, 0.01, 0.99}) {
        const t4::Draw d{0, v, a, ends[k] + (ends[k + 1] - ends[k]) * f, vt, vmax, amax, jmax};
        bool applicable = true;
        const auto fail = t4::check_step1(d, probes, stats, applicable);
        ++problems;
        if (fail && ++failed <= 5) ADD_FAILURE() << t4::to_json(d) << ": " << *fail;
      }
  }
  EXPECT_EQ(failed, 0);
  EXPECT_GT(states, 100);  // measured: 191 states, 1719 problems
}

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

// Seed 20261222 of the 1.01e6 run (the same at 6a87734): after a 460 s brake from a = 2.5 amax with
// jmax = 0.048, the target lies 2.2e-8 m short of the direct change's distance p_d, within
// eps_p = 2.1e-7 m, and the down-then-up profiles reach only 5.5e-8 m beyond it (p_max). The trees
// take the target as on the direct change (t_min its time, 1A.012) and the band [p_d, p_max) as
// narrower than eps_p: no interval (1B.035: d >= p_max - eps_p). The oracle has, on the surface,
// an interval of 0.017 s (the band's positions are that far apart in time at this jerk), and
// 2.2e-8 m short of it a t_min 0.018 s later and none. What the trees claim holds at the position
// precision: tree 2 reaches the target within it at every time from t_min on, also inside the
// oracle's interval, and the oracle check passes it as a hole narrower than the position slack
// per duration (claims_within_slack, verify/TYPE4_INPUTS.md).
TEST(Type4Step1Cases, SubPrecisionBandAtTheDirectChangeIsReachedThroughout) {
  const t4::Draw d{19.869505989275126, -8.587327398756322e-05, 9.948065387961053, 312989.044702608,
                   -1.2734944433773937e-05, 0.0006764551383073372, 4.0066831534987175, 0.04838993068340487};
  const auto q = t4::problem(d);
  const auto r = otg::type4::step1(q);
  ASSERT_EQ(r.status, otg::Status::ok);
  EXPECT_FALSE(r.has_interval);
  t4::Probes probes;
  t4::Step1Stats stats;
  bool applicable = true;
  const auto f = t4::check_step1(d, probes, stats, applicable);
  EXPECT_FALSE(f) << f.value_or("");
  EXPECT_EQ(stats.per_duration, 1u);
  // the rule itself: the oracle's hole on the surface (the target 2.2e-8 m further) is one at the
  // position precision only, while a shallow ramp dip's hole (0.01 s, 5e-8 m deep at a slack of
  // ~1e-12 m), which the trees missed before the closed-form ramp cuts, is a real one
  const auto surface = t4::solve_ref<long double>(d, 312989.04470258579L, "long double");
  ASSERT_TRUE(surface.has_interval);
  EXPECT_EQ(t4::claims_within_slack(d, r, surface), "");
  for (const auto& dip : kShallowDips) {
    const auto ref = t4::solve_ref<long double>(dip, static_cast<long double>(dip.pt), "long double");
    ASSERT_TRUE(ref.has_interval) << t4::to_json(dip);
    t4::Ref none = ref;  // the dip's hole missed
    none.has_interval = false;
    EXPECT_NE(t4::claims_within_slack(dip, none, ref), "") << t4::to_json(dip);
  }
  // the oracle's interval on the surface: (543.83125, 543.84807); its t_min 2.2e-8 m short: 543.84957
  for (const double dt : {0.0, 1e-6, 1e-3, 0.005, 0.01, 0.017, 0.0183, 0.03}) {
    otg::DofTrajectory<double> traj;
    otg::gen::type4::Profile profile{};
    otg::NoProbe probe;
    bool exact = false;
    const auto s = otg::type4::step2(otg::type4::GeneratedTrees{}, q, r.t_min + dt, traj, profile, probe, &exact);
    EXPECT_EQ(s, otg::Status::ok) << "t_min + " << dt;
    EXPECT_TRUE(exact) << "t_min + " << dt;  // the end within the position precision eps_p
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
