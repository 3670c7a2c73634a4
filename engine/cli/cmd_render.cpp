// usvsim render SCENARIO [--out FILE.mp4] [--frames DIR] [--size 1280x720] [--fps 30]
//                        [--start S] [--duration S] [--camera chase|top|fixed]
//                        [--backend osmesa|egl|auto] [--map-view] [--top-span M] [--msaa N]
//                        [--overlay none|hud|full] [--seed N] [--quiet]
// Runs the scenario and renders it off-screen (render::render_run): frames at exact times
// start + k / fps, the simulation stepping at its own dt in between; an H.264 MP4 through
// ffmpeg and/or PNG frames. Exit 0 on success, 1 on a render, encoder or run failure (main
// reports exceptions), 2 on a scenario or usage error.
#ifdef USVSIM_HAVE_RENDER

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "usvsim/bench.hpp"
#include "usvsim/model.hpp"
#include "usvsim/render/render_run.hpp"

namespace {

struct RenderArgs {
  std::string scenario;
  std::string out;
  std::string frames;
  std::string size = "1280x720";
  double fps = 30.0;
  double start = 0.0;
  double duration = 0.0;  // 0: until the run ends
  std::string camera;     // empty: the scenario's render.camera
  std::string backend = "auto";
  bool map_view = false;
  double top_span = 0.0;  // m, 0: the renderer's default
  int msaa = 0;
  std::string overlay = "full";  // none, hud (text panel), full (hud + strip chart + minimap)
  int64_t seed = -1;
  bool quiet = false;
};

bool parse_size(const std::string& s, int& w, int& h) {
  char x = 0;
  char rest = 0;
  return std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) == 3 && (x == 'x' || x == 'X') &&
         w > 0 && h > 0;
}

// --start and --duration together stay within the longest run a scenario may ask for.
bool check_start_before_end(const RenderArgs& a) {
  const double end = a.start + a.duration;
  if (!(a.duration > 0.0) || end <= usvsim::cli::kMaxSimulatedSeconds) return true;
  std::fprintf(stderr, "render: --start + --duration must be at most %g s (got %g s)\n",
               usvsim::cli::kMaxSimulatedSeconds, end);
  return false;
}

usvsim::cli::CommandRegistrar reg{
    "render", 70, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto a = std::make_shared<RenderArgs>();
      auto* sub = app.add_subcommand("render",
                                     "Run a scenario and render it off-screen (MP4 / PNG frames)");
      sub->add_option("SCENARIO", a->scenario, "scenario YAML file")->required();
      sub->add_option("--out,-o", a->out,
                      "MP4 file (H.264, yuv420p); default SCENARIO-NAME.mp4 unless --frames");
      sub->add_option("--frames", a->frames, "folder for PNG frames frame_000000.png, ...");
      sub->add_option("--size", a->size, "frame size WxH")->capture_default_str();
      sub->add_option("--fps", a->fps, "frames per second of simulated time, [1, 240]")
          ->capture_default_str();
      sub->add_option("--start", a->start, "s, simulated time of the first frame");
      sub->add_option("--duration", a->duration,
                      "s of simulated time to render (default: until the run ends)");
      sub->add_option("--camera", a->camera,
                      "chase, top or fixed (default: the scenario's render.camera)")
          ->check(CLI::IsMember({"chase", "top", "fixed"}));
      sub->add_option("--backend", a->backend, "OpenGL backend")
          ->capture_default_str()
          ->check(CLI::IsMember({"osmesa", "egl", "auto"}));
      sub->add_flag("--map-view", a->map_view,
                    "top camera over the whole path and harbour instead of following the vessel");
      sub->add_option("--top-span", a->top_span, "m, height of the top camera's view");
      sub->add_option("--msaa", a->msaa,
                      "multisample anti-aliasing samples, [0, 16] (0: off; 4x is ~3x slower)");
      sub->add_option("--overlay", a->overlay,
                      "none, hud (text panel) or full (hud, a strip chart of XTE and thrust over "
                      "the last 60 s, a minimap)")
          ->capture_default_str()
          ->check(CLI::IsMember({"none", "hud", "full"}));
      sub->add_option("--seed", a->seed, "override the scenario seed (>= 0)")
          ->check(usvsim::cli::seed_text());
      sub->add_flag("--quiet,-q", a->quiet, "print nothing but errors");
      return [a, sub]() -> int {
        using namespace usvsim;
        {
          using namespace usvsim::cli;
          auto given = [&](const char* opt) { return sub->get_option(opt)->count() > 0; };
          // The same checks and messages as run and bench (cli_checks.hpp).
          if (!check_number_in("render", "--fps", a->fps, 1.0, 240.0, "frames per second") ||
              !check_seconds_non_negative("render", "--start", a->start) ||
              (given("--duration") &&
               !check_seconds_positive("render", "--duration", a->duration)) ||
              !check_start_before_end(*a) ||
              (given("--top-span") && !check_positive("render", "--top-span", a->top_span, "m")) ||
              !check_integer_in("render", "--msaa", a->msaa, 0, 16) ||
              (given("--seed") && !check_seed("render", a->seed)) ||
              (given("--out") && !check_not_empty("render", "--out", a->out)) ||
              (given("--frames") && !check_not_empty("render", "--frames", a->frames)))
            return 2;
        }
        render::RenderRunOptions ro;
        if (!parse_size(a->size, ro.render.width, ro.render.height)) {
          std::fprintf(stderr, "usvsim render: --size '%s': expected WxH, e.g. 1280x720\n",
                       a->size.c_str());
          return 2;
        }
        std::shared_ptr<const Model> model;
        try {
          auto spec = load_scenario(a->scenario);
          // The first frame must lie within the run (a later start would make an empty video).
          if (a->duration <= 0.0 && !(a->start < spec.simulation.duration)) {
            std::fprintf(stderr,
                         "render: --start %g s is not before the end of the run (simulation."
                         "duration = %g s in %s); give an earlier --start or a --duration\n",
                         a->start, spec.simulation.duration, a->scenario.c_str());
            return 2;
          }
          if (a->seed >= 0) spec.seed = static_cast<uint64_t>(a->seed);
          // The run must reach the last frame: lengthen simulation.duration if asked for more.
          if (a->duration > 0.0)
            spec.simulation.duration = std::max(spec.simulation.duration, a->start + a->duration);
          model = compile(spec);
        } catch (const ConfigError& e) {
          for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.str().c_str());
          return 2;
        }
        for (const auto& w : model->warnings)
          std::fprintf(stderr, "%s: warning: %s\n", a->scenario.c_str(), w.c_str());

        ro.mp4 = a->out;
        ro.frames = a->frames;
        if (ro.mp4.empty() && ro.frames.empty())
          // In the current folder, under the scenario's name made safe (no '/', "..", NUL).
          ro.mp4 = (model->name.empty() ? std::string("run")
                                        : usvsim::safe_file_component(model->name)) +
                   ".mp4";
        if (!ro.mp4.empty() && (ro.render.width % 2 != 0 || ro.render.height % 2 != 0)) {
          std::fprintf(stderr,
                       "usvsim render: --size %s: MP4 (yuv420p) needs an even width and height\n",
                       a->size.c_str());
          return 2;
        }
        ro.render.backend = render::parse_backend(a->backend);
        ro.render.samples = a->msaa;
        ro.render.hud = a->overlay != "none";
        ro.render.charts = a->overlay == "full";
        render::apply_scenario_camera(*model, ro.render.camera);
        if (!a->camera.empty()) ro.render.camera.mode = render::parse_camera(a->camera);
        if (a->top_span > 0.0) ro.render.camera.top_half_height = 0.5 * a->top_span;
        ro.map_view = a->map_view;
        ro.map_view_half_height = 0.5 * a->top_span;
        ro.fps = a->fps;
        ro.start = a->start;
        if (a->duration > 0.0) ro.duration = a->duration;
        const bool tty = ::isatty(STDERR_FILENO) != 0 && !a->quiet;
        const auto wall0 = std::chrono::steady_clock::now();
        if (tty) {
          ro.progress = [wall0](long frames, double t) {
            if (frames % 15 != 0) return;
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            std::fprintf(stderr, "\r  frame %ld, t = %.1f s, %.1f frames/s   ", frames, t,
                         wall > 0.0 ? static_cast<double>(frames) / wall : 0.0);
          };
        }
        const render::RenderRunResult r = render::render_run(model, ro);
        if (tty) std::fprintf(stderr, "\n");
        if (!a->quiet) {
          std::printf(
              "%s: %ld frames %dx%d at %g fps (t = %.2f .. %.2f s) in %.1f s (%.1f frames/s), %s\n",
              model->name.c_str(), r.frames, ro.render.width, ro.render.height, ro.fps, r.first_t,
              r.last_t, r.wall_s, r.wall_s > 0.0 ? static_cast<double>(r.frames) / r.wall_s : 0.0,
              r.context.c_str());
          if (!ro.mp4.empty()) std::printf("  video: %s\n", ro.mp4.c_str());
          if (!ro.frames.empty()) std::printf("  frames: %s/frame_*.png\n", ro.frames.c_str());
        }
        if (r.run.failed) {
          std::fprintf(stderr, "%s: run failed at t = %.2f s: %s (rendered up to there)\n",
                       a->scenario.c_str(), r.run.sim_time_s, r.run.failure_reason.c_str());
          return 1;
        }
        return 0;
      };
    }};

}  // namespace

#endif  // USVSIM_HAVE_RENDER
