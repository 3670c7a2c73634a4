// ScenarioSpec mirrors the scenario YAML one to one (the keys of each section are the field
// tables of scenario_fields.hpp and the hydro headers, from which scenarios/README.md's key
// tables are generated). Loading is strict: unknown keys, wrong types, missing required
// fields and out-of-range values are errors naming file, line, column and the expected form.
//
// Layering: a scenario may name a `base:` scenario file; the base is loaded first and the
// file's own keys override it, key by key (maps merge, scalars and lists replace). A suite
// overlays a controller file the same way. Each file is checked strictly on its own, so an
// error always names the file it is in.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "usvsim/diagnostic.hpp"
#include "usvsim/guidance_params.hpp"
#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/vessel.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/hydro/wind.hpp"

namespace usvsim {

// Units, bounds and docs of the members: kSimulationFields (scenario_fields.hpp), likewise
// for the other sections.
struct SimulationSpec {
  double dt = 0.01;
  double duration = 600.0;
  bool stop_at_path_end = true;
  double controller_period = 0.05;
};

// The scenario's form of a sea (Hs from hs or a sea state, or the wind form), resolved by
// to_wave_spec; the members' defaults are hydro::WaveSpec's.
struct WavesSpec {
  hydro::SpectrumKind spectrum = hydro::WaveSpec{}.kind;
  std::optional<int> sea_state;
  std::optional<double> hs;
  std::optional<double> tp;
  std::optional<double> wind_speed;
  double gamma = hydro::WaveSpec{}.gamma;
  double from_deg = hydro::WaveSpec{}.from_deg;
  double spreading_s = hydro::WaveSpec{}.spreading_s;
  int components = hydro::WaveSpec{}.n_components;
};

// The hydro wave spec a `waves` section stands for (Hs from hs, else the sea state; the wind
// form when only wind_speed is given), at gravity `g`.
hydro::WaveSpec to_wave_spec(const WavesSpec& w, double g);

// The defaults are the hydro models' own (FluidProperties, WindSpec).
struct EnvironmentSpec {
  double water_density = hydro::FluidProperties{}.rho;
  double kinematic_viscosity = hydro::FluidProperties{}.nu;
  double air_density = hydro::WindSpec{}.air_density;
  double gravity = hydro::FluidProperties{}.g;
  WavesSpec waves;
  hydro::CurrentSpec current;  // its fields: hydro::kCurrentSpecFields
  hydro::WindSpec wind;        // its fields: hydro::kWindSpecFields; air_density is the one above
};

// The water of the scenario as the hydro models take it (density, viscosity, gravity).
hydro::FluidProperties fluid_properties(const EnvironmentSpec& env);

// Noise of the measurements and the optional wave filter on the measured u, v (sensors.hpp).
struct SensorSpec {
  double position_sigma = 0.01;
  double heading_sigma_deg = 0.1;
  double velocity_sigma = 0.01;
  double yaw_rate_sigma = 0.002;
  double wave_filter_omega = 0.0;  // 0: off (the paper's setting)
  double wave_filter_zeta = 0.1;
};

struct MissionSpec {
  Diagnostic where;                          // file/line of the `mission` section
  std::optional<std::filesystem::path> map;  // harbour map file (quays, named routes)
  std::string route;                         // route name in the map
  std::vector<Eigen::Vector2d> waypoints;    // m, in N: explicit route (instead of `route`)
  double speed = 1.4;                        // m/s, mission speed (paper: 1.4 m/s)
  std::optional<double> turning_radius;      // m; nullopt = auto (rule in path.hpp)
  double arrival_tolerance = 2.0;            // m
  // m: the smallest distance the path (after filleting) may come to any quay polygon of the
  // map; nullopt = the vessel's length_oa (half a length for the hull, half for tracking).
  std::optional<double> quay_clearance;
  Diagnostic route_where;                  // position of the `route` or `waypoints` key
  std::vector<Diagnostic> waypoint_where;  // position of each waypoint (explicit list)
};

struct InitialSpec {
  std::optional<double> x, y;         // m; default: the first waypoint (or 0, 0)
  std::optional<double> heading_deg;  // deg; default: the path's initial heading (or 0)
  double speed = 0.0;                 // m/s, initial surge speed
  Diagnostic where;                   // file/line of `initial.x` (else `y`, else the section)
};

struct ControllerSpec {
  std::string plugin;       // plugin name (usvsim_controller_NAME.so) or a path
  std::string config_yaml;  // the free-form config map re-emitted as YAML text
  Diagnostic where;         // file, line and column of the `controller` section
};

// allocation.mixer: paper (the study's small-angle mixer), exact (weighted least squares with
// bounds on the asset's real thruster geometry), none (the plugin returns thrusts).
enum class MixerChoice { Paper, Exact, None };
inline constexpr hydro::EnumName<MixerChoice> kMixerNames[] = {
    {MixerChoice::Paper, "paper"}, {MixerChoice::Exact, "exact"}, {MixerChoice::None, "none"}};
constexpr std::span<const hydro::EnumName<MixerChoice>> enum_names(MixerChoice) {
  return kMixerNames;
}

struct AllocationSpec {
  MixerChoice mixer = MixerChoice::Paper;       // paper | exact | none (allocation.hpp)
  bool delay_compensation = true;               // filtered lead (1 + tau_d s) / (1 + tau_d s / N)
  std::array<double, 3> tau_d{0.5, 0.5, 0.25};  // s, per thruster [stern L, stern R, bow]
  double lead_ratio = 1.5;  // N >= 1: the compensator's high-frequency (noise) gain
  // exact mixer priority weights W = diag(w_x, w_y, w_m) in 1/N, 1/N, 1/(N m)
  std::array<double, 3> weights{1.0, 100.0, 300.0};
};

struct ThrustCommand {
  double t = 0.0;              // s, time from which the command holds
  std::vector<double> thrust;  // N, one per thruster in the vessel's order
  Diagnostic where;            // file, line and column of the entry (for later checks)
};

struct ThrustProgram {
  enum class Interpolation { step, linear };
  Interpolation interpolation = Interpolation::step;  // step | linear
  std::vector<ThrustCommand> commands;
};
inline constexpr hydro::EnumName<ThrustProgram::Interpolation> kInterpolationNames[] = {
    {ThrustProgram::Interpolation::step, "step"}, {ThrustProgram::Interpolation::linear, "linear"}};
constexpr std::span<const hydro::EnumName<ThrustProgram::Interpolation>> enum_names(
    ThrustProgram::Interpolation) {
  return kInterpolationNames;
}

struct OutputSpec {
  double telemetry_rate = 20.0;  // Hz, rows per simulated second (<= 1/dt)
  std::vector<std::string> channels{
      "all"};  // all | pose | velocity | thrusters | control | environment | forces
};

struct RenderSpec {
  std::string camera = "chase";               // chase | top | fixed
  std::vector<double> fixed_camera_position;  // [x, y, z] NED when camera: fixed
};

struct ScenarioSpec {
  std::filesystem::path file;  // the top file this spec was loaded from
  std::string name;
  std::string description;
  uint64_t seed = 1;
  std::filesystem::path vessel;  // resolved vessel asset path
  SimulationSpec simulation;
  EnvironmentSpec environment;
  SensorSpec sensors;
  std::optional<MissionSpec> mission;
  InitialSpec initial;
  GuidanceParams guidance;  // its scenario keys: kGuidanceFields
  std::optional<ControllerSpec> controller;
  AllocationSpec allocation;
  std::optional<ThrustProgram> thrust_program;
  OutputSpec output;
  RenderSpec render;
};

// Loads `path` (following `base:` links), then applies `overlays` in order (files of the
// same format, e.g. a suite's controller file). Throws ConfigError with every diagnostic.
ScenarioSpec load_scenario(const std::filesystem::path& path,
                           const std::vector<std::filesystem::path>& overlays = {});

// Cross-field checks that need the whole spec (a controller or a thrust program, not
// both; a mission when a controller is given; controller period a multiple of dt).
// Appends diagnostics; used by load_scenario.
void check_scenario(const ScenarioSpec& spec, std::vector<Diagnostic>& diags);

// A suite: cases x controllers x repetitions, for `usvsim bench`.
struct SuiteCase {
  std::string name;
  std::filesystem::path scenario;
};
struct SuiteController {
  std::string name;
  std::filesystem::path file;  // a scenario fragment with `controller:` (and `allocation:`)
};
struct SuiteSpec {
  std::filesystem::path file;
  std::string name;
  int repetitions = 5;
  uint64_t seed = 1;               // repetition i runs with seed + i
  std::optional<double> duration;  // s, overrides every case's simulation.duration
  std::vector<SuiteCase> cases;
  std::vector<SuiteController> controllers;
};

SuiteSpec load_suite(const std::filesystem::path& path);

// True when the file is a suite (has a top-level `cases:` key).
bool is_suite_file(const std::filesystem::path& path);

}  // namespace usvsim
