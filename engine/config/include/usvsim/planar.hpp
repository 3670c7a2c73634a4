// Horizontal positions and poses in the world frame N (x north, y east, metres; heading psi
// NED yaw, clockwise from north) and angle wrapping. Header-only plain data, shared by the
// config layer (map polygons and routes) and the planning layer (paths, guidance), so that
// the map does not have to include the path planner.
#pragma once

#include <cmath>
#include <numbers>
#include "usvsim/hydro/units.hpp"

namespace usvsim {

// Horizontal position in N: x north, y east (m).
struct Vec2N {
  double x = 0.0;  // m, north
  double y = 0.0;  // m, east
};

// Horizontal pose in N: position (m) and heading psi (rad, clockwise from north).
struct Pose2N {
  double x = 0.0;    // m, north
  double y = 0.0;    // m, east
  double psi = 0.0;  // rad, NED yaw
};

// Wraps an angle to [-pi, pi).
inline double wrap_pi(double angle) {
  using usvsim::hydro::kPi;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - kPi;
}

// Wraps an angle to [0, 2 pi).
inline double wrap_2pi(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  if (a >= kTwoPi) a -= kTwoPi;
  return a;
}

}  // namespace usvsim
