// wave_forces: the instrumented mean-force breakdown of the wave–hull model (docs/WAVES.md).
//
// Runs one vessel in PhysicsWorld (no thrust) in long-crested waves (a Pierson–Moskowitz sea or
// one regular wave) and prints, over the record after a start-up transient:
//   moored (default): a soft horizontal spring and yaw spring hold the vessel; the mean of each
//     hull force term (hull.hpp HullDiagnostics: buoyancy/Froude–Krylov, drag, Morison inertia,
//     added-mass Coriolis, damping, lift) in the wave direction, across it and in yaw, and the
//     mean mooring force (= the mean wave drift force). For a regular wave also the drift-force
//     coefficient F / (rho g a^2 B).
//   --free: the mean downwave drift speed, and the Stokes drift of the same discretised sea at
//     the depth of the hull's centre of buoyancy, U_s(d) = sum_i a_i^2 omega_i k_i e^{-2 k_i d}
//     (the discrete form of (2/g) int omega^3 S(omega) e^{-2 k d} domega; Stokes 1847, e.g.
//     Kenyon 1969, J. Geophys. Res. 74(28)).
//   --hold-heading (with --free): only the yaw spring, free in surge and sway (beam-on runs).
//   --heading DEG: the vessel's (and the yaw spring's) heading; the waves travel north, so 180
//     is head seas (the default), 90 beam seas (--beam), 135 bow-quartering, 0 following.
//   --yaw-period S: the yaw spring's period (default 30 s; the regular-wave drift tests use 10 s
//     to hold the heading against the reflection's yaw moment).
//   --no-reflection: without the short-wave reflection drift (hull.wave_reflection: false).
//   Also the heave, roll and pitch standard deviations, the largest roll and whether the
//   vessel capsized (its deck below its keel at any time).
//
// Usage: wave_forces [--vessel v2500|otter|FILE] [--hs M] [--tp S] [--regular PERIOD]
//          [--ka KA] [--beam] [--heading DEG] [--free] [--hold-heading] [--seed N] [--seconds S]
//          [--skip S] [--dt S] [--current M/S] [--still-air] [--no-reflection]
//          [--yaw-period S]
// Built by CMake as build/bin/wave_forces (or build/tools/...).
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/hydro/wind.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/vessel_asset.hpp"

namespace {

using usvsim::hydro::kPi;

struct Options {
  std::string vessel = "v2500";
  double hs = 2.5, tp = 0.0;
  double regular_period = 0.0, ka = 0.05;
  bool free = false, still_air = false, hold_heading = false, no_reflection = false;
  double heading_deg = 180.0;  // the vessel's heading (the waves travel north): 180 head seas
  double yaw_period = 30.0;    // s, the yaw spring's period
  int seed = 1;
  double seconds = 600.0, skip = 100.0, dt = 0.01, current = 0.0;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "wave_forces: " << why
            << "\nusage: wave_forces [--vessel v2500|otter|FILE] [--hs M] [--tp S] "
               "[--regular PERIOD] [--ka KA] [--beam] [--heading DEG] [--free] [--hold-heading] "
               "[--seed N] [--seconds S] [--skip S] [--dt S] [--current M/S] [--still-air] "
               "[--no-reflection] [--yaw-period S]\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&]() -> double {
      if (i + 1 >= argc) usage(a + " needs a value");
      char* end = nullptr;
      const double v = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0') usage(a + ": not a number: " + argv[i]);
      return v;
    };
    if (a == "--vessel") {
      if (i + 1 >= argc) usage("--vessel needs a value");
      o.vessel = argv[++i];
    } else if (a == "--hs") {
      o.hs = val();
    } else if (a == "--tp") {
      o.tp = val();
    } else if (a == "--regular") {
      o.regular_period = val();
    } else if (a == "--ka") {
      o.ka = val();
    } else if (a == "--beam") {
      o.heading_deg = 90.0;
    } else if (a == "--heading") {
      o.heading_deg = val();
      if (!std::isfinite(o.heading_deg)) usage("--heading must be a finite number of degrees");
    } else if (a == "--yaw-period") {
      o.yaw_period = val();
      if (!(o.yaw_period > 0.0) || !std::isfinite(o.yaw_period)) {
        usage("--yaw-period must be a positive number of seconds");
      }
    } else if (a == "--free") {
      o.free = true;
    } else if (a == "--hold-heading") {
      o.hold_heading = true;
    } else if (a == "--still-air") {
      o.still_air = true;
    } else if (a == "--no-reflection") {
      o.no_reflection = true;
    } else if (a == "--seed") {
      o.seed = static_cast<int>(val());
    } else if (a == "--seconds") {
      o.seconds = val();
    } else if (a == "--skip") {
      o.skip = val();
    } else if (a == "--dt") {
      o.dt = val();
    } else if (a == "--current") {
      o.current = val();
    } else {
      usage("unknown option " + a);
    }
  }
  if (o.skip >= o.seconds) usage("--skip must be below --seconds");
  return o;
}

struct Mean {
  double s = 0.0, s2 = 0.0;
  long n = 0;
  void add(double v) {
    s += v;
    s2 += v * v;
    ++n;
  }
  [[nodiscard]] double mean() const { return n ? s / static_cast<double>(n) : 0.0; }
  [[nodiscard]] double std() const {
    if (n < 2) return 0.0;
    const double m = mean();
    return std::sqrt(std::max(0.0, s2 / static_cast<double>(n) - m * m));
  }
};

using usvsim::PhysicsWorld;
using usvsim::ReferenceState;
namespace hydro = usvsim::hydro;

constexpr double kRho = 1025.0, kG = 9.80665;
// Waves travel north (from the south, from_deg = 180) and the vessel heads south (head seas)
// or east (beam seas, waves from starboard... travelling north onto its port side).
constexpr double kWaveDir = 0.0;  // rad, travel direction: +x_N

enum { kBuoy, kDrag, kInertia, kCoriolis, kDamping, kLift, kReflection, kTerms };
const char* const kTermNames[kTerms] = {"buoyancy/FK",         "drag",    "Morison inertia",
                                        "added-mass Coriolis", "damping", "lift",
                                        "reflection"};

std::filesystem::path vessel_path(const Options& o) {
  std::filesystem::path vp = o.vessel;
  if (o.vessel == "v2500" || o.vessel == "otter") {
    vp = std::filesystem::path(USVSIM_SOURCE_DIR) / "assets/vessels" / (o.vessel + ".yaml");
  }
  return vp;
}

// One regular wave of steepness ka (a_reg: its amplitude), or a Pierson-Moskowitz sea.
hydro::WaveField make_waves(const Options& o, double& a_reg) {
  hydro::WaveField waves;
  a_reg = 0.0;
  if (o.regular_period > 0.0) {
    const double w = 2.0 * kPi / o.regular_period;
    const double k = w * w / kG;
    a_reg = o.ka / k;
    hydro::WaveComponent c;
    c.amplitude = a_reg;
    c.omega = w;
    c.direction = kWaveDir;
    waves = hydro::WaveField::from_components(std::span<const hydro::WaveComponent>(&c, 1));
  } else if (o.hs > 0.0) {
    hydro::WaveSpec spec;
    spec.kind = hydro::SpectrumKind::PiersonMoskowitz;
    spec.hs = o.hs;
    spec.tp = o.tp;
    spec.from_deg = 180.0;
    spec.n_components = 64;
    waves = hydro::WaveField::build(spec, static_cast<uint64_t>(o.seed));
  }
  return waves;
}

hydro::CurrentModel make_current(const Options& o) {
  hydro::CurrentModel current;
  if (o.current > 0.0) {
    hydro::CurrentSpec cs;
    cs.speed = o.current;
    cs.from_deg = 180.0;  // flowing north, with the waves
    current = hydro::CurrentModel(cs);
  }
  return current;
}

// Mooring: horizontal spring with a 60 s surge period (far below the wave frequencies) and a
// yaw spring with a 30 s period, each with damping on the velocity averaged over 20 s (so that
// it does not damp the first-order motion).
struct Mooring {
  double k_h = 0.0, c_h = 0.0, k_y = 0.0, c_y = 0.0, psi0 = 0.0, a_lp = 0.0;
  Eigen::Vector3d p_start = Eigen::Vector3d::Zero();
  Eigen::Vector2d v_lp = Eigen::Vector2d::Zero();
  double r_lp = 0.0;
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();

  Mooring(const hydro::VesselParams& v, double psi_start, double dt, const Eigen::Vector3d& p0,
          double yaw_period)
      : psi0(psi_start), a_lp(1.0 - std::exp(-dt / 20.0)), p_start(p0) {
    const double m1 = v.mass + v.hydrostatics.added_mass[0];
    k_h = m1 * std::pow(2.0 * kPi / 60.0, 2);
    c_h = 2.0 * 0.7 * std::sqrt(k_h * m1);
    const double i6 = v.inertia_cg_B(2, 2) + v.hydrostatics.added_mass[5];
    k_y = i6 * std::pow(2.0 * kPi / yaw_period, 2);
    c_y = 2.0 * 0.7 * std::sqrt(k_y * i6);
  }

  // The spring forces at the state r, set on w; `free`: the yaw spring only.
  void apply(PhysicsWorld& w, const ReferenceState& r, bool free) {
    const Eigen::Vector3d v_N = r.q_NB * r.v_NR_B;
    v_lp += a_lp * (v_N.head<2>() - v_lp);
    r_lp += a_lp * (r.w_NB_B.z() - r_lp);
    const Eigen::Vector3d d = r.p_NR_N - p_start;
    double dpsi = r.rpy.z() - psi0;
    dpsi = std::atan2(std::sin(dpsi), std::cos(dpsi));
    F = free ? Eigen::Vector3d::Zero()
             : Eigen::Vector3d(-k_h * d.x() - c_h * v_lp.x(), -k_h * d.y() - c_h * v_lp.y(), 0.0);
    M = Eigen::Vector3d(0.0, 0.0, -k_y * dpsi - c_y * r_lp);
    w.set_external_force_N(F, M);
  }
};

// The record after the start-up transient: means of the hull terms, mooring and motions.
struct Record {
  Mean fx[kTerms], fy[kTerms], mz[kTerms];
  Mean app_x, moor_x, moor_y, moor_mz, drift_u, drift_v, roll, pitch, heave, dpsi;
  double max_roll = 0.0;
  bool capsized = false;

  // One step: b is the state the step's forces were computed at.
  void add(PhysicsWorld& w, const hydro::BodyState& b, const Mooring& moor) {
    const hydro::HullDiagnostics& dg = w.hull_diagnostics();
    const hydro::Wrench* terms[kTerms] = {
        &dg.buoyancy_wrench, &dg.drag_wrench, &dg.wave_inertia_wrench, &dg.coriolis_wrench,
        &dg.damping_wrench,  &dg.lift_wrench, &dg.reflection_wrench};
    for (int j = 0; j < kTerms; ++j) {
      const Eigen::Vector3d F_N = b.q_NB * terms[j]->F_B;
      const Eigen::Vector3d M_N = b.q_NB * terms[j]->M_B;
      fx[j].add(F_N.x());
      fy[j].add(F_N.y());
      mz[j].add(M_N.z());
    }
    app_x.add((b.q_NB * w.applied_wrench().F_B).x());
    moor_x.add(moor.F.x());
    moor_y.add(moor.F.y());
    moor_mz.add(moor.M.z());
    const ReferenceState r2 = w.reference();
    const Eigen::Vector3d v_N = r2.q_NB * r2.v_NR_B;
    drift_u.add(v_N.x());
    drift_v.add(v_N.y());
    roll.add(r2.rpy.x());
    dpsi.add(std::remainder(r2.rpy.z() - moor.psi0, 2.0 * kPi));
    max_roll = std::max(max_roll, std::abs(r2.rpy.x()));
    if ((r2.q_NB.toRotationMatrix())(2, 2) < 0.0) capsized = true;  // deck below the keel
    pitch.add(r2.rpy.y());
    heave.add(r2.p_NR_N.z());
  }
};

// --free: the drift speed against the Stokes drift of the same sea.
void print_free_drift(const Options& o, const hydro::VesselParams& v, const hydro::WaveField& waves,
                      PhysicsWorld& w, const Record& rec, double downwave_by_displacement) {
  // Stokes drift at the centre of buoyancy's depth below the mean surface (level hull).
  const double d_cb = v.hydrostatics.centre_of_buoyancy_B.z() + v.hydrostatics.z_ref;
  double us = 0.0, us0 = 0.0;
  for (size_t i = 0; i < waves.size(); ++i) {
    const hydro::WaveComponent c = waves.component(i);
    const double k = c.omega * c.omega / kG;
    us += c.amplitude * c.amplitude * c.omega * k * std::exp(-2.0 * k * d_cb) *
          std::cos(c.direction - kWaveDir);
    us0 += c.amplitude * c.amplitude * c.omega * k * std::cos(c.direction - kWaveDir);
  }
  std::printf("  free drift: mean downwave %.4f m/s (by displacement %.4f m/s), across %.4f m/s\n",
              rec.drift_u.mean(), downwave_by_displacement, rec.drift_v.mean());
  std::printf(
      "  Stokes drift: %.4f m/s at the centre of buoyancy (%.3f m deep), %.4f m/s at the "
      "surface; ratio %.3f\n",
      us, d_cb, us0, us > 0.0 ? rec.drift_u.mean() / us : 0.0);
  if (o.current > 0.0) {
    const ReferenceState re = w.reference();
    std::printf("  current %.3f m/s: speed at the end / current = %.4f\n", o.current,
                (re.q_NB * re.v_NR_B).x() / o.current);
  }
}

// The table of the mean force terms, the mooring force and the drift force.
void print_terms(const Options& o, const hydro::VesselParams& v, const Record& rec, double a_reg) {
  std::printf("  %-22s %10s %10s %10s\n", "mean term (N frame)", "F_x (N)", "F_y (N)", "M_z (N m)");
  double sx = 0.0, sy = 0.0, sz = 0.0;
  for (int j = 0; j < kTerms; ++j) {
    std::printf("  %-22s %10.4f %10.4f %10.4f\n", kTermNames[j], rec.fx[j].mean(), rec.fy[j].mean(),
                rec.mz[j].mean());
    sx += rec.fx[j].mean();
    sy += rec.fy[j].mean();
    sz += rec.mz[j].mean();
  }
  std::printf("  %-22s %10.4f %10.4f %10.4f\n", "sum of hull terms", sx, sy, sz);
  std::printf("  %-22s %10.4f %10.4f %10.4f\n", "scaling + frame terms", -(sx + rec.moor_x.mean()),
              -(sy + rec.moor_y.mean()), -(sz + rec.moor_mz.mean()));
  std::printf("  %-22s %10.4f\n", "applied (scaled) net", rec.app_x.mean());
  std::printf("  %-22s %10.4f %10.4f %10.4f\n", "mooring (= -drift)", rec.moor_x.mean(),
              rec.moor_y.mean(), rec.moor_mz.mean());
  std::printf("  mean drift force along the waves: %.4f N\n", -rec.moor_x.mean());
  if (o.regular_period > 0.0) {
    const double B = v.beam;
    std::printf("  drift coefficient F / (rho g a^2 B) = %.4f (B = %.3g m)\n",
                -rec.moor_x.mean() / (kRho * kG * a_reg * a_reg * B), B);
  }
}

}  // namespace

int main(int argc, char** argv) try {
  using namespace usvsim;
  const Options o = parse(argc, argv);
  hydro::VesselParams v = load_vessel(vessel_path(o));
  if (o.no_reflection) v.hull_coefficients.wave_reflection = false;
  double a_reg = 0.0;
  const hydro::WaveField waves = make_waves(o, a_reg);
  hydro::CurrentModel current = make_current(o);
  hydro::WindModel wind(hydro::WindSpec{}, 1);
  EnvironmentModels env;
  env.waves = waves.empty() ? nullptr : &waves;
  env.current = o.current > 0.0 ? &current : nullptr;
  env.wind = o.still_air ? &wind : nullptr;
  InitialPose pose;
  pose.psi = o.heading_deg * kPi / 180.0;  // 180: head seas, bow to the south, into the waves
  PhysicsWorld w(v, env, {}, o.dt, pose);

  Mooring moor(v, pose.psi, o.dt, w.reference().p_NR_N, o.yaw_period);
  Record rec;
  const int n = static_cast<int>(std::lround(o.seconds / o.dt));
  const int n0 = static_cast<int>(std::lround(o.skip / o.dt));
  Eigen::Vector3d p_at_skip = moor.p_start;
  for (int i = 0; i < n; ++i) {
    if (!o.free || o.hold_heading) moor.apply(w, w.reference(), o.free);
    const hydro::BodyState b = w.body();  // the state the step's forces are computed at
    w.step();
    if (i == n0) p_at_skip = w.reference().p_NR_N;
    if (i < n0) continue;
    rec.add(w, b, moor);
  }
  const double span = o.seconds - o.skip;
  const Eigen::Vector3d p_end = w.reference().p_NR_N;
  const double hs_real = waves.empty() ? 0.0 : 4.0 * std::sqrt(waves.m0());
  std::printf(
      "vessel %s, %s, heading %.0f deg (180 head, 90 beam), seed %d, %.0f s (after %.0f s), "
      "dt %.3g s\n",
      v.name.c_str(), o.regular_period > 0.0 ? "regular wave" : "PM sea", o.heading_deg, o.seed,
      span, o.skip, o.dt);
  if (o.regular_period > 0.0) {
    std::printf("  T %.3g s, ka %.3g, a %.4g m, lambda %.4g m\n", o.regular_period, o.ka, a_reg,
                2.0 * kPi * kG * std::pow(o.regular_period / (2.0 * kPi), 2));
  } else if (!waves.empty()) {
    std::printf("  Hs %.3g m (sampled %.3g m), Tp %.3g s, %zu components\n", waves.hs_target(),
                hs_real, waves.tp_target(), waves.size());
  }
  std::printf("  heave std %.4g m, roll std %.4g deg, pitch std %.4g deg, max |roll| %.4g deg%s\n",
              rec.heave.std(), rec.roll.std() * 180.0 / kPi, rec.pitch.std() * 180.0 / kPi,
              rec.max_roll * 180.0 / kPi, rec.capsized ? ", CAPSIZED" : "");
  std::printf("  mean heading offset %.3g deg (yaw spring period %.3g s)\n",
              rec.dpsi.mean() * 180.0 / kPi, o.yaw_period);
  if (o.free) print_free_drift(o, v, waves, w, rec, (p_end.x() - p_at_skip.x()) / span);
  print_terms(o, v, rec, a_reg);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "wave_forces: " << e.what() << "\n";
  return 1;
}
