// Horizontal geometry in the world frame N (x north, y east, metres; heading psi NED yaw,
// clockwise from north): positions are Eigen::Vector2d (x() north, y() east), poses Pose2N,
// and the plane-segment predicates every layer above hydro shares (map polygons and routes in
// config, path clearance in planning). Header-only, so that the map does not have to include
// the path planner. The shoelace sum is hydro::signed_area (usvsim/hydro/polygon.hpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "usvsim/hydro/units.hpp"

namespace usvsim {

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

// z component of the cross product (b - a) x (c - a): > 0 when c lies to the left of a->b
// with the plane's first axis to the right of its second (in N: c is west of a northward a->b).
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// The point of segment a-b closest to p.
inline Eigen::Vector2d closest_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                          const Eigen::Vector2d& b) {
  const double ux = b.x() - a.x();
  const double uy = b.y() - a.y();
  const double len2 = ux * ux + uy * uy;
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp(((p.x() - a.x()) * ux + (p.y() - a.y()) * uy) / len2, 0.0, 1.0);
  return {a.x() + t * ux, a.y() + t * uy};
}

// Whether segments a-b and c-d cross or touch. Orientations within 1e-12 of the segments'
// scale (|b - a| |c - a|, the size of the cross product's terms: 10^4 times double rounding)
// count as collinear, so that a vertex lying on an edge is a touch whatever its rounding.
inline bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                         const Eigen::Vector2d& r) {
    const double v = cross2(p, q, r);
    const double scale = 1e-12 * (q - p).norm() * std::max((r - p).norm(), (r - q).norm());
    return v > scale ? 1 : (v < -scale ? -1 : 0);
  };
  // r within the bounding box of p-q (r known collinear with them).
  const auto within = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                         const Eigen::Vector2d& r) {
    const double tol = 1e-12 * std::max(1.0, (q - p).cwiseAbs().maxCoeff());
    return std::min(p.x(), q.x()) - tol <= r.x() && r.x() <= std::max(p.x(), q.x()) + tol &&
           std::min(p.y(), q.y()) - tol <= r.y() && r.y() <= std::max(p.y(), q.y()) + tol;
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && within(a, b, c)) return true;
  if (o2 == 0 && within(a, b, d)) return true;
  if (o3 == 0 && within(c, d, a)) return true;
  if (o4 == 0 && within(c, d, b)) return true;
  return false;
}

// Distance between segments a-b and c-d (0 when they cross or touch).
inline double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  // Apart, the nearest pair has an end point of one segment.
  const auto dist = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return std::hypot(p.x() - q.x(), p.y() - q.y());
  };
  return std::min({dist(a, closest_on_segment(a, c, d)), dist(b, closest_on_segment(b, c, d)),
                   dist(c, closest_on_segment(c, a, b)), dist(d, closest_on_segment(d, a, b))});
}

}  // namespace usvsim
