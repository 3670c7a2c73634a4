// The batch runner behind `usvsim bench`: every (case, controller, repetition) of a suite
// in parallel child processes (usvsim/isolation.hpp: a crashing, exiting or hanging plugin
// fails only its own run, with the reason in results.csv). Each run is independent and
// deterministic (its own Model, seed and output folder), and results are stored by run
// index, so results.csv is bitwise identical whatever the number of jobs.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvsim/scenario.hpp"
#include "usvsim/simulation.hpp"

namespace usvsim {

struct BenchOptions {
  std::filesystem::path out_dir = "bench-out";
  int jobs = 0;                    // 0: all cores
  std::optional<int> repeats;      // overrides the suite's repetitions
  std::string filter;              // glob on "case/controller"; empty = all
  std::optional<double> duration;  // s, overrides every run's duration
  bool keep_telemetry = true;      // DIR/runs/<case>/<controller>/rep<i>/telemetry.csv
  bool progress = true;            // progress on stderr (a line per run when not a tty)
  bool figures = false;            // report.md links the figures tools/report.py draws in
                                   // DIR/figures (the caller draws them)
  double timeout_s = 600.0;        // wall-clock limit of one run (its child is killed); 0: none
  // Sharding (--shard K/N): only the runs whose plan index i has i % shard_count ==
  // shard_index - 1 (1 <= shard_index <= shard_count). The partition depends only on the
  // plan (suite, repeats, filter), never on the machine or the number of jobs.
  int shard_index = 1;
  int shard_count = 1;
};

struct BenchRun {
  std::string case_name;
  std::string controller_name;
  int repetition = 0;
  uint64_t seed = 0;
  std::filesystem::path scenario;
  std::filesystem::path controller_file;
  std::filesystem::path run_dir;
  RunResult result;
  bool interrupted = false;  // SIGINT/SIGTERM stopped the batch before this run finished
  size_t plan_index = 0;     // position in the unsharded plan (suite order)
};

struct BenchReport {
  std::vector<BenchRun> runs;  // in suite order: case, controller, repetition
  double wall_time_s = 0.0;
  int failed = 0;
  bool interrupted = false;  // SIGINT/SIGTERM: runs holds only the runs that finished
  size_t planned = 0;        // runs in the plan
  // Set by merge_bench_shards: the report was merged from this many shard folders, whose
  // own wall times add up to wall_time_s; the longest took longest_shard_s.
  int merged_shards = 0;
  double longest_shard_s = 0.0;
};

// A name from a file (suite case, controller, scenario name) as one safe path component:
// every character outside [A-Za-z0-9._-] (slashes, NUL, spaces, non-ASCII) becomes '_', a
// leading '.' becomes '_' (so never "." or ".." or a hidden file), empty becomes "_", and
// it is cut to 100 characters. Output paths built from it stay inside their folder.
std::string safe_file_component(const std::string& name);

// The most runs a plan may have (cases x controllers x repetitions after the filter): each
// planned run holds its paths and result in memory while the bench runs.
inline constexpr size_t kMaxPlannedRuns = 100000;

// A plan over kMaxPlannedRuns: the message gives the plan's size, its factors and the limit.
struct BenchPlanError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Expands the suite into runs (applying repeats/filter), without running them. Throws
// BenchPlanError, before allocating, when the plan would exceed kMaxPlannedRuns.
std::vector<BenchRun> plan_bench(const SuiteSpec& suite, const BenchOptions& options);

// Runs the plan. Never throws for a failing run: it is recorded as failed with its reason.
BenchReport run_bench(const SuiteSpec& suite, const BenchOptions& options);

// Writes results.csv, summary.csv, stats.csv and report.md into options.out_dir.
void write_bench_outputs(const SuiteSpec& suite, const BenchOptions& options,
                         const BenchReport& report);
// Writes report.md alone (again: after the figures could not be drawn, with figures off).
void write_bench_report_md(const SuiteSpec& suite, const BenchOptions& options,
                           const BenchReport& report);

// The summary table printed on the terminal (per case x controller: means and the change
// of each controller against the `pid` baseline).
std::string bench_summary_table(const BenchReport& report);

// --- Sharding and merging (`usvsim bench --shard K/N`, `usvsim bench merge`) ---

// Identity of a resolved suite: a hex FNV-1a 64 hash of the usvsim version, the suite's name,
// seed, repetitions and duration, each case's and controller's name with the bytes of its
// scenario file (and the `base:` files it inherits, its vessel and map) / controller file,
// and the options that change the plan or the runs (repeats, filter, duration). Paths are
// left out, so the same suite checked out elsewhere has the same identity.
std::string suite_identity(const SuiteSpec& suite, const BenchOptions& options);

// Writes DIR/shard.json for a (sharded or not) run: format, usvsim version, suite identity
// and file, shard K/N, the plan size, and every run it holds (plan index, case, controller,
// repetition, seed, run folder, exact metrics as hex floats), so that a merge reproduces
// the unsharded outputs bit for bit.
void write_shard_manifest(const SuiteSpec& suite, const BenchOptions& options,
                          const BenchReport& report);

// Bad input to a merge (a folder without shard.json, shards of different suites or
// versions, missing or duplicated runs): the message names the folders and runs.
struct BenchMergeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct MergedBench {
  SuiteSpec suite;       // loaded from the suite file recorded in the shards
  BenchOptions options;  // out_dir = the merge's output folder; repeats/filter/duration as run
  BenchReport report;    // every run of the plan, in plan order
  std::vector<std::string> progress;  // a line per shard: "shard K/N: DIR, M runs"
};

// Reads the shard folders, checks that they are shards of one plan (same suite identity and
// usvsim version, same N, each shard once, every run of the plan exactly once) and links or
// copies each run's folder to out_dir/runs/... Throws BenchMergeError on bad input.
MergedBench merge_bench_shards(const std::vector<std::filesystem::path>& shard_dirs,
                               const std::filesystem::path& out_dir);

// --- Statistics (usvsim/bench_stats.hpp) ---

// DIR/stats.csv: per case, controller and metric the mean with its 95 % bootstrap CI, and
// against the `pid` baseline the paired difference over common seeds with its 95 % t
// interval, the change in % of the baseline mean, and the paired t-test's p-value.
std::string bench_stats_csv(const BenchReport& report);
// The report.md section with the same numbers for RMS XTE and battery, and a line for each
// comparison that the repetitions are too few to decide.
std::string bench_stats_markdown(const BenchReport& report);

}  // namespace usvsim
