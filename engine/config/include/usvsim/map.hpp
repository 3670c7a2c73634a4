// Harbour map assets (assets/maps/*.yaml): quay walls / land as polygons and named routes,
// in the world frame N (x north, y east, metres from the origin the file states).
//
// File format (strict: an unknown key, a wrong type or a bad value is an error naming
// FILE:LINE:COL and the key):
//   name: derde_haven                # required
//   description: free text           # optional
//   origin: free text                # optional, where (0, 0) is and how the axes run
//   quays:                           # required, list (may be empty)
//     - name: north_quay             # optional (default "quay<i>")
//       vertices: [[x, y], ...]      # >= 3 vertices, closed implicitly, simple, area > 0
//   routes:                          # optional map name -> route
//     paper:
//       description: free text       # optional
//       speed: 1.4                   # optional, m/s, default mission speed of the route
//       waypoints: [[x, y], ...]     # >= 2, consecutive ones distinct, no 180 deg reversal
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "usvsim/planar.hpp"

namespace usvsim {

struct Polygon {
  std::string name;
  std::vector<Eigen::Vector2d> vertices_N;  // m, in N; closed implicitly (last joins the first)
};

struct Route {
  std::string name;
  std::string description;
  std::vector<Eigen::Vector2d> waypoints_N;  // m
  std::optional<double> speed;               // m/s, the route's default mission speed
  std::vector<int> waypoint_lines;  // 1-based line of each waypoint in the file (0 unknown)
};

struct HarbourMap {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::string origin;
  std::vector<Polygon> quays;
  std::map<std::string, Route> routes;
};

// Loads and validates a map file. Throws ConfigError (yaml_reader.hpp) with every diagnostic.
[[nodiscard]] HarbourMap load_map(const std::filesystem::path& file);

// Geometry helpers (all in N, metres).
// Even-odd point-in-polygon test (a point on an edge may count either way).
[[nodiscard]] bool point_in_polygon(const Eigen::Vector2d& p_N, const Polygon& poly);
// Distance from p to the polygon's boundary (>= 0).
[[nodiscard]] double distance_to_boundary(const Eigen::Vector2d& p_N, const Polygon& poly);
// (The signed area of a polygon is hydro::signed_area of its vertices, usvsim/hydro/polygon.hpp.)

struct QuayDistance {
  double distance = 0.0;  // m, to the nearest quay boundary; negative when p is inside a quay
                          // (infinite when the map has no quays)
  std::size_t quay = 0;   // index into HarbourMap::quays
  Eigen::Vector2d nearest_N = Eigen::Vector2d::Zero();  // on that quay's boundary, in N
};
[[nodiscard]] QuayDistance distance_to_nearest_quay(const Eigen::Vector2d& p_N,
                                                    const HarbourMap& map);

// The clearance of a path from the quays (min_clearance, first_clearance_violation) is in
// clearance.hpp, in the planning layer beside the path.

}  // namespace usvsim
