// The host's vessel constants of a plugin input for a vessel asset, as
// engine/sim/src/simulation.cpp fills them; the mixer geometry is the V2500's derived one
// (assets/vessels/v2500.yaml): it only sets the controllers' force limits here. Shared by the
// controller unit tests.
#pragma once

#include <cmath>
#include <cstdint>

#include "usvsim/controller_abi.h"
#include "usvsim/hydro/vessel.hpp"

namespace usvsim_test {

inline usvsim_vessel_constants v2500_constants(const usvsim::hydro::VesselParams& v) {
  usvsim_vessel_constants c{};
  c.struct_size = static_cast<uint32_t>(sizeof(c));
  c.n_thrusters = static_cast<uint32_t>(v.thrusters.size());
  c.mass = v.mass;
  c.inertia_zz = v.inertia_cg_B(2, 2);
  c.length = v.length_oa;
  c.x_bow_thruster = 1.116;
  c.y_stern_thruster = 0.30;
  c.alpha_stern = 2.0 * M_PI / 180.0;
  for (uint32_t i = 0; i < c.n_thrusters; ++i) {
    c.thrust_max[i] = v.thrusters[i].max_thrust;
    c.thrust_min[i] = v.thrusters[i].min_thrust;
  }
  c.x_cg = v.r_cg_B.x();
  c.added_mass_surge = v.hydrostatics.added_mass[0];
  c.added_mass_sway = v.hydrostatics.added_mass[1];
  c.added_inertia_yaw = v.hydrostatics.added_mass[5];
  return c;
}

}  // namespace usvsim_test
