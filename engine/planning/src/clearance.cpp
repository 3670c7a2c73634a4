// Path clearance from the quays (clearance.hpp): lines and arcs against polygon edges in closed
// form, and the first offending point found by bisection on those exact distances.
#include "usvsim/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace usvsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double dist(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  return std::hypot(p.x() - q.x(), p.y() - q.y());
}

Eigen::Vector2d point_at(const Segment& seg, double t) {
  const Pose2N p = seg.pose_at(t);
  return {p.x, p.y};
}

// An arc piece of a segment: its circle, the polar angle (atan2 of (y, x) about the centre) of
// its first point, its sweep (rad) and the sense the angle runs (+1 with a right turn: the
// position angle is the heading minus pi/2 and grows with it).
struct ArcPiece {
  Eigen::Vector2d centre_N;
  double radius = 0.0;
  double theta0 = 0.0;
  double sweep = 0.0;
  double sense = 1.0;
  Eigen::Vector2d p0_N, p1_N;  // end points

  // Whether the polar angle of q lies within the arc's sweep.
  [[nodiscard]] bool spans(const Eigen::Vector2d& q) const {
    const double th = std::atan2(q.y() - centre_N.y(), q.x() - centre_N.x());
    // 1e-12 rad: the rounding of atan2 and of the sweep, far below any path's resolution.
    return wrap_2pi(sense * (th - theta0)) <= sweep + 1e-12 ||
           wrap_2pi(sense * (th - theta0)) >= 2.0 * std::numbers::pi - 1e-12;
  }
  // Distance from q to the arc.
  [[nodiscard]] double distance_from(const Eigen::Vector2d& q) const {
    const double r = dist(q, centre_N);
    if (r > 0.0 && spans(q)) return std::abs(r - radius);
    return std::min(dist(q, p0_N), dist(q, p1_N));
  }
};

// Distance between an arc piece and the segment a-b: the least over the candidate pairs of a
// closest pair (an end point of either; the foot of the centre's normal on a-b outside the
// circle; 0 where a-b crosses the arc).
double arc_segment_distance(const ArcPiece& arc, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  double best = std::min({dist(arc.p0_N, closest_on_segment(arc.p0_N, a, b)),
                          dist(arc.p1_N, closest_on_segment(arc.p1_N, a, b)), arc.distance_from(a),
                          arc.distance_from(b)});
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  if (!(len2 > 0.0)) return best;
  // Foot of the centre on the line a + u d, and the chord half-length there.
  const double u_foot = (arc.centre_N - a).dot(d) / len2;
  const Eigen::Vector2d foot = a + u_foot * d;
  const double h = dist(foot, arc.centre_N);
  if (h > arc.radius) {
    if (u_foot >= 0.0 && u_foot <= 1.0 && arc.spans(foot)) best = std::min(best, h - arc.radius);
    return best;
  }
  const double half_chord = std::sqrt(arc.radius * arc.radius - h * h) / std::sqrt(len2);
  for (const double u : {u_foot - half_chord, u_foot + half_chord}) {
    if (u >= 0.0 && u <= 1.0 && arc.spans(a + u * d)) return 0.0;
  }
  return best;
}

}  // namespace

double piece_distance_to_quay(const Segment& seg, double t0, double t1, const Polygon& quay) {
  const std::size_t n = quay.vertices_N.size();
  if (n < 3) return kInf;
  const Eigen::Vector2d p0 = point_at(seg, t0), p1 = point_at(seg, t1);
  if (point_in_polygon(p0, quay)) return 0.0;  // inside, or it crosses an edge (below)
  double best = kInf;
  if (seg.type == SegmentType::Line) {
    for (std::size_t i = 0; i < n && best > 0.0; ++i)
      best = std::min(best,
                      segment_distance(p0, p1, quay.vertices_N[i], quay.vertices_N[(i + 1) % n]));
    return best;
  }
  ArcPiece arc;
  arc.centre_N = seg.centre_N;
  arc.radius = seg.radius;
  arc.theta0 = std::atan2(p0.y() - seg.centre_N.y(), p0.x() - seg.centre_N.x());
  arc.sweep = (t1 - t0) / seg.radius;
  arc.sense = seg.turn_sign();
  arc.p0_N = p0;
  arc.p1_N = p1;
  for (std::size_t i = 0; i < n && best > 0.0; ++i)
    best =
        std::min(best, arc_segment_distance(arc, quay.vertices_N[i], quay.vertices_N[(i + 1) % n]));
  return best;
}

namespace {

// The least distance from [t0, t1] of a segment to any quay, and which quay.
std::pair<double, std::size_t> piece_distance(const Segment& seg, double t0, double t1,
                                              const HarbourMap& map) {
  std::pair<double, std::size_t> best{kInf, 0};
  for (std::size_t q = 0; q < map.quays.size(); ++q) {
    const double d = piece_distance_to_quay(seg, t0, t1, map.quays[q]);
    if (d < best.first) best = {d, q};
  }
  return best;
}

// The first t in [0, seg.length] where `bad(distance)` holds, given that it holds somewhere:
// bisection on the exact distance of the first half. 64 halvings reach the resolution of
// double over any segment length.
template <class Bad>
double first_bad(const Segment& seg, const HarbourMap& map, Bad bad) {
  double lo = 0.0, hi = seg.length;
  for (int it = 0; it < 64 && hi - lo > 0.0; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (bad(piece_distance(seg, lo, mid, map).first)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

// The path as segments; an empty path is its start point (a zero-length line).
std::vector<Segment> pieces(const Path& path) {
  if (!path.empty()) return path.segments();
  Segment s;
  s.start = s.end = path.start();
  return {s};
}

}  // namespace

Clearance min_clearance(const Path& path, const HarbourMap& map) {
  Clearance out;
  out.min_distance = kInf;
  for (const Segment& seg : pieces(path)) {
    const auto [d, q] = piece_distance(seg, 0.0, seg.length, map);
    if (!(d < out.min_distance)) continue;
    out.min_distance = d;
    out.quay = q;
    // Where: the first point of the segment within (1 + 1e-9) d of the quay, 1e-12 m at d = 0
    // (the bisection's tolerance above the exact minimum: rounding of the distances).
    const double limit = d + std::max(1e-9 * d, 1e-12);
    const double t = first_bad(seg, map, [limit](double x) { return x <= limit; });
    out.s = seg.s0 + t;
    out.where_N = point_at(seg, t);
  }
  return out;
}

std::optional<ClearanceViolation> first_clearance_violation(const Path& path, const HarbourMap& map,
                                                            double clearance) {
  if (map.quays.empty()) return std::nullopt;
  const auto bad = [&](double d) { return d < clearance || d <= 0.0; };
  const std::vector<Segment> segs = pieces(path);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const Segment& seg = segs[k];
    if (!bad(piece_distance(seg, 0.0, seg.length, map).first)) continue;
    ClearanceViolation v;
    const double t = first_bad(seg, map, bad);
    v.s = seg.s0 + t;
    v.where_N = point_at(seg, t);
    v.segment = k;
    v.quay = piece_distance(seg, std::max(0.0, t - 1e-9), t, map).second;
    v.distance = piece_distance_to_quay(seg, 0.0, seg.length, map.quays[v.quay]);
    if (v.distance <= 0.0) {
      HarbourMap one;
      one.quays.push_back(map.quays[v.quay]);
      const double tc = first_bad(seg, one, [](double d) { return d <= 0.0; });
      v.crossing_N = point_at(seg, tc);
      v.crossing_s = seg.s0 + tc;
    }
    return v;
  }
  return std::nullopt;
}

}  // namespace usvsim
