// The controller plugin check shared by `validate` and `run`: the scenario's plugin is loaded
// (ABI check) and a controller created from the scenario's config and destroyed, in a child
// process, so that a plugin that crashes while loading is a diagnostic, not a crash.
#pragma once

#include <vector>

#include "usvsim/diagnostic.hpp"
#include "usvsim/scenario.hpp"

namespace usvsim::cli {

// Appends a diagnostic at the scenario's `controller` section (file:line:col of the file that
// set it; at the config key when the plugin's message names one) when the plugin cannot be
// found or loaded or refuses its configuration. crashes: also when the child crashed, exited or
// ran past timeout_s (validate); false leaves those to the run itself (run: a failed run, exit 1,
// with its summary.json), so that only bad input is reported.
void check_plugin(const ScenarioSpec& spec, std::vector<Diagnostic>& diags, bool crashes = true,
                  double timeout_s = 30.0);

}  // namespace usvsim::cli
