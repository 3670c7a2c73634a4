// Wave-hull experiments shared by tests/integration/wave_theory.cpp and
// tests/regression/wave_theory_long.cpp (docs/WAVES.md): a vessel in PhysicsWorld without thrust in
// long-crested waves travelling north (+x_N), free, moored by a soft spring, or free with its
// heading held, and the theory it is compared with, computed from the same discretised waves.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>
#include <string>

#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/vessel_asset.hpp"

namespace usvsim::wave_experiments {

using usvsim::hydro::kPi;
constexpr double kG = 9.80665;
constexpr double kRho = 1025.0;

inline const hydro::VesselParams& vessel(const std::string& name) {
  static const hydro::VesselParams v2500 =
      load_vessel(std::filesystem::path(USVSIM_SOURCE_DIR) / "assets/vessels/v2500.yaml");
  static const hydro::VesselParams otter =
      load_vessel(std::filesystem::path(USVSIM_SOURCE_DIR) / "assets/vessels/otter.yaml");
  return name == "otter" ? otter : v2500;
}

// Long-crested Pierson-Moskowitz sea travelling north (from the south).
inline hydro::WaveField pm_sea(double hs, uint64_t seed) {
  hydro::WaveSpec spec;
  spec.kind = hydro::SpectrumKind::PiersonMoskowitz;
  spec.hs = hs;
  spec.from_deg = 180.0;
  spec.n_components = 64;
  return hydro::WaveField::build(spec, seed);
}

// One regular wave of period T and steepness ka travelling north.
inline hydro::WaveField regular_wave(double period, double ka, double* amplitude = nullptr) {
  const double w = 2.0 * kPi / period;
  hydro::WaveComponent c;
  c.omega = w;
  c.amplitude = ka / (w * w / kG);
  c.direction = 0.0;
  if (amplitude) *amplitude = c.amplitude;
  return hydro::WaveField::from_components(std::span<const hydro::WaveComponent>(&c, 1));
}

// Depth of the hull's centre of buoyancy below the calm waterline (level floating equilibrium):
// the draft-weighted mean depth of the displaced water.
inline double centre_of_buoyancy_depth(const hydro::VesselParams& v) {
  return v.hydrostatics.centre_of_buoyancy_B.z() + v.hydrostatics.z_ref;
}

// Stokes drift of the discretised sea at depth d, along +x_N (Stokes 1847; Kenyon 1969):
// U_s(d) = sum_i a_i^2 omega_i k_i e^{-2 k_i d} cos(theta_i), the discrete form of
// (2/g) int omega^3 S(omega) e^{-2 k d} domega.
inline double stokes_drift(const hydro::WaveField& waves, double d) {
  double u = 0.0;
  for (size_t i = 0; i < waves.size(); ++i) {
    const hydro::WaveComponent c = waves.component(i);
    const double k = c.omega * c.omega / kG;
    u += c.amplitude * c.amplitude * c.omega * k * std::exp(-2.0 * k * d) * std::cos(c.direction);
  }
  return u;
}

struct RunResult {
  double mean_u_N = 0.0;      // m/s, mean north (downwave) velocity after the transient
  double mean_force_N = 0.0;  // N, mean mooring force needed along +x_N (= -drift force)
  double roll_std = 0.0;      // rad
  double max_abs_roll = 0.0;  // rad
  bool capsized = false;      // deck below the keel at some step
  bool finite = true;
  double heave_std = 0.0;  // m, reference-point z
  double pitch_std = 0.0;  // rad
  double end_u_N = 0.0;    // m/s, north velocity at the end
  double mean_dpsi = 0.0;  // rad, mean heading offset from psi after the transient
};

enum class Restraint { Free, Moored, HeadingHeld };

// Runs `seconds` at dt = 0.01 s from rest at heading psi (rad); statistics over [skip, end].
// Moored: a horizontal spring with a 60 s period (far below the wave frequencies, so it does
// not change the first-order motion) and a yaw spring with a 30 s period, each damped (0.7 of
// critical) on the velocity averaged over 20 s. HeadingHeld: the yaw spring only. yaw_period:
// the yaw spring's period (s); the regular-wave drift tests use a stiffer one (their comment).
inline RunResult run(const hydro::VesselParams& v, const hydro::WaveField* waves, double psi,
                     Restraint restraint, double seconds, double skip,
                     const hydro::CurrentModel* current = nullptr, double yaw_period = 30.0) {
  EnvironmentModels env;
  env.waves = waves;
  env.current = current;
  InitialPose pose;
  pose.psi = psi;
  const double dt = 0.01;
  PhysicsWorld w(v, env, {}, dt, pose);
  const double m1 = v.mass + v.hydrostatics.added_mass[0];
  const double k_h = m1 * std::pow(2.0 * kPi / 60.0, 2);
  const double c_h = 2.0 * 0.7 * std::sqrt(k_h * m1);
  const double i6 = v.inertia_cg_B(2, 2) + v.hydrostatics.added_mass[5];
  const double k_y = i6 * std::pow(2.0 * kPi / yaw_period, 2);
  const double c_y = 2.0 * 0.7 * std::sqrt(k_y * i6);
  const double a_lp = 1.0 - std::exp(-dt / 20.0);
  Eigen::Vector2d v_lp = Eigen::Vector2d::Zero();
  double r_lp = 0.0;
  const Eigen::Vector3d p0 = w.reference().p_NR_N;
  const int n = static_cast<int>(std::lround(seconds / dt));
  const int n0 = static_cast<int>(std::lround(skip / dt));
  double spsi = 0.0, su = 0.0, sf = 0.0, sr = 0.0, sr2 = 0.0, sz = 0.0, sz2 = 0.0, sp = 0.0,
         sp2 = 0.0;
  long cnt = 0;
  RunResult out;
  for (int i = 0; i < n; ++i) {
    const ReferenceState r = w.reference();
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    if (restraint != Restraint::Free) {
      const Eigen::Vector3d v_N = r.q_NB * r.v_NR_B;
      v_lp += a_lp * (v_N.head<2>() - v_lp);
      r_lp += a_lp * (r.w_NB_B.z() - r_lp);
      double dpsi = r.rpy.z() - psi;
      dpsi = std::atan2(std::sin(dpsi), std::cos(dpsi));
      M.z() = -k_y * dpsi - c_y * r_lp;
      if (restraint == Restraint::Moored) {
        const Eigen::Vector3d d = r.p_NR_N - p0;
        F = Eigen::Vector3d(-k_h * d.x() - c_h * v_lp.x(), -k_h * d.y() - c_h * v_lp.y(), 0.0);
      }
      w.set_external_force_N(F, M);
    }
    w.step();
    if (!w.finite()) {
      out.finite = false;
      return out;
    }
    if (i < n0) continue;
    const ReferenceState s = w.reference();
    const Eigen::Vector3d v_N = s.q_NB * s.v_NR_B;
    su += v_N.x();
    spsi += std::remainder(s.rpy.z() - psi, 2.0 * kPi);
    sf += F.x();
    sr += s.rpy.x();
    sr2 += s.rpy.x() * s.rpy.x();
    sz += s.p_NR_N.z();
    sz2 += s.p_NR_N.z() * s.p_NR_N.z();
    sp += s.rpy.y();
    sp2 += s.rpy.y() * s.rpy.y();
    out.max_abs_roll = std::max(out.max_abs_roll, std::abs(s.rpy.x()));
    if (s.q_NB.toRotationMatrix()(2, 2) < 0.0) out.capsized = true;
    ++cnt;
  }
  const double nn = static_cast<double>(std::max(cnt, 1L));
  out.mean_u_N = su / nn;
  out.mean_dpsi = spsi / nn;
  out.mean_force_N = sf / nn;
  out.roll_std = std::sqrt(std::max(0.0, sr2 / nn - (sr / nn) * (sr / nn)));
  out.heave_std = std::sqrt(std::max(0.0, sz2 / nn - (sz / nn) * (sz / nn)));
  out.pitch_std = std::sqrt(std::max(0.0, sp2 / nn - (sp / nn) * (sp / nn)));
  const ReferenceState e = w.reference();
  out.end_u_N = (e.q_NB * e.v_NR_B).x();
  return out;
}

}  // namespace usvsim::wave_experiments
