// From the engine's and the physics' data to what the renderer draws.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "usvsim/hydro/vessel.hpp"
#include "usvsim/map.hpp"
#include "usvsim/path.hpp"
#include "usvsim/render/scene.hpp"

namespace usvsim::render {

// Hull sections and thrusters (position, direction, forward limit max_thrust and reverse limit
// |min_thrust|) of a vessel asset. A thruster without a reverse limit (min_thrust = 0) is drawn
// with its forward limit as the scale of reverse thrust.
VesselVisual vessel_visual(const hydro::VesselParams& vessel);

// A schematic superstructure (console, mast, antenna bar with two GNSS antennas) sized from
// the hull's length, beam and deck height, and a pod at each thruster. Visual only.
std::vector<Fitting> schematic_fittings(const hydro::VesselParams& vessel);

// Quay polygons of a harbour map as walls from bottom_z_N (below the water) to top_z_N.
std::vector<QuayVisual> quay_visuals(const HarbourMap& map, double top_z_N = -1.0,
                                     double bottom_z_N = 3.0);

// The path as a polyline: line segments by their ends, arcs every `max_step` metres or less.
std::vector<Eigen::Vector2d> path_polyline(const Path& path, double max_step = 0.5);

}  // namespace usvsim::render
