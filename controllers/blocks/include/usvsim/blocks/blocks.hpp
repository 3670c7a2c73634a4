// Umbrella header of the controller building blocks (namespace usvsim::blocks).
#pragma once

#include "adrc.hpp"            // fal, fhan (both forms), TD, ESOs, NLSEF
#include "adrc_keys.hpp"       // the ADRC loops' configuration keys and defaults (ABI 1.4)
#include "adrc_loops.hpp"      // the study's three ADRC loops (plugins adrc, adrc_model)
#include "config.hpp"          // Config: the flat YAML-subset config reader
#include "config_keys.hpp"     // a plugin's key table (ABI 1.4): KeyTable, number_key, flag_key
#include "known_dynamics.hpp"  // the 3-DOF model of ABI 1.2, evaluated on a state
#include "math.hpp"            // sign, angle wrap/unwrap, lateral-force projection
#include "plugin.hpp"          // ABI glue, force limits, diagnostics
