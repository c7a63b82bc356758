// otg::synchronize (sync.hpp, paper Sec. V-A.3, Fig. 7): t_sync is the smallest time >= every
// enabled DOF's t_min that lies in no inoperative interval, where a time past a t_begin by no more
// than the two time precisions involved (that DOF's and that of the DOF whose t_min or t_end the
// time is) counts as t_begin.
#include <array>

#include <gtest/gtest.h>

#include <otg/sync.hpp>

namespace {

using Timing = otg::DofTiming<double>;

Timing dof(double t_min, double precision) { return {true, t_min, false, 0, 0, precision}; }
Timing dof(double t_min, double t_begin, double t_end, double precision) {
  return {true, t_min, true, t_begin, t_end, precision};
}

template <std::size_t N>
otg::SyncTime<double> sync(const std::array<Timing, N>& d) {
  return otg::synchronize<double>(N, [&](std::size_t k) -> const Timing& { return d[k]; });
}

TEST(Synchronize, LargestTminOutsideEveryInterval) {
  const auto s = sync(std::array{dof(1.0, 1e-12), dof(2.0, 2e-12), dof(0.5, 3e-12)});
  EXPECT_EQ(s.t, 2.0);
  EXPECT_EQ(s.precision, 2e-12);  // the DOF whose t_min t_sync is
  // a disabled DOF counts for nothing
  std::array d{dof(1.0, 1e-12), dof(2.0, 2e-12)};
  d[1].enabled = false;
  EXPECT_EQ(sync(d).t, 1.0);
  EXPECT_EQ(sync(std::array<Timing, 0>{}).t, 0.0);
}

TEST(Synchronize, MovesToTheEndOfEveryIntervalItFallsIn) {
  // t_min 2 lies in DOF 0's (1, 3); 3 lies in DOF 2's (2.5, 4): t_sync 4, set by DOF 2's t_end
  const auto s = sync(std::array{dof(0.5, 1.0, 3.0, 1e-12), dof(2.0, 2e-12), dof(0.1, 2.5, 4.0, 5e-12)});
  EXPECT_EQ(s.t, 4.0);
  EXPECT_EQ(s.precision, 5e-12);
  // a time at an interval's end or begin is outside it (the interval is open)
  EXPECT_EQ(sync(std::array{dof(0.5, 1.0, 3.0, 1e-12), dof(3.0, 2e-12)}).t, 3.0);
  EXPECT_EQ(sync(std::array{dof(0.5, 2.0, 3.0, 1e-12), dof(2.0, 2e-12)}).t, 2.0);
}

TEST(Synchronize, TminPastAtBeginByBothPrecisionsIsTheBegin) {
  // the online case of type4_online_property_test (problem 872 of the 1000-problem run): DOF 1's
  // interval opens at the instant of DOF 2's t_min, computed 6.9e-12 s early, while DOF 2's t_min
  // is 2.8e-11 s late; 3.5e-11 s apart, more than DOF 1's own precision 2.08e-11 s
  const double at = 1.0075;
  const auto s = sync(std::array{dof(0.9, at + 1e-13, 19.03, 2e-11), dof(0.8, at - 6.9e-12, 4.68, 2.08e-11),
                                 dof(at + 2.8e-11, 1.5e-11)});
  EXPECT_EQ(s.t, at + 2.8e-11);
  // beyond both precisions it is inside: DOF 1 moves it to 4.68, then nothing contains it
  const auto later = sync(std::array{dof(0.8, at - 6.9e-12, 4.68, 2.08e-11), dof(at + 2.8e-11, 0.5e-11)});
  EXPECT_EQ(later.t, 4.68);
  EXPECT_EQ(later.precision, 2.08e-11);
}

}  // namespace
