#include "usvsim/hydro/wind.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "checks_internal.hpp"

namespace usvsim::hydro {

using detail::require_nonneg;
using detail::require_positive;

void validate(const WindSpec& spec) {
  check_fields(kWindSpecFields, spec);
  require_positive("WindSpec.air_density", spec.air_density,
                   "air density must be a finite number > 0");
}

WindModel::WindModel(const WindSpec& spec, uint64_t gust_stream_seed)
    : spec_(spec), rng_(gust_stream_seed) {
  validate(spec);
  speed_dir_N_ = detail::flow_direction_N(spec.from_deg);
  gust_ = spec.gust_sigma * rng_.normal();  // stationary start
}

void WindModel::step(double dt) {
  require_positive("WindModel::step dt", dt, "time step must be a finite number > 0 s");
  // Exact discretisation of the first-order Gauss–Markov process (see the header).
  const double phi = std::exp(-dt / spec_.gust_tau);
  const double n = rng_.normal();  // drawn even when gust_sigma = 0: the stream stays aligned
  gust_ = phi * gust_ + spec_.gust_sigma * std::sqrt(1.0 - phi * phi) * n;
}

double WindModel::speed() const {
  const double u = spec_.speed + gust_;
  return u > 0.0 ? u : 0.0;
}

Eigen::Vector3d WindModel::velocity_N() const { return speed() * speed_dir_N_; }

void validate(const WindageParams& p) {
  check_fields(kWindageFields, p);
  require_nonneg("WindageParams.length_oa", p.length_oa, "must be a finite number >= 0 m");
}

Eigen::Matrix<double, 6, 1> wind_wrench_B(const WindageParams& p, double air_density,
                                          const Eigen::Vector3d& v_rel_air_B) {
  Eigen::Matrix<double, 6, 1> tau = Eigen::Matrix<double, 6, 1>::Zero();
  // Vessel velocity relative to the air (Fossen's u_rw, v_rw).
  const double u_rw = -v_rel_air_B.x();
  const double v_rw = -v_rel_air_B.y();
  const double v2 = u_rw * u_rw + v_rw * v_rw;
  if (!(v2 > 0.0)) return tau;
  const double q = 0.5 * air_density * v2;
  const double gamma = -std::atan2(v_rw, u_rw);  // Fossen 2021 §10.1
  const double X = -q * p.cx * std::cos(gamma) * p.frontal_area;
  const double Y = q * p.cy * std::sin(gamma) * p.lateral_area;
  const double N = q * p.cn * std::sin(2.0 * gamma) * p.lateral_area * p.length_oa;
  tau << X, Y, 0.0, -p.z_centroid_B * Y, p.z_centroid_B * X, N;
  return tau;
}

}  // namespace usvsim::hydro
