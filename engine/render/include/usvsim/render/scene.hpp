// What the renderer draws. Everything is in NED metres (x north, y east, z down) and the body
// frame FRD (x forward, y starboard, z down, origin midship at the design waterline), SI units.
//
// Static content (hull, thrusters, quays, reference path) is given once with
// Renderer::set_scene(); what changes (time, pose, thrust, track, wave field, HUD values) comes
// with every Renderer::draw(FrameInput).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "usvsim/hydro/vessel.hpp"
#include "usvsim/hydro/waves.hpp"

namespace usvsim::render {

// A thruster as drawn: its jet (the water it pushes, opposite to the force on the vessel)
// starts at p_B and grows with |thrust| up to RenderOptions::jet_length at the rated thrust.
struct ThrusterVisual {
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d dir_B = Eigen::Vector3d::UnitX();  // direction of the force for thrust > 0
  double max_forward = 1.0;                          // N, > 0
  double max_reverse = 1.0;                          // N, > 0 (magnitude)
};

// A box on the vessel, in the body frame, drawn in the colour of its kind: the schematic
// superstructure (console, mast, GNSS antennas) and the thruster pods, so that a vessel reads
// as a vessel from the chase camera. Visual only: the physics never sees them.
struct Fitting {
  enum class Kind { superstructure, mast, antenna, pod };
  Kind kind = Kind::superstructure;
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extent_B = Eigen::Vector3d::Constant(0.1);  // m, > 0
};

struct VesselVisual {
  // The physics' own hull sections (strip theory: polygons in the body (y, z) plane at
  // stations x_B, z down; either orientation, a repeated last point is ignored), so what is
  // drawn is what floats. At least 2 (any order: sorted by x_B); dx is not used.
  std::vector<hydro::HullSection> hull;
  std::vector<ThrusterVisual> thrusters;
  std::vector<Fitting> fittings;  // optional (vessel_visual() makes them from the asset)
};

// A quay: a polygon in the horizontal NED plane (any orientation, simple, not necessarily
// convex) extruded into walls from bottom_z_N (below the water, positive) up to top_z_N
// (above it, negative).
struct QuayVisual {
  std::vector<Eigen::Vector2d> outline_N;
  double top_z_N = -1.0;
  double bottom_z_N = 3.0;
};

struct StaticScene {
  VesselVisual vessel;
  std::vector<QuayVisual> quays;
  std::vector<Eigen::Vector2d> path_N;  // reference path polyline (x_N, y_N)
};

// Surface elevation (positive up, metres) on a regular grid at time t:
// out[j * nx + i] = eta(x0 + i * dx, y0 + j * dy, t), i along north, j along east.
// Called from the render thread once per grid level and frame; must not throw.
using HeightGridFn = std::function<void(double x0, double y0, double dx, double dy, std::size_t nx,
                                        std::size_t ny, double t, float* out)>;

struct VesselPose {
  Eigen::Vector3d p_NB = Eigen::Vector3d::Zero();  // x_N, y_N, z_N (z_N > 0: sunk below MWL)
  double roll = 0.0, pitch = 0.0, yaw = 0.0;       // rad, ZYX (Fossen 2011, eq. 2.18)
};

// HUD values; a NaN number or an empty string leaves that line out.
struct HudInfo {
  static constexpr double none = std::numeric_limits<double>::quiet_NaN();
  double speed = none;              // m/s over ground
  double cross_track_error = none;  // m, signed
  std::string controller;
  std::string case_name;
  std::vector<std::string> extra_lines;
};

struct FrameInput {
  double t = 0.0;  // s, the simulation time of this frame (also the wave field's time)
  VesselPose pose;
  std::span<const double> thrust;            // N, one per StaticScene thruster (may be empty)
  std::span<const Eigen::Vector2d> track_N;  // the vessel's track so far (x_N, y_N)
  // The sea surface: the physics' wave field (what the hull strips feel: DESIGN.md 4.6), or
  // any height function (tests, other wave models), which wins when both are set. Neither (or
  // an empty field): calm water, eta = 0.
  const hydro::WaveField* waves = nullptr;
  const HeightGridFn* heights = nullptr;
  HudInfo hud;
};

}  // namespace usvsim::render
