// Clearance of a planned path from a harbour map's quays (planning layer: it needs the path,
// and the map of the config layer does not depend on the planner).
#pragma once

#include <cstddef>
#include <optional>

#include "usvsim/map.hpp"
#include "usvsim/path.hpp"

namespace usvsim {

struct Clearance {
  double min_distance = 0.0;  // m, smallest distance_to_nearest_quay along the path
  double s = 0.0;             // m, arc length where it occurs
  Vec2N where;                // the path point there
  std::size_t quay = 0;       // the quay concerned
};
// Clearance of a path from the quays, sampled every `step` m or less (and at every segment
// end). The distance to a fixed set changes by at most 1 m per metre of path, so the sampled
// minimum exceeds the true one by at most step / 2.
[[nodiscard]] Clearance min_clearance(const Path& path, const HarbourMap& map, double step = 0.25);

// The first point along the path (sampled every `step` m or less, in order of arc length) that
// comes closer than `clearance` to a quay, or lies inside one; nullopt when the whole path keeps
// the clearance. Same sampling bound as min_clearance.
struct ClearanceViolation {
  double s = 0.0;           // m, arc length of the point
  Vec2N where;              // the point
  std::size_t quay = 0;     // the quay concerned
  double distance = 0.0;    // m, to its boundary (negative inside)
  std::size_t segment = 0;  // index into path.segments()
};
[[nodiscard]] std::optional<ClearanceViolation> first_clearance_violation(const Path& path,
                                                                          const HarbourMap& map,
                                                                          double clearance,
                                                                          double step = 0.25);

}  // namespace usvsim
