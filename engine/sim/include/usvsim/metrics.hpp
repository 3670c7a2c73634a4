// Run metrics of the paper's experiment: RMS and max cross-track error over the
// trajectory from the start to the end of the path, battery use (motor and total charge and
// energy, as the thruster bank integrated them: hydro::ChargeUsed), completion time, fraction of
// time each thruster is saturated, control effort, collisions. Accumulated sample by sample; no
// allocation after construction.
//
// The scalar metrics are declared once, in kRunMetricFields (name, member, unit, doc, where the
// reports show it). summary.json, results.csv, shard.json, the isolated run's result bytes, the
// bench report's metric lists, the console summaries and the Python result keys all iterate that
// table. A new metric: a member and a row here, and its value in MetricsAccumulator::result.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "usvsim/hydro/thruster.hpp"

namespace usvsim {

// A scalar metric without data is NaN: a run whose process died before it could report (its
// metrics are unknown, not zero), XTE of a run that never was on a path. Outputs show it as an
// empty cell (CSV), null (JSON) or "—" (Markdown, terminal); statistics leave it out.
inline constexpr double kNoData = std::numeric_limits<double>::quiet_NaN();
inline bool has_data(double v) { return !std::isnan(v); }

// Each double is a row of kRunMetricFields (its unit and meaning are there).
struct RunMetrics {
  double rms_xte_m = kNoData;
  double max_xte_m = kNoData;
  double motor_Ah = kNoData;
  double total_Ah = kNoData;
  double motor_Wh = kNoData;
  double total_Wh = kNoData;
  double completion_time_s = kNoData;
  double control_effort_Ns = kNoData;
  double path_time_s = kNoData;
  std::vector<double> saturation_fraction;  // per thruster, of the accumulated time
  int collisions = 0;      // contacts with the map's quays (0 when the run reported none)
  bool completed = false;  // the path's end reached
};

// Where the bench report shows a metric. summary.json, shard.json, the result bytes and the
// Python result hold every metric; results.csv and the Python bench rows every one without
// kNotInResults.
enum MetricShown : unsigned {
  kNoTable = 0,             // in no table of the bench report (summary.csv and stats.csv: see
                            // MetricField::stats_column)
  kSummaryTable = 1u << 0,  // a column of the console summary and of report.md's summary
  kVsBaseline = 1u << 1,    // with its change against the baseline controller (and min–max),
                            // and in report.md's statistics table
  kNotInResults = 1u << 2,  // not a column of results.csv (nor of the Python bench rows)
};

struct MetricField {
  std::string_view name;  // key in summary.json, shard.json and Python; results.csv column
  double RunMetrics::*member;
  std::string_view unit;   // SI, as in the name's suffix
  std::string_view label;  // for people: report.md headings
  std::string_view doc;
  unsigned shown;    // MetricShown flags
  int stats_column;  // place among summary.csv's and stats.csv's metrics (1, 2, ...); 0: none
  int decimals;      // digits after the point in the console summary
};

inline constexpr std::array kRunMetricFields{
    MetricField{"rms_xte_m", &RunMetrics::rms_xte_m, "m", "RMS XTE",
                "RMS cross-track error over the path time", kSummaryTable | kVsBaseline, 1, 3},
    MetricField{"max_xte_m", &RunMetrics::max_xte_m, "m", "max XTE",
                "largest |cross-track error| on the path", kSummaryTable, 2, 3},
    MetricField{"motor_Ah", &RunMetrics::motor_Ah, "Ah", "motor battery",
                "charge the motors drew: what controllers differ in", kSummaryTable | kVsBaseline,
                3, 4},
    MetricField{"total_Ah", &RunMetrics::total_Ah, "Ah", "total battery",
                "charge of the motors and the hotel load: what the battery delivered", kNoTable, 6,
                4},
    MetricField{"motor_Wh", &RunMetrics::motor_Wh, "Wh", "motor energy",
                "the motors' electrical energy", kNoTable, 0, 3},
    MetricField{"total_Wh", &RunMetrics::total_Wh, "Wh", "total energy",
                "electrical energy of the motors and the hotel load", kNoTable, 0, 3},
    MetricField{"completion_time_s", &RunMetrics::completion_time_s, "s", "completion",
                "time at the end of the path (or the run's end)", kSummaryTable, 4, 1},
    MetricField{"control_effort_Ns", &RunMetrics::control_effort_Ns, "N s", "control effort",
                "integral over time of the sum of |thrust|", kNoTable, 5, 1},
    MetricField{"path_time_s", &RunMetrics::path_time_s, "s", "path time",
                "time over which the XTE was accumulated", kNotInResults, 0, 1},
};

// The row of a metric by name; nullptr when there is none.
constexpr const MetricField* find_metric(std::string_view name) {
  for (const auto& f : kRunMetricFields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

// The row of a metric; every member has one (checked below).
constexpr const MetricField& metric_field(double RunMetrics::*member) {
  for (const auto& f : kRunMetricFields) {
    if (f.member == member) return f;
  }
  return kRunMetricFields[0];  // unreachable for a member of the table
}

namespace metrics_detail {
constexpr bool table_is_consistent() {
  int columns = 0;
  for (const auto& f : kRunMetricFields) {
    if (f.stats_column > 0) ++columns;
    for (const auto& g : kRunMetricFields) {
      if (&f != &g && (f.name == g.name || f.member == g.member ||
                       (f.stats_column > 0 && f.stats_column == g.stats_column)))
        return false;
    }
  }
  // stats columns are 1..n without a gap
  for (int c = 1; c <= columns; ++c) {
    bool found = false;
    for (const auto& f : kRunMetricFields) found = found || f.stats_column == c;
    if (!found) return false;
  }
  return true;
}
}  // namespace metrics_detail
static_assert(metrics_detail::table_is_consistent(),
              "kRunMetricFields: names, members and stats columns must be unique, columns 1..n");
// f(field, value) for each scalar metric, in table order.
template <class F>
void for_each_metric(const RunMetrics& m, F&& f) {
  for (const auto& field : kRunMetricFields) f(field, m.*field.member);
}

// f(name, value) for each scalar metric, in table order, the name NUL-terminated (the table's
// names are string literals).
template <class F>
void for_each_scalar_metric(const RunMetrics& m, F&& f) {
  for (const auto& field : kRunMetricFields) f(field.name.data(), m.*field.member);
}

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(size_t n_thrusters);
  // One physics step of length dt. `on_path`: the vessel is between the path start and
  // its end, so the XTE sample counts. Spans have one entry per thruster.
  void add(double dt, double xte, bool on_path, std::span<const double> thrust_N,
           std::span<const bool> saturated);
  // `used`: the thruster bank's battery integral over the same steps. The XTE metrics are
  // kNoData when no step was on the path.
  [[nodiscard]] RunMetrics result(double completion_time_s, int collisions, bool completed,
                                  const hydro::ChargeUsed& used) const;

 private:
  size_t n_;
  double sum_xte2_dt_ = 0.0, path_time_ = 0.0, max_xte_ = 0.0;
  double effort_ = 0.0, total_time_ = 0.0;
  std::vector<double> sat_time_;
};

}  // namespace usvsim
