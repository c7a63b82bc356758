// The container adapters (<otg/adapters.hpp>) and the Eigen support (<otg/eigen.hpp>): filling
// an Input and reading an Output with fixed (N > 0) and run-time (N = 0) DOF counts, from
// std::array, std::vector, std::span and Eigen vectors; size mismatches are reported and leave
// the input unchanged (or do not compile when both sizes are known at compile time); a full
// online run through the Eigen API reaches the target.
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <otg/adapters.hpp>
#include <otg/eigen.hpp>
#include <otg/otg.hpp>

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <class In, class R>
concept CanSetTarget = requires(In& in, const R& r) { otg::set_target(in, r); };
template <class Out>
concept CanViewTemporary = requires { otg::new_position(std::declval<Out>()); };
template <class Out, class R>
concept CanGetNewState = requires(const Out& out, R& r) { otg::get_new_state(out, r); };

// Sizes known at compile time must match N; run-time sizes are checked at run time.
static_assert(CanSetTarget<otg::Input<3>, Eigen::Vector3d>);
static_assert(!CanSetTarget<otg::Input<3>, Eigen::Vector2d>);
static_assert(CanSetTarget<otg::Input<3>, Eigen::VectorXd>);
static_assert(CanSetTarget<otg::Input<3>, std::array<double, 3>>);
static_assert(!CanSetTarget<otg::Input<3>, std::array<double, 4>>);
static_assert(!CanSetTarget<otg::Input<3>, std::span<const double, 2>>);
static_assert(CanSetTarget<otg::Input<0>, std::array<double, 4>>);
static_assert(CanSetTarget<otg::Input<0>, Eigen::Vector4d>);
static_assert(CanSetTarget<otg::Input<2>, Eigen::RowVector2d>);
static_assert(!CanSetTarget<otg::Input<0>, Eigen::MatrixXd>);  // not a vector
static_assert(!CanSetTarget<otg::Input<2>, int>);
static_assert(!CanGetNewState<otg::Output<2>, const std::vector<double>>);  // not writable
static_assert(!CanGetNewState<otg::Output<2>, Eigen::Vector3d>);
static_assert(CanGetNewState<otg::Output<2>, Eigen::Vector2d>);
static_assert(!CanViewTemporary<otg::Output<2>>);  // the map would dangle
static_assert(std::is_same_v<otg::EigenVector<3>, Eigen::Vector3d>);
static_assert(std::is_same_v<otg::EigenVector<0>, Eigen::VectorXd>);
static_assert(std::is_same_v<decltype(otg::new_position(std::declval<const otg::Output<2>&>())),
                             Eigen::Map<const Eigen::Vector2d>>);

using Values = std::vector<double>;

template <std::size_t N>
void expect_input(const otg::Input<N>& in, const Values& p, const Values& v, const Values& a,
                  const Values& pt, const Values& vt, const Values& vmax, const Values& amax,
                  const Values& jmax) {
  ASSERT_EQ(in.dofs(), p.size());
  for (std::size_t k = 0; k < in.dofs(); ++k) {
    EXPECT_EQ(in.current_position[k], p[k]) << k;
    EXPECT_EQ(in.current_velocity[k], v[k]) << k;
    EXPECT_EQ(in.current_acceleration[k], a[k]) << k;
    EXPECT_EQ(in.target_position[k], pt[k]) << k;
    EXPECT_EQ(in.target_velocity[k], vt[k]) << k;
    EXPECT_EQ(in.max_velocity[k], vmax[k]) << k;
    EXPECT_EQ(in.max_acceleration[k], amax[k]) << k;
    EXPECT_EQ(in.max_jerk[k], jmax[k]) << k;
  }
}

void expect_wrong_size(const otg::Diagnostic& d, const char* field) {
  EXPECT_EQ(d.code, otg::ErrorCode::wrong_dof_count);
  EXPECT_EQ(d.dof, -1);
  EXPECT_STREQ(d.field, field);
}

bool ok(const otg::Diagnostic& d) { return d.code == otg::ErrorCode::none; }

TEST(StdAdapters, FixedSizeFromArraysVectorsAndSpans) {
  otg::Input<2> in;
  const std::array<double, 2> p{1, 2};
  const std::vector<double> v{3, 4};
  const double a_raw[] = {5, 6};
  EXPECT_TRUE(ok(otg::set_current_state(in, p, v, std::span<const double, 2>(a_raw))));
  EXPECT_TRUE(
      ok(otg::set_target(in, std::vector<double>{7, 8}, std::array<float, 2>{0.5f, -0.5f})));
  EXPECT_TRUE(ok(otg::set_limits(in, std::vector<double>{9, 10}, std::array<double, 2>{11, 12},
                                 std::vector<double>{13, 14})));
  expect_input(in, {1, 2}, {3, 4}, {5, 6}, {7, 8}, {0.5, -0.5}, {9, 10}, {11, 12}, {13, 14});

  // Shorter forms zero the omitted derivatives and remove the jerk limit.
  EXPECT_TRUE(ok(otg::set_current_state(in, v)));
  EXPECT_TRUE(ok(otg::set_target(in, p)));
  EXPECT_TRUE(ok(otg::set_limits(in, p, v)));
  expect_input(in, {3, 4}, {0, 0}, {0, 0}, {1, 2}, {0, 0}, {1, 2}, {3, 4}, {kInf, kInf});
  EXPECT_TRUE(ok(otg::set_current_state(in, p, v)));
  expect_input(in, {1, 2}, {3, 4}, {0, 0}, {1, 2}, {0, 0}, {1, 2}, {3, 4}, {kInf, kInf});

  EXPECT_TRUE(ok(otg::set_enabled(in, std::vector<bool>{true, false})));
  EXPECT_TRUE(in.enabled[0]);
  EXPECT_FALSE(in.enabled[1]);
}

TEST(StdAdapters, DynamicSizeFromVectorsAndArrays) {
  otg::Input<0> in(3);
  EXPECT_TRUE(ok(otg::set_current_state(in, std::vector<double>{1, 2, 3},
                                        std::array<double, 3>{4, 5, 6},
                                        std::vector<double>{7, 8, 9})));
  EXPECT_TRUE(ok(otg::set_target(in, std::array<double, 3>{10, 11, 12})));
  EXPECT_TRUE(ok(otg::set_limits(in, std::vector<double>{1, 1, 1}, std::vector<double>{2, 2, 2})));
  expect_input(in, {1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}, {0, 0, 0}, {1, 1, 1},
               {2, 2, 2}, {kInf, kInf, kInf});
}

TEST(StdAdapters, SizeMismatchIsReportedAndChangesNothing) {
  otg::Input<0> in(2);
  const std::vector<double> two{1, 2}, three{1, 2, 3};
  ASSERT_TRUE(ok(otg::set_current_state(in, two, two, two)));
  ASSERT_TRUE(ok(otg::set_target(in, two, two)));
  ASSERT_TRUE(ok(otg::set_limits(in, two, two, two)));

  expect_wrong_size(otg::set_current_state(in, three), "current_position");
  expect_wrong_size(otg::set_current_state(in, two, three), "current_velocity");
  expect_wrong_size(otg::set_current_state(in, two, two, three), "current_acceleration");
  expect_wrong_size(otg::set_target(in, std::vector<double>{}), "target_position");
  expect_wrong_size(otg::set_target(in, two, three), "target_velocity");
  expect_wrong_size(otg::set_limits(in, three, two), "max_velocity");
  expect_wrong_size(otg::set_limits(in, two, three), "max_acceleration");
  expect_wrong_size(otg::set_limits(in, two, two, three), "max_jerk");
  expect_wrong_size(otg::set_enabled(in, std::vector<bool>{true}), "enabled");
  // In particular the valid first arguments were not written either.
  expect_input(in, {1, 2}, {1, 2}, {1, 2}, {1, 2}, {1, 2}, {1, 2}, {1, 2}, {1, 2});
  EXPECT_EQ(in.dofs(), 2u);  // an Input<0> is never resized

  otg::Input<2> fixed;  // a fixed-size input with a run-time-sized source
  expect_wrong_size(otg::set_target(fixed, three), "target_position");
  EXPECT_EQ(fixed.target_position[0], 0.0);

  otg::Output<0> out(2);
  out.new_position = {1, 2};
  std::vector<double> p(3), v(2), a(2);
  expect_wrong_size(otg::get_new_state(out, p, v, a), "new_position");
  p.resize(2);
  a.resize(1);
  expect_wrong_size(otg::get_new_state(out, p, v, a), "new_acceleration");
  EXPECT_EQ(p[0], 0.0);  // unchanged
}

TEST(StdAdapters, NewStateIntoContainersAndSpans) {
  otg::Output<2> out;
  out.new_position = {1, 2};
  out.new_velocity = {3, 4};
  out.new_acceleration = {5, 6};
  std::array<double, 2> p{};
  std::vector<double> v(2);
  double a[2] = {};
  ASSERT_TRUE(ok(otg::get_new_state(out, p, v, std::span<double, 2>(a))));
  EXPECT_EQ(p, (std::array<double, 2>{1, 2}));
  EXPECT_EQ(v, (std::vector<double>{3, 4}));
  EXPECT_EQ(a[0], 5);
  EXPECT_EQ(a[1], 6);
  std::vector<double> q(2);
  ASSERT_TRUE(ok(otg::get_new_state(out, q)));
  EXPECT_EQ(q, (std::vector<double>{1, 2}));
}

TEST(EigenAdapters, FixedSize) {
  otg::Input<3> in;
  const Eigen::Vector3d p(1, 2, 3), v(4, 5, 6);
  ASSERT_TRUE(ok(otg::set_current_state(in, p, v, Eigen::Vector3d::Zero())));
  ASSERT_TRUE(ok(otg::set_target(in, p + v, Eigen::Vector3d::Constant(0.5))));
  ASSERT_TRUE(ok(otg::set_limits(in, 2 * v, v.cwiseAbs(), Eigen::Vector3d::Constant(kInf))));
  expect_input(in, {1, 2, 3}, {4, 5, 6}, {0, 0, 0}, {5, 7, 9}, {0.5, 0.5, 0.5}, {8, 10, 12},
               {4, 5, 6}, {kInf, kInf, kInf});
  // Blocks of a larger vector, and run-time-sized Eigen vectors for a fixed N.
  Eigen::Matrix<double, 6, 1> big;
  big << 1, 2, 3, 4, 5, 6;
  ASSERT_TRUE(ok(otg::set_target(in, big.tail<3>())));
  EXPECT_EQ(in.target_position[0], 4);
  EXPECT_EQ(in.target_velocity[0], 0);
  expect_wrong_size(otg::set_target(in, Eigen::VectorXd::Ones(2)), "target_position");
  EXPECT_EQ(in.target_position[0], 4);

  otg::Output<3> out;
  out.new_position = {1, 2, 3};
  out.new_velocity = {4, 5, 6};
  out.new_acceleration = {7, 8, 9};
  const Eigen::Vector3d np = otg::new_position(out);
  EXPECT_EQ(np, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(otg::new_velocity(out), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(otg::new_acceleration(out), Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(otg::new_position(out).data(), out.new_position.data());  // a view, no copy
  Eigen::Vector3d q, w;
  ASSERT_TRUE(ok(otg::get_new_state(out, q, w)));
  EXPECT_EQ(w, Eigen::Vector3d(4, 5, 6));
  Eigen::Matrix<double, 6, 1> state;
  ASSERT_TRUE(ok(otg::get_new_state(out, state.head<3>(), state.tail<3>())));
  EXPECT_EQ(state.tail<3>(), Eigen::Vector3d(4, 5, 6));

  // as_eigen writes through.
  otg::as_eigen(in.max_velocity) = Eigen::Vector3d(1, 1, 1);
  EXPECT_EQ(in.max_velocity[2], 1);
}

TEST(EigenAdapters, DynamicSize) {
  otg::Input<0> in(4);
  Eigen::VectorXd p = Eigen::VectorXd::LinSpaced(4, 1, 4);
  ASSERT_TRUE(ok(otg::set_current_state(in, p)));
  ASSERT_TRUE(ok(otg::set_target(in, -p)));
  ASSERT_TRUE(ok(otg::set_limits(in, Eigen::VectorXd::Ones(4), Eigen::Vector4d(1, 2, 3, 4))));
  expect_input(in, {1, 2, 3, 4}, {0, 0, 0, 0}, {0, 0, 0, 0}, {-1, -2, -3, -4}, {0, 0, 0, 0},
               {1, 1, 1, 1}, {1, 2, 3, 4}, {kInf, kInf, kInf, kInf});
  ASSERT_TRUE(ok(otg::set_enabled(in, Eigen::Matrix<bool, 4, 1>(true, false, true, true))));
  EXPECT_FALSE(in.enabled[1]);

  expect_wrong_size(otg::set_current_state(in, Eigen::VectorXd::Zero(5)), "current_position");
  expect_wrong_size(otg::set_limits(in, Eigen::VectorXd::Ones(4), Eigen::Vector3d::Ones()),
                    "max_acceleration");
  expect_wrong_size(otg::set_target(in, Eigen::VectorXd()), "target_position");
  EXPECT_EQ(in.target_position[3], -4);

  otg::Output<0> out(4);
  out.new_velocity = {1, 2, 3, 4};
  const auto nv = otg::new_velocity(out);
  static_assert(
      std::is_same_v<std::remove_const_t<decltype(nv)>, Eigen::Map<const Eigen::VectorXd>>);
  EXPECT_EQ(nv.size(), 4);
  EXPECT_EQ(nv, p);
  Eigen::VectorXd q;  // size 0: not resized, reported
  expect_wrong_size(otg::get_new_state(out, q), "new_position");
  q.resize(4);
  ASSERT_TRUE(ok(otg::get_new_state(out, q)));
}

// A full online run (paper Fig. 3) through the Eigen API, fixed and run-time DOF count.
template <std::size_t N>
void online_run_through_eigen() {
  constexpr double cycle = 0.001;
  const std::size_t dofs = 3;
  otg::Generator<N> gen(cycle, dofs);
  otg::Input<N> in(dofs);
  otg::Output<N> out(dofs);
  using Vec = otg::EigenVector<N>;
  Vec p0(dofs), v0(dofs), target(dofs), vmax(dofs), amax(dofs);
  p0 << 0, 1, -0.5;
  v0 << 0.2, -0.3, 0;
  target << 1, -2, 0.25;
  vmax << 1, 1.5, 0.5;
  amax << 2, 1, 3;
  ASSERT_TRUE(ok(otg::set_current_state(in, p0, v0)));
  ASSERT_TRUE(ok(otg::set_target(in, target)));
  ASSERT_TRUE(ok(otg::set_limits(in, vmax, amax)));

  Vec p(dofs), v(dofs), a(dofs);
  otg::Result r = otg::Result::working;
  int cycles = 0;
  double t_sync = 0;
  while (r == otg::Result::working && cycles < 100000) {
    r = gen.update(in, out);
    ASSERT_TRUE(r == otg::Result::working || r == otg::Result::finished)
        << static_cast<int>(r) << " " << gen.diagnostic().field;
    if (cycles == 0) t_sync = out.duration;
    ++cycles;
    // the application reads the new state as Eigen vectors and feeds it back
    p = otg::new_position(out);
    v = otg::new_velocity(out);
    a = otg::new_acceleration(out);
    EXPECT_TRUE((v.cwiseAbs().array() <= vmax.array() * (1 + 1e-12)).all()) << cycles;
    EXPECT_TRUE((a.cwiseAbs().array() <= amax.array()).all()) << cycles;
    ASSERT_TRUE(ok(otg::set_current_state(in, p, v, a)));
  }
  ASSERT_EQ(r, otg::Result::finished);
  EXPECT_GT(t_sync, 1.0);
  EXPECT_EQ(cycles, static_cast<int>(std::ceil(t_sync / cycle - 1e-9)));
  EXPECT_LT((p - target).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(v.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(EigenAdapters, OnlineRunFixedSize) { online_run_through_eigen<3>(); }
TEST(EigenAdapters, OnlineRunDynamicSize) { online_run_through_eigen<0>(); }

}  // namespace
