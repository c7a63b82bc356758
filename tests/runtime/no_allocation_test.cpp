// Real-time property: Generator::update() and calculate() allocate nothing on the heap, for a
// fixed DOF count (std::array storage) and for a run-time DOF count (storage sized at
// construction), for Type II (no jerk limit), Type IV (finite jerk limits: trees 1A/1B/1C and 2,
// the dual-number solvers) and both families in one Generator, in both replanning modes. A
// counting global operator new sees every allocation of the process.
#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

// Drives the problem to its target twice: continued (Replanning::on_change, the generator's
// default) and recalculated in every cycle; `allocations` counts both runs.
template <std::size_t N>
void run_online(otg::Input<N>& in, otg::Output<N>& out, otg::Generator<N>& gen, long& allocations) {
  const otg::Input<N> start = in;
  const long before = g_allocations.load();
  for (const auto mode : {otg::Replanning::on_change, otg::Replanning::every_cycle}) {
    gen.set_replanning(mode);
    in = start;  // same sizes: no allocation
    int cycles = 0, calculations = 0;
    otg::Result r = otg::Result::working;
    while (r == otg::Result::working && cycles < 100000) {
      r = gen.update(in, out);
      calculations += out.new_calculation;
      out.pass_to_input(in);
      if (cycles == 1000) in.target_position[0] = -in.target_position[0];  // a target switch
      ++cycles;
    }
    EXPECT_EQ(r, otg::Result::finished);
    EXPECT_GT(cycles, 1000);
    EXPECT_EQ(calculations, mode == otg::Replanning::on_change ? 2 : cycles);
  }
  allocations = g_allocations.load() - before;
}

template <class In>
void fill(In& in) {
  for (std::size_t k = 0; k < in.dofs(); ++k) {
    in.current_position[k] = 0.1 * static_cast<double>(k);
    in.current_velocity[k] = k % 2 ? 3.0 : -0.5;  // DOF 1 starts beyond its limit
    in.target_position[k] = 1.0 + static_cast<double>(k);
    in.target_velocity[k] = k % 3 ? 0.2 : 0.0;
    in.max_velocity[k] = 1.0;
    in.max_acceleration[k] = 2.0;
  }
}

TEST(NoAllocation, FixedSizeUpdate) {
  otg::Input<6> in;
  fill(in);
  otg::Output<6> out;
  otg::Generator<6> gen(0.001);
  long allocations = -1;
  run_online(in, out, gen, allocations);
  EXPECT_EQ(allocations, 0);
}

TEST(NoAllocation, DynamicSizeUpdate) {
  otg::Input<0> in(7);
  fill(in);
  otg::Output<0> out(7);
  otg::Generator<0> gen(0.001, 7);
  long allocations = -1;
  run_online(in, out, gen, allocations);
  EXPECT_EQ(allocations, 0);
}

// Type IV: every DOF jerk-limited; odd DOFs start beyond their velocity limit, DOF 2 (and 5)
// beyond its acceleration limit (the brake edges of the trees), the others decelerating or at rest.
template <class In>
void fill_type4(In& in) {
  for (std::size_t k = 0; k < in.dofs(); ++k) {
    const double x = static_cast<double>(k);
    in.current_position[k] = 0.1 * x;
    in.current_velocity[k] = k % 2 ? 1.5 : -0.5;
    in.current_acceleration[k] = k % 3 == 2 ? 2.5 : (k % 3 ? -0.7 : 0.0);
    in.target_position[k] = 1.0 + x;
    in.target_velocity[k] = 0.0;
    in.max_velocity[k] = 1.0 + 0.1 * x;
    in.max_acceleration[k] = 2.0;
    in.max_jerk[k] = 5.0 + x;
  }
}

TEST(NoAllocation, Type4FixedSizeUpdate) {
  otg::Input<6> in;
  fill_type4(in);
  otg::Output<6> out;
  otg::Generator<6> gen(0.001);
  long allocations = -1;
  run_online(in, out, gen, allocations);
  EXPECT_EQ(allocations, 0);
}

TEST(NoAllocation, Type4DynamicSizeUpdate) {
  otg::Input<0> in(7);
  fill_type4(in);
  otg::Output<0> out(7);
  otg::Generator<0> gen(0.001, 7);
  long allocations = -1;
  run_online(in, out, gen, allocations);
  EXPECT_EQ(allocations, 0);
}

TEST(NoAllocation, MixedFamiliesUpdate) {  // even DOFs Type II, odd DOFs Type IV
  otg::Input<6> in;
  fill_type4(in);
  for (std::size_t k = 0; k < 6; k += 2) {
    in.max_jerk[k] = std::numeric_limits<double>::infinity();
    in.current_acceleration[k] = 0.0;
  }
  otg::Output<6> out;
  otg::Generator<6> gen(0.001);
  long allocations = -1;
  run_online(in, out, gen, allocations);
  EXPECT_EQ(allocations, 0);
}

TEST(NoAllocation, Type4Calculate) {  // the offline call, fixed and run-time DOF count
  otg::Input<6> in;
  fill_type4(in);
  otg::Input<0> in7(7);
  fill_type4(in7);
  otg::Trajectory<6> traj;
  otg::Trajectory<0> traj7(7);
  otg::Diagnostic diag;
  const long before = g_allocations.load();
  EXPECT_EQ(otg::calculate(in, traj, diag), otg::Result::finished);
  EXPECT_EQ(otg::calculate(in7, traj7, diag), otg::Result::finished);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, CounterSeesAllocations) {  // the test could fail: the counter works
  const long before = g_allocations.load();
  otg::Input<0> in(3);
  EXPECT_GT(g_allocations.load(), before);
}

}  // namespace
