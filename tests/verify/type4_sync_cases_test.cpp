// Type IV synchronization (otg::calculate, Steps 1-3) on fixed multi-DOF inputs that the random
// sync property once failed (issue 4), each with the reason it failed, checked like every random
// case (check_sync: t_sync a candidate in no interval, every DOF reaching its target at t_sync
// within its limits, the earlier candidates ruled out by the oracle; tolerances in
// type4_step2_checks.hpp). Each input is one property case of `otg verify --family type4`
// (seed 20261217), all DOFs as drawn: t_sync comes from all of them.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <otg/otg.hpp>
#include <otg/verify/type4_step2_checks.hpp>

namespace {

namespace t4 = otg::verify::type4;

struct Case {
  const char* why;
  std::vector<t4::Draw> dofs;  // p, v, a, pt, vt, vmax, amax, jmax
};

// clang-format off
const std::vector<Case> kCases = {
  {"a long motion's t_min (99.6 s): the cruise family's first solution ends 1e-8 off the target once retimed, the ramp (a later candidate of the leaf) exactly: the retimed end decides, not the phase time alone",
   {{-0.9065671578170018, -16.015514406172503, 265.9553126889803, 0.7407470240555089, 10.367396280815083, 134.732369898277, 855.8331869683992, 47491.26698792644},
    {-1.8738249754826937, 1.0465498708083396, -0.455651341344814, 1.5772643755086542, -0.7473215622936257, 12.633414762293626, 2.0464473, 10.7526539},
    {7.170000000000002, 10.83666250251889, -0.6108674739910871, -17.981337215552777, -1.4472559770216824, 5.2273550614446265, 0.7743369793686163, 0.19510841461286438},
    {-2.698893074014581, 0.14422309526188234, -0.5356013172345945, -2.5425878685413403, -0.3181714383957919, 7.228803238395792, 7.181963699999999, 6.7004302},
    {-4566.888357928747, -37.62911463104177, 0.3063203444236153, -5297.862145197005, 26.48788637108293, 37.62911463104177, 0.8835314232005056, 0.04211627958039894},
    {6.955180000000002, 0.5174083568354091, -0.03396710225886905, 8.099468284322908, 0, 2.178231328452989, 0.11725085005961096, 5.733132777357159}}},
  {"8.8e5 s: at() (backward from the target) and the forward evaluation differed by a velocity the inexact first candidate left",
   {{2.8149393619503735, 1.3080082364385386, -0.9388562134002566, -0.7283283903147251, 0.03727539997322928, 8.23219089997323, 0.7774908, 1.2653908000000003},
    {-0.8459199999999996, -0.3257892370631592, 8.589290813799323, 23.96360100319743, -0.14630487736935585, 0.17709324667716825, 4.5356757520387525, 4.102229940186379},
    {7.68214, -0.11581521513981685, -0.7954576790975321, -197012.08083809222, 0.2626600363294123, 0.2626600363317175, 1.1071288468008538e-06, 0.5317359213357657},
    {2.5455999999999985, -0.6693844429922685, 10.153867942857731, 102.16225183122204, -2.6583011480122267, 3.3831558137263524, 7.830545186132283, 2.1389764350169056},
    {9.69736, 0.17394048814314364, 20.56970583436861, 3.9974478050993545, 0.23028836691284657, 0.23028836691284657, 7.0102902561940255, 0.4255650952348569}}},
  {"4e5 s motion with amax = 5.9e-6: the last phase's duration rounds by jmax ulp(t_sync) in acceleration, which the acceptance of a retimed candidate allows",
   {{4.339839999999999, 0.01403660371805232, -2.0145528009995948, 3.897624012223586, 0.09675002463982248, 0.10966953447966493, 2.0307852482407767, 3.2825700296020495},
    {-0.6039399999999997, 0.06496106835296454, 1.1695047767778246, -0.5913570289744893, 0.1824861833168809, 0.18248618834019115, 1.1695047767759998, 716.2687437457461},
    {-2.94674, -0.8715448452602359, 1.6593270223235022, 384706.109308734, 2.1483448741968414, 2.1483448742124027, 5.911658748643774e-06, 2.2458047703968878},
    {-3.0841399999999997, -0.8975519276001743, -0.22450896870187848, -4.587097980519718, 1.2301118631269543, 1.2303254280875944, 0.3988944556807381, 0.1151553182749453},
    {-3.1638, 1.763526379406698, 1.3550559754935525, 56.49531407394207, 2.0726405947699007, 2.0726405947699007, 1.5224253261490774, 0.33902365369110987},
    {6.087859999999999, 2.495706225327453, -0.6445972677424113, 50.050159517502365, 1.5017174233260673, 5.963455735549469, 1.7267123689555068, 6.38531019634263}}},
  {"vt 2.5e-10 below vmax with amax^2 / jmax = 2.5e-10 (3.7e5 s): the cruise family's junction piece [vt, vmax] is flat in position within eps_p; the root that ends on time is its end vt, beyond the Newton step",
   {{-9.71194, 0.07983823388348502, -1.4208078651131772, -9.710833903746254, 0.10043995204251616, 0.12378385391737899, 3.313706197336029, 792.9722692026211},
    {-4.3867, -0.15319648796490806, 0, 11.30374735747118, 3.481250244410618, 4.0800172569752835, 0.38886423354113187, 4.691308575075108},
    {7.640699999999999, -0.8808998838694686, 0.015539359890040058, 7.640700648699707, -2.81810696384527, 2.9672217243823824, 0.6167881197920151, 5.162594328953535},
    {9.092968204715337, 0.6380760035512467, 0.021249408243071293, -10.541026213905834, 0, 0.10889310075822284, 0.19941691044176144, 0.024980528209881236},
    {7.669419999999999, -0.054213124811371485, -0.5572547520621164, 962528.3840118712, 5.434354932722461, 5.4343549329763, 1.5315421063033593e-05, 0.9240596356376808},
    {3.441279999999999, 0.24088373063595125, 0.08289015175336577, 2.928056258905646, 0.11500528112214507, 0.17022839326895306, 0.32938665508987003, 0.5532558312053022}}},
  {"tiny limits (jmax 3.9e-4, vmax 4e-3): with a velocity precision floored at 64 eps absolute the halves dropped a first triangle and Step 1's t_min came 2.5e-8 s before the isolated exact one, where Step 2 then found no profile; the precision is relative to the problem's velocity scale",
   {{2.0890991419680174, -0.07219457406551356, -0.3264577398101765, 1.7030508805289222, 0, 0.13174192347721453, 0.3904109590047436, 0.32369798801519767},
    {-8.09984, -1.67713148183408, 1.1871869663371695, -8.099840093893635, -0.8994481337011038, 1.8051529274487448, 3.9086789505752444, 1.7035622194738853},
    {0.025325449040756478, -0.0027912468401453065, -1.4135428252813087e-06, 0.009292210825412529, -0.0011924025698335332, 0.00400573301609658, 0.0002133005621369111, 0.00038875501093854815}}},
  {"a 1420 s motion with amax^2 / jmax = 66000 m/s and vmax 2.5: the halves' velocity precision, 64 ulps of 2 vmax + 2 amax^2 / jmax, accepted an end velocity 9e-10 off, and at() (backward from the target: the profile has no cruise) differed from the forward evaluation by 1.1e-6 m; amax^2 / jmax is capped at 4 vmax now",
   {{-9.553217628503237, 0.6987248071967609, 1.3247069842723007, 2.9502219767396607, -0.695450062682248, 10.648888062682248, 0.7434925, 10.8985241},
    {-6.60504, -2.192753937028445, 0.3314254432325077, -13.401357077925978, 0, 1.7924704302638645, 0.3601753608894233, 0.13720628325371684},
    {9.213180000000001, 2.467172890053938, 0.1215755393416073, 19813.323821880338, 1.4093452501630854, 2.473420750870637, 4.1675421411493, 0.0002617797206939983},
    {-8.03452, 4.557777022375221, 0.6761888419033237, 50.03695691870855, 4.557777022375221, 9.017123128677797, 0.6761888419033237, 0.15215912424162925}}},
};
// clang-format on

void expect_sync_passes(const std::vector<Case>& cases) {
  for (const auto& c : cases) {
    t4::SyncCase sc;
    sc.dofs = c.dofs;
    t4::SyncStats stats;
    bool applicable = false;
    const auto f = t4::check_sync(sc, stats, applicable);
    EXPECT_TRUE(applicable) << c.why;
    EXPECT_FALSE(f.has_value()) << c.why << ": " << f.value_or("");
  }
}

TEST(Type4SyncCases, EachPassesTheSyncCheck) { expect_sync_passes(kCases); }

// The failing DOF of a sync case (same seed) alone, t_sync = its t_min, checked the same way. The
// first four failed a tried way of running only the trajectory's holds at exactly +-amax; the
// fifth is the case that rule was for, which Context::phase's end-on-the-limit rule fixes
// (trees/type4/README.md, "Holds on the acceleration limit"); the last two had a t_min off the
// feasible set (Step 1's junction just above the ramp end of a small a > 0, pair.hpp).
const std::vector<Case> kSingleCases = {
  {"a Tri whose peak lies 1.2e-12 (relative) below a small amax (0.0085): its empty hold must not "
   "move the peak onto amax (the down phase, timed from the peak, then ended 6e-14 beyond vmax)",
   {{-3.4807841970056614, 0.005422420416545128, 0.0005761530937969751, -2.0230135865032195,
     0.04178839623704238, 0.056313432511632865, 0.008520831947542403, 0.001423406568314828}}},
  {"the same with a Trap second half (amax 1.4e-5)",
   {{-0.007731365631075827, 0.0002525173139878346, -4.21733150951676e-07, 0.03537717846170066,
     7.909146087535171e-05, 0.00042144800270348207, 1.4241967815469254e-05, 1.200165105393675e-06}}},
  {"a dip whose rise ends 1.1e-12 amax above the limit: its hold must not be moved onto amax (the "
   "profile then passed and broke the limit; unmoved it misses the target and the next candidate "
   "is taken)",
   {{1.7798599999999993, -0.38901827163592323, 0.002528500867962417, -7.743793558171552,
     0.17485904488108792, 0.38901827163592323, 0.006339923243859208, 1.293081802682024}}},
  {"a 3.4e5 s hold after a brake: the solver's halves integrate the hold at the state's own "
   "acceleration; a hold moved onto amax only in the trajectory missed the target by 3.4e-7",
   {{-1.0318400000000008, -0.04887794415650253, 0.26787149505809793, 199061.51852699276,
     0.7841045969444113, 0.7841045969664813, 4.870138971077529e-06, 1.0746820621642232}}},
  {"a 1.6e6 s motion whose brake from 0.036 ends on amax = 1.3e-6 within the rounding of a + d j: "
   "the hold after it must run at amax itself (at amax (1 + 6.5e-13) it ended 6e-13 above vmax)",
   {{7.312739999999998, -0.4690912874683829, 0.03565160450776384, 443500.23399704846,
     0.4912063811534473, 0.4912063811610141, 1.3360360046127048e-06, 0.2358967730528826}}},
  {"a junction 1e-10 above o = v + a^2 / (2 jmax) with a = 0.0027, v = 517 (DOF 4 of case 991970): "
   "t_min came 3.9e-8 s early, where no profile reaches the target",
   {{1336.6340380587073, -516.8690022811844, -0.0027102796031011358, -18682.607019059076,
     -99.30749154704087, 870.1337219027669, 6.530794224340107, 6.274368187008786}}},
  {"the same 4e-13 above o (DOF 2 of case 374317): t_min 2.8e-10 s late, past its feasible set "
   "[t_min, t_begin] (6.9e-11 s wide)",
   {{-9.20968, 3.813241198734428, 0.006366109240603751, 31.430578345722644, 1.8700011199123867,
     3.8216947876046095, 0.14106783461717246, 0.28449327187296797}}},
  {"a stop over 9.4e7 m whose target lies 0.19 m short of where the brake to rest ends (DOF 3 of "
   "whole-domain case 57945, vmax 150 times the speed): with eps_p 0.67 m (the velocity range up "
   "to the lowered vmax, squared) Step 1 took the stop for reached, 531 s early, and Step 2 had no "
   "profile within the motion's tolerance (0.094 m) there",
   {{-4.1205956526102244e-05, 23.177349666770898, 1.4436402049045583e-06, 94416776.26793468, 0,
     3433.68143211419, 2.8448803136149986e-06, 2.206378414239736e-08}}},
};

TEST(Type4SyncCases, SingleDofsReachTheirTargets) { expect_sync_passes(kSingleCases); }

// The stop above: the target 0.19 m short of the rest position of the brake (closed form, 50
// digits: the brake to rest takes 8147249.549 s and ends 0.18901 m beyond the target), so the
// DOF overshoots and comes back, NegTrapZeroPosTrap, 8147780.944 s by the cpp_bin_float_50
// oracle (time_tol of the properties, 1e-9 (1 + t) = 8e-3 s).
TEST(Type4SyncCases, AStopJustBeyondTheTargetTurnsBack) {
  const t4::Draw& d = kSingleCases.back().dofs[0];
  const auto r = otg::type4::step1(t4::problem(d));
  ASSERT_EQ(r.status, otg::Status::ok);
  EXPECT_NEAR(r.t_min, 8147780.9440581473, 1e-9 * (1 + 8147780.9440581473));
  EXPECT_FALSE(r.has_interval);
}

// Whole-domain inputs (otg verify --domain whole): DOF 0 is on its target, moving at v = vt =
// 2.1e-9 m/s at the coordinate -0.25 m, where an ulp (2.8e-17 m) is more than it travels in the
// 5.8e-9 s of the down-and-up family's shortest member; DOF 1 needs 1e-3 s. Every duration in
// (0, 4 v / amax) takes DOF 0 off its target (it has to turn back: t_end = 6.8e-3 s, closed form
// for amax / jmax = 1.4e-9 s), so t_sync is DOF 0's t_end; tree 1C had closed the interval at
// 5.8e-9 s, and Step 2 of DOF 0 found no profile at t_sync = 1e-3 s (no_solution).
const std::vector<Case> kWholeDomainCases = {
  {"a DOF on its target at a coordinate far beyond its motion: its interval ends where it turns back",
   {{-0.24652218025577374, 2.1178779230164427e-09, 0, -0.24652218025577374, 2.1178779230164427e-09,
     4.09758527070473e-08, 1.2386368604935188e-06, 858.5705745592323},
    {0, 0, 0, 3e-11, 0, 1, 1, 1}}},
};

TEST(Type4SyncCases, WholeDomainCases) {
  expect_sync_passes(kWholeDomainCases);
  const auto& d = kWholeDomainCases[0].dofs;
  otg::Input<2> in;
  for (std::size_t k = 0; k < 2; ++k) {
    in.current_position[k] = d[k].p; in.current_velocity[k] = d[k].v; in.current_acceleration[k] = d[k].a;
    in.target_position[k] = d[k].pt; in.target_velocity[k] = d[k].vt;
    in.max_velocity[k] = d[k].vmax; in.max_acceleration[k] = d[k].amax; in.max_jerk[k] = d[k].jmax;
  }
  otg::Trajectory<2> tr;
  otg::Diagnostic diag;
  ASSERT_EQ(otg::calculate(in, tr, diag), otg::Result::finished) << otg::error_code_name(diag.code);
  const double turn = 4 * d[0].v / d[0].amax;  // down from v to -v and back at amax
  EXPECT_NEAR(tr.duration, turn, 1e-8);
  EXPECT_LT(tr.timing[1].t_min, 2e-3);
}

// DOF 0 (v = vt = 3.9e6, amax = 6.6e-5, a beyond it, on its target) has a time precision of
// 1 s; its t_min, 0.012 s (a brought to 0), lies inside DOF 1's interval (0, 4672 s) (on its
// target at v = vt = -1.7e7), within that precision of DOF 1's t_begin, but not within DOF 1's
// own (otg::sync_within: DOF 1 retimed by 0.012 s would end 2e5 m off). t_sync moves to DOF 1's
// t_end, inside DOF 0's interval, and on to its end, 2.4e11 s, beyond the maximum duration:
// refused. (Before, DOF 0's t_min was taken for DOF 1's t_begin; DOF 0's profile there ended
// 4.7e4 m off its target, its interval closed at t_begin (DofTiming::closed), and t_sync moved
// to the same refusal.)
TEST(Type4SyncCases, AnIntervalTakenWithinACoarsePrecisionHoldsStrictlyWhereStep2HasNoProfile) {
  otg::Input<2> in;
  in.current_position = {0, -31442712.15965328};
  in.current_velocity = {3937114.3961963714, -16674445.138732487};
  in.current_acceleration = {-0.00012040439947863327, 0};
  in.target_position = {0, -31442712.15965328};
  in.target_velocity = {3937114.3961963714, -16674445.138732487};
  in.max_velocity = {19423165.021540847, 29475148.37714683};
  in.max_acceleration = {6.600365719185162e-05, 214127.27984690628};
  in.max_jerk = {0.00993976232791447, 24.44601083984793};
  otg::Trajectory<2> tr;
  otg::Diagnostic diag;
  EXPECT_EQ(otg::calculate(in, tr, diag), otg::Result::error_invalid_input);
  EXPECT_EQ(diag.code, otg::ErrorCode::out_of_range);
  EXPECT_STREQ(diag.field, "duration");
  ASSERT_TRUE(tr.timing[0].has_interval);
  EXPECT_EQ(tr.duration, tr.timing[0].t_end);
  EXPECT_GT(tr.duration, otg::kMaxDuration);
}

// A DOF whose target the reachable positions approach to 2.8e-4 m (at 13444.13 s; eps_p 7.6e-4
// m, the motion's tolerance 1.1e-4 m) and leave again: Step 1 takes the touch for t_min, with an
// interval from 7.8e-7 s after it to 7.3e7 s, and tree 2 has no profile within the motion's
// tolerance at t_min. The window [t_min, t_begin], within the DOF's time precision, is part of
// the interval (calculator.hpp), and t_sync is its end, the cpp_bin_float_50 oracle's t_min
// (73149192.618004531 s), beyond the maximum duration: refused. Likewise a DOF on its target
// at v = vt = -727356 with a beyond amax (the oracle's t_min 1.8925e13 s), which Step 1 now
// finds as its t_min itself (`closed` does not apply: its eps_p counts velocities up to those
// of the motion, kMotionSpeedBound, not up to its vmax lowered to kReachBound). Before,
// calculate failed with `imprecise` (whole-domain sync cases 708240 and 562871 of seed 6).
TEST(Type4SyncCases, AWindowAtTMinWithoutAPreciseProfileIsPartOfTheInterval) {
  struct Case {
    double p, v, a, pt, vt, vmax, amax, jmax, t_end;
    bool closed;
  };
  const Case cases[] = {
      {19.45897678745966, -8.354908905464864, -4.98545398248217e-08, -112346.31740251003,
       -8.361052247565304, 18.175568344503898, 4.5695349145590075e-07, 0.1203505280151437, 73149192.618004531,
       true},
      {-0.0001242384429934383, -727356.4621288809, -1.8225942675906937e-06, -0.0001242384429934383,
       -727356.4621288809, 6072842.251351576, 1.5373331779237135e-07, 2.3394835725608516e-07, 18925148369345.176,
       false},
  };
  for (const Case& c : cases) {
    otg::Input<1> in;
    in.current_position = {c.p};
    in.current_velocity = {c.v};
    in.current_acceleration = {c.a};
    in.target_position = {c.pt};
    in.target_velocity = {c.vt};
    in.max_velocity = {c.vmax};
    in.max_acceleration = {c.amax};
    in.max_jerk = {c.jmax};
    otg::Trajectory<1> tr;
    otg::Diagnostic diag;
    EXPECT_EQ(otg::calculate(in, tr, diag), otg::Result::error_invalid_input);
    EXPECT_EQ(diag.code, otg::ErrorCode::out_of_range) << otg::error_code_name(diag.code);
    EXPECT_STREQ(diag.field, "duration");
    EXPECT_EQ(tr.timing[0].closed, c.closed);
    if (c.closed) {
      EXPECT_EQ(tr.timing[0].t_begin, tr.timing[0].t_min);
    }
    EXPECT_NEAR(tr.duration, c.t_end, 1e-9 * c.t_end);
  }
}

}  // namespace
