// Thrusters: exact first-order lag (63 % at tau) on thrust or on shaft speed, limits, deadband,
// force and moment about the CG, the battery integral against a hand computation, and the
// momentum-theory power with an advance speed against its closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "usvsim/hydro/thruster.hpp"
#include "usvsim/hydro/units.hpp"

namespace usvsim::hydro {
namespace {

using usvsim::hydro::kPi;

ThrusterParams stern(double y) {
  ThrusterParams t;
  t.name = y < 0 ? "stern_left" : "stern_right";
  t.position_B = Eigen::Vector3d(-1.1, y, 0.15);
  const double a = 10.0 * kPi / 180.0;
  t.direction_B = Eigen::Vector3d(std::cos(a), y < 0 ? std::sin(a) : -std::sin(a), 0.0);
  t.max_thrust = 100.0;
  t.min_thrust = -60.0;
  t.tau = 0.5;
  t.diameter = 0.12;
  t.efficiency = 0.35;
  return t;
}

TEST(Thruster, StepResponseReaches63PercentAtTau) {
  ThrusterBank b({stern(-0.3)}, ElectricalParams{});
  const std::vector<double> c{80.0};
  b.set_commands(c);
  const double dt = 0.01;
  // 50 steps of 0.01 s = tau: T = c (1 - e^-1) exactly (up to rounding), whatever the dt.
  for (int i = 0; i < 50; ++i) b.step(dt);
  EXPECT_NEAR(b.thrust(0), 80.0 * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(b.thrust(0) / 80.0, 0.632, 1e-3);
  // Settling (98 %) at 4 tau = 2 s, the paper's stern settling time.
  for (int i = 0; i < 150; ++i) b.step(dt);
  EXPECT_NEAR(b.thrust(0), 80.0 * (1.0 - std::exp(-4.0)), 1e-11);
  // One huge step is still exact and stable (no overshoot).
  ThrusterBank big({stern(-0.3)}, ElectricalParams{});
  big.set_commands(c);
  big.step(0.5);
  EXPECT_NEAR(big.thrust(0), 80.0 * (1.0 - std::exp(-1.0)), 1e-12);
  big.step(100.0);
  EXPECT_NEAR(big.thrust(0), 80.0, 1e-12);
}

TEST(Thruster, LimitsAndSaturation) {
  ThrusterBank b({stern(-0.3), stern(0.3)}, ElectricalParams{});
  const std::vector<double> c{150.0, -100.0};
  b.set_commands(c);
  for (int i = 0; i < 2000; ++i) b.step(0.01);
  EXPECT_NEAR(b.thrust(0), 100.0, 1e-9);  // forward limit
  EXPECT_NEAR(b.thrust(1), -60.0, 1e-9);  // reverse limit
  EXPECT_TRUE(b.saturated(0));
  EXPECT_TRUE(b.saturated(1));
  EXPECT_EQ(b.limited_command(0), 100.0);
  EXPECT_EQ(b.limited_command(1), -60.0);
  EXPECT_EQ(b.command(0), 150.0);
  const std::vector<double> ok{99.0, -59.0};
  b.set_commands(ok);
  b.step(0.01);
  EXPECT_FALSE(b.saturated(0));
  EXPECT_FALSE(b.saturated(1));
  const std::vector<double> wrong{1.0};
  EXPECT_THROW(b.set_commands(wrong), std::invalid_argument);
  const std::vector<double> nan{std::nan(""), 0.0};
  EXPECT_THROW(b.set_commands(nan), std::invalid_argument);
}

TEST(Thruster, Deadband) {
  ThrusterParams t = stern(-0.3);
  t.deadband = 2.0;
  ThrusterBank b({t}, ElectricalParams{});
  const std::vector<double> small{1.5};
  b.set_commands(small);
  for (int i = 0; i < 500; ++i) b.step(0.01);
  EXPECT_EQ(b.thrust(0), 0.0);
  const std::vector<double> above{2.5};
  b.set_commands(above);
  for (int i = 0; i < 3000; ++i) b.step(0.01);  // 60 tau
  EXPECT_NEAR(b.thrust(0), 2.5, 1e-9);
}

TEST(Thruster, WrenchAboutCg) {
  ThrusterBank b({stern(-0.3), stern(0.3)}, ElectricalParams{});
  const std::vector<double> c{50.0, 50.0};
  b.set_commands(c);
  b.step(1e3);  // converged
  const Eigen::Vector3d cg(-0.2, 0.0, -0.05);
  const Wrench w = b.wrench_about(cg);
  const double a = 10.0 * kPi / 180.0;
  EXPECT_NEAR(w.F_B.x(), 100.0 * std::cos(a), 1e-9);
  EXPECT_NEAR(w.F_B.y(), 0.0, 1e-9);
  EXPECT_NEAR(w.M_B.z(), 0.0, 1e-9);  // symmetric pair
  // Thrust below the CG pitches the bow up: M_y = dz F_x = 0.2 * 100 cos a.
  EXPECT_NEAR(w.M_B.y(), 0.2 * 100.0 * std::cos(a), 1e-9);
  // Differential thrust: port forward, starboard reverse -> positive yaw (bow to starboard),
  // arm y cos a - |dx| sin a per thruster, and a net sway force 2 T sin a to starboard.
  const std::vector<double> d{40.0, -40.0};
  b.set_commands(d);
  b.step(1e3);
  const Wrench wd = b.wrench_about(cg);
  const double arm = 0.3 * std::cos(a) - 0.9 * std::sin(a);
  EXPECT_NEAR(wd.M_B.z(), 2.0 * 40.0 * arm, 1e-9);
  EXPECT_NEAR(wd.F_B.y(), 2.0 * 40.0 * std::sin(a), 1e-9);
}

TEST(Thruster, EnergyIntegralByHand) {
  // Constant thrust: with tau far below dt the lag is done in the first step
  // (exp(-dt/tau) underflows to 0), so every step draws the same current.
  ThrusterParams t = stern(-0.3);
  t.tau = 1e-9;
  ElectricalParams el{24.0, 1.5};
  ThrusterBank b({t}, el, 1025.0);
  const std::vector<double> c{64.0};
  b.set_commands(c);
  const int n = 36000;
  for (int i = 0; i < n; ++i) b.step(0.01);  // 360 s
  // P = |T|^1.5 / (eta sqrt(2 rho A)) = 512 / (0.35 sqrt(2 * 1025 * pi 0.06^2)).
  const double area = kPi * 0.06 * 0.06;
  const double P = 512.0 / (0.35 * std::sqrt(2.0 * 1025.0 * area));
  EXPECT_NEAR(b.power(0), P, 1e-9 * P);
  EXPECT_NEAR(b.current(0), P / 24.0, 1e-9);
  const double ah = (P / 24.0 + 1.5) * 360.0 / 3600.0;  // A * h
  EXPECT_NEAR(b.charge_used().total_Ah, ah, 1e-9 * ah);
  EXPECT_NEAR(b.charge_used().motor_Ah, P / 24.0 * 0.1, 1e-9 * ah);  // the hotel load left out
  EXPECT_NEAR(b.charge_used().total_Wh, (P + 1.5 * 24.0) * 0.1, 1e-9 * P);
  EXPECT_NEAR(b.charge_used().motor_Wh, P * 0.1, 1e-9 * P);
  b.reset();
  EXPECT_EQ(b.charge_used().total_Ah, 0.0);

  // With the lag: the integral is the sum of the end-of-step currents, computed here by hand
  // from T_k = c (1 - exp(-k dt / tau)).
  ThrusterBank lag({stern(-0.3)}, ElectricalParams{24.0, 0.0}, 1025.0);
  lag.set_commands(c);
  double sum = 0.0;
  for (int k = 1; k <= 300; ++k) {
    lag.step(0.01);
    const double T = 64.0 * (1.0 - std::exp(-k * 0.01 / 0.5));
    sum += std::pow(T, 1.5) / (0.35 * std::sqrt(2.0 * 1025.0 * area)) / 24.0 * 0.01 / 3600.0;
  }
  EXPECT_NEAR(lag.charge_used().total_Ah, sum, 1e-12);
  EXPECT_NEAR(lag.charge_used().motor_Ah, sum, 1e-12);  // no hotel load here
}

// Closed form of momentum theory written out independently of the implementation:
// v_i = (-V + sqrt(V^2 + 2 T / (rho A))) / 2, P = T (V + v_i) / eta.
double momentum_power(double T, double V, double D, double eta, double rho = 1025.0) {
  const double A = kPi * D * D / 4.0;
  const double vi = 0.5 * (-V + std::sqrt(V * V + 2.0 * T / (rho * A)));
  return T * (V + vi) / eta;
}

TEST(Thruster, PowerStaticEqualsBollardFormula) {
  ThrusterBank b({stern(-0.3)}, ElectricalParams{});
  const double A = kPi * 0.12 * 0.12 / 4.0;
  for (double T : {1.0, 22.0, 64.0, 100.0}) {
    const double bollard = std::pow(T, 1.5) / (0.35 * std::sqrt(2.0 * 1025.0 * A));
    EXPECT_NEAR(b.power_for_thrust(0, T, 0.0), bollard, 1e-12 * bollard) << T;
    EXPECT_NEAR(b.power_for_thrust(0, -T, 0.0), bollard, 1e-12 * bollard) << T;
  }
  EXPECT_EQ(b.power_for_thrust(0, 0.0, 1.4), 0.0);
}

TEST(Thruster, PowerWithAdvanceSpeedMatchesMomentumTheory) {
  ThrusterBank b({stern(-0.3)}, ElectricalParams{});
  const double A = kPi * 0.12 * 0.12 / 4.0;
  for (double V : {0.1, 0.5, 1.4, 3.0}) {
    for (double T : {5.0, 22.0, 100.0}) {
      const double P = b.power_for_thrust(0, T, V);
      EXPECT_NEAR(P, momentum_power(T, V, 0.12, 0.35), 1e-9 * P) << T << " " << V;
      // Momentum balance of the disc: T = 2 rho A (V + v_i) v_i with v_i = eta P / T - V.
      const double vi = 0.35 * P / T - V;
      EXPECT_NEAR(2.0 * 1025.0 * A * (V + vi) * vi, T, 1e-9 * T);
    }
  }
  // The example of docs/PHYSICS.md: 22 N at 1.4 m/s needs about twice the bollard power
  // (v_i = 0.4996 m/s: P = 22 (1.4 + 0.4996) / 0.35 = 119.4 W against 61.2 W static).
  const double P14 = b.power_for_thrust(0, 22.0, 1.4);
  EXPECT_NEAR(P14, 119.40, 0.01);
  EXPECT_NEAR(P14 / b.power_for_thrust(0, 22.0, 0.0), 1.951, 0.001);
}

TEST(Thruster, PowerAgainstTheInflowTakesTheStaticValue) {
  ThrusterBank b({stern(-0.3)}, ElectricalParams{});
  const double P0 = b.power_for_thrust(0, 22.0, 0.0);
  // Reverse thrust while going ahead (braking) and forward thrust while going astern: V < 0.
  EXPECT_NEAR(b.power_for_thrust(0, -22.0, 1.4), P0, 1e-12 * P0);
  EXPECT_NEAR(b.power_for_thrust(0, 22.0, -0.8), P0, 1e-12 * P0);
  // Reverse thrust while going astern: the disc drives water along its inflow again.
  EXPECT_NEAR(b.power_for_thrust(0, -22.0, -1.0), momentum_power(22.0, 1.0, 0.12, 0.35), 1e-9);
}

TEST(Thruster, AdvanceSpeedFromHullMotionAndWake) {
  ThrusterParams l = stern(-0.3);
  l.wake_fraction = 0.1;
  ThrusterParams bow;
  bow.name = "bow";
  bow.position_B = Eigen::Vector3d(0.95, 0.0, 0.08);
  bow.direction_B = Eigen::Vector3d::UnitY();
  bow.max_thrust = 25.0;
  bow.min_thrust = -25.0;
  bow.tau = 0.25;
  bow.diameter = 0.07;
  bow.efficiency = 0.3;
  ThrusterBank b({l, bow}, ElectricalParams{24.0, 0.0});
  const Eigen::Vector3d cg(-0.1659, 0.0, -0.05);
  const double u = 1.4, v = 0.2, r = 0.1;
  b.set_inflow(cg, Eigen::Vector3d(u, v, 0.0), Eigen::Vector3d(0.0, 0.0, r));
  // Velocity of each thruster point: (u - r (y - y_g), v + r (x - x_g)).
  const Eigen::Vector3d& d = l.direction_B;
  const double ul = u - r * (-0.3), vl = v + r * (-1.1 + 0.1659);
  EXPECT_NEAR(b.advance_speed(0), 0.9 * (d.x() * ul + d.y() * vl), 1e-12);
  EXPECT_NEAR(b.advance_speed(1), v + r * (0.95 + 0.1659), 1e-12);
  const std::vector<double> c{22.0, 10.0};
  b.set_commands(c);
  b.step(0.01);
  EXPECT_NEAR(b.power(0), momentum_power(b.thrust(0), b.advance_speed(0), 0.12, 0.35), 1e-9);
  EXPECT_NEAR(b.power(1), momentum_power(b.thrust(1), b.advance_speed(1), 0.07, 0.3), 1e-9);
  EXPECT_NEAR(b.current(0), b.power(0) / 24.0, 1e-12);
  b.reset();
  EXPECT_EQ(b.advance_speed(0), 0.0);
}

TEST(Thruster, ShaftSpeedLag) {
  // Fossen's otter.py propeller: T = k n|n|, T_n dn/dt = n_c - n.
  ThrusterParams t = stern(-0.3);
  t.lag = ThrusterParams::Lag::shaft_speed;
  t.tau = 0.1;
  t.k_forward = 0.01108;
  t.k_reverse = 0.006445;
  ThrusterBank b({t}, ElectricalParams{});
  std::vector<double> c{50.0};
  b.set_commands(c);
  const double nc = std::sqrt(50.0 / 0.01108);
  for (int k = 1; k <= 50; ++k) {
    b.step(0.01);
    const double n = nc * (1.0 - std::exp(-k * 0.01 / 0.1));
    EXPECT_NEAR(b.shaft_speed(0), n, 1e-9 * nc);
    EXPECT_NEAR(b.thrust(0), 0.01108 * n * n, 1e-9 * 50.0);
  }
  // Thrust at t = tau is (1 - 1/e)^2 = 40 % of the command, not 63 %.
  ThrusterBank b2({t}, ElectricalParams{});
  b2.set_commands(c);
  for (int k = 0; k < 10; ++k) b2.step(0.01);
  EXPECT_NEAR(b2.thrust(0) / 50.0, std::pow(1.0 - std::exp(-1.0), 2), 1e-9);
  // Reverse: through zero shaft speed to n = -sqrt(|c| / k_reverse).
  c[0] = -40.0;
  b.set_commands(c);
  for (int k = 0; k < 300; ++k) b.step(0.01);
  EXPECT_NEAR(b.shaft_speed(0), -std::sqrt(40.0 / 0.006445), 1e-6);
  EXPECT_NEAR(b.thrust(0), -40.0, 1e-6);
  t.k_reverse = 0.0;
  EXPECT_THROW(ThrusterBank({t}, ElectricalParams{}), std::invalid_argument);
}

TEST(Thruster, RejectsBadParameters) {
  ThrusterParams t = stern(-0.3);
  t.min_thrust = 5.0;
  EXPECT_THROW(ThrusterBank({t}, ElectricalParams{}), std::invalid_argument);
  t = stern(-0.3);
  t.tau = 0.0;
  EXPECT_THROW(ThrusterBank({t}, ElectricalParams{}), std::invalid_argument);
  t = stern(-0.3);
  t.direction_B = Eigen::Vector3d(1, 1, 0);
  EXPECT_THROW(ThrusterBank({t}, ElectricalParams{}), std::invalid_argument);
  EXPECT_THROW(ThrusterBank({stern(0.3)}, ElectricalParams{0.0, 0.0}), std::invalid_argument);
  t = stern(-0.3);
  t.wake_fraction = 1.0;
  EXPECT_THROW(ThrusterBank({t}, ElectricalParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace usvsim::hydro
