// The mutable state of one Simulation, as one value (Simulation::state() / restore()): copy it
// after 100 s, restore the copy into a second Simulation of the same Model, and both continue
// with the same telemetry and metrics, bit for bit (integration_checkpoint).
//
//   usvsim::Simulation a(model, {}), b(model, {});
//   a.advance_to(100.0);
//   const usvsim::SimState s = a.state();   // a value: copy it, keep it, restore it many times
//   b.restore(s);                            // b now continues exactly as a does
//
// What is in it: the physics (PhysicsState: Bullet's body bit for bit, thruster lags and the
// battery integral), the gusts and their random stream, the sensors' noise stream and wave
// filter, the delay compensator, the guidance law (a copy), the controller's internal state
// (through the plugin's ABI 1.3 copy_state, or the Python controller's copy), the tracker of the
// true position, the metrics accumulators, the capsize timer and the step loop's own values
// (tick, time, the last commands and controller output, the snapshot, the failure state).
//
// A Simulation's mutable members are these and nothing else: its live SimValues (state() and
// restore() copy them whole), the Bullet world, the guidance law and the controller (each copied
// by its own mechanism: PhysicsWorld::save/restore, GuidanceLaw::clone, the controller's
// save_state/load_state).
//
// What is not: the Model (immutable and shared: restore() refuses a state of another Model
// object), the telemetry file and summary (outputs: a restored Simulation writes its own from
// the restore on), the wall clock, and Bullet's contact manifolds (see PhysicsState: a restore
// is bit-exact when no contact point existed at save time, `exact()`).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvsim/allocation.hpp"
#include "usvsim/controller.hpp"
#include "usvsim/guidance.hpp"
#include "usvsim/hydro/wind.hpp"
#include "usvsim/metrics.hpp"
#include "usvsim/path.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/sensors.hpp"
#include "usvsim/simulation.hpp"

namespace usvsim {

// The step loop's own values (the rest of the state lives in the Simulation's parts).
struct SimLoopState {
  int64_t tick = 0;  // physics steps so far
  bool done = false, failed = false, completed = false;
  std::string reason;                   // failure reason
  double completion_time = 0.0;         // s
  double fx = 0.0, fy = 0.0, mz = 0.0;  // the controller's last generalised force
  std::vector<double> cmd;              // N, thruster commands held until the next tick
  usvsim_controller_output out{};       // the controller's last output (its diagnostics)
  std::vector<std::string> diag_names;  // of the controller's diagnostics, from its first tick
  Snapshot snap;
};

// The values of a run that copy as values: the Simulation keeps its live ones in one of these,
// so that state() and restore() copy it whole.
struct SimValues {
  SimLoopState loop;
  hydro::WindModel wind;  // gust state and its random stream
  SensorModel sensors;    // noise stream and wave filter
  MetricsAccumulator metrics;
  CapsizeMonitor capsize;
  std::optional<Allocator> allocator;        // the mixer and its delay compensator's state
  std::optional<PathTracker> truth_tracker;  // XTE of the true position
};

// The whole state: the values, and the three parts with copy mechanisms of their own (Bullet's
// body, the polymorphic guidance law, the controller behind its ABI).
struct SimState {
  const Model* model = nullptr;  // the Model it belongs to (restore() checks it)
  SimValues values;
  PhysicsState physics;
  std::shared_ptr<const GuidanceLaw> guidance;  // an immutable copy; restore() clones it
  // The controller's state (immutable; restore() copies from it); null for open-loop runs and
  // for a controller that cannot copy its state (`controller_saved` false: restore() refuses).
  std::shared_ptr<const ControllerState> controller;
  bool controller_saved = true;
  std::string controller_name;

  // True when restoring this state continues the run bit for bit: no Bullet contact point at
  // save time (PhysicsState::no_contact_points).
  [[nodiscard]] bool exact() const { return physics.no_contact_points; }
  [[nodiscard]] double time() const { return physics.t; }
};

}  // namespace usvsim
