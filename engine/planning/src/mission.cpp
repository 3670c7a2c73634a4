// resolve_mission (mission.hpp): the one place a scenario's mission becomes a path.
#include "usvsim/mission.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace usvsim {

namespace {

std::string fmt_m(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v + 0.0);
  return buf;
}

std::string point_text(const Eigen::Vector2d& p) {
  return "(" + fmt_m(p.x()) + ", " + fmt_m(p.y()) + ")";
}

// Which leg or corner the violation is on: a line lies on the leg nearest to it; an arc is
// the fillet of the interior waypoint nearest to its two tangent points. Returns the waypoint
// (the leg's first) and whether it is a turn.
std::pair<std::size_t, bool> leg_of(const std::vector<Eigen::Vector2d>& waypoints,
                                    const Segment& seg, const Eigen::Vector2d& where) {
  std::size_t leg = 0;
  double best = std::numeric_limits<double>::infinity();
  if (seg.type == SegmentType::Line || waypoints.size() < 3) {
    for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
      const Eigen::Vector2d c = closest_on_segment(where, waypoints[i], waypoints[i + 1]);
      const double d = std::hypot(c.x() - where.x(), c.y() - where.y());
      if (d < best) {
        best = d;
        leg = i;
      }
    }
    return {leg, false};
  }
  for (std::size_t i = 1; i + 1 < waypoints.size(); ++i) {
    const Eigen::Vector2d& w = waypoints[i];
    const double d = std::hypot(w.x() - seg.start.x, w.y() - seg.start.y) +
                     std::hypot(w.x() - seg.end.x, w.y() - seg.end.y);
    if (d < best) {
      best = d;
      leg = i;
    }
  }
  return {leg, true};
}

// The path (after filleting) keeps `clearance` from every quay polygon: a waypoint on land, or
// the first point of the path that comes too close (or the first crossing of a quay), with the
// leg or the corner it is on. Positioned at the waypoint (explicit list) or the `route` key.
std::optional<Diagnostic> check_quay_clearance(const MissionSpec& ms, const HarbourMap& map,
                                               const std::vector<Eigen::Vector2d>& waypoints,
                                               const Path& path, double clearance) {
  const bool explicit_list = ms.route.empty();
  const std::string what = explicit_list ? "mission.waypoints" : "mission.route '" + ms.route + "'";
  auto where = [&](std::size_t wp) {
    if (explicit_list && wp < ms.waypoint_where.size()) return ms.waypoint_where[wp];
    return ms.route_where.file.empty() ? ms.where : ms.route_where;
  };
  auto wp_text = [&](std::size_t i) {
    std::string t = "waypoint " + std::to_string(i) + " " + point_text(waypoints[i]);
    if (!explicit_list) {
      const auto& lines = map.routes.at(ms.route).waypoint_lines;
      if (i < lines.size() && lines[i] > 0)
        t += " (" + map.file.string() + ":" + std::to_string(lines[i]) + ")";
    }
    return t;
  };
  const std::string rule = "; the path must keep " + fmt_m(clearance) +
                           " m from every quay (mission.quay_clearance; default: the vessel's "
                           "length_oa)";
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const QuayDistance q = distance_to_nearest_quay(waypoints[i], map);
    if (q.distance < 0.0) {
      return at(where(i), what + ": " + wp_text(i) + " is on land: inside quay " +
                              map.quays[q.quay].name + " (" + fmt_m(-q.distance) +
                              " m from its edge)" + rule);
    }
  }
  const auto v = first_clearance_violation(path, map, clearance);
  if (!v) return std::nullopt;
  const Segment& seg = path.segments().empty() ? Segment{} : path.segments()[v->segment];
  const auto [leg, turn] = leg_of(waypoints, seg, v->crossing_N.value_or(v->where_N));
  const std::string on = turn ? "in the turn at " + wp_text(leg)
                              : "on the leg from " + wp_text(leg) + " to " + wp_text(leg + 1);
  const std::string quay = map.quays[v->quay].name;
  const std::string how = v->crossing_N
                              ? "crosses quay " + quay + " at " + point_text(*v->crossing_N)
                              : "comes within " + fmt_m(v->distance) + " m of quay " + quay +
                                    " (closer than " + fmt_m(clearance) + " m from " +
                                    point_text(v->where_N) + ")";
  return at(where(leg), what + ": the path " + how + ", " + on + ", " +
                            fmt_m(v->crossing_N ? v->crossing_s : v->s) + " m along the path" +
                            rule);
}

}  // namespace

ResolvedMission resolve_mission(const MissionSpec& ms, double default_clearance,
                                std::vector<Diagnostic>& diags, const MissionOverrides& overrides,
                                bool clearance_is_error) {
  ResolvedMission rm;
  const std::size_t diags_before = diags.size();
  rm.speed = overrides.speed.value_or(ms.speed);
  if (ms.map) {
    try {
      rm.map = load_map(*ms.map);
    } catch (const ConfigError& e) {
      diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!ms.route.empty()) {
    if (rm.map) {
      const auto it = rm.map->routes.find(ms.route);
      if (it == rm.map->routes.end()) {
        std::string names;
        for (const auto& [k, v] : rm.map->routes) names += (names.empty() ? "" : ", ") + k;
        diags.push_back(at(ms.route_where.file.empty() ? ms.where : ms.route_where,
                           "mission.route: no route '" + ms.route + "' in map " + ms.map->string() +
                               " (routes: " + names + ")"));
      } else {
        rm.route_name = ms.route;
        rm.waypoints_N = it->second.waypoints_N;
      }
    }
  } else {
    rm.waypoints_N = ms.waypoints;
  }
  if (overrides.turning_radius) {
    rm.turning_radius = *overrides.turning_radius;
    rm.radius_rule = "given";
  } else if (ms.turning_radius) {
    rm.turning_radius = *ms.turning_radius;
    rm.radius_rule = "scenario turning_radius";
  } else {
    rm.turning_radius = auto_turning_radius(rm.speed);
    std::ostringstream os;
    os << "auto: " << auto_turning_radius_rule() << ", at U = " << rm.speed << " m/s";
    rm.radius_rule = os.str();
  }
  if (rm.waypoints_N.size() >= 2) {
    try {
      rm.route = build_route_path(rm.waypoints_N, rm.turning_radius);
    } catch (const PathError& e) {
      // Point at the waypoint itself: its line in the map file, or its entry in the list.
      Diagnostic where = ms.where;
      if (!rm.route_name.empty()) {
        const auto& lines = rm.map->routes.at(rm.route_name).waypoint_lines;
        if (e.waypoint() < lines.size() && lines[e.waypoint()] > 0) {
          where = Diagnostic{rm.map->file.string(), lines[e.waypoint()], 1, ""};
        }
      } else if (e.waypoint() < ms.waypoint_where.size()) {
        where = ms.waypoint_where[e.waypoint()];
      }
      diags.push_back(
          at(where, "mission: waypoint " + std::to_string(e.waypoint()) + ": " + e.what()));
    }
  }
  // The clearance only means something for a path that resolved without problems.
  if (rm.route && rm.map && diags.size() == diags_before) {
    rm.clearance_problem = check_quay_clearance(ms, *rm.map, rm.waypoints_N, rm.route->path,
                                                ms.quay_clearance.value_or(default_clearance));
    if (rm.clearance_problem && clearance_is_error) diags.push_back(*rm.clearance_problem);
  }
  return rm;
}

std::optional<Diagnostic> check_start_position(const HarbourMap& map, const InitialSpec& initial,
                                               const Pose2N& start) {
  if (!initial.x && !initial.y) return std::nullopt;
  const Eigen::Vector2d p(start.x, start.y);
  const QuayDistance q = distance_to_nearest_quay(p, map);
  if (!(q.distance < 0.0)) return std::nullopt;
  return at(initial.where, "initial: the start position " + point_text(p) +
                               " is on land: inside quay " + map.quays[q.quay].name + " of map " +
                               map.file.string() + " (" + fmt_m(-q.distance) + " m from its edge)");
}

}  // namespace usvsim
