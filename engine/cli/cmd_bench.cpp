// usvsim bench SUITE: every case x controller x repetition in parallel; results.csv,
// summary.csv, report.md and figures (tools/report.py) in --out.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "usvsim/bench.hpp"
#ifdef USVSIM_HAVE_RENDER
#include "usvsim/render/render_run.hpp"
#endif

namespace {

struct BenchArgs {
  std::string suite;
  usvsim::BenchOptions opt;
  int repeats = 0;
  double duration = 0.0;
  bool no_figures = false;
  bool quiet = false;
  bool video = false;
  double video_duration = 60.0;
  std::string video_controller;
};

#ifdef USVSIM_HAVE_RENDER
// One video per case (--video): repetition 0 of the chosen controller, re-run with the same
// seed (runs are deterministic, so it is the run in the tables), the first video_duration s,
// 1280x720 at 30 fps, chase camera, to DIR/videos/CASE.mp4. Returns false on any failure.
bool render_videos(const usvsim::SuiteSpec& suite, const BenchArgs& a,
                   const usvsim::BenchReport& report) {
  bool ok = true;
  const std::string ctrl =
      a.video_controller.empty() ? suite.controllers.front().name : a.video_controller;
  const auto it = std::find_if(suite.controllers.begin(), suite.controllers.end(),
                               [&](const usvsim::SuiteController& c) { return c.name == ctrl; });
  if (it == suite.controllers.end()) {
    std::fprintf(stderr, "bench: --video-controller %s is not in the suite\n", ctrl.c_str());
    return false;
  }
  const auto dir = a.opt.out_dir / "videos";
  std::filesystem::create_directories(dir);
  for (const auto& c : suite.cases) {
    // Only the cases the run plan kept (--filter).
    if (std::none_of(report.runs.begin(), report.runs.end(),
                     [&](const usvsim::BenchRun& r) { return r.case_name == c.name; })) {
      continue;
    }
    try {
      auto spec = usvsim::load_scenario(c.scenario, {it->file});
      spec.seed = suite.seed;
      usvsim::render::RenderRunOptions ro;
      ro.mp4 = dir / (usvsim::safe_file_component(c.name) + ".mp4");
      ro.duration = a.video_duration;
      auto model = usvsim::compile(spec);
      usvsim::render::apply_scenario_camera(*model, ro.render.camera);
      const auto r = usvsim::render::render_run(model, ro);
      std::fprintf(stderr, "bench: video %s (%ld frames)\n", ro.mp4.c_str(), r.frames);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench: video of case %s failed: %s\n", c.name.c_str(), e.what());
      ok = false;
    }
  }
  return ok;
}
#endif

// Runs tools/report.py to draw the figures; returns false (with a message) on failure.
bool draw_figures(const std::filesystem::path& out_dir) {
  const std::filesystem::path script =
      std::filesystem::path(USVSIM_SOURCE_DIR) / "tools" / "report.py";
  if (!std::filesystem::exists(script)) {
    std::fprintf(stderr, "bench: figures skipped: %s not found\n", script.c_str());
    return false;
  }
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out_dir.string() + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "bench: figure script failed (%s, exit %d)\n", cmd.c_str(), rc);
    return false;
  }
  return true;
}

usvsim::cli::CommandRegistrar reg{
    "bench", 60, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto a = std::make_shared<BenchArgs>();
      auto* sub = app.add_subcommand(
          "bench", "Run a suite (cases x controllers x repetitions) and write a report");
      sub->add_option("SUITE", a->suite, "suite YAML file (e.g. scenarios/paper/suite.yaml)")
          ->required();
      sub->add_option("--out", a->opt.out_dir, "output folder")->capture_default_str();
      sub->add_option("--jobs,-j", a->opt.jobs, "worker threads (0: all cores)")
          ->capture_default_str();
      sub->add_option("--repeats", a->repeats,
                      "repetitions per case and controller (overrides the suite)");
      sub->add_option("--filter", a->opt.filter, "glob on CASE/CONTROLLER, e.g. 'current*/adrc'");
      sub->add_option("--duration", a->duration, "s, overrides every run's duration");
      sub->add_option("--timeout", a->opt.timeout_s,
                      "s of wall-clock time after which a run is stopped and failed (0: none)")
          ->capture_default_str();
      sub->add_flag("--no-figures", a->no_figures, "skip tools/report.py");
      sub->add_flag(
          "--no-telemetry", [a](int64_t) { a->opt.keep_telemetry = false; },
          "do not keep per-run telemetry");
      sub->add_flag("--quiet,-q", a->quiet, "no progress output");
#ifdef USVSIM_HAVE_RENDER
      sub->add_flag("--video", a->video, "also render one run per case to DIR/videos/CASE.mp4");
      sub->add_option("--video-duration", a->video_duration, "s of each video (default 60)");
      sub->add_option("--video-controller", a->video_controller,
                      "controller of the videos (default: the first)");
#endif
      return [a, sub]() -> int {
        // Exit codes: 0 ok, 1 a run failed, 2 bad input, 130 interrupted.
        using namespace usvsim::cli;
        if (sub->get_option("--repeats")->count() > 0) {
          if (!check_integer_at_least("bench", "--repeats", a->repeats, 1)) return 2;
          a->opt.repeats = a->repeats;
        }
        if (sub->get_option("--duration")->count() > 0) {
          if (!check_seconds_positive("bench", "--duration", a->duration)) return 2;
          a->opt.duration = a->duration;
        }
        if (!check_seconds_non_negative("bench", "--timeout", a->opt.timeout_s) ||
            !check_integer_at_least("bench", "--jobs", a->opt.jobs, 0) ||
            !check_not_empty("bench", "--out", a->opt.out_dir.string()))
          return 2;
#ifdef USVSIM_HAVE_RENDER
        if (a->video && !check_seconds_positive("bench", "--video-duration", a->video_duration))
          return 2;
#endif
        a->opt.progress = !a->quiet;
        usvsim::SuiteSpec suite;
        try {
          suite = usvsim::load_suite(a->suite);
        } catch (const usvsim::ConfigError& e) {
          for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.str().c_str());
          return 2;
        }
        const auto report = usvsim::run_bench(suite, a->opt);
        try {
          usvsim::write_bench_outputs(suite, a->opt, report);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "bench: %s\n", e.what());
          return 1;
        }
        if (report.interrupted) {
          std::fprintf(stderr,
                       "bench: interrupted: %zu of %zu runs finished; results.csv, summary.csv and "
                       "report.md in %s cover those\n",
                       report.runs.size(), report.planned, a->opt.out_dir.c_str());
          return 130;
        }
        bool figures_ok = true;
        if (!a->no_figures && a->opt.keep_telemetry) figures_ok = draw_figures(a->opt.out_dir);
#ifdef USVSIM_HAVE_RENDER
        if (a->video && !render_videos(suite, *a, report)) figures_ok = false;
#endif
        std::printf("%s", usvsim::bench_summary_table(report).c_str());
        std::printf("%zu runs, %d failed, %.1f s wall time\nreport: %s\n", report.runs.size(),
                    report.failed, report.wall_time_s, (a->opt.out_dir / "report.md").c_str());
        if (report.failed > 0) {
          for (const auto& r : report.runs) {
            if (r.result.failed) {
              std::fprintf(stderr, "bench: FAILED %s/%s rep%d: %s\n", r.case_name.c_str(),
                           r.controller_name.c_str(), r.repetition,
                           r.result.failure_reason.c_str());
            }
          }
          return 1;
        }
        return figures_ok ? 0 : 1;  // an output (figure, video) could not be made
      };
    }};

}  // namespace
