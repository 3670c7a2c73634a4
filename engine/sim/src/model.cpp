#include "usvsim/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "usvsim/hydro/rng.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/mission.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/vessel_asset.hpp"

namespace usvsim {

namespace {

// The wave components of the seed's `waves` stream; none in calm water.
hydro::WaveField sample_waves(const hydro::WaveSpec& ws, uint64_t seed) {
  if (ws.kind == hydro::SpectrumKind::None || !(ws.hs > 0.0 || ws.wind_speed_19_5 > 0.0)) return {};
  return hydro::WaveField::build(ws, hydro::stream_seed(seed, "waves"));
}

// Waves, current, wind.
void compile_environment(const ScenarioSpec& spec, Model& model, std::vector<Diagnostic>& diags,
                         const Diagnostic& top) {
  Model* m = &model;
  try {
    hydro::WaveSpec ws = to_wave_spec(spec.environment.waves, spec.environment.gravity);
    ws.depth_ref = std::max(0.0, 0.5 * m->vessel.draft);
    m->wave_spec = ws;
    m->waves = sample_waves(ws, spec.seed);
  } catch (const std::exception& e) {
    diags.push_back(at(top, std::string("environment.waves: ") + e.what()));
  }
  m->current = spec.environment.current;
  m->wind = spec.environment.wind;
  m->wind.air_density = spec.environment.air_density;
}

// Guidance parameters and the start pose: explicit, else the path start, else the origin
// heading north.
void compile_guidance(const ScenarioSpec& spec, Model& model) {
  Model* m = &model;
  m->guidance = spec.guidance;
  if (spec.mission) m->guidance.tracker.end_tolerance = spec.mission->arrival_tolerance;

  Pose2N start;
  if (m->route) start = m->route->path.start();
  if (spec.initial.x) start.x = *spec.initial.x;
  if (spec.initial.y) start.y = *spec.initial.y;
  if (spec.initial.heading_deg) start.psi = *spec.initial.heading_deg * hydro::kDegToRad;
  m->start = start;
  m->start_speed = spec.initial.speed;
}

// Allocation geometry from the vessel's thruster layout.
void compile_allocation(const ScenarioSpec& spec, Model& model) {
  Model* m = &model;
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
  if (spec.allocation.mixer != MixerChoice::None) {
    m->mixing = spec.allocation.mixer == MixerChoice::Exact ? MixerKind::Exact : MixerKind::Paper;
  }
  m->delay.enabled = spec.allocation.delay_compensation;
  m->delay.tau_d = spec.allocation.tau_d;
  m->delay.lead_ratio = spec.allocation.lead_ratio;
}

// What the vessel's thruster count must match: the ABI, the mixer, the thrust program; and the
// controller plugin must exist.
void check_thrusters_and_plugin(const ScenarioSpec& spec, Model& model,
                                std::vector<Diagnostic>& diags, const Diagnostic& top) {
  Model* m = &model;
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
      m->controller->library = find_plugin(spec.controller->plugin);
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
}

bool wants(const OutputSpec& o, const char* channel) {
  return std::find(o.channels.begin(), o.channels.end(), "all") != o.channels.end() ||
         std::find(o.channels.begin(), o.channels.end(), channel) != o.channels.end();
}

// What the run is, how it is stepped and recorded, and what drives it: the spec's sections
// that a Simulation needs, as the Model's own fields.
void compile_run(const ScenarioSpec& spec, Model& m) {
  m.name = spec.name;
  m.file = spec.file;
  m.seed = spec.seed;
  m.controller_name = spec.controller ? spec.controller->plugin : "open-loop";
  const SimulationSpec& sim = spec.simulation;
  m.timing.dt = sim.dt;
  m.timing.duration = sim.duration;
  m.timing.controller_period = sim.controller_period;
  m.timing.controller_every = std::max<int64_t>(1, std::llround(sim.controller_period / sim.dt));
  m.timing.telemetry_every =
      std::max<int64_t>(1, std::llround(1.0 / (spec.output.telemetry_rate * sim.dt)));
  m.timing.stop_at_path_end = sim.stop_at_path_end;
  m.channels.thrusters = wants(spec.output, "thrusters");
  m.channels.control = wants(spec.output, "control");
  m.channels.environment = wants(spec.output, "environment");
  const auto& ch = spec.output.channels;
  m.channels.forces = std::find(ch.begin(), ch.end(), "forces") != ch.end();
  m.fluid = fluid_properties(spec.environment);
  m.sensors = spec.sensors;
  if (spec.controller)
    m.controller = PluginController{spec.controller->plugin, spec.controller->config_yaml, {}};
  m.thrust_program = spec.thrust_program;
  m.render = spec.render;
}

// The constant part of the controller input: vessel constants about the CG, thrust limits,
// the period and the ABI 1.2 manoeuvring model in the scenario's water.
void compile_controller_constants(Model& m) {
  const hydro::VesselParams& v = m.vessel;
  usvsim_vessel_constants& c = m.controller_constants.vessel;
  c.struct_size = sizeof(usvsim_vessel_constants);
  c.n_thrusters = static_cast<uint32_t>(std::min<size_t>(v.thrusters.size(), USVSIM_MAX_THRUSTERS));
  c.mass = v.mass;
  c.inertia_zz = v.inertia_cg_B(2, 2);  // about the CG, as controller_abi.h documents
  c.x_cg = v.r_cg_B.x();
  c.added_mass_surge = v.hydrostatics.added_mass[0];
  c.added_mass_sway = v.hydrostatics.added_mass[1];
  c.added_inertia_yaw = v.hydrostatics.added_mass[5];
  c.length = v.length_oa;
  c.x_bow_thruster = m.mixer.x_bt;
  c.y_stern_thruster = m.mixer.y_st;
  c.alpha_stern = m.mixer.alpha;
  for (uint32_t i = 0; i < c.n_thrusters; ++i) {
    c.thrust_max[i] = v.thrusters[i].max_thrust;
    c.thrust_min[i] = v.thrusters[i].min_thrust;
  }
  m.controller_constants.input_flags =
      fill_maneuvering_model(v, m.fluid, m.controller_constants.model) ? USVSIM_IN_MODEL : 0u;
}

// The run-independent physics: hull model and collision shapes, the quays as N-frame polygons.
void compile_physics(Model& m, std::vector<Diagnostic>& diags, const Diagnostic& top) {
  QuayList quays;
  if (m.map) {
    for (const auto& q : m.map->quays) quays.push_back(q.vertices_N);
  }
  try {
    m.physics = std::make_shared<const PhysicsModel>(m.vessel, m.fluid, quays);
  } catch (const std::invalid_argument& e) {
    diags.push_back(at(top, "vessel " + m.vessel.name + ": " + e.what()));
  }
}

}  // namespace

std::shared_ptr<const Model> compile(const ScenarioSpec& spec) {
  auto m = std::make_shared<Model>();
  compile_run(spec, *m);
  std::vector<Diagnostic> diags;
  const Diagnostic top{spec.file.string(), 0, 0, ""};

  // Vessel asset (its own file, its own diagnostics).
  try {
    m->vessel = load_vessel(spec.vessel, fluid_properties(spec.environment));
  } catch (const ConfigError& e) {
    diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
  }

  compile_environment(spec, *m, diags, top);

  // Mission: map, route, path, quay clearance (mission.cpp).
  if (spec.mission) {
    ResolvedMission rm = resolve_mission(*spec.mission, m->vessel.length_oa, diags);
    m->mission_speed = rm.speed;
    m->map = std::move(rm.map);
    m->route = std::move(rm.route);
    if (m->route) m->warnings = m->route->warnings;
  }

  compile_guidance(spec, *m);
  if (m->map) {
    if (auto d = check_start_position(*m->map, spec.initial, m->start)) diags.push_back(*d);
  }
  compile_allocation(spec, *m);
  check_thrusters_and_plugin(spec, *m, diags, top);
  if (diags.empty()) compile_physics(*m, diags, top);
  if (!diags.empty()) throw ConfigError(std::move(diags));
  if (m->route) compile_controller_constants(*m);
  return m;
}

std::shared_ptr<const Model> reseed(const Model& model, uint64_t seed) {
  auto m = std::make_shared<Model>(model);
  m->seed = seed;
  m->waves = sample_waves(m->wave_spec, seed);
  return m;
}

}  // namespace usvsim
