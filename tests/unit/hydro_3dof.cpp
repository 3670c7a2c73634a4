// 3-DOF reference model: closed-form steady states (surge speed under constant thrust, turn
// rate under differential thrust), drift with a current, the thruster lag feeding it, and
// RK4's fourth-order convergence; Fossen's Otter against otter.py's own equations.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "usvsim/hydro/maneuvering3dof.hpp"

namespace usvsim::hydro {
namespace {

VesselParams planar_vessel() {
  VesselParams p;
  p.name = "planar";
  p.mass = 180.0;
  p.r_cg_B = Eigen::Vector3d(-0.2, 0.0, 0.0);
  p.inertia_cg_B = Eigen::Vector3d(22.0, 70.0, 76.0).asDiagonal();
  ManeuveringParams& m = p.maneuvering;
  m.m11 = 204.0;
  m.m22 = 290.0;
  m.m33 = 126.0;
  m.X_u = -5.0;
  m.X_uu = -21.8;
  m.Y_v = -40.0;
  m.Y_vv = -150.0;
  m.N_r = -30.0;
  m.N_rr = -90.0;
  // Two straight stern thrusters at y = -+0.3 (no toe-in, so differential thrust is a pure
  // yaw moment) and a bow thruster.
  for (double y : {-0.3, 0.3}) {
    ThrusterParams t;
    t.name = y < 0 ? "stern_left" : "stern_right";
    t.position_B = Eigen::Vector3d(-1.1, y, 0.1);
    t.direction_B = Eigen::Vector3d::UnitX();
    t.max_thrust = 100.0;
    t.min_thrust = -60.0;
    t.tau = 0.5;
    t.diameter = 0.12;
    t.efficiency = 0.35;
    p.thrusters.push_back(t);
  }
  ThrusterParams b;
  b.name = "bow";
  b.position_B = Eigen::Vector3d(0.95, 0.0, 0.05);
  b.direction_B = Eigen::Vector3d::UnitY();
  b.max_thrust = 25.0;
  b.min_thrust = -25.0;
  b.tau = 0.25;
  b.diameter = 0.07;
  b.efficiency = 0.3;
  p.thrusters.push_back(b);
  return p;
}

// Positive root of a x^2 + b x = c (a, b >= 0, c > 0).
double steady(double a, double b, double c) {
  return (-b + std::sqrt(b * b + 4 * a * c)) / (2 * a);
}

TEST(Maneuvering3Dof, SteadySurgeSpeedUnderConstantThrust) {
  const VesselParams p = planar_vessel();
  ManeuveringModel3Dof m(p);
  m.reset({});
  const std::vector<double> c{60.0, 60.0, 0.0};
  m.set_thruster_commands(c);
  for (int i = 0; i < 20000; ++i) m.step(0.01);  // 200 s >> M / (dX/du)
  // X + X_u u + X_uu u^2 = 0 with X = 120 N.
  const double u = steady(21.8, 5.0, 120.0);
  EXPECT_NEAR(m.state().u, u, 1e-9);
  EXPECT_NEAR(m.state().v, 0.0, 1e-12);
  EXPECT_NEAR(m.state().r, 0.0, 1e-12);
  EXPECT_NEAR(m.state().psi, 0.0, 1e-12);
  EXPECT_NEAR(m.thrusters().thrust(0), 60.0, 1e-9);
}

TEST(Maneuvering3Dof, SteadyTurnRateUnderDifferentialThrust) {
  const VesselParams p = planar_vessel();
  ManeuveringModel3Dof m(p);
  m.reset({});
  // Port forward, starboard reverse, equal magnitude: zero surge and sway force, yaw moment
  // N = 2 * 0.3 * 40 = 24 N m. With u = v = 0 the Coriolis terms vanish, so the steady rate
  // solves N + N_r r + N_rr |r| r = 0.
  const std::vector<double> c{40.0, -40.0, 0.0};
  m.set_thruster_commands(c);
  for (int i = 0; i < 10000; ++i) m.step(0.01);
  const double r = steady(90.0, 30.0, 24.0);
  EXPECT_NEAR(m.state().r, r, 1e-9);
  EXPECT_NEAR(m.state().u, 0.0, 1e-12);
  EXPECT_NEAR(m.state().v, 0.0, 1e-12);
  // The CG stays put; the reference point circles it at |r_cg| = 0.2 m.
  EXPECT_NEAR(std::hypot(m.state().x, m.state().y), 0.0, 1e-9);
  const Eigen::Vector2d pr = m.reference_point_N();
  EXPECT_NEAR(pr.norm(), 0.2, 1e-9);
}

TEST(Maneuvering3Dof, SteadyTurnWithSurgeLinearModel) {
  // A linear model (no quadratic terms) under constant surge force and yaw moment reaches a
  // steady turn that solves the algebraic equations
  //   X_u u + m22 v r = -X,   Y_v v - m11 u r = -Y,   N_r r + (m11 - m22) u v ... (see below)
  // Here we check the simulated steady state satisfies M nu_dot = 0, i.e. the force balance
  //   X + X_u u + (m + A22) v r = 0
  //   Y + Y_v v - (m + A11) u r = 0
  //   N + N_r r - (A22 - A11) u v = 0
  // (Fossen's C_RB + C_A at the CG), to solver precision.
  VesselParams p = planar_vessel();
  ManeuveringParams& mp = p.maneuvering;
  mp.X_uu = mp.Y_vv = mp.N_rr = 0.0;
  mp.X_u = -40.0;
  mp.Y_v = -200.0;
  mp.N_r = -60.0;
  ManeuveringModel3Dof m(p);
  m.reset({});
  const Eigen::Vector3d tau(80.0, 0.0, 10.0);
  for (int i = 0; i < 30000; ++i) m.step_with_tau(0.01, tau);
  const PlanarState& s = m.state();
  const double A11 = mp.m11 - p.mass, A22 = mp.m22 - p.mass;
  EXPECT_NEAR(tau.x() + mp.X_u * s.u + mp.m22 * s.v * s.r, 0.0, 1e-8);
  EXPECT_NEAR(tau.y() + mp.Y_v * s.v - mp.m11 * s.u * s.r, 0.0, 1e-8);
  EXPECT_NEAR(tau.z() + mp.N_r * s.r - (A22 - A11) * s.u * s.v, 0.0, 1e-8);
  EXPECT_GT(s.r, 0.05);  // it really turns
}

TEST(Maneuvering3Dof, DriftsWithTheCurrent) {
  // No thrust: the vessel ends up moving with the water (relative velocity -> 0), whatever its
  // heading: the current acts only through the relative velocity.
  const VesselParams p = planar_vessel();
  ManeuveringModel3Dof m(p);
  m.reset(PlanarState{0, 0, 0.7, 0, 0, 0});
  m.set_current_N(Eigen::Vector2d(-0.3, 0.4));
  for (int i = 0; i < 60000; ++i) m.step(0.01);
  const PlanarState& s = m.state();
  const double c = std::cos(s.psi), sn = std::sin(s.psi);
  const Eigen::Vector2d v_N(c * s.u - sn * s.v, sn * s.u + c * s.v);
  EXPECT_NEAR(v_N.x(), -0.3, 2e-3);
  EXPECT_NEAR(v_N.y(), 0.4, 2e-3);
}

TEST(Maneuvering3Dof, Rk4IsFourthOrder) {
  const VesselParams p = planar_vessel();
  const Eigen::Vector3d tau(90.0, 10.0, 8.0);
  auto run = [&](double dt) {
    ManeuveringModel3Dof m(p);
    m.reset(PlanarState{0, 0, 0, 1.0, 0.0, 0.0});
    const int n = static_cast<int>(std::lround(10.0 / dt));
    for (int i = 0; i < n; ++i) m.step_with_tau(dt, tau);
    return Eigen::Vector3d(m.state().x, m.state().y, m.state().psi);
  };
  const Eigen::Vector3d ref = run(0.0025);
  const double e1 = (run(0.04) - ref).norm();
  const double e2 = (run(0.02) - ref).norm();
  // Halving dt divides the error by ~16 (2^4); allow 10..22 for the reference's own error
  // and the non-smooth |.| terms.
  EXPECT_GT(e1 / e2, 10.0);
  EXPECT_LT(e1 / e2, 22.0);
}

// Fossen's Otter with otter.py's own geometry (CG 0.153125 m forward of its origin CO =
// midship), from the numbers of otter.py (PythonVehicleSimulator 61a8f411, 2024-03-11),
// written about the CG as ManeuveringParams takes them: the diagonal added mass and the
// linear damping otter.py applies at CO become, with d = x_CO - x_G,
//   m23 = A22 d, m33 = Izz + A66 + A22 d^2, Y_r = N_v = Yv d, N_r = Nr + Yv d^2,
// and its crossFlowDrag (21 points x = -1.0 ... 1.0 m, dx = 0.1 m, rho 1026) is 21 strips from
// -1.05 to 1.05 m with Cd scaled by 1026 / 1025.
VesselParams fossen_otter() {
  VesselParams p;
  p.name = "otter.py";
  const double m_hull = 55.0, mp = 25.0;
  const Eigen::Vector3d rp(0.05, 0.0, -0.35);
  const Eigen::Vector3d rg = (m_hull * Eigen::Vector3d(0.2, 0.0, -0.2) + mp * rp) / 80.0;
  p.mass = 80.0;
  p.r_cg_B = rg;
  // Ig = m diag(R44^2, R55^2, R66^2) - m S(rg)^2 - mp S(rp)^2: Izz = m (R66^2 + xg^2) + mp xp^2.
  const double izz = m_hull * (0.25 * 0.25 * 4.0 + rg.x() * rg.x()) + mp * rp.x() * rp.x();
  p.inertia_cg_B = Eigen::Vector3d(16.6789, 21.5167, izz).asDiagonal();
  const double A11 = 0.1 * m_hull, A22 = 1.5 * m_hull, A66 = 1.7 * izz;
  const double d = -rg.x();
  const double Yv = -(p.mass + A22) / 1.0;                          // T_sway = 1 s
  const double Nr = -(izz + p.mass * rg.x() * rg.x() + A66) / 1.0;  // T_yaw = 1 s, at CO
  ManeuveringParams& m = p.maneuvering;
  m.m11 = p.mass + A11;
  m.m22 = p.mass + A22;
  m.m23 = A22 * d;
  m.m33 = izz + A66 + A22 * d * d;
  m.X_u = -24.4 * 9.81 / (6.0 * 0.5144);  // Xu from Umax = 6 kn at the bollard thrust
  m.Y_v = Yv;
  m.Y_r = Yv * d;
  m.N_v = Yv * d;
  m.N_r = Nr + Yv * d * d;
  m.N_rr = 10.0 * Nr;  // otter.py: -10 |Nr| |r| r, a pure moment
  m.munk_moment = true;
  const double T = 80.0 / 1025.0 / (2.0 * 0.4 * 0.25 * 2.0);  // draft from Cb_pont = 0.4
  m.cf_cd = 1.0041845 * 1026.0 / 1025.0;  // gnc.Hoerner(0.25, T) = 1.0041845 (B/2T = 0.641)
  m.cf_x_aft = -1.05;
  m.cf_x_fore = 1.05;
  m.cf_draft_aft = m.cf_draft_fore = T;
  m.cf_strips = 21;
  for (double y : {-0.395, 0.395}) {
    ThrusterParams t;
    t.name = y < 0 ? "left" : "right";
    t.position_B = Eigen::Vector3d(-0.95, y, 0.2);
    t.direction_B = Eigen::Vector3d::UnitX();
    t.max_thrust = 0.5 * 24.4 * 9.81;
    t.min_thrust = -0.5 * 13.6 * 9.81;
    t.lag = ThrusterParams::Lag::shaft_speed;
    t.tau = 0.1;  // T_n
    t.k_forward = 0.02216 / 2.0;
    t.k_reverse = 0.01289 / 2.0;
    t.diameter = 0.1;
    t.efficiency = 0.4;
    p.thrusters.push_back(t);
  }
  return p;
}

TEST(Maneuvering3Dof, FossenOtterMatchesOtterPy) {
  // tests/data/otter_py_reference.csv: tools/otter_reference.py on otter.py, the planar subset
  // of its equations with RK4 at 1 ms; program and current as below (the file's first line).
  std::ifstream f(std::string(USVSIM_SOURCE_DIR) + "/tests/data/otter_py_reference.csv");
  ASSERT_TRUE(f.good());
  std::string line;
  std::getline(f, line);  // comment
  std::getline(f, line);  // header
  std::vector<std::array<double, 7>> ref;
  while (std::getline(f, line)) {
    std::array<double, 7> row{};
    std::stringstream ss(line);
    for (double& x : row) {
      std::string cell;
      std::getline(ss, cell, ',');
      x = std::stod(cell);
    }
    ref.push_back(row);
  }
  ASSERT_EQ(ref.size(), 37u);

  const VesselParams p = fossen_otter();
  ManeuveringModel3Dof model(p);
  PlanarState s0;
  s0.x = p.r_cg_B.x();
  model.reset(s0);
  const double beta = 60.0 * std::acos(-1.0) / 180.0;
  model.set_current_N(0.3 * Eigen::Vector2d(std::cos(beta), std::sin(beta)));
  struct Seg {
    double t0, left, right;
  };
  const std::vector<Seg> program{{0.0, 60.0, 60.0},
                                 {8.0, 80.0, 40.0},
                                 {16.0, 40.0, 90.0},
                                 {24.0, -30.0, 30.0},
                                 {30.0, 50.0, 50.0}};
  const double dt = 0.001;
  double max_dp = 0.0, max_dpsi = 0.0, max_dv = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const double t_out = ref[k][0];
    while (model.time() < t_out - 0.5 * dt) {
      const double t = model.time();
      std::vector<double> cmd{program[0].left, program[0].right};
      for (const Seg& sg : program) {
        if (t >= sg.t0 - 1e-9) cmd = {sg.left, sg.right};
      }
      model.set_thruster_commands(cmd);
      model.step(dt);
    }
    const PlanarState& s = model.state();
    const Eigen::Vector2d pco = model.reference_point_N();
    const double v_co = s.v - p.r_cg_B.x() * s.r;  // otter.py's nu is at CO
    max_dp = std::max(max_dp, std::hypot(pco.x() - ref[k][1], pco.y() - ref[k][2]));
    max_dpsi =
        std::max(max_dpsi, std::abs(std::remainder(s.psi - ref[k][3], 2.0 * std::acos(-1.0))));
    max_dv = std::max(
        {max_dv, std::abs(s.u - ref[k][4]), std::abs(v_co - ref[k][5]), std::abs(s.r - ref[k][6])});
  }
  // The vessel covers 51 m in 36 s. Both integrate the same equations with RK4 at 1 ms; the
  // differences left are this model's thrust held at its end-of-step value over each step (a
  // shift of the thrust history by dt/2 = 0.5 ms: about 1 mm at 2 m/s) and otter.py's rounding
  // of its tabulated numbers (Ixx, Iyy here to 4 decimals: they do not enter the planar model).
  // Found when written: 3 mm, 0.011 deg, 0.3 mm/s. Each old-Otter term, put back alone, moves
  // the track by metres (measured: Munk moment off 16.6 m, no sway damping 40 m, a 1 s lag on
  // thrust 3.2 m, the added mass and damping at the CG instead of CO 2.9 m).
  EXPECT_LT(max_dp, 0.01) << "max position error (m)";
  EXPECT_LT(max_dpsi, 1e-3) << "max heading error (rad)";
  EXPECT_LT(max_dv, 2e-3) << "max velocity error (m/s, rad/s)";
}

}  // namespace
}  // namespace usvsim::hydro
