// The inputs of the paper's Type IV examples (Sec. VIII), shared by the example programs and the
// tests (tests/runtime/type4_paper_test.cpp).
#pragma once

#include <otg/otg.hpp>

namespace otg::examples {

// Fig. 17 (Sec. VIII-A): 4 DOFs from an arbitrary state of motion (DOF 3, 0-based, starts with
// a0 = 350 > amax = 300) to a moving target.
inline Input<4> fig17_input() {
  Input<4> in;
  in.current_position = {100, -200, 400, -800};
  in.current_velocity = {300, -200, -50, 200};
  in.current_acceleration = {-350, -300, -50, 350};
  in.target_position = {-800, -500, -300, -400};
  in.target_velocity = {-50, -50, -100, -400};
  in.max_velocity = {800, 750, 150, 600};
  in.max_acceleration = {400, 400, 100, 300};
  in.max_jerk = {200, 400, 100, 600};
  return in;
}

// Figs. 18/19 (Sec. VIII-B): 2 DOFs from rest to (800, 850) at rest, before the sensor event.
inline Input<2> fig19_input() {
  Input<2> in;
  in.current_position = {100, 200};
  in.target_position = {800, 850};
  in.max_velocity = {300, 200};
  in.max_acceleration = {200, 300};
  in.max_jerk = {400, 500};
  return in;
}

}  // namespace otg::examples
