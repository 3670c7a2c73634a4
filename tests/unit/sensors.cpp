// Sensor model: noise stream and the optional wave filter (notch) on the measured velocities.
#include "usvsim/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include "usvsim/hydro/units.hpp"

namespace usvsim {
namespace {

using usvsim::hydro::kPi;

// Steady-state amplitude of the filter's response to sin(w t), sampled at period T: run 400
// notch periods (the slowest pole, at -w_n, has decayed by e^-2500), then take the largest
// |y| over the last 4 input periods, sampled finely enough that the peak error is below 1e-4.
double steady_gain(Biquad f, double w, double T) {
  const double period = 2.0 * kPi / w;
  const long n_settle = std::lround(400.0 * 2.0 * kPi / (0.8 * T)) + std::lround(10.0 * period / T);
  const long n_meas = std::lround(4.0 * period / T);
  double peak = 0.0;
  for (long i = 0; i < n_settle + n_meas; ++i) {
    const double y = f.step(std::sin(w * static_cast<double>(i) * T));
    if (i >= n_settle) peak = std::max(peak, std::abs(y));
  }
  return peak;
}

// Fossen's notch n(s) = (s^2 + 2 zeta w_n s + w_n^2) / (s + w_n)^2 at s = j w.
double analog_gain(double w, double w_n, double zeta) {
  const std::complex<double> s(0.0, w);
  return std::abs((s * s + 2.0 * zeta * w_n * s + w_n * w_n) / ((s + w_n) * (s + w_n)));
}

TEST(WaveFilter, NotchGainIsZetaAtTheNotchAndOneFarFromIt) {
  const double w_n = 0.79, zeta = 0.1, T = 0.05;
  const Biquad f = Biquad::notch(w_n, zeta, T);
  // Prewarped bilinear transform: exactly zeta at w_n; the sampled sine's peak is within
  // 1 - cos(w T / 2) ~ 2e-4 of the amplitude, so 1e-3.
  EXPECT_NEAR(steady_gain(f, w_n, T), zeta, 1e-3);
  // Elsewhere the discrete filter equals n(s) at the warped frequency K tan(w T / 2).
  const double K = w_n / std::tan(0.5 * w_n * T);
  for (double w : {0.1, 0.3, 0.5, 1.2, 2.0, 5.0}) {
    const double expected = analog_gain(K * std::tan(0.5 * w * T), w_n, zeta);
    EXPECT_NEAR(steady_gain(f, w, T), expected, 2e-3) << "w = " << w;
  }
  // Low and high frequencies pass: |n(j w)| = 0.9951 at 0.05 w_n and 0.9804 at 10 w_n (the
  // notch's skirts: |n| ~ 1 - 2 (1 - zeta^2) x^2 with x = w / w_n, resp. w_n / w).
  EXPECT_NEAR(steady_gain(f, 0.05 * w_n, T), 0.9951, 2e-3);
  EXPECT_NEAR(steady_gain(f, 10.0 * w_n, T), 0.9804, 5e-3);  // warping: K tan(wT/2) ~ 1.003 w
}

TEST(WaveFilter, ConstantInputPassesUnchangedFromTheFirstSample) {
  Biquad f = Biquad::notch(0.79, 0.1, 0.05);
  for (int i = 0; i < 1000; ++i) EXPECT_NEAR(f.step(1.4), 1.4, 1e-12);  // DC gain 1, at rest
}

TEST(WaveFilter, RejectsBadParameters) {
  EXPECT_THROW((void)Biquad::notch(0.0, 0.1, 0.05), std::invalid_argument);
  EXPECT_THROW((void)Biquad::notch(0.8, -0.1, 0.05), std::invalid_argument);
  EXPECT_THROW((void)Biquad::notch(70.0, 0.1, 0.05), std::invalid_argument);  // above Nyquist
  EXPECT_THROW((void)Biquad::notch(0.8, 0.1, 0.0), std::invalid_argument);
}

TEST(SensorModel, WaveFilterOffGivesTruthPlusWhiteNoise) {
  SensorSpec spec;  // default: filter off
  SensorModel a(spec, 42, 0.05);
  hydro::Rng rng(42);
  PlanarState truth{10.0, -5.0, 0.3, 1.4, 0.2, 0.01};
  for (int i = 0; i < 100; ++i) {
    const PlanarState m = a.measure(truth);
    const double nx = rng.normal(), ny = rng.normal(), npsi = rng.normal();
    const double nu = rng.normal(), nv = rng.normal(), nr = rng.normal();
    EXPECT_DOUBLE_EQ(m.x_N, truth.x_N + spec.position_sigma * nx);
    EXPECT_DOUBLE_EQ(m.y_N, truth.y_N + spec.position_sigma * ny);
    (void)npsi;
    EXPECT_DOUBLE_EQ(m.u, truth.u + spec.velocity_sigma * nu);
    EXPECT_DOUBLE_EQ(m.v, truth.v + spec.velocity_sigma * nv);
    EXPECT_DOUBLE_EQ(m.r, truth.r + spec.yaw_rate_sigma * nr);
  }
}

TEST(SensorModel, WaveFilterNotchesTheVelocitiesOnly) {
  SensorSpec spec;
  spec.position_sigma = spec.heading_sigma_deg = spec.velocity_sigma = spec.yaw_rate_sigma = 0.0;
  spec.wave_filter_omega = 0.79;
  spec.wave_filter_zeta = 0.1;
  const double T = 0.05;
  SensorModel s(spec, 1, T);
  // Surge and sway over ground = 1.4 m/s and 0 plus an orbital swing of 0.6 m/s at w_p.
  double peak_u = 0.0, peak_v = 0.0;
  const long n = std::lround(600.0 / T);
  for (long i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * T;
    const double orb = 0.6 * std::sin(0.79 * t);
    const PlanarState m = s.measure({3.0 + orb, 1.0, 0.5, 1.4 + orb, orb, 0.02});
    EXPECT_DOUBLE_EQ(m.x_N, 3.0 + orb);  // position, heading and rate untouched
    EXPECT_DOUBLE_EQ(m.psi, 0.5);
    EXPECT_DOUBLE_EQ(m.r, 0.02);
    if (t > 400.0) {
      peak_u = std::max(peak_u, std::abs(m.u - 1.4));
      peak_v = std::max(peak_v, std::abs(m.v));
    }
  }
  EXPECT_NEAR(peak_u, 0.1 * 0.6, 2e-3);  // the swing at the notch is cut to zeta
  EXPECT_NEAR(peak_v, 0.1 * 0.6, 2e-3);
}

}  // namespace
}  // namespace usvsim
