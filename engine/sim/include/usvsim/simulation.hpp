// One run of a compiled Model: the Bullet world (physics), sensors, guidance, the
// controller plugin and the allocation, stepped at a fixed dt; telemetry and metrics.
//
//   auto model = usvsim::compile(usvsim::load_scenario("scenarios/paper/calm.yaml"));
//   usvsim::Simulation sim(model, {.out_dir = "out/calm"});
//   while (!sim.done()) sim.step();
//   usvsim::RunResult r = sim.finish();
//
// Phases of a step (as Gazebo's pre/post update): when a controller tick is due, the
// sensors measure the true state, guidance computes the references, the plugin computes
// generalized forces and the allocator turns them into thruster commands (pre-update);
// then one physics step runs (hull, thruster, wind and gravity forces in Bullet's
// pre-tick); then metrics and telemetry read the new state (post-update).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "usvsim/metrics.hpp"
#include "usvsim/model.hpp"

namespace usvsim {

namespace hydro {
class WaveField;
}
class Path;
class Controller;
struct SimState;

// The seed is the scenario's (`usvsim run --seed` and the bench set spec.seed before compile(),
// since the waves are sampled from it at compile time).
struct RunOptions {
  std::filesystem::path out_dir;   // empty: write nothing
  std::optional<double> duration;  // s, overrides simulation.duration
  bool write_telemetry = true;     // telemetry.csv (summary.json is always written to out_dir)
  // Replaces the scenario's controller plugin for this run (the Python binding's controllers):
  // the scenario must have a mission and no thrust program; its `controller` section may be
  // absent. Reset with the controller stream's seed when the Simulation starts.
  std::shared_ptr<Controller> controller;
};

// Everything a viewer needs about the current instant.
struct Snapshot {
  double t = 0.0;
  // reference point pose in N (m) and ZYX Euler angles (rad)
  double x = 0.0, y = 0.0, z = 0.0, roll = 0.0, pitch = 0.0, yaw = 0.0;
  // body velocities at the reference point (m/s, rad/s)
  double u = 0.0, v = 0.0, w = 0.0, p = 0.0, q = 0.0, r = 0.0;
  std::vector<double> thrust_cmd;  // N, commanded
  std::vector<double> thrust;      // N, actual (after the lag)
  double xte = 0.0;                // m
  double along_track = 0.0;        // m
  double psi_ref = 0.0, u_ref = 0.0;
  bool has_path = false;
  double motor_Ah = 0.0;  // battery charge of the motors so far
  double total_Ah = 0.0;  // motors + hotel load so far
};

struct RunResult {
  std::string scenario;
  std::string controller;  // plugin name, or "open-loop"
  uint64_t seed = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  RunMetrics metrics;
  bool completed = false;  // path finished (closed loop) or program ran to the end
  bool failed = false;     // error: plugin, NaN, physics blow-up, I/O
  std::string failure_reason;
};

// A run's summary fields by name, in the order summary.json lists them: the one table behind
// summary.json (write_summary_json) and the Python module's Simulation.result(). f(name, value)
// for each, value a std::string, uint64_t, double, std::vector<double>, int or bool; the scalar
// metrics are kRunMetricFields' (usvsim/metrics.hpp), NaN where a run has no data.
// failure_reason is not in it: summary.json writes it for a failed run only, the Python result
// always.
template <class F>
void for_each_summary_field(const RunResult& r, F&& f) {
  // What ran and for how long, the metrics, and how it ended (a group a statement).
  f("scenario", r.scenario), f("controller", r.controller), f("seed", r.seed);
  f("sim_time_s", r.sim_time_s), f("wall_time_s", r.wall_time_s);
  f("real_time_factor", r.real_time_factor);
  for_each_scalar_metric(r.metrics, f);
  f("saturation_fraction", r.metrics.saturation_fraction), f("collisions", r.metrics.collisions);
  f("completed", r.completed), f("failed", r.failed);
}

class Simulation {
 public:
  Simulation(std::shared_ptr<const Model> model, const RunOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // One physics step. Throws nothing: an error ends the run as failed (see finish()).
  void step();
  // Steps until time() reaches t (to within half a step) or the run is done.
  void advance_to(double t);
  [[nodiscard]] bool done() const;
  [[nodiscard]] double time() const;
  [[nodiscard]] const Snapshot& snapshot() const;
  [[nodiscard]] const Model& model() const;
  [[nodiscard]] const hydro::WaveField& waves() const;
  [[nodiscard]] const Path* path() const;  // null for open-loop runs without a route

  // Checkpoints (sim_state.hpp): the whole mutable state as a value, and its restore into this
  // Simulation, which must have been built from the same Model (the same shared_ptr) and
  // controller. restore() throws std::invalid_argument for a state of another run and
  // std::runtime_error when the controller could not save its state (a plugin without the
  // ABI 1.3 copy_state). After a restore, the telemetry and summary written from here on are the
  // restored run's; rows written before stay in the file. Neither is part of the step: both
  // allocate.
  [[nodiscard]] SimState state() const;
  void restore(const SimState& state);

  // Closes the telemetry, writes summary.json, returns the result. Call once.
  RunResult finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Capsize detection (the vessel asset's `capsize` limits): update() after every physics step
// with the body's roll and pitch; it returns the failure reason once |roll| or |pitch| has been
// beyond its limit for longer than the limit's time ("capsized: roll 172.3 deg at t = 14.20 s
// (beyond 60 deg for 2.00 s)"), nullopt otherwise. No allocation until it fires.
class CapsizeMonitor {
 public:
  explicit CapsizeMonitor(const hydro::CapsizeLimits& limits) : limits_(limits) {}
  std::optional<std::string> update(double t, double roll, double pitch);

 private:
  hydro::CapsizeLimits limits_;
  double beyond_since_ = -1.0;  // s; < 0 while within the limits
};

// Convenience: run to the end. A construction failure or a failure to write the run's outputs at
// the end (telemetry, summary.json) comes back as a failed RunResult with its reason (and
// summary.json written where it can be). sim_time, when given, is updated with the simulated
// time before every step (run_probed: the parent of an isolated run reads it).
RunResult run(std::shared_ptr<const Model> model, const RunOptions& options,
              volatile double* sim_time = nullptr);

// Value of an open-loop thrust program at time t (zero before the first entry; step or
// linear interpolation between entries), one entry of `out` per thruster.
void thrust_program_at(const ThrustProgram& program, double t, std::span<double> out);

// Writes path.csv (the filleted path, every 0.5 m) and quays.csv (the map's polygons) of a Model
// into dir, each when the Model has one. Throws naming the file.
void write_path_files(const Model& m, const std::filesystem::path& dir);

// Writes summary.json for a result (also used by the batch runner).
void write_summary_json(const RunResult& r, const std::filesystem::path& file);

}  // namespace usvsim
