// API behaviour: validation with explicit codes, the selection vector, the dynamic-size variant,
// the out-of-limit convention, and the same generated trees instantiated for cpp_bin_float_50.
#include <cmath>
#include <limits>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <gtest/gtest.h>

#include <otg/otg.hpp>

namespace {

otg::Input<0> one_dof() {
  otg::Input<0> in(1);
  in.target_position[0] = 1;
  in.max_velocity[0] = 1;
  in.max_acceleration[0] = 1;
  return in;
}

otg::Diagnostic diagnose(const otg::Input<0>& in, otg::Result expected) {
  otg::Trajectory<0> tr(in.dofs());
  otg::Diagnostic d;
  EXPECT_EQ(otg::calculate(in, tr, d), expected);
  return d;
}

TEST(Validation, ExplicitCodesNameDofAndField) {
  auto in = one_dof();
  in.target_velocity[0] = 2;
  auto d = diagnose(in, otg::Result::error_invalid_input);
  EXPECT_EQ(d.code, otg::ErrorCode::target_velocity_exceeds_limit);
  EXPECT_EQ(d.dof, 0);
  EXPECT_STREQ(d.field, "target_velocity");

  in = one_dof();
  in.max_acceleration[0] = 0;
  d = diagnose(in, otg::Result::error_invalid_input);
  EXPECT_EQ(d.code, otg::ErrorCode::non_positive_limit);
  EXPECT_STREQ(d.field, "max_acceleration");

  in = one_dof();
  in.current_velocity[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(diagnose(in, otg::Result::error_invalid_input).code, otg::ErrorCode::not_finite);

  in = one_dof();
  in.target_position[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(diagnose(in, otg::Result::error_invalid_input).code, otg::ErrorCode::not_finite);

  in = one_dof();
  in.target_position[0] = 1e300;
  EXPECT_EQ(diagnose(in, otg::Result::error_invalid_input).code, otg::ErrorCode::out_of_range);

  in = one_dof();
  in.target_position[0] = 1e6;
  in.max_velocity[0] = 1e-6;  // 1e12 s: beyond the supported duration
  d = diagnose(in, otg::Result::error_invalid_input);
  EXPECT_EQ(d.code, otg::ErrorCode::out_of_range);
  EXPECT_STREQ(d.field, "duration");

  in = one_dof();
  in.max_jerk[0] = -1;
  EXPECT_EQ(diagnose(in, otg::Result::error_invalid_input).code, otg::ErrorCode::non_positive_limit);

  in = one_dof();
  in.max_jerk[0] = 5;  // a finite jerk limit: Type IV, planned
  EXPECT_EQ(diagnose(in, otg::Result::finished).code, otg::ErrorCode::none);

  // the jerk limit's supported range is [1e-8, 1e8], as for the other limits
  for (const double j : {1e-9, 2e8, 1e300}) {
    in = one_dof();
    in.max_jerk[0] = j;
    d = diagnose(in, otg::Result::error_invalid_input);
    EXPECT_EQ(d.code, otg::ErrorCode::out_of_range) << j;
    EXPECT_EQ(d.dof, 0) << j;
    EXPECT_STREQ(d.field, "max_jerk") << j;
  }
  for (const double j : {1e-8, 1e8}) {  // the ends are accepted
    in = one_dof();
    in.max_jerk[0] = j;
    EXPECT_EQ(diagnose(in, otg::Result::finished).code, otg::ErrorCode::none) << j;
  }

  in = one_dof();
  in.max_velocity.push_back(3);
  EXPECT_EQ(diagnose(in, otg::Result::error_invalid_input).code, otg::ErrorCode::wrong_dof_count);
}

TEST(Selection, DisabledDofIsKeptAndIgnored) {
  otg::Input<0> in(2);
  in.target_position = {1, std::numeric_limits<double>::quiet_NaN()};  // ignored: not selected
  in.max_velocity = {1, 0};
  in.max_acceleration = {1, 0};
  in.current_position[1] = 7;
  in.current_velocity[1] = 0.5;
  in.enabled = {true, false};
  otg::Generator<0> gen(0.001, 2);
  otg::Output<0> out(2);
  ASSERT_EQ(gen.update(in, out), otg::Result::working);
  EXPECT_EQ(out.new_position[1], 7);
  EXPECT_EQ(out.new_velocity[1], 0.5);
  EXPECT_NEAR(gen.trajectory().duration, 2.0, 1e-12);  // DOF 0 alone: PosNeg, 2 sqrt(1)
}

// Convention for |v| > vmax: decelerate with full acceleration to the limit, then plan.
TEST(OutOfLimits, VelocityIsBroughtBackWithFullAcceleration) {
  auto in = one_dof();
  in.current_velocity[0] = 3;  // vmax = 1
  in.target_position[0] = 100;
  otg::Trajectory<0> tr(1);
  otg::Diagnostic d;
  ASSERT_EQ(otg::calculate(in, tr, d), otg::Result::finished);
  const auto& seg = tr.dof[0].segments[0];
  EXPECT_EQ(seg.a, -1.0);
  EXPECT_EQ(seg.v, 3.0);
  const auto s = tr.at(0, 2.0);  // limit reached after (3 - 1) / 1 = 2 s
  EXPECT_NEAR(s.v, 1.0, 1e-12);
  EXPECT_NEAR(s.p, 4.0, 1e-12);
  // then cruise at vmax to the target: 96 m at 1 m/s, braking 0.5 m in the last second
  EXPECT_NEAR(tr.duration, 2 + 95.5 + 1, 1e-9);
}

TEST(Precision, SameTreesInCppBinFloat50) {
  using Big = boost::multiprecision::cpp_bin_float_50;
  otg::DofProblem<Big> q{Big(50), Big(80), Big(0), Big(300), Big(70), Big(1000), Big(20),
                         std::numeric_limits<Big>::infinity()};
  const auto r = otg::type2::step1(q);
  ASSERT_EQ(r.status, otg::Status::ok);
  using boost::multiprecision::sqrt;
  EXPECT_LT(abs(r.t_min - (2 * sqrt(Big(10650)) - 150) / 20), Big(1e-40));
  EXPECT_LT(abs(r.t_begin - (150 - 2 * sqrt(Big(650))) / 20), Big(1e-40));
  EXPECT_LT(abs(r.t_end - (150 + 2 * sqrt(Big(650))) / 20), Big(1e-40));
  otg::DofTrajectory<Big> tr;
  otg::gen::type2::Profile prof{};
  ASSERT_EQ(otg::type2::step2(q, Big(7), tr, prof), otg::Status::no_solution);  // inside
  ASSERT_EQ(otg::type2::step2(q, Big(12), tr, prof), otg::Status::ok);
  const auto end = tr.segments[static_cast<std::size_t>(tr.count - 1)].at(Big(12));
  EXPECT_LT(abs(end.p - 300), Big(1e-40));
  EXPECT_LT(abs(end.v - 70), Big(1e-40));
}

}  // namespace
