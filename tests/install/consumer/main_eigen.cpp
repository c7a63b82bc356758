// The same motion as main.cpp through the Eigen API (<otg/eigen.hpp>, target otg::eigen), with
// the DOF count chosen at run time.
#include <cstdio>

#include <Eigen/Core>

#include <otg/eigen.hpp>
#include <otg/otg.hpp>

int main() {
  const std::size_t dofs = 2;
  otg::Generator<0> gen(0.001, dofs);
  otg::Input<0> in(dofs);
  otg::Output<0> out(dofs);
  const Eigen::Vector2d target(1.0, -2.0);
  if (otg::set_current_state(in, Eigen::Vector2d(0.0, 0.5), Eigen::Vector2d(0.0, -0.2)).code !=
          otg::ErrorCode::none ||
      otg::set_target(in, target).code != otg::ErrorCode::none ||
      otg::set_limits(in, Eigen::Vector2d(1.0, 1.5), Eigen::Vector2d(2.0, 1.0)).code !=
          otg::ErrorCode::none)
    return 1;
  otg::Result r = otg::Result::working;
  int cycles = 0;
  Eigen::VectorXd p(dofs);
  while (r == otg::Result::working && cycles < 100000) {
    r = gen.update(in, out);
    p = otg::new_position(out);
    if (otg::set_current_state(in, p, otg::new_velocity(out), otg::new_acceleration(out)).code !=
        otg::ErrorCode::none)
      return 1;
    ++cycles;
  }
  const double error = (p - target).cwiseAbs().maxCoeff();
  std::printf("consumer_eigen: %d cycles, final position error %.3g\n", cycles, error);
  return r == otg::Result::finished && error <= 1e-9 ? 0 : 1;
}
