// Clearance of a planned path from a harbour map's quays (planning layer: it needs the path,
// and the map of the config layer does not depend on the planner). Exact, not sampled: each
// line and arc of the path is measured against each quay edge in closed form (the distance of
// two segments, of an arc and a segment), so a quay thinner than any sampling step is seen.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "usvsim/map.hpp"
#include "usvsim/path.hpp"

namespace usvsim {

// Distance (m) from the part [t0, t1] (m from the segment's start, 0 <= t0 <= t1 <= length) of
// a path segment to the land of a quay polygon: 0 when that part touches the quay or enters it.
[[nodiscard]] double piece_distance_to_quay(const Segment& seg, double t0, double t1,
                                            const Polygon& quay);

struct Clearance {
  double min_distance = 0.0;  // m, smallest distance from the path to any quay's land (0: the
                              // path touches or crosses a quay; infinite without quays)
  double s = 0.0;             // m, arc length of the first point at that distance
  Eigen::Vector2d where_N = Eigen::Vector2d::Zero();  // that point
  std::size_t quay = 0;                               // the quay concerned
};
[[nodiscard]] Clearance min_clearance(const Path& path, const HarbourMap& map);

// The first point along the path (in order of arc length) closer than `clearance` to a quay's
// land, or touching it; nullopt when the whole path keeps the clearance.
struct ClearanceViolation {
  double s = 0.0;                                     // m, arc length of the point
  Eigen::Vector2d where_N = Eigen::Vector2d::Zero();  // the point
  std::size_t quay = 0;                               // the quay concerned
  std::size_t segment = 0;                            // index into path.segments()
  double distance = 0.0;  // m, the segment's smallest distance to that quay (0: it crosses it)
  // Where the path first touches or enters that quay's land, if it does (on this segment), and
  // the arc length there (m).
  std::optional<Eigen::Vector2d> crossing_N;
  double crossing_s = 0.0;
};
[[nodiscard]] std::optional<ClearanceViolation> first_clearance_violation(const Path& path,
                                                                          const HarbourMap& map,
                                                                          double clearance);

}  // namespace usvsim
