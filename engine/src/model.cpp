#include "usvsim/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "usvsim/hydro/rng.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/vessel_asset.hpp"

namespace usvsim {

namespace {

Diagnostic at(const Diagnostic& where, std::string message) {
  Diagnostic d = where;
  d.message = std::move(message);
  return d;
}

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

std::shared_ptr<const Model> compile(const ScenarioSpec& spec) {
  auto m = std::make_shared<Model>();
  m->spec = spec;
  std::vector<Diagnostic> diags;
  const Diagnostic top{spec.file.string(), 0, 0, ""};

  // Vessel asset (its own file, its own diagnostics).
  try {
    hydro::FluidProperties fluid;
    fluid.rho = spec.environment.water_density;
    fluid.nu = spec.environment.kinematic_viscosity;
    fluid.g = spec.environment.gravity;
    m->vessel = load_vessel(spec.vessel, fluid);
  } catch (const ConfigError& e) {
    diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
  }

  // Waves, current, wind.
  try {
    hydro::WaveSpec ws = to_wave_spec(spec.environment.waves, spec.environment.gravity);
    ws.depth_ref = std::max(0.0, 0.5 * m->vessel.draft);
    if (ws.kind != hydro::SpectrumKind::None && (ws.hs > 0.0 || ws.wind_speed_19_5 > 0.0)) {
      m->waves = hydro::WaveField::build(ws, hydro::stream_seed(spec.seed, "waves"));
    }
  } catch (const std::exception& e) {
    diags.push_back(at(top, std::string("environment.waves: ") + e.what()));
  }
  m->current.speed = spec.environment.current.speed;
  m->current.from_deg = spec.environment.current.from_deg;
  m->current.reference_depth = spec.environment.current.reference_depth;
  m->current.profile =
      spec.environment.current.profile == "linear"      ? hydro::CurrentSpec::Profile::Linear
      : spec.environment.current.profile == "power-law" ? hydro::CurrentSpec::Profile::PowerLaw
                                                        : hydro::CurrentSpec::Profile::Uniform;
  m->wind.speed = spec.environment.wind.speed;
  m->wind.from_deg = spec.environment.wind.from_deg;
  m->wind.gust_sigma = spec.environment.wind.gust_sigma;
  m->wind.gust_tau = spec.environment.wind.gust_tau;
  m->wind.air_density = spec.environment.air_density;

  // Mission: map, route, path.
  std::vector<Vec2N> waypoints;
  if (spec.mission) {
    const MissionSpec& ms = *spec.mission;
    m->mission_speed = ms.speed;
    if (ms.map) {
      try {
        m->map = load_map(*ms.map);
      } catch (const ConfigError& e) {
        diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
      }
    }
    if (!ms.route.empty() && m->map) {
      auto it = m->map->routes.find(ms.route);
      if (it == m->map->routes.end()) {
        std::string names;
        for (const auto& [k, v] : m->map->routes) names += (names.empty() ? "" : ", ") + k;
        diags.push_back(at(ms.where, "mission.route: no route '" + ms.route + "' in map " +
                                         ms.map->string() + " (routes: " + names + ")"));
      } else {
        waypoints = it->second.waypoints;
      }
    } else {
      for (const auto& w : ms.waypoints) waypoints.push_back({w.x, w.y});
    }
    if (waypoints.size() >= 2) {
      const double radius = ms.turning_radius.value_or(auto_turning_radius(ms.speed));
      try {
        m->route = build_route_path(waypoints, radius);
        m->warnings = m->route->warnings;
      } catch (const PathError& e) {
        diags.push_back(
            at(ms.where, "mission: waypoint " + std::to_string(e.waypoint()) + ": " + e.what()));
      }
    }
    if (m->route && m->map && diags.empty()) {
      if (auto d = check_quay_clearance(ms, *m->map, waypoints, m->route->path,
                                        ms.quay_clearance.value_or(m->vessel.length_oa)))
        diags.push_back(std::move(*d));
    }
  }

  // Guidance.
  m->guidance.law = spec.guidance.law;
  m->guidance.period = spec.guidance.l1_period;
  m->guidance.damping = spec.guidance.l1_damping;
  m->guidance.min_l1 = spec.guidance.min_l1_distance;
  m->guidance.corner_lateral_accel = spec.guidance.corner_lateral_accel;
  m->guidance.min_speed_fraction = spec.guidance.min_speed_fraction;
  m->guidance.crab_compensation = spec.guidance.crab;
  m->guidance.crab_filter_time = spec.guidance.crab_filter_time;
  m->guidance.heading_lead_time = spec.guidance.heading_lead_time;
  if (spec.mission) m->guidance.tracker.end_tolerance = spec.mission->arrival_tolerance;

  // Start pose: explicit, else the path start, else the origin heading north.
  Pose2N start;
  if (m->route) start = m->route->path.start();
  if (spec.initial.x) start.x = *spec.initial.x;
  if (spec.initial.y) start.y = *spec.initial.y;
  if (spec.initial.heading_deg) start.psi = *spec.initial.heading_deg * hydro::kDegToRad;
  m->start = start;
  m->start_speed = spec.initial.speed;

  // Allocation geometry from the vessel's thruster layout.
  m->mixer = MixerParams{m->vessel.mixer.alpha, m->vessel.mixer.x_bt, m->vessel.mixer.y_st};
  for (const auto& t : m->vessel.thrusters) {
    ThrusterAxis a;
    a.x = t.position_B.x() - m->vessel.r_cg_B.x();
    a.y = t.position_B.y() - m->vessel.r_cg_B.y();
    // Horizontal part of the unit direction: what acts in surge, sway and yaw.
    a.dx = t.direction_B.x();
    a.dy = t.direction_B.y();
    a.min = t.min_thrust;
    a.max = t.max_thrust;
    m->thruster_axes.push_back(a);
  }
  for (size_t i = 0; i < 3 && i < m->thruster_axes.size(); ++i) {
    m->exact_mixer.thrusters[i] = m->thruster_axes[i];
  }
  m->exact_mixer.weights = spec.allocation.weights;
  m->delay.enabled = spec.allocation.delay_compensation;
  m->delay.tau_d = spec.allocation.tau_d;
  m->delay.lead_ratio = spec.allocation.lead_ratio;

  const size_t n_thr = m->vessel.thrusters.size();
  if (n_thr > USVSIM_MAX_THRUSTERS) {
    diags.push_back(at(top, "vessel " + spec.vessel.string() + " has " + std::to_string(n_thr) +
                                " thrusters; the controller ABI carries at most " +
                                std::to_string(USVSIM_MAX_THRUSTERS)));
  }
  if (spec.controller) {
    if (spec.allocation.mixer != MixerChoice::None && n_thr != 3 && diags.empty()) {
      diags.push_back(at(spec.controller->where,
                         std::string("allocation.mixer: the ") +
                             (spec.allocation.mixer == MixerChoice::Exact ? "exact" : "paper's") +
                             " mixer needs 3 thrusters [stern left, stern right, bow]; vessel " +
                             spec.vessel.string() + " has " + std::to_string(n_thr) +
                             " (use mixer: none with a plugin that returns thrusts)"));
    }
    try {
      (void)find_plugin(spec.controller->plugin);
    } catch (const std::exception& e) {
      diags.push_back(at(spec.controller->where, std::string("controller.plugin: ") + e.what()));
    }
  }
  if (spec.thrust_program && n_thr > 0) {
    for (size_t i = 0; i < spec.thrust_program->commands.size(); ++i) {
      const auto& c = spec.thrust_program->commands[i];
      if (c.thrust.size() != n_thr) {
        diags.push_back(at(c.where, "thrust_program.commands[" + std::to_string(i) +
                                        "].thrust: expected " + std::to_string(n_thr) +
                                        " values (one per thruster of " + m->vessel.name +
                                        "), got " + std::to_string(c.thrust.size())));
      }
    }
  }
  if (!diags.empty()) throw ConfigError(std::move(diags));
  return m;
}

}  // namespace usvsim
