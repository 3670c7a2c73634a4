// The controller a closed-loop run calls every controller period: a plugin behind the C ABI
// (ControllerPlugin, plugin_host.hpp) or any other implementation handed to the Simulation
// through RunOptions::controller (the Python binding's controllers, tests). The run is the
// same either way: the same sensors and guidance fill the input, and the output goes through
// the same mixer, delay compensator and thruster lag.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "usvsim/controller_abi.h"

namespace usvsim {

// A controller's internal state, opaque to the host (Controller::save_state).
class ControllerState {
 public:
  virtual ~ControllerState() = default;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Clears the controller's state; seed is the scenario's controller stream.
  virtual void reset(uint64_t seed) = 0;
  // One controller tick. `out` holds the previous tick's output on entry; an implementation
  // sets every field it declares in out.flags. Throws (PluginError or another std::exception)
  // on failure or a non-finite output; the Simulation then ends the run as failed.
  virtual void step(const usvsim_controller_input& in, usvsim_controller_output& out) = 0;
  [[nodiscard]] virtual const std::string& name() const = 0;
  // Checkpoints (Simulation::state()/restore()): a copy of the complete internal state, or null
  // when this controller cannot copy it (a plugin older than ABI 1.3 or without copy_state);
  // load_state() puts a state saved from a controller of the same kind and configuration back,
  // and throws std::runtime_error naming the controller when it cannot.
  [[nodiscard]] virtual std::shared_ptr<const ControllerState> save_state() const {
    return nullptr;
  }
  virtual void load_state(const ControllerState& /*state*/) {
    throw std::runtime_error("controller '" + name() +
                             "' cannot restore a saved state (it does not support checkpoints)");
  }

 protected:
  Controller() = default;
  Controller(const Controller&) = default;
  Controller& operator=(const Controller&) = default;
};

}  // namespace usvsim
