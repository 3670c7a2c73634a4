// yaw_probe (docs/studies/waves_diagnosis.md, section 3): the V2500 at constant thrust in a PM
// sea from the north, heading held by a stiff yaw spring (2 s period) or free; prints each hull
// term's yaw moment and sway force (mean, std) over 270 s after a 30 s start, and writes
// /tmp/wd/probe/series.csv. Diagnosis tool, not built by CMake. Build (from the repository root,
// after /work/wt/build.sh):
//   mkdir -p /tmp/wd/probe && c++ -std=gnu++20 -O2 -Iengine/config/include
//   -Iengine/planning/include -Iengine/sim/include -Ihydro/include \
//     -Icontrollers/include -isystem /usr/include/eigen3 \
//     scenarios/studies/waves_diagnosis/yaw_probe.cpp -o /tmp/wd/probe/yaw_probe \
//     build/lib/static/libusvsim_sim.a build/lib/static/libusvsim_planning.a \
//     build/lib/static/libusvsim_config.a build/lib/static/libusvsim_hydro.a -lyaml-cpp \
//     -lBulletSoftBody-float64 -lBulletDynamics-float64 -lBulletCollision-float64 \
//     -lLinearMath-float64 -ldl
// Run: /tmp/wd/probe/yaw_probe VESSEL.yaml HEADING_DEG HOLD(0|1) THRUST_N HS_M [CUT/omega_p]
//   e.g. /tmp/wd/probe/yaw_probe assets/vessels/v2500.yaml 45 1 25 2.5 3
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <span>
#include <string>
#include <vector>
#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/vessel_asset.hpp"
using namespace usvsim;
struct Mean {
  double s = 0, s2 = 0;
  long n = 0;
  void add(double v) {
    s += v;
    s2 += v * v;
    ++n;
  }
  double mean() const { return s / double(n); }
  double std() const {
    double m = mean();
    return std::sqrt(std::max(0.0, s2 / double(n) - m * m));
  }
};
enum { kBuoy, kDrag, kInertia, kCoriolis, kDamping, kLift, kTerms };
const char* const kNames[kTerms] = {"buoyancy/FK",         "drag",    "Morison inertia",
                                    "added-mass Coriolis", "damping", "lift"};

struct Args {
  std::string vessel;
  double heading_deg, thrust, hs, cut;
  int hold;
};

Args parse_args(int argc, char** argv) {
  Args a;
  a.vessel = argc > 1 ? argv[1] : "/work/wt/hull/assets/vessels/v2500.yaml";
  a.heading_deg = argc > 2 ? std::atof(argv[2]) : 90.0;
  a.hold = argc > 3 ? std::atoi(argv[3]) : 1;
  a.thrust = argc > 4 ? std::atof(argv[4]) : 25.0;
  a.hs = argc > 5 ? std::atof(argv[5]) : 2.5;
  // Optional 6th argument: keep only the components below this multiple of omega_p.
  a.cut = argc > 6 ? std::atof(argv[6]) : 0.0;
  return a;
}

// The PM sea from the north (64 components); with cut > 0 only those below cut * omega_p.
hydro::WaveField make_waves(double hs, double cut) {
  hydro::WaveSpec spec;
  spec.kind = hydro::SpectrumKind::PiersonMoskowitz;
  spec.hs = hs;
  spec.from_deg = 0.0;
  spec.n_components = 64;
  hydro::WaveField full = hydro::WaveField::build(spec, 1);
  hydro::WaveField waves = full;
  if (cut > 0.0) {
    std::vector<hydro::WaveComponent> keep;
    const double wp = 2 * M_PI / full.tp_target();
    for (std::size_t i = 0; i < full.size(); ++i)
      if (full.component(i).omega <= cut * wp) keep.push_back(full.component(i));
    waves = hydro::WaveField::from_components(
        std::span<const hydro::WaveComponent>(keep.data(), keep.size()));
    std::printf("kept %zu of %zu components (omega <= %.2f omega_p), Hs %.3f m\n", keep.size(),
                full.size(), cut, 4 * std::sqrt(waves.m0()));
  }
  return waves;
}

struct Stats {
  Mean vrcb_y, p_std, vr_y, vr_x, vw_y, vb_y, mz[kTerms], fy[kTerms], spring, yaw, r, vN;
};

// One step's hull terms and relative velocities into st; with `row`, a line of series.csv.
void sample(PhysicsWorld& w, const hydro::VesselParams& v, const ReferenceState& s,
            const hydro::BodyState& b, double dpsi, double Mk, bool row, std::ofstream& csv,
            Stats& st) {
  const hydro::HullDiagnostics& dg = w.hull_diagnostics();
  const hydro::Wrench* terms[kTerms] = {&dg.buoyancy_wrench,     &dg.drag_wrench,
                                        &dg.wave_inertia_wrench, &dg.coriolis_wrench,
                                        &dg.damping_wrench,      &dg.lift_wrench};
  const Eigen::Vector3d v_N = s.q_NB * s.v_NR_B;
  const double ch = std::cos(s.rpy.z()), sh = std::sin(s.rpy.z());
  const double vy_H = -sh * v_N.x() + ch * v_N.y();
  if (row) csv << w.time() << "," << s.rpy.z() << "," << s.w_NB_B.z() << "," << vy_H << "," << Mk;
  for (int j = 0; j < kTerms; ++j) {
    const Eigen::Vector3d M_N = b.q_NB * terms[j]->M_B;
    const Eigen::Vector3d F_B = terms[j]->F_B;
    st.mz[j].add(M_N.z());
    st.fy[j].add(F_B.y());
    if (row) csv << "," << M_N.z();
  }
  if (row) csv << "\n";
  const Eigen::Vector3d vb = w.body().v_NC_B;
  st.vr_y.add(vb.y() - dg.water_B.y());
  const Eigen::Vector3d rr = v.hydrostatics.centre_of_buoyancy_B - v.r_cg_B;
  const Eigen::Vector3d wb = w.body().w_NB_B;
  st.vrcb_y.add(vb.y() - dg.water_B.y() + wb.cross(rr).y());
  st.p_std.add(wb.x());
  st.vr_x.add(vb.x() - dg.water_B.x());
  st.vw_y.add(dg.water_B.y());
  st.vb_y.add(vb.y());
  st.spring.add(Mk);
  st.yaw.add(dpsi);
  st.r.add(s.w_NB_B.z());
  st.vN.add(vy_H);
}

void report(const Args& a, const hydro::VesselParams& v, const Stats& st) {
  std::printf("mass %.1f kg, added mass A11 %.1f A22 %.1f A33 %.1f kg, A66 %.1f kg m2, Izz %.1f\n",
              v.mass, v.hydrostatics.added_mass[0], v.hydrostatics.added_mass[1],
              v.hydrostatics.added_mass[2], v.hydrostatics.added_mass[5], v.inertia_cg_B(2, 2));
  std::printf(
      "heading %.0f hold %d thrust %.0f Hs %.2f: yaw err std %.2f deg, r std %.2f deg/s, sway vel "
      "(H) std %.3f m/s, spring Mz mean %.2f std %.2f N m\n",
      a.heading_deg, a.hold, a.thrust, a.hs, st.yaw.std() * 180 / M_PI, st.r.std() * 180 / M_PI,
      st.vN.std(), st.spring.mean(), st.spring.std());
  std::printf(
      "  B frame: hull v std %.3f, water v std %.3f, relative v_r std %.3f mean %.3f; u_r mean "
      "%.3f std %.3f\n",
      st.vb_y.std(), st.vw_y.std(), st.vr_y.std(), st.vr_y.mean(), st.vr_x.mean(), st.vr_x.std());
  std::printf("  v_r at CB std %.3f, roll rate std %.3f rad/s, CB-CG %.3f %.3f %.3f\n",
              st.vrcb_y.std(), st.p_std.std(), (v.hydrostatics.centre_of_buoyancy_B - v.r_cg_B).x(),
              (v.hydrostatics.centre_of_buoyancy_B - v.r_cg_B).y(),
              (v.hydrostatics.centre_of_buoyancy_B - v.r_cg_B).z());
  std::printf("  %-22s %9s %9s %9s %9s\n", "term", "Mz mean", "Mz std", "Fy mean", "Fy std");
  for (int j = 0; j < kTerms; ++j)
    std::printf("  %-22s %9.3f %9.3f %9.3f %9.3f\n", kNames[j], st.mz[j].mean(), st.mz[j].std(),
                st.fy[j].mean(), st.fy[j].std());
}

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  const hydro::VesselParams v = load_vessel(a.vessel);
  hydro::WaveField waves = make_waves(a.hs, a.cut);
  EnvironmentModels env;
  env.waves = a.hs > 0 ? &waves : nullptr;
  InitialPose pose;
  pose.psi = a.heading_deg * M_PI / 180.0;
  pose.u = 1.4;
  const double dt = 0.01;
  PhysicsWorld w(v, env, {}, dt, pose);
  double cmd[3] = {a.thrust, a.thrust, 0.0};
  w.set_thruster_commands(std::span<const double>(cmd, 3));
  const double i6 = v.inertia_cg_B(2, 2) + v.hydrostatics.added_mass[5];
  const double k_y = i6 * std::pow(2 * M_PI / 2.0, 2), c_y = 2 * 0.7 * std::sqrt(k_y * i6);
  Stats st;
  std::ofstream csv("/tmp/wd/probe/series.csv");
  csv << "t,yaw,r,vy_H,spring";
  for (auto n : kNames) csv << "," << n;
  csv << "\n";
  const int n = int(300 / dt), n0 = int(30 / dt);
  for (int i = 0; i < n; ++i) {
    const ReferenceState s = w.reference();
    double dpsi = std::remainder(s.rpy.z() - pose.psi, 2 * M_PI);
    const double Mk = a.hold ? -k_y * dpsi - c_y * s.w_NB_B.z() : 0.0;
    w.set_external_force_N(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, Mk));
    const hydro::BodyState b = w.body();
    w.step();
    if (i >= n0) sample(w, v, s, b, dpsi, Mk, i % 10 == 0, csv, st);
  }
  report(a, v, st);
}
