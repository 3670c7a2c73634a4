#include "usvsim/scenario.hpp"

#include <cmath>
#include <set>

#include "usvsim/scenario_fields.hpp"
#include "usvsim/yaml_reader.hpp"

namespace usvsim {

namespace {

constexpr int kMaxBaseDepth = 8;

// Each section reader takes the values already in `out` (from a base file or the
// defaults) as the defaults for this file, so a layered file only states what it changes.

void read_simulation(MapReader m, SimulationSpec& s) {
  read_fields(m, kSimulationFields, s);
  m.finish();
}

void read_waves(MapReader m, WavesSpec& w, double gravity) {
  read_fields(m, kWavesFields, w);
  if (m.has("gamma") && w.spectrum != hydro::SpectrumKind::Jonswap) {
    m.error("gamma", "only applies to spectrum: jonswap (spectrum is " +
                         std::string(to_string(w.spectrum)) + ")");
  }
  if (w.spectrum != hydro::SpectrumKind::None && !w.sea_state && !w.hs && !w.wind_speed) {
    m.error("", "spectrum " + std::string(to_string(w.spectrum)) +
                    " needs one of sea_state (0..6), hs (m) or wind_speed (m/s)");
  } else if (!m.file().has_errors()) {
    // The physical limits of the sea these values make (hydro/waves.hpp: Hs <= 20 m whatever
    // the form, steepness below 1/7), on the key that sets the offending number (the section
    // when it came from a base file).
    if (auto v = hydro::check_sea_limits(to_wave_spec(w, gravity))) {
      std::string key = v->field;  // the scenario key (hydro::kWaveSpecFields)
      if (key == "hs" && !w.hs && w.sea_state) key = "sea_state";
      if (key == "tp" && !m.has("tp")) key = m.has("hs") ? "hs" : "";
      if (!key.empty() && !m.has(key)) key.clear();
      m.error(key, v->message);
    }
  }
  m.finish();
}

void read_current(MapReader m, hydro::CurrentSpec& c) {
  read_fields(m, hydro::kCurrentSpecFields, c);
  m.finish();
}

void read_wind(MapReader m, hydro::WindSpec& w) {
  read_fields(m, hydro::kWindSpecFields, w);
  m.finish();
}

void read_environment(MapReader m, EnvironmentSpec& e) {
  read_fields(m, kEnvironmentFields, e);
  read_waves(m.map("waves"), e.waves, e.gravity);
  read_current(m.map("current"), e.current);
  read_wind(m.map("wind"), e.wind);
  m.finish();
}

void read_sensors(MapReader m, SensorSpec& s) {
  read_fields(m, kSensorFields, s);
  m.finish();
}

// Where a mark of the mission's file is, for the diagnostics compile() gives later.
Diagnostic mark_where(MapReader& m, const YAML::Mark& mk) {
  return Diagnostic{m.file().path().string(), mk.line + 1, mk.column + 1, ""};
}

// mission.waypoints: a list of at least 2 [x_north_m, y_east_m], each with where it is.
void read_waypoints(MapReader& m, MissionSpec& ms) {
  YAML::Node wps = m.raw("waypoints");
  ms.waypoints.clear();
  ms.waypoint_where.clear();
  if (!wps.IsSequence() || wps.size() < 2) {
    m.error("waypoints", "expected a list of at least 2 waypoints [x_north_m, y_east_m]");
    return;
  }
  for (size_t i = 0; i < wps.size(); ++i) {
    const std::string what = m.key_path("waypoints") + "[" + std::to_string(i) + "]";
    if (!wps[i].IsSequence() || wps[i].size() != 2) {
      m.file().error(wps[i].Mark(), what + ": expected [x_north_m, y_east_m]");
      continue;
    }
    auto x = scalar_number(m.file(), wps[i][0], what + "[0]", Range::any("m"));
    auto y = scalar_number(m.file(), wps[i][1], what + "[1]", Range::any("m"));
    if (x && y) {
      ms.waypoints.push_back({*x, *y});
      ms.waypoint_where.push_back(mark_where(m, wps[i].Mark()));
    }
  }
}

void read_mission(MapReader m, MissionSpec& ms) {
  ms.where = {m.file().path().string(), m.mark().line + 1, m.mark().column + 1, ""};
  if (m.has("map")) ms.map = m.file_path("map", false);
  // In a derived file, `route: ~` / `waypoints: ~` drop what the base gave, so that the
  // other can replace it (scenarios/README.md).
  const bool had_route = !ms.route.empty(), had_waypoints = !ms.waypoints.empty();
  bool route_null = false, waypoints_null = false;
  if (m.has("route") && !m.raw("route").IsNull())
    ms.route_where = mark_where(m, m.mark_of("route"));
  if (m.has("waypoints") && !m.raw("waypoints").IsNull())
    ms.route_where = mark_where(m, m.mark_of("waypoints"));
  if (m.has("route") && m.raw("route").IsNull()) {
    ms.route.clear();
    route_null = true;
  } else {
    ms.route = m.string("route", ms.route);
  }
  if (m.has("waypoints") && m.raw("waypoints").IsNull()) {
    ms.waypoints.clear();
    waypoints_null = true;
  } else if (m.has("waypoints")) {
    read_waypoints(m, ms);
  }
  read_fields(m, kMissionFields, ms);
  if (m.has("turning_radius")) {
    YAML::Node n = m.raw("turning_radius");
    if (n.IsScalar() && n.Scalar() == "auto") {
      ms.turning_radius.reset();
    } else {
      auto r =
          scalar_number(m.file(), n, m.key_path("turning_radius"),
                        Range{.lo = 0.0, .hi = 500.0, .lo_inclusive = false, .unit = "m, or auto"});
      if (r) ms.turning_radius = *r;
    }
  }
  if (m.has("quay_clearance")) {
    YAML::Node n = m.raw("quay_clearance");
    if (n.IsScalar() && n.Scalar() == "auto") {
      ms.quay_clearance.reset();
    } else if (auto c = scalar_number(m.file(), n, m.key_path("quay_clearance"),
                                      Range::closed(0.0, 1000.0, "m, or auto"))) {
      ms.quay_clearance = *c;
    }
  }
  if (m.has("route") && m.has("waypoints") && !route_null && !waypoints_null) {
    m.error("waypoints", "give either route (a name in the map) or waypoints, not both");
  } else if (!ms.route.empty() && !ms.waypoints.empty()) {
    // One of them came from the base: say how to replace it instead of ignoring one.
    if (had_route && m.has("waypoints")) {
      m.error("waypoints", "the base scenario sets route '" + ms.route +
                               "'; write `route: ~` next to waypoints to replace it");
    } else if (had_waypoints && m.has("route")) {
      m.error("route",
              "the base scenario sets waypoints; write `waypoints: ~` next to route to "
              "replace them");
    }
  }
  if (!ms.route.empty() && !ms.map) {
    m.error("route", "a named route needs mission.map (a harbour map file)");
  }
  m.finish();
}

void read_initial(MapReader m, InitialSpec& s) {
  if (m.has("x") || m.has("y")) s.where = mark_where(m, m.mark_of(m.has("x") ? "x" : "y"));
  read_fields(m, kInitialFields, s);
  m.finish();
}

void read_guidance(MapReader m, GuidanceParams& g) {
  read_fields(m, kGuidanceFields, g);
  m.finish();
}

// True when every key of the map `n` is a scalar (a name); a list or map as a key has no name.
bool scalar_keys(const YAML::Node& n) {
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (!it->first.IsScalar()) return false;
  }
  return true;
}

void read_controller(MapReader m, std::optional<ControllerSpec>& out) {
  ControllerSpec c = out.value_or(ControllerSpec{});
  c.where = {m.file().path().string(), m.mark().line + 1, m.mark().column + 1, ""};
  const std::string previous_plugin = c.plugin;
  c.plugin = m.string("plugin", c.plugin);
  // A different plugin starts from an empty config: gains of one controller never leak
  // into another's (each plugin rejects keys it does not know).
  if (c.plugin != previous_plugin) c.config_yaml.clear();
  if (c.plugin.empty())
    m.error("", "missing required key 'plugin' (a controller plugin name, e.g. adrc)");
  if (m.has("config")) {
    YAML::Node cfg = m.raw("config");
    if (!cfg.IsMap() && !cfg.IsNull()) {
      m.error("config", "expected a map of controller parameters");
    } else {
      // Layered configs merge key by key with the base's config.
      YAML::Node merged =
          c.config_yaml.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(c.config_yaml);
      if (cfg.IsMap()) {
        for (auto it = cfg.begin(); it != cfg.end(); ++it) {
          if (!it->first.IsScalar() || (it->second.IsMap() && !scalar_keys(it->second))) {
            m.error("config", "controller parameter names must be plain keys, not lists or maps");
            break;
          }
          const std::string key = it->first.as<std::string>();
          if (it->second.IsMap() && merged[key].IsMap()) {
            for (auto jt = it->second.begin(); jt != it->second.end(); ++jt) {
              merged[key][jt->first.as<std::string>()] = jt->second;  // by value, not node identity
            }
          } else {
            merged[key] = it->second;
          }
        }
      }
      YAML::Emitter em;
      em << YAML::Flow << merged;
      c.config_yaml = em.c_str();
    }
  }
  if (c.config_yaml.empty()) c.config_yaml = "{}";
  m.finish();
  out = std::move(c);
}

void read_allocation(MapReader m, AllocationSpec& a) {
  read_fields(m, kAllocationFields, a);
  m.finish();
}

void read_thrust_program(MapReader m, std::optional<ThrustProgram>& out) {
  ThrustProgram p = out.value_or(ThrustProgram{});
  p.interpolation = m.enum_choice("interpolation", p.interpolation);
  if (m.has("commands")) {
    YAML::Node cmds = m.raw("commands");
    p.commands.clear();
    if (!cmds.IsSequence() || cmds.size() == 0) {
      m.error("commands", "expected a non-empty list of {t: s, thrust: [N, ...]}");
    } else {
      double last_t = -1.0;
      for (size_t i = 0; i < cmds.size(); ++i) {
        MapReader c(m.file(), cmds[i], m.key_path("commands") + "[" + std::to_string(i) + "]",
                    false);
        if (!c.valid()) continue;
        ThrustCommand tc;
        tc.where = {m.file().path().string(), cmds[i].Mark().line + 1, cmds[i].Mark().column + 1,
                    ""};
        tc.t = c.required_number("t", Range::non_negative("s"));
        YAML::Node th = c.raw("thrust");
        if (!th.IsSequence() || th.size() == 0) {
          c.error(th.IsDefined() ? "thrust" : "",
                  th.IsDefined() ? "expected a list of thrusts in N, one per thruster"
                                 : "missing required key 'thrust' (a list of N)");
        } else {
          for (size_t k = 0; k < th.size(); ++k) {
            auto v =
                scalar_number(m.file(), th[k], c.key_path("thrust") + "[" + std::to_string(k) + "]",
                              Range::closed(-10000.0, 10000.0, "N"));
            tc.thrust.push_back(v.value_or(0.0));
          }
        }
        if (tc.t <= last_t)
          c.error("t",
                  "times must increase strictly (previous t = " + std::to_string(last_t) + ")");
        last_t = tc.t;
        c.finish();
        p.commands.push_back(std::move(tc));
      }
    }
  } else if (p.commands.empty()) {
    m.error("", "missing required key 'commands' (a list of {t: s, thrust: [N, ...]})");
  }
  m.finish();
  out = std::move(p);
}

void read_output(MapReader m, OutputSpec& o) {
  read_fields(m, kOutputFields, o);
  if (m.has("channels")) {
    YAML::Node ch = m.raw("channels");
    // `forces` (each force term's wrench) is not part of `all`: it is wide and for diagnosis.
    static const std::set<std::string> known{"all",     "pose",        "velocity", "thrusters",
                                             "control", "environment", "forces"};
    o.channels.clear();
    if (!ch.IsSequence() || ch.size() == 0) {
      m.error("channels",
              "expected a non-empty list of: all, pose, velocity, thrusters, control, environment, "
              "forces");
    } else {
      for (size_t i = 0; i < ch.size(); ++i) {
        if (!ch[i].IsScalar() || known.count(ch[i].Scalar()) == 0) {
          m.file().error(ch[i].Mark(), m.key_path("channels") + "[" + std::to_string(i) +
                                           "]: expected one of all, pose, velocity, thrusters, "
                                           "control, environment, forces");
        } else {
          o.channels.push_back(ch[i].Scalar());
        }
      }
    }
  }
  m.finish();
}

void read_render(MapReader m, RenderSpec& r) {
  r.camera = m.choice("camera", r.camera, {"chase", "top", "fixed"});
  if (m.has("fixed_camera_position")) {
    r.fixed_camera_position = m.number_list("fixed_camera_position", 3, Range::any("m"), false);
  }
  m.finish();
}

// Reads one file's keys over `spec`. `depth` guards against base cycles.
void read_file(const std::filesystem::path& path, ScenarioSpec& spec,
               std::vector<Diagnostic>& diags, int depth, bool is_overlay) {
  YamlFile file(path);
  if (!file.ok()) {
    for (auto& d : file.diagnostics()) diags.push_back(d);
    return;
  }
  MapReader root(file, file.root(), "", false);
  if (root.has("base")) {
    auto base = root.file_path("base", false);
    if (base) {
      if (depth >= kMaxBaseDepth) {
        root.error("base", "too many nested base files (more than " +
                               std::to_string(kMaxBaseDepth) + "; a cycle?)");
      } else {
        read_file(*base, spec, diags, depth + 1, is_overlay);
      }
    }
  }
  spec.name = root.string("name", spec.name);
  spec.description = root.string("description", spec.description);
  spec.seed = root.seed("seed", spec.seed);
  if (root.has("vessel")) {
    if (auto v = root.file_path("vessel", false)) spec.vessel = *v;
  }
  if (root.has("simulation")) read_simulation(root.map("simulation"), spec.simulation);
  if (root.has("environment")) read_environment(root.map("environment"), spec.environment);
  if (root.has("sensors")) read_sensors(root.map("sensors"), spec.sensors);
  if (root.has("mission")) {
    MissionSpec ms = spec.mission.value_or(MissionSpec{});
    read_mission(root.map("mission"), ms);
    spec.mission = std::move(ms);
  }
  if (root.has("initial")) read_initial(root.map("initial"), spec.initial);
  if (root.has("guidance")) read_guidance(root.map("guidance"), spec.guidance);
  if (root.has("controller")) {
    YAML::Node n = root.raw("controller");
    if (n.IsNull()) {
      spec.controller.reset();  // `controller: null` removes a base's controller
    } else {
      read_controller(MapReader(file, n, "controller", false), spec.controller);
    }
  }
  if (root.has("allocation")) read_allocation(root.map("allocation"), spec.allocation);
  if (root.has("thrust_program")) {
    YAML::Node n = root.raw("thrust_program");
    if (n.IsNull()) {
      spec.thrust_program.reset();
    } else {
      read_thrust_program(MapReader(file, n, "thrust_program", false), spec.thrust_program);
    }
  }
  if (root.has("output")) read_output(root.map("output"), spec.output);
  if (root.has("render")) read_render(root.map("render"), spec.render);
  root.finish();
  for (auto& d : file.diagnostics()) diags.push_back(d);
}

}  // namespace

hydro::WaveSpec to_wave_spec(const WavesSpec& w, double g) {
  hydro::WaveSpec ws;
  ws.kind = w.spectrum;
  if (w.hs) {
    ws.hs = *w.hs;
  } else if (w.sea_state) {
    ws.hs = hydro::douglas_sea_state_hs(*w.sea_state);
  }
  if (w.tp) ws.tp = *w.tp;
  if (w.wind_speed && !w.hs && !w.sea_state) ws.wind_speed_19_5 = *w.wind_speed;
  ws.gamma = w.gamma;
  ws.from_deg = w.from_deg;
  ws.spreading_s = w.spreading_s;
  ws.n_components = w.components;
  ws.g = g;
  return ws;
}

void check_scenario(const ScenarioSpec& spec, std::vector<Diagnostic>& diags) {
  const std::string f = spec.file.string();
  auto err = [&](const std::string& msg) { diags.push_back({f, 0, 0, msg}); };
  if (spec.name.empty()) err("missing required key 'name' (a string)");
  if (spec.vessel.empty())
    err("missing required key 'vessel' (path to a vessel asset, relative to the scenario)");
  if (spec.controller && spec.thrust_program) {
    err("give either controller (closed loop) or thrust_program (open loop), not both");
  }
  if (!spec.controller && !spec.thrust_program) {
    err("missing 'controller' (closed loop) or 'thrust_program' (open loop)");
  }
  if (spec.controller && !spec.mission) err("a controller needs a 'mission' (route to follow)");
  if (spec.mission && spec.mission->route.empty() && spec.mission->waypoints.empty()) {
    err("mission: give a route name (with map) or a waypoints list");
  }
  const double ratio = spec.simulation.controller_period / spec.simulation.dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-6) {
    err("simulation.controller_period (" + std::to_string(spec.simulation.controller_period) +
        " s) must be a whole multiple of simulation.dt (" + std::to_string(spec.simulation.dt) +
        " s)");
  }
  if (spec.output.telemetry_rate * spec.simulation.dt > 1.0 + 1e-9) {
    err("output.telemetry_rate exceeds the physics rate 1/simulation.dt");
  }
}

ScenarioSpec load_scenario(const std::filesystem::path& path,
                           const std::vector<std::filesystem::path>& overlays) {
  ScenarioSpec spec;
  spec.file = path;
  std::vector<Diagnostic> diags;
  read_file(path, spec, diags, 0, false);
  for (const auto& o : overlays) read_file(o, spec, diags, 0, true);
  if (diags.empty()) check_scenario(spec, diags);
  if (!diags.empty()) throw ConfigError(std::move(diags));
  return spec;
}

bool is_suite_file(const std::filesystem::path& path) {
  YamlFile file(path);
  return file.ok() && file.root().IsMap() && file.root()["cases"].IsDefined();
}

SuiteSpec load_suite(const std::filesystem::path& path) {
  YamlFile file(path);
  SuiteSpec s;
  s.file = path;
  if (file.ok()) {
    MapReader root(file, file.root(), "", false);
    s.name = root.required_string("name");
    s.repetitions = static_cast<int>(root.integer("repetitions", s.repetitions, 1, 1000));
    s.seed = root.seed("seed", s.seed);
    if (auto d = root.optional_number("duration", Range::positive("s"))) s.duration = *d;
    auto read_list = [&](const std::string& key, auto&& fn) {
      YAML::Node n = root.raw(key);
      // IsDefined() first: a missing key can give an invalid node, on which IsSequence()
      // throws yaml-cpp's InvalidNode instead of our message (found by tests/fuzz).
      if (!n.IsDefined()) {
        root.error("", "missing required key '" + key + "' (a list)");
        return;
      }
      if (!n.IsSequence() || n.size() == 0) {
        root.error(key, "expected a non-empty list");
        return;
      }
      for (size_t i = 0; i < n.size(); ++i) {
        MapReader e(file, n[i], key + "[" + std::to_string(i) + "]", false);
        if (e.valid()) fn(e);
      }
    };
    std::set<std::string> names;
    read_list("cases", [&](MapReader& e) {
      SuiteCase c;
      c.name = e.required_string("name");
      if (auto p = e.file_path("scenario", true)) c.scenario = *p;
      if (!names.insert("case:" + c.name).second)
        e.error("name", "duplicate case name '" + c.name + "'");
      e.finish();
      s.cases.push_back(c);
    });
    read_list("controllers", [&](MapReader& e) {
      SuiteController c;
      c.name = e.required_string("name");
      if (auto p = e.file_path("file", true)) c.file = *p;
      if (!names.insert("ctrl:" + c.name).second)
        e.error("name", "duplicate controller name '" + c.name + "'");
      e.finish();
      s.controllers.push_back(c);
    });
    root.finish();
  }
  file.throw_if_errors();
  return s;
}

hydro::FluidProperties fluid_properties(const EnvironmentSpec& env) {
  hydro::FluidProperties fluid;
  fluid.rho = env.water_density;
  fluid.nu = env.kinematic_viscosity;
  fluid.g = env.gravity;
  return fluid;
}

}  // namespace usvsim
