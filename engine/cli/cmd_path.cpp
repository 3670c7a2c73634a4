// usvsim path: print a route's path (straight legs joined by tangent arcs) or one Dubins path
// between two poses as JSON, and optionally draw it over the harbour map (--plot FILE.png,
// through tools/plot_path.py).
//
//   usvsim path SCENARIO [--radius R|auto] [--speed U]           (the scenario's route)
//   usvsim path --map FILE --route NAME [--radius R|auto] [--speed U] [--plot FILE.png]
//   usvsim path --from X,Y,PSI_DEG --to X,Y,PSI_DEG --radius R|auto [--speed U] [--map FILE]
//
// JSON: kind, source, speed, radius, radius_rule, waypoints, corners, warnings, segments
// (type line|left|right, start/end [x, y, psi_deg], length, s0; arcs: centre, radius,
// angle_deg), total_length, and with a map: clearance (min distance to the quays) and the
// quay polygons (for plotting). Positions in metres in N (x north, y east), psi_deg clockwise
// from north in [0, 360).

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "python_tool.hpp"
#include "usvsim/dubins.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/map.hpp"
#include "usvsim/mission.hpp"
#include "usvsim/path.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/telemetry.hpp"
#include "usvsim/vessel_asset.hpp"
#include "usvsim/yaml_reader.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // keeps the documented key order

using usvsim::hydro::kPi;
constexpr double kDefaultMissionSpeed = 1.4;  // m/s, the paper's mission speed

double r6(double v) { return std::round(v * 1e6) / 1e6; }
double deg360(double rad) {
  double d = rad * 180.0 / kPi;
  d = std::fmod(d, 360.0);
  if (d < 0.0) d += 360.0;
  if (d >= 360.0 - 5e-7) d = 0.0;
  return r6(d);
}
json pose_json(const usvsim::Pose2N& p) { return json::array({r6(p.x), r6(p.y), deg360(p.psi)}); }

// Strict number parse: the whole text must be a finite number.
std::optional<double> parse_double(const std::string& s) {
  if (s.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

usvsim::Pose2N parse_pose(const std::string& text, const char* what) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) parts.push_back(item);
  std::vector<double> v;
  for (const auto& p : parts) {
    const auto d = parse_double(p);
    if (!d) break;
    v.push_back(*d);
  }
  if (parts.size() != 3 || v.size() != 3) {
    throw std::runtime_error(std::string(what) +
                             ": expected X,Y,PSI_DEG (three numbers: m north, " +
                             "m east, degrees clockwise from north), got '" + text + "'");
  }
  return {v[0], v[1], v[2] * kPi / 180.0};
}

json segments_json(const usvsim::Path& path) {
  json segs = json::array();
  for (const auto& s : path.segments()) {
    json j;
    j["type"] = usvsim::segment_type_name(s.type);
    j["start"] = pose_json(s.start);
    j["end"] = pose_json(s.end);
    j["length"] = r6(s.length);
    j["s0"] = r6(s.s0);
    if (s.type != usvsim::SegmentType::Line) {
      j["centre"] = json::array({r6(s.centre_N.x()), r6(s.centre_N.y())});
      j["radius"] = r6(s.radius);
      j["angle_deg"] = r6(s.angle() * 180.0 / kPi);
    }
    segs.push_back(j);
  }
  return segs;
}

void add_map_json(json& out, const usvsim::HarbourMap& map, const usvsim::Path& path) {
  json quays = json::array();
  for (const auto& q : map.quays) {
    json v = json::array();
    for (const auto& p : q.vertices_N) v.push_back(json::array({r6(p.x()), r6(p.y())}));
    quays.push_back({{"name", q.name}, {"vertices", v}});
  }
  out["map"] = {{"name", map.name}, {"file", map.file.string()}, {"quays", quays}};
  if (!map.quays.empty()) {
    const auto c = usvsim::min_clearance(path, map);
    out["clearance"] = {{"min_m", r6(c.min_distance)},
                        {"s", r6(c.s)},
                        {"at", json::array({r6(c.where_N.x()), r6(c.where_N.y())})},
                        {"quay", map.quays[c.quay].name}};
  }
}

int run_plot(const json& doc, const fs::path& png) {
  const auto script = usvsim::cli::find_tool("plot_path.py");
  if (!script) {
    std::fprintf(stderr, "usvsim path: error: tools/plot_path.py not found (looked in %s)\n",
                 usvsim::cli::tool_search_path_text().c_str());
    return 1;
  }
  // The JSON goes through a temporary file next to the picture.
  const fs::path tmp = png.string() + ".path.json";
  try {
    usvsim::write_file_checked(tmp, doc.dump(1));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "usvsim path: error: %s\n", e.what());
    return 1;
  }
  const int rc =
      usvsim::cli::run_python_tool("usvsim path", *script, {tmp.string(), "--out", png.string()});
  std::error_code ec;
  fs::remove(tmp, ec);
  if (rc != 0) return 1;
  std::fprintf(stderr, "usvsim path: wrote %s\n", png.c_str());
  return 0;
}

struct Options {
  std::string scenario;
  std::string map;
  std::string route;
  std::string radius = "auto";
  std::optional<double> speed;
  std::string from;
  std::string to;
  std::string plot;
  std::string output;
};

// Radius from "auto" or a number; `rule` describes how it was chosen.
double resolve_radius(const std::string& text, double speed, std::string& rule) {
  if (text == "auto") {
    const double r = usvsim::auto_turning_radius(speed);
    std::ostringstream os;
    os << "auto: " << usvsim::auto_turning_radius_rule() << ", at U = " << speed << " m/s";
    rule = os.str();
    return r;
  }
  const auto v = parse_double(text);
  if (!v || *v <= 0.0) {
    throw std::runtime_error("--radius: expected a number > 0 (m) or 'auto', got '" + text + "'");
  }
  rule = "given";
  return *v;
}

void print_config_error(const usvsim::ConfigError& e) {
  for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.str().c_str());
}

// Exactly one source of the path (scenario, map route or two poses); 2 and a message if not.
int check_sources(const Options& o) {
  const bool two_poses = !o.from.empty() || !o.to.empty();
  const int sources =
      (o.scenario.empty() ? 0 : 1) + (o.route.empty() ? 0 : 1) + (two_poses ? 1 : 0);
  if (sources != 1) {
    std::fprintf(stderr,
                 "usvsim path: error: give exactly one of SCENARIO, --map FILE --route NAME, "
                 "or --from X,Y,PSI_DEG --to X,Y,PSI_DEG\n");
    return 2;
  }
  if (two_poses && (o.from.empty() || o.to.empty())) {
    std::fprintf(stderr, "usvsim path: error: --from and --to go together\n");
    return 2;
  }
  if (!o.route.empty() && o.map.empty()) {
    std::fprintf(stderr, "usvsim path: error: --route needs --map FILE\n");
    return 2;
  }
  return 0;
}

// The shortest Dubins path between --from and --to, with the document's fields for it.
usvsim::Path dubins_doc(const Options& o, json& doc) {
  const usvsim::Pose2N a = parse_pose(o.from, "--from");
  const usvsim::Pose2N b = parse_pose(o.to, "--to");
  if (o.radius == "auto" && !o.speed) {
    throw std::runtime_error("--from/--to: give --radius R (m), or --radius auto with --speed U");
  }
  const double speed = o.speed.value_or(kDefaultMissionSpeed);
  std::string rule;
  const double r = resolve_radius(o.radius, speed, rule);
  const auto all = usvsim::dubins_all(a, b, r);
  const usvsim::DubinsPath best = usvsim::dubins_shortest(a, b, r);
  json cand = json::object();
  for (std::size_t i = 0; i < all.size(); ++i) {
    cand[usvsim::dubins_word_name(usvsim::kDubinsWords[i])] =
        all[i] ? json(r6(all[i]->length())) : json(nullptr);
  }
  doc["kind"] = "dubins";
  doc["source"] = {{"from", pose_json(a)}, {"to", pose_json(b)}};
  if (o.speed) doc["speed"] = *o.speed;
  doc["radius"] = r6(r);
  doc["radius_rule"] = rule;
  doc["waypoints"] =
      json::array({json::array({r6(a.x), r6(a.y)}), json::array({r6(b.x), r6(b.y)})});
  doc["dubins"] = {
      {"word", usvsim::dubins_word_name(best.word)},
      {"lengths", json::array({r6(best.lengths[0]), r6(best.lengths[1]), r6(best.lengths[2])})},
      {"candidates", cand}};
  doc["warnings"] = json::array();
  return best.to_path();
}

// The scenario's mission, resolved as compile() resolves it, with its map (if any) into `map`.
usvsim::ResolvedMission scenario_mission(const Options& o, std::optional<double> radius_override,
                                         std::optional<usvsim::HarbourMap>& map) {
  const usvsim::ScenarioSpec spec = usvsim::load_scenario(o.scenario);
  if (!spec.mission) {
    throw std::runtime_error(o.scenario + ": the scenario has no mission (no route to show)");
  }
  double length_oa = 0.0;
  try {
    length_oa =
        usvsim::load_vessel(spec.vessel, usvsim::fluid_properties(spec.environment)).length_oa;
  } catch (const usvsim::ConfigError&) {
    length_oa = 0.0;  // the vessel's own errors belong to `validate`; no clearance default
  }
  std::vector<usvsim::Diagnostic> diags;
  usvsim::ResolvedMission rm =
      usvsim::resolve_mission(*spec.mission, length_oa, diags, {o.speed, radius_override},
                              /*clearance_is_error=*/false);
  if (!diags.empty()) throw usvsim::ConfigError(diags);
  if (!rm.route) {
    throw std::runtime_error(o.scenario + ": the mission has fewer than 2 waypoints");
  }
  if (rm.map) map = rm.map;
  if (rm.clearance_problem) rm.route->warnings.push_back(rm.clearance_problem->str());
  return rm;
}

// A map route on its own: the same resolution, with the map's speed as the mission's.
usvsim::ResolvedMission map_route_mission(const Options& o, std::optional<double> radius_override,
                                          const usvsim::HarbourMap& map) {
  const auto it = map.routes.find(o.route);
  if (it == map.routes.end()) {
    std::string names;
    for (const auto& [n, r] : map.routes) names += (names.empty() ? "" : ", ") + n;
    throw std::runtime_error("map " + o.map + " has no route '" + o.route +
                             "' (routes: " + (names.empty() ? "none" : names) + ")");
  }
  usvsim::MissionSpec ms;
  ms.map = o.map;
  ms.route = o.route;
  ms.speed = it->second.speed.value_or(kDefaultMissionSpeed);
  ms.where = usvsim::Diagnostic{o.map, 0, 0, ""};
  std::vector<usvsim::Diagnostic> diags;
  usvsim::ResolvedMission rm = usvsim::resolve_mission(ms, 0.0, diags, {o.speed, radius_override},
                                                       /*clearance_is_error=*/false);
  if (!diags.empty()) throw usvsim::ConfigError(diags);
  rm.clearance_problem.reset();  // no vessel: no clearance rule to apply
  return rm;
}

// The route's path (scenario or map route), with the document's fields for it. The scenario's
// mission resolves exactly as compile() resolves it (mission.hpp); a path that breaks the quay
// clearance is shown with a warning instead of refused.
usvsim::Path route_doc(const Options& o, std::optional<usvsim::HarbourMap>& map, json& doc) {
  std::optional<double> radius_override;
  if (o.radius != "auto") {
    std::string unused;
    radius_override = resolve_radius(o.radius, 1.0, unused);
  }
  const usvsim::ResolvedMission rm = !o.scenario.empty()
                                         ? scenario_mission(o, radius_override, map)
                                         : map_route_mission(o, radius_override, *map);
  const usvsim::RoutePath& rp = *rm.route;
  doc["kind"] = "route";
  doc["source"] = {{"scenario", o.scenario}, {"route", rm.route_name}};
  doc["speed"] = rm.speed;
  doc["radius"] = r6(rm.turning_radius);
  doc["radius_rule"] = rm.radius_rule;
  json wps = json::array();
  for (const auto& w : rm.waypoints_N) wps.push_back(json::array({r6(w.x()), r6(w.y())}));
  doc["waypoints"] = wps;
  json corners = json::array();
  for (const auto& c : rp.corners) {
    corners.push_back({{"waypoint", c.waypoint},
                       {"turn_deg", r6(c.turn * 180.0 / kPi)},
                       {"radius", r6(c.radius)},
                       {"tangent_length", r6(c.tangent_length)},
                       {"reduced", c.reduced}});
  }
  doc["corners"] = corners;
  doc["warnings"] = rp.warnings;
  for (const auto& w : rp.warnings) std::fprintf(stderr, "usvsim path: warning: %s\n", w.c_str());
  return rp.path;
}

// The JSON to stdout or --output, then the picture if --plot asks for one.
int write_doc(const Options& o, const json& doc) {
  const std::string text = doc.dump(2) + "\n";
  if (o.output.empty() || o.output == "-") {
    const bool written = std::fwrite(text.data(), 1, text.size(), stdout) == text.size();
    if (!usvsim::cli::flush_stdout("path", written ? 0 : errno)) return 1;
  } else {
    try {
      usvsim::write_file_checked(o.output, text);  // names the file and errno
    } catch (const std::exception& e) {
      std::fprintf(stderr, "usvsim path: error: %s\n", e.what());
      return 1;
    }
  }
  if (!o.plot.empty()) return run_plot(doc, o.plot);
  return 0;
}

int run(const Options& o) {
  if (const int rc = check_sources(o); rc != 0) return rc;
  json doc;
  std::optional<usvsim::HarbourMap> map;
  try {
    if (!o.map.empty()) map = usvsim::load_map(o.map);
    const bool two_poses = !o.from.empty();
    const usvsim::Path path = two_poses ? dubins_doc(o, doc) : route_doc(o, map, doc);
    doc["segments"] = segments_json(path);
    doc["total_length"] = r6(path.length());
    if (map) add_map_json(doc, *map, path);
  } catch (const usvsim::ConfigError& e) {
    print_config_error(e);
    return 2;  // bad input (README: exit codes)
  } catch (const std::exception& e) {
    std::fprintf(stderr, "usvsim path: error: %s\n", e.what());
    return 1;
  }
  return write_doc(o, doc);
}

usvsim::cli::CommandRegistrar reg{
    "path", 40, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto* sub = app.add_subcommand(
          "path", "Print a route's path (legs joined by turning arcs) or a Dubins path as JSON");
      auto o = std::make_shared<Options>();
      sub->add_option("SCENARIO", o->scenario, "scenario file whose route to show");
      sub->add_option("--map", o->map, "harbour map file (assets/maps/*.yaml)");
      sub->add_option("--route", o->route, "route name in the map");
      sub->add_option("--radius", o->radius,
                      "turning radius in m, or 'auto' (" + usvsim::auto_turning_radius_rule() + ")")
          ->default_val("auto");
      sub->add_option("--speed", o->speed, "mission speed in m/s (default: the route's, else 1.4)");
      sub->add_option("--from", o->from,
                      "start pose X,Y,PSI_DEG (m north, m east, deg from north)");
      sub->add_option("--to", o->to, "goal pose X,Y,PSI_DEG");
      sub->add_option("--plot", o->plot, "draw the path over the map into this PNG");
      sub->add_option("-o,--output", o->output, "write the JSON here instead of stdout");
      return [o, sub]() -> int {
        using namespace usvsim::cli;
        auto given = [&](const char* opt) { return sub->get_option(opt)->count() > 0; };
        // The same checks and messages as run and bench (cli_checks.hpp).
        if (o->speed && !check_positive("path", "--speed", *o->speed, "m/s")) return 2;
        if (o->radius != "auto") {
          const auto r = parse_double(o->radius);
          if (!r || !(*r > 0.0)) {
            std::fprintf(stderr,
                         "path: --radius must be a finite number of m > 0, or auto (got '%s')\n",
                         o->radius.c_str());
            return 2;
          }
        }
        for (const auto* pose : {&o->from, &o->to}) {
          if (pose->empty()) continue;
          try {
            (void)parse_pose(*pose, pose == &o->from ? "--from" : "--to");
          } catch (const std::exception& e) {
            std::fprintf(stderr, "path: %s\n", e.what());
            return 2;
          }
        }
        if ((given("--plot") && !check_not_empty("path", "--plot", o->plot)) ||
            (given("--output") && !check_not_empty("path", "--output", o->output)))
          return 2;
        return run(*o);
      };
    }};

}  // namespace
