// Vessel parameters (pure data, SI units) and the small value types the force models share.
//
// Frames (DESIGN.md §2): world N is North-East-Down; body B is Forward-Starboard-Down with its
// origin at the reference point R = midship (half of length_oa) at the design waterline.
// The centre of gravity C sits at r_cg_B from R. Rigid-body states and wrenches are about C.
//
// A vessel asset (assets/vessels/*.yaml, schema in assets/vessels/README.md) is read into a
// VesselParams by usvsim::load_vessel (engine/config/include/usvsim/vessel_asset.hpp), which checks
// every number; the force models (hull.hpp, thruster.hpp, maneuvering3dof.hpp) take it as given.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "usvsim/hydro/fields.hpp"
#include "usvsim/hydro/wind.hpp"  // WindageParams

namespace usvsim::hydro {

// Properties of the water the vessel floats in (defaults: sea water at 15 C).
struct FluidProperties {
  double rho = 1025.0;  // kg/m^3
  double nu = 1.19e-6;  // m^2/s, kinematic viscosity (ITTC 2011, sea water 15 C)
  double g = 9.80665;   // m/s^2
};

// A force and a moment, both expressed in B; the moment is about the point the producer states
// (the CG everywhere in the hull, thruster and physics code).
struct Wrench {
  Eigen::Vector3d F_B = Eigen::Vector3d::Zero();  // N
  Eigen::Vector3d M_B = Eigen::Vector3d::Zero();  // N m
  Wrench& operator+=(const Wrench& o) {
    F_B += o.F_B;
    M_B += o.M_B;
    return *this;
  }
};

// Rigid-body state of the CG C: what the hull model reads.
struct BodyState {
  Eigen::Vector3d p_NC_N = Eigen::Vector3d::Zero();          // m, CG position in N
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();  // attitude, R_NB (unit)
  Eigen::Vector3d v_NC_B = Eigen::Vector3d::Zero();  // m/s, CG velocity in N, expressed in B
  Eigen::Vector3d w_NB_B = Eigen::Vector3d::Zero();  // rad/s, angular velocity, in B
};

// One transverse hull section (a strip of the hull between x_B - dx/2 and x_B + dx/2).
struct HullSection {
  double x_B = 0.0;  // m, longitudinal position of the strip centre in B
  double dx = 0.0;   // m, strip length (> 0)
  // Closed polygon in the body (y, z) plane, z DOWN (keel at z = +T, deck at z < 0). Stored
  // counter-clockwise in (y, z) (positive shoelace area with y first, z second) and WITHOUT
  // repeating the first vertex: the edge from the last vertex back to the first closes it.
  // The loader normalises the orientation; it must be simple (no self-intersection).
  std::vector<Eigen::Vector2d> yz;
};

struct ThrusterParams {
  std::string name;
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();    // m, from the reference point
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitX();  // unit: force of a positive thrust
  double max_thrust = 0.0;                                 // N, > 0, forward limit
  double min_thrust = 0.0;                                 // N, <= 0, reverse limit
  double tau = 0.5;            // s, > 0, first-order lag time constant (settling ~ 4 tau)
  double deadband = 0.0;       // N, >= 0: |command| < deadband gives no thrust
  double diameter = 0.1;       // m, > 0, propeller disc diameter (momentum-theory power)
  double efficiency = 0.5;     // (0, 1], eta in P = T (V_a + v_i) / eta (thruster.hpp)
  double wake_fraction = 0.0;  // [0, 1), w: advance speed V_a = (1 - w) u_axial (thruster.hpp)
  // Which state the first-order lag acts on: the thrust itself, or the propeller shaft speed n
  // with T = k_forward n^2 (n >= 0) or -k_reverse n^2 (n < 0), as Fossen's otter.py.
  enum class Lag { thrust, shaft_speed };
  Lag lag = Lag::thrust;
  double k_forward = 0.0;  // N s^2/rad^2, > 0 when lag = shaft_speed
  double k_reverse = 0.0;  // N s^2/rad^2, > 0 when lag = shaft_speed
};

inline constexpr EnumName<ThrusterParams::Lag> kThrusterLagNames[] = {
    {ThrusterParams::Lag::thrust, "thrust"}, {ThrusterParams::Lag::shaft_speed, "shaft_speed"}};
constexpr std::span<const EnumName<ThrusterParams::Lag>> enum_names(ThrusterParams::Lag) {
  return kThrusterLagNames;
}

struct ElectricalParams {
  double bus_voltage = 24.0;   // V, > 0
  double hotel_current = 0.0;  // A, >= 0, constant non-propulsive load (electronics)
};

// A lifting appendage (skeg, keel, fin, strut) in sway: small-angle lift on the local
// transverse velocity, Y = -1/2 rho A C_L_alpha |u_r| v_fin (hull.hpp).
struct FinParams {
  std::string name;
  double x_B = 0.0;         // m, centre of pressure
  double z_B = 0.0;         // m
  double area = 0.0;        // m^2, lateral (side) area, > 0
  double lift_slope = 0.0;  // 1/rad, dC_L/d(alpha), > 0 (low aspect ratio: pi AR / 2, Jones)
};

// Coefficients of the strip hull model (hull.hpp).
struct HullCoefficients {
  double cd_sway = 1.0;                // 2-D cross-flow drag coefficient, sway (on projected draft)
  double cd_heave = 1.0;               // 2-D cross-flow drag coefficient, heave (on projected beam)
  double form_factor = 1.2;            // (1 + k) on the ITTC-57 friction line
  double residuary_coefficient = 0.0;  // C_R on the wetted surface (wave-making etc.)
  double min_reynolds = 1e5;           // Re below which Cf is held (the line diverges at 100)
  // Linear damping as a fraction of critical, from the hydrostatics (stand-in for radiation):
  // heave and pitch at every frequency; roll too, or, with roll_radiation, the level of the
  // frequency-dependent roll radiation model at the roll natural frequency (hull.hpp item 7).
  double zeta_heave = 0.2;
  double zeta_roll = 0.1;
  double zeta_pitch = 0.2;
  // Cross-flow drag coefficient of the hull surface in roll (>= 0; 0: off): the quadratic,
  // eddy-making roll damping of a hard-chine hull, M = -1/2 rho C_D |p| p sum dx int |h|^3 ds
  // over the submerged contour at equilibrium (h the roll lever of the contour normal; hull.cpp).
  double roll_drag_coefficient = 0.0;
  // Added mass diagonal (surge, sway, heave: kg; roll, pitch, yaw: kg m^2), about the CG.
  // nullopt: strip theory from the sections (Lewis forms; see hull.hpp).
  std::optional<std::array<double, 6>> added_mass;
  // Extra damping at the CG in surge, sway, yaw (>= 0; defaults 0): linear (N s/m, N s/m,
  // N m s) and quadratic (N s^2/m^2, N s^2/m^2, N m s^2) on the velocity relative to the
  // water; for effects the strips do not model (e.g. Fossen's published Otter damping).
  Eigen::Vector3d extra_linear_damping = Eigen::Vector3d::Zero();
  Eigen::Vector3d extra_quadratic_damping = Eigen::Vector3d::Zero();
  // Keep the added-mass Munk yaw moment -(A22 - A11) u_r v_r (Fossen 2021 eq. 6.44's C_A).
  // Fossen's otter.py of 2024-03 keeps it (earlier versions set CA[5,0] = CA[5,1] = 0).
  bool munk_moment = true;
  // Roll damping by the frequency-dependent radiation model (hull.hpp item 7) instead of the
  // frequency-independent -d44 p. Off by default: with it, more runs of the paper's wave cases
  // capsize after a quay contact (docs/studies/capsize.md).
  bool roll_radiation = false;
  // Slender-body lift of the hull at its trailing edge (hull.hpp): the counterpart of the Munk
  // moment for a hull whose flow separates at the stern (a transom).
  bool hull_lift = true;
  // The mean drift force of the short waves the hull reflects (reflection.hpp): the part of the
  // second-order wave force that strip theory, having no diffracted wave, lacks.
  bool wave_reflection = true;
  std::vector<FinParams> fins;
};

// The 3-DOF (surge, sway, yaw) reference manoeuvring model (Fossen 2021, Handbook of Marine
// Craft Hydrodynamics and Motion Control, 2nd ed., §6.6/ch. 8):
//   M nu_r_dot + C_RB(nu_r) nu_r + C_A(nu_r) nu_r + D(nu_r) nu_r = tau,  nu = (u, v, r) at CG.
// Hydrodynamic derivatives use Fossen's signs (damping derivatives are <= 0).
struct ManeuveringParams {
  double m11 = 0.0, m22 = 0.0, m33 = 0.0;  // kg, kg, kg m^2: mass (inertia) + added mass
  double m23 = 0.0;                        // kg m, sway-yaw coupling of M (symmetric)
  // Linear damping derivatives X_u, Y_v, Y_r, N_v, N_r.
  double X_u = 0.0, Y_v = 0.0, Y_r = 0.0, N_v = 0.0, N_r = 0.0;
  // Speed-proportional (lift) terms Y_|u|v, Y_|u|r, N_|u|v, N_|u|r: Y += Y_uv |u_r| v_r +
  // Y_ur |u_r| r (the hull's trailing-edge lift and the fins; forward-motion values).
  double Y_uv = 0.0, Y_ur = 0.0, N_uv = 0.0, N_ur = 0.0;
  // Quadratic: X_|u|u; Y_|v|v, Y_|r|v, Y_|v|r, Y_|r|r; N_|v|v, N_|r|v, N_|v|r, N_|r|r.
  double X_uu = 0.0;
  double Y_vv = 0.0, Y_rv = 0.0, Y_vr = 0.0, Y_rr = 0.0;
  double N_vv = 0.0, N_rv = 0.0, N_vr = 0.0, N_rr = 0.0;
  // Cross-flow drag strips (Fossen 2021 §6.7 "cross-flow drag principle"; his crossFlowDrag):
  //   Y = -1/2 rho Cd sum T(x) dx |v_r + x r| (v_r + x r),  N = same with the lever x,
  // over `strips` strips from x_aft to x_fore (B frame) with a draft varying linearly from
  // draft_aft to draft_fore. cd = 0 switches it off.
  // cf_from_hull: the strips are instead the hull's own sections with their projected drafts
  // at the floating equilibrium (the cross-flow integrand of the 6-DOF hull at rest).
  double cf_cd = 0.0;
  double cf_x_aft = 0.0, cf_x_fore = 0.0;
  double cf_draft_aft = 0.0, cf_draft_fore = 0.0;
  int cf_strips = 20;
  bool cf_from_hull = false;
  bool munk_moment = true;  // keep (M_A22 - M_A11) u_r v_r in C_A (as HullCoefficients)
};

// Geometry the paper's control mixer uses (allocation.hpp).
struct MixerGeometry {
  double alpha = 0.0;  // rad, toe-in of the stern thrusters
  double x_bt = 0.0;   // m, CG -> bow thruster, positive forward
  double y_st = 0.0;   // m, CG -> each stern thruster, lateral, positive
};

// Hydrostatics and derived numbers at the floating equilibrium, from the sections
// (compute_hydrostatics in hull.hpp). Filled once, by the loader (load_vessel, for its fluid);
// the hull model of a run reuses them.
struct HydrostaticSummary {
  // Equilibrium pose (x = y = yaw = 0): reference-point depth and attitude.
  double z_ref = 0.0;  // m, N-frame z of the reference point (> 0: floats deeper than design)
  double roll = 0.0, pitch = 0.0;  // rad
  double volume = 0.0;             // m^3, displaced at equilibrium (= m / rho)
  double full_volume = 0.0;        // m^3, the whole hull submerged
  double draft = 0.0;              // m, deepest submerged point below the waterline
  Eigen::Vector3d centre_of_buoyancy_B = Eigen::Vector3d::Zero();
  double waterplane_area = 0.0;              // m^2
  double lcf = 0.0;                          // m, x_B of the waterplane centroid
  double i_t = 0.0, i_l = 0.0;               // m^4, waterplane second moments (about its centroid)
  double gm_t = 0.0, gm_l = 0.0;             // m, metacentric heights
  double wetted_surface = 0.0;               // m^2
  double waterline_length = 0.0;             // m, length of the wet strips
  double c33 = 0.0, c44 = 0.0, c55 = 0.0;    // N/m, N m/rad, N m/rad
  std::array<double, 6> added_mass{};        // used values (asset or strip theory)
  std::array<double, 6> strip_added_mass{};  // strip theory (Lewis) values, for reference
  // Trailing-edge sections for the hull lift: 2-D sway added mass (Lewis) of the aftmost and
  // foremost wet strips, their outer edges (x_B) and centroid depths (z_B).
  double a22_aft = 0.0, a22_fore = 0.0;        // kg/m
  double x_aft_edge = 0.0, x_fore_edge = 0.0;  // m
  double z_aft = 0.0, z_fore = 0.0;            // m
  // Linear damping (N s/m, N m s, N m s): heave, pitch; roll at the roll natural frequency.
  double d33 = 0.0, d44 = 0.0, d55 = 0.0;
  // The strips' 2-D radiation damping (radiation.hpp) at the natural frequencies, for
  // comparison with d33, d44, d55 (not applied: hull.hpp item 7).
  double d33_radiation = 0.0, d44_radiation = 0.0, d55_radiation = 0.0;
  double d44_quadratic = 0.0;  // N m s^2, quadratic roll damping (roll_drag_coefficient)
  double t_heave = 0.0, t_roll = 0.0, t_pitch = 0.0;  // s, undamped natural periods
};

// When a run counts as capsized (the simulation ends it as failed): |roll| above roll_limit or
// |pitch| above pitch_limit (ZYX Euler angles of the body) for longer than `time`. Defaults:
// 60 deg and 45 deg, conservative bounds below the angle of vanishing stability of small
// monohull and catamaran USVs, and 2 s, longer than a roll or pitch period of such craft (the
// Otter's are 0.92 s), so that one wave-induced excursion does not count but a boat lying on
// its side or upside down does.
struct CapsizeLimits {
  double roll_limit = 60.0 * 3.14159265358979323846 / 180.0;   // rad, (0, pi]
  double pitch_limit = 45.0 * 3.14159265358979323846 / 180.0;  // rad, (0, pi/2]
  double time = 2.0;                                           // s, >= 0
};

struct VesselParams {
  std::string name;
  std::string description;
  double length_oa = 0.0;  // m
  double beam = 0.0;       // m
  double draft = 0.0;      // m, design draft (keel below the reference waterline), nominal
  double mass = 0.0;       // kg
  Eigen::Vector3d r_cg_B = Eigen::Vector3d::Zero();  // m, CG from the reference point
  // kg m^2, about the CG in body axes. The body axes are principal axes (the physics world
  // uses the diagonal; the loader rejects products of inertia).
  Eigen::Matrix3d inertia_cg_B = Eigen::Matrix3d::Identity();
  std::vector<HullSection> hull;  // aft to fore
  HullCoefficients hull_coefficients;
  std::vector<ThrusterParams> thrusters;  // order: [stern_left, stern_right, bow] (V2500)
  ElectricalParams electrical;
  WindageParams windage;
  ManeuveringParams maneuvering;
  MixerGeometry mixer;
  CapsizeLimits capsize;
  HydrostaticSummary hydrostatics;  // derived (filled by the loader)
};

}  // namespace usvsim::hydro
