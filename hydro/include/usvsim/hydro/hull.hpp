// Strip-theory hull force model (DESIGN.md §4.2): buoyancy, cross-flow drag, surge
// resistance, added-mass Coriolis/Munk terms and light heave/roll/pitch damping, from the
// transverse sections of a vessel asset, every step.
//
// Per section i (centre x_i, length dx_i, polygon P_i in the body (y, z) plane), every step:
//   1. The water surface at the section centre's horizontal position (x_N, y_N): elevation eta
//      (positive up, surface at z_N = -eta) and slopes (d eta/dx_N, d eta/dy_N), from the wave
//      field (WaveField::sample_line over the evenly spaced centres; flat water without one).
//   2. The local surface as a plane gives a half-plane in the section: a body point (x_i, y, z)
//      is submerged where d(y, z) = c0 + cy y + cz z > 0, d being its depth below the surface:
//        d = z_N(p) + eta + eta_x (x_N(p) - x_N0) + eta_y (y_N(p) - y_N0),  p = p_N(x_i, y, z).
//   3. P_i is clipped by that half-plane (one pass of Sutherland & Hodgman 1974, "Reentrant
//      polygon clipping", CACM 17(1), exact for any simple polygon against one half-plane):
//      submerged area A_i and centroid c_i (shoelace sums), wetted girth (submerged boundary
//      length), projected submerged depth h_i and beam b_i (extent of the clipped polygon along
//      body z and y) and the waterline chord length(s).
//   4. Buoyancy rho g A_i dx_i, vertically up (-z_N), at c_i: restoring in heave, roll and pitch
//      and, in waves, the Froude–Krylov force of the undisturbed pressure field.
//   5. The velocity of c_i through the water, v = v_C + w x (c_i - r_cg) - R^T (u_current +
//      u_wave), gives the cross-flow drag (Fossen 2021 §6.7, the cross-flow principle with a
//      2-D drag coefficient as in Hoerner 1965, "Fluid-Dynamic Drag"):
//        sway  Y_i = -1/2 rho Cd_sway  h_i dx_i |v_y| v_y,
//        heave Z_i = -1/2 rho Cd_heave b_i dx_i |v_z| v_z,
//      and the surge resistance, spread over the strips by their wetted girth g_i:
//        X_i = -1/2 rho [(1 + k) Cf + C_R] g_i dx_i |v_x| v_x,
//        Cf = 0.075 / (log10 Re - 2)^2 (ITTC 1957 model-ship correlation line),
//        Re = |u_r| L_wl / nu, held at min_reynolds below it.
//      (Their moments about the CG give yaw, roll and pitch damping.)
// Then, at the CG:
//   6. Added-mass Coriolis and centripetal terms -C_A(nu_r) nu_r (Fossen 2021 eq. 6.43, 6.44
//      with a diagonal M_A): force -w_z x (A_v nu_1r) (w_z: the yaw-rate part of w, about the
//      vertical), moment: the yaw Munk moment, the yaw part of -nu_1r x (A_v nu_1r),
//      nu_1r the CG velocity relative to the water (HullCoefficients::munk_moment can drop it,
//      as Fossen's Otter). The vertical-plane parts of the Kirchhoff moment (roll
//      (A33 - A22) v w, pitch -(A33 - A11) u w, and -w x (A_w w)) are left out: they need a
//      constant-A fluid kinetic energy, which a surface hull's frequency-dependent A33, A44,
//      A55 do not have (hull.cpp; docs/studies/capsize.md).
//   7. Damping where radiation damping is: heave -d33 z_dot (vertical, on the CG's vertical
//      velocity in N relative to the water), pitch -d55 q, roll -d44 p, with d = 2 zeta
//      sqrt(C (M + A)) from the hydrostatics (zeta from the asset), frequency-independent; or,
//      for roll with HullCoefficients::roll_radiation (off by default), a radiation
//      model that depends on the frequency and vanishes at low frequency (radiation.hpp:
//      Cummins' convolution as a second-order state-space model, pole pair at the roll natural
//      frequency), at the asset's linear roll damping 2 zeta_roll sqrt(C44 M44) there, plus the
//      quadratic roll damping. Its states (RadiationState) belong to the caller: compute()
//      reads them and stores the roll rate, advance_radiation() integrates them over a step.
//      The same model for heave and pitch with the strips' 2-D damping (d33_radiation,
//      d55_radiation) was tried and is not used: its low-frequency added mass (Kramers-Kronig
//      of a band-pass that large: 2850 kg on the V2500 against A33 = 431 kg) gave a slow creep
//      mode after a drop (docs/WAVES.md, "Radiation damping").
//   8. Lift in sway proportional to the forward speed: the hull's slender-body trailing-edge
//      lift (Newman 1977 §7.10; Jones 1946), Y = -|u_r| a22(x_TE) v_TE at the transom (or the
//      bow, going astern), and lifting fins (skegs), Y = -1/2 rho A C_L_alpha |u_r| v_fin.
//      Without it the strip hull has the destabilising Munk moment but none of the lift that
//      makes a real hull track straight (hull.cpp).
//   9. Optional extra linear/quadratic damping in surge, sway and yaw (the asset's).
// Added masses, the terms of 6. and the terms of 7. to 9. are scaled by the submergence factor
// f = min(1, 2 V / V_eq) (added mass vanishes as the hull leaves the water, so a hull dropped
// from the air falls at g, not at g m/(m + A33); held at 1 in waves, see hull.cpp).
//
// Waves (docs/WAVES.md: terms that are products of two first-order oscillations have a mean, the
// wave drift; only the physical ones are kept):
//  - the Froude–Krylov load clips each section by the plane of equal incident-wave pressure at
//    its mean depth (the Smith effect), not by the surface (hull.cpp);
//  - the Morison inertia term acts on each section's EQUILIBRIUM area and centroid in the
//    heading frame: strictly linear;
//  - the wave velocity in the drag and the whole-hull relative velocity is taken at each
//    section's actual depth (first order about the field's depth_ref): with the horizontal
//    position already the actual one, a hull that follows the orbits sees the Lagrangian mean
//    velocity, i.e. drifts with the Stokes drift;
//  - the added-mass force is linear (heading frame, yaw-rate centripetal terms only; see
//    added_mass_scaled(q) and frame_terms(q));
//  - the mean force of the short waves the hull reflects, which strip theory has no wave for, is
//    added from the asymptotic short-wave formula with Fujii & Takahashi's draft factor
//    (reflection.hpp; HullCoefficients::wave_reflection), scaled by f, in H, at the waterline.
//
// Added mass is applied STABLY (DESIGN.md §4.2): not as -A a with the previous step's
// acceleration, but by scaling the net body-axis force and moment (gravity, applied by the
// caller, included) by m/(m + A_ii) and I_ii/(I_ii + A_ii) (added_mass_scaled). A rigid-body
// integrator that integrates world-frame linear momentum (m dv_N/dt = F) and body rates
// (I dw/dt = M, no gyroscopic term) then solves Fossen's
//   (M_RB + M_A) nu_dot + C_RB(nu) nu + C_A(nu_r) nu_r + ... = tau
// exactly, provided the net wrench includes frame_terms(): the integrator's own rigid-body
// Coriolis term acts on m only, frame_terms adds the A_v (w x nu_1r) that the scaling takes out
// and the gyroscopic -w x (I w) (see hull.cpp for the derivation).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/radiation.hpp"
#include "usvsim/hydro/reflection.hpp"
#include "usvsim/hydro/vessel.hpp"
#include "usvsim/hydro/waves.hpp"

namespace usvsim::hydro {

// What the hull sees of the water: waves (nullptr: flat, calm water at z_N = 0) and the
// current (a CurrentModel sampled at each strip's centroid depth, or, without one, the uniform
// current_N).
struct WaterSurfaceView {
  const WaveField* waves = nullptr;
  const CurrentModel* current = nullptr;
  Eigen::Vector3d current_N = Eigen::Vector3d::Zero();  // m/s, used when current == nullptr
  // Optional: the reflection drift's per-run part for `waves` and this hull (reflection.hpp),
  // built once by the caller (PhysicsWorld); without it compute() forms it every step.
  const ReflectionSea* reflection = nullptr;
};

// Result of clipping one section polygon by a half-plane.
struct SectionClip {
  double area = 0.0;                                   // m^2, submerged area (0 when dry)
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // (y, z) of the submerged part
  double girth = 0.0;               // m, submerged boundary length (without the chord)
  double chord = 0.0;               // m, waterline length inside the polygon
  double chord_m1 = 0.0;            // m^2, int s ds over the chord(s)
  double chord_m2 = 0.0;            // m^3, int s^2 ds over the chord(s)
  double y_min = 0.0, y_max = 0.0;  // extent of the submerged part along y (m)
  double z_min = 0.0, z_max = 0.0;  // ... and along z (m)
};

// Clips the closed polygon (ys[j], zs[j]), j < n (the edge n-1 -> 0 closes it; counter-
// clockwise in (y, z)), to the half-plane c0 + cy y + cz z > 0. The chord coordinate s runs
// along (cz, -cy) / |(cy, cz)|; the chord integrals are exact for any simple polygon (a
// crossing into the half-plane adds F(s), one out of it subtracts F(s), F the antiderivative).
// edge_len (optional) holds the n edge lengths (edge j: vertex j -> j+1). No allocation.
SectionClip clip_section(const double* ys, const double* zs, std::size_t n, double c0, double cy,
                         double cz, const double* edge_len = nullptr);

// ITTC-57 friction line, Cf = 0.075 / (log10 Re - 2)^2, Re held at re_min below it.
double ittc57_cf(double reynolds, double re_min = 1e5);

// 2-D added masses of a section by the Lewis form (Lewis 1929; coefficients as Journée &
// Massie 2001, "Offshore Hydromechanics", §5 "Lewis conformal mapping"), from its waterline
// half-beam b, draft T and submerged area A; the mapping z = M (zeta + a1/zeta + a3/zeta^3):
//   heave (infinite frequency, free surface phi = 0: half the double body)
//     a33 = rho pi M^2 / 2 [(1 + a1)^2 + 3 a3^2]
//   sway (manoeuvring: free surface as a rigid wall, half the double body)
//     a22 = rho pi M^2 / 2 [(1 - a1)^2 + 3 a3^2]
//   roll about the waterline centre (half the rotating double body, from the kinetic energy of
//   the mapped rotation potential; for an ellipse it is Newman 1977 Table 4.2's
//   rho pi (a^2 - b^2)^2 / 8 halved)
//     a44 = rho pi M^4 [a1^2 (1 + a3)^2 + 2 a3^2]
// A (b/T, sigma) pair outside the valid (non-re-entrant) Lewis range has sigma moved to the
// nearest valid value. Returns zeros for a degenerate section.
struct LewisAddedMass {
  double a22 = 0.0, a33 = 0.0, a44 = 0.0;  // kg/m, kg/m, kg m^2/m
  double a1 = 0.0, a3 = 0.0, sigma_used = 0.0;
};
LewisAddedMass lewis_added_mass(double half_beam, double draft, double area, double rho);

// Hydrostatics and derived numbers at the floating equilibrium (found by Newton iteration on
// heave, roll and pitch so that rho V = m and the centre of buoyancy is below the CG), and the
// strip added masses (A22 = sum a22 dx, A33 = sum a33 dx, A44 = sum a44 dx, A55 = sum a33
// (x - x_G)^2 dx, A66 = sum a22 (x - x_G)^2 dx; surge after Söding 1982 as in Fossen 2021
// §6.4: A11 = 2.7 rho V^(5/3) / L^2), the damping coefficients and natural periods
//   T3 = 2 pi sqrt((m + A33) / (rho g Awp)), T4 = 2 pi sqrt((Ixx + A44) / (rho g V GM_T)),
//   T5 = 2 pi sqrt((Iyy + A55) / (rho g V GM_L)).
// Throws std::invalid_argument when the hull cannot float (too heavy: the message says
// "sinks: needs X m^3, hull holds Y m^3") or no equilibrium is found.
HydrostaticSummary compute_hydrostatics(const VesselParams& p, const FluidProperties& fluid = {});
// How many times compute_hydrostatics has run in this process (all threads), for the tests that
// check a run computes them once (at load_vessel) and reuses them.
std::size_t hydrostatics_computations() noexcept;

// Buoyancy, centre of buoyancy and waterplane of the hull at a given pose of the reference
// point (N frame) in calm water: the static part of HullModel, for tests and tools.
struct StaticBuoyancy {
  double volume = 0.0;                                 // m^3
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();  // m
  double waterplane_area = 0.0;                        // m^2 (chords x dx)
  double wetted_surface = 0.0;                         // m^2
};
StaticBuoyancy static_buoyancy(const VesselParams& p, const Eigen::Vector3d& p_NR_N,
                               const Eigen::Quaterniond& q_NB);

struct HullDiagnostics {
  double volume = 0.0;             // m^3, displaced
  double added_mass_factor = 0.0;  // f = min(1, 2 V / V_eq)
  double buoyancy = 0.0;           // N
  double wetted_surface = 0.0;     // m^2
  double resistance = 0.0;         // N, surge friction + residuary (sum of -X_i)
  double reynolds = 0.0;
  int wet_sections = 0;
  Eigen::Vector3d centre_of_buoyancy_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d current_B = Eigen::Vector3d::Zero();  // m/s, current at the CG in B
  // m/s, the water the hull floats in, in B: current_B plus the volume-averaged wave orbital
  // velocity (the velocity that C_A and frame_terms() take the hull's motion relative to).
  Eigen::Vector3d water_B = Eigen::Vector3d::Zero();
  // The hull wrench split by term (about the CG, in B; they sum to compute()'s output), for
  // the mean-force breakdown (tools/wave_forces):
  Wrench buoyancy_wrench;      // hydrostatics and Froude-Krylov (the clipped sections)
  Wrench drag_wrench;          // strip cross-flow drag and surge resistance
  Wrench wave_inertia_wrench;  // Morison inertia (wave-particle acceleration)
  Wrench coriolis_wrench;      // added-mass Coriolis / Munk terms
  Wrench damping_wrench;       // heave/roll/pitch damping and the extra CG damping
  Wrench lift_wrench;          // hull trailing-edge and fin lift
  Wrench reflection_wrench;    // short-wave reflection drift (reflection.hpp)
};

// The memory of the radiation force (radiation.hpp): the two states of the roll model and the
// input compute() stored for the next advance_radiation().
struct RadiationState {
  double x1 = 0.0, x2 = 0.0, u = 0.0;  // roll: rad, rad/s, rad/s
};

class HullModel {
 public:
  static constexpr std::size_t kMaxSections = 512;

  // Precomputes everything (section arrays, hydrostatics, added mass, damping). Throws
  // std::invalid_argument for unusable parameters (no sections, > kMaxSections, a hull that
  // cannot float: see compute_hydrostatics).
  explicit HullModel(const VesselParams& params, const FluidProperties& fluid = {});
  // The same from hydrostatics already computed, hs = compute_hydrostatics(params, fluid) (the
  // vessel loader's VesselParams::hydrostatics): used as given, not computed again.
  HullModel(const VesselParams& params, const HydrostaticSummary& hs,
            const FluidProperties& fluid = {});

  // Hull wrench about the CG in B at state s and time t (see the file comment). const, no
  // allocation, no mutable state: one model can serve several threads.
  // rad: the radiation states (read: the radiation force; written: its inputs at s); nullptr:
  // no radiation force (the static and quasi-static uses).
  void compute(const BodyState& s, const WaterSurfaceView& water, double t, Wrench& out_about_cg_B,
               HullDiagnostics* diag = nullptr, RadiationState* rad = nullptr) const;

  // Integrates the radiation states over dt with the inputs the last compute() stored (held
  // over the step; trapezoidal rule, A-stable). No allocation.
  void advance_radiation(RadiationState& rad, double dt) const;
  // The roll radiation model (about the CG).
  [[nodiscard]] const RadiationFit& roll_radiation() const { return rad_roll_; }
  // The short-wave reflection drift's tables (empty with wave_reflection off).
  [[nodiscard]] const WaveReflection& reflection() const { return reflection_; }

  // Scales the net wrench about the CG (all forces, gravity included) per body axis by
  // m/(m + f A_ii) and I_ii/(I_ii + f A_ii) (f = added_mass_factor from compute()).
  [[nodiscard]] Wrench added_mass_scaled(const Wrench& net_about_cg_B, double f = 1.0) const;
  // The same with the FORCE scaled in the heading frame H (yaw only: surge and sway
  // horizontal, heave vertical), the moment in B: the linear-seakeeping form the engine uses.
  // The body-axis form rotates A33 (431 kg on the V2500) with the pitch and roll, and the
  // product of that first-order rotation with the first-order vertical force is a spurious
  // mean surge force in waves (several N in sea state 4-5; docs/WAVES.md). In calm water at small
  // heel and trim the two forms agree to the cosine of the angle.
  [[nodiscard]] Wrench added_mass_scaled(const Wrench& net_about_cg_B,
                                         const Eigen::Quaterniond& q_NB, double f) const;

  // Terms that make an integrator of world-frame linear momentum and of body rates without a
  // gyroscopic term (Bullet with its gyroscopic flag off) solve Fossen's equations with the
  // added mass (see the file comment): force f A_v (w x v_r), moment -w x (I w).
  [[nodiscard]] Wrench frame_terms(const Eigen::Vector3d& v_r_B, const Eigen::Vector3d& w_B,
                                   double f = 1.0) const;
  // Companion of the heading-frame added_mass_scaled: the frame turns with the yaw rate (the
  // angular velocity about the vertical) only, so only that rate enters the force; the moment
  // is the rigid-body gyroscopic -w x (I w) with the whole w.
  [[nodiscard]] Wrench frame_terms(const Eigen::Vector3d& v_r_B, const Eigen::Vector3d& w_B,
                                   const Eigen::Quaterniond& q_NB, double f) const;

  // Gravity m g (0, 0, 1)_N in B, through the CG (no moment).
  [[nodiscard]] Wrench gravity(const Eigen::Quaterniond& q_NB) const;

  // Calm-water resistance in steady straight motion at surge speed u through the water, at
  // the equilibrium wetted surface: 1/2 rho S [(1 + k) Cf(Re) + C_R] |u| u (N, along -x).
  [[nodiscard]] double calm_water_resistance(double u) const;

  [[nodiscard]] const HydrostaticSummary& hydrostatics() const { return hs_; }
  [[nodiscard]] const std::array<double, 6>& added_mass() const { return hs_.added_mass; }
  [[nodiscard]] const FluidProperties& fluid() const { return fluid_; }
  [[nodiscard]] double mass() const { return mass_; }
  [[nodiscard]] const Eigen::Vector3d& inertia_diagonal() const { return inertia_; }
  [[nodiscard]] const Eigen::Vector3d& r_cg_B() const { return r_cg_; }
  [[nodiscard]] std::size_t section_count() const { return sec_x_.size(); }
  [[nodiscard]] bool evenly_spaced() const { return evenly_spaced_; }

 private:
  // The parts of compute() (hull.cpp, in the order they run).
  struct StepContext;
  struct StripSums;
  StepContext make_context(const BodyState& s, const WaterSurfaceView& water) const;
  void strip_pass(const StepContext& c, const WaterSurfaceView& water, double t,
                  StripSums& sum) const;
  void sample_chunk(const StepContext& c, const WaterSurfaceView& water, double t, std::size_t base,
                    std::size_t m, WaveSample* out) const;
  SectionClip clip_in_waves(const StepContext& c, std::size_t i, const WaveSample* ws) const;
  void velocity_at_section_depth(const StepContext& c, std::size_t i, WaveSample& ws) const;
  void section_wave_inertia(const StepContext& c, std::size_t i, const Eigen::Vector3d& a_N,
                            StripSums& sum) const;
  void section_drag(const StepContext& c, const WaterSurfaceView& water, std::size_t i,
                    const SectionClip& sc, const WaveSample* ws, StripSums& sum) const;
  void coriolis_terms(const StepContext& c, double fsub, const Eigen::Vector3d& v_r,
                      Eigen::Vector3d& F, Eigen::Vector3d& M) const;
  void damping_terms(const StepContext& c, double fsub, const Eigen::Vector3d& v_r,
                     Eigen::Vector3d& F, Eigen::Vector3d& M, RadiationState* rad) const;
  void lift_terms(const StepContext& c, double fsub, const Eigen::Vector3d& v_r, Eigen::Vector3d& F,
                  Eigen::Vector3d& M) const;
  void reflection_terms(const StepContext& c, const WaterSurfaceView& water, double fsub,
                        Eigen::Vector3d& F, Eigen::Vector3d& M) const;

  FluidProperties fluid_;
  HullCoefficients coef_;
  HydrostaticSummary hs_;
  double mass_ = 0.0;
  Eigen::Vector3d inertia_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d r_cg_ = Eigen::Vector3d::Zero();
  double volume_eq_ = 0.0;
  // Sections, structure of arrays; vertices of section i are [off_[i], off_[i+1]).
  std::vector<double> sec_x_, sec_dx_;
  std::vector<std::size_t> off_;
  std::vector<double> ys_, zs_, edge_len_;
  // Per section at the floating equilibrium: submerged area (m^2), its centroid (y, z) in B
  // (m) and mean depth A / b_wl (m).
  std::vector<double> sec_area_eq_, sec_yc_eq_, sec_zc_eq_, sec_depth_eq_;
  // Roll radiation model (radiation.hpp).
  RadiationFit rad_roll_;
  // Short-wave reflection drift (reflection.hpp); empty with wave_reflection off.
  WaveReflection reflection_;
  bool evenly_spaced_ = false;
  double spacing_ = 0.0;
};

// Wrench added_mass_scaled(...) with the asset's (or strip-theory) added masses at f = 1, as
// DESIGN.md names it; HullModel::added_mass_scaled is the same with the submergence factor.
Wrench added_mass_scaled(const VesselParams& p, const Wrench& net_about_cg_B);

}  // namespace usvsim::hydro
