// Type IV oracle (verify/include/otg/verify/type4_oracle.hpp) against the independent reference
// durations of shared/reference (Ruckig 0.17.3, see shared/reference/README.md):
//  - every row of ruckig-0.17.3-type4-k1.csv: t_min = tmin_0, interval = (blkA_lo_0, blkA_hi_0);
//  - every DOF of every row of ruckig-0.17.3-type4-k6.csv: tmin_k and interval k, plus the
//    row's synchronized duration (smallest T >= max_k tmin_k outside every interval);
//  - the t_min profile, integrated exactly, reaches (pf, vf, 0) within 1e-8 (p, v) / 1e-10 (a),
//    uses jerks in {-jmax, 0, jmax} only and respects |a| <= amax, |v| <= vmax (relative 1e-12)
//    after the brake phase (a velocity the brake leaves beyond vmax only on its way back in);
//  - the same problems in double and in cpp_bin_float_50 (subset) agree with long double.
// Tolerance of the comparison with the reference: 1e-6 s + 1e-6 t (the project's stated one).
// Scalar: long double for the reference comparison (the roots of a degree-6 polynomial at a
// tangency lose half the digits: ~3e-10 relative in long double, ~1.5e-8 in double; ~2 s for
// k1 + k6); double and cpp_bin_float_50 (~10x slower than long double here) re-solve all k1 rows
// as a cross-check (~10 s), and 600 random problems. Whole binary: ~12 s on one core.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <otg/verify/type4_oracle.hpp>
#include <otg/verify/type4_reach.hpp>

#include "../common/reference_csv.hpp"

#ifndef OTG_TYPE4_REFERENCE_DIR
#error "OTG_TYPE4_REFERENCE_DIR must point at shared/reference"
#endif

namespace {

namespace t4 = otg::verify::type4;
using LD = long double;
using MP = boost::multiprecision::cpp_bin_float_50;

using otg::test::Csv;
using otg::test::read_csv;

template <class T>
t4::Type4Problem<T> problem(const Csv& c, std::size_t r, int k) {
  auto g = [&](const char* q) { return T(c.at(r, std::string(q) + "_" + std::to_string(k))); };
  return {g("p0"), g("v0"), g("a0"), g("pf"), g("vf"), g("vmax"), g("amax"), g("jmax")};
}

double tol_of(double t) { return otg::test::reference_tolerance(t); }

struct Stats {
  double max_diff = 0;       // largest |oracle - reference| over t_min and interval ends
  std::string max_where;
  int above_1e9 = 0;         // comparisons differing by more than 1e-9 s
  int compared = 0, intervals = 0, brakes = 0;
  std::vector<std::string> notes;  // rows above 1e-9 s
  std::map<std::string, int> brake_kinds, families, begin_families, end_families;  // printed
};

const char* kind_name(const t4::Brake<LD>& b) {
  switch (b.kind) {
    case t4::BrakeKind::none: return "none";
    case t4::BrakeKind::accel: return "accel";
    case t4::BrakeKind::velocity: return b.hold ? "velocity(i)+hold" : "velocity(i)";
    case t4::BrakeKind::overshoot: return b.hold ? "overshoot(ii)+hold" : "overshoot(ii)";
  }
  return "?";
}

// Checks the t_min profile of one solved problem (integration, jerks, limits); "" if fine.
std::string check_profile(const t4::Type4Oracle<LD>& o, const t4::Type4Result<LD>& r) {
  const auto& q = o.problem();
  const t4::State<LD> s0{q.p0, q.v0, q.a0};
  const auto e = r.profile.integrate(s0);
  char buf[256];
  if (std::fabs(static_cast<double>(e.p - q.pf)) > 1e-8 || std::fabs(static_cast<double>(e.v - q.vf)) > 1e-8 ||
      std::fabs(static_cast<double>(e.a)) > 1e-10) {
    std::snprintf(buf, sizeof buf, "final state off: dp=%.3Lg dv=%.3Lg a=%.3Lg", e.p - q.pf, e.v - q.vf, e.a);
    return buf;
  }
  if (std::fabs(static_cast<double>(r.profile.duration() - r.t_min)) > 1e-12 * (1 + static_cast<double>(r.t_min)))
    return "profile duration differs from t_min";
  for (const auto& ph : r.profile.phases) {
    if (!(ph.duration >= 0)) return "negative phase duration";
    if (!(ph.jerk == 0 || std::fabs(static_cast<double>(std::fabs(ph.jerk) - q.jmax)) <= 1e-15 * q.jmax))
      return "jerk not in {-jmax, 0, jmax}";
  }
  // limits after the brake
  t4::Profile<LD> main;
  t4::State<LD> sb = s0;
  for (std::size_t i = 0; i < r.profile.phases.size(); ++i) {
    const auto& ph = r.profile.phases[i];
    if (static_cast<int>(i) < r.profile.brake_phases) sb = t4::advance(sb, ph.jerk, ph.duration);
    else main.phases.push_back(ph);
  }
  if (std::fabs(static_cast<double>(sb.a)) > q.amax * (1 + 1e-12)) return "|a| > amax after the brake";
  const auto x = t4::extremes(main, sb, 0);
  if (x.a_abs > q.amax * (1 + 1e-12L)) return "|a| > amax after the brake";
  if (!t4::velocity_ok(main, sb, q.vmax, LD(1e-12) * q.vmax)) return "|v| > vmax after the brake";
  return "";
}

void compare(Stats& st, const std::string& where, const char* what, double ref, double got) {
  const double d = std::fabs(ref - got);
  ++st.compared;
  if (d > st.max_diff) { st.max_diff = d; st.max_where = where + " " + what; }
  if (d > 1e-9) {
    ++st.above_1e9;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s %s: ref %.17g oracle %.17g diff %.3g", where.c_str(), what, ref, got, d);
    st.notes.push_back(buf);
  }
  EXPECT_LE(d, tol_of(ref)) << where << " " << what << ": reference " << ref << ", oracle " << got;
}

// One DOF: oracle vs reference t_min / interval, plus the profile checks.
void check_dof(Stats& st, const Csv& c, std::size_t r, int k, const std::string& where, LD* tmin_out,
               t4::Type4Result<LD>* res_out) {
  const auto q = problem<LD>(c, r, k);
  t4::Type4Oracle<LD> o(q);
  const auto& res = o.solve();
  const std::string K = std::to_string(k);
  ASSERT_TRUE(res.ok) << where << ": no valid profile";
  EXPECT_TRUE(res.odd) << where << ": even number of boundaries";
  EXPECT_LE(res.intervals, 1) << where << ": more than one inoperative interval";
  if (o.brake_part().kind != t4::BrakeKind::none) ++st.brakes;
  ++st.brake_kinds[std::string(kind_name(o.brake_part())) + (o.brake_part().kind != t4::BrakeKind::none &&
                                                               o.brake_part().phases.size() > 0 &&
                                                               std::fabs(static_cast<double>(q.a0)) > q.amax ? " (a0 beyond)" : "")];
  ++st.families[res.profile.name];
  if (res.has_interval) {
    ++st.begin_families[res.candidates[1].name];
    ++st.end_families[res.candidates[2].name];
  }
  compare(st, where, "t_min", c.at(r, "tmin_" + K), static_cast<double>(res.t_min));
  const double lo = c.at(r, "blkA_lo_" + K), hi = c.at(r, "blkA_hi_" + K);
  const bool ref_has = !std::isnan(lo);
  EXPECT_TRUE(std::isnan(c.at(r, "blkB_lo_" + K))) << where << ": reference has a second interval";
  EXPECT_EQ(ref_has, res.has_interval) << where << ": interval presence (reference [" << lo << ", " << hi
                                       << "], oracle t_min " << static_cast<double>(res.t_min) << ")";
  if (ref_has && res.has_interval) {
    ++st.intervals;
    compare(st, where, "t_begin", lo, static_cast<double>(res.t_begin));
    compare(st, where, "t_end", hi, static_cast<double>(res.t_end));
  }
  const std::string pf = check_profile(o, res);
  EXPECT_EQ(pf, "") << where << " (" << res.profile.name << ")";
  if (tmin_out) *tmin_out = res.t_min;
  if (res_out) *res_out = res;
}

void report(const char* file, const Stats& st) {
  std::printf("[%s] comparisons %d (interval rows %d, brake DOFs %d); max |oracle - reference| = %.3g s at %s; "
              "%d above 1e-9 s\n",
              file, st.compared, st.intervals, st.brakes, st.max_diff, st.max_where.c_str(), st.above_1e9);
  for (const auto& n : st.notes) std::printf("    %s\n", n.c_str());
  std::printf("    brakes:");
  for (const auto& [k, n] : st.brake_kinds) std::printf(" %s %d;", k.c_str(), n);
  std::printf("\n    t_min families:");
  for (const auto& [k, n] : st.families) std::printf(" %s %d;", k.c_str(), n);
  std::printf("\n    t_begin families:");
  for (const auto& [k, n] : st.begin_families) std::printf(" %s %d;", k.c_str(), n);
  std::printf("\n    t_end families:");
  for (const auto& [k, n] : st.end_families) std::printf(" %s %d;", k.c_str(), n);
  std::printf("\n");
}

const std::string kDir = OTG_TYPE4_REFERENCE_DIR;

TEST(Type4Oracle, ReferenceK1) {
  std::string err;
  if (const auto skip = otg::test::reference_skip_reason(kDir + "/ruckig-0.17.3-type4-k1.csv"); !skip.empty())
    GTEST_SKIP() << skip;
  const Csv c = read_csv(kDir + "/ruckig-0.17.3-type4-k1.csv", err);
  ASSERT_TRUE(err.empty()) << err;
  ASSERT_EQ(c.rows.size(), 20000u);
  Stats st;
  for (std::size_t r = 0; r < c.rows.size(); ++r)
    check_dof(st, c, r, 0, "k1 row " + std::to_string(r + 1), nullptr, nullptr);
  report("k1", st);
  EXPECT_EQ(st.intervals, 107);
}

TEST(Type4Oracle, ReferenceK6) {
  std::string err;
  if (const auto skip = otg::test::reference_skip_reason(kDir + "/ruckig-0.17.3-type4-k6.csv"); !skip.empty())
    GTEST_SKIP() << skip;
  const Csv c = read_csv(kDir + "/ruckig-0.17.3-type4-k6.csv", err);
  ASSERT_TRUE(err.empty()) << err;
  ASSERT_EQ(c.rows.size(), 10000u);
  Stats st;
  double max_sync = 0;
  int skipped = 0;
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    std::vector<t4::Type4Result<LD>> res(6);
    LD tmax = 0;
    for (int k = 0; k < 6; ++k) {
      LD t = 0;
      check_dof(st, c, r, k, "k6 row " + std::to_string(r + 1) + " dof " + std::to_string(k), &t, &res[static_cast<std::size_t>(k)]);
      tmax = std::max(tmax, t);
    }
    // synchronized duration: the smallest candidate >= max t_min that lies in no interval
    std::vector<LD> cand{tmax};
    for (const auto& x : res)
      if (x.has_interval && x.t_end > tmax) cand.push_back(x.t_end);
    std::sort(cand.begin(), cand.end());
    LD sync = -1;
    for (const LD& t : cand) {
      bool blocked = false;
      for (const auto& x : res)
        if (x.has_interval && x.t_begin < t && t < x.t_end) blocked = true;
      if (!blocked) { sync = t; break; }
    }
    const double ref = c.at(r, "duration");
    if (static_cast<double>(sync) > static_cast<double>(tmax) + 1e-12) ++skipped;
    const double d = std::fabs(ref - static_cast<double>(sync));
    max_sync = std::max(max_sync, d);
    EXPECT_LE(d, tol_of(ref)) << "k6 row " << r + 1 << " t_sync: reference " << ref << ", oracle " << static_cast<double>(sync);
  }
  report("k6", st);
  std::printf("[k6] t_sync: max |oracle - reference| = %.3g s; rows whose t_sync skipped an interval: %d\n", max_sync, skipped);
  EXPECT_EQ(st.intervals, 285);
  EXPECT_EQ(skipped, 35);
}

// The same problems in double and cpp_bin_float_50 (all of k1): the method is
// precision-generic and its long double answers are converged.
TEST(Type4Oracle, PrecisionCrossCheck) {
  std::string err;
  if (const auto skip = otg::test::reference_skip_reason(kDir + "/ruckig-0.17.3-type4-k1.csv"); !skip.empty())
    GTEST_SKIP() << skip;
  const Csv c = read_csv(kDir + "/ruckig-0.17.3-type4-k1.csv", err);
  ASSERT_TRUE(err.empty()) << err;
  double max_dd = 0, max_mp = 0;
  int n_mp = 0;
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    const auto ql = problem<LD>(c, r, 0);
    t4::Type4Oracle<LD> ol(ql);
    const auto& rl = ol.solve();
    ASSERT_TRUE(rl.ok);
    auto diff = [&](const auto& rx) {
      double d = std::fabs(static_cast<double>(rx.t_min) - static_cast<double>(rl.t_min));
      EXPECT_EQ(rx.has_interval, rl.has_interval) << "row " << r + 1;
      if (rx.has_interval && rl.has_interval) {
        d = std::max(d, std::fabs(static_cast<double>(rx.t_begin) - static_cast<double>(rl.t_begin)));
        d = std::max(d, std::fabs(static_cast<double>(rx.t_end) - static_cast<double>(rl.t_end)));
      }
      return d;
    };
    {
      t4::Type4Oracle<double> od(problem<double>(c, r, 0));
      const auto& rd = od.solve();
      ASSERT_TRUE(rd.ok) << "double, row " << r + 1;
      const double d = diff(rd);
      max_dd = std::max(max_dd, d);
      EXPECT_LE(d, 1e-6) << "double vs long double, row " << r + 1;
    }
    {
      ++n_mp;
      t4::Type4Oracle<MP> om(problem<MP>(c, r, 0));
      const auto& rm = om.solve();
      ASSERT_TRUE(rm.ok) << "cpp_bin_float_50, row " << r + 1;
      const double d = diff(rm);
      max_mp = std::max(max_mp, d);
      EXPECT_LE(d, 1e-12) << "cpp_bin_float_50 vs long double, row " << r + 1;
    }
  }
  std::printf("[precision] k1: max |double - long double| = %.3g s (20000 rows); "
              "max |cpp_bin_float_50 - long double| = %.3g s (%d rows)\n", max_dd, max_mp, n_mp);
}

// Beyond the reference distribution (wider limit ratios, states far outside the limits): a
// profile always exists, the boundaries agree with the fixed-duration oracle (type4_reach.hpp),
// the t_min profile reaches the target, and long double agrees with cpp_bin_float_50.
TEST(Type4Oracle, RandomSelfConsistency) {
  std::mt19937_64 g(20261212);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  double max_rel = 0;
  int odd = 0;
  for (int i = 0; i < 6000; ++i) {
    const bool wide = i % 2 == 1;
    auto lim = [&] { return wide ? std::pow(10.0, 2 * u(g) - 1) : 0.1 + 12 * u(g); };
    const double V = lim(), A = lim(), J = lim();
    double vf = std::clamp(n(g) * V, -V, V);
    if (u(g) < 0.2) vf = 0;
    if (u(g) < 0.05) vf = u(g) < 0.5 ? V : -V;
    double v0 = 1.5 * n(g) * V, a0 = 1.5 * n(g) * A;
    if (u(g) < 0.2) a0 = 0;
    if (u(g) < 0.1) v0 = 0;
    const double p0 = 4 * n(g), pf = u(g) < 0.05 ? p0 : 4 * n(g);
    const std::string where = "random " + std::to_string(i);
    t4::Type4Oracle<LD> o({p0, v0, a0, pf, vf, V, A, J});
    const auto& r = o.solve();
    ASSERT_TRUE(r.ok) << where;
    // the boundaries agree with the fixed-duration oracle: probes between two boundaries agree,
    // long durations are feasible, at most one inoperative interval
    const auto reading = t4::read_boundaries(r.boundaries, t4::Type4Reach<LD>(o.problem()));
    EXPECT_TRUE(reading.consistent) << where;
    EXPECT_LE(reading.intervals, 1) << where;
    odd += r.odd ? 1 : 0;
    const auto e = r.profile.integrate({o.problem().p0, o.problem().v0, o.problem().a0});
    const double scale = 1 + static_cast<double>(r.t_min) * (V + std::fabs(v0));
    EXPECT_LE(std::fabs(static_cast<double>(e.p - o.problem().pf)), 1e-12 * scale) << where;
    EXPECT_LE(std::fabs(static_cast<double>(e.v - o.problem().vf)), 1e-12 * scale) << where;
    if (i % 10 == 0) {
      t4::Type4Oracle<MP> om({p0, v0, a0, pf, vf, V, A, J});
      const auto& rm = om.solve();
      ASSERT_TRUE(rm.ok) << where;
      const auto rm_reading = t4::read_boundaries(rm.boundaries, t4::Type4Reach<MP>(om.problem()));
      ASSERT_EQ(rm_reading.has_interval, reading.has_interval) << where;
      auto diff = [](const auto& x, const auto& y) { return std::fabs(static_cast<double>(x) - static_cast<double>(y)); };
      double d = diff(rm_reading.t_min, reading.t_min);
      if (reading.has_interval)
        d = std::max({d, diff(rm_reading.t_begin, reading.t_begin), diff(rm_reading.t_end, reading.t_end)});
      const double rel = d / (1 + static_cast<double>(r.t_min));
      max_rel = std::max(max_rel, rel);
      EXPECT_LE(rel, 1e-13) << where;
    }
  }
  std::printf("[random] 6000 problems (%d with an odd boundary list); max |long double - cpp_bin_float_50| / "
              "(1 + t_min) = %.3g (600 problems)\n", odd, max_rel);
}

// feasible(T) agrees with the boundaries, and solve() on a state inside the limits needs no brake.
TEST(Type4Oracle, FeasibleAndSimpleCases) {
  // rest to rest: t_min = 4 sqrt(d / (2 j)) ... for a short move without reaching amax or vmax:
  // PosTriNegTri with peak x: d = x^3 / j^2 * 2  => t = 4 x / j
  const LD J = 2, A = 10, V = 10, d = 1;
  t4::Type4Oracle<LD> o({0, 0, 0, d, 0, V, A, J});
  const auto& r = o.solve();
  ASSERT_TRUE(r.ok);
  const LD x = std::cbrt(d * J * J / 2);
  EXPECT_NEAR(static_cast<double>(r.t_min), static_cast<double>(4 * x / J), 1e-15);
  EXPECT_EQ(r.profile.name, "PosTriNegTri");
  EXPECT_FALSE(r.has_interval);
  EXPECT_FALSE(o.feasible(r.t_min * LD(0.999)));
  EXPECT_TRUE(o.feasible(r.t_min));
  EXPECT_TRUE(o.feasible(r.t_min * 3));
  // already at the target: t_min = 0
  t4::Type4Oracle<LD> z({1, 0.5, 0, 1, 0.5, V, A, J});
  EXPECT_NEAR(static_cast<double>(z.solve().t_min), 0.0, 1e-15);
  // an interval row of k1: durations strictly inside are infeasible, the ends feasible
  std::string err;
  if (const auto skip = otg::test::reference_skip_reason(kDir + "/ruckig-0.17.3-type4-k1.csv"); !skip.empty())
    GTEST_SKIP() << skip;
  const Csv c = read_csv(kDir + "/ruckig-0.17.3-type4-k1.csv", err);
  ASSERT_TRUE(err.empty()) << err;
  int seen = 0;
  for (std::size_t row = 0; row < c.rows.size() && seen < 20; ++row) {
    if (std::isnan(c.at(row, "blkA_lo_0"))) continue;
    ++seen;
    t4::Type4Oracle<LD> oi(problem<LD>(c, row, 0));
    const auto& ri = oi.solve();
    ASSERT_TRUE(ri.has_interval);
    EXPECT_TRUE(oi.feasible(ri.t_begin));
    EXPECT_FALSE(oi.feasible((ri.t_begin + ri.t_end) / 2));
    EXPECT_TRUE(oi.feasible(ri.t_end));
    EXPECT_TRUE(oi.feasible((ri.t_min + ri.t_begin) / 2));
  }
  EXPECT_EQ(seen, 20);
}

// An acceleration limit far beyond reach (amax^2 / jmax = 2e16 m/s at vmax = 0.93): every
// profile accelerates by at most 2 sqrt(jmax vmax) = 5.8e-4, so the results are those of any
// other unreachable amax. t_min in closed form: the triangle from v0 to -vmax (duration
// 2 sqrt(dv / jmax), mean velocity (v0 + vf) / 2), then the cruise at -vmax. Both oracles agree
// on the one interval: the fixed-duration one finds no profile inside it.
// A brake from a = -694 amax at rest: the velocity runs to -77270 m/s before a is back within
// amax, and the brake (type4_brake.hpp) turns a to +amax and holds it for 1286 s until ramping
// a to 0 would land on +vmax; from there a triangle of peak sqrt(jmax vmax) below 0 ends at rest.
// In closed form (40 digits) the first duration that ends at rest is (amax - a0) / jmax + h +
// amax / jmax + 2 sqrt(vmax / jmax) = 1289.5221913251794 s. The brake's end state carries rounding
// of 77270 m/s, which the main profile's velocity check (|v| <= vmax = 2.8e-6) counts: with the
// brake's velocity out of its scales the fixed-duration oracle found no trajectory to rest up to
// 1289.528 s (and the verifier called the runtime's t_min, right within its precision, wrong).
TEST(Type4Oracle, BrakeFromFarBeyondTheAccelerationLimitReachesRestInClosedFormTime) {
  const t4::Type4Problem<MP> q{0, MP(-7.853461374315525e-09), MP(-41730.7317356766), MP(-49868276.18056607), 0,
                               MP(2.818902144406192e-06), MP(60.09412278382428), MP(11268.652852168254)};
  const t4::Type4Reach<MP> reach(q);
  const MP t_first("1289.522191325179382961456556554744337031");
  EXPECT_TRUE(reach.at(MP(t_first * MP(1 + 1e-12))).ok);
  EXPECT_TRUE(reach.at(MP(t_first + MP(2e-3))).ok);
  EXPECT_FALSE(reach.at(MP(t_first * MP(1 - 1e-12))).ok);
}

TEST(Type4Oracle, AccelerationLimitOutOfReach) {
  const LD v0 = -0.49234645594588944L, V = 0.9295483835840392L, J = 8.95991727639127e-08L;
  const LD pf = -3836.4691531276508L;
  const LD t_acc = 2 * std::sqrt((V + v0) / J);
  const LD closed = t_acc + (-pf - (V - v0) / 2 * t_acc) / V;
  const t4::Type4Problem<LD> far{0, v0, 0, pf, -V, V, 41825.39007479233L, J};
  const t4::Type4Problem<LD> near{0, v0, 0, pf, -V, V, 1, J};
  const t4::Type4Oracle<LD> o(far), on(near);
  const auto& r = o.solve();
  const auto& rn = on.solve();
  ASSERT_TRUE(r.ok && rn.ok);
  EXPECT_NEAR(static_cast<double>(r.t_min), static_cast<double>(closed), 1e-9 * static_cast<double>(closed));
  EXPECT_EQ(r.intervals, 1);
  ASSERT_TRUE(r.has_interval && rn.has_interval);
  for (const auto& [a, b] : {std::pair{r.t_min, rn.t_min}, {r.t_begin, rn.t_begin}, {r.t_end, rn.t_end}})
    EXPECT_NEAR(static_cast<double>(a), static_cast<double>(b), 1e-9 * static_cast<double>(b));
  EXPECT_GT(r.t_begin, r.t_min * LD(1.1));
  const t4::Type4Reach<LD> reach(far);
  EXPECT_TRUE(reach.feasible(r.t_min));
  EXPECT_FALSE(reach.feasible(r.t_min * LD(0.99)));
  EXPECT_FALSE(reach.feasible((r.t_begin + r.t_end) / 2));
  EXPECT_TRUE(reach.feasible(r.t_end * LD(1.01)));
}

}  // namespace
