// compile(spec) -> const Model: everything a run needs that does not change while it runs
// (vessel mass properties and hull strips, thruster geometry, sampled wave components,
// the path, the controller configuration). Runs share nothing mutable; each Simulation
// has its own state.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvsim/allocation.hpp"
#include "usvsim/guidance.hpp"
#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/vessel.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/hydro/wind.hpp"
#include "usvsim/map.hpp"
#include "usvsim/path.hpp"
#include "usvsim/scenario.hpp"

namespace usvsim {

struct Model {
  ScenarioSpec spec;
  hydro::VesselParams vessel;
  hydro::WaveField waves;  // components sampled from the `waves` stream of spec.seed
  hydro::CurrentSpec current;
  hydro::WindSpec wind;
  std::optional<HarbourMap> map;
  std::optional<RoutePath> route;  // the smoothed path (closed loop, or a route given open loop)
  GuidanceParams guidance;
  double mission_speed = 0.0;               // m/s
  MixerParams mixer;                        // the paper's mixer geometry (vessel asset)
  ExactMixerParams exact_mixer;             // real thruster geometry about the CG, limits, weights
  std::vector<ThrusterAxis> thruster_axes;  // every thruster about the CG (realised forces)
  DelayCompensatorParams delay;
  Pose2N start;                       // initial pose of the reference point
  double start_speed = 0.0;           // m/s
  std::vector<std::string> warnings;  // e.g. a corner radius shrunk to fit its legs
};

// Loads the files the spec references (vessel asset, map), samples the waves, builds the
// path and checks the controller plugin can be found. Throws ConfigError naming the file,
// line and key on any problem.
std::shared_ptr<const Model> compile(const ScenarioSpec& spec);

}  // namespace usvsim
