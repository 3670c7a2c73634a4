// Run metrics of the paper's experiment: RMS and max cross-track error over the
// trajectory from the start to the end of the path, battery use (motor and total charge and
// energy, as the thruster bank integrated them: hydro::ChargeUsed), completion time, fraction of
// time each thruster is saturated, control effort, collisions. Accumulated sample by sample; no
// allocation after construction.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "usvsim/hydro/thruster.hpp"

namespace usvsim {

struct RunMetrics {
  double rms_xte_m = 0.0;
  double max_xte_m = 0.0;                   // max |xte|
  double motor_Ah = 0.0;                    // motor currents only: what controllers differ in
  double total_Ah = 0.0;                    // motors + hotel load: what the battery delivered
  double completion_time_s = 0.0;           // time at the end of the path (or the run's end)
  double control_effort_Ns = 0.0;           // integral of the sum of |thrust| over time
  double motor_Wh = 0.0;                    // the motors' electrical energy
  double total_Wh = 0.0;                    // motors + hotel load
  double path_time_s = 0.0;                 // time over which the XTE was accumulated
  std::vector<double> saturation_fraction;  // per thruster, of the accumulated time
  int collisions = 0;
  bool completed = false;
};

// The scalar metrics by name, in the order summary.json lists them: the one table behind
// summary.json (write_summary_json) and the Python module's result rows (python/src/module.cpp).
// f(name, value) for each; saturation_fraction (per thruster) and collisions (an integer)
// follow them in both.
template <class F>
void for_each_scalar_metric(const RunMetrics& m, F&& f) {
  f("motor_Ah", m.motor_Ah);
  f("total_Ah", m.total_Ah);
  f("motor_Wh", m.motor_Wh);
  f("total_Wh", m.total_Wh);
  f("rms_xte_m", m.rms_xte_m);
  f("max_xte_m", m.max_xte_m);
  f("completion_time_s", m.completion_time_s);
  f("control_effort_Ns", m.control_effort_Ns);
}

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(size_t n_thrusters);
  // One physics step of length dt. `on_path`: the vessel is between the path start and
  // its end, so the XTE sample counts. Spans have one entry per thruster.
  void add(double dt, double xte, bool on_path, std::span<const double> thrust_N,
           std::span<const bool> saturated);
  // `used`: the thruster bank's battery integral over the same steps.
  [[nodiscard]] RunMetrics result(double completion_time_s, int collisions, bool completed,
                                  const hydro::ChargeUsed& used) const;

 private:
  size_t n_;
  double sum_xte2_dt_ = 0.0, path_time_ = 0.0, max_xte_ = 0.0;
  double effort_ = 0.0, total_time_ = 0.0;
  std::vector<double> sat_time_;
};

}  // namespace usvsim
