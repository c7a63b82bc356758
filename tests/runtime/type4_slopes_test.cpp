// The closed forms behind the Type IV solvers (half.hpp, ramp.hpp, pair.hpp) against what they
// replace: the slopes of a half and of a ramp against forward-mode dual numbers (the derivative of
// the very expression that is integrated), the ramp's extrema and the dip against a dense grid,
// the junction family in the vanishing half's peak against the junction family in vj, and the
// monotone cruise family of Step 2 with its closed form (cruise.hpp) and Newton climb. Random inputs with a fixed seed, of the magnitudes of
// ../shared/reference.
//
// Tolerances (relative to 1 + |value|): slopes 1e-9 — both sides are exact to rounding, but the
// dual numbers differentiate sqrt(x^2) and the integration's products, so near a small peak x
// (x ~ 1e-3 amax is drawn) their rounding grows like 1/x; positions 1e-12 — two integrations of
// the same phases in a different order (a few dozen roundings of quantities <= 1e3).
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <otg/type4/cruise.hpp>
#include <otg/type4/pair.hpp>
#include <otg/type4/ramp.hpp>

namespace {

using otg::type4::Dual;
using D = Dual<double>;

struct Draw {
  std::mt19937_64 rng{20261213};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  double vmax = 1, amax = 1, jmax = 1;
  void limits() {
    vmax = uniform(0.1, 12);
    amax = uniform(0.1, 12);
    jmax = uniform(0.1, 12);
  }
};

bool near_rel(double a, double b, double rel) { return std::abs(a - b) <= rel * (1 + std::abs(b)); }

TEST(Type4Slopes, HalfSlopesAreTheDualDerivatives) {
  Draw g;
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    g.limits();
    const double v = g.uniform(-g.vmax, g.vmax), a = g.uniform(-g.amax, g.amax);
    const double vc = g.uniform(-g.vmax, g.vmax);
    const double vtol = otg::type4::half_velocity_tol(g.vmax, g.amax, g.jmax, 0.0);
    const auto h = otg::type4::half(v, a, vc, g.amax, g.jmax, vtol);
    if (h.peak < 1e-3 * g.amax) continue;  // the dual numbers' own rounding grows like 1/x
    const auto hd = otg::type4::half(D(v), D(a), D::variable(vc), D(g.amax), D(g.jmax), vtol);
    const auto s = otg::type4::slope_at_end(h, vc, g.jmax);
    ASSERT_TRUE(near_rel(s.dist, hd.dist.d, 1e-9)) << "v " << v << " a " << a << " vc " << vc;
    ASSERT_TRUE(near_rel(s.time, hd.duration().d, 1e-9)) << "v " << v << " a " << a << " vc " << vc;
    // the same half read from its start: a half from (vc, 0) to v
    const auto h2 = otg::type4::half(vc, 0.0, v, g.amax, g.jmax, vtol);
    if (h2.peak < 1e-3 * g.amax) continue;
    const auto h2d = otg::type4::half(D::variable(vc), D(0.0), D(v), D(g.amax), D(g.jmax), vtol);
    const auto s2 = otg::type4::slope_at_start(h2, vc, g.jmax);
    ASSERT_TRUE(near_rel(s2.dist, h2d.dist.d, 1e-9)) << "vc " << vc << " v " << v;
    ASSERT_TRUE(near_rel(s2.time, h2d.duration().d, 1e-9)) << "vc " << vc << " v " << v;
    ++checked;
  }
  EXPECT_GT(checked, 10000);
}

TEST(Type4Slopes, RampSlopesAreTheDualDerivatives) {
  Draw g;
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    g.limits();
    const double v = g.uniform(-g.vmax, g.vmax), a = g.uniform(-g.amax, g.amax);
    const double vt = g.uniform(-g.vmax, g.vmax), u = a * g.uniform(0, 1);  // u between a and 0
    const auto r = otg::type4::ramp(v, a, u, vt, g.amax, g.jmax);
    if (!r.ok || r.t_end < 1e-3 * g.amax / g.jmax) continue;
    const auto rd = otg::type4::ramp(D(v), D(a), D::variable(u), D(vt), D(g.amax), D(g.jmax));
    const auto s = otg::type4::ramp_slope(v, a, u, vt, g.amax, g.jmax, r);
    ASSERT_TRUE(near_rel(s.dist, rd.dist.d, 1e-9)) << "v " << v << " a " << a << " u " << u << " vt " << vt;
    ASSERT_TRUE(near_rel(s.time, rd.duration().d, 1e-9)) << "v " << v << " a " << a << " u " << u;
    ++checked;
  }
  EXPECT_GT(checked, 5000);
}

// ramp_cuts: every extremum of a ramp's position (and of Step 2's ramp then cruise, X - vt T)
// over [a, 0] lies at one of its points. A dense scan of 4000 steps finds the extrema (a rise then
// a fall, or the reverse, each by more than 1e-13 relative to the scale of the positions) of the
// formulas of ramp() wherever they are real, also where the phases are not all >= 0 (the searches'
// pieces must not straddle an extremum there either: u' = -amax ends the admissible trapezoids
// with one); each must lie within two steps of a cut. A missing or wrong root of the
// closed forms leaves an extremum far from every cut.
TEST(Type4Slopes, RampExtremaAreAtTheCuts) {
  Draw g;
  int extrema = 0, dips = 0;
  for (int i = 0; i < 12000; ++i) {
    g.limits();
    // a beyond amax too (states outside the limits): there u' = -amax lies inside [a', 0]
    const double v = g.uniform(-g.vmax, g.vmax), a = g.uniform(-1.5 * g.amax, 1.5 * g.amax);
    const double vt = g.uniform(-g.vmax, g.vmax);
    for (const bool cruise : {false, true}) {
      double cuts[otg::type4::kRampCuts];
      const int nc = otg::type4::ramp_cuts(v, a, vt, g.amax, g.jmax, cruise, cuts);
      ASSERT_LE(nc, otg::type4::kRampCuts);
      const double m = a < 0 ? 1 : -1;  // cuts are in the frame u' = m u
      const int n = 4000;
      const double step = std::abs(a) / n;
      const double scale = 1e-13 * (1 + (std::abs(v) + std::abs(vt)) * g.amax / g.jmax +
                                    std::pow(g.amax, 3) / (g.jmax * g.jmax));
      auto at = [&](int k, bool& ok) {
        const double u = a * (1 - double(k) / n);
        const auto r = otg::type4::ramp(v, a, u, vt, g.amax, g.jmax);
        ok = r.duration() > 0;  // w^2 >= 0: the formulas of ramp(), also beyond the admissible ramps
        return cruise ? r.dist - vt * r.duration() : r.dist;
      };
      int seen = 0;
      double x[3];
      bool ok[3];
      x[0] = at(0, ok[0]);
      x[1] = at(1, ok[1]);
      for (int k = 2; k <= n; ++k) {
        x[2] = at(k, ok[2]);
        const bool all_ok = ok[0] && ok[1] && ok[2];
        const bool peak = x[1] > x[0] + scale && x[1] > x[2] + scale;
        const bool pit = x[1] < x[0] - scale && x[1] < x[2] - scale;
        if (all_ok && (peak || pit)) {
          const double u1 = m * a * (1 - double(k - 1) / n);
          double nearest = 1e300;
          for (int c = 0; c < nc; ++c) nearest = std::min(nearest, std::abs(cuts[c] - u1));
          ASSERT_LE(nearest, 2 * step) << (cruise ? "cruise " : "") << "v " << v << " a " << a << " vt " << vt
                                       << " amax " << g.amax << " jmax " << g.jmax << " extremum u' " << u1;
          ++extrema;
          ++seen;
        }
        x[0] = x[1], ok[0] = ok[1];
        x[1] = x[2], ok[1] = ok[2];
      }
      dips += seen >= 2;
    }
  }
  // measured: 8214 extrema, 209 scans with two or more
  EXPECT_GT(extrema, 4000);
  EXPECT_GT(dips, 100);
}

// Trees 1B and 1C take a down-first ramp (1B.033, 1C.034: a > 0, vt > o, in the frame where the
// target lies beyond the direct velocity change, p_d = X(a')) as reaching the target at most twice:
// its position has no dip after its farthest point. Down-first ramp positions do have two extrema
// (a dip) about as often as up-first ones, but then no ramp passes beyond the direct change, so
// those states never enter 1B.033's region. Checked on states inside the limits, a often at amax
// (the end of a brake, 1B.001/1B.006); a ramp "passes beyond" by more than 1e-12 relative.
TEST(Type4Slopes, DownFirstRampsWithADipStayShortOfTheDirectChange) {
  Draw g;
  int dips = 0, beyond = 0;
  for (int i = 0; i < 3000000; ++i) {
    g.limits();
    const double v = g.uniform(-g.vmax, g.vmax);
    const double a = g.uniform(0, 1) < 0.3 ? g.amax : g.uniform(0, g.amax);
    const double vt = g.uniform(-g.vmax, g.vmax);
    if (!(vt > v + a * a / (2 * g.jmax))) continue;  // vt > o: down-first ramps exist
    double cuts[otg::type4::kRampCuts];
    const int nc = otg::type4::ramp_cuts(v, a, vt, g.amax, g.jmax, false, cuts);
    auto at = [&](double um) { return otg::type4::ramp(v, a, -um, vt, g.amax, g.jmax); };  // u' = -u
    const double p_d = at(-a).dist;
    double farthest = at(0.0).dist;
    int extrema = 0;
    for (int k = 0; k < nc; ++k) {
      const double u = cuts[k];
      if (!(u > -a && u < 0)) continue;
      const double h = 1e-7 * a;
      const auto r0 = at(u - h), r1 = at(u), r2 = at(u + h);
      if (!(r0.ok && r1.ok && r2.ok)) continue;
      farthest = std::max(farthest, r1.dist);
      const double tol = 1e-14 * (1 + std::abs(r1.dist));
      extrema += (r1.dist > r0.dist + tol && r1.dist > r2.dist + tol) ||
                 (r1.dist < r0.dist - tol && r1.dist < r2.dist - tol);
    }
    const bool passes = farthest > p_d + 1e-12 * (1 + std::abs(p_d));
    beyond += passes;
    if (extrema < 2) continue;
    ++dips;
    ASSERT_FALSE(passes) << "v " << v << " a " << a << " vt " << vt << " amax " << g.amax << " jmax " << g.jmax;
  }
  // measured: 241 dips, 302126 states with a ramp beyond the direct change
  EXPECT_GT(dips, 100);
  EXPECT_GT(beyond, 100000);
}

// The frame of an up-then-down junction: half 1 from (v, a) up to vj >= max(o, vt), half 2 down.
otg::type4::Frame<double> frame(Draw& g) {
  g.limits();
  const double v = g.uniform(-g.vmax, g.vmax), a = g.uniform(-g.amax, g.amax);
  const double vt = g.uniform(-g.vmax, g.vmax);
  return otg::type4::Frame<double>::make(1, v, a, vt, 0.0, g.vmax, g.amax, g.jmax, 1e-12, 1e-12);
}

TEST(Type4Slopes, DipIsTheLowestJunction) {
  Draw g;
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto f = frame(g);
    const double lo = std::max(otg::type4::reach_velocity(f.v, f.a, f.jmax), f.vt), hi = f.vmax;
    if (!(lo < hi)) continue;
    const double dip = otg::type4::dip_junction(f, lo, hi);
    ASSERT_GE(dip, lo);
    ASSERT_LE(dip, hi);
    const double p_dip = otg::type4::pair_dist(f, dip);
    for (int k = 0; k <= 400; ++k) {
      const double vj = lo + (hi - lo) * k / 400;
      ASSERT_LE(p_dip, otg::type4::pair_dist(f, vj) + 1e-12 * (1 + std::abs(p_dip)))
          << "v " << f.v << " a " << f.a << " vt " << f.vt << " dip " << dip << " vj " << vj;
    }
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Type4Slopes, JunctionInTheVanishingPeakIsTheJunctionInVj) {
  using otg::type4::Vanishing;
  Draw g;
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto f = frame(g);
    const double o = otg::type4::reach_velocity(f.v, f.a, f.jmax);
    const Vanishing which = f.vt >= o ? Vanishing::half2 : Vanishing::half1;
    if (which == Vanishing::half1 && f.a > 0) continue;  // half 1 vanishes at o only for a <= 0
    const double end = otg::type4::vanishing_end(f, which);
    if (!(end < f.vmax)) continue;
    // at z = 0 the family is the junction at the end itself
    ASSERT_TRUE(
        near_rel(otg::type4::pair_dist_slope_z(f, which, 0.0).x, otg::type4::pair_dist(f, end), 1e-12));
    const double z = g.uniform(0.05, 1) * std::sqrt(f.jmax * (f.vmax - end));
    const double vj = end + z * z / f.jmax;
    const Dual<double> pz = otg::type4::pair_dist_slope_z(f, which, z);
    const Dual<double> pv = otg::type4::pair_dist_slope(f, vj);
    ASSERT_TRUE(near_rel(pz.x, pv.x, 1e-12)) << "z " << z << " vj " << vj;
    ASSERT_TRUE(near_rel(pz.d, pv.d * 2 * z / f.jmax, 1e-9)) << "z " << z << " vj " << vj;  // dP/dz
    const auto q = otg::type4::pair_at_z(f, which, z);
    ASSERT_TRUE(near_rel(q.h1.duration() + q.h2.duration(), otg::type4::pair_time(f, vj), 1e-12));
    // the junction as its offset from v (what Step 1 solves in): the same family
    const Dual<double> pw = otg::type4::pair_dist_slope_w(f, vj - f.v);
    ASSERT_TRUE(near_rel(pw.x, pv.x, 1e-12)) << "vj " << vj;
    ASSERT_TRUE(near_rel(pw.d, pv.d, 1e-9)) << "vj " << vj;
    ASSERT_TRUE(near_rel(otg::type4::pair_time_w(f, vj - f.v), otg::type4::pair_time(f, vj), 1e-12)) << "vj " << vj;
    ++checked;
  }
  EXPECT_GT(checked, 2000);
}

// Step 2's cruise family X(vj) = P(vj) + vj (t - T(vj)) rises with vj where the cruise time
// t - T(vj) is >= 0 (step2_solvers.hpp: X' = tc + (x1 + x2) / (2 jmax)), for both signs of half 2.
TEST(Type4Slopes, CruiseFamilyRisesWithTheJunction) {
  Draw g;
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto f = frame(g);
    const double t = g.uniform(0.1, 20);
    const double o = otg::type4::reach_velocity(f.v, f.a, f.jmax);
    for (int s2 : {-1, 1}) {
      const double lo = s2 < 0 ? std::max(o, f.vt) : o, hi = s2 < 0 ? f.vmax : std::min(f.vmax, f.vt);
      if (!(lo < hi)) continue;
      double prev = 0;
      bool have = false;
      for (int k = 0; k <= 200; ++k) {
        const double vj = lo + (hi - lo) * k / 200;
        const double tc = t - otg::type4::pair_time(f, vj);
        if (tc < 0) { have = false; continue; }
        const double x = otg::type4::pair_dist(f, vj) + vj * tc;
        if (have) {
          ASSERT_GE(x, prev - 1e-12 * (1 + std::abs(x))) << "s2 " << s2 << " vj " << vj;
        }
        prev = x;
        have = true;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

// The cruise family with halves of opposite signs in closed form (cruise.hpp: X = vj t - Def1 -
// Def2) is the family of the halves (X = P + vj tc, X' from half.hpp's slopes, tc = t - T), on
// every Tri/Trap combination of the halves, and X is concave in vj: the Newton climb of
// rising_root relies on it. Tolerances relative to the magnitudes summed (|vj| t and the halves'
// distances and durations, <= ~1e3 here): both sides integrate the same phases, in a different
// order, to a few dozen roundings (1e-12); the slopes likewise, relative to the terms the halves'
// slope sums (vj / x1 and vj / x2 cancel in it).
TEST(Type4Slopes, CruisePointIsTheHalvesInClosedForm) {
  Draw g;
  int checked[4] = {0, 0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    const auto f = frame(g);
    const double t = g.uniform(0.1, 20);
    const double lo = std::max(otg::type4::reach_velocity(f.v, f.a, f.jmax), f.vt), hi = f.vmax;
    if (!(lo < hi)) continue;
    double prev_slope = 0;
    bool have_prev = false, trap_prev[2] = {false, false};
    for (int k = 0; k <= 20; ++k) {
      const double vj = lo + (hi - lo) * k / 20;
      const auto h1 = otg::type4::half(f.v, f.a, vj, f.amax, f.jmax, 0.0);
      const auto h2 = otg::type4::half(vj, 0.0, f.vt, f.amax, f.jmax, 0.0);
      // at vj = o (half 1 the ramp of a to 0) or vt (half 2 vanishes) a half's sign is rounding,
      // and next to it its peak x = sqrt(x^2) turns a rounding of x^2 into sqrt(1e-16) of time
      if (h1.sign != 1 || h2.sign != -1) continue;
      if (h1.peak < 1e-3 * f.amax || h2.peak < 1e-3 * f.amax) continue;
      const double tc = t - h1.duration() - h2.duration();
      const double x = h1.dist + h2.dist + vj * tc;
      const auto s1 = otg::type4::slope_at_end(h1, vj, f.jmax);
      const auto s2 = otg::type4::slope_at_start(h2, vj, f.jmax);
      const double slope = s1.dist + s2.dist + tc - vj * (s1.time + s2.time);
      const auto c = otg::type4::cruise_point(f.v, f.a, f.vt, f.amax, f.jmax, h1.trap, h2.trap, t, vj);
      const double scale = 1 + std::abs(vj) * (t + h1.duration() + h2.duration()) + std::abs(h1.dist) +
                           std::abs(h2.dist);
      ASSERT_NEAR(c.x, x, 1e-12 * scale) << "vj " << vj << " trap " << h1.trap << h2.trap;
      // the halves' slope sums terms like vj / x that cancel (large next to a small peak x)
      const double slope_scale = 1 + std::abs(s1.dist) + std::abs(s2.dist) + std::abs(tc) +
                                 std::abs(vj) * (std::abs(s1.time) + std::abs(s2.time));
      ASSERT_NEAR(c.slope, slope, 1e-12 * slope_scale) << "vj " << vj;
      ASSERT_NEAR(c.tc, tc, 1e-12 * (1 + t)) << "vj " << vj;
      // concave: the slope falls along the grid (within the slopes' rounding)
      if (have_prev && trap_prev[0] == h1.trap && trap_prev[1] == h2.trap) {
        ASSERT_LE(c.slope, prev_slope + 1e-9 * (1 + std::abs(prev_slope))) << "vj " << vj;
      }
      prev_slope = c.slope;
      have_prev = true;
      trap_prev[0] = h1.trap;
      trap_prev[1] = h2.trap;
      ++checked[h1.trap * 2 + h2.trap];
    }
  }
  for (int n : checked) EXPECT_GT(n, 2000);
}

// rising_root finds the junction of the closed form where X = d on every admissible target:
// targets drawn between X(lo) and X at the end of the admissible piece of one shape's bracket;
// the root has X within rounding of d (1e-12 of the magnitudes, as above), tc >= 0 within the
// loose tolerance, and lies where bisection of the same function puts it (1e-9 of the bracket:
// X' can be as small as ~1e-3 there, so a residual of 1e-12 moves the root by 1e-9).
TEST(Type4Slopes, RisingRootClimbsToTheCruiseJunction) {
  Draw g;
  int found = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto f = frame(g);
    const double t = g.uniform(0.1, 20);
    const double o = otg::type4::reach_velocity(f.v, f.a, f.jmax);
    // one shape's bracket, as solve_cruise_family cuts it: half 1 a Tri below v_trap1, half 2 a
    // Tri below vt + amax^2 / jmax
    const double v_trap1 = f.v + (f.amax * f.amax - f.a * f.a / 2) / f.jmax;
    const double v_trap2 = f.vt + f.amax * f.amax / f.jmax;
    const bool trap1 = g.uniform(0, 1) < 0.5, trap2 = g.uniform(0, 1) < 0.5;
    double lo = std::max(o, f.vt), hi = f.vmax;
    if (trap1) lo = std::max(lo, v_trap1); else hi = std::min(hi, v_trap1);
    if (trap2) lo = std::max(lo, v_trap2); else hi = std::min(hi, v_trap2);
    if (!(lo < hi)) continue;
    auto point = [&](double vj) {
      return otg::type4::cruise_point(f.v, f.a, f.vt, f.amax, f.jmax, trap1, trap2, t, vj);
    };
    if (point(lo).tc < 0) continue;
    // the admissible end: tc = 0 (T rises), by bisection
    double a = lo, b = hi;
    if (point(hi).tc < 0) {
      for (int k = 0; k < 200; ++k) {
        const double m = a + (b - a) / 2;
        (point(m).tc >= 0 ? a : b) = m;
      }
    } else {
      a = hi;
    }
    const double end = a;
    const double x_lo = point(lo).x, x_end = point(end).x;
    if (!(x_end > x_lo)) continue;
    const double d = x_lo + (x_end - x_lo) * g.uniform(0.001, 0.999);
    double r = 0;
    ASSERT_TRUE(otg::type4::rising_root(point, lo, hi, d, 1e-12, r)) << "lo " << lo << " end " << end;
    const double scale = 1 + std::abs(r) * t + std::abs(d);
    EXPECT_NEAR(point(r).x, d, 1e-12 * scale) << "r " << r;
    EXPECT_GE(point(r).tc, -1e-9 * (1 + t));
    double p = lo, q = end;
    for (int k = 0; k < 200; ++k) {
      const double m = p + (q - p) / 2;
      (point(m).x < d ? p : q) = m;
    }
    EXPECT_NEAR(r, p, 1e-9 * (1 + hi - lo)) << "d " << d;
    ++found;
  }
  EXPECT_GT(found, 3000);
}

}  // namespace
