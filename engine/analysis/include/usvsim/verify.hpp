// Calm-water verification of the 6-DOF simulation against the 3-DOF reference manoeuvring
// model (Fossen's M nu_dot + C nu + D nu = tau, hydro/maneuvering3dof.hpp), fed the same
// thrust program, as the paper verifies its simulator with a zig-zag and an in-place spin.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "usvsim/model.hpp"
#include "usvsim/simulation.hpp"

namespace usvsim {

struct VerifyResult {
  std::string scenario, vessel;
  double position_rms_error_m = 0.0;  // RMS over time of |p_6dof - p_3dof| (reference point)
  double max_position_error_m = 0.0;
  double heading_rms_error_deg = 0.0;
  double yaw_rate_rms_error = 0.0;    // rad/s
  double distance_travelled_m = 0.0;  // by the 6-DOF vessel
  // passed: both criteria (and the 6-DOF run did not fail)
  double tolerance_fraction = 0.10;     // position RMS error <= 10 % of the distance travelled
  double heading_tolerance_deg = 10.0;  // heading RMS error <= 10 deg
  bool position_passed = false;
  bool heading_passed = false;
  bool passed = false;
  bool run_failed = false;
  std::string failure_reason;
};

// Runs both models; writes DIR/verify.json, DIR/verify_tracks.csv and the 6-DOF telemetry.
VerifyResult verify(std::shared_ptr<const Model> model, const std::filesystem::path& out_dir);

}  // namespace usvsim
