// Sharded benchmarks: the manifest each shard folder carries (shard.json) and the merge of
// shard folders into the outputs of one unsharded run.
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "shard_manifest_check.hpp"
#include "usvsim/bench.hpp"
#include "usvsim/bench_stats.hpp"
#include "usvsim/outside_text.hpp"
#include "usvsim/telemetry.hpp"

namespace usvsim {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 3: a metric without data is null.
constexpr const char* kFormat = "usvsim-bench-shard/3";

// Doubles travel as C99 hex floats (exact, which JSON numbers are not); a metric without data
// (NaN) is null.
std::string hexf(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// A metric: its hex float, or null without data (NaN; JSON has no NaN).
json metric_json(double v) { return std::isfinite(v) ? json(hexf(v)) : json(nullptr); }

// The value of a field that check_shard_manifest has checked.
double unhexf(const json& j) {
  if (j.is_null()) return kNoData;
  return std::strtod(j.get_ref<const std::string&>().c_str(), nullptr);
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string run_key(const json& r) {
  return r.at("case").get<std::string>() + "/" + r.at("controller").get<std::string>() + " rep" +
         std::to_string(r.at("repetition").get<int>());
}

std::string list_some(const std::vector<std::string>& items, size_t max_items = 20) {
  std::string s;
  for (size_t i = 0; i < items.size() && i < max_items; ++i) s += (i ? ", " : "") + items[i];
  if (items.size() > max_items)
    s += ", ... and " + std::to_string(items.size() - max_items) + " more";
  return s;
}

// Links (or, across file systems, copies) a run folder into the merged output.
void copy_run_dir(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove_all(to, ec);
  if (!fs::exists(from)) return;  // --no-telemetry runs may have no folder
  fs::create_directories(to.parent_path());
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::create_hard_links, ec);
  if (ec) {
    fs::remove_all(to, ec);
    ec.clear();
    fs::copy(from, to, fs::copy_options::recursive, ec);
    if (ec) {
      throw std::runtime_error("cannot copy " + from.string() + " to " + to.string() + ": " +
                               ec.message());
    }
  }
}

// The bytes of a scenario file and of the `base:` files it inherits from (resolved like the
// loader: relative to the file that names them), at most 16 levels.
void add_with_bases(std::ostringstream& s, const fs::path& file, int depth = 0) {
  const std::string b = file_bytes(file);
  s << "file " << b.size() << "\n" << b << "\n";
  if (depth >= 16) return;
  try {
    const YAML::Node n = YAML::Load(b);
    if (n.IsMap() && n["base"] && n["base"].IsScalar()) {
      add_with_bases(s, file.parent_path() / n["base"].as<std::string>(), depth + 1);
    }
  } catch (const YAML::Exception&) {
    // A malformed file: its bytes are in the identity; its runs fail with the loader's error.
  }
}

}  // namespace

std::string suite_identity(const SuiteSpec& suite, const BenchOptions& options) {
  std::ostringstream s;
  s << "usvsim " << USVSIM_VERSION << "\n"
    << "name " << suite.name << "\nseed " << suite.seed << "\nrepetitions " << suite.repetitions
    << "\nduration " << (suite.duration ? hexf(*suite.duration) : "-") << "\n";
  for (const auto& c : suite.cases) {
    s << "case " << c.name << "\n";
    add_with_bases(s, c.scenario);
    // The vessel and map the case resolves to (a change there changes every run).
    try {
      const ScenarioSpec spec = load_scenario(c.scenario);
      s << "vessel\n" << file_bytes(spec.vessel) << "\n";
      if (spec.mission && spec.mission->map) s << "map\n" << file_bytes(*spec.mission->map) << "\n";
    } catch (const std::exception&) {
      // An invalid case: its runs fail with the loader's message, the identity has its bytes.
    }
  }
  for (const auto& c : suite.controllers) {
    const std::string b = file_bytes(c.file);
    s << "controller " << c.name << " " << b.size() << "\n" << b << "\n";
  }
  s << "repeats " << options.repeats.value_or(suite.repetitions) << "\nfilter " << options.filter
    << "\nrun_duration " << (options.duration ? hexf(*options.duration) : "-") << "\n";
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(stats::fnv1a(s.str())));
  return buf;
}

void write_shard_manifest(const SuiteSpec& suite, const BenchOptions& options,
                          const BenchReport& report) {
  json m;
  m["format"] = kFormat;
  m["usvsim_version"] = USVSIM_VERSION;
  m["suite_identity"] = suite_identity(suite, options);
  m["suite_name"] = suite.name;
  m["suite_file"] = suite.file.string();
  m["suite_file_absolute"] = fs::absolute(suite.file).lexically_normal().string();
  m["shard"] = options.shard_index;
  m["shards"] = options.shard_count;
  BenchOptions unsharded = options;
  unsharded.shard_count = 1;
  m["planned_runs"] = plan_bench(suite, unsharded).size();
  m["repeats"] = options.repeats.value_or(suite.repetitions);
  m["filter"] = options.filter;
  m["duration"] = options.duration ? json(hexf(*options.duration)) : json(nullptr);
  m["keep_telemetry"] = options.keep_telemetry;
  m["timeout_s"] = options.timeout_s;
  m["complete"] = !report.interrupted;
  m["wall_time_s"] = report.wall_time_s;
  json runs = json::array();
  for (const auto& r : report.runs) {
    const auto& x = r.result.metrics;
    json sat = json::array();
    for (const double v : x.saturation_fraction) sat.push_back(metric_json(v));
    json metrics = {
        {"saturation_fraction", sat}, {"collisions", x.collisions}, {"completed", x.completed}};
    for (const auto& md : kRunMetricFields)
      metrics[std::string(md.name)] = metric_json(x.*md.member);
    runs.push_back({
        {"index", r.plan_index},
        {"case", r.case_name},
        {"controller", r.controller_name},
        {"repetition", r.repetition},
        {"seed", r.seed},
        {"run_dir", fs::relative(r.run_dir, options.out_dir).generic_string()},
        {"plugin", r.result.controller},
        {"scenario", r.result.scenario},
        {"sim_time_s", hexf(r.result.sim_time_s)},
        {"wall_time_s", hexf(r.result.wall_time_s)},
        {"completed", r.result.completed},
        {"failed", r.result.failed},
        {"reason", r.result.failure_reason},
        {"metrics", metrics},
    });
  }
  m["runs"] = runs;
  write_file_checked(options.out_dir / "shard.json", m.dump(1) + "\n");
}

namespace {

// The manifests of the shard folders, in the order given.
std::vector<json> read_manifests(const std::vector<fs::path>& shard_dirs, const fs::path& out_dir) {
  std::vector<json> manifests;
  for (const auto& d : shard_dirs) {
    const fs::path f = d / "shard.json";
    if (!fs::is_regular_file(f)) {
      throw BenchMergeError(d.string() +
                            ": no shard.json (not an output folder of `usvsim bench`)");
    }
    try {
      manifests.push_back(json::parse(file_bytes(f)));
    } catch (const json::exception& e) {
      throw BenchMergeError(f.string() + ": unreadable manifest: " + e.what());
    }
    try {
      check_shard_manifest(manifests.back(), f.string(), kMaxPlannedRuns);
    } catch (const std::invalid_argument& e) {
      throw BenchMergeError(e.what());
    }
    std::error_code ec;
    if (fs::equivalent(d, out_dir, ec)) {
      throw BenchMergeError("--out " + out_dir.string() + " is the shard folder " + d.string() +
                            ": merge into a different folder");
    }
  }
  return manifests;
}

// All shards of the same usvsim (this one), suite and plan.
void check_same_plan(const std::vector<json>& manifests, const std::vector<fs::path>& shard_dirs) {
  const json& m0 = manifests[0];
  const auto field = [](const json& m, const char* k) { return m.at(k).dump(); };
  for (size_t i = 1; i < manifests.size(); ++i) {
    for (const char* k : {"usvsim_version", "suite_identity", "shards", "planned_runs"}) {
      if (field(manifests[i], k) != field(m0, k)) {
        throw BenchMergeError("shards of different " +
                              std::string(std::string(k) == "usvsim_version" ? "usvsim versions"
                                                                             : "suites or plans") +
                              ": " + shard_dirs[0].string() + " has " + k + " " + field(m0, k) +
                              ", " + shard_dirs[i].string() + " has " + field(manifests[i], k));
      }
    }
  }
  if (m0.at("usvsim_version").get<std::string>() != USVSIM_VERSION) {
    throw BenchMergeError("the shards were run by usvsim " +
                          m0.at("usvsim_version").get<std::string>() +
                          ", this is usvsim " USVSIM_VERSION ": merge with the same version");
  }
}

// Each shard once: shard number -> index of its manifest.
std::map<int, size_t> shard_numbers(const std::vector<json>& manifests,
                                    const std::vector<fs::path>& shard_dirs, int n_shards) {
  std::map<int, size_t> shard_of;
  for (size_t i = 0; i < manifests.size(); ++i) {
    const int k = manifests[i].at("shard").get<int>();
    const auto [it, fresh] = shard_of.emplace(k, i);
    if (!fresh) {
      throw BenchMergeError("shard " + std::to_string(k) + "/" + std::to_string(n_shards) +
                            " given twice: " + shard_dirs[it->second].string() + " and " +
                            shard_dirs[i].string());
    }
  }
  return shard_of;
}

// Every run of the plan at most once: plan index -> index of the manifest that has it (-1: none).
std::vector<int> run_owners(const std::vector<json>& manifests,
                            const std::vector<fs::path>& shard_dirs, size_t planned) {
  std::vector<int> owner(planned, -1);
  std::vector<std::string> duplicated;
  for (size_t i = 0; i < manifests.size(); ++i) {
    for (const auto& r : manifests[i].at("runs")) {
      const auto idx = r.at("index").get<size_t>();
      if (idx >= planned) {
        throw BenchMergeError(shard_dirs[i].string() + ": run index " + std::to_string(idx) +
                              " outside the plan of " + std::to_string(planned) + " runs");
      }
      if (owner[idx] >= 0) {
        duplicated.push_back(run_key(r) + " (in " +
                             shard_dirs[static_cast<size_t>(owner[idx])].string() + " and " +
                             shard_dirs[i].string() + ")");
      } else {
        owner[idx] = static_cast<int>(i);
      }
    }
  }
  if (!duplicated.empty()) {
    throw BenchMergeError(std::to_string(duplicated.size()) +
                          " run(s) duplicated: " + list_some(duplicated));
  }
  return owner;
}

// The suite, from the file the shards recorded, and the options they ran with; it must still
// be the suite they ran.
void load_recorded_suite(const json& m0, const fs::path& out_dir, MergedBench& mb) {
  fs::path suite_file = m0.at("suite_file").get<std::string>();
  const fs::path suite_abs = m0.at("suite_file_absolute").get<std::string>();
  std::error_code ec;
  if (!fs::exists(suite_file) || !fs::equivalent(suite_file, suite_abs, ec)) suite_file = suite_abs;
  if (!fs::exists(suite_file)) {
    throw BenchMergeError("the shards' suite " + suite_abs.string() +
                          " is not there: merge where the suite and its files are");
  }
  mb.suite = load_suite(suite_file);
  mb.options.out_dir = out_dir;
  mb.options.repeats = m0.at("repeats").get<int>();
  mb.options.filter = m0.at("filter").get<std::string>();
  if (!m0.at("duration").is_null()) mb.options.duration = unhexf(m0.at("duration"));
  mb.options.keep_telemetry = m0.at("keep_telemetry").get<bool>();
  mb.options.timeout_s = m0.at("timeout_s").get<double>();
  if (suite_identity(mb.suite, mb.options) != m0.at("suite_identity").get<std::string>()) {
    throw BenchMergeError("the suite " + suite_file.string() +
                          " (or a scenario or controller file it names) changed since the "
                          "shards ran: its identity no longer matches theirs");
  }
}

// One line per shard of the plan (its folder, runs and state, or "missing").
std::vector<std::string> shard_progress(const std::vector<json>& manifests,
                                        const std::vector<fs::path>& shard_dirs,
                                        const std::map<int, size_t>& shard_of, int n_shards) {
  std::vector<std::string> progress;
  for (int k = 1; k <= n_shards; ++k) {
    const auto it = shard_of.find(k);
    if (it == shard_of.end()) {
      progress.push_back("shard " + std::to_string(k) + "/" + std::to_string(n_shards) +
                         ": missing");
      continue;
    }
    const json& m = manifests[it->second];
    progress.push_back("shard " + std::to_string(k) + "/" + std::to_string(n_shards) + ": " +
                       shard_dirs[it->second].string() + ", " +
                       std::to_string(m.at("runs").size()) + " runs" +
                       (m.at("complete").get<bool>() ? ", done" : ", INTERRUPTED") + " (" +
                       std::to_string(static_cast<int>(m.at("wall_time_s").get<double>())) + " s)");
  }
  return progress;
}

// Every run of the plan there, or an error naming the missing runs and the shards to blame.
void check_no_run_missing(const std::vector<BenchRun>& plan, const std::vector<int>& owner,
                          const std::vector<std::string>& progress, int n_shards) {
  std::vector<std::string> missing;
  for (size_t i = 0; i < plan.size(); ++i) {
    if (owner[i] < 0) {
      missing.push_back(plan[i].case_name + "/" + plan[i].controller_name + " rep" +
                        std::to_string(plan[i].repetition) + " (shard " +
                        std::to_string(i % static_cast<size_t>(n_shards) + 1) + "/" +
                        std::to_string(n_shards) + ")");
    }
  }
  if (missing.empty()) return;
  std::string why;
  for (const auto& line : progress) {
    if (line.find(": missing") != std::string::npos ||
        line.find("INTERRUPTED") != std::string::npos) {
      why += "; " + line;
    }
  }
  throw BenchMergeError(std::to_string(missing.size()) + " of " + std::to_string(plan.size()) +
                        " run(s) missing: " + list_some(missing) + why);
}

// A run's result and metrics as write_shard_manifest recorded them.
void read_run_result(const json& r, RunResult& res) {
  res.controller = clean_line(r.at("plugin").get<std::string>());
  res.scenario = clean_line(r.at("scenario").get<std::string>());
  res.sim_time_s = unhexf(r.at("sim_time_s"));
  res.wall_time_s = unhexf(r.at("wall_time_s"));
  res.completed = r.at("completed").get<bool>();
  res.failed = r.at("failed").get<bool>();
  res.failure_reason = clean_line(r.at("reason").get<std::string>(), 1u << 16);
  const json& x = r.at("metrics");
  for (const auto& md : kRunMetricFields)
    res.metrics.*md.member = unhexf(x.at(std::string(md.name)));
  for (const auto& v : x.at("saturation_fraction")) {
    res.metrics.saturation_fraction.push_back(unhexf(v));
  }
  res.metrics.collisions = x.at("collisions").get<int>();
  res.metrics.completed = x.at("completed").get<bool>();
}

// The merged report, in plan order, with each run's folder under out_dir.
void merge_runs(const std::vector<json>& manifests, const std::vector<fs::path>& shard_dirs,
                const std::vector<BenchRun>& plan, const std::vector<int>& owner,
                BenchReport& rep) {
  const size_t planned = plan.size();
  rep.planned = planned;
  rep.merged_shards = static_cast<int>(manifests.size());
  for (const auto& m : manifests) {
    const double w = m.at("wall_time_s").get<double>();
    rep.wall_time_s += w;
    rep.longest_shard_s = std::max(rep.longest_shard_s, w);
  }
  std::vector<const json*> run_of(planned, nullptr);
  for (const auto& m : manifests) {
    for (const auto& r : m.at("runs")) run_of[r.at("index").get<size_t>()] = &r;
  }
  for (size_t i = 0; i < planned; ++i) {
    const json& r = *run_of[i];
    BenchRun run = plan[i];
    if (r.at("case").get<std::string>() != run.case_name ||
        r.at("controller").get<std::string>() != run.controller_name ||
        r.at("repetition").get<int>() != run.repetition ||
        r.at("seed").get<uint64_t>() != run.seed) {
      throw BenchMergeError("run " + std::to_string(i) + " of " +
                            shard_dirs[static_cast<size_t>(owner[i])].string() + " is " +
                            run_key(r) + ", the plan has another run there");
    }
    RunResult& res = run.result;
    res.seed = run.seed;
    read_run_result(r, res);
    const fs::path rel = r.at("run_dir").get<std::string>();
    if (rel.is_absolute() || rel.lexically_normal().string().rfind("..", 0) == 0) {
      throw BenchMergeError("run " + run_key(r) + ": run_dir " + rel.string() +
                            " leaves its shard folder");
    }
    copy_run_dir(shard_dirs[static_cast<size_t>(owner[i])] / rel, run.run_dir);
    rep.failed += res.failed ? 1 : 0;
    rep.runs.push_back(std::move(run));
  }
}

}  // namespace

MergedBench merge_bench_shards(const std::vector<fs::path>& shard_dirs, const fs::path& out_dir) {
  if (shard_dirs.empty()) throw BenchMergeError("no shard folders given");
  const std::vector<json> manifests = read_manifests(shard_dirs, out_dir);
  MergedBench mb;
  try {
    check_same_plan(manifests, shard_dirs);
    const json& m0 = manifests[0];
    const int n_shards = m0.at("shards").get<int>();
    const auto planned = m0.at("planned_runs").get<size_t>();
    const std::map<int, size_t> shard_of = shard_numbers(manifests, shard_dirs, n_shards);
    const std::vector<int> owner = run_owners(manifests, shard_dirs, planned);
    load_recorded_suite(m0, out_dir, mb);
    const std::vector<BenchRun> plan = plan_bench(mb.suite, mb.options);
    if (plan.size() != planned) {
      throw BenchMergeError("the suite now plans " + std::to_string(plan.size()) +
                            " runs, the shards " + std::to_string(planned));
    }
    mb.progress = shard_progress(manifests, shard_dirs, shard_of, n_shards);
    check_no_run_missing(plan, owner, mb.progress, n_shards);
    merge_runs(manifests, shard_dirs, plan, owner, mb.report);
  } catch (const json::exception& e) {
    throw BenchMergeError(std::string("malformed shard.json: ") + e.what());
  }
  return mb;
}

}  // namespace usvsim
