// The configuration keys with a constant default of the study's ADRC loops (AdrcLoops, plugins
// `adrc` and `adrc_model`; ABI 1.4's key table): the one definition of these defaults.
// controllers/adrc/adrc.cpp documents the loops and the keys whose default is derived at run
// time (h0, beta*, b0), which are not listed. The order is the order in which tools/tune.py
// searches the gains (docs/TUNING.md): per channel heading, lateral, surge; within a channel the
// ESO bandwidth and the control law first.
//
// The default gains were chosen from the vessel's size and thruster limits (bandwidths well
// inside the 0.5 s stern / 0.25 s bow thruster lags and the force limits), not tuned on the full
// simulator.
#pragma once

#include <array>

#include "config_keys.hpp"

namespace usvsim::blocks {

// Default bandwidth (rad/s) of the measurement prefilter of every channel: above every default
// loop crossover (surge kp 1, heading 1/h1 = 0.67, lateral 0.4 rad/s) and every default ESO
// bandwidth (2-4 rad/s), and below the 1-10 Hz band in which the white sensor noise of a 20 Hz
// controller would otherwise reach the ESO's disturbance estimate unattenuated.
inline constexpr double kPrefilterWf = 10.0;

inline constexpr std::array kAdrcKeys = {
    flag_key("realised_forces", true, "ESOs use the host's realised forces (ABI 1.1)"),
    flag_key("prefilter", false, "measurement prefilter on every ESO"),
    flag_key("prefilter_lag_comp", true, "with the prefilter: its lag compensated"),
    flag_key("heading.enabled", true, "false: Mz = 0"),
    number_key("heading.wo", 3.0, "rad/s", "ESO bandwidth (three poles at -wo)"),
    number_key("heading.r1", 0.3, "rad/s^2", "NLSEF acceleration bound"),
    number_key("heading.h1", 1.5, "s", "NLSEF precision factor (~1/bandwidth)"),
    number_key("heading.c", 1.0, "-", "NLSEF damping factor"),
    number_key("heading.r0", 0.2, "rad/s^2", "TD: acceleration limit of the profile"),
    number_key("heading.delta", 0.05, "rad", "fal linear zone"),
    number_key("heading.b0_scale", 1.0, "-", "multiplies b0 = 1 / (I_zz + A66)"),
    number_key("heading.wf", kPrefilterWf, "rad/s", "prefilter bandwidth (with prefilter)"),
    flag_key("lateral.enabled", true, "false: Fy = 0"),
    number_key("lateral.wo", 2.0, "rad/s", "ESO bandwidth (three poles at -wo)"),
    number_key("lateral.r1", 0.05, "m/s^2", "NLSEF acceleration bound"),
    number_key("lateral.h1", 2.5, "s", "NLSEF precision factor"),
    number_key("lateral.c", 1.0, "-", "NLSEF damping factor"),
    number_key("lateral.r0", 0.05, "m/s^2", "TD acceleration limit"),
    number_key("lateral.delta", 0.05, "m", "fal linear zone"),
    number_key("lateral.b0_scale", 1.0, "-", "multiplies b0 = 1 / (m + A22)"),
    number_key("lateral.wf", kPrefilterWf, "rad/s", "prefilter bandwidth (with prefilter)"),
    flag_key("surge.enabled", true, "false: Fx = 0"),
    number_key("surge.kp", 1.0, "1/s", "speed-loop bandwidth"),
    number_key("surge.wo", 4.0, "rad/s", "ESO bandwidth (both poles at -wo)"),
    number_key("surge.r0", 0.3, "m/s^3", "TD: rate limit of du_ref/dt changes"),
    number_key("surge.delta", 0.05, "m/s", "fal linear zone"),
    number_key("surge.b0_scale", 1.0, "-", "multiplies b0 = 1 / (m + A11)"),
    number_key("surge.wf", kPrefilterWf, "rad/s", "prefilter bandwidth (with prefilter)"),
};

}  // namespace usvsim::blocks
