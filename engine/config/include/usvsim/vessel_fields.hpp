// The field tables of a vessel asset's plain sections (assets/vessels/README.md's generated
// key tables; the loader is vessel_asset.cpp): the hull's coefficients, the electrical
// system, the 3-DOF reference model. The windage is hydro's own (hydro::kWindageFields).
// Lists, polygons and vectors (sections, thrusters, cg, inertia) are read by hand.
#pragma once

#include "usvsim/hydro/fields.hpp"
#include "usvsim/hydro/vessel.hpp"

namespace usvsim {

inline constexpr auto kHullCoefficientFields = hydro::make_fields<hydro::HullCoefficients>(
    "hull",
    hydro::Field<hydro::HullCoefficients, double>{
        "cd_sway", &hydro::HullCoefficients::cd_sway, "", hydro::Bounds::closed(0.0, 5.0),
        "2-D cross-flow drag coefficient in sway, on the projected submerged depth (Hoerner's "
        "curve, Fossen 2021 §6.7)"},
    hydro::Field<hydro::HullCoefficients, double>{
        "cd_heave", &hydro::HullCoefficients::cd_heave, "", hydro::Bounds::closed(0.0, 5.0),
        "2-D cross-flow drag coefficient in heave, on the projected submerged beam"},
    hydro::Field<hydro::HullCoefficients, double>{
        "form_factor", &hydro::HullCoefficients::form_factor, "", hydro::Bounds::closed(1.0, 3.0),
        "(1 + k) on the ITTC-57 friction line"},
    hydro::Field<hydro::HullCoefficients, double>{
        "residuary_coefficient", &hydro::HullCoefficients::residuary_coefficient, "",
        hydro::Bounds::closed(0.0, 0.2), "constant C_R on the wetted surface"},
    hydro::Field<hydro::HullCoefficients, double>{
        "min_reynolds", &hydro::HullCoefficients::min_reynolds, "", hydro::Bounds::closed(1e3, 1e8),
        "Reynolds number below which Cf is held"},
    hydro::Field<hydro::HullCoefficients, double>{
        "roll_drag_coefficient", &hydro::HullCoefficients::roll_drag_coefficient, "",
        hydro::Bounds::closed(0.0, 5.0),
        "cross-flow drag coefficient of the hull surface in roll (0: off): quadratic "
        "(eddy-making) roll damping of a hard-chine hull (Ikeda, Himeno & Tanaka 1978)"},
    hydro::Field<hydro::HullCoefficients, bool>{
        "munk_moment",
        &hydro::HullCoefficients::munk_moment,
        "",
        {},
        "keep the added-mass Munk yaw moment -(A22 - A11) u v"},
    hydro::Field<hydro::HullCoefficients, bool>{
        "roll_radiation",
        &hydro::HullCoefficients::roll_radiation,
        "",
        {},
        "roll damping by the frequency-dependent radiation model (radiation.hpp) instead of "
        "the frequency-independent linear roll damping"},
    hydro::Field<hydro::HullCoefficients, bool>{
        "lift",
        &hydro::HullCoefficients::hull_lift,
        "",
        {},
        "slender-body lift of the hull at its trailing edge (transom)"},
    hydro::Field<hydro::HullCoefficients, bool>{
        "wave_reflection",
        &hydro::HullCoefficients::wave_reflection,
        "",
        {},
        "the mean drift force of the short waves the hull reflects (reflection.hpp)"});

// hull.damping_ratio: linear damping as a fraction of critical, from the hydrostatics.
inline constexpr auto kDampingRatioFields = hydro::make_fields<hydro::HullCoefficients>(
    "damping_ratio",
    hydro::Field<hydro::HullCoefficients, double>{
        "heave", &hydro::HullCoefficients::zeta_heave, "", hydro::Bounds::closed(0.0, 2.0),
        "heave, at every frequency (stand-in for radiation damping)"},
    hydro::Field<hydro::HullCoefficients, double>{
        "roll", &hydro::HullCoefficients::zeta_roll, "", hydro::Bounds::closed(0.0, 2.0),
        "roll, at every frequency, or with `roll_radiation` the level at the roll natural "
        "frequency of the radiation model (radiation.hpp)"},
    hydro::Field<hydro::HullCoefficients, double>{"pitch", &hydro::HullCoefficients::zeta_pitch, "",
                                                  hydro::Bounds::closed(0.0, 2.0),
                                                  "pitch, at every frequency"});

inline constexpr auto kElectricalFields = hydro::make_fields<hydro::ElectricalParams>(
    "electrical",
    hydro::Field<hydro::ElectricalParams, double>{
        "bus_voltage", &hydro::ElectricalParams::bus_voltage, "V", hydro::Bounds::positive(),
        "motor current I = P / V", true},
    hydro::Field<hydro::ElectricalParams, double>{
        "hotel_current", &hydro::ElectricalParams::hotel_current, "A",
        hydro::Bounds::non_negative(),
        "constant non-propulsive load, included in the battery ampere-hours"});

// The scalar keys of each `thrusters[i]` (name, position and direction are read by hand;
// k_forward and k_reverse are required with `lag: shaft_speed`).
inline constexpr auto kThrusterFields = hydro::make_fields<hydro::ThrusterParams>(
    "thruster",
    hydro::Field<hydro::ThrusterParams, double>{"max_thrust", &hydro::ThrusterParams::max_thrust,
                                                "N", hydro::Bounds::positive(), "forward limit",
                                                true},
    hydro::Field<hydro::ThrusterParams, double>{"min_thrust", &hydro::ThrusterParams::min_thrust,
                                                "N", hydro::Bounds{.hi = 0.0}, "reverse limit",
                                                true},
    hydro::Field<hydro::ThrusterParams, double>{
        "tau", &hydro::ThrusterParams::tau, "s", hydro::Bounds::positive(),
        "first-order lag time constant (settling time ~ 4 tau), on the thrust or on the shaft "
        "speed (`lag`)",
        true},
    hydro::Field<hydro::ThrusterParams, double>{"deadband", &hydro::ThrusterParams::deadband, "N",
                                                hydro::Bounds::non_negative(),
                                                "commands with |c| below it give no thrust"},
    hydro::Field<hydro::ThrusterParams, double>{
        "diameter", &hydro::ThrusterParams::diameter, "m", hydro::Bounds::positive(),
        "propeller disc diameter (momentum-theory power)", true},
    hydro::Field<hydro::ThrusterParams, double>{
        "efficiency", &hydro::ThrusterParams::efficiency, "", hydro::Bounds::open_closed(0.0, 1.0),
        "overall efficiency eta in P = |T| (V_a + v_i) / eta (thruster.hpp)", true},
    hydro::Field<hydro::ThrusterParams, double>{
        "wake_fraction", &hydro::ThrusterParams::wake_fraction, "",
        hydro::Bounds::closed_open(0.0, 1.0),
        "w in the advance speed V_a = (1 - w) u_axial along the thruster's axis"},
    hydro::Field<hydro::ThrusterParams, hydro::ThrusterParams::Lag>{
        "lag",
        &hydro::ThrusterParams::lag,
        "",
        {},
        "what the lag acts on: the thrust, or the shaft speed n with T = k_forward n² (n >= 0), "
        "-k_reverse n² (n < 0), as Fossen's otter.py"});

namespace vessel_fields_detail {
using MP = hydro::ManeuveringParams;
using F = hydro::Field<MP, double>;
inline constexpr hydro::Bounds kNeg{.hi = 0.0};
inline constexpr hydro::Bounds kAny{};
}  // namespace vessel_fields_detail

inline constexpr auto kReferenceModelFields = [] {
  using namespace vessel_fields_detail;
  return hydro::make_fields<MP>(
      "reference_model",
      F{"m11", &MP::m11, "kg", hydro::Bounds::positive(), "mass + added mass in surge, >= mass",
        true},
      F{"m22", &MP::m22, "kg", hydro::Bounds::positive(), "mass + added mass in sway, >= mass",
        true},
      F{"m33", &MP::m33, "kg m^2", hydro::Bounds::positive(), "Izz + added inertia in yaw", true},
      F{"m23", &MP::m23, "kg m", kAny, "sway-yaw coupling of M (m22 m33 > m23²)"},
      F{"X_u", &MP::X_u, "", kNeg, "linear damping, N s/m"},
      F{"Y_v", &MP::Y_v, "", kNeg, "linear damping, N s/m"},
      F{"Y_r", &MP::Y_r, "", kAny, "linear coupling, N s"},
      F{"N_v", &MP::N_v, "", kAny, "linear coupling, N s"},
      F{"N_r", &MP::N_r, "", kNeg, "linear damping, N m s"},
      F{"Y_uv", &MP::Y_uv, "", kNeg, "speed-proportional lift, kg/m: Y += Y_uv |u| v"},
      F{"Y_ur", &MP::Y_ur, "", kAny, "kg: Y += Y_ur |u| r"},
      F{"N_uv", &MP::N_uv, "", kAny, "kg: N += N_uv |u| v"},
      F{"N_ur", &MP::N_ur, "", kNeg, "speed-proportional lift, kg m: N += N_ur |u| r"},
      F{"X_uu", &MP::X_uu, "", kNeg, "quadratic X_|u|u"},
      F{"Y_vv", &MP::Y_vv, "", kNeg, "quadratic Y_|v|v"},
      F{"Y_rv", &MP::Y_rv, "", kAny, "quadratic cross term Y_|r|v"},
      F{"Y_vr", &MP::Y_vr, "", kAny, "quadratic cross term Y_|v|r"},
      F{"Y_rr", &MP::Y_rr, "", kAny, "quadratic Y_|r|r"},
      F{"N_vv", &MP::N_vv, "", kAny, "quadratic N_|v|v"},
      F{"N_rv", &MP::N_rv, "", kAny, "quadratic cross term N_|r|v"},
      F{"N_vr", &MP::N_vr, "", kAny, "quadratic cross term N_|v|r"},
      F{"N_rr", &MP::N_rr, "", kNeg, "quadratic N_|r|r"},
      hydro::Field<MP, bool>{
          "munk_moment", &MP::munk_moment, "", {}, "keep (M_A22 - M_A11) u v in C_A"});
}();

}  // namespace usvsim
