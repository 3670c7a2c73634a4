// usvsim bench SUITE: every case x controller x repetition in parallel; results.csv,
// summary.csv, report.md and figures (tools/report.py) in --out.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "python_tool.hpp"
#include "usvsim/bench.hpp"
#include "usvsim/telemetry.hpp"
#ifdef USVSIM_HAVE_RENDER
#include "usvsim/render/render_run.hpp"
#endif

namespace {

struct BenchArgs {
  std::string suite;
  usvsim::BenchOptions opt;
  int64_t repeats = 0;
  double duration = 0.0;
  bool no_figures = false;
  bool quiet = false;
  bool video = false;
  double video_duration = 60.0;
  std::string video_controller;
  // Sharding and SLURM.
  std::string shard;  // "K/N"
  bool slurm = false;
  int shards = 0;
  bool submit = false;
  std::vector<std::string> sbatch_args;  // extra #SBATCH lines, e.g. --partition=short
  std::vector<std::string> slurm_setup;  // shell lines before the run, e.g. module load ...
  std::string slurm_templates;           // folder of the templates (default tools/slurm)
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::filesystem::path out;
  bool no_figures = false;
  bool quiet = false;
};

#ifdef USVSIM_HAVE_RENDER
// One video per case (--video): repetition 0 of the chosen controller, the first
// video_duration s, 1280x720 at 30 fps, chase camera, to DIR/videos/CASE.mp4. Drawn from that
// run's own telemetry (render_history: the batch's run, not simulated again); only when the
// telemetry is missing (a merged shard from another machine, telemetry switched off) is the
// run simulated again with its seed, which gives the same run (runs are deterministic).
// Returns false on any failure.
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
    const auto run =
        std::find_if(report.runs.begin(), report.runs.end(), [&](const usvsim::BenchRun& r) {
          return r.case_name == c.name && r.controller_name == ctrl && r.repetition == 0;
        });
    try {
      auto spec = usvsim::load_scenario(c.scenario, {it->file});
      spec.seed = run != report.runs.end() ? run->seed : suite.seed;
      usvsim::render::RenderRunOptions ro;
      ro.mp4 = dir / (usvsim::safe_file_component(c.name) + ".mp4");
      ro.duration = a.video_duration;
      auto model = usvsim::compile(spec);
      usvsim::render::apply_scenario_camera(*model, ro.render.camera);
      const std::filesystem::path tel =
          run != report.runs.end() ? run->run_dir / "telemetry.csv" : std::filesystem::path();
      usvsim::render::RenderRunResult r;
      const char* how = "from the run's telemetry";
      if (!tel.empty() && std::filesystem::exists(tel)) {
        r = usvsim::render::render_history(model, usvsim::render::read_pose_history(tel, *model),
                                           ro);
      } else {
        how = "simulated again (no telemetry of the run)";
        r = usvsim::render::render_run(model, ro);
      }
      std::fprintf(stderr, "bench: video %s (%ld frames, %s)\n", ro.mp4.c_str(), r.frames, how);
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
  const auto script = usvsim::cli::find_tool("report.py");
  if (!script) {
    std::fprintf(stderr, "bench: figures skipped: tools/report.py not found (looked in %s)\n",
                 usvsim::cli::tool_search_path_text().c_str());
    return false;
  }
  return usvsim::cli::run_python_tool("bench: figures", *script, {out_dir.string()}) == 0;
}

// Draws the figures that report.md links (options.figures); when they cannot be drawn,
// report.md is written again without the links. False when figures were wanted but not drawn.
bool figures_or_unlinked(const usvsim::SuiteSpec& suite, const usvsim::BenchOptions& options,
                         const usvsim::BenchReport& report) {
  if (!options.figures || draw_figures(options.out_dir)) return true;
  usvsim::BenchOptions without = options;
  without.figures = false;
  try {
    usvsim::write_bench_report_md(suite, without, report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench: %s\n", e.what());
  }
  return false;
}

// "K/N" with 1 <= K <= N: sets the shard; false on anything else.
bool parse_shard(const std::string& s, int& k, int& n) {
  const auto slash = s.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == s.size()) return false;
  const std::string a = s.substr(0, slash), b = s.substr(slash + 1);
  const auto digits = [](const std::string& t) {
    return t.size() <= 6 &&
           std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!digits(a) || !digits(b)) return false;
  k = std::stoi(a);
  n = std::stoi(b);
  return n >= 1 && k >= 1 && k <= n;
}

// A word for a POSIX shell, single-quoted.
std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) {
    s.replace(p, from.size(), to);
  }
  return s;
}

// Runs a command, returns its stdout (trailing newline removed) and exit status.
int capture(const std::string& cmd, std::string& out) {
  out.clear();
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int st = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// What the Slurm templates' @NAME@ placeholders stand for.
struct SlurmVars {
  std::string job_name, shards, cpus, sbatch_extra, setup, plugin_path_export, usvsim, suite,
      bench_args, merge_args;
  std::string out;  // the absolute output folder, unquoted
};

// The options a shard's `usvsim bench` gets from this one (each with a leading space).
std::string slurm_bench_args(const usvsim::BenchOptions& opt) {
  std::string bench_args;
  if (opt.repeats) bench_args += " --repeats " + std::to_string(*opt.repeats);
  if (opt.duration) {
    std::ostringstream d;
    d.precision(17);
    d << *opt.duration;
    bench_args += " --duration " + d.str();
  }
  if (!opt.filter.empty()) bench_args += " --filter " + sh_quote(opt.filter);
  {
    std::ostringstream t;
    t.precision(17);
    t << opt.timeout_s;
    bench_args += " --timeout " + t.str();
  }
  if (!opt.keep_telemetry) bench_args += " --no-telemetry";
  return bench_args;
}

// A template from the templates folder with its placeholders filled in.
std::string fill_slurm_template(const std::filesystem::path& file, const SlurmVars& v) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("template " + file.string() + " not found");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  t = replace_all(t, "@JOB_NAME@", v.job_name);
  t = replace_all(t, "@SHARDS@", v.shards);
  t = replace_all(t, "@CPUS@", v.cpus);
  t = replace_all(t, "@SBATCH_EXTRA@\n", v.sbatch_extra);
  t = replace_all(t, "@SETUP@\n", v.setup);
  t = replace_all(t, "@PLUGIN_PATH_EXPORT@", v.plugin_path_export);
  t = replace_all(t, "@USVSIM@", v.usvsim);
  t = replace_all(t, "@SUITE@", v.suite);
  t = replace_all(t, "@BENCH_ARGS@", v.bench_args);
  t = replace_all(t, "@MERGE_ARGS@", v.merge_args);
  // #SBATCH lines take no quotes: the folder goes in as it is (it must have no spaces).
  std::string lines;
  std::istringstream is(t);
  for (std::string line; std::getline(is, line);) {
    lines +=
        replace_all(line, "@OUT@", line.rfind("#SBATCH", 0) == 0 ? v.out : sh_quote(v.out)) + "\n";
  }
  return lines;
}

// --submit: the array job, then the merge job afterok the array; prints the job ids and the
// commands to watch them.
int submit_slurm_jobs(const std::string& arr, const std::string& mrg,
                      const std::filesystem::path& out, int shards) {
  const std::filesystem::path sdir = out / "slurm";
  std::string id, mid;
  if (capture("sbatch --parsable " + sh_quote(arr), id) != 0 || id.empty()) {
    std::fprintf(stderr, "bench: sbatch %s failed%s%s\n", arr.c_str(), id.empty() ? "" : ": ",
                 id.c_str());
    return 1;
  }
  id = id.substr(0, id.find(';'));  // "jobid;cluster" on federated clusters
  if (capture("sbatch --parsable --dependency=afterok:" + id + " " + sh_quote(mrg), mid) != 0 ||
      mid.empty()) {
    std::fprintf(stderr, "bench: sbatch of the merge job failed%s%s (array job %s is queued)\n",
                 mid.empty() ? "" : ": ", mid.c_str(), id.c_str());
    return 1;
  }
  mid = mid.substr(0, mid.find(';'));
  std::printf("slurm: submitted array job %s (%d shards) and merge job %s (afterok:%s)\n",
              id.c_str(), shards, mid.c_str(), id.c_str());
  std::printf("job: %s\nmerge_job: %s\n", id.c_str(), mid.c_str());
  std::printf("watch: squeue -j %s,%s   (afterwards: sacct -j %s,%s)\n", id.c_str(), mid.c_str(),
              id.c_str(), mid.c_str());
  std::printf("progress: tail -f %s/shard-*.err\nreport: %s once job %s has finished\n",
              sdir.c_str(), (out / "report.md").c_str(), mid.c_str());
  return 0;
}

// `bench SUITE --slurm --shards N`: writes DIR/slurm/{bench_array,merge}.sbatch from the
// templates; with --submit submits both (the merge afterok the array) and prints the job ids
// and the command to watch them.
int write_slurm_jobs(const usvsim::SuiteSpec& suite, const BenchArgs& a) {
  namespace fs = std::filesystem;
  const fs::path tdir = a.slurm_templates.empty()
                            ? usvsim::cli::find_tool("slurm").value_or(fs::path("tools/slurm"))
                            : fs::path(a.slurm_templates);
  const fs::path out = fs::absolute(a.opt.out_dir).lexically_normal();
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::fprintf(stderr, "bench: cannot find the usvsim executable (/proc/self/exe)\n");
    return 1;
  }
  const std::string bench_args = slurm_bench_args(a.opt);
  const bool figures = !a.no_figures && a.opt.keep_telemetry;
  const int cpus = a.opt.jobs > 0 ? a.opt.jobs : 1;
  SlurmVars v;
  v.job_name = "usvsim-" + usvsim::safe_file_component(suite.name);
  v.shards = std::to_string(a.shards);
  v.cpus = std::to_string(cpus);
  for (const auto& s : a.sbatch_args) v.sbatch_extra += "#SBATCH " + s + "\n";
  for (const auto& s : a.slurm_setup) v.setup += s + "\n";
  if (const char* pp = std::getenv("USVSIM_PLUGIN_PATH"); pp != nullptr && *pp != '\0') {
    v.plugin_path_export = "export USVSIM_PLUGIN_PATH=" + sh_quote(pp);
  }
  v.usvsim = sh_quote(exe.string());
  v.suite = sh_quote(fs::absolute(suite.file).lexically_normal().string());
  v.bench_args = bench_args.empty() ? "" : bench_args.substr(1);
  v.merge_args = figures ? "" : "--no-figures";
  v.out = out.string();
  if (out.string().find_first_of(" \t\n'\"") != std::string::npos) {
    std::fprintf(stderr, "bench: --out %s: SLURM's --output cannot hold spaces or quotes\n",
                 out.c_str());
    return 2;
  }
  const fs::path sdir = out / "slurm";
  try {
    const std::string array_script = fill_slurm_template(tdir / "bench_array.sbatch.in", v);
    const std::string merge_script = fill_slurm_template(tdir / "merge.sbatch.in", v);
    fs::create_directories(sdir);
    usvsim::write_file_checked(sdir / "bench_array.sbatch", array_script);
    usvsim::write_file_checked(sdir / "merge.sbatch", merge_script);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench: %s\n", e.what());
    return 2;
  }
  const std::string arr = (sdir / "bench_array.sbatch").string();
  const std::string mrg = (sdir / "merge.sbatch").string();
  std::printf("slurm: %s (%d array tasks, %d cpus each)\nslurm: %s (merge)\n", arr.c_str(),
              a.shards, cpus, mrg.c_str());
  if (!a.submit) {
    std::printf(
        "submit with:\n  JOB=$(sbatch --parsable %s)\n  sbatch --dependency=afterok:$JOB %s\n"
        "or rerun with --submit\n",
        sh_quote(arr).c_str(), sh_quote(mrg).c_str());
    return 0;
  }
  return submit_slurm_jobs(arr, mrg, out, a.shards);
}

// `bench merge DIR... --out OUT`.
int run_merge(const MergeArgs& m) {
  if (m.dirs.empty() || m.out.empty()) {
    std::fprintf(stderr, "bench merge: usage: usvsim bench merge SHARD_DIR... --out OUT\n");
    return 2;
  }
  std::vector<std::filesystem::path> dirs(m.dirs.begin(), m.dirs.end());
  usvsim::MergedBench mb;
  try {
    mb = usvsim::merge_bench_shards(dirs, m.out);
  } catch (const usvsim::BenchMergeError& e) {
    std::fprintf(stderr, "bench merge: %s\n", e.what());
    return 2;
  } catch (const usvsim::ConfigError& e) {
    for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.str().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench merge: %s\n", e.what());
    return 1;
  }
  if (!m.quiet) {
    for (const auto& line : mb.progress) std::fprintf(stderr, "bench merge: %s\n", line.c_str());
  }
  mb.options.figures = !m.no_figures && mb.options.keep_telemetry;
  try {
    usvsim::write_bench_outputs(mb.suite, mb.options, mb.report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench merge: %s\n", e.what());
    return 1;
  }
  const bool figures_ok = figures_or_unlinked(mb.suite, mb.options, mb.report);
  std::printf("%s", usvsim::bench_summary_table(mb.report).c_str());
  std::printf(
      "%zu runs from %d shards, %d failed, %.1f s of shard wall time (longest %.1f s)\n"
      "report: %s\n",
      mb.report.runs.size(), mb.report.merged_shards, mb.report.failed, mb.report.wall_time_s,
      mb.report.longest_shard_s, (mb.options.out_dir / "report.md").c_str());
  if (mb.report.failed > 0) return 1;
  return figures_ok ? 0 : 1;
}

usvsim::cli::CommandRegistrar reg{
    "bench", 60, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto a = std::make_shared<BenchArgs>();
      auto* sub = app.add_subcommand(
          "bench", "Run a suite (cases x controllers x repetitions) and write a report");
      sub->add_option("SUITE", a->suite, "suite YAML file (e.g. scenarios/paper/suite.yaml)");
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
      sub->add_option("--shard", a->shard,
                      "K/N: run only shard K of N (plan index mod N = K-1); merge the shard "
                      "folders with `bench merge`");
      sub->add_flag("--slurm", a->slurm,
                    "write a SLURM array job (one task per shard) and a dependent merge job "
                    "to DIR/slurm instead of running");
      sub->add_option("--shards", a->shards, "with --slurm: number of shards (array tasks)");
      sub->add_flag("--submit", a->submit, "with --slurm: submit both jobs with sbatch");
      sub->add_option("--sbatch-arg", a->sbatch_args,
                      "with --slurm: an extra #SBATCH line, e.g. --partition=short (repeatable)");
      sub->add_option("--slurm-setup", a->slurm_setup,
                      "with --slurm: a shell line run before usvsim, e.g. 'module load gcc' "
                      "(repeatable)");
      sub->add_option("--slurm-templates", a->slurm_templates,
                      "with --slurm: folder of the job templates (default tools/slurm)");
      auto m = std::make_shared<MergeArgs>();
      auto* msub = sub->add_subcommand(
          "merge", "Merge the folders of `bench --shard K/N` into the outputs of one run");
      msub->add_option("DIR", m->dirs, "shard folders (required)");
      msub->add_option("--out", m->out, "output folder of the merged report (required)");
      msub->add_flag("--no-figures", m->no_figures, "skip tools/report.py");
      msub->add_flag("--quiet,-q", m->quiet, "no per-shard progress lines");
#ifdef USVSIM_HAVE_RENDER
      sub->add_flag("--video", a->video, "also render one run per case to DIR/videos/CASE.mp4");
      sub->add_option("--video-duration", a->video_duration, "s of each video (default 60)");
      sub->add_option("--video-controller", a->video_controller,
                      "controller of the videos (default: the first)");
#endif
      return [a, sub, m, msub]() -> int {
        // Exit codes: 0 ok, 1 a run failed, 2 bad input, 130 interrupted.
        using namespace usvsim::cli;
        if (msub->parsed()) return run_merge(*m);
        if (a->suite.empty()) {
          std::fprintf(stderr,
                       "bench: SUITE is required (usvsim bench SUITE ..., or usvsim bench merge "
                       "DIR... --out OUT)\n");
          return 2;
        }
        if (!a->shard.empty()) {
          if (!parse_shard(a->shard, a->opt.shard_index, a->opt.shard_count)) {
            std::fprintf(stderr,
                         "bench: --shard must be K/N with integers 1 <= K <= N (got '%s')\n",
                         a->shard.c_str());
            return 2;
          }
          if (a->slurm) {
            std::fprintf(stderr, "bench: --shard and --slurm exclude each other\n");
            return 2;
          }
        }
        if (a->slurm && a->shards < 1) {
          std::fprintf(stderr, "bench: --slurm needs --shards N with N >= 1 (got %d)\n", a->shards);
          return 2;
        }
        if (!a->slurm && (sub->get_option("--shards")->count() > 0 || a->submit ||
                          !a->sbatch_args.empty() || !a->slurm_setup.empty())) {
          std::fprintf(stderr,
                       "bench: --shards, --submit, --sbatch-arg and --slurm-setup go with "
                       "--slurm\n");
          return 2;
        }
        if (sub->get_option("--repeats")->count() > 0) {
          if (!check_integer_in("bench", "--repeats", a->repeats, 1,
                                static_cast<int64_t>(usvsim::kMaxPlannedRuns)))
            return 2;
          a->opt.repeats = static_cast<int>(a->repeats);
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
        try {
          (void)usvsim::plan_bench(suite, a->opt);  // its size is bounded
        } catch (const usvsim::BenchPlanError& e) {
          std::fprintf(stderr, "bench: %s: %s\n", a->suite.c_str(), e.what());
          return 2;
        }
        if (a->slurm) return write_slurm_jobs(suite, *a);
        {
          // A manifest left from an earlier run must not describe this one.
          std::error_code ec;
          std::filesystem::remove(a->opt.out_dir / "shard.json", ec);
        }
        a->opt.figures = !a->no_figures && a->opt.keep_telemetry;
        const auto report = usvsim::run_bench(suite, a->opt);
        if (report.interrupted) a->opt.figures = false;  // no figures are drawn then
        try {
          usvsim::write_bench_outputs(suite, a->opt, report);
          // Last: a shard.json means every other output of the folder was written.
          usvsim::write_shard_manifest(suite, a->opt, report);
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
        bool figures_ok = figures_or_unlinked(suite, a->opt, report);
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
