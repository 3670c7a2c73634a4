// Path segments, route filleting and the progress-tracking cross-track-error query.
// Conventions in path.hpp (NED, psi clockwise from north, + curvature and + xte = starboard).
#include "usvsim/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <sstream>
#include "usvsim/hydro/fields.hpp"
#include "usvsim/hydro/units.hpp"

namespace usvsim {

namespace {

using usvsim::hydro::kPi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Starboard unit vector of heading psi in N: the heading (cos psi, sin psi) turned +90 deg.
Eigen::Vector2d starboard(double psi) { return {-std::sin(psi), std::cos(psi)}; }

std::string fmt(double v, int precision = 3) {
  std::ostringstream os;
  os.precision(precision);
  os << std::fixed << v;
  return os.str();
}

}  // namespace

namespace {
constexpr hydro::EnumName<SegmentType> kSegmentTypeNames[] = {
    {SegmentType::Line, "line"}, {SegmentType::LeftArc, "left"}, {SegmentType::RightArc, "right"}};
}  // namespace

// Found by argument-dependent lookup (usvsim/hydro/fields.hpp).
constexpr std::span<const hydro::EnumName<SegmentType>> enum_names(SegmentType) {
  return kSegmentTypeNames;
}

const char* segment_type_name(SegmentType type) {
  return hydro::enum_name(type).data();  // the table's names are string literals
}

double Segment::turn_sign() const {
  switch (type) {
    case SegmentType::RightArc:
      return 1.0;
    case SegmentType::LeftArc:
      return -1.0;
    case SegmentType::Line:
      break;
  }
  return 0.0;
}

double Segment::curvature() const { return radius > 0.0 ? turn_sign() / radius : 0.0; }

Pose2N Segment::pose_at(double ds) const {
  if (type == SegmentType::Line) {
    return {start.x + ds * std::cos(start.psi), start.y + ds * std::sin(start.psi), start.psi};
  }
  // On a circle of radius R about c, turning with sign sigma (+1 right): the centre lies at
  // p + sigma R starboard(psi), so p = c - sigma R starboard(psi) for every heading psi on it.
  const double sigma = turn_sign();
  const double psi = start.psi + sigma * ds / radius;
  const Eigen::Vector2d stb = starboard(psi);
  return {centre_N.x() - sigma * radius * stb.x(), centre_N.y() - sigma * radius * stb.y(),
          wrap_pi(psi)};
}

Path::Path(Pose2N start) : start_(start) { start_.psi = wrap_pi(start_.psi); }

Pose2N Path::end() const { return segs_.empty() ? start_ : segs_.back().end; }

void Path::push(Segment seg) {
  seg.s0 = length_;
  length_ += seg.length;
  segs_.push_back(seg);
}

Path& Path::line(double length) {
  if (!std::isfinite(length) || length < 0.0) {
    throw std::invalid_argument("Path::line: length must be finite and >= 0, got " + fmt(length));
  }
  if (length < 1e-9) return *this;
  Segment seg;
  seg.type = SegmentType::Line;
  seg.start = end();
  seg.length = length;
  seg.end = seg.pose_at(length);
  push(seg);
  return *this;
}

Path& Path::arc(SegmentType type, double radius, double angle) {
  if (type == SegmentType::Line) throw std::invalid_argument("Path::arc: type must be an arc");
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw std::invalid_argument("Path::arc: radius must be finite and > 0, got " + fmt(radius));
  }
  if (!std::isfinite(angle) || angle < 0.0 || angle > kTwoPi + 1e-9) {
    throw std::invalid_argument("Path::arc: angle must be in [0, 2 pi] rad, got " + fmt(angle));
  }
  if (angle * radius < 1e-9) return *this;
  Segment seg;
  seg.type = type;
  seg.start = end();
  seg.radius = radius;
  seg.length = angle * radius;
  const Eigen::Vector2d stb = starboard(seg.start.psi);
  const double sigma = seg.turn_sign();
  seg.centre_N = {seg.start.x + sigma * radius * stb.x(), seg.start.y + sigma * radius * stb.y()};
  seg.end = seg.pose_at(seg.length);
  push(seg);
  return *this;
}

std::size_t Path::segment_index_at(double s) const {
  // First segment whose start is > s, minus one.
  auto it = std::upper_bound(segs_.begin(), segs_.end(), s,
                             [](double v, const Segment& seg) { return v < seg.s0; });
  if (it == segs_.begin()) return 0;
  return static_cast<std::size_t>(it - segs_.begin()) - 1;
}

Pose2N Path::pose_at(double s) const {
  if (segs_.empty() || s < 0.0) {
    return {start_.x + s * std::cos(start_.psi), start_.y + s * std::sin(start_.psi), start_.psi};
  }
  if (s > length_) {
    const Pose2N e = end();
    const double ds = s - length_;
    return {e.x + ds * std::cos(e.psi), e.y + ds * std::sin(e.psi), e.psi};
  }
  const Segment& seg = segs_[segment_index_at(s)];
  return seg.pose_at(std::clamp(s - seg.s0, 0.0, seg.length));
}

double Path::curvature_at(double s) const {
  if (segs_.empty() || s < 0.0 || s > length_) return 0.0;
  return segs_[segment_index_at(s)].curvature();
}

double Path::max_abs_curvature(double s_from, double s_to) const {
  if (s_to < s_from) std::swap(s_from, s_to);
  if (segs_.empty() || s_to < 0.0 || s_from > length_) return 0.0;
  double k_max = 0.0;
  for (std::size_t k = segment_index_at(std::max(s_from, 0.0)); k < segs_.size(); ++k) {
    if (segs_[k].s0 > s_to) break;
    k_max = std::max(k_max, std::abs(segs_[k].curvature()));
  }
  return k_max;
}

// ---------------------------------------------------------------------------------------

double auto_turning_radius(double mission_speed, double lateral_accel) {
  if (!std::isfinite(mission_speed) || mission_speed <= 0.0) {
    throw std::invalid_argument("auto turning radius: mission speed must be > 0 m/s, got " +
                                fmt(mission_speed));
  }
  if (!std::isfinite(lateral_accel) || lateral_accel <= 0.0) {
    throw std::invalid_argument("auto turning radius: lateral acceleration must be > 0, got " +
                                fmt(lateral_accel));
  }
  // Steady turn: centripetal acceleration U^2 / R = a_turn.
  return std::max(mission_speed * mission_speed / lateral_accel, kMinAutoTurningRadius);
}

std::string auto_turning_radius_rule() {
  return "R = max(U^2 / a_turn, R_min) with a_turn = " + fmt(kAutoTurnLateralAccel, 2) +
         " m/s^2, R_min = " + fmt(kMinAutoTurningRadius, 1) + " m";
}

namespace {

// The route's legs and corners as build_route_path works them out: index j is leg j (from
// waypoint j to j + 1), index i is waypoint i (no corner at the two ends: 0 there).
struct RouteGeometry {
  std::vector<double> leg_len, leg_psi;        // per leg
  std::vector<double> turn, t_want;            // per waypoint: signed turn, tangent length wanted
  std::vector<double> avail_start, avail_end;  // per leg: what its start/end corner may use
  std::vector<double> t_used, r_used;          // per waypoint: tangent length and radius used
};

void check_route_input(const std::vector<Eigen::Vector2d>& waypoints, double radius) {
  const std::size_t n = waypoints.size();
  if (n < 2) {
    throw PathError("a route needs at least 2 waypoints, got " + std::to_string(n),
                    n == 0 ? 0 : n - 1);
  }
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw PathError("turning radius must be finite and > 0 m, got " + fmt(radius), 0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(waypoints[i].x()) || !std::isfinite(waypoints[i].y())) {
      throw PathError("waypoint " + std::to_string(i) + " is not finite", i);
    }
  }
}

// Legs.
void route_legs(const std::vector<Eigen::Vector2d>& waypoints, RouteGeometry& g) {
  const std::size_t nl = waypoints.size() - 1;
  g.leg_len.resize(nl);
  g.leg_psi.resize(nl);
  for (std::size_t j = 0; j < nl; ++j) {
    const double dx = waypoints[j + 1].x() - waypoints[j].x();
    const double dy = waypoints[j + 1].y() - waypoints[j].y();
    g.leg_len[j] = std::hypot(dx, dy);
    if (g.leg_len[j] < 1e-6) {
      throw PathError("waypoints " + std::to_string(j) + " and " + std::to_string(j + 1) +
                          " coincide: a leg needs a length > 0",
                      j + 1);
    }
    g.leg_psi[j] = std::atan2(dy, dx);  // heading clockwise from north: atan2(east, north)
  }
}

// Corners: signed turn and the tangent length wanted at the requested radius.
void route_turns(std::size_t n, double radius, RouteGeometry& g) {
  g.turn.assign(n, 0.0);
  g.t_want.assign(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    g.turn[i] = wrap_pi(g.leg_psi[i] - g.leg_psi[i - 1]);
    if (std::abs(g.turn[i]) > kPi - 1e-6) {
      throw PathError("the route reverses direction at waypoint " + std::to_string(i) +
                          " (a 180 deg turn has no fillet): add a waypoint to either side",
                      i);
    }
    // Fillet of radius R between two lines meeting at turn angle |d|: the tangent points
    // lie R tan(|d|/2) from the corner (elementary geometry of a circle inscribed in an angle).
    g.t_want[i] = radius * std::tan(std::abs(g.turn[i]) / 2.0);
  }
}

// Share each leg between the tangent lengths of the corners at its two ends.
// avail_end[j]: what corner j+1 may use of leg j; avail_start[j]: what corner j may use.
void share_legs(std::size_t n, RouteGeometry& g) {
  const std::size_t nl = n - 1;
  g.avail_start.resize(nl);
  g.avail_end.resize(nl);
  for (std::size_t j = 0; j < nl; ++j) {
    const double a = (j >= 1) ? g.t_want[j] : 0.0;              // corner at the leg start
    const double b = (j + 1 <= n - 2) ? g.t_want[j + 1] : 0.0;  // corner at the leg end
    const double len = g.leg_len[j];
    if (a + b <= len) {
      g.avail_start[j] = a;
      g.avail_end[j] = b;
    } else if (a <= len / 2.0) {
      g.avail_start[j] = a;
      g.avail_end[j] = len - a;
    } else if (b <= len / 2.0) {
      g.avail_end[j] = b;
      g.avail_start[j] = len - b;
    } else {
      g.avail_start[j] = len / 2.0;
      g.avail_end[j] = len / 2.0;
    }
  }
}

// Each corner's radius: the requested one where the legs leave room for it, else reduced (a
// warning) down to min_radius (below it: an error).
void fit_corners(std::size_t n, double radius, double min_radius, RouteGeometry& g,
                 RoutePath& out) {
  g.t_used.assign(n, 0.0);
  g.r_used.assign(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    RouteCorner c;
    c.waypoint = i;
    c.turn = g.turn[i];
    if (std::abs(g.turn[i]) < 1e-9) {
      out.corners.push_back(c);
      continue;  // straight through: no arc
    }
    const double t = std::min({g.t_want[i], g.avail_end[i - 1], g.avail_start[i]});
    const double half_tan = std::tan(std::abs(g.turn[i]) / 2.0);
    double r = t / half_tan;
    if (t < g.t_want[i] * (1.0 - 1e-12)) {
      if (r < min_radius) {
        throw PathError("waypoint " + std::to_string(i) + ": a turn of " +
                            fmt(std::abs(g.turn[i]) * 180.0 / kPi, 1) + " deg between legs of " +
                            fmt(g.leg_len[i - 1], 1) + " m and " + fmt(g.leg_len[i], 1) +
                            " m only fits a radius of " + fmt(r, 2) + " m (minimum " +
                            fmt(min_radius, 2) + " m): move the waypoints apart",
                        i);
      }
      c.reduced = true;
      out.warnings.push_back(
          "waypoint " + std::to_string(i) + ": a turn of " +
          fmt(std::abs(g.turn[i]) * 180.0 / kPi, 1) + " deg needs " + fmt(g.t_want[i], 2) +
          " m of leg on each side at R = " + fmt(radius, 2) + " m; the legs (" +
          fmt(g.leg_len[i - 1], 1) + " m, " + fmt(g.leg_len[i], 1) + " m) leave " + fmt(t, 2) +
          " m: radius reduced to " + fmt(r, 2) + " m");
    } else {
      r = radius;
    }
    c.radius = r;
    c.tangent_length = t;
    g.t_used[i] = t;
    g.r_used[i] = r;
    out.corners.push_back(c);
  }
}

// Assemble: line to the first tangent point, arc, line, ...
Path assemble_route(const std::vector<Eigen::Vector2d>& waypoints, const RouteGeometry& g) {
  const std::size_t n = waypoints.size();
  Path path(Pose2N{waypoints[0].x(), waypoints[0].y(), g.leg_psi[0]});
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double t_start = (j >= 1) ? g.t_used[j] : 0.0;
    const double t_end = (j + 1 <= n - 2) ? g.t_used[j + 1] : 0.0;
    path.line(std::max(g.leg_len[j] - t_start - t_end, 0.0));
    if (j + 1 <= n - 2 && g.r_used[j + 1] > 0.0) {
      const std::size_t i = j + 1;
      path.arc(g.turn[i] > 0.0 ? SegmentType::RightArc : SegmentType::LeftArc, g.r_used[i],
               std::abs(g.turn[i]));
    }
  }
  return path;
}

}  // namespace

RoutePath build_route_path(const std::vector<Eigen::Vector2d>& waypoints, double radius,
                           double min_radius) {
  check_route_input(waypoints, radius);
  const std::size_t n = waypoints.size();
  RouteGeometry g;
  route_legs(waypoints, g);
  RoutePath out;
  out.radius = radius;
  route_turns(n, radius, g);
  share_legs(n, g);
  fit_corners(n, radius, min_radius, g, out);
  out.path = assemble_route(waypoints, g);
  return out;
}

// ---------------------------------------------------------------------------------------

PathTracker::PathTracker(const Path& path, TrackerParams params) : path_(&path), params_(params) {
  reset();
}

void PathTracker::reset() {
  k_ = 0;
  arc_phi_ = 0.0;
  arc_theta_ = 0.0;
  started_ = false;
  tp_ = TrackPoint{};
  tp_.distance_to_go = path_->length();
  if (!path_->empty()) {
    tp_.path_heading = path_->start().psi;
    tp_.curvature = path_->segments().front().curvature();
  }
  tp_.closest_N = {path_->start().x, path_->start().y};
}

double PathTracker::progress_on(std::size_t k, double x, double y, int entering) {
  const Segment& seg = path_->segments()[k];
  if (seg.type == SegmentType::Line) {
    return (x - seg.start.x) * std::cos(seg.start.psi) +
           (y - seg.start.y) * std::sin(seg.start.psi);
  }
  const double sigma = seg.turn_sign();
  const double dx = x - seg.centre_N.x();
  const double dy = y - seg.centre_N.y();
  // Polar angle about the centre; at the centre itself it is undefined: keep the last one.
  double theta = arc_theta_;
  if (dx * dx + dy * dy > 1e-18) theta = std::atan2(dy, dx);
  if (entering > 0) {
    const double th_s = std::atan2(seg.start.y - seg.centre_N.y(), seg.start.x - seg.centre_N.x());
    if (dx * dx + dy * dy <= 1e-18) theta = th_s;
    arc_phi_ = wrap_pi(sigma * (theta - th_s));
  } else if (entering < 0) {
    const double th_e = std::atan2(seg.end.y - seg.centre_N.y(), seg.end.x - seg.centre_N.x());
    if (dx * dx + dy * dy <= 1e-18) theta = th_e;
    arc_phi_ = seg.angle() + wrap_pi(sigma * (theta - th_e));
  } else {
    // Unwrap: the vessel moves by far less than half a turn about the centre per update.
    arc_phi_ += wrap_pi(sigma * (theta - arc_theta_));
  }
  arc_theta_ = theta;
  return arc_phi_ * seg.radius;
}

namespace {

// The closest point for progress `tau` along `seg` (the path's first and/or last segment) into
// tp's xte, closest, path_heading and curvature; returns its arc length s. Behind the start of
// a path that begins with an arc, or past the end of one that ends with an arc, the point is on
// the straight extension. Allocation-free (PathTracker::update's hot path).
inline double track_on_segment(const Path& path, const Segment& seg, double tau, bool first,
                               bool last, double x_N, double y_N, TrackPoint& tp) {
  const double total = path.length();
  double s = 0.0;
  if (first && tau < 0.0 && seg.type != SegmentType::Line &&
      (x_N - seg.start.x) * std::cos(seg.start.psi) +
              (y_N - seg.start.y) * std::sin(seg.start.psi) <
          0.0) {
    // Behind the start of a path that begins with an arc: use the straight extension.
    tau = (x_N - seg.start.x) * std::cos(seg.start.psi) +
          (y_N - seg.start.y) * std::sin(seg.start.psi);
    const Pose2N p = path.pose_at(tau);
    const Eigen::Vector2d stb = starboard(p.psi);
    tp.xte = (x_N - p.x) * stb.x() + (y_N - p.y) * stb.y();
    tp.closest_N = {p.x, p.y};
    tp.path_heading = p.psi;
    tp.curvature = 0.0;
    s = tau;
  } else if (last && tau > seg.length && seg.type != SegmentType::Line &&
             (x_N - seg.end.x) * std::cos(seg.end.psi) + (y_N - seg.end.y) * std::sin(seg.end.psi) >
                 0.0) {
    // Past the end of a path that ends with an arc: straight extension of the end.
    const double ds =
        (x_N - seg.end.x) * std::cos(seg.end.psi) + (y_N - seg.end.y) * std::sin(seg.end.psi);
    const Pose2N p = path.pose_at(total + ds);
    const Eigen::Vector2d stb = starboard(p.psi);
    tp.xte = (x_N - p.x) * stb.x() + (y_N - p.y) * stb.y();
    tp.closest_N = {p.x, p.y};
    tp.path_heading = p.psi;
    tp.curvature = 0.0;
    s = total + ds;
  } else if (seg.type == SegmentType::Line) {
    const double lo = first ? -std::numeric_limits<double>::infinity() : 0.0;
    const double hi = last ? std::numeric_limits<double>::infinity() : seg.length;
    const double tc = std::clamp(tau, lo, hi);
    const Pose2N p = seg.pose_at(tc);
    const Eigen::Vector2d stb = starboard(seg.start.psi);
    tp.xte = (x_N - seg.start.x) * stb.x() + (y_N - seg.start.y) * stb.y();
    tp.closest_N = {p.x, p.y};
    tp.path_heading = seg.start.psi;
    tp.curvature = 0.0;
    s = seg.s0 + tc;
  } else {
    const double tc = std::clamp(tau, 0.0, seg.length);
    const Pose2N p = seg.pose_at(tc);
    const double dist = std::hypot(x_N - seg.centre_N.x(), y_N - seg.centre_N.y());
    // Right arc: the centre is to starboard, so a point inside the circle is to starboard.
    tp.xte = seg.turn_sign() * (seg.radius - dist);
    tp.closest_N = {p.x, p.y};
    tp.path_heading = p.psi;
    tp.curvature = seg.curvature();
    s = seg.s0 + tc;
  }
  return s;
}

}  // namespace

const TrackPoint& PathTracker::update(double x_N, double y_N) {
  const auto& segs = path_->segments();
  const double total = path_->length();
  if (segs.empty()) {
    tp_.finished = true;
    tp_.closest_N = {path_->start().x, path_->start().y};
    return tp_;
  }
  const std::size_t n = segs.size();
  const double s_prev = started_ ? tp_.s : 0.0;
  double tau = 0.0;
  if (!started_) {
    k_ = 0;
    tau = progress_on(0, x_N, y_N, +1);
    started_ = true;
  } else {
    tau = progress_on(k_, x_N, y_N, 0);
  }
  // Forward across end normals, within the search window.
  bool moved = false;
  while (tau > segs[k_].length && k_ + 1 < n) {
    if (segs[k_ + 1].s0 - s_prev > params_.window) break;
    ++k_;
    tau = progress_on(k_, x_N, y_N, +1);
    moved = true;
  }
  // Back one segment when behind the current segment's start normal (pushed back).
  if (!moved && tau < 0.0 && k_ > 0) {
    --k_;
    tau = progress_on(k_, x_N, y_N, -1);
  }

  const Segment& seg = segs[k_];
  const bool first = (k_ == 0);
  const bool last = (k_ + 1 == n);
  const double s = track_on_segment(*path_, seg, tau, first, last, x_N, y_N, tp_);
  tp_.s = s;
  tp_.segment = k_;
  tp_.distance_to_go = std::max(total - s, 0.0);
  if (last && s >= total - params_.end_tolerance) tp_.finished = true;
  return tp_;
}

}  // namespace usvsim
