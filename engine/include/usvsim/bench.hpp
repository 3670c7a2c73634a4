// The batch runner behind `usvsim bench`: every (case, controller, repetition) of a suite
// in parallel child processes (usvsim/isolation.hpp: a crashing, exiting or hanging plugin
// fails only its own run, with the reason in results.csv). Each run is independent and
// deterministic (its own Model, seed and output folder), and results are stored by run
// index, so results.csv is bitwise identical whatever the number of jobs.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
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
  double timeout_s = 600.0;        // wall-clock limit of one run (its child is killed); 0: none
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
};

struct BenchReport {
  std::vector<BenchRun> runs;  // in suite order: case, controller, repetition
  double wall_time_s = 0.0;
  int failed = 0;
  bool interrupted = false;  // SIGINT/SIGTERM: runs holds only the runs that finished
  size_t planned = 0;        // runs in the plan
};

// A name from a file (suite case, controller, scenario name) as one safe path component:
// every character outside [A-Za-z0-9._-] (slashes, NUL, spaces, non-ASCII) becomes '_', a
// leading '.' becomes '_' (so never "." or ".." or a hidden file), empty becomes "_", and
// it is cut to 100 characters. Output paths built from it stay inside their folder.
std::string safe_file_component(const std::string& name);

// Expands the suite into runs (applying repeats/filter), without running them.
std::vector<BenchRun> plan_bench(const SuiteSpec& suite, const BenchOptions& options);

// Runs the plan. Never throws for a failing run: it is recorded as failed with its reason.
BenchReport run_bench(const SuiteSpec& suite, const BenchOptions& options);

// Writes results.csv, summary.csv and report.md into options.out_dir.
void write_bench_outputs(const SuiteSpec& suite, const BenchOptions& options,
                         const BenchReport& report);

// The summary table printed on the terminal (per case x controller: means and the change
// of each controller against the `pid` baseline).
std::string bench_summary_table(const BenchReport& report);

}  // namespace usvsim
