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

// Waves, current, wind.
void compile_environment(const ScenarioSpec& spec, Model& model, std::vector<Diagnostic>& diags,
                         const Diagnostic& top) {
  Model* m = &model;
  try {
    hydro::WaveSpec ws = to_wave_spec(spec.environment.waves, spec.environment.gravity);
    ws.depth_ref = std::max(0.0, 0.5 * m->vessel.draft);
    if (ws.kind != hydro::SpectrumKind::None && (ws.hs > 0.0 || ws.wind_speed_19_5 > 0.0)) {
      m->waves = hydro::WaveField::build(ws, hydro::stream_seed(spec.seed, "waves"));
    }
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
  m->delay.enabled = spec.allocation.delay_compensation;
  m->delay.tau_d = spec.allocation.tau_d;
  m->delay.lead_ratio = spec.allocation.lead_ratio;
}

// What the vessel's thruster count must match: the ABI, the mixer, the thrust program; and the
// controller plugin must exist.
void check_thrusters_and_plugin(const ScenarioSpec& spec, const Model& model,
                                std::vector<Diagnostic>& diags, const Diagnostic& top) {
  const Model* m = &model;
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
}

}  // namespace

std::shared_ptr<const Model> compile(const ScenarioSpec& spec) {
  auto m = std::make_shared<Model>();
  m->spec = spec;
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
  compile_allocation(spec, *m);
  check_thrusters_and_plugin(spec, *m, diags, top);
  if (!diags.empty()) throw ConfigError(std::move(diags));
  return m;
}

}  // namespace usvsim
