#include "usvsim/sensors.hpp"

#include <cmath>
#include <stdexcept>

#include "usvsim/hydro/units.hpp"

namespace usvsim {

Biquad Biquad::notch(double w_n, double zeta, double T) {
  if (!(w_n > 0.0) || !(T > 0.0) || !(w_n * T < hydro::kPi) || !(zeta >= 0.0)) {
    throw std::invalid_argument("wave filter: needs w_n > 0, zeta >= 0 and w_n T < pi");
  }
  // Bilinear transform s = K (1 - z^-1) / (1 + z^-1), K = w_n / tan(w_n T / 2) (prewarped:
  // the discrete notch sits exactly at w_n). Numerator s^2 + 2 zeta w s + w^2, denominator
  // s^2 + 2 w s + w^2 = (s + w)^2.
  const double K = w_n / std::tan(0.5 * w_n * T);
  const double K2 = K * K, w2 = w_n * w_n;
  const double d = K2 + 2.0 * w_n * K + w2;
  Biquad f;
  f.b0_ = (K2 + 2.0 * zeta * w_n * K + w2) / d;
  f.b1_ = 2.0 * (w2 - K2) / d;
  f.b2_ = (K2 - 2.0 * zeta * w_n * K + w2) / d;
  f.a1_ = 2.0 * (w2 - K2) / d;
  f.a2_ = (K2 - 2.0 * w_n * K + w2) / d;
  return f;
}

double Biquad::step(double x) {
  if (!started_) {  // at rest on the first input: unit DC gain, so the output is x
    x1_ = x2_ = y1_ = y2_ = x;
    started_ = true;
  }
  const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = x;
  y2_ = y1_;
  y1_ = y;
  return y;
}

SensorModel::SensorModel(const SensorSpec& spec, uint64_t sensor_stream_seed, double period)
    : spec_(spec), rng_(sensor_stream_seed), wave_filter_(spec.wave_filter_omega > 0.0) {
  if (wave_filter_) {
    filter_u_ = Biquad::notch(spec.wave_filter_omega, spec.wave_filter_zeta, period);
    filter_v_ = filter_u_;
  }
}

PlanarState SensorModel::measure(const PlanarState& truth) {
  PlanarState m = truth;
  m.x_N += spec_.position_sigma * rng_.normal();
  m.y_N += spec_.position_sigma * rng_.normal();
  m.psi = std::remainder(truth.psi + spec_.heading_sigma_deg * hydro::kDegToRad * rng_.normal(),
                         2.0 * hydro::kPi);
  m.u += spec_.velocity_sigma * rng_.normal();
  m.v += spec_.velocity_sigma * rng_.normal();
  m.r += spec_.yaw_rate_sigma * rng_.normal();
  if (wave_filter_) {
    m.u = filter_u_.step(m.u);
    m.v = filter_v_.step(m.v);
  }
  return m;
}

}  // namespace usvsim
