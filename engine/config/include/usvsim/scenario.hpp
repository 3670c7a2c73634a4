// ScenarioSpec mirrors the scenario YAML one to one (documented key by key in
// scenarios/README.md). Loading is strict: unknown keys, wrong types, missing required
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
#include <string>
#include <vector>

#include "usvsim/diagnostic.hpp"
#include "usvsim/guidance_kind.hpp"
#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/vessel.hpp"
#include "usvsim/hydro/waves.hpp"

namespace usvsim {

struct SimulationSpec {
  double dt = 0.01;                 // s, physics step, [0.001, 0.02]
  double duration = 600.0;          // s, maximum simulated time
  bool stop_at_path_end = true;     // end the run when the path is completed
  double controller_period = 0.05;  // s, controller (and sensor) period, multiple of dt
};

struct WavesSpec {
  hydro::SpectrumKind spectrum = hydro::SpectrumKind::None;  // none | pierson-moskowitz | jonswap
  std::optional<int> sea_state;      // Douglas 0..6 -> Hs at the top of the band
  std::optional<double> hs;          // m, overrides sea_state
  std::optional<double> tp;          // s, peak period (default from the spectrum's rule)
  std::optional<double> wind_speed;  // m/s at 19.5 m, Pierson-Moskowitz wind form
  double gamma = 3.3;                // JONSWAP peak enhancement, >= 1
  double from_deg = 0.0;             // deg, direction the waves come from, [0, 360)
  double spreading_s = 0.0;          // cos-2s exponent, [0, 100] (hydro::kMaxSpreadingExponent)
  int components = 64;               // number of wave components, [1, hydro::kMaxWaveComponents]
};

// The hydro wave spec a `waves` section stands for (Hs from hs, else the sea state; the wind
// form when only wind_speed is given), at gravity `g`.
hydro::WaveSpec to_wave_spec(const WavesSpec& w, double g);

struct CurrentSpecY {
  double speed = 0.0;     // m/s
  double from_deg = 0.0;  // deg, direction the current comes from
  hydro::CurrentSpec::Profile profile =
      hydro::CurrentSpec::Profile::Uniform;  // uniform | linear | power-law
  double reference_depth = 10.0;  // m, depth where linear/power-law profiles reach zero/scale
};

struct WindSpecY {
  double speed = 0.0;       // m/s, mean at 10 m
  double from_deg = 0.0;    // deg, direction the wind comes from
  double gust_sigma = 0.0;  // m/s, standard deviation of gusts
  double gust_tau = 10.0;   // s, correlation time of the first-order Gauss-Markov gusts
};

struct EnvironmentSpec {
  double water_density = 1025.0;         // kg/m^3
  double kinematic_viscosity = 1.19e-6;  // m^2/s (sea water, 15 C; ITTC 2011)
  double air_density = 1.225;            // kg/m^3
  double gravity = 9.80665;              // m/s^2
  WavesSpec waves;
  CurrentSpecY current;
  WindSpecY wind;
};

// The water of the scenario as the hydro models take it (density, viscosity, gravity).
hydro::FluidProperties fluid_properties(const EnvironmentSpec& env);

struct SensorSpec {
  double position_sigma = 0.01;    // m, GNSS/INS position noise (paper: +-0.01 m)
  double heading_sigma_deg = 0.1;  // deg
  double velocity_sigma = 0.01;    // m/s, body velocity noise
  double yaw_rate_sigma = 0.002;   // rad/s
  // Optional wave filter on the measured body velocities u, v that guidance and the controller
  // see (sensors.hpp); 0 = off (the default, and the paper's setting).
  double wave_filter_omega = 0.0;  // rad/s, notch frequency (the sea's peak or encounter freq.)
  double wave_filter_zeta = 0.1;   // -, notch depth: gain at the notch frequency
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

struct GuidanceSpec {
  GuidanceLawKind law = GuidanceLawKind::l1;  // l1 | pursuit (guidance.hpp)
  double l1_period = 20.0;       // s, L1 period (Park, Deyst & How 2004; PX4 parameterisation)
  double l1_damping = 0.75;      // -, L1 damping ratio
  double min_l1_distance = 3.0;  // m
  double corner_lateral_accel = 0.15;  // m/s^2, max lateral acceleration for corner slow-down
  double min_speed_fraction = 0.4;     // -, corner speed floor as a fraction of mission speed
  bool crab = true;                    // heading = course setpoint - drift angle
  double crab_filter_time = 2.0;       // s, low-pass time constant of the drift angle
  double heading_lead_time = 1.0;      // s, l1: lead for the heading loop's lag (0 = off)
};

struct ControllerSpec {
  std::string plugin;       // plugin name (usvsim_controller_NAME.so) or a path
  std::string config_yaml;  // the free-form config map re-emitted as YAML text
  Diagnostic where;         // file, line and column of the `controller` section
};

// allocation.mixer: paper (the study's small-angle mixer), exact (weighted least squares with
// bounds on the asset's real thruster geometry), none (the plugin returns thrusts).
enum class MixerChoice { Paper, Exact, None };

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
  GuidanceSpec guidance;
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
