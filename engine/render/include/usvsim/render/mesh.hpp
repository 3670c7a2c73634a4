// CPU-side meshes built from the scene description (tested without a GL context).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

#include "usvsim/render/scene.hpp"

namespace usvsim::render {

struct Mesh {
  std::vector<Eigen::Vector3f> positions;  // model frame (body for the hull, NED for quays)
  std::vector<std::uint32_t> indices;      // triangles
};

// Hull surface from transverse sections, sorted by x_B: consecutive sections are joined by
// quads, vertex to vertex in their given order when all have the same number of vertices,
// else after resampling each at the same normalised arc-length parameters (the union of all
// sections' own vertex parameters, so each keeps its corners); a section that is a point
// (stem) becomes one vertex; the end sections are closed with fans. The mesh is closed and
// consistently oriented. Throws std::invalid_argument
// (naming the section) for fewer than two sections or a section with no points.
Mesh build_hull_mesh(std::span<const hydro::HullSection> sections);

// Walls from bottom_z_N to top_z_N along the outline, plus the top face (ear clipping).
// Throws std::invalid_argument for fewer than three points or top_z_N >= bottom_z_N.
Mesh build_quay_mesh(const QuayVisual& quay);

// Appends an axis-aligned box (12 triangles) with the given centre and half extents.
void append_box(Mesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extent);

// Triangulates a simple polygon (either orientation) by ear clipping: indices into `poly`,
// 3 per triangle, n - 2 triangles. Falls back to a fan if the polygon is not simple.
std::vector<std::uint32_t> triangulate_polygon(std::span<const Eigen::Vector2d> poly);

}  // namespace usvsim::render
