// The wave-hull model against theory, the short runs (docs/WAVES.md): a free vessel in a current,
// the mean drift force on a moored vessel in regular head waves, and the heave and pitch
// transfer functions in long and in hull-length waves. The long irregular-sea runs (free drift
// against the Stokes drift, beam-on survival) are in tests/regression/wave_theory_long.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "wave_experiments.hpp"

namespace usvsim {
namespace {

using namespace wave_experiments;

class BothVessels : public ::testing::TestWithParam<std::string> {};

// The regular-wave drift tests measure the force at one heading, so their yaw spring holds it:
// a 10 s period (k = I66 (2 pi / 10 s)^2, 50 N m/rad on the V2500) instead of the harness's
// 30 s. In head seas the reflection's mean yaw moment is destabilising (dG_z/dbeta = -0.78 m^2
// per rad on the V2500: 4 N m/rad at ka 0.12, 1.5 s, against the 30 s spring's 5.5 N m/rad,
// which let the hull turn 70 deg off the waves). Head seas have no first-order yaw, and in the
// beam-sea tests (1.2-3 s) the spring's effect on it is (T / 10 s)^2 <= 9 %. kHeldHeading: the
// largest mean heading offset the tests accept (3 deg).
constexpr double kYawPeriod = 10.0;
constexpr double kHeldHeading = 3.0 * kPi / 180.0;
INSTANTIATE_TEST_SUITE_P(WaveTheory, BothVessels, ::testing::Values("v2500", "otter"));

TEST_P(BothVessels, FreeVesselInAHeadCurrentMovesWithTheWater) {
  // 0.5 m/s current flowing north, vessel heading south (into it), no wind, no thrust: the
  // current acts only through the relative velocity, so the vessel ends up moving with the
  // water. With quadratic resistance k u_r^2 (k = 1/2 rho S C, C ~ 0.027 on the V2500) the
  // relative speed decays as (m + A11) / (k t): about 1.6 % of 0.5 m/s at 900 s, hence 2 %.
  const hydro::VesselParams& v = vessel(GetParam());
  hydro::CurrentSpec cs;
  cs.speed = 0.5;
  cs.from_deg = 180.0;
  const hydro::CurrentModel current(cs);
  const RunResult r = run(v, nullptr, kPi, Restraint::Free, 900.0, 800.0, &current);
  std::cout << v.name << ": speed with the current at 900 s " << r.end_u_N << " m/s\n";
  EXPECT_NEAR(r.end_u_N / 0.5, 1.0, 0.02);
}

TEST_P(BothVessels, MeanDriftForceInRegularHeadWavesIsSmallAtLowSteepness) {
  // Moored (soft spring) in regular head waves of ka = 0.05, periods 1.5-8 s (lambda 3.5-100 m
  // against hull lengths of 2-2.5 m): the mean drift-force coefficient F / (rho g a^2 B) is
  // bounded by the short-wave (full reflection) limit 1/2 and for waves longer than the hull
  // falls off steeply (Faltinsen 1990, "Sea loads on ships and offshore structures", §5.2, with
  // the finite-draft transmission of a hull drafting 0.1-0.2 of the wavelength); 0.05 is the
  // required bound (the initial model of CHANGELOG.md gave 0.2-0.5 at 1.5-1.8 s). The reflection
  // term (reflection.hpp) gives 0.037 (V2500) and 0.042 (Otter) at 1.5 s.
  const hydro::VesselParams& v = vessel(GetParam());
  for (double T : {1.5, 1.8, 2.5, 3.0, 4.0, 6.0, 8.0}) {
    double a = 0.0;
    const hydro::WaveField waves = regular_wave(T, 0.05, &a);
    const RunResult r = run(v, &waves, kPi, Restraint::Moored, 300.0, 100.0, nullptr, kYawPeriod);
    ASSERT_TRUE(r.finite);
    EXPECT_LT(std::abs(r.mean_dpsi), kHeldHeading) << "T = " << T;
    const double coef = -r.mean_force_N / (kRho * kG * a * a * v.beam);
    std::cout << v.name << ": T " << T << " s, ka 0.05: F / (rho g a^2 B) = " << coef << "\n";
    EXPECT_LT(std::abs(coef), 0.05) << "T = " << T;
  }
}

TEST_P(BothVessels, MeanDriftForceInRegularBeamWavesIsNotUpwave) {
  // Moored beam-on in regular waves of ka = 0.05, 1.2-3 s (the V2500's roll resonance is at
  // 1.37 s). In 2-D potential theory the mean drift force on a floating section is
  // 1/2 rho g a_R^2 per unit length (Maruo 1960; Longuet-Higgins 1977), a_R the reflected
  // wave: never upwave, at most 1/2 in F / (rho g a^2 L). The model lacks the reflected wave, so
  // it must give a small force of either sign, not a systematic upwave one. The lower bound
  // -0.01 allows for the record: 200 s hold 3.3 periods of the soft mooring's 60 s surge mode;
  // the upper bound is theory's (full reflection). With the wave sample line through the
  // reference point instead of the CG (it swings with the roll; hull.cpp, sample_chunk) the
  // V2500 gives -0.048 at 1.2 s and -0.041 at 1.5 s; through the CG -0.003 and -0.0001. The Otter
  // (kB = 3 at 1.2 s): 0.078 to 0.005.
  const hydro::VesselParams& v = vessel(GetParam());
  const double L = v.hydrostatics.waterline_length;
  for (double T : {1.2, 1.5, 2.0, 3.0}) {
    double a = 0.0;
    const hydro::WaveField waves = regular_wave(T, 0.05, &a);
    const RunResult r =
        run(v, &waves, 0.5 * kPi, Restraint::Moored, 300.0, 100.0, nullptr, kYawPeriod);
    ASSERT_TRUE(r.finite);
    EXPECT_LT(std::abs(r.mean_dpsi), kHeldHeading) << "T = " << T;
    const double coef = -r.mean_force_N / (kRho * kG * a * a * L);
    std::cout << v.name << ": beam-on, T " << T << " s, ka 0.05: F / (rho g a^2 L) = " << coef
              << "\n";
    EXPECT_GT(coef, -0.01) << "T = " << T;
    EXPECT_LT(coef, 0.5) << "T = " << T;
  }
}

// Theory gives a downwave (positive) mean drift force in short steep waves (wave reflection:
// Maruo 1960, F = 1/2 rho g a^2 B R^2 >= 0). Strip theory has no reflected wave; the hull adds
// it from the short-wave asymptote with Fujii & Takahashi's draft factor (reflection.hpp), which
// scales as a^2 like theory's (the coefficient at ka 0.12 is the one at 0.05). Measured
// (wave_forces --regular T --ka 0.12): V2500 +0.036 (1.5 s), +0.0078 (1.8 s), against -0.0004
// and -0.0011 without the term (zero within the record, docs/WAVES.md); Otter +0.039 and
// +0.020, of which the reflection term is +0.009 at 1.5 s (0.51 N): the rest (+0.030 without
// the term) is the linear surge damping of Fossen's asset (X_u, on the velocity relative to the
// Lagrangian mean flow the moored hull samples), a viscous drift force.
double steep_short_wave_coefficient(const hydro::VesselParams& v, double T) {
  double a = 0.0;
  const hydro::WaveField waves = regular_wave(T, 0.12, &a);
  const RunResult r = run(v, &waves, kPi, Restraint::Moored, 300.0, 100.0, nullptr, kYawPeriod);
  EXPECT_LT(std::abs(r.mean_dpsi), kHeldHeading) << "T = " << T;
  const double coef = -r.mean_force_N / (kRho * kG * a * a * v.beam);
  std::cout << v.name << ": T " << T << " s, ka 0.12: F / (rho g a^2 B) = " << coef << "\n";
  return coef;
}

TEST(WaveTheory, OtterDriftForceHasTheorysSignInSteepShortWaves) {
  for (double T : {1.5, 1.8}) EXPECT_GT(steep_short_wave_coefficient(vessel("otter"), T), 0.0);
}

TEST(WaveTheory, V2500DriftForceHasTheorysSignInSteepShortWaves) {
  for (double T : {1.5, 1.8}) EXPECT_GT(steep_short_wave_coefficient(vessel("v2500"), T), 0.0);
}

TEST_P(BothVessels, HeaveAndPitchFollowLongWaves) {
  // Regular head waves with lambda >= 20 L (T = 6 s: 56 m, 8 s: 100 m) and small steepness
  // (ka = 0.02): far below the heave and pitch resonances (1.1-1.2 s) the hull follows the
  // surface, heave RAO -> 1 and pitch amplitude -> the wave slope ka. 5 %: the quasi-static
  // deviation at these frequencies is (omega / omega_n)^2 ~ 3-4 % at 6 s for the V2500,
  // less for the Otter, and the Smith decay e^{-k d} over its 0.1 m mean depth is 1.3 %.
  const hydro::VesselParams& v = vessel(GetParam());
  for (double T : {6.0, 8.0}) {
    double a = 0.0;
    const double ka = 0.02;
    const hydro::WaveField waves = regular_wave(T, ka, &a);
    const RunResult r = run(v, &waves, kPi, Restraint::Moored, 200.0, 80.0);
    ASSERT_TRUE(r.finite);
    const double heave_rao = std::sqrt(2.0) * r.heave_std / a;
    const double pitch_ratio = std::sqrt(2.0) * r.pitch_std / ka;
    std::cout << v.name << ": T " << T << " s: heave RAO " << heave_rao << ", pitch / wave slope "
              << pitch_ratio << "\n";
    EXPECT_NEAR(heave_rao, 1.0, 0.05) << "T = " << T;
    EXPECT_NEAR(pitch_ratio, 1.0, 0.05) << "T = " << T;
  }
}

TEST_P(BothVessels, HeaveIsStronglyAttenuatedInHullLengthWaves) {
  // lambda = L_wl: the Froude-Krylov heave force along the hull integrates over a whole
  // wavelength, sin(k L / 2) / (k L / 2) = 0 for a prismatic hull (strip theory, e.g. Faltinsen
  // 1990 §3), and the wave frequency (7 rad/s for 2.5 m) lies above the heave resonance. The
  // heave RAO is far below 1; 0.3 leaves room for the hull's non-prismatic ends.
  const hydro::VesselParams& v = vessel(GetParam());
  const double L = v.hydrostatics.waterline_length;
  const double T = std::sqrt(2.0 * kPi * L / kG);
  double a = 0.0;
  const hydro::WaveField waves = regular_wave(T, 0.05, &a);
  const RunResult r = run(v, &waves, kPi, Restraint::Moored, 120.0, 40.0);
  ASSERT_TRUE(r.finite);
  const double heave_rao = std::sqrt(2.0) * r.heave_std / a;
  std::cout << v.name << ": lambda = L_wl = " << L << " m (T " << T << " s): heave RAO "
            << heave_rao << "\n";
  EXPECT_LT(heave_rao, 0.3);
}

TEST_P(BothVessels, SwayFollowsTheOrbitalVelocityInLongBeamWaves) {
  // Beam-on (heading east, regular waves travelling north, lambda = 100 m >= 40 L, ka = 0.02),
  // heading held by a stiff yaw spring, free in surge, sway and heave, no thrust. A floating
  // body much smaller than the wavelength is carried by the water: the wave force on it is
  // (rho V + A22) a_orbital (Froude-Krylov plus added mass on the fluid acceleration: Morison;
  // Faltinsen 1990 §4.2) and its inertia m + A22 with m = rho V, so its horizontal velocity
  // equals the orbital velocity (velocity RAO 1; diagnosis in docs/WAVES.md: 0.739 vs
  // 0.736 m/s std in sea state 4). Compared with the orbital velocity at the hull's position
  // and the field's kinematics depth: 3 %, for the decay e^{-k d} across the hull's draft
  // (0.3 % at k = 0.063 1/m) and the drag and hull lift that damp the relative sway (the
  // start from rest leaves a constant relative velocity that only they remove; the standard
  // deviation ignores it). The heading is held because beam-on is not the vessel's free
  // equilibrium; the yaw spring has a 2 s period, well above the 8 s wave period.
  const hydro::VesselParams& v = vessel(GetParam());
  double a = 0.0;
  const hydro::WaveField waves = regular_wave(8.0, 0.02, &a);
  EnvironmentModels env;
  env.waves = &waves;
  InitialPose pose;
  pose.psi = 0.5 * kPi;
  const double dt = 0.01;
  PhysicsWorld w(v, env, {}, dt, pose);
  const double i6 = v.inertia_cg_B(2, 2) + v.hydrostatics.added_mass[5];
  const double k_y = i6 * std::pow(2.0 * kPi / 2.0, 2);
  const double c_y = 2.0 * 0.7 * std::sqrt(k_y * i6);
  double s_h = 0.0, s_h2 = 0.0, s_w = 0.0, s_w2 = 0.0, s_hw = 0.0;
  long n = 0;
  for (int i = 0; i < 30000; ++i) {
    const ReferenceState r = w.reference();
    const double dpsi = std::remainder(r.rpy.z() - pose.psi, 2.0 * kPi);
    w.set_external_force_N(Eigen::Vector3d::Zero(),
                           Eigen::Vector3d(0.0, 0.0, -k_y * dpsi - c_y * r.w_NB_B.z()));
    w.step();
    if (i < 10000) continue;  // 100 s transient
    const hydro::BodyState b = w.body();
    const double u_hull = (b.q_NB * b.v_NC_B).x();
    const double u_water = waves.sample(b.p_NC_N.x(), b.p_NC_N.y(), w.time()).vel_N.x();
    ASSERT_TRUE(std::isfinite(u_hull));
    s_h += u_hull;
    s_h2 += u_hull * u_hull;
    s_w += u_water;
    s_w2 += u_water * u_water;
    s_hw += u_hull * u_water;
    ++n;
  }
  const double dn = static_cast<double>(n);
  const double var_h = s_h2 / dn - (s_h / dn) * (s_h / dn);
  const double var_w = s_w2 / dn - (s_w / dn) * (s_w / dn);
  const double cov = s_hw / dn - (s_h / dn) * (s_w / dn);
  const double ratio = std::sqrt(var_h / var_w);
  const double corr = cov / std::sqrt(var_h * var_w);
  std::cout << v.name << ": beam-on, T 8 s: sway velocity / orbital velocity " << ratio
            << ", correlation " << corr << "\n";
  EXPECT_NEAR(ratio, 1.0, 0.03);
  EXPECT_GT(corr, 0.99);  // in phase: a 8 deg lag would give cos(8 deg) = 0.990
}

// Roll in calm water and in long beam waves against single-degree-of-freedom roll theory
// (docs/studies/capsize.md): M44 phi'' + (d44 + d44q |phi'|) phi' + C44 phi = M_wave,
// M44 = Ixx + A44, C44 = rho g V GM_T, all from the asset's hydrostatics.

// Free roll decay from a small heel in calm water, no thrust: damped period and the damping
// ratio from the logarithmic decrement of successive positive peaks, against
//   T_d = 2 pi / (omega_n sqrt(1 - zeta^2)), omega_n = sqrt(C44 / M44),
//   zeta = zeta_lin + (4 / (3 pi)) phi_a d44q / M44
// (the quadratic term by energy-equivalent linearisation over a cycle of amplitude phi_a:
// B_eq = 8 / (3 pi) omega phi_a B_q; e.g. Himeno 1981, "Prediction of ship roll damping",
// Univ. Michigan NAME report 239, eq. 2.12). 2 % on the period: the hull is free in sway and
// heave, and the heel's second-order change of displacement and of the roll axis moves omega_n
// by well under that. 25 % on zeta: the strip cross-flow drag of the sections (sway drag on
// the lever between their centroids and the CG, hull.hpp item 5) adds a little roll damping
// that the single-DOF formula does not have.
void roll_decay_case(const hydro::VesselParams& v) {
  const hydro::HydrostaticSummary& hs = v.hydrostatics;
  const double m44 = v.inertia_cg_B(0, 0) + hs.added_mass[3];
  const double wn = std::sqrt(hs.c44 / m44);
  const double zeta_lin = hs.d44 / (2.0 * std::sqrt(hs.c44 * m44));
  EnvironmentModels env;
  InitialPose pose;
  const double phi0 = 4.0 * kPi / 180.0;
  pose.roll = phi0;
  const double dt = 0.005;
  PhysicsWorld w(v, env, {}, dt, pose);
  std::vector<double> peak_t, peak_phi;
  double prev_p = 0.0;
  for (int i = 0; i < static_cast<int>(8.0 * 2.0 * kPi / wn / dt) && peak_t.size() < 4; ++i) {
    w.step();
    const ReferenceState r = w.reference();
    ASSERT_TRUE(std::isfinite(r.rpy.x()));
    const double p = r.w_NB_B.x();
    if (i > 2 && prev_p > 0.0 && p <= 0.0 && r.rpy.x() > 0.0) {  // a positive maximum
      peak_t.push_back(w.time() - dt * p / (p - prev_p));
      peak_phi.push_back(r.rpy.x());
    }
    prev_p = p;
  }
  ASSERT_GE(peak_t.size(), 3u);
  const double td = (peak_t.back() - peak_t.front()) / static_cast<double>(peak_t.size() - 1);
  const double delta =
      std::log(peak_phi.front() / peak_phi.back()) / static_cast<double>(peak_phi.size() - 1);
  const double zeta = delta / std::sqrt(4.0 * kPi * kPi + delta * delta);
  // Mean amplitude over the cycles measured (from the start, which counts as a peak).
  double phi_a = phi0;
  for (double a : peak_phi) phi_a += a;
  phi_a /= static_cast<double>(peak_phi.size() + 1);
  const double zeta_th = zeta_lin + 4.0 / (3.0 * kPi) * phi_a * hs.d44_quadratic / m44;
  const double td_th = 2.0 * kPi / (wn * std::sqrt(1.0 - zeta_th * zeta_th));
  std::cout << v.name << ": roll decay from 4 deg: T_d " << td << " s (theory " << td_th
            << "), zeta " << zeta << " (theory " << zeta_th << ": linear " << zeta_lin
            << " + quadratic at " << phi_a * 180.0 / kPi << " deg)\n";
  EXPECT_NEAR(td / td_th, 1.0, 0.02);
  EXPECT_NEAR(zeta / zeta_th, 1.0, 0.25);
}

TEST_P(BothVessels, RollDecayMatchesSingleDegreeOfFreedomTheory) {
  roll_decay_case(vessel(GetParam()));
}

// The same with the frequency-dependent roll radiation model (hull.hpp item 7, off in the
// assets): its pole pair sits at omega_n and its damping there is d44, so the decay keeps the
// period and, within the same bound, the damping of the single-DOF theory (measured: V2500
// T_d 1.3719 s, zeta 0.1044; Otter 0.9317 s, 0.2232; docs/WAVES.md, "Radiation damping").
TEST_P(BothVessels, RollDecayWithTheRadiationModelMatchesTheTheory) {
  hydro::VesselParams v = vessel(GetParam());
  v.hull_coefficients.roll_radiation = true;
  ASSERT_TRUE(hydro::HullModel(v).roll_radiation().active());
  roll_decay_case(v);
}

// Regular long beam waves (lambda 56-225 m, 22-90 hull lengths; ka = 0.02), heading held beam-on,
// free otherwise: far below the roll resonance the hull follows the local surface normal, so
// the roll amplitude is the wave slope ka times the quasi-static amplification
// 1 / (1 - (omega / omega_n)^2) = 1.013-1.052 here (single-DOF roll with the excitation of a
// hull small against the wavelength, C44 ka: Froude-Krylov in the apparent gravity; e.g.
// Lloyd 1989, "Seakeeping: ship behaviour in rough weather", §7.3). 5 %: the Smith decay of
// the excitation over the hull's 0.1 m mean depth (e^{-k d} >= 0.99) and the sway-roll
// coupling of the lateral wave force acting below the CG, a few per cent at these periods.
TEST_P(BothVessels, RollFollowsTheWaveSlopeInLongBeamWaves) {
  const hydro::VesselParams& v = vessel(GetParam());
  const hydro::HydrostaticSummary& hs = v.hydrostatics;
  const double wn = std::sqrt(hs.c44 / (v.inertia_cg_B(0, 0) + hs.added_mass[3]));
  for (double T : {6.0, 8.0, 12.0}) {
    double a = 0.0;
    const double ka = 0.02;
    const hydro::WaveField waves = regular_wave(T, ka, &a);
    const RunResult r = run(v, &waves, 0.5 * kPi, Restraint::HeadingHeld, 150.0, 60.0);
    ASSERT_TRUE(r.finite);
    const double w = 2.0 * kPi / T;
    const double theory = 1.0 / (1.0 - (w / wn) * (w / wn));
    const double ratio = std::sqrt(2.0) * r.roll_std / ka;
    std::cout << v.name << ": beam waves T " << T << " s: roll / wave slope " << ratio
              << " (theory " << theory << ")\n";
    EXPECT_NEAR(ratio / theory, 1.0, 0.05) << "T = " << T;
  }
}

}  // namespace
}  // namespace usvsim
