#include "usvsim/bench.hpp"

#include "usvsim/isolation.hpp"
#include "usvsim/outside_text.hpp"

#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <thread>
#include <utility>

namespace usvsim {

std::string safe_file_component(const std::string& name) {
  std::string s;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    s += ok ? c : '_';
    if (s.size() == 100) break;
  }
  if (s.empty()) s = "_";
  if (s.front() == '.') s.front() = '_';
  return s;
}

namespace {

// Folder names for a list of names: sanitised, and made unique ("_2", "_3", ...) when two
// different names sanitise to the same folder.
std::map<std::string, std::string> folder_names(const std::vector<std::string>& names) {
  std::map<std::string, std::string> out;
  std::vector<std::string> used;
  for (const auto& n : names) {
    if (out.count(n) != 0) continue;
    std::string f = safe_file_component(n);
    const std::string stem = f;
    for (int k = 2; std::find(used.begin(), used.end(), f) != used.end(); ++k) {
      f = stem + "_" + std::to_string(k);
    }
    used.push_back(f);
    out[n] = f;
  }
  return out;
}

bool selected(const BenchOptions& options, const std::string& key) {
  return options.filter.empty() || fnmatch(options.filter.c_str(), key.c_str(), 0) == 0;
}

void check_plan_size(const SuiteSpec& suite, const BenchOptions& options, int reps) {
  size_t pairs = 0;
  for (const auto& c : suite.cases) {
    for (const auto& ctrl : suite.controllers) pairs += selected(options, c.name + "/" + ctrl.name);
  }
  const auto r = static_cast<size_t>(std::max(reps, 0));
  if (pairs > 0 && r > kMaxPlannedRuns / pairs) {
    throw BenchPlanError("the plan has " + std::to_string(pairs) + " case x controller pair(s) x " +
                         std::to_string(reps) + " repetitions (" + std::to_string(pairs * r) +
                         " runs), more than the " + std::to_string(kMaxPlannedRuns) +
                         " runs a bench may plan: use fewer repetitions (--repeats) or --filter");
  }
}

}  // namespace

std::vector<BenchRun> plan_bench(const SuiteSpec& suite, const BenchOptions& options) {
  std::vector<BenchRun> runs;
  std::vector<std::string> case_names, ctrl_names;
  for (const auto& c : suite.cases) case_names.push_back(c.name);
  for (const auto& c : suite.controllers) ctrl_names.push_back(c.name);
  const auto case_dirs = folder_names(case_names);
  const auto ctrl_dirs = folder_names(ctrl_names);
  const int reps = options.repeats.value_or(suite.repetitions);
  check_plan_size(suite, options, reps);
  for (const auto& c : suite.cases) {
    for (const auto& ctrl : suite.controllers) {
      const std::string key = c.name + "/" + ctrl.name;
      if (!selected(options, key)) continue;
      for (int i = 0; i < reps; ++i) {
        BenchRun r;
        r.plan_index = runs.size();
        r.case_name = c.name;
        r.controller_name = ctrl.name;
        r.repetition = i;
        r.seed = suite.seed + static_cast<uint64_t>(i);
        r.scenario = c.scenario;
        r.controller_file = ctrl.file;
        r.run_dir = options.out_dir / "runs" / case_dirs.at(c.name) / ctrl_dirs.at(ctrl.name) /
                    ("rep" + std::to_string(i));
        runs.push_back(std::move(r));
      }
    }
  }
  return runs;
}

namespace {

// A case with one controller, compiled once in this process for all its repetitions: the
// workers are forks of it, so they share the Model (copy-on-write) and each run only samples its
// own seed's waves (reseed). Nothing of the plugin is loaded here (compile() only finds it): a
// plugin that crashes while loading fails its runs in their workers, not the bench.
struct CompiledCase {
  bool loaded = false;                 // the scenario and its controller file were read
  std::shared_ptr<const Model> model;  // compiled with the seed of the case's first run
  std::string error;                   // why it could not be read or compiled
};

using CaseKey = std::pair<std::string, std::string>;  // scenario file, controller file

CaseKey case_key(const BenchRun& run) {
  return {run.scenario.string(), run.controller_file.string()};
}

std::map<CaseKey, CompiledCase> compile_cases(const SuiteSpec& suite, const BenchOptions& options,
                                              const std::vector<BenchRun>& runs) {
  std::map<CaseKey, CompiledCase> cases;
  for (const BenchRun& run : runs) {
    const auto [it, fresh] = cases.try_emplace(case_key(run));
    if (!fresh) continue;
    CompiledCase& c = it->second;
    try {
      ScenarioSpec spec = load_scenario(run.scenario, {run.controller_file});
      c.loaded = true;
      spec.seed = run.seed;
      if (options.duration) {
        spec.simulation.duration = *options.duration;
      } else if (suite.duration) {
        spec.simulation.duration = *suite.duration;
      }
      c.model = compile(spec);
    } catch (const std::exception& e) {
      c.error = e.what();
    }
  }
  return cases;
}

// One run, in its worker process, of its case's Model with the run's seed: the same Model that
// compiling the case with that seed gives, so the results are bitwise those of a run compiled
// on its own.
RunResult run_one(const BenchOptions& options, const BenchRun& run, const CompiledCase& c,
                  volatile double* sim_time) {
  RunResult result;
  if (!c.loaded) {
    result.failed = true;
    result.failure_reason = c.error;
    return result;
  }
  try {
    std::filesystem::create_directories(run.run_dir);
    if (!c.model) throw std::runtime_error(c.error);
    RunOptions ro;
    ro.out_dir = run.run_dir;
    ro.write_telemetry = options.keep_telemetry;
    result =
        run_probed(c.model->seed == run.seed ? c.model : reseed(*c.model, run.seed), ro, sim_time);
  } catch (const std::exception& e) {
    result.failed = true;
    result.failure_reason = e.what();
  }
  return result;
}

// Each run in its own child process (usvsim/isolation.hpp): a plugin that crashes, exits or
// hangs fails only its own run.
std::vector<IsolatedRun> isolated_jobs(const BenchOptions& options,
                                       const std::vector<BenchRun>& runs,
                                       const std::map<CaseKey, CompiledCase>& cases) {
  std::vector<IsolatedRun> jobs_list(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const BenchRun& run = runs[i];
    const CompiledCase& c = cases.at(case_key(run));
    IsolatedRun& job = jobs_list[i];
    job.out_dir = run.run_dir;
    job.telemetry = options.keep_telemetry;
    job.scenario = run.case_name;
    job.controller = run.controller_name;
    job.body = [&options, &run, &c](volatile double* sim_time) -> RunResult {
      return run_one(options, run, c, sim_time);
    };
  }
  return jobs_list;
}

}  // namespace

BenchReport run_bench(const SuiteSpec& suite, const BenchOptions& options) {
  BenchReport report;
  report.runs = plan_bench(suite, options);
  if (options.shard_count > 1) {
    // This shard's runs only: plan index i with i % N == K - 1.
    const auto n_shards = static_cast<size_t>(options.shard_count);
    const auto k = static_cast<size_t>(options.shard_index - 1);
    std::erase_if(report.runs, [&](const BenchRun& r) { return r.plan_index % n_shards != k; });
  }
  const size_t n = report.runs.size();
  unsigned jobs =
      options.jobs > 0 ? static_cast<unsigned>(options.jobs) : std::thread::hardware_concurrency();
  jobs = std::max(1u, std::min(jobs, static_cast<unsigned>(std::max<size_t>(n, 1))));
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  size_t done = 0;

  const std::map<CaseKey, CompiledCase> cases = compile_cases(suite, options, report.runs);
  std::vector<IsolatedRun> jobs_list = isolated_jobs(options, report.runs, cases);
  IsolationOptions iso;
  iso.jobs = jobs;
  iso.timeout_s = options.timeout_s;
  iso.on_done = [&](size_t i, const RunResult& result) {
    BenchRun& run = report.runs[i];
    const size_t k = ++done;
    if (!options.progress) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = el / static_cast<double>(k) * static_cast<double>(n - k);
    if (tty) {
      std::fprintf(stderr, "\r[%zu/%zu] elapsed %.1f s, about %.1f s left   ", k, n, el, eta);
      if (k == n) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "bench: [%zu/%zu] %s/%s rep%d %s (%.1f s)\n", k, n,
                   run.case_name.c_str(), run.controller_name.c_str(), run.repetition,
                   result.failed ? ("FAILED: " + result.failure_reason).c_str() : "ok", el);
    }
    std::fflush(stderr);
  };
  auto results = run_isolated(jobs_list, iso);
  for (size_t i = 0; i < n; ++i) {
    report.runs[i].result = std::move(results[i].result);
    // The supervisor's reasons quote the plugin name and call from memory the run's process
    // shares (and could have overwritten): one clean line, as the plugin's own text is.
    auto& reason = report.runs[i].result.failure_reason;
    reason = clean_line(reason, 1u << 16);
    report.runs[i].result.seed = report.runs[i].seed;
    report.runs[i].interrupted = results[i].interrupted;
  }
  report.interrupted = isolation_interrupted();
  if (report.interrupted) {
    if (options.progress && tty) std::fputc('\n', stderr);
    // Only the runs that finished are reported.
    std::erase_if(report.runs, [](const BenchRun& r) { return r.interrupted; });
    report.planned = n;
  } else {
    report.planned = n;
  }
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& r : report.runs) report.failed += r.result.failed ? 1 : 0;
  return report;
}

}  // namespace usvsim
