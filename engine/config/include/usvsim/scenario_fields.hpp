// The field tables of the scenario sections that the config layer owns (scenario.hpp); the
// environment's current and wind are hydro's own (hydro::kCurrentSpecFields,
// hydro::kWindSpecFields), guidance is kGuidanceFields (guidance_params.hpp). Each row: the
// scenario key, the member, the unit, the allowed values, one line of doc; the default is the
// member's initialiser. The loader reads them (read_fields) and scenarios/README.md's key
// tables are generated from them (field_docs.hpp; a test compares).
#pragma once

#include "usvsim/hydro/fields.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/scenario.hpp"

namespace usvsim {

inline constexpr auto kSimulationFields = hydro::make_fields<SimulationSpec>(
    "simulation",
    hydro::Field<SimulationSpec, double>{"dt", &SimulationSpec::dt, "s",
                                         hydro::Bounds::closed(0.001, 0.02), "the physics step"},
    hydro::Field<SimulationSpec, double>{"duration", &SimulationSpec::duration, "s",
                                         hydro::Bounds::open_closed(0.0, 86400.0),
                                         "maximum simulated time; `--duration` overrides"},
    hydro::Field<SimulationSpec, bool>{"stop_at_path_end",
                                       &SimulationSpec::stop_at_path_end,
                                       "",
                                       {},
                                       "end the run when the path is completed"},
    hydro::Field<SimulationSpec, double>{
        "controller_period", &SimulationSpec::controller_period, "s",
        hydro::Bounds::closed(0.001, 1.0),
        "controller and sensor period, a whole multiple of `dt` (0.05 s: 20 Hz)"});

inline constexpr auto kEnvironmentFields = hydro::make_fields<EnvironmentSpec>(
    "environment",
    hydro::Field<EnvironmentSpec, double>{"water_density", &EnvironmentSpec::water_density,
                                          "kg/m^3", hydro::Bounds::closed(900.0, 1100.0),
                                          "density of the water"},
    hydro::Field<EnvironmentSpec, double>{
        "kinematic_viscosity", &EnvironmentSpec::kinematic_viscosity, "m^2/s",
        hydro::Bounds::open_closed(0.0, 1e-4), "sea water at 15 °C (ITTC 2011)"},
    hydro::Field<EnvironmentSpec, double>{"air_density", &EnvironmentSpec::air_density, "kg/m^3",
                                          hydro::Bounds::closed(0.5, 2.0),
                                          "density of the air (wind forces)"},
    hydro::Field<EnvironmentSpec, double>{"gravity", &EnvironmentSpec::gravity, "m/s^2",
                                          hydro::Bounds::closed(9.7, 9.9),
                                          "acceleration of gravity"});

inline constexpr auto kWavesFields = hydro::make_fields<WavesSpec>(
    "waves",
    hydro::Field<WavesSpec, hydro::SpectrumKind>{
        "spectrum", &WavesSpec::spectrum, "-", {}, "the wave spectrum"},
    hydro::Field<WavesSpec, std::optional<int>>{
        "sea_state", &WavesSpec::sea_state, "Douglas", hydro::Bounds::closed(0, 6),
        "Hs at the top of the band (0: 0, 1: 0.1, 2: 0.5, 3: 1.25, 4: 2.5, 5: 4, 6: 6 m)"},
    hydro::Field<WavesSpec, std::optional<double>>{
        "hs", &WavesSpec::hs, "m", hydro::Bounds::closed(0.0, hydro::kMaxSignificantWaveHeight),
        "significant wave height, overrides `sea_state`"},
    hydro::Field<WavesSpec, std::optional<double>>{
        "tp", &WavesSpec::tp, "s", hydro::Bounds::open_closed(0.0, 30.0),
        "peak period; none: from Hs (ωp = 0.40 √(g/Hs))"},
    hydro::Field<WavesSpec, std::optional<double>>{
        "wind_speed", &WavesSpec::wind_speed, "m/s at 19.5 m", hydro::Bounds::closed(0.0, 40.0),
        "Pierson–Moskowitz wind form when neither `hs` nor `sea_state` is given"},
    hydro::same_field(hydro::field_of(hydro::kWaveSpecFields, &hydro::WaveSpec::gamma),
                      &WavesSpec::gamma),
    hydro::same_field(hydro::field_of(hydro::kWaveSpecFields, &hydro::WaveSpec::from_deg),
                      &WavesSpec::from_deg),
    hydro::same_field(hydro::field_of(hydro::kWaveSpecFields, &hydro::WaveSpec::spreading_s),
                      &WavesSpec::spreading_s),
    hydro::same_field(hydro::field_of(hydro::kWaveSpecFields, &hydro::WaveSpec::n_components),
                      &WavesSpec::components));

inline constexpr auto kSensorFields = hydro::make_fields<SensorSpec>(
    "sensors",
    hydro::Field<SensorSpec, double>{"position_sigma", &SensorSpec::position_sigma, "m",
                                     hydro::Bounds::closed(0.0, 10.0),
                                     "GNSS/INS position noise (paper: ±0.01 m)"},
    hydro::Field<SensorSpec, double>{"heading_sigma_deg", &SensorSpec::heading_sigma_deg, "deg",
                                     hydro::Bounds::closed(0.0, 10.0), "heading noise"},
    hydro::Field<SensorSpec, double>{"velocity_sigma", &SensorSpec::velocity_sigma, "m/s",
                                     hydro::Bounds::closed(0.0, 2.0), "body velocity noise"},
    hydro::Field<SensorSpec, double>{"yaw_rate_sigma", &SensorSpec::yaw_rate_sigma, "rad/s",
                                     hydro::Bounds::closed(0.0, 1.0), "yaw rate noise"},
    hydro::Field<SensorSpec, double>{
        "wave_filter_omega", &SensorSpec::wave_filter_omega, "rad/s",
        hydro::Bounds::closed(0.0, 10.0),
        "notch frequency of the optional wave filter on the measured u, v (0: off; "
        "sensors.hpp), e.g. the sea's peak frequency 0.40 √(g/Hs)"},
    hydro::Field<SensorSpec, double>{"wave_filter_zeta", &SensorSpec::wave_filter_zeta, "",
                                     hydro::Bounds::closed(0.0, 1.0),
                                     "notch depth: gain at `wave_filter_omega`"});

inline constexpr auto kInitialFields = hydro::make_fields<InitialSpec>(
    "initial",
    hydro::Field<InitialSpec, std::optional<double>>{
        "x", &InitialSpec::x, "m", {}, "north; none: the first waypoint, else 0"},
    hydro::Field<InitialSpec, std::optional<double>>{
        "y", &InitialSpec::y, "m", {}, "east; none: the first waypoint, else 0"},
    hydro::Field<InitialSpec, std::optional<double>>{"heading_deg", &InitialSpec::heading_deg,
                                                     "deg", hydro::Bounds::closed(-360.0, 360.0),
                                                     "none: the path's initial heading, else 0"},
    hydro::Field<InitialSpec, double>{"speed", &InitialSpec::speed, "m/s",
                                      hydro::Bounds::closed(-3.0, 10.0), "initial surge speed"});

inline constexpr auto kAllocationFields = hydro::make_fields<AllocationSpec>(
    "allocation",
    hydro::Field<AllocationSpec, MixerChoice>{
        "mixer",
        &AllocationSpec::mixer,
        "-",
        {},
        "paper: the paper's small-angle mixer (α, x_BT, y_ST from the vessel); exact: weighted "
        "least squares with bounds on the real thruster geometry; none: the plugin returns "
        "thrusts"},
    hydro::Field<AllocationSpec, bool>{
        "delay_compensation",
        &AllocationSpec::delay_compensation,
        "",
        {},
        "filtered lead C(s) = (1 + τ_d s) / (1 + τ_d s / N) on the mixer's thrusts"},
    hydro::Field<AllocationSpec, std::array<double, 3>>{
        "tau_d", &AllocationSpec::tau_d, "s", hydro::Bounds::closed(0.0, 5.0),
        "lead time constants per thruster [stern left, stern right, bow]"},
    hydro::Field<AllocationSpec, double>{
        "lead_ratio", &AllocationSpec::lead_ratio, "-", hydro::Bounds::closed(1.0, 10.0),
        "N: the compensator's gain at high frequency (its noise gain; 1 = off)"},
    hydro::Field<AllocationSpec, std::array<double, 3>>{
        "weights", &AllocationSpec::weights, "1/N, 1/N, 1/(N m)", hydro::Bounds::positive(),
        "exact only: W = diag(w_x, w_y, w_m) of the residual"});

// The plain keys of `mission` (map, route, waypoints, turning_radius and quay_clearance, which
// take `auto`, are read by hand).
inline constexpr auto kMissionFields = hydro::make_fields<MissionSpec>(
    "mission",
    hydro::Field<MissionSpec, double>{"speed", &MissionSpec::speed, "m/s",
                                      hydro::Bounds::open_closed(0.0, 10.0),
                                      "mission speed (paper: 1.4 m/s)"},
    hydro::Field<MissionSpec, double>{"arrival_tolerance", &MissionSpec::arrival_tolerance, "m",
                                      hydro::Bounds::positive(),
                                      "the path counts as finished this far before its end"});

inline constexpr auto kOutputFields = hydro::make_fields<OutputSpec>(
    "output", hydro::Field<OutputSpec, double>{"telemetry_rate", &OutputSpec::telemetry_rate, "Hz",
                                               hydro::Bounds::closed(0.1, 1000.0),
                                               "telemetry rows per simulated second, <= 1/dt"});

}  // namespace usvsim
