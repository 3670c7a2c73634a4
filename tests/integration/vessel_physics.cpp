// Vessel physics through PhysicsWorld (Bullet + hull + thrusters) for both assets:
// static draft, natural periods, drop test at several dt, straight-line speed, calm-water
// verification against the 3-DOF model (zig-zag and spin), determinism, quay contact, blow-up
// detection, and the asset loader's errors. The long runs (600 s at rest, current, waves) are
// in vessel_environment.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/maneuvering3dof.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/vessel_asset.hpp"

#include "support/fixtures.hpp"
#include "usvsim/hydro/units.hpp"

namespace usvsim {
namespace {

using usvsim::hydro::kPi;

const hydro::VesselParams& vessel(const std::string& name) {
  return usvsim_test::fixtures::shipped_vessel(name);
}

class BothVessels : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Assets, BothVessels, ::testing::Values("v2500", "otter"));

TEST_P(BothVessels, DerivedNumbersAndDesignBuoyancy) {
  const hydro::VesselParams& v = vessel(GetParam());
  const hydro::HydrostaticSummary& hs = v.hydrostatics;
  std::cout << v.name << ": z_ref " << hs.z_ref << " m, pitch " << hs.pitch << " rad, draft "
            << hs.draft << " m, V " << hs.volume << " m^3, Awp " << hs.waterplane_area
            << " m^2, LCF " << hs.lcf << " m, GM_T " << hs.gm_t << " m, GM_L " << hs.gm_l
            << " m, S " << hs.wetted_surface << " m^2, L_wl " << hs.waterline_length
            << " m\n  added mass (used)";
  for (double a : hs.added_mass) std::cout << " " << a;
  std::cout << "\n  added mass (strip)";
  for (double a : hs.strip_added_mass) std::cout << " " << a;
  std::cout << "\n  T_heave " << hs.t_heave << " s, T_roll " << hs.t_roll << " s, T_pitch "
            << hs.t_pitch << " s; d33 " << hs.d33 << ", d44 " << hs.d44 << ", d55 " << hs.d55
            << "\n  mixer alpha " << v.mixer.alpha * 180.0 / kPi << " deg, x_bt " << v.mixer.x_bt
            << " m, y_st " << v.mixer.y_st << " m\n";
  {
    const hydro::HullModel h(v);
    const hydro::RadiationFit& f = h.roll_radiation();
    std::cout << "  roll radiation model: p " << f.p << ", omega0 " << std::sqrt(f.q0)
              << " rad/s, zeta " << f.q1 / (2.0 * std::sqrt(f.q0)) << "; strips' 2-D radiation at"
              << " omega_n: d33 " << hs.d33_radiation << ", d44 " << hs.d44_radiation << ", d55 "
              << hs.d55_radiation << "\n";
  }
  // The asset's design waterline (reference point at z = 0, level) displaces m / rho: its
  // buoyancy equals the weight to the rounding of the section coordinates (6 decimals).
  const hydro::StaticBuoyancy b =
      hydro::static_buoyancy(v, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  EXPECT_NEAR(1025.0 * b.volume / v.mass, 1.0, 2e-3);
  EXPECT_NEAR(hs.z_ref, 0.0, 1e-3);
  EXPECT_NEAR(hs.draft, v.draft, 2e-3);
  EXPECT_GT(hs.gm_t, 0.1);
  EXPECT_GT(hs.gm_l, 0.5);
  // The 3-DOF model's inertia terms are m + A from the same added masses (hullgen computes
  // them in Python; this re-derives them in C++): agreement within 0.5 %.
  EXPECT_NEAR(v.maneuvering.m11 / (v.mass + hs.added_mass[0]), 1.0, 5e-3);
  EXPECT_NEAR(v.maneuvering.m22 / (v.mass + hs.added_mass[1]), 1.0, 5e-3);
  EXPECT_NEAR(v.maneuvering.m33 / (v.inertia_cg_B(2, 2) + hs.added_mass[5]), 1.0, 5e-3);
  // ... and its lift terms come from the same trailing-edge a22 and fins.
  double k = v.hull_coefficients.hull_lift ? hs.a22_aft : 0.0;
  double kx = v.hull_coefficients.hull_lift ? hs.a22_aft * (hs.x_aft_edge - v.r_cg_B.x()) : 0.0;
  for (const auto& f : v.hull_coefficients.fins) {
    const double kf = 0.5 * 1025.0 * f.area * f.lift_slope;
    k += kf;
    kx += kf * (f.x_B - v.r_cg_B.x());
  }
  EXPECT_NEAR(v.maneuvering.Y_uv, -k, 5e-3 * std::max(k, 1.0));
  EXPECT_NEAR(v.maneuvering.Y_ur, -kx, 5e-3 * std::max(std::abs(kx), 1.0));
  // The 3-DOF surge damping reproduces the hull's resistance (+ the extra damping) within 3 %
  // from 0.5 m/s to the top speed (hullgen's least-squares fit; max error there 2.6 %).
  const hydro::HullModel hull(v);
  const auto& hc = v.hull_coefficients;
  for (double u = 0.5; u <= 3.0; u += 0.25) {
    const double R = hull.calm_water_resistance(u) + hc.extra_linear_damping.x() * u +
                     hc.extra_quadratic_damping.x() * u * u;
    const double fit = -(v.maneuvering.X_u * u + v.maneuvering.X_uu * u * u);
    EXPECT_NEAR(fit / R, 1.0, 0.03) << "u = " << u;
  }
}

// Runs the world for `seconds` and returns the reference-point states at every step.
std::vector<ReferenceState> run(PhysicsWorld& w, double seconds,
                                const std::function<void(PhysicsWorld&)>& each = {}) {
  std::vector<ReferenceState> out;
  const int n = static_cast<int>(std::lround(seconds / w.dt()));
  out.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (each) each(w);
    w.step();
    out.push_back(w.reference());
  }
  return out;
}

TEST_P(BothVessels, StaticDraftSettles) {
  const hydro::VesselParams& v = vessel(GetParam());
  const hydro::HydrostaticSummary& hs = v.hydrostatics;
  InitialPose pose;
  pose.z_N = hs.z_ref - 0.03;  // released 3 cm high, level
  pose.roll = 0.0;
  pose.pitch = 0.0;
  PhysicsWorld w(v, {}, {}, 0.01, pose);
  run(w, 40.0);
  const ReferenceState r = w.reference();
  // The draft whose displaced volume is m / rho is the hydrostatic equilibrium; 2 mm is the
  // required tolerance (the residual here is set by the damping decay, ~1e-6 m after 40 s).
  EXPECT_NEAR(r.p_NR_N.z(), hs.z_ref, 2e-3);
  EXPECT_NEAR(r.rpy.y(), hs.pitch, 2e-3);
  EXPECT_NEAR(w.hull_diagnostics().volume * 1025.0 / v.mass, 1.0, 1e-3);
}

// Period from the upward zero crossings of x(t) - x_eq after the first half cycle.
double measured_period(const std::vector<double>& x, double x_eq, double dt, int cycles) {
  std::vector<double> up;
  for (size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - x_eq, b = x[i] - x_eq;
    if (a < 0.0 && b >= 0.0) up.push_back(dt * (static_cast<double>(i - 1) + a / (a - b)));
  }
  if (up.size() < static_cast<size_t>(cycles) + 1) return -1.0;
  return (up[static_cast<size_t>(cycles)] - up[0]) / cycles;
}

TEST_P(BothVessels, NaturalPeriodsMatchHydrostaticTheory) {
  const hydro::VesselParams& v = vessel(GetParam());
  const hydro::HydrostaticSummary& hs = v.hydrostatics;
  const auto& hc = v.hull_coefficients;
  const double dt = 0.005;
  // Theory: T_n = 2 pi sqrt((M + A) / C) from the same sections (C33 = rho g Awp, C44 =
  // rho g V GM_T, C55 = rho g V GM_L); the light linear damping lengthens the observed period
  // to T_n / sqrt(1 - zeta^2). 10 % covers what the linear theory leaves out: the quadratic
  // cross-flow damping, the heave-pitch coupling through LCF != LCG, and the flare of the
  // sections over the small amplitudes used (5 mm, 1 deg, 0.3 deg).
  struct Case {
    const char* dof;
    InitialPose pose;
    double t_theory;
    int index;  // 0 heave (z), 1 roll, 2 pitch
  };
  InitialPose heave;
  heave.z_N = hs.z_ref - 0.005;
  InitialPose roll;
  roll.roll = 1.0 * kPi / 180.0;
  InitialPose pitch;
  pitch.pitch = hs.pitch + 0.3 * kPi / 180.0;
  const Case cases[] = {
      {"heave", heave, hs.t_heave / std::sqrt(1 - hc.zeta_heave * hc.zeta_heave), 0},
      {"roll", roll, hs.t_roll / std::sqrt(1 - hc.zeta_roll * hc.zeta_roll), 1},
      {"pitch", pitch, hs.t_pitch / std::sqrt(1 - hc.zeta_pitch * hc.zeta_pitch), 2},
  };
  for (const Case& c : cases) {
    PhysicsWorld w(v, {}, {}, dt, c.pose);
    const auto tr = run(w, 4.0 * c.t_theory);
    std::vector<double> x;
    for (const auto& s : tr) {
      x.push_back(c.index == 0 ? s.p_NR_N.z() : (c.index == 1 ? s.rpy.x() : s.rpy.y()));
    }
    const double eq = c.index == 0 ? hs.z_ref : (c.index == 1 ? hs.roll : hs.pitch);
    const double T = measured_period(x, eq, dt, 2);
    std::cout << v.name << " " << c.dof << ": measured " << T << " s, theory " << c.t_theory
              << " s\n";
    EXPECT_NEAR(T / c.t_theory, 1.0, 0.10) << c.dof;
  }
}

TEST_P(BothVessels, DropDecaysWithoutLimitCycleForAllDt) {
  const hydro::VesselParams& v = vessel(GetParam());
  const hydro::HydrostaticSummary& hs = v.hydrostatics;
  for (double dt : {0.001, 0.005, 0.01, 0.02}) {
    InitialPose pose;
    pose.z_N = hs.z_ref - 0.2;  // 0.2 m above the equilibrium, at rest: a drop
    PhysicsWorld w(v, {}, {}, dt, pose);
    const double seconds = dt < 0.002 ? 12.0 : 20.0;
    const auto tr = run(w, seconds);
    // Successive extremes of z - z_eq shrink (a limit cycle would keep them), and the tail
    // is still: after 15 s the hull is within 0.5 mm of equilibrium and at rest.
    std::vector<double> peaks;
    for (size_t i = 1; i + 1 < tr.size(); ++i) {
      const double a = tr[i - 1].p_NR_N.z(), b = tr[i].p_NR_N.z(), c = tr[i + 1].p_NR_N.z();
      if ((b > a && b >= c) || (b < a && b <= c)) peaks.push_back(std::abs(b - hs.z_ref));
    }
    ASSERT_GE(peaks.size(), 3u) << "dt " << dt;
    for (size_t i = 1; i < std::min<size_t>(peaks.size(), 6); ++i) {
      EXPECT_LT(peaks[i], peaks[i - 1]) << "dt " << dt << " extreme " << i;
    }
    const ReferenceState r = w.reference();
    EXPECT_NEAR(r.p_NR_N.z(), hs.z_ref, 5e-4) << "dt " << dt;
    EXPECT_LT(std::abs(r.v_NR_B.z()), 1e-3) << "dt " << dt;
    EXPECT_TRUE(w.finite());
  }
}

TEST_P(BothVessels, StraightLineSpeedMatchesResistance) {
  const hydro::VesselParams& v = vessel(GetParam());
  const auto& hc = v.hull_coefficients;
  PhysicsWorld w(v, {}, {}, 0.01, InitialPose{});
  std::vector<double> cmd(v.thrusters.size(), 0.0);
  cmd[0] = cmd[1] = 60.0;
  w.set_thruster_commands(cmd);
  // 30 s: more than 10 surge time constants (m11 / (dR/du): 2.3 s V2500, 0.8 s Otter). Not
  // longer: Fossen's Otter with the Munk moment (otter.py 2024-03) is directionally unstable
  // above about 1.0 m/s at our CG (1.4 m/s at otter.py's: Clarke's linear criterion
  // Y_v N_r < ((m + A11) U - Y_r)((A22 - A11) U - N_v)), so round-off asymmetry grows, e^0.6t
  // here: 1e-11 rad/s at 25 s, 0.1 rad/s at 75 s, where it settles into a turn.
  run(w, 30.0);
  const hydro::HullModel& hull = w.hull();
  const double X = 2.0 * 60.0 * v.thrusters[0].direction_B.x();
  // Steady speed of the resistance model: R(u) = X (bisection).
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double u = 0.5 * (lo + hi);
    const double R = hull.calm_water_resistance(u) + hc.extra_linear_damping.x() * u +
                     hc.extra_quadratic_damping.x() * u * u;
    (R > X ? hi : lo) = u;
  }
  const ReferenceState r = w.reference();
  std::cout << v.name << ": speed " << r.v_NR_B.x() << " m/s, resistance model " << lo
            << " m/s; pitch " << r.rpy.y() << " rad, wetted " << w.hull_diagnostics().wetted_surface
            << " m^2, resistance " << w.hull_diagnostics().resistance << " N, z " << r.p_NR_N.z()
            << " m, w_B " << r.v_NR_B.z() << "\n";
  // 3 %: the 6-DOF hull trims and sinks slightly under the thrust moment (thrusters below
  // the CG), which changes the wetted surface by a fraction of a percent.
  EXPECT_NEAR(r.v_NR_B.x() / lo, 1.0, 0.03);
  EXPECT_NEAR(r.v_NR_B.y(), 0.0, 1e-6);
  EXPECT_NEAR(r.w_NB_B.z(), 0.0, 1e-6);
}

// Thrust programs for the verification manoeuvres (open loop, the same sequence to both
// models). Zig-zag: a forward thrust with the differential switched every 10 s; spin:
// stern thrusters in opposite directions.
std::vector<double> zigzag(const hydro::VesselParams& v, double t) {
  std::vector<double> c(v.thrusters.size(), 0.0);
  const double base = 0.5 * v.thrusters[0].max_thrust, d = 0.3 * v.thrusters[0].max_thrust;
  double diff = 0.0;
  if (t >= 5.0) diff = (static_cast<int>((t - 5.0) / 10.0) % 2 == 0) ? d : -d;
  c[0] = base + diff;
  c[1] = base - diff;
  return c;
}
std::vector<double> spin(const hydro::VesselParams& v, double t) {
  std::vector<double> c(v.thrusters.size(), 0.0);
  const double T = 0.6 * std::min(v.thrusters[0].max_thrust, -v.thrusters[0].min_thrust);
  const double s = t < 30.0 ? 1.0 : -1.0;
  c[0] = s * T;
  c[1] = -s * T;
  return c;
}

struct Verification {
  double rms = 0.0, max_err = 0.0, distance = 0.0, heading_rms_deg = 0.0;
};

Verification verify(
    const hydro::VesselParams& v,
    const std::function<std::vector<double>(const hydro::VesselParams&, double)>& program,
    double seconds, double dt) {
  PhysicsWorld w(v, {}, {}, dt, InitialPose{});
  hydro::ManeuveringModel3Dof m(v);
  const hydro::BodyState b0 = w.body();
  m.reset(hydro::PlanarState{b0.p_NC_N.x(), b0.p_NC_N.y(), 0.0, 0.0, 0.0, 0.0});
  Verification out;
  double se = 0.0, sh = 0.0;
  Eigen::Vector2d prev = m.reference_point_N();
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) {
    const std::vector<double> c = program(v, i * dt);
    w.set_thruster_commands(c);
    m.set_thruster_commands(c);
    w.step();
    m.step(dt);
    const ReferenceState r = w.reference();
    const Eigen::Vector2d p3 = m.reference_point_N();
    const double e = (r.p_NR_N.head<2>() - p3).norm();
    se += e * e;
    out.max_err = std::max(out.max_err, e);
    out.distance += (p3 - prev).norm();
    prev = p3;
    const double dpsi = std::remainder(r.rpy.z() - m.state().psi, 2.0 * kPi);
    sh += dpsi * dpsi;
    // Both models are fed the very same thrust history.
    EXPECT_EQ(w.thrusters().thrust(0), m.thrusters().thrust(0));
  }
  out.rms = std::sqrt(se / n);
  out.heading_rms_deg = std::sqrt(sh / n) * 180.0 / kPi;
  return out;
}

// Tolerance (the required one, not widened): RMS position error <= 10 % of the distance travelled.
// The 3-DOF model is a reduced model of the same hull, so the two differ by physics the 3-DOF
// leaves out or approximates: heel, trim and sinkage change the wetted sections (the heel in a
// turn at 2 m/s is a few degrees); the 3-DOF cross-flow uses a linear draft profile instead of
// the sections' drafts, and its surge damping is a two-term fit (<= 2.6 %); Bullet integrates
// with semi-implicit Euler at dt = 0.01 s against RK4. Each is a few percent of the forces;
// integrated over a minute of manoeuvring they move the tracks apart by a few percent of the
// distance, as in the paper's own verification figure.
void expect_verified(const hydro::VesselParams& v,
                     std::vector<double> (*program)(const hydro::VesselParams&, double),
                     const char* name) {
  const Verification r = verify(v, program, 60.0, 0.01);
  std::cout << v.name << " " << name << ": rms " << r.rms << " m, max " << r.max_err
            << " m, distance " << r.distance << " m, heading rms " << r.heading_rms_deg << " deg\n";
  EXPECT_LE(r.rms, 0.10 * r.distance);
}

TEST_P(BothVessels, CalmWaterVerificationZigZag) {
  expect_verified(vessel(GetParam()), zigzag, "zig-zag");
}

TEST_P(BothVessels, CalmWaterVerificationSpin) {
  expect_verified(vessel(GetParam()), spin, "spin");
}

TEST(VesselPhysics, SameInputsGiveBitwiseIdenticalTrajectories) {
  const hydro::VesselParams& v = vessel("v2500");
  auto once = [&] {
    PhysicsWorld w(v, {}, {}, 0.01, InitialPose{});
    return run(w, 20.0, [&](PhysicsWorld& pw) { pw.set_thruster_commands(zigzag(v, pw.time())); });
  };
  const auto a = once();
  const auto b = once();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::memcmp(a[i].p_NR_N.data(), b[i].p_NR_N.data(), 3 * sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(a[i].v_NR_B.data(), b[i].v_NR_B.data(), 3 * sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(a[i].rpy.data(), b[i].rpy.data(), 3 * sizeof(double)), 0) << i;
  }
}

TEST(VesselPhysics, QuayStopsTheVesselAndCountsOneCollision) {
  const hydro::VesselParams& v = vessel("v2500");
  // A quay face across the course 12 m ahead (land north of x = 12).
  const QuayList quays{{{12.0, -20.0}, {30.0, -20.0}, {30.0, 20.0}, {12.0, 20.0}}};
  PhysicsWorld w(v, {}, quays, 0.01, InitialPose{});
  const std::vector<double> c{60.0, 60.0, 0.0};
  w.set_thruster_commands(c);
  double max_bow = -1e9;
  for (int i = 0; i < 3000; ++i) {
    w.step();
    const ReferenceState r = w.reference();
    max_bow = std::max(max_bow, r.p_NR_N.x() + 0.5 * v.length_oa);
  }
  EXPECT_EQ(w.collisions(), 1);
  EXPECT_LT(max_bow, 12.0 + 0.05);  // stopped at the face (contact margin)
  EXPECT_GT(max_bow, 11.5);
  EXPECT_TRUE(w.finite());
}

TEST(VesselPhysics, BlowUpIsReportedNotPropagated) {
  const hydro::VesselParams& v = vessel("v2500");
  InitialPose pose;
  pose.u = 60.0;  // absurd: above the 50 m/s sanity limit
  PhysicsWorld w(v, {}, {}, 0.01, pose);
  try {
    w.step();
    FAIL() << "expected a PhysicsError";
  } catch (const PhysicsError& e) {
    EXPECT_EQ(e.quantity(), "speed");
    EXPECT_NEAR(e.time(), 0.01, 1e-12);
    EXPECT_NE(std::string(e.what()).find("t = 0.01 s"), std::string::npos) << e.what();
  }
}

// ---- loader errors

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes the V2500 asset with one edit and returns the loader's error message.
std::string load_error(const std::string& name, const std::string& from, const std::string& to) {
  std::string text =
      read_text(std::filesystem::path(USVSIM_SOURCE_DIR) / "assets/vessels/v2500.yaml");
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return {};
  text.replace(at, from.size(), to);
  const std::filesystem::path dir = USVSIM_TEST_TMP;
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  try {
    load_vessel(file);
  } catch (const ConfigError& e) {
    std::string all;
    for (const auto& d : e.diagnostics()) all += d.str() + "\n";
    return all;
  }
  ADD_FAILURE() << name << ": no ConfigError";
  return {};
}

// Writes the V2500 asset with one edit and loads it (throws what load_vessel throws).
void load_error_free(const std::string& name, const std::string& from, const std::string& to) {
  std::string text =
      read_text(std::filesystem::path(USVSIM_SOURCE_DIR) / "assets/vessels/v2500.yaml");
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::filesystem::path file = std::filesystem::path(USVSIM_TEST_TMP) / (name + ".yaml");
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
  (void)load_vessel(file);
}

// Line number of the first occurrence of `needle` in the V2500 asset.
int line_of(const std::string& needle) {
  const std::string text =
      read_text(std::filesystem::path(USVSIM_SOURCE_DIR) / "assets/vessels/v2500.yaml");
  const size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// The asset's consistency: the sections' extent against length_oa, the draft against the mass.
TEST(VesselAsset, SectionsLongerThanLengthOaAreRefused) {
  // Section 0 moved 2.4 km aft: the listing spans more than the vessel's overall length.
  const std::string e = load_error("spread", "- {x: -1.2109375,", "- {x: -2400.0,");
  EXPECT_NE(e.find("spread.yaml:" + std::to_string(line_of("length_oa: 2.5")) + ":"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("length_oa: the hull sections are 2401.29 m long, more than length_oa = 2.5"),
            std::string::npos)
      << e;
}

TEST(VesselAsset, SectionsShorterThanHalfTheLengthOaAreRefused) {
  const std::string e = load_error("long", "length_oa: 2.5 ", "length_oa: 6.0 ");
  EXPECT_NE(e.find("length_oa: the hull sections span 2.5 m, less than half of length_oa = 6"),
            std::string::npos)
      << e;
}

TEST(VesselAsset, DraftThatDoesNotMatchTheMassIsRefused) {
  // At its 0.201 m draft the hull displaces 180 kg, not 90 (which float it at 0.147 m).
  const std::string e = load_error("light", "mass: 180.0", "mass: 90.0");
  EXPECT_NE(e.find("light.yaml:" + std::to_string(line_of("draft: 0.201")) + ":"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("draft: at draft = 0.201 m the hull displaces 18"), std::string::npos) << e;
  EXPECT_NE(e.find("not its mass of 90 kg"), std::string::npos) << e;
  EXPECT_NE(e.find("floats at a draft of 0.1466"), std::string::npos) << e;
  // 5 % off the mass: within the 10 % tolerance.
  EXPECT_NO_THROW(load_error_free("heavier", "mass: 180.0", "mass: 189.0"));
}

TEST(VesselAsset, NegativeMass) {
  const std::string e = load_error("negative_mass", "mass: 180.0", "mass: -180.0");
  EXPECT_NE(e.find("negative_mass.yaml:" + std::to_string(line_of("mass: 180.0")) + ":"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("mass: expected a number > 0 (kg), got -180"), std::string::npos) << e;
}

TEST(VesselAsset, ThrusterOutsideTheHull) {
  const std::string e = load_error("thruster_outside", "position: [-1.1, 0.30, 0.15]",
                                   "position: [-4.0, 0.30, 0.15]");
  EXPECT_NE(
      e.find("thruster_outside.yaml:" + std::to_string(line_of("position: [-1.1, 0.30")) + ":"),
      std::string::npos)
      << e;
  EXPECT_NE(e.find("thrusters[1].position: (-4, 0.3, 0.15) is outside the hull's bounding box"),
            std::string::npos)
      << e;
}

TEST(VesselAsset, OpenSectionPolygon) {
  // Drop the closing vertex of the first section.
  const std::string first = "[0.295886, 0.062994], [0, 0.200979]]}";
  const std::string e = load_error("open_polygon", first, "[0.295886, 0.062994]]}");
  EXPECT_NE(e.find("open_polygon.yaml:" + std::to_string(line_of(first)) + ":"), std::string::npos)
      << e;
  EXPECT_NE(e.find("hull.sections[0].yz: the section polygon does not close"), std::string::npos)
      << e;
}

TEST(VesselAsset, SelfIntersectingSection) {
  // Swap the chine and deck-edge points on the starboard side: the outline crosses itself.
  const std::string first = "[[0, 0.200979], [-0.295886, 0.062994], [-0.352104, -0.299021]";
  const std::string e =
      load_error("bow_tie", first, "[[0, 0.200979], [-0.352104, -0.299021], [-0.295886, 0.062994]");
  EXPECT_NE(e.find("intersects itself"), std::string::npos) << e;
}

TEST(VesselAsset, TooHeavyToFloat) {
  const std::string e = load_error("sinks", "mass: 180.0", "mass: 1500.0");
  EXPECT_NE(e.find("sinks.yaml:" + std::to_string(line_of("mass: 180.0")) + ":"), std::string::npos)
      << e;
  EXPECT_NE(e.find("mass: sinks: needs 1.463 m^3, hull holds"), std::string::npos) << e;
}

TEST(VesselAsset, UnknownKeyAndBadInertia) {
  const std::string e = load_error("unknown", "  cd_heave: 1.0", "  cd_heav: 1.0");
  EXPECT_NE(e.find("unknown key 'hull.cd_heav'"), std::string::npos) << e;
  const std::string i =
      load_error("inertia", "inertia: [22.05, 70.3125, 76.05]", "inertia: [22.05, 10.0, 76.05]");
  EXPECT_NE(i.find("not a physical inertia"), std::string::npos) << i;
}

}  // namespace
}  // namespace usvsim
