// compile(spec) -> const Model: everything a run needs that does not change while it runs
// (vessel mass properties and hull strips, thruster geometry, sampled wave components,
// the path, the step and output settings, the controller configuration and the constant part
// of its input). The Model is closed: it keeps no ScenarioSpec, and a Simulation reads only
// the Model's own fields. Runs share nothing mutable; each Simulation has its own state.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvsim/allocation.hpp"
#include "usvsim/controller_abi.h"
#include "usvsim/guidance.hpp"
#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/vessel.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/hydro/wind.hpp"
#include "usvsim/map.hpp"
#include "usvsim/path.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/scenario.hpp"

namespace usvsim {

// How a run is stepped (the scenario's `simulation` and `output.telemetry_rate`).
struct RunTiming {
  double dt = 0.01;                 // s, physics step
  double duration = 600.0;          // s, run length unless RunOptions::duration says otherwise
  double controller_period = 0.05;  // s, controller and sensor period
  int64_t controller_every = 5;     // physics steps per controller tick (>= 1)
  int64_t telemetry_every = 5;      // physics steps per telemetry row (>= 1)
  bool stop_at_path_end = true;     // end the run when the path is completed
};

// The telemetry column groups output.channels asks for.
struct TelemetryChannels {
  bool thrusters = true;    // commands, thrusts, currents and charge
  bool control = true;      // guidance and controller columns (closed-loop runs only)
  bool environment = true;  // wave elevation, current and wind
  bool forces = false;      // each force term's wrench (only when named: not part of `all`)
};

// The controller plugin a closed-loop scenario names.
struct PluginController {
  std::string plugin;       // plugin name (usvsim_controller_NAME.so) or a path
  std::string config_yaml;  // the scenario's controller.config as YAML text
  // The library file compile() found for it (find_plugin): a run opens this file, in its own
  // process, so that a library that crashes while loading takes only its run with it.
  std::filesystem::path library;
};

// The constant part of every controller input (controller_abi.h): the vessel constants and,
// ABI 1.2, the 3-DOF manoeuvring model in the scenario's water.
struct ControllerConstants {
  usvsim_vessel_constants vessel{};
  usvsim_maneuvering_model model{};
  uint32_t input_flags = 0u;  // USVSIM_IN_MODEL when the asset has a usable 3-DOF model
};

struct Model {
  // What runs: the names results and messages carry.
  std::string name;             // scenario name
  std::filesystem::path file;   // the scenario file it was compiled from
  uint64_t seed = 1;            // the scenario's seed (waves, gusts, sensors, controller)
  std::string controller_name;  // the plugin as the scenario names it, or "open-loop"

  RunTiming timing;
  TelemetryChannels channels;
  hydro::FluidProperties fluid;  // the scenario's water
  hydro::VesselParams vessel;
  // The vessel's hull model and the Bullet shapes of its hull and of the map's quays, built
  // once and shared by every run of this Model (and of its reseed()s).
  std::shared_ptr<const PhysicsModel> physics;
  hydro::WaveSpec wave_spec;  // what `waves` is sampled from (reseed())
  hydro::WaveField waves;     // components sampled from the `waves` stream of the seed
  hydro::CurrentSpec current;
  hydro::WindSpec wind;
  SensorSpec sensors;
  std::optional<HarbourMap> map;
  std::optional<RoutePath> route;  // the smoothed path (closed loop, or a route given open loop)
  GuidanceParams guidance;
  double mission_speed = 0.0;  // m/s
  std::optional<PluginController> controller;
  std::optional<ThrustProgram> thrust_program;  // open loop
  std::optional<MixerKind> mixing;              // allocation.mixer; nullopt: none
  MixerParams mixer;                            // the paper's mixer geometry (vessel asset)
  ExactMixerParams exact_mixer;                 // real thruster geometry about the CG, limits
  std::vector<ThrusterAxis> thruster_axes;      // every thruster about the CG (realised forces)
  DelayCompensatorParams delay;
  ControllerConstants controller_constants;
  Pose2N start;                       // initial pose of the reference point
  double start_speed = 0.0;           // m/s
  RenderSpec render;                  // the renderer's camera (render/)
  std::vector<std::string> warnings;  // e.g. a corner radius shrunk to fit its legs
};

// Loads the files the spec references (vessel asset, map), samples the waves, builds the
// path and checks the controller plugin can be found. Throws ConfigError naming the file,
// line and key on any problem.
std::shared_ptr<const Model> compile(const ScenarioSpec& spec);

// The same Model with another seed: the waves sampled again from the seed's `waves` stream,
// everything else shared or copied (what compile() of the spec with that seed gives).
std::shared_ptr<const Model> reseed(const Model& model, uint64_t seed);

}  // namespace usvsim
