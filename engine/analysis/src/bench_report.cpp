// The benchmark's outputs: the summary table it prints, results.csv, summary.csv, stats.csv and
// report.md, from the runs of a BenchReport (bench.cpp plans and runs them).
#include "usvsim/bench.hpp"

#include "usvsim/bench_stats.hpp"
#include "usvsim/outside_text.hpp"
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

// A number in a CSV cell: empty when there is no data (NaN).
std::string csv_num(double v, int precision) { return std::isnan(v) ? "" : fmt(v, precision); }

struct Stat {
  double mean = kNoData, min = kNoData, max = kNoData;  // kNoData when n = 0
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
  int failed = 0;
};

std::vector<Group> group_runs(const BenchReport& report) {
  std::vector<Group> groups;
  for (const auto& r : report.runs) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.case_name == r.case_name && g.controller == r.controller_name;
    });
    if (it == groups.end()) {
      groups.push_back({r.case_name, r.controller_name, {}, 0});
      it = groups.end() - 1;
    }
    it->runs.push_back(&r);
    it->failed += r.result.failed ? 1 : 0;
  }
  return groups;
}

// A run's value of a metric as the statistics see it: kNoData for a failed run (its metrics
// stop at the failure) and where the run has no data.
double value_of(const BenchRun& r, const MetricField& md) {
  return r.result.failed ? kNoData : r.result.metrics.*md.member;
}

// The metrics of summary.csv and stats.csv, in their column order.
std::vector<const MetricField*> stats_metrics() {
  std::vector<const MetricField*> v;
  for (const auto& md : kRunMetricFields) {
    if (md.stats_column > 0) v.push_back(&md);
  }
  std::sort(v.begin(), v.end(), [](const MetricField* a, const MetricField* b) {
    return a->stats_column < b->stats_column;
  });
  return v;
}

// Mean, min and max over the group's runs with data (n = 0 when none has: every run failed).
Stat group_stat(const Group& g, const MetricField& md) {
  std::vector<double> v;
  for (const auto* r : g.runs) {
    if (const double x = value_of(*r, md); has_data(x)) v.push_back(x);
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

// Columns of a text table, padded to the widest cell (in characters, so that "—" is one) with
// two spaces between columns: long names never run into the next column.
class TextTable {
 public:
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  // `left`: columns aligned left (the names); the others are aligned right.
  std::string str(size_t left) const {
    std::vector<size_t> w;
    for (const auto& r : rows_) {
      w.resize(std::max(w.size(), r.size()), 0);
      for (size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], chars(r[i]));
    }
    std::string out;
    for (const auto& r : rows_) {
      std::string line;
      for (size_t i = 0; i < r.size(); ++i) {
        const std::string pad(w[i] - chars(r[i]), ' ');
        if (i > 0) line += "  ";
        line += i < left ? r[i] + pad : pad + r[i];
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out += line + "\n";
    }
    return out;
  }

 private:
  static size_t chars(const std::string& s) {
    size_t n = 0;
    for (const char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
    return n;
  }
  std::vector<std::vector<std::string>> rows_;
};

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "—";
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

}  // namespace

std::string bench_summary_table(const BenchReport& report) {
  const auto groups = group_runs(report);
  TextTable t;
  std::vector<std::string> head{"case", "ctrl", "runs"};
  for (const auto& md : kRunMetricFields) {
    if ((md.shown & kSummaryTable) == 0) continue;
    head.emplace_back(md.name);
    if ((md.shown & kVsBaseline) != 0) head.emplace_back("vs_pid%");
  }
  head.emplace_back("failed");
  t.row(head);
  for (const auto& g : groups) {
    const Group* b = baseline_of(groups, g);
    std::vector<std::string> row{g.case_name, g.controller, std::to_string(g.runs.size())};
    for (const auto& md : kRunMetricFields) {
      if ((md.shown & kSummaryTable) == 0) continue;
      const Stat s = group_stat(g, md);
      row.push_back(fixed(s.mean, md.decimals));
      if ((md.shown & kVsBaseline) != 0)
        row.push_back(b && b != &g ? change_pct(s, group_stat(*b, md)) : "");
    }
    row.push_back(std::to_string(g.failed));
    t.row(row);
  }
  return t.str(2);
}

namespace {

// The saturation columns: as many as the vessel with the most thrusters has.
size_t thruster_columns(const BenchReport& report) {
  size_t n_thr = 0;
  for (const auto& r : report.runs)
    n_thr = std::max(n_thr, r.result.metrics.saturation_fraction.size());
  return n_thr;
}

// results.csv: one line per run; a metric without data is an empty cell.
void write_results_csv(const BenchOptions& options, const BenchReport& report, size_t n_thr) {
  const auto file = options.out_dir / "results.csv";
  std::ostringstream f;
  f << "case,controller,repetition,seed";
  for (const auto& md : kRunMetricFields) {
    if ((md.shown & kNotInResults) == 0) f << ',' << md.name;
  }
  for (size_t i = 0; i < n_thr; ++i) f << ",saturation_" << i;
  f << ",collisions,completed,failed,reason,run_dir\n";
  for (const auto& r : report.runs) {
    const auto& m = r.result.metrics;
    f << csv_field(r.case_name) << ',' << csv_field(r.controller_name) << ',' << r.repetition << ','
      << r.seed;
    for (const auto& md : kRunMetricFields) {
      if ((md.shown & kNotInResults) == 0) f << ',' << csv_num(m.*md.member, 9);
    }
    for (size_t i = 0; i < n_thr; ++i) {
      f << ',' << (i < m.saturation_fraction.size() ? csv_num(m.saturation_fraction[i], 9) : "");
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

// summary.csv: one line per case x controller; a metric without data (every run failed) has
// empty cells.
void write_summary_csv(const BenchOptions& options, const std::vector<Group>& groups) {
  const auto file = options.out_dir / "summary.csv";
  const auto metrics = stats_metrics();
  std::ostringstream f;
  f << "case,controller,runs,failed";
  for (const auto* md : metrics) {
    f << ',' << md->name << "_mean," << md->name << "_min," << md->name << "_max," << md->name
      << "_change_vs_pid_pct";
  }
  f << '\n';
  for (const auto& g : groups) {
    f << csv_field(g.case_name) << ',' << csv_field(g.controller) << ',' << g.runs.size() << ','
      << g.failed;
    const Group* b = baseline_of(groups, g);
    for (const auto* md : metrics) {
      const Stat s = group_stat(g, *md);
      f << ',' << csv_num(s.mean, 9) << ',' << csv_num(s.min, 9) << ',' << csv_num(s.max, 9) << ','
        << ((b && b != &g) ? change_pct(s, group_stat(*b, *md)) : "");
    }
    f << '\n';
  }
  write_file_checked(file, f.str());
}

// A Markdown table cell: text from a file, escaped.
std::string md_text(const std::string& s) { return markdown_inline(clean_line(s)); }

// A number in report.md: 4 significant digits, and at least 2 decimals (587.45 s).
std::string md_num(double v) {
  const double mag = std::abs(v) >= 1.0 ? std::floor(std::log10(std::abs(v))) + 1.0 : 0.0;
  return fmt(v, std::max(4, static_cast<int>(mag) + 2));
}

// A mean in report.md: "—" and the failures when no run has the value.
std::string md_mean(const Stat& s, const Group& g) {
  if (s.n > 0) return md_num(s.mean);
  return g.failed > 0 ? "— (" + std::to_string(g.failed) + " failed)" : "—";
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

// report.md: the summary table, one row per case x controller: each kSummaryTable metric's
// mean, with its min–max and change against the baseline when it is kVsBaseline.
void report_md_summary(std::ostream& f, const std::vector<Group>& groups) {
  f << "## Summary (mean over repetitions; change against the PID baseline)\n\n";
  f << "| case | controller | runs |";
  std::string rule = "|---|---|---|";
  for (const auto& md : kRunMetricFields) {
    if ((md.shown & kSummaryTable) == 0) continue;
    const bool vs = (md.shown & kVsBaseline) != 0;
    f << ' ' << md.label << " [" << md.unit << "]" << (vs ? " (min–max) | Δ vs PID |" : " |");
    rule += vs ? "---|---|" : "---|";
  }
  f << "\n" << rule << "\n";
  for (const auto& g : groups) {
    const Group* b = baseline_of(groups, g);
    f << "| " << md_text(g.case_name) << " | " << md_text(g.controller) << " | " << g.runs.size()
      << " |";
    for (const auto& md : kRunMetricFields) {
      if ((md.shown & kSummaryTable) == 0) continue;
      const Stat s = group_stat(g, md);
      f << ' ' << md_mean(s, g);
      if ((md.shown & kVsBaseline) == 0) {
        f << " |";
        continue;
      }
      if (s.n > 0) f << " (" << md_num(s.min) << "–" << md_num(s.max) << ")";
      const std::string d = (b && b != &g) ? change_pct(s, group_stat(*b, md)) : "";
      f << " | " << (d.empty() ? "—" : d + " %") << " |";
    }
    f << "\n";
  }
}

// report.md: the figures tools/report.py draws (when options.figures), and the thruster
// saturation table.
void report_md_figures_and_saturation(std::ostream& f, const BenchOptions& options,
                                      const std::vector<Group>& groups, size_t n_thr) {
  f << "\n## Figures\n\n";
  if (options.figures) {
    f << "![RMS cross-track error](figures/xte.png)\n\n"
         "![Motor battery use](figures/battery.png)\n\n"
         "![Trajectories](figures/trajectories.png)\n\n"
         "![ADRC disturbance estimates z3 (adrc, adrc_model)](figures/z3.png)\n\n"
         "![RMS XTE against motor Ah, one point per run](figures/pareto.png)\n\n"
         "![Paired change against PID, 95 % CI](figures/paired.png)\n\n";
  } else {
    f << "Not drawn. `tools/report.py DIR` draws them from this folder (it needs the runs' "
         "telemetry).\n\n";
  }
  f << "## Thruster saturation (fraction of path time at a limit, mean; thrusters in the "
       "vessel's order)\n\n| case | controller |";
  for (size_t i = 0; i < n_thr; ++i) f << " thruster " << i << " |";
  f << "\n|---|---|";
  for (size_t i = 0; i < n_thr; ++i) f << "---|";
  f << "\n";
  for (const auto& g : groups) {
    f << "| " << md_text(g.case_name) << " | " << md_text(g.controller) << " |";
    for (size_t i = 0; i < n_thr; ++i) {
      std::vector<double> v;
      for (const auto* r : g.runs) {
        const auto& sat = r->result.metrics.saturation_fraction;
        if (!r->result.failed && i < sat.size() && has_data(sat[i])) v.push_back(sat[i]);
      }
      const Stat st = stat_of(v);
      f << ' ' << (st.n > 0 ? fmt(st.mean, 3) : md_mean(st, g)) << " |";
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
      f << "  > " << md_text(line.substr(line.size() > 1 && line[1] == ' ' ? 2 : 1)) << "\n";
    }
  }
  f << "- repetitions: " << options.repeats.value_or(suite.repetitions) << ", seeds " << suite.seed
    << "…\n";
  if (report.failed > 0) {
    f << "\n## Failed runs\n\n";
    for (const auto& r : report.runs) {
      if (r.result.failed) {
        f << "- " << md_text(r.case_name) << "/" << md_text(r.controller_name) << " rep"
          << r.repetition << ": " << md_text(r.result.failure_reason) << "\n";
      }
    }
  }
}

}  // namespace

void write_bench_report_md(const SuiteSpec& suite, const BenchOptions& options,
                           const BenchReport& report) {
  const auto groups = group_runs(report);
  std::ostringstream f;
  report_md_head(f, suite, options, report);
  report_md_summary(f, groups);
  f << "\n" << bench_stats_markdown(report);
  report_md_figures_and_saturation(f, options, groups, thruster_columns(report));
  report_md_settings(f, suite, options, report);
  write_file_checked(options.out_dir / "report.md", f.str());
}

void write_bench_outputs(const SuiteSpec& suite, const BenchOptions& options,
                         const BenchReport& report) {
  std::filesystem::create_directories(options.out_dir);
  write_results_csv(options, report, thruster_columns(report));
  write_summary_csv(options, group_runs(report));
  write_file_checked(options.out_dir / "stats.csv", bench_stats_csv(report));
  write_bench_report_md(suite, options, report);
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

GroupStats group_stats(const std::vector<Group>& groups, const Group& g, const MetricField& md) {
  GroupStats s;
  std::vector<double> v;
  for (const auto* r : g.runs) {
    if (const double x = value_of(*r, md); has_data(x)) v.push_back(x);
  }
  // One bootstrap stream per group and metric, from their names: the same on every run.
  s.ci = stats::bootstrap_mean_ci(
      v, stats::fnv1a(g.case_name + "/" + g.controller + "/" + std::string(md.name)), 10000, 0.95);
  const Group* b = baseline_of(groups, g);
  if (b == nullptr || b == &g) return s;
  s.has_baseline = true;
  // Pairs: the same seed (same sensor noise, gusts and wave realisation), both with data.
  std::vector<double> a, base;
  for (const auto* r : g.runs) {
    if (!has_data(value_of(*r, md))) continue;
    for (const auto* q : b->runs) {
      if (q->seed == r->seed && has_data(value_of(*q, md))) {
        a.push_back(value_of(*r, md));
        base.push_back(value_of(*q, md));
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
    for (const auto* md : stats_metrics()) {
      const GroupStats s = group_stats(groups, g, *md);
      f << csv_field(g.case_name) << ',' << csv_field(g.controller) << ',' << md->name << ','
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
  std::vector<const MetricField*> shown;
  for (const auto& md : kRunMetricFields) {
    if ((md.shown & kVsBaseline) != 0) shown.push_back(&md);
  }
  std::ostringstream f;
  f << "## Statistics (95 % confidence intervals, paired comparison with PID)\n\n"
       "Mean over the successful repetitions with a 95 % percentile-bootstrap interval (10 000 "
       "resamples, seeded by the case, controller and metric names, so every report gives the "
       "same interval). Δ vs PID is the mean *paired* difference over the seeds both "
       "controllers ran (a seed fixes the sensor noise, gusts and wave realisation), in % of "
       "PID's mean over those seeds, with the 95 % Student-t interval of the mean difference "
       "and the two-sided p-value of the paired t-test (PID's mean treated as fixed in the %). "
       "All metrics are in `stats.csv`.\n\n";
  f << "| case | controller | runs |";
  for (const auto* md : shown) {
    f << ' ' << md->label << " [" << md->unit << "] [95 % CI] | Δ " << md->label
      << " vs PID [95 % CI] | p |";
  }
  f << "\n|---|---|---|";
  for (size_t k = 0; k < shown.size(); ++k) f << "---|---|---|";
  f << "\n";
  std::vector<std::string> verdicts;
  for (const auto& g : groups) {
    f << "| " << md_text(g.case_name) << " | " << md_text(g.controller) << " | " << g.runs.size()
      << " |";
    for (const auto* md : shown) {
      const GroupStats s = group_stats(groups, g, *md);
      f << ' ' << (s.ci.n > 0 ? num(s.ci.mean, 4) : md_mean(Stat{}, g));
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
      v << "- " << md_text(g.case_name) << ", " << md_text(g.controller) << " vs pid, " << md->label
        << ": ";
      if (t.n < 2) {
        v << "**cannot be decided**: " << t.n << " paired repetition(s); a paired test needs at "
          << "least 2.";
      } else if (t.p < 0.05) {
        v << "separated (p " << (t.p < 1e-4 ? "" : "= ") << p_text(t.p) << ", " << t.n
          << " pairs).";
      } else {
        v << "**not separated** (p = " << p_text(t.p) << ", " << t.n << " pairs; the 95 % CI of "
          << "the change contains 0): " << t.n << " repetitions are too few to separate "
          << md_text(g.controller) << " from pid here";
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
