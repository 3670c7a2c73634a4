// Sensors: the controller sees measured pose and velocity (GNSS/IMU fusion), never the
// true state. White Gaussian noise drawn from the scenario's `sensors` stream at the
// controller period (paper: position accuracy about +-0.01 m).
//
// Optional wave filter (sensors.wave_filter_omega > 0; off by default): the measured body
// velocities u and v over ground pass a notch filter before guidance and the controller see
// them, the wave filtering of marine control systems (Fossen 2021, "Handbook of Marine Craft
// Hydrodynamics and Motion Control", 2nd ed., ch. 11, the notch filter
//   n(s) = (s^2 + 2 zeta w_n s + w_n^2) / (s + w_n)^2,
// gain zeta at w_n, 1 at low and high frequency), discretised by the bilinear transform with
// frequency prewarping at w_n. Rationale (docs/studies/waves_diagnosis.md): in sea state 4 the
// vessel's velocity over ground swings +-0.5-1 m/s at the wave frequency with the orbital motion,
// which the course-over-ground guidance and the surge loop would otherwise chase.
#pragma once

#include <cstdint>

#include "usvsim/hydro/rng.hpp"
#include "usvsim/scenario.hpp"

namespace usvsim {

struct PlanarState {
  double x_N = 0.0, y_N = 0.0;  // m
  double psi = 0.0;             // rad
  double u = 0.0, v = 0.0;      // m/s, body surge and sway
  double r = 0.0;               // rad/s
};

// Second-order section y = (b0 x + b1 x1 + b2 x2 - a1 y1 - a2 y2), starting at rest on its
// first input (so that a filter switched on mid-run does not ring).
class Biquad {
 public:
  Biquad() = default;
  // Fossen's notch n(s) above at w_n (rad/s) with depth zeta, sample period T (s).
  static Biquad notch(double w_n, double zeta, double T);
  double step(double x);

 private:
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
  bool started_ = false;
};

class SensorModel {
 public:
  // period: s (> 0), the interval between measure() calls (the controller period).
  SensorModel(const SensorSpec& spec, uint64_t sensor_stream_seed, double period);
  // One measurement of the true state (advances the noise stream by a fixed number of
  // draws whatever the sigmas, so changing one sigma does not shift the others), then the
  // wave filter on u and v when it is on.
  PlanarState measure(const PlanarState& truth);

 private:
  SensorSpec spec_;
  hydro::Rng rng_;
  bool wave_filter_ = false;
  Biquad filter_u_, filter_v_;
};

}  // namespace usvsim
