#include "usvsim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace usvsim {

MetricsAccumulator::MetricsAccumulator(size_t n_thrusters)
    : n_(n_thrusters), sat_time_(n_thrusters, 0.0) {}

void MetricsAccumulator::add(double dt, double xte, bool on_path, std::span<const double> thrust_N,
                             std::span<const bool> saturated) {
  total_time_ += dt;
  if (on_path) {
    sum_xte2_dt_ += xte * xte * dt;
    path_time_ += dt;
    max_xte_ = std::max(max_xte_, std::abs(xte));
  }
  const size_t n = std::min({n_, thrust_N.size(), saturated.size()});
  for (size_t i = 0; i < n; ++i) {
    effort_ += std::abs(thrust_N[i]) * dt;
    if (saturated[i]) sat_time_[i] += dt;
  }
}

RunMetrics MetricsAccumulator::result(double completion_time_s, int collisions, bool completed,
                                      const hydro::ChargeUsed& used) const {
  RunMetrics m;
  // No step on the path: no XTE sample, so no XTE (not a perfect 0).
  m.rms_xte_m = path_time_ > 0.0 ? std::sqrt(sum_xte2_dt_ / path_time_) : kNoData;
  m.max_xte_m = path_time_ > 0.0 ? max_xte_ : kNoData;
  m.motor_Ah = used.motor_Ah;
  m.total_Ah = used.total_Ah;
  m.motor_Wh = used.motor_Wh;
  m.total_Wh = used.total_Wh;
  m.completion_time_s = completion_time_s;
  m.control_effort_Ns = effort_;
  m.path_time_s = path_time_;
  m.saturation_fraction.resize(n_);
  for (size_t i = 0; i < n_; ++i) {
    m.saturation_fraction[i] = path_time_ > 0.0
                                   ? sat_time_[i] / path_time_
                                   : (total_time_ > 0.0 ? sat_time_[i] / total_time_ : 0.0);
  }
  m.collisions = collisions;
  m.completed = completed;
  return m;
}

}  // namespace usvsim
