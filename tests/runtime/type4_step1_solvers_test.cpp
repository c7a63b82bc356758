// Type IV Step 1 solvers (runtime/include/otg/type4/step1_solvers.hpp): a leaf's profile means
// what its name says. The cruise profiles <s1><X>Zero<s2><Y> solve only where the halves at vmax
// have the named shapes (Tri: the peak stays below amax; Trap: it reaches amax and holds), as
// the junction and ramp profiles solve only in their shape's bracket; on a threshold (within the
// velocity precision) both names are the one profile whose hold is 0 and give the same time.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <otg/generated/type4/profiles.hpp>
#include <otg/type4/context.hpp>
#include <otg/type4/shape.hpp>
#include <otg/type4/step1_solvers.hpp>

namespace {

namespace gen = otg::gen::type4;
using otg::type4::Context;

// Which of the four up-first cruise profiles solve from rest at 0 to rest at 100 (vmax 1), and
// their time; a profile that does not solve has time NaN.
struct Solved {
  std::string names;
  double time = std::nan("");
};

Solved cruise_profiles(double amax, double jmax) {
  const otg::DofProblem<double> q{0.0, 0.0, 0.0, 100.0, 0.0, 1.0, amax, jmax};
  const auto c = Context<double>::from(q);
  Solved r;
  for (int k = 0; k < gen::kProfileCount; ++k) {
    const auto prof = static_cast<gen::Profile>(k);
    const auto sh = otg::type4::shape_of(prof);
    if (!sh.valid || !sh.zero || sh.ramp || sh.s1 != 1 || sh.s2 != -1 || sh.dip || sh.end_zero) continue;
    double t = 0;
    if (!otg::type4::solve_time(prof, c, -std::numeric_limits<double>::infinity(), t)) continue;
    if (!r.names.empty()) r.names += " ";
    r.names += gen::profile_name(prof);
    if (std::isnan(r.time)) r.time = t;
    EXPECT_NEAR(t, r.time, 1e-12 * t) << gen::profile_name(prof);
  }
  return r;
}

TEST(Type4Step1Solvers, ACruiseProfileSolvesOnlyWithItsNamedShapes) {
  // amax^2 / jmax = 0.25 < vmax: both halves reach amax (trapezoids); the time is
  // 2 (amax / jmax + vmax / amax) - ... : d / vmax + vmax / amax + amax / jmax
  const Solved trap = cruise_profiles(0.5, 1.0);
  EXPECT_EQ(trap.names, "PosTrapZeroNegTrap");
  EXPECT_NEAR(trap.time, 100.0 / 1.0 + 1.0 / 0.5 + 0.5 / 1.0, 1e-12);
  // amax^2 / jmax = 4 > vmax: both halves are triangles of peak sqrt(jmax vmax) = 1: the time is
  // d / vmax + 2 sqrt(vmax / jmax)
  const Solved tri = cruise_profiles(2.0, 1.0);
  EXPECT_EQ(tri.names, "PosTriZeroNegTri");
  EXPECT_NEAR(tri.time, 100.0 + 2.0, 1e-12);
}

TEST(Type4Step1Solvers, OnATrapezoidThresholdBothNamesAreOneProfile) {
  // amax^2 / jmax = vmax: the peak reaches amax exactly with a hold of 0
  const Solved both = cruise_profiles(1.0, 1.0);
  EXPECT_EQ(both.names, "PosTriZeroNegTri PosTriZeroNegTrap PosTrapZeroNegTri PosTrapZeroNegTrap");
  EXPECT_NEAR(both.time, 100.0 + 2.0, 1e-12);
}

}  // namespace
