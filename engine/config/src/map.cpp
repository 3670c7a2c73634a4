// Harbour map loader (strict, through yaml_reader.hpp) and planar geometry helpers.
#include "usvsim/map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "usvsim/hydro/polygon.hpp"
#include "usvsim/yaml_reader.hpp"

namespace usvsim {

namespace {

// Reads a list of [x, y] points. Records each point's 1-based line in `lines` if given.
std::vector<Eigen::Vector2d> read_points(YamlFile& file, MapReader& section, const std::string& key,
                                         bool& ok, std::vector<int>* lines) {
  std::vector<Eigen::Vector2d> pts;
  const std::string where = section.key_path(key);
  if (!section.has(key)) {
    section.error("", "missing required key '" + key + "' (a list of [x, y] points, m)");
    ok = false;
    return pts;
  }
  const YAML::Node n = section.raw(key);
  if (!n.IsSequence()) {
    section.error(key, "expected a list of [x, y] points (m, x north, y east)");
    ok = false;
    return pts;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node item = n[i];
    const std::string what = where + "[" + std::to_string(i) + "]";
    if (!item.IsSequence() || item.size() != 2) {
      file.error(item.Mark(), what + ": expected a point [x, y] (2 numbers, m)");
      ok = false;
      continue;
    }
    const auto x = scalar_number(file, item[0], what + "[0]", Range::any("m"));
    const auto y = scalar_number(file, item[1], what + "[1]", Range::any("m"));
    if (!x || !y) {
      ok = false;
      continue;
    }
    pts.push_back({*x, *y});
    if (lines) lines->push_back(item.Mark().is_null() ? 0 : item.Mark().line + 1);
  }
  return pts;
}

YAML::Mark item_mark(const YAML::Node& list, std::size_t i, const YAML::Mark& fallback) {
  if (list.IsSequence() && i < list.size()) {
    const YAML::Mark m = list[i].Mark();
    if (!m.is_null()) return m;
  }
  return fallback;
}

void validate_polygon(YamlFile& file, const Polygon& poly, const std::string& what,
                      const YAML::Node& list, const YAML::Mark& mark) {
  const std::size_t n = poly.vertices_N.size();
  if (n < 3) {
    file.error(mark, what + ": a polygon needs at least 3 vertices, got " + std::to_string(n));
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly.vertices_N[i];
    const Eigen::Vector2d& b = poly.vertices_N[(i + 1) % n];
    if (std::hypot(b.x() - a.x(), b.y() - a.y()) < 1e-6) {
      file.error(item_mark(list, (i + 1) % n, mark), what + ": vertices " + std::to_string(i) +
                                                         " and " + std::to_string((i + 1) % n) +
                                                         " coincide (degenerate polygon)");
      return;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segments_intersect(poly.vertices_N[i], poly.vertices_N[(i + 1) % n], poly.vertices_N[j],
                             poly.vertices_N[(j + 1) % n])) {
        file.error(mark, what + ": edges " + std::to_string(i) + " and " + std::to_string(j) +
                             " cross (the polygon must be simple)");
        return;
      }
    }
  }
  if (std::abs(hydro::signed_area(poly.vertices_N)) < 1e-6) {
    file.error(mark, what + ": the polygon has zero area (degenerate: collinear vertices)");
    return;
  }
}

void validate_route(YamlFile& file, const Route& route, const std::string& what,
                    const YAML::Node& list, const YAML::Mark& mark) {
  const std::size_t n = route.waypoints_N.size();
  if (n < 2) {
    file.error(mark, what + ": a route needs at least 2 waypoints, got " + std::to_string(n));
    return;
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d& a = route.waypoints_N[i];
    const Eigen::Vector2d& b = route.waypoints_N[i + 1];
    if (std::hypot(b.x() - a.x(), b.y() - a.y()) < 1e-6) {
      file.error(item_mark(list, i + 1, mark), what + ": waypoints " + std::to_string(i) + " and " +
                                                   std::to_string(i + 1) + " coincide");
      return;
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d& a = route.waypoints_N[i - 1];
    const Eigen::Vector2d& b = route.waypoints_N[i];
    const Eigen::Vector2d& c = route.waypoints_N[i + 1];
    const double turn = wrap_pi(std::atan2(c.y() - b.y(), c.x() - b.x()) -
                                std::atan2(b.y() - a.y(), b.x() - a.x()));
    if (std::abs(turn) > std::numbers::pi - 1e-6) {
      file.error(item_mark(list, i, mark),
                 what + ": the route reverses direction (180 deg) at waypoint " +
                     std::to_string(i) + ": a corner arc cannot be built; add a waypoint");
      return;
    }
  }
}

}  // namespace

HarbourMap load_map(const std::filesystem::path& path) {
  YamlFile file(path);
  HarbourMap map;
  map.file = path;
  if (!file.ok()) file.throw_if_errors();
  MapReader top(file, file.root(), "", false);
  map.name = top.required_string("name");
  map.description = top.string("description", "");
  map.origin = top.string("origin", "");

  // Quays.
  if (!top.has("quays")) {
    top.error("", "missing required key 'quays' (a list of polygons; may be [])");
  } else {
    const YAML::Node quays = top.raw("quays");
    if (!quays.IsSequence()) {
      top.error("quays", "expected a list of quay polygons ({name, vertices})");
    } else {
      for (std::size_t i = 0; i < quays.size(); ++i) {
        const std::string key = "quays[" + std::to_string(i) + "]";
        MapReader q(file, quays[i], key, false);
        if (!q.valid()) continue;
        Polygon poly;
        poly.name = q.string("name", "quay" + std::to_string(i));
        bool ok = true;
        const YAML::Mark vmark = q.mark_of("vertices");
        const YAML::Node vlist = q.has("vertices") ? q.raw("vertices") : YAML::Node();
        poly.vertices_N = read_points(file, q, "vertices", ok, nullptr);
        q.finish();
        if (ok) validate_polygon(file, poly, q.key_path("vertices"), vlist, vmark);
        map.quays.push_back(std::move(poly));
      }
    }
  }

  // Routes.
  if (top.has("routes")) {
    const YAML::Node routes = top.raw("routes");
    if (!routes.IsMap()) {
      top.error("routes", "expected a map of route name -> {waypoints, speed, description}");
    } else {
      for (auto it = routes.begin(); it != routes.end(); ++it) {
        if (!it->first.IsScalar() || it->first.Scalar().empty()) {
          file.error(it->first.Mark(), "routes: route names must be plain strings");
          continue;
        }
        if (auto why = string_value_problem(it->first.Scalar())) {
          file.error(it->first.Mark(), "routes: a route name must be text, got " + *why);
          continue;
        }
        const std::string name = it->first.Scalar();
        const std::string key = "routes." + name;
        if (map.routes.count(name) != 0) {
          file.error(it->first.Mark(), key + ": duplicate route name");
          continue;
        }
        MapReader r(file, it->second, key, false);
        if (!r.valid()) continue;
        Route route;
        route.name = name;
        route.description = r.string("description", "");
        route.speed = r.optional_number("speed", Range::positive("m/s"));
        bool ok = true;
        const YAML::Mark wmark = r.has("waypoints") ? r.mark_of("waypoints") : r.mark();
        const YAML::Node wlist = r.has("waypoints") ? r.raw("waypoints") : YAML::Node();
        route.waypoints_N = read_points(file, r, "waypoints", ok, &route.waypoint_lines);
        r.finish();
        if (ok) validate_route(file, route, r.key_path("waypoints"), wlist, wmark);
        map.routes.emplace(name, std::move(route));
      }
    }
  }
  top.finish();
  file.throw_if_errors();
  return map;
}

bool point_in_polygon(const Eigen::Vector2d& p, const Polygon& poly) {
  // Even-odd rule: count crossings of a ray from p towards +y.
  bool inside = false;
  const std::size_t n = poly.vertices_N.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = poly.vertices_N[i];
    const Eigen::Vector2d& b = poly.vertices_N[j];
    if ((a.x() > p.x()) != (b.x() > p.x())) {
      const double y_at = a.y() + (p.x() - a.x()) * (b.y() - a.y()) / (b.x() - a.x());
      if (p.y() < y_at) inside = !inside;
    }
  }
  return inside;
}

double distance_to_boundary(const Eigen::Vector2d& p, const Polygon& poly) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.vertices_N.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d c =
        closest_on_segment(p, poly.vertices_N[i], poly.vertices_N[(i + 1) % n]);
    best = std::min(best, std::hypot(p.x() - c.x(), p.y() - c.y()));
  }
  return best;
}

QuayDistance distance_to_nearest_quay(const Eigen::Vector2d& p, const HarbourMap& map) {
  QuayDistance out;
  out.distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < map.quays.size(); ++k) {
    const Polygon& poly = map.quays[k];
    const std::size_t n = poly.vertices_N.size();
    if (n < 3) continue;
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d best_pt = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d c =
          closest_on_segment(p, poly.vertices_N[i], poly.vertices_N[(i + 1) % n]);
      const double d = std::hypot(p.x() - c.x(), p.y() - c.y());
      if (d < best) {
        best = d;
        best_pt = c;
      }
    }
    const double signed_d = point_in_polygon(p, poly) ? -best : best;
    if (signed_d < out.distance) {
      out.distance = signed_d;
      out.quay = k;
      out.nearest_N = best_pt;
    }
  }
  return out;
}

}  // namespace usvsim
