// Hand-set vessel constants of a plugin input like the V2500's (180 kg, 2.5 m, two stern
// thrusters toed in 10 deg, +100/-60 N, and a +-25 N bow thruster), for the tests that need no
// vessel asset (ABI and controller-block tests: only controller_abi.h).
#pragma once

#include <numbers>

#include "usvsim/controller_abi.h"

namespace usvsim_test {

inline usvsim_vessel_constants v2500_like_constants() {
  usvsim_vessel_constants v{};
  v.struct_size = sizeof(v);
  v.n_thrusters = 3;
  v.mass = 180.0;
  v.inertia_zz = 100.0;
  v.length = 2.5;
  v.x_bow_thruster = 0.95;
  v.y_stern_thruster = 0.30;
  v.alpha_stern = 10.0 * std::numbers::pi / 180.0;
  v.thrust_max[0] = v.thrust_max[1] = 100.0;
  v.thrust_min[0] = v.thrust_min[1] = -60.0;
  v.thrust_max[2] = 25.0;
  v.thrust_min[2] = -25.0;
  return v;
}

}  // namespace usvsim_test
