// The benchmark's outputs: the summary table it prints, results.csv, summary.csv, stats.csv and
// report.md, from the runs of a BenchReport (bench.cpp plans and runs them).
#include "usvsim/bench.hpp"

#include "usvsim/bench_stats.hpp"
#include "usvsim/telemetry.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace usvsim {

namespace {

std::string fmt(double v, int precision = 6) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

struct Stat {
  double mean = 0.0, min = 0.0, max = 0.0;
  int n = 0;
};

Stat stat_of(const std::vector<double>& v) {
  Stat s;
  if (v.empty()) return s;
  s.n = static_cast<int>(v.size());
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

// Metrics summarised per case x controller, in suite order.
struct Group {
  std::string case_name, controller;
  std::vector<const BenchRun*> runs;
};

std::vector<Group> group_runs(const BenchReport& report) {
  std::vector<Group> groups;
  for (const auto& r : report.runs) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.case_name == r.case_name && g.controller == r.controller_name;
    });
    if (it == groups.end()) {
      groups.push_back({r.case_name, r.controller_name, {}});
      it = groups.end() - 1;
    }
    it->runs.push_back(&r);
  }
  return groups;
}

using MetricFn = double (*)(const BenchRun&);
struct MetricDef {
  const char* name;
  MetricFn fn;
};
const MetricDef kMetrics[] = {
    {"rms_xte_m", [](const BenchRun& r) { return r.result.metrics.rms_xte_m; }},
    {"max_xte_m", [](const BenchRun& r) { return r.result.metrics.max_xte_m; }},
    {"motor_Ah", [](const BenchRun& r) { return r.result.metrics.motor_Ah; }},
    {"completion_time_s", [](const BenchRun& r) { return r.result.metrics.completion_time_s; }},
    {"control_effort_Ns", [](const BenchRun& r) { return r.result.metrics.control_effort_Ns; }},
    {"total_Ah", [](const BenchRun& r) { return r.result.metrics.total_Ah; }},
};

// Mean, min and max over the group's successful runs (n = 0 when every run failed).
Stat group_stat(const Group& g, MetricFn fn) {
  std::vector<double> v;
  for (const auto* r : g.runs) {
    if (!r->result.failed) v.push_back(fn(*r));
  }
  return stat_of(v);
}

const Group* baseline_of(const std::vector<Group>& groups, const Group& g) {
  for (const auto& b : groups) {
    if (b.case_name == g.case_name && b.controller == "pid") return &b;
  }
  return nullptr;
}

std::string change_pct(const Stat& value, const Stat& baseline) {
  if (value.n == 0 || baseline.n == 0 || !(std::abs(baseline.mean) > 0.0)) return "";
  return fmt(100.0 * (value.mean - baseline.mean) / baseline.mean, 4);
}

}  // namespace

std::string bench_summary_table(const BenchReport& report) {
  const auto groups = group_runs(report);
  std::ostringstream os;
  os << std::left << std::setw(15) << "case" << std::setw(10) << "ctrl" << std::right
     << std::setw(6) << "runs" << std::setw(12) << "rms_xte_m" << std::setw(10) << "vs_pid%"
     << std::setw(12) << "max_xte_m" << std::setw(12) << "motor_Ah" << std::setw(10) << "vs_pid%"
     << std::setw(10) << "time_s" << std::setw(8) << "failed"
     << "\n";
  for (const auto& g : groups) {
    const Stat xte = group_stat(g, kMetrics[0].fn), mx = group_stat(g, kMetrics[1].fn);
    const Stat bat = group_stat(g, kMetrics[2].fn), tm = group_stat(g, kMetrics[3].fn);
    const Group* b = baseline_of(groups, g);
    std::string dx, db;
    if (b && b != &g) {
      dx = change_pct(xte, group_stat(*b, kMetrics[0].fn));
      db = change_pct(bat, group_stat(*b, kMetrics[2].fn));
    }
    int failed = 0;
    for (const auto* r : g.runs) failed += r->result.failed ? 1 : 0;
    os << std::left << std::setw(15) << g.case_name << std::setw(10) << g.controller << std::right
       << std::setw(6) << g.runs.size() << std::setw(12) << std::fixed << std::setprecision(3)
       << xte.mean << std::setw(10) << dx << std::setw(12) << mx.mean << std::setw(12)
       << std::setprecision(4) << bat.mean << std::setw(10) << db << std::setw(10)
       << std::setprecision(1) << tm.mean << std::setw(8) << failed << "\n";
    os.unsetf(std::ios::fixed);
  }
  return os.str();
}

namespace {

// The saturation columns: as many as the vessel with the most thrusters has.
size_t thruster_columns(const BenchReport& report) {
  size_t n_thr = 0;
  for (const auto& r : report.runs)
    n_thr = std::max(n_thr, r.result.metrics.saturation_fraction.size());
  return n_thr;
}

// results.csv: one line per run.
void write_results_csv(const BenchOptions& options, const BenchReport& report, size_t n_thr) {
  const auto file = options.out_dir / "results.csv";
  std::ostringstream f;
  f << "case,controller,repetition,seed,rms_xte_m,max_xte_m,motor_Ah,total_Ah,motor_Wh,total_Wh,"
       "completion_time_s,control_effort_Ns";
  for (size_t i = 0; i < n_thr; ++i) f << ",saturation_" << i;
  f << ",collisions,completed,failed,reason,run_dir\n";
  for (const auto& r : report.runs) {
    const auto& m = r.result.metrics;
    f << csv_field(r.case_name) << ',' << csv_field(r.controller_name) << ',' << r.repetition << ','
      << r.seed << ',' << fmt(m.rms_xte_m, 9) << ',' << fmt(m.max_xte_m, 9) << ','
      << fmt(m.motor_Ah, 9) << ',' << fmt(m.total_Ah, 9) << ',' << fmt(m.motor_Wh, 9) << ','
      << fmt(m.total_Wh, 9) << ',' << fmt(m.completion_time_s, 9) << ','
      << fmt(m.control_effort_Ns, 9);
    for (size_t i = 0; i < n_thr; ++i) {
      f << ',' << (i < m.saturation_fraction.size() ? fmt(m.saturation_fraction[i], 9) : "");
    }
    std::string reason = r.result.failure_reason;
    std::replace(reason.begin(), reason.end(), ',', ';');
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    f << ',' << m.collisions << ',' << (r.result.completed ? 1 : 0) << ','
      << (r.result.failed ? 1 : 0) << ',' << csv_field(reason) << ','
      << csv_field(std::filesystem::relative(r.run_dir, options.out_dir).string()) << '\n';
  }
  write_file_checked(file, f.str());
}

// summary.csv: one line per case x controller.
void write_summary_csv(const BenchOptions& options, const std::vector<Group>& groups) {
  const auto file = options.out_dir / "summary.csv";
  std::ostringstream f;
  f << "case,controller,runs,failed";
  for (const auto& md : kMetrics) {
    f << ',' << md.name << "_mean," << md.name << "_min," << md.name << "_max," << md.name
      << "_change_vs_pid_pct";
  }
  f << '\n';
  for (const auto& g : groups) {
    int failed = 0;
    for (const auto* r : g.runs) failed += r->result.failed ? 1 : 0;
    f << csv_field(g.case_name) << ',' << csv_field(g.controller) << ',' << g.runs.size() << ','
      << failed;
    const Group* b = baseline_of(groups, g);
    for (const auto& md : kMetrics) {
      const Stat s = group_stat(g, md.fn);
      f << ',' << fmt(s.mean, 9) << ',' << fmt(s.min, 9) << ',' << fmt(s.max, 9) << ','
        << ((b && b != &g) ? change_pct(s, group_stat(*b, md.fn)) : "");
    }
    f << '\n';
  }
  write_file_checked(file, f.str());
}

// report.md: the title and what the runs were (interrupted, merged, one shard).
void report_md_head(std::ostream& f, const SuiteSpec& suite, const BenchOptions& options,
                    const BenchReport& report) {
  f << "# usvsim benchmark: " << suite.name << (report.interrupted ? " (interrupted)" : "")
    << "\n\n";
  if (report.interrupted) {
    f << "**Interrupted** (SIGINT/SIGTERM): " << report.runs.size() << " of " << report.planned
      << " runs finished; only those are reported.\n\n";
  }
  f << "usvsim " << USVSIM_VERSION << ", suite `" << suite.file.string() << "`, "
    << report.runs.size() << " runs in " << fmt(report.wall_time_s, 4) << " s wall time, "
    << report.failed << " failed.\n\n";
  if (report.merged_shards > 0) {
    f << "Merged from " << report.merged_shards << " shards (`usvsim bench merge`): the wall "
      << "time above is the sum of the shards' wall times; the longest shard took "
      << fmt(report.longest_shard_s, 4) << " s.\n\n";
  } else if (options.shard_count > 1) {
    f << "Shard " << options.shard_index << "/" << options.shard_count
      << " of the suite: only this shard's runs; `usvsim bench merge` combines the shards.\n\n";
  }
}

// report.md: the summary table, one row per case x controller.
void report_md_summary(std::ostream& f, const std::vector<Group>& groups) {
  f << "## Summary (mean over repetitions; change against the PID baseline)\n\n";
  f << "| case | controller | runs | RMS XTE [m] (min–max) | Δ vs PID | max XTE [m] | motor "
       "battery [Ah] (min–max) | Δ vs PID | "
       "completion [s] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : groups) {
    const Stat x = group_stat(g, kMetrics[0].fn), mx = group_stat(g, kMetrics[1].fn);
    const Stat bat = group_stat(g, kMetrics[2].fn), tm = group_stat(g, kMetrics[3].fn);
    const Group* b = baseline_of(groups, g);
    const std::string dx =
        (b && b != &g) ? change_pct(x, group_stat(*b, kMetrics[0].fn)) + " %" : "—";
    const std::string db =
        (b && b != &g) ? change_pct(bat, group_stat(*b, kMetrics[2].fn)) + " %" : "—";
    f << "| " << g.case_name << " | " << g.controller << " | " << g.runs.size() << " | "
      << fmt(x.mean, 4) << " (" << fmt(x.min, 4) << "–" << fmt(x.max, 4) << ") | " << dx << " | "
      << fmt(mx.mean, 4) << " | " << fmt(bat.mean, 4) << " (" << fmt(bat.min, 4) << "–"
      << fmt(bat.max, 4) << ") | " << db << " | " << fmt(tm.mean, 5) << " |\n";
  }
}

// report.md: the figures tools/plot_bench.py draws, and the thruster saturation table.
void report_md_figures_and_saturation(std::ostream& f, const std::vector<Group>& groups,
                                      size_t n_thr) {
  f << "\n## Figures\n\n"
       "![RMS cross-track error](figures/xte.png)\n\n"
       "![Motor battery use](figures/battery.png)\n\n"
       "![Trajectories](figures/trajectories.png)\n\n"
       "![ADRC disturbance estimates z3 (adrc, adrc_model)](figures/z3.png)\n\n"
       "![RMS XTE against motor Ah, one point per run](figures/pareto.png)\n\n"
       "![Paired change against PID, 95 % CI](figures/paired.png)\n\n";
  f << "## Thruster saturation (fraction of path time at a limit, mean; thrusters in the "
       "vessel's order)\n\n| case | controller |";
  for (size_t i = 0; i < n_thr; ++i) f << " thruster " << i << " |";
  f << "\n|---|---|";
  for (size_t i = 0; i < n_thr; ++i) f << "---|";
  f << "\n";
  for (const auto& g : groups) {
    f << "| " << g.case_name << " | " << g.controller << " |";
    for (size_t i = 0; i < n_thr; ++i) {
      std::vector<double> v;
      for (const auto* r : g.runs) {
        if (!r->result.failed && i < r->result.metrics.saturation_fraction.size()) {
          v.push_back(r->result.metrics.saturation_fraction[i]);
        }
      }
      f << ' ' << fmt(stat_of(v).mean, 3) << " |";
    }
    f << "\n";
  }
}

// report.md: the settings (cases, controllers and their tuning notes, repetitions) and the
// failed runs.
void report_md_settings(std::ostream& f, const SuiteSpec& suite, const BenchOptions& options,
                        const BenchReport& report) {
  f << "\n## Settings\n\n";
  for (const auto& c : suite.cases) {
    f << "- case `" << c.name << "`: `" << c.scenario.string() << "`\n";
  }
  for (const auto& c : suite.controllers) {
    f << "- controller `" << c.name << "`: `" << c.file.string() << "`\n";
    // The file's leading comment says which tuning it holds (tools/tune.py writes it).
    std::ifstream in(c.file);
    for (std::string line; std::getline(in, line) && line.rfind('#', 0) == 0;) {
      f << "  > " << line.substr(line.size() > 1 && line[1] == ' ' ? 2 : 1) << "\n";
    }
  }
  f << "- repetitions: " << options.repeats.value_or(suite.repetitions) << ", seeds " << suite.seed
    << "…\n";
  if (report.failed > 0) {
    f << "\n## Failed runs\n\n";
    for (const auto& r : report.runs) {
      if (r.result.failed) {
        f << "- " << r.case_name << "/" << r.controller_name << " rep" << r.repetition << ": "
          << r.result.failure_reason << "\n";
      }
    }
  }
}

}  // namespace

void write_bench_outputs(const SuiteSpec& suite, const BenchOptions& options,
                         const BenchReport& report) {
  std::filesystem::create_directories(options.out_dir);
  const size_t n_thr = thruster_columns(report);
  write_results_csv(options, report, n_thr);
  const auto groups = group_runs(report);
  write_summary_csv(options, groups);
  write_file_checked(options.out_dir / "stats.csv", bench_stats_csv(report));
  std::ostringstream f;
  report_md_head(f, suite, options, report);
  report_md_summary(f, groups);
  f << "\n" << bench_stats_markdown(report);
  report_md_figures_and_saturation(f, groups, n_thr);
  report_md_settings(f, suite, options, report);
  write_file_checked(options.out_dir / "report.md", f.str());
}

// --- Statistics ---

namespace {

// One metric of one case x controller group, with its comparison against the baseline.
struct GroupStats {
  stats::MeanCI ci;
  bool has_baseline = false;
  stats::PairedTest paired;
  double baseline_mean = 0.0;  // baseline's mean over the paired seeds
};

GroupStats group_stats(const std::vector<Group>& groups, const Group& g, const MetricDef& md) {
  GroupStats s;
  std::vector<double> v;
  for (const auto* r : g.runs) {
    if (!r->result.failed) v.push_back(md.fn(*r));
  }
  // One bootstrap stream per group and metric, from their names: the same on every run.
  s.ci = stats::bootstrap_mean_ci(v, stats::fnv1a(g.case_name + "/" + g.controller + "/" + md.name),
                                  10000, 0.95);
  const Group* b = baseline_of(groups, g);
  if (b == nullptr || b == &g) return s;
  s.has_baseline = true;
  // Pairs: the same seed (same sensor noise, gusts and wave realisation), both successful.
  std::vector<double> a, base;
  for (const auto* r : g.runs) {
    if (r->result.failed) continue;
    for (const auto* q : b->runs) {
      if (!q->result.failed && q->seed == r->seed) {
        a.push_back(md.fn(*r));
        base.push_back(md.fn(*q));
        break;
      }
    }
  }
  s.paired = stats::paired_t_test(a, base, 0.95);
  double sum = 0.0;
  for (const double x : base) sum += x;
  s.baseline_mean = base.empty() ? std::nan("") : sum / static_cast<double>(base.size());
  return s;
}

std::string num(double v, int precision = 6) { return std::isfinite(v) ? fmt(v, precision) : ""; }

std::string pct_of(double diff, double base) {
  return std::abs(base) > 0.0 ? num(100.0 * diff / base, 3) : "";
}

std::string p_text(double p) {
  if (!std::isfinite(p)) return "—";
  if (p < 1e-4) return "< 0.0001";
  return fmt(p, 3);
}

}  // namespace

std::string bench_stats_csv(const BenchReport& report) {
  const auto groups = group_runs(report);
  std::ostringstream f;
  f << "case,controller,metric,n,mean,ci95_lo,ci95_hi,baseline,pairs,diff_mean,diff_ci95_lo,"
       "diff_ci95_hi,change_pct,change_ci95_lo_pct,change_ci95_hi_pct,t,p_paired_t,separated\n";
  for (const auto& g : groups) {
    for (const auto& md : kMetrics) {
      const GroupStats s = group_stats(groups, g, md);
      f << csv_field(g.case_name) << ',' << csv_field(g.controller) << ',' << md.name << ','
        << s.ci.n << ',' << num(s.ci.mean, 9) << ',' << num(s.ci.lo, 9) << ',' << num(s.ci.hi, 9);
      if (s.has_baseline) {
        const auto& t = s.paired;
        f << ",pid," << t.n << ',' << num(t.mean_diff, 9) << ',' << num(t.lo, 9) << ','
          << num(t.hi, 9) << ',' << pct_of(t.mean_diff, s.baseline_mean) << ','
          << pct_of(t.lo, s.baseline_mean) << ',' << pct_of(t.hi, s.baseline_mean) << ','
          << num(t.t, 6) << ',' << num(t.p, 6) << ','
          << (std::isfinite(t.p) ? (t.p < 0.05 ? "1" : "0") : "");
      } else {
        f << ",,,,,,,,,,";
      }
      f << '\n';
    }
  }
  return f.str();
}

std::string bench_stats_markdown(const BenchReport& report) {
  const auto groups = group_runs(report);
  const MetricDef* shown[] = {&kMetrics[0], &kMetrics[2]};  // RMS XTE, motor Ah
  const char* label[] = {"RMS XTE", "motor Ah"};
  std::ostringstream f;
  f << "## Statistics (95 % confidence intervals, paired comparison with PID)\n\n"
       "Mean over the successful repetitions with a 95 % percentile-bootstrap interval (10 000 "
       "resamples, seeded by the case, controller and metric names, so every report gives the "
       "same interval). Δ vs PID is the mean *paired* difference over the seeds both "
       "controllers ran (a seed fixes the sensor noise, gusts and wave realisation), in % of "
       "PID's mean over those seeds, with the 95 % Student-t interval of the mean difference "
       "and the two-sided p-value of the paired t-test (PID's mean treated as fixed in the %). "
       "All metrics are in `stats.csv`.\n\n";
  f << "| case | controller | runs | RMS XTE [m] [95 % CI] | Δ XTE vs PID [95 % CI] | p | "
       "motor battery [Ah] [95 % CI] | Δ motor Ah vs PID [95 % CI] | p |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> verdicts;
  for (const auto& g : groups) {
    f << "| " << g.case_name << " | " << g.controller << " | " << g.runs.size() << " |";
    for (int k = 0; k < 2; ++k) {
      const GroupStats s = group_stats(groups, g, *shown[k]);
      f << ' ' << num(s.ci.mean, 4);
      if (std::isfinite(s.ci.lo)) f << " [" << fmt(s.ci.lo, 4) << ", " << fmt(s.ci.hi, 4) << "]";
      f << " |";
      if (!s.has_baseline) {
        f << " — | — |";
        continue;
      }
      const auto& t = s.paired;
      const std::string d = pct_of(t.mean_diff, s.baseline_mean);
      f << ' ' << (d.empty() ? "—" : d + " %");
      if (std::isfinite(t.lo) && !pct_of(t.lo, s.baseline_mean).empty()) {
        f << " [" << pct_of(t.lo, s.baseline_mean) << ", " << pct_of(t.hi, s.baseline_mean) << "]";
      }
      f << " | " << p_text(t.p) << " |";
      std::ostringstream v;
      v << "- " << g.case_name << ", " << g.controller << " vs pid, " << label[k] << ": ";
      if (t.n < 2) {
        v << "**cannot be decided**: " << t.n << " paired repetition(s); a paired test needs at "
          << "least 2.";
      } else if (t.p < 0.05) {
        v << "separated (p " << (t.p < 1e-4 ? "" : "= ") << p_text(t.p) << ", " << t.n
          << " pairs).";
      } else {
        v << "**not separated** (p = " << p_text(t.p) << ", " << t.n << " pairs; the 95 % CI of "
          << "the change contains 0): " << t.n << " repetitions are too few to separate "
          << g.controller << " from pid here";
        if (std::isfinite(t.n_for_power80)) {
          v << "; about " << static_cast<long>(t.n_for_power80)
            << " pairs would give 80 % power at the observed difference.";
        } else {
          v << " (no difference observed).";
        }
      }
      verdicts.push_back(v.str());
    }
    f << "\n";
  }
  if (!verdicts.empty()) {
    f << "\nCan the repetitions separate the controllers (paired t-test, 5 % level)?\n\n";
    for (const auto& v : verdicts) f << v << "\n";
  }
  return f.str();
}

}  // namespace usvsim
