// Strip-theory hull model: see hull.hpp for the physics and the sources. The added-mass
// scaling and frame_terms(), and why they make the integration exact, are in hull_frame.cpp.
#include "usvsim/hydro/hull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "hull_internal.hpp"
#include "usvsim/hydro/radiation.hpp"

namespace usvsim::hydro {

using namespace detail;

// ------------------------------------------------------------------------------ HullModel

namespace {

// The section checks of the HullModel constructors, before any hydrostatics.
const VesselParams& checked_sections(const VesselParams& params) {
  if (params.hull.empty()) throw std::invalid_argument("HullModel: no hull sections");
  if (params.hull.size() > HullModel::kMaxSections) {
    throw std::invalid_argument("HullModel: more than " + std::to_string(HullModel::kMaxSections) +
                                " sections");
  }
  for (const auto& s : params.hull) {
    if (s.yz.size() < 3) throw std::invalid_argument("HullModel: a section has < 3 vertices");
    if (!(s.dx > 0.0)) throw std::invalid_argument("HullModel: a section has dx <= 0");
  }
  return params;
}

}  // namespace

HullModel::HullModel(const VesselParams& params, const FluidProperties& fluid)
    : HullModel(params, compute_hydrostatics(checked_sections(params), fluid), fluid) {}

HullModel::HullModel(const VesselParams& params, const HydrostaticSummary& hs,
                     const FluidProperties& fluid)
    : fluid_(fluid), coef_(params.hull_coefficients), hs_(hs) {
  checked_sections(params);
  mass_ = params.mass;
  inertia_ = params.inertia_cg_B.diagonal();
  r_cg_ = params.r_cg_B;
  volume_eq_ = hs_.volume;
  Packed k = pack(params);
  {
    // Equilibrium area, centroid and mean depth A / b_wl of each section (the linear wave
    // loads act on these).
    const Eigen::Matrix3d R0 = from_euler(hs_.roll, hs_.pitch, 0.0).toRotationMatrix();
    const PoseResult eq = evaluate_pose(k, Eigen::Vector3d(0, 0, hs_.z_ref), R0, true);
    for (std::size_t i = 0; i < k.x.size(); ++i) {
      const SectionClip& c = eq.clips[i];
      sec_area_eq_.push_back(c.area);
      sec_yc_eq_.push_back(c.area > 0.0 ? c.centroid.x() : 0.0);
      sec_zc_eq_.push_back(c.area > 0.0 ? c.centroid.y() : 0.0);
      sec_depth_eq_.push_back(c.area > 0.0 && c.chord > 0.0 ? c.area / c.chord : 0.0);
    }
    // Roll radiation (hull.hpp item 7): the second-order model with its pole pair at the roll
    // natural frequency and the asset's linear roll damping d44 there.
    if (coef_.roll_radiation) {
      rad_roll_ = dof_radiation(hs_.t_roll > 0.0 ? 2.0 * kPi / hs_.t_roll : 0.0, hs_.d44);
    }
    if (coef_.wave_reflection) {
      double z_wl = 0.0;
      const std::vector<WaterlineContour> wl = equilibrium_waterline(params, hs_, &z_wl);
      reflection_ = WaveReflection(wl, r_cg_.head<2>(), z_wl - r_cg_.z(), hs_.draft);
    }
  }
  sec_x_ = std::move(k.x);
  sec_dx_ = std::move(k.dx);
  off_ = std::move(k.off);
  ys_ = std::move(k.ys);
  zs_ = std::move(k.zs);
  edge_len_ = std::move(k.len);
  // Even spacing lets the wave field sample the centres along one line.
  const std::size_t n = sec_x_.size();
  evenly_spaced_ = n >= 2;
  if (n >= 2) {
    spacing_ = (sec_x_[n - 1] - sec_x_[0]) / static_cast<double>(n - 1);
    for (std::size_t i = 1; i < n; ++i) {
      // 1e-6 of the spacing: listings round coordinates; sampling at the line's points then
      // misplaces a centre by at most that much.
      if (std::abs(sec_x_[i] - sec_x_[i - 1] - spacing_) > 1e-6 * std::abs(spacing_)) {
        evenly_spaced_ = false;
      }
    }
  }
}

namespace {

// One step of x' = [0 1; -q0 -q1] x + [0 1]^T u (u held) by the trapezoidal rule.
void advance_second_order(const RadiationFit& f, double& x1, double& x2, double u, double dt) {
  const double h = 0.5 * dt;
  const double r1 = x1 + h * x2;
  const double r2 = x2 - h * (f.q0 * x1 + f.q1 * x2) + dt * u;
  const double det = 1.0 + h * f.q1 + h * h * f.q0;
  x1 = ((1.0 + h * f.q1) * r1 + h * r2) / det;
  x2 = (r2 - h * f.q0 * r1) / det;
}

}  // namespace

void HullModel::advance_radiation(RadiationState& rad, double dt) const {
  if (rad_roll_.active()) advance_second_order(rad_roll_, rad.x1, rad.x2, rad.u, dt);
}

double HullModel::calm_water_resistance(double u) const {
  const double re = u * hs_.waterline_length / fluid_.nu;
  const double c =
      coef_.form_factor * ittc57_cf(re, coef_.min_reynolds) + coef_.residuary_coefficient;
  return 0.5 * fluid_.rho * hs_.wetted_surface * c * std::abs(u) * u;
}

Wrench HullModel::gravity(const Eigen::Quaterniond& q_NB) const {
  Wrench w;
  w.F_B = q_NB.conjugate() * Eigen::Vector3d(0.0, 0.0, mass_ * fluid_.g);
  return w;
}

// ---- HullModel::compute, in the order it runs ----------------------------------------------

// The pose, velocities and constants of one compute(), shared by its parts.
struct HullModel::StepContext {
  Eigen::Matrix3d R;
  Eigen::Vector3d p_NO;      // reference point in N
  Eigen::Vector3d v, w;      // CG velocity and angular velocity in B
  Eigen::Vector3d cur_cg_B;  // current at the CG (at half the draft)
  double re = 0.0;           // Reynolds number of the surge resistance
  double rho = 0.0;
  double k_surge = 0.0, k_sway = 0.0, k_heave = 0.0;
  Eigen::Vector3d cm_wave;  // inertia coefficients of the wave-acceleration force
  double inv_g = 0.0;
  double depth_ref = 0.0;
  bool have_waves = false;
  Eigen::Vector3d ex;  // body x axis in N
  // The wave sample line's offset from p_NO + x ex: R (0, y_G, z_G), through the CG.
  double line_dx = 0.0, line_dy = 0.0;
  double ch = 1.0, sh = 0.0;  // heading frame H (yaw only): cos and sin of the heading
  Eigen::Matrix3d R_BH;       // H to B
};

// What the strip loop accumulates (about the CG, in B; the wave inertia in H).
struct HullModel::StripSums {
  double vol = 0.0;
  Eigen::Vector3d mom = Eigen::Vector3d::Zero();
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  Eigen::Vector3d M = Eigen::Vector3d::Zero();
  double wetted = 0.0, resist = 0.0;
  Eigen::Vector3d wave_vel_N = Eigen::Vector3d::Zero();  // volume-weighted orbital velocity
  Eigen::Vector3d F_inertia = Eigen::Vector3d::Zero(), M_inertia = Eigen::Vector3d::Zero();
  int wet = 0;
};

// The wave kinematics of sections [base, base + m), on the centre line through the CG, which
// moves with surge, sway and yaw but not with roll. A line through another point (O, 0.05 m
// above the CG on the V2500) swings with the roll, in quadrature with the wave at roll
// resonance, and the Morison force sampled on it has a mean <z_G phi da/dy>: upwave, a free
// V2500 drifted upwave in sea state 2 (docs/studies/drift.md).
inline void HullModel::sample_chunk(const StepContext& c, const WaterSurfaceView& water, double t,
                                    std::size_t base, std::size_t m, WaveSample* out) const {
  const double ox = c.p_NO.x() + c.line_dx;
  const double oy = c.p_NO.y() + c.line_dy;
  if (evenly_spaced_) {
    const double x0 = sec_x_[base];
    water.waves->sample_line(ox + x0 * c.ex.x(), oy + x0 * c.ex.y(), spacing_ * c.ex.x(),
                             spacing_ * c.ex.y(), m, t, out);
  } else {
    for (std::size_t j = 0; j < m; ++j) {
      const double xi = sec_x_[base + j];
      out[j] = water.waves->sample(ox + xi * c.ex.x(), oy + xi * c.ex.y(), t);
    }
  }
}

// Section i clipped by the plane of equal incident-wave pressure (ws: its wave kinematics, null
// in calm water).
inline SectionClip HullModel::clip_in_waves(const StepContext& c, std::size_t i,
                                            const WaveSample* ws) const {
  const double xi = sec_x_[i];
  double eta = 0.0, gx = 0.0, gy = 0.0;
  if (ws != nullptr) {
    // Froude-Krylov with the depth decay of the wave pressure (the Smith effect: Smith
    // 1883; e.g. Lewandowski 2004, "The Dynamics of Marine Craft", §3.5): the sections are
    // clipped by the plane of equal incident-wave pressure at their depth, not by the
    // surface. Linear theory, z_N down: p_d(d) = rho g eta - rho int_0^d a_z dz (the
    // vertical Euler equation), so the pressure head at the section's mean depth
    // d_i = A_i / b_i is eta - d_i a_z(d_ref) / g (one-point quadrature of the integral at
    // the field's kinematics depth d_ref; per component 1 - k d_i e^{-k d_ref} against
    // the exact e^{-k d_i}: 0.74 vs 0.74 at k d_i = 0.3, 0.69 vs 0.61 at 0.5 for d_ref = 0.1 m
    // and d_i = 0.1 m). Its horizontal gradient at d_ref is -a_h(d_ref) / g exactly (the
    // horizontal Euler equation). In long waves both tend to the surface elevation and
    // slope: the hydrostatic-in-wave limit.
    eta = ws->eta - sec_depth_eq_[i] * ws->acc_N.z() * c.inv_g;
    gx = -ws->acc_N.x() * c.inv_g;
    gy = -ws->acc_N.y() * c.inv_g;
  }
  // Depth below the plane (given at the sample point, line_d off (xi, 0, 0)) of (xi, y, z).
  const Eigen::Matrix3d& R = c.R;
  const double c0 = c.p_NO.z() + xi * R(2, 0) + eta - gx * c.line_dx - gy * c.line_dy;
  const double cy = R(2, 1) + gx * R(0, 1) + gy * R(1, 1);
  const double cz = R(2, 2) + gx * R(0, 2) + gy * R(1, 2);
  const std::size_t o = off_[i];
  return clip_section(&ys_[o], &zs_[o], off_[i + 1] - o, c0, cy, cz, &edge_len_[o]);
}

// Kinematics at the section's actual depth (its equilibrium centroid in the current pose)
// instead of the field's fixed d_ref: first order in the difference. The product of the heave
// excursion and the vertical gradient is half of the Stokes drift a free body feels
// (<zeta du/dz> = <xi du/dx> in deep water; Longuet-Higgins 1953); without it a hull that
// follows the orbits drifts at about half the Stokes drift.
inline void HullModel::velocity_at_section_depth(const StepContext& c, std::size_t i,
                                                 WaveSample& ws) const {
  const Eigen::Matrix3d& R = c.R;
  const double dd = c.p_NO.z() + R(2, 0) * sec_x_[i] + R(2, 1) * sec_yc_eq_[i] +
                    R(2, 2) * sec_zc_eq_[i] - c.depth_ref;
  // Only the velocity (which enters the drag, a nonlinear term, and the whole-hull
  // relative velocity); the Morison inertia stays strictly linear (section_wave_inertia).
  ws.vel_N.x() += dd * ws.dvel_dd_N.x();
  ws.vel_N.y() += dd * ws.dvel_dd_N.y();
}

// Wave-particle acceleration: Morison's inertia term with C_M = 1 + C_a (Morison et al. 1950;
// Faltinsen 1990, "Sea loads on ships and offshore structures", §4.2, the long-wave
// approximation for a body small against the wavelength). The 1 is the horizontal
// Froude-Krylov force (the pressure gradient of the wave); the vertical one is already in the
// buoyancy of the clipped sections, so heave takes only C_a. C_a per axis from the hull's added
// mass over its displaced mass. Without it the hull would be pushed by the orbital velocity
// through drag alone and lag the water it floats in. Strictly linear in the wave: on each
// section's EQUILIBRIUM area and centroid, in the heading (yaw-only) frame H. The instantaneous
// area (or the body axes of a pitching hull) would multiply two first-order oscillations into a
// spurious mean force: with waves 1-4 hull lengths long the area distribution along the hull
// oscillates in phase with the acceleration, a mean drift force 20-100x the short-wave theory
// (docs/WAVES.md).
inline void HullModel::section_wave_inertia(const StepContext& c, std::size_t i,
                                            const Eigen::Vector3d& a_N, StripSums& sum) const {
  const double xi = sec_x_[i];
  const Eigen::Vector3d a_H(c.ch * a_N.x() + c.sh * a_N.y(), -c.sh * a_N.x() + c.ch * a_N.y(),
                            a_N.z());
  // The two parts act at different points. The Froude-Krylov part (the pressure gradient,
  // the 1 in C_M) acts at the centroid of the displaced water. The added-mass part (C_a)
  // is the diffraction counterpart of the radiation added mass, which the integrator
  // applies at the CG with a diagonal A (A44 about the CG, no sway-roll A24 or surge-pitch
  // A15; A55, A66 from the strips' (x - x_G)^2): it must act where that reaction acts,
  // i.e. on the lever (x - x_G, 0, 0). At the centroid, BG = 0.115 m below the CG on the
  // V2500, it gave a roll moment A22 a BG against the body's own added-mass reaction at
  // the CG: in long beam waves, where a hull carried by the water must roll with the
  // surface (apparent gravity g - a), the roll was 0.80 (V2500) and 0.73 (Otter) of the
  // wave slope (docs/studies/capsize.md).
  const double dm = c.rho * sec_area_eq_[i] * sec_dx_[i];
  const Eigen::Vector3d f_fk(dm * a_H.x(), dm * a_H.y(), 0.0);
  const Eigen::Vector3d f_ca = dm * (c.cm_wave - Eigen::Vector3d(1.0, 1.0, 0.0)).cwiseProduct(a_H);
  sum.F_inertia += f_fk + f_ca;
  sum.M_inertia +=
      Eigen::Vector3d(xi - r_cg_.x(), sec_yc_eq_[i] - r_cg_.y(), sec_zc_eq_[i] - r_cg_.z())
          .cross(f_fk) +
      Eigen::Vector3d(xi - r_cg_.x(), 0.0, 0.0).cross(f_ca);
}

// The wetted section's volume, wetted surface and strip cross-flow drag (ws: its wave
// kinematics, null in calm water).
inline void HullModel::section_drag(const StepContext& c, const WaterSurfaceView& water,
                                    std::size_t i, const SectionClip& sc, const WaveSample* ws,
                                    StripSums& sum) const {
  ++sum.wet;
  const double dx = sec_dx_[i];
  const double dv = sc.area * dx;
  const Eigen::Vector3d pc(sec_x_[i], sc.centroid.x(), sc.centroid.y());
  sum.vol += dv;
  sum.mom += dv * pc;
  sum.wetted += sc.girth * dx;
  // Water velocity at the centroid: current (at its depth) + wave orbital velocity.
  Eigen::Vector3d uw_N;
  if (water.current) {
    const double zc_N = c.p_NO.z() + c.R.row(2).dot(pc);
    uw_N = water.current->velocity_N(std::max(0.0, zc_N));
  } else {
    uw_N = water.current_N;
  }
  if (ws != nullptr) {
    uw_N += ws->vel_N;
    sum.wave_vel_N += dv * ws->vel_N;
  }
  const Eigen::Vector3d r = pc - r_cg_;
  const Eigen::Vector3d vp = c.v + c.w.cross(r) - c.R.transpose() * uw_N;
  const double fx = -c.k_surge * sc.girth * dx * std::abs(vp.x()) * vp.x();
  const double fy = -c.k_sway * (sc.z_max - sc.z_min) * dx * std::abs(vp.y()) * vp.y();
  const double fz = -c.k_heave * (sc.y_max - sc.y_min) * dx * std::abs(vp.z()) * vp.z();
  Eigen::Vector3d f(fx, fy, fz);
  sum.resist -= fx;
  sum.F += f;
  sum.M += r.cross(f);
}

// Every strip, in chunks of kChunk sections (one wave-field call per chunk).
void HullModel::strip_pass(const StepContext& c, const WaterSurfaceView& water, double t,
                           StripSums& sum) const {
  constexpr std::size_t kChunk = 64;
  std::array<WaveSample, kChunk> waves_buf;
  const std::size_t n = sec_x_.size();
  for (std::size_t base = 0; base < n; base += kChunk) {
    const std::size_t m = std::min(kChunk, n - base);
    if (c.have_waves) sample_chunk(c, water, t, base, m, waves_buf.data());
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = base + j;
      WaveSample* ws = c.have_waves ? &waves_buf[j] : nullptr;
      const SectionClip sc = clip_in_waves(c, i, ws);
      if (ws != nullptr) velocity_at_section_depth(c, i, *ws);
      if (ws != nullptr && sec_area_eq_[i] > 0.0) section_wave_inertia(c, i, ws->acc_N, sum);
      if (sc.area > 0.0) section_drag(c, water, i, sc, ws, sum);
    }
  }
}

// The added-mass Coriolis force in the heading frame and the yaw Munk moment on the velocity
// relative to the water (fsub: the submergence factor).
inline void HullModel::coriolis_terms(const StepContext& c, double fsub, const Eigen::Vector3d& v_r,
                                      Eigen::Vector3d& F, Eigen::Vector3d& M) const {
  const std::array<double, 6>& A = hs_.added_mass;
  const Eigen::Vector3d Av(fsub * A[0] * v_r.x(), fsub * A[1] * v_r.y(), fsub * A[2] * v_r.z());
  // The added-mass force in the heading frame (see added_mass_scaled): the frame turns with
  // the yaw rate (about the vertical) only, so only that rate enters the centripetal terms.
  const Eigen::Vector3d w_yaw = c.R.row(2).transpose() * c.R.row(2).dot(c.w);
  F -= w_yaw.cross(Av);
  // The moment of C_A: only its horizontal-plane (manoeuvring) part, the yaw Munk moment
  // (A22 - A11) u_r v_r. The Kirchhoff form -nu_r x (A nu_r) - w x (A_w w) follows from a
  // fluid kinetic energy 1/2 nu^T A nu with constant A, i.e. a body in unbounded ideal fluid
  // (Lamb 1932 §126; Fossen 2021 §6.3). For a surface hull that holds in the horizontal plane
  // in the double-body (rigid free surface) approximation of manoeuvring theory (Newman 1977
  // §7.10), but not for the vertical-plane added masses: A33, A44, A55 depend on the
  // frequency through the free-surface condition (here their infinite-frequency strip values,
  // A33 = 2.4 m on the V2500) and no constant-A kinetic energy exists. Linear strip theory
  // (Salvesen, Tuck & Faltinsen 1970) has no roll term from sway times heave, and its pitch
  // counterpart of the pitch Munk moment is the forward-speed coupling U A33(omega_e) at the
  // encounter frequency with its B33 terms, not A33(infinity) on the instantaneous relative
  // velocity (which needs the frequency-dependent radiation model, not built). Kept, the roll
  // part (A33 - A22) v_r w_r and the pitch part -(A33 - A11) u_r w_r (w_r = u_r sin(trim) at
  // speed) capsized the V2500 in open water surfing down a crest (roll driven to 76 deg by
  // +296 N m of it, seed 9 of the paper's wave case) or pitch-poled it (-86 deg;
  // docs/studies/capsize.md).
  Eigen::Vector3d munk = v_r.cross(Av);
  munk.x() = 0.0;
  munk.y() = 0.0;
  if (!coef_.munk_moment) munk.z() = 0.0;
  M -= munk;
}

// Heave damping on the vertical velocity in N (not body w, which a trimmed hull in steady
// forward motion has without any heave motion), as a vertical force; pitch on the body rate;
// roll: the radiation model (hull.hpp item 7) and the quadratic roll damping; the extra CG
// damping of the asset.
inline void HullModel::damping_terms(const StepContext& c, double fsub, const Eigen::Vector3d& v_r,
                                     Eigen::Vector3d& F, Eigen::Vector3d& M,
                                     RadiationState* rad) const {
  const Eigen::Vector3d& w = c.w;
  const double zdot = c.R.row(2).dot(v_r);
  F -= (fsub * hs_.d33 * zdot) * c.R.row(2).transpose();
  M.y() -= fsub * hs_.d55 * w.y();
  if (rad_roll_.active() && rad != nullptr) {
    rad->u = w.x();
    M.x() -= fsub * (rad_roll_.p * rad->x2 + hs_.d44_quadratic * std::abs(w.x()) * w.x());
  } else {  // also without states (quasi-static uses)
    M.x() -= fsub * (hs_.d44 + hs_.d44_quadratic * std::abs(w.x())) * w.x();
  }
  const Eigen::Vector3d& dl = coef_.extra_linear_damping;
  const Eigen::Vector3d& dq = coef_.extra_quadratic_damping;
  F.x() -= fsub * (dl.x() + dq.x() * std::abs(v_r.x())) * v_r.x();
  F.y() -= fsub * (dl.y() + dq.y() * std::abs(v_r.y())) * v_r.y();
  M.z() -= fsub * (dl.z() + dq.z() * std::abs(w.z())) * w.z();
}

// Lift in sway, proportional to the forward speed through the water U = u_r:
//  - the hull's trailing edge (slender-body theory: Newman 1977, "Marine Hydrodynamics"
//    §7.10 for a body whose flow leaves a sharp trailing edge; Jones 1946 for the low-aspect-
//    ratio wing): Y = -|U| a22(x_TE) v_TE at the aft (forward motion) or fore (astern) edge,
//    v_TE its transverse velocity through the water. With the Munk moment it gives Clarke et
//    al.'s (1982) leading-order linear derivatives Y_v = -rho pi T^2 U / 2, N_v = ...;
//  - fins (skeg, struts): Y = -1/2 rho A C_L_alpha |U| v_fin (small angle of attack).
// Each acts at its own point (roll and yaw moments about the CG).
inline void HullModel::lift_terms(const StepContext& c, double fsub, const Eigen::Vector3d& v_r,
                                  Eigen::Vector3d& F, Eigen::Vector3d& M) const {
  const Eigen::Vector3d& w = c.w;
  const double U = v_r.x();
  const double aU = std::abs(U);
  auto lift = [&](double k, double x, double z) {
    const Eigen::Vector3d rp(x - r_cg_.x(), -r_cg_.y(), z - r_cg_.z());
    const double vt = v_r.y() + w.z() * rp.x() - w.x() * rp.z();
    const Eigen::Vector3d f(0.0, -fsub * aU * k * vt, 0.0);
    F += f;
    M += rp.cross(f);
  };
  if (coef_.hull_lift && aU > 0.0) {
    if (U > 0.0) {
      lift(hs_.a22_aft, hs_.x_aft_edge, hs_.z_aft);
    } else {
      lift(hs_.a22_fore, hs_.x_fore_edge, hs_.z_fore);
    }
  }
  for (const FinParams& fin : coef_.fins) {
    lift(0.5 * c.rho * fin.area * fin.lift_slope, fin.x_B, fin.z_B);
  }
}

// The pose, velocities and constants of one compute().
// The short waves' reflection drift (reflection.hpp), computed in H, applied at the waterline.
inline void HullModel::reflection_terms(const StepContext& c, const WaterSurfaceView& water,
                                        double fsub, Eigen::Vector3d& F, Eigen::Vector3d& M) const {
  if (!c.have_waves || reflection_.empty()) return;
  Eigen::Vector3d F_H, M_H;
  const double psi = std::atan2(c.sh, c.ch);
  if (water.reflection != nullptr) {
    reflection_.wrench_H(*water.reflection, psi, c.rho, fluid_.g, F_H, M_H);
  } else {
    reflection_.wrench_H(*water.waves, psi, c.rho, fluid_.g, F_H, M_H);
  }
  F += fsub * (c.R_BH * F_H);
  M += fsub * (c.R_BH * M_H);
}

HullModel::StepContext HullModel::make_context(const BodyState& s,
                                               const WaterSurfaceView& water) const {
  StepContext c;
  c.R = s.q_NB.toRotationMatrix();
  const Eigen::Matrix3d& R = c.R;
  c.p_NO = s.p_NC_N - R * r_cg_;
  c.v = s.v_NC_B;
  c.w = s.w_NB_B;
  c.rho = fluid_.rho;
  // Current at the CG (nominal depth: half the draft) for Re, C_A and the CG damping.
  const Eigen::Vector3d cur_cg_N =
      water.current ? water.current->velocity_N(0.5 * hs_.draft) : water.current_N;
  c.cur_cg_B = R.transpose() * cur_cg_N;
  c.re = std::abs(c.v.x() - c.cur_cg_B.x()) * hs_.waterline_length / fluid_.nu;
  const double c_surge =
      coef_.form_factor * ittc57_cf(c.re, coef_.min_reynolds) + coef_.residuary_coefficient;
  c.k_surge = 0.5 * c.rho * c_surge;
  c.k_sway = 0.5 * c.rho * coef_.cd_sway;
  c.k_heave = 0.5 * c.rho * coef_.cd_heave;
  // Inertia coefficients of the wave-acceleration force (section_wave_inertia): 1 + C_a in
  // surge and sway, C_a in heave, C_a = A_ii / (rho V_eq).
  const double inv_disp = volume_eq_ > 0.0 ? 1.0 / (c.rho * volume_eq_) : 0.0;
  c.cm_wave = Eigen::Vector3d(1.0 + hs_.added_mass[0] * inv_disp,
                              1.0 + hs_.added_mass[1] * inv_disp, hs_.added_mass[2] * inv_disp);
  c.inv_g = 1.0 / fluid_.g;
  c.depth_ref = water.waves != nullptr ? water.waves->depth_ref() : 0.0;
  c.have_waves = water.waves != nullptr && !water.waves->empty();
  c.ex = R.col(0);
  const Eigen::Vector3d off = R * Eigen::Vector3d(0.0, r_cg_.y(), r_cg_.z());
  c.line_dx = off.x();
  c.line_dy = off.y();
  const double hxy = std::hypot(R(0, 0), R(1, 0));
  c.ch = hxy > 1e-12 ? R(0, 0) / hxy : 1.0;
  c.sh = hxy > 1e-12 ? R(1, 0) / hxy : 0.0;
  Eigen::Matrix3d R_NH;
  R_NH << c.ch, -c.sh, 0.0, c.sh, c.ch, 0.0, 0.0, 0.0, 1.0;
  c.R_BH = R.transpose() * R_NH;

  return c;
}

void HullModel::compute(const BodyState& s, const WaterSurfaceView& water, double t, Wrench& out,
                        HullDiagnostics* diag, RadiationState* rad) const {
  const StepContext c = make_context(s, water);
  const Eigen::Matrix3d& R = c.R;
  Eigen::Vector3d v_r = c.v - c.cur_cg_B;
  StripSums sum;
  strip_pass(c, water, t, sum);
  Eigen::Vector3d F = sum.F, M = sum.M;
  const double vol = sum.vol;

  // The wave-inertia wrench, summed in the heading frame H, in B (applied while the hull is in
  // the water at all).
  Eigen::Vector3d F_inertia_applied = Eigen::Vector3d::Zero();
  Eigen::Vector3d M_inertia_applied = Eigen::Vector3d::Zero();
  if (c.have_waves && vol > 0.0) {
    F_inertia_applied = c.R_BH * sum.F_inertia;
    M_inertia_applied = c.R_BH * sum.M_inertia;
    F += F_inertia_applied;
    M += M_inertia_applied;
  }

  Wrench drag_w;
  drag_w.F_B = F - F_inertia_applied;
  drag_w.M_B = M - M_inertia_applied;
  // Buoyancy: all strips push along the same direction (up in N), so one cross product.
  const double gr = c.rho * fluid_.g;
  const Eigen::Vector3d up_B = -R.row(2).transpose();
  Wrench buoy_w;
  buoy_w.F_B = gr * vol * up_B;
  buoy_w.M_B = gr * (sum.mom - vol * r_cg_).cross(up_B);
  F += buoy_w.F_B;
  M += buoy_w.M_B;
  const Eigen::Vector3d F_before_cor = F, M_before_cor = M;

  // Added-mass Coriolis/Munk terms, damping at the CG, scaled by the submerged fraction.
  // The whole-hull terms below see the velocity relative to the water the hull floats in:
  // current and the (volume-averaged) wave orbital velocity. A hull carried by the orbital
  // motion has no relative velocity and so no Munk moment from it; with the orbital velocity
  // left out, heave and sway with the waves would give a spurious (A33 - A22) v w roll moment.
  // Submergence factor of the added mass and the whole-hull terms: 1 while at least half the
  // equilibrium volume is in the water, fading to 0 as the hull leaves it (a hull dropped from
  // the air falls at g). Held at 1 in waves rather than V / V_eq: that ratio oscillates at
  // first order, and its product with the first-order forces it scales is a spurious mean
  // force (a few N on the V2500 in sea state 2; docs/WAVES.md).
  const double fsub = volume_eq_ > 0.0 ? std::min(1.0, 2.0 * vol / volume_eq_) : 0.0;
  if (c.have_waves && vol > 0.0) v_r -= R.transpose() * (sum.wave_vel_N / vol);
  coriolis_terms(c, fsub, v_r, F, M);
  const Eigen::Vector3d F_before_damp = F, M_before_damp = M;
  damping_terms(c, fsub, v_r, F, M, rad);
  const Eigen::Vector3d F_before_lift = F, M_before_lift = M;
  lift_terms(c, fsub, v_r, F, M);
  const Eigen::Vector3d F_before_refl = F, M_before_refl = M;
  if (vol > 0.0) reflection_terms(c, water, fsub, F, M);

  out.F_B = F;
  out.M_B = M;
  if (diag) {
    diag->volume = vol;
    diag->added_mass_factor = fsub;
    diag->buoyancy = gr * vol;
    diag->wetted_surface = sum.wetted;
    diag->resistance = sum.resist;
    diag->reynolds = c.re;
    diag->wet_sections = sum.wet;
    diag->centre_of_buoyancy_B =
        vol > 0.0 ? Eigen::Vector3d(sum.mom / vol) : Eigen::Vector3d::Zero();
    diag->current_B = c.cur_cg_B;
    diag->water_B = c.v - v_r;
    diag->drag_wrench = drag_w;
    diag->buoyancy_wrench = buoy_w;
    diag->wave_inertia_wrench = Wrench{F_inertia_applied, M_inertia_applied};
    diag->coriolis_wrench = Wrench{F_before_damp - F_before_cor, M_before_damp - M_before_cor};
    diag->damping_wrench = Wrench{F_before_lift - F_before_damp, M_before_lift - M_before_damp};
    diag->lift_wrench = Wrench{F_before_refl - F_before_lift, M_before_refl - M_before_lift};
    diag->reflection_wrench = Wrench{F - F_before_refl, M - M_before_refl};
  }
}

}  // namespace usvsim::hydro
