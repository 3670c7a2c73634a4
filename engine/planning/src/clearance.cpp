// Path clearance from the quays (clearance.hpp): the path sampled along its arc length.
#include "usvsim/clearance.hpp"

#include <cmath>
#include <limits>

namespace usvsim {

Clearance min_clearance(const Path& path, const HarbourMap& map, double step) {
  Clearance out;
  out.min_distance = std::numeric_limits<double>::infinity();
  if (!(step > 0.0)) step = 0.25;
  const auto probe = [&](double s) {
    const Pose2N p = path.pose_at(s);
    const QuayDistance q = distance_to_nearest_quay({p.x, p.y}, map);
    if (q.distance < out.min_distance) {
      out.min_distance = q.distance;
      out.s = s;
      out.where = {p.x, p.y};
      out.quay = q.quay;
    }
  };
  if (path.empty()) {
    probe(0.0);
    return out;
  }
  for (const Segment& seg : path.segments()) {
    const auto n = static_cast<std::size_t>(std::ceil(seg.length / step));
    for (std::size_t i = 0; i < n; ++i) {
      probe(seg.s0 + seg.length * static_cast<double>(i) / static_cast<double>(n));
    }
  }
  probe(path.length());
  return out;
}

std::optional<ClearanceViolation> first_clearance_violation(const Path& path, const HarbourMap& map,
                                                            double clearance, double step) {
  if (map.quays.empty()) return std::nullopt;
  if (!(step > 0.0)) step = 0.25;
  const auto probe = [&](double s, std::size_t seg) -> std::optional<ClearanceViolation> {
    const Pose2N p = path.pose_at(s);
    const QuayDistance q = distance_to_nearest_quay({p.x, p.y}, map);
    if (q.distance >= clearance) return std::nullopt;
    return ClearanceViolation{s, {p.x, p.y}, q.quay, q.distance, seg};
  };
  if (path.empty()) return probe(0.0, 0);
  const auto& segs = path.segments();
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const Segment& seg = segs[k];
    const auto n = static_cast<std::size_t>(std::ceil(seg.length / step));
    for (std::size_t i = 0; i < n; ++i) {
      if (auto v = probe(seg.s0 + seg.length * static_cast<double>(i) / static_cast<double>(n), k))
        return v;
    }
  }
  return probe(path.length(), segs.size() - 1);
}

}  // namespace usvsim
