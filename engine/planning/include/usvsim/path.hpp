// Planar paths for guidance: segments (straight lines, left and right circular arcs), a
// path built from a waypoint route (straight legs joined by tangent circular fillets, i.e.
// the C-word of a Dubins path between consecutive legs), and a progress-tracking
// cross-track-error query.
//
// Frame and sign conventions (DESIGN.md section 2):
//   - positions are in the world frame N, horizontal part: x = north, y = east, metres;
//   - heading psi is NED yaw: radians, clockwise from north seen from above;
//   - a RIGHT turn (to starboard) increases psi (clockwise seen from above), a LEFT turn
//     decreases it (counter-clockwise seen from above);
//   - curvature is signed, + for a right turn: kappa = +1/R (right arc), -1/R (left arc);
//   - cross-track error is signed, + when the vessel is to STARBOARD of the path direction.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvsim/guidance_params.hpp"  // TrackerParams
#include "usvsim/planar.hpp"           // Pose2N, wrap_pi, wrap_2pi

namespace usvsim {

enum class SegmentType { Line, LeftArc, RightArc };
// "line", "left", "right" (the names used in the JSON of `usvsim path`).
const char* segment_type_name(SegmentType type);

struct Segment {
  SegmentType type = SegmentType::Line;
  Pose2N start;                                        // pose at the segment start
  Pose2N end;                                          // pose at the segment end
  double length = 0.0;                                 // m, arc length of the segment (> 0)
  double s0 = 0.0;                                     // m, path arc length at the segment start
  Eigen::Vector2d centre_N = Eigen::Vector2d::Zero();  // arcs: the circle's centre (lines: 0)
  double radius = 0.0;                                 // m, arcs: circle radius (lines: 0)

  // +1 right arc, -1 left arc, 0 line.
  [[nodiscard]] double turn_sign() const;
  // Signed curvature (1/m), + = right turn; 0 for a line.
  [[nodiscard]] double curvature() const;
  // Swept angle of an arc (rad, > 0); 0 for a line.
  [[nodiscard]] double angle() const { return radius > 0.0 ? length / radius : 0.0; }
  // Pose at distance ds from the segment start (not clamped: a line extends straight,
  // an arc continues around its circle).
  [[nodiscard]] Pose2N pose_at(double ds) const;
};

// A G1-continuous (position and heading) chain of segments from a start pose. Built by
// appending pieces, each starting at the end pose of the last one.
class Path {
 public:
  Path() = default;
  explicit Path(Pose2N start);

  // Appends a straight line of `length` m (> 0; a length below 1e-9 m is ignored).
  Path& line(double length);
  // Appends an arc turning by `angle` rad (> 0) on a circle of `radius` m (> 0); `type`
  // must be LeftArc or RightArc. Throws std::invalid_argument on bad input.
  Path& arc(SegmentType type, double radius, double angle);
  Path& left(double radius, double angle) { return arc(SegmentType::LeftArc, radius, angle); }
  Path& right(double radius, double angle) { return arc(SegmentType::RightArc, radius, angle); }

  [[nodiscard]] const std::vector<Segment>& segments() const { return segs_; }
  [[nodiscard]] bool empty() const { return segs_.empty(); }
  [[nodiscard]] double length() const { return length_; }  // m, total arc length
  [[nodiscard]] Pose2N start() const { return start_; }
  [[nodiscard]] Pose2N end() const;

  // Index of the segment that holds arc length s (clamped to the first/last segment).
  // Requires a non-empty path. O(log n).
  [[nodiscard]] std::size_t segment_index_at(double s) const;
  // Pose at arc length s. Outside [0, length()] the path is extended straight along its
  // start (s < 0) or end (s > length()) heading, which guidance uses to aim beyond the ends.
  [[nodiscard]] Pose2N pose_at(double s) const;
  // Signed curvature at arc length s (0 outside the path).
  [[nodiscard]] double curvature_at(double s) const;
  // Largest |curvature| over the arc-length window [s_from, s_to] (0 where none).
  [[nodiscard]] double max_abs_curvature(double s_from, double s_to) const;

 private:
  void push(Segment seg);
  Pose2N start_;
  std::vector<Segment> segs_;
  double length_ = 0.0;
};

// ---------------------------------------------------------------------------------------
// Route -> path.

// Turning-radius rule used when a route's radius is `auto`:
//   R = max(U^2 / a_turn, kMinAutoTurningRadius),  a_turn = kAutoTurnLateralAccel.
// i.e. the radius at which a steady turn at mission speed U needs a centripetal
// acceleration a_turn. a_turn = 0.25 m/s^2 is an assumed value for a 2.5 m electric USV
// with differential stern thrust: yaw rate U/R = 0.18 rad/s (10 deg/s) at 1.4 m/s. The
// paper (Derde Haven simulations) says only that "Dubins curves are used with a turning
// radius derived from the mission speed", smaller in simulation than in real operations;
// at the paper's 1.4 m/s this rule gives R = 7.84 m (about 3 vessel lengths).
// Guidance slows the vessel in corners with a smaller lateral acceleration (see
// guidance.hpp, GuidanceParams::corner_lateral_accel), so it does not ride the turn at its limit.
inline constexpr double kAutoTurnLateralAccel = 0.25;  // m/s^2
inline constexpr double kMinAutoTurningRadius = 3.0;   // m, about one vessel length + margin
[[nodiscard]] double auto_turning_radius(double mission_speed,
                                         double lateral_accel = kAutoTurnLateralAccel);
// A one-line statement of the rule, for reports ("R = max(U^2/0.25 m/s^2, 3 m)").
[[nodiscard]] std::string auto_turning_radius_rule();

// A route that cannot become a path (too few or coincident waypoints, a 180 degree
// reversal, a corner that would need a radius below the minimum). `waypoint()` is the index
// of the offending waypoint so that a loader can point at its line in the file.
class PathError : public std::runtime_error {
 public:
  PathError(const std::string& message, std::size_t waypoint)
      : std::runtime_error(message), waypoint_(waypoint) {}
  [[nodiscard]] std::size_t waypoint() const { return waypoint_; }

 private:
  std::size_t waypoint_;
};

struct RouteCorner {
  std::size_t waypoint = 0;   // index of the corner waypoint (1 .. n-2)
  double turn = 0.0;          // rad, signed heading change (+ right), in (-pi, pi)
  double radius = 0.0;        // m, fillet radius used (0 for a straight-through waypoint)
  double tangent_length = 0;  // m, distance from the waypoint to each tangent point
  bool reduced = false;       // true when the radius was shrunk to fit the legs
};

struct RoutePath {
  Path path;
  double radius = 0.0;                // m, requested radius
  std::vector<RouteCorner> corners;   // one per interior waypoint
  std::vector<std::string> warnings;  // e.g. a corner radius reduced to fit its legs
};

// Builds the path of a route: straight legs between the waypoints, each interior corner
// replaced by a circular arc of `radius` tangent to both legs (its tangent points lie
// R tan(|turn|/2) from the waypoint along each leg). The path starts at the first waypoint
// with the first leg's heading and ends at the last waypoint. If the legs are too short for
// the tangent lengths of their two corners, the leg is shared max-min fairly (a corner that
// fits in half the leg keeps its radius, the other gets the rest) and the radius of the
// affected corner is reduced, with a warning naming the waypoint. Throws PathError for:
// fewer than 2 waypoints, non-finite coordinates, coincident consecutive waypoints, a
// reversal (|turn| within 1e-6 rad of 180 degrees), or a reduced radius below `min_radius`.
[[nodiscard]] RoutePath build_route_path(const std::vector<Eigen::Vector2d>& waypoints_N,
                                         double radius, double min_radius = 0.5);

// ---------------------------------------------------------------------------------------
// Cross-track error with progress tracking.

struct TrackPoint {
  double xte = 0.0;           // m, signed distance to the path, + to starboard of it
  double s = 0.0;             // m, along-track arc length of the closest point (< 0 before
                              // the start, > length after the end: the ends extend straight)
  double path_heading = 0.0;  // rad, path tangent heading at the closest point
  double curvature = 0.0;     // 1/m, signed path curvature there (+ right turn)
  Eigen::Vector2d closest_N = Eigen::Vector2d::Zero();  // closest point (foot of the normal)
  std::size_t segment = 0;                              // index of the current segment
  double distance_to_go = 0.0;                          // m, length - s (>= 0)
  bool finished = false;                                // latched once the end is reached
};

// Stateful closest-point tracker, one per run. Progress is a continuous parameter along the
// current segment (for arcs the angle about the centre is unwrapped from update to update),
// and the tracker steps to the next segment only when the vessel has passed the current
// segment's end normal (and back one segment when it is behind the start normal). The path
// must be G1-continuous (a Path is by construction) and must outlive the tracker. update()
// allocates nothing.
class PathTracker {
 public:
  explicit PathTracker(const Path& path, TrackerParams params = {});
  PathTracker(Path&&, TrackerParams = {}) = delete;  // the path must outlive the tracker
  // Back to the start of the path (segment 0).
  void reset();
  // New vessel position (m, N frame). Returns the updated track point.
  const TrackPoint& update(double x_N, double y_N);
  [[nodiscard]] const TrackPoint& last() const { return tp_; }
  [[nodiscard]] const Path& path() const { return *path_; }
  [[nodiscard]] const TrackerParams& params() const { return params_; }

 private:
  // Progress (m from the segment start, unclamped) of the point on segment k; for an arc,
  // `entering` says how the unwrapped angle is initialised (+1 from its start, -1 from its
  // end, 0 continue from the stored angle).
  double progress_on(std::size_t k, double x, double y, int entering);
  const Path* path_;
  TrackerParams params_;
  std::size_t k_ = 0;
  double arc_phi_ = 0.0;    // rad, unwrapped angle swept on the current arc
  double arc_theta_ = 0.0;  // rad, polar angle of the vessel about the arc centre, last update
  bool started_ = false;
  TrackPoint tp_;
};

}  // namespace usvsim
