// Plans a 2-DOF Type II motion with otg::Generator, runs it to the end with the outputs fed
// back and exits 0 only if the final position equals the target within 1e-9.
#include <cmath>
#include <cstdio>

#include <otg/otg.hpp>

int main() {
  otg::Generator<2> gen(0.001);
  otg::Input<2> in;
  in.current_position = {0.0, 0.5};
  in.current_velocity = {0.0, -0.2};
  in.target_position = {1.0, -2.0};
  in.target_velocity = {0.0, 0.0};
  in.max_velocity = {1.0, 1.5};
  in.max_acceleration = {2.0, 1.0};
  otg::Output<2> out;
  otg::Result r = otg::Result::working;
  int cycles = 0;
  while (r == otg::Result::working && cycles < 100000) {
    r = gen.update(in, out);
    out.pass_to_input(in);
    ++cycles;
  }
  if (r != otg::Result::finished) {
    std::printf("consumer: result %d, field '%s'\n", static_cast<int>(r), gen.diagnostic().field);
    return 1;
  }
  const double e0 = std::fabs(out.new_position[0] - 1.0);
  const double e1 = std::fabs(out.new_position[1] + 2.0);
  std::printf("consumer: %d cycles, final position (%.12g, %.12g)\n", cycles, out.new_position[0],
              out.new_position[1]);
  return e0 <= 1e-9 && e1 <= 1e-9 ? 0 : 1;
}
