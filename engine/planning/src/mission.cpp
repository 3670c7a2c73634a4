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

std::string point_text(const Vec2N& p) { return "(" + fmt_m(p.x) + ", " + fmt_m(p.y) + ")"; }

// The path (after filleting) keeps `clearance` from every quay polygon: a waypoint on land, or
// the first point of the path that comes too close (or lies inside a quay), with the leg or the
// corner it is on. Positioned at the waypoint (explicit list) or the `route` key.
std::optional<Diagnostic> check_quay_clearance(const MissionSpec& ms, const HarbourMap& map,
                                               const std::vector<Vec2N>& waypoints,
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
  // Which leg or corner: a line lies on the leg nearest to it; an arc is the fillet of the
  // interior waypoint nearest to its two tangent points.
  const Segment& seg = path.segments().empty() ? Segment{} : path.segments()[v->segment];
  std::size_t leg = 0;
  std::string on;
  if (seg.type == SegmentType::Line || waypoints.size() < 3) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
      const Vec2N a = waypoints[i], b = waypoints[i + 1];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double l2 = dx * dx + dy * dy;
      const double t =
          l2 > 0.0 ? std::clamp(((v->where.x - a.x) * dx + (v->where.y - a.y) * dy) / l2, 0.0, 1.0)
                   : 0.0;
      const double d = std::hypot(a.x + t * dx - v->where.x, a.y + t * dy - v->where.y);
      if (d < best) {
        best = d;
        leg = i;
      }
    }
    on = "on the leg from " + wp_text(leg) + " to " + wp_text(leg + 1);
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i + 1 < waypoints.size(); ++i) {
      const double d = std::hypot(waypoints[i].x - seg.start.x, waypoints[i].y - seg.start.y) +
                       std::hypot(waypoints[i].x - seg.end.x, waypoints[i].y - seg.end.y);
      if (d < best) {
        best = d;
        leg = i;
      }
    }
    on = "in the turn at " + wp_text(leg);
  }
  const std::string quay = map.quays[v->quay].name;
  const std::string how = v->distance < 0.0
                              ? "crosses quay " + quay + " (" + fmt_m(-v->distance) + " m inside)"
                              : "comes within " + fmt_m(v->distance) + " m of quay " + quay;
  return at(where(leg), what + ": the path " + how + " at " + point_text(v->where) + ", " + on +
                            ", " + fmt_m(v->s) + " m along the path" + rule);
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
        rm.waypoints = it->second.waypoints;
      }
    }
  } else {
    for (const auto& w : ms.waypoints) rm.waypoints.push_back({w.x, w.y});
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
  if (rm.waypoints.size() >= 2) {
    try {
      rm.route = build_route_path(rm.waypoints, rm.turning_radius);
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
    rm.clearance_problem = check_quay_clearance(ms, *rm.map, rm.waypoints, rm.route->path,
                                                ms.quay_clearance.value_or(default_clearance));
    if (rm.clearance_problem && clearance_is_error) diags.push_back(*rm.clearance_problem);
  }
  return rm;
}

}  // namespace usvsim
