// Hand-set vessel constants of a plugin input like the V2500's (180 kg, 2.5 m, two stern
// thrusters toed in 10 deg, +100/-60 N, and a +-25 N bow thruster), for the tests that need no
// vessel asset (ABI and controller-block tests: only controller_abi.h).
#pragma once

#include <numbers>

#include "usvsim/controller_abi.h"

namespace usvsim_test {

inline usvsim_vessel_constants v2500_like_constants() {
  return usvsim_vessel_constants{.struct_size = sizeof(usvsim_vessel_constants),
                                 .n_thrusters = 3,
                                 .mass = 180.0,
                                 .inertia_zz = 100.0,
                                 .length = 2.5,
                                 .x_bow_thruster = 0.95,
                                 .y_stern_thruster = 0.30,
                                 .alpha_stern = 10.0 * std::numbers::pi / 180.0,
                                 .thrust_max = {100.0, 100.0, 25.0},
                                 .thrust_min = {-60.0, -60.0, -25.0},
                                 .x_cg = 0.0,
                                 .added_mass_surge = 0.0,
                                 .added_mass_sway = 0.0,
                                 .added_inertia_yaw = 0.0};
}

}  // namespace usvsim_test
