// usvsim run SCENARIO [--out DIR] [--seed N] [--duration S]: one run; telemetry.csv and
// summary.json in DIR. Exit 0 on success, 1 on a failed run (the telemetry recorded up to
// the failure is kept) or an output that cannot be written, 2 on a scenario error (a
// controller plugin that is missing or refuses its config included, as in validate).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "plugin_check.hpp"
#include "usvsim/isolation.hpp"
#include "usvsim/model.hpp"
#include "usvsim/outside_text.hpp"
#include "usvsim/simulation.hpp"

namespace {

struct RunArgs {
  std::string scenario;
  std::string out = "out";
  int64_t seed = -1;
  double duration = 0.0;
  double timeout = 0.0;
  bool quiet = false;
};

// The metrics with data (usvsim/metrics.hpp's table; an open-loop run has no XTE), e.g.
// "  rms_xte_m 0.090 m, max_xte_m 0.211 m, ..., collisions 0".
void print_metrics(const usvsim::RunMetrics& m) {
  std::string line = " ";
  for (const auto& f : usvsim::kRunMetricFields) {
    const double v = m.*f.member;
    if ((f.shown & usvsim::kNotInResults) != 0 || std::isnan(v)) continue;
    char buf[96];
    std::snprintf(buf, sizeof buf, " %.*s %.*f %.*s,", static_cast<int>(f.name.size()),
                  f.name.data(), f.decimals, v, static_cast<int>(f.unit.size()), f.unit.data());
    line += buf;
  }
  std::printf("%s collisions %d\n", line.c_str(), m.collisions);
}

usvsim::cli::CommandRegistrar reg{
    "run", 20, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto a = std::make_shared<RunArgs>();
      auto* sub =
          app.add_subcommand("run", "Run one scenario (closed loop or open-loop thrust program)");
      sub->add_option("SCENARIO", a->scenario, "scenario YAML file")->required();
      sub->add_option("--out,-o", a->out, "output folder for telemetry.csv and summary.json")
          ->capture_default_str();
      sub->add_option("--seed", a->seed, "override the scenario seed (>= 0)")
          ->check(usvsim::cli::seed_text());
      sub->add_option("--duration", a->duration, "s, override simulation.duration");
      sub->add_option("--timeout", a->timeout,
                      "s of wall-clock time after which the run is stopped and failed (0: none)");
      sub->add_flag("--quiet,-q", a->quiet, "print nothing but errors");
      return [a, sub]() -> int {
        using namespace usvsim::cli;
        const bool has_duration = sub->get_option("--duration")->count() > 0;
        if ((sub->get_option("--seed")->count() > 0 && !check_seed("run", a->seed)) ||
            (has_duration && !check_seconds_positive("run", "--duration", a->duration)) ||
            !check_seconds_non_negative("run", "--timeout", a->timeout) ||
            !check_not_empty("run", "--out", a->out))
          return 2;
        std::shared_ptr<const usvsim::Model> model;
        usvsim::ScenarioSpec spec;
        try {
          spec = usvsim::load_scenario(a->scenario);
          if (a->seed >= 0) spec.seed = static_cast<uint64_t>(a->seed);
          if (has_duration) spec.simulation.duration = a->duration;
          model = usvsim::compile(spec);
        } catch (const usvsim::ConfigError& e) {
          for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.str().c_str());
          return 2;
        }
        for (const auto& w : model->warnings)
          std::fprintf(stderr, "%s: warning: %s\n", a->scenario.c_str(), w.c_str());
        // A plugin that is missing or refuses its config is bad input, as in validate; one that
        // crashes or hangs while loading is left to the run (a failed run with its summary).
        std::vector<usvsim::Diagnostic> diags;
        usvsim::cli::check_plugin(spec, diags, false,
                                  a->timeout > 0.0 ? std::min(a->timeout, 30.0) : 30.0);
        if (usvsim::isolation_interrupted()) return 130;
        if (!diags.empty()) {
          for (const auto& d : diags) std::fprintf(stderr, "%s\n", d.str().c_str());
          return 2;
        }
        usvsim::RunOptions ro;
        ro.out_dir = a->out;
        // The run in a child process (usvsim/isolation.hpp): a plugin that crashes, exits or
        // hangs still leaves complete telemetry lines and a summary.json with the reason.
        usvsim::IsolatedRun job;
        job.out_dir = ro.out_dir;
        job.scenario = model->name;
        job.controller = model->controller_name;
        job.body = [&model, &ro](volatile double* t) { return usvsim::run_probed(model, ro, t); };
        usvsim::IsolationOptions iso;
        iso.timeout_s = a->timeout;
        const auto results = usvsim::run_isolated({job}, iso);
        const usvsim::RunResult& r = results.front().result;
        if (results.front().interrupted) {
          std::fprintf(stderr, "%s: interrupted at t = %.2f s (telemetry up to then kept in %s)\n",
                       a->scenario.c_str(), r.sim_time_s, a->out.c_str());
          return 130;
        }
        if (r.failed) {
          std::fprintf(
              stderr,
              "%s: run failed at t = %.2f s: %s\n(telemetry up to the failure kept in %s)\n",
              a->scenario.c_str(), r.sim_time_s, usvsim::clean_line(r.failure_reason).c_str(),
              a->out.c_str());
          return 1;
        }
        if (!a->quiet) {
          std::printf("%s: %s, %.1f s simulated in %.3f s (%.0fx real time)\n", r.scenario.c_str(),
                      r.completed ? "completed" : "not completed", r.sim_time_s, r.wall_time_s,
                      r.real_time_factor);
          print_metrics(r.metrics);
          std::printf("  telemetry: %s/telemetry.csv, summary: %s/summary.json\n", a->out.c_str(),
                      a->out.c_str());
        }
        return 0;
      };
    }};

}  // namespace
