// Sharded benchmarks: a tiny suite (2 cases x 2 controllers x 2 repetitions, 20 s runs) run
// once unsharded and as 3 shards merged with `usvsim bench merge` gives the same results.csv,
// summary.csv and stats.csv byte for byte and the same report.md apart from its wall-time
// lines; merges of incomplete, duplicated or mismatched shard sets are refused (exit 2) with
// the runs or folders named; bad --shard/--slurm values are exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "support/cli.hpp"

namespace {

using namespace usvsim_test;

// A two-case, two-controller suite with absolute paths, in DIR/tiny.yaml.
fs::path tiny_suite(const fs::path& dir) {
  const fs::path p = kSrc / "scenarios/paper";
  std::ofstream f(dir / "tiny.yaml");
  f << "name: tiny\nrepetitions: 2\nseed: 1\ncases:\n"
    << "  - {name: calm, scenario: " << (p / "calm.yaml").string() << "}\n"
    << "  - {name: current, scenario: " << (p / "current.yaml").string() << "}\n"
    << "controllers:\n"
    << "  - {name: adrc, file: " << (p / "controllers/adrc.yaml").string() << "}\n"
    << "  - {name: pid, file: " << (p / "controllers/pid.yaml").string() << "}\n";
  return dir / "tiny.yaml";
}

// report.md without the lines that carry wall times (the only allowed difference).
std::string report_without_wall_time(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    // Blank lines too: the merged report's extra paragraph comes with one.
    if (line.empty() || line.rfind("usvsim ", 0) == 0 || line.rfind("Merged from ", 0) == 0) {
      continue;
    }
    out += line + "\n";
  }
  return out;
}

TEST(BenchShard, ThreeShardsMergeToTheUnshardedResults) {
  const fs::path d = tmp("three");
  const std::string suite = tiny_suite(d).string();
  const std::string common = suite + " --duration 20 --jobs 2 --no-figures --quiet ";
  ASSERT_EQ(usvsim("bench " + common + "--out " + (d / "full").string(), d / "full.log"), 0)
      << slurp(d / "full.log");
  for (int k = 1; k <= 3; ++k) {
    const std::string s = "s" + std::to_string(k);
    ASSERT_EQ(
        usvsim("bench " + common + "--shard " + std::to_string(k) + "/3 --out " + (d / s).string(),
               d / (s + ".log")),
        0)
        << slurp(d / (s + ".log"));
  }
  // Each shard holds plan indices i with i % 3 == k - 1, and records the same suite identity.
  std::set<size_t> all;
  std::string identity;
  for (int k = 1; k <= 3; ++k) {
    const auto m = nlohmann::json::parse(slurp(d / ("s" + std::to_string(k)) / "shard.json"));
    EXPECT_EQ(m.at("shard").get<int>(), k);
    EXPECT_EQ(m.at("shards").get<int>(), 3);
    EXPECT_EQ(m.at("planned_runs").get<size_t>(), 8u);
    if (identity.empty()) identity = m.at("suite_identity").get<std::string>();
    EXPECT_EQ(m.at("suite_identity").get<std::string>(), identity);
    for (const auto& r : m.at("runs")) {
      const auto i = r.at("index").get<size_t>();
      EXPECT_EQ(i % 3, static_cast<size_t>(k - 1));
      EXPECT_TRUE(all.insert(i).second);
    }
  }
  EXPECT_EQ(all.size(), 8u);

  const fs::path out = d / "merged";
  ASSERT_EQ(usvsim("bench merge " + (d / "s3").string() + " " + (d / "s1").string() + " " +
                       (d / "s2").string() + " --no-figures --out " + out.string(),
                   d / "merge.log"),
            0)
      << slurp(d / "merge.log");
  EXPECT_NE(slurp(d / "merge.log").find("shard 2/3"), std::string::npos) << slurp(d / "merge.log");
  const std::string a = slurp(d / "full/results.csv"), b = slurp(out / "results.csv");
  // 8 runs + header, and no wall-time field in results.csv: the files must be equal.
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 9);
  EXPECT_EQ(a, b);
  EXPECT_EQ(slurp(d / "full/summary.csv"), slurp(out / "summary.csv"));
  EXPECT_EQ(slurp(d / "full/stats.csv"), slurp(out / "stats.csv"));
  EXPECT_EQ(report_without_wall_time(d / "full/report.md"),
            report_without_wall_time(out / "report.md"));
  EXPECT_NE(slurp(out / "report.md").find("Merged from 3 shards"), std::string::npos);
  // The run folders come along (figures read their telemetry).
  EXPECT_EQ(slurp(d / "full/runs/current/pid/rep1/telemetry.csv"),
            slurp(out / "runs/current/pid/rep1/telemetry.csv"));
}

TEST(BenchShard, MergeRefusesIncompleteDuplicatedOrMismatchedShards) {
  const fs::path d = tmp("refuse");
  const std::string suite = tiny_suite(d).string();
  const std::string common = suite + " --repeats 1 --duration 5 --jobs 2 --no-figures --quiet ";
  for (int k = 1; k <= 2; ++k) {
    ASSERT_EQ(usvsim("bench " + common + "--shard " + std::to_string(k) + "/2 --out " +
                         (d / ("s" + std::to_string(k))).string(),
                     d / "run.log"),
              0)
        << slurp(d / "run.log");
  }
  const std::string s1 = (d / "s1").string(), s2 = (d / "s2").string();
  const fs::path log = d / "merge.log";
  // A missing shard: the runs it holds are named.
  EXPECT_EQ(usvsim("bench merge " + s1 + " --out " + (d / "m").string(), log), 2);
  EXPECT_NE(slurp(log).find("2 of 4 run(s) missing: calm/pid rep0 (shard 2/2)"), std::string::npos)
      << slurp(log);
  // The same shard twice.
  EXPECT_EQ(usvsim("bench merge " + s1 + " " + s1 + " " + s2 + " --out " + (d / "m").string(), log),
            2);
  EXPECT_NE(slurp(log).find("given twice"), std::string::npos) << slurp(log);
  // A shard of another plan (another duration): a different suite identity.
  ASSERT_EQ(usvsim("bench " + suite + " --repeats 1 --duration 6 --jobs 2 --no-figures --quiet " +
                       "--shard 2/2 --out " + (d / "other").string(),
                   d / "run.log"),
            0);
  EXPECT_EQ(
      usvsim("bench merge " + s1 + " " + (d / "other").string() + " --out " + (d / "m").string(),
             log),
      2);
  EXPECT_NE(slurp(log).find("shards of different suites"), std::string::npos) << slurp(log);
  // A shard of another usvsim version.
  fs::copy(d / "s2", d / "oldver", fs::copy_options::recursive);
  {
    std::string j = slurp(d / "oldver/shard.json");
    const std::string key = "\"usvsim_version\": \"";
    const auto p = j.find(key);
    ASSERT_NE(p, std::string::npos);
    j.replace(p + key.size(), j.find('"', p + key.size()) - p - key.size(), "0.0.1");
    std::ofstream(d / "oldver/shard.json") << j;
  }
  EXPECT_EQ(
      usvsim("bench merge " + s1 + " " + (d / "oldver").string() + " --out " + (d / "m").string(),
             log),
      2);
  EXPECT_NE(slurp(log).find("usvsim versions"), std::string::npos) << slurp(log);
  // A folder that is no shard.
  EXPECT_EQ(usvsim("bench merge " + s1 + " " + d.string() + " --out " + (d / "m").string(), log),
            2);
  EXPECT_NE(slurp(log).find("no shard.json"), std::string::npos) << slurp(log);
  // The complete set merges.
  EXPECT_EQ(
      usvsim("bench merge " + s2 + " " + s1 + " --no-figures --out " + (d / "m").string(), log), 0)
      << slurp(log);
}

TEST(BenchShard, BadShardAndSlurmValuesAreExit2) {
  const fs::path d = tmp("bad");
  const std::string suite = tiny_suite(d).string();
  const fs::path log = d / "log";
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", "1/"}) {
    EXPECT_EQ(
        usvsim("bench " + suite + " --quiet --out " + (d / "o").string() + " --shard " + bad, log),
        2)
        << bad;
    EXPECT_NE(slurp(log).find("--shard must be K/N"), std::string::npos) << slurp(log);
  }
  EXPECT_EQ(usvsim("bench " + suite + " --slurm --out " + (d / "o").string(), log), 2);
  EXPECT_NE(slurp(log).find("--slurm needs --shards"), std::string::npos) << slurp(log);
  EXPECT_EQ(usvsim("bench " + suite + " --shards 4 --out " + (d / "o").string(), log), 2);
  EXPECT_EQ(usvsim("bench merge --out " + (d / "o").string(), log), 2);  // no folders
  EXPECT_EQ(usvsim("bench", log), 2);
}

// `bench merge` checks every field of a shard.json as the loader checks a scenario: a tampered
// value is refused (exit 2) with the file and the field named, before any of it is used.
TEST(BenchShard, MergeRefusesTamperedValuesNamingFileAndField) {
  const fs::path d = tmp("tampered");
  const std::string suite = tiny_suite(d).string();
  ASSERT_EQ(usvsim("bench " + suite + " --repeats 1 --duration 3 --filter calm/pid --jobs 1 " +
                       "--no-figures --quiet --out " + (d / "s").string(),
                   d / "run.log"),
            0)
      << slurp(d / "run.log");
  const auto good = nlohmann::json::parse(slurp(d / "s/shard.json"));
  struct Tamper {
    const char* field;  // as the message names it
    std::function<void(nlohmann::json&)> change;
    const char* literal;  // replaces the string "@" in the dump: numbers JSON can hold
    const char* why;
  };
  const std::vector<Tamper> tampers{
      {"runs[0].metrics.rms_xte_m", [](auto& j) { j["runs"][0]["metrics"]["rms_xte_m"] = "nan"; },
       nullptr, "expected a finite hex float string or null (no data), got \"nan\""},
      {"runs[0].metrics.motor_Ah", [](auto& j) { j["runs"][0]["metrics"]["motor_Ah"] = "inf"; },
       nullptr, "expected a finite hex float"},
      {"runs[0].metrics.total_Ah", [](auto& j) { j["runs"][0]["metrics"]["total_Ah"] = 1.5; },
       nullptr, "expected a finite hex float"},
      {"runs[0].index", [](auto& j) { j["runs"][0]["index"] = "@"; }, "1180591620717411303424",
       "expected an integer in [0, 0]"},  // 2^70
      {"runs[0].index", [](auto& j) { j["runs"][0]["index"] = 0.5; }, nullptr,
       "expected an integer in [0, 0], got 0.5"},
      {"runs[0].repetition", [](auto& j) { j["runs"][0]["repetition"] = -1; }, nullptr,
       "expected an integer in [0, "},
      {"runs[0].seed", [](auto& j) { j["runs"][0]["seed"] = "12"; }, nullptr,
       "expected an integer"},
      {"runs[0].metrics.saturation_fraction[0]",
       [](auto& j) { j["runs"][0]["metrics"]["saturation_fraction"][0] = "0x1p+1"; }, nullptr,
       "the value 0x1p+1 (2) is above 1"},
      {"runs[0].failed", [](auto& j) { j["runs"][0].erase("failed"); }, nullptr, "missing"},
      {"planned_runs", [](auto& j) { j["planned_runs"] = "@"; }, "1e30", "expected an integer"},
      {"wall_time_s", [](auto& j) { j["wall_time_s"] = -1.0; }, nullptr,
       "expected a number of seconds in [0, 1e9], got -1.0"},
      {"timeout_s", [](auto& j) { j["timeout_s"] = "@"; }, "1e300", "expected a number of seconds"},
  };
  for (const auto& t : tampers) {
    nlohmann::json j = good;
    t.change(j);
    std::string text = j.dump(1);
    if (t.literal != nullptr) {
      const auto p = text.find("\"@\"");
      ASSERT_NE(p, std::string::npos);
      text.replace(p, 3, t.literal);
    }
    const fs::path bad = d / "bad";
    fs::remove_all(bad);
    fs::create_directories(bad);
    std::ofstream(bad / "shard.json") << text;
    const fs::path log = d / "merge.log";
    EXPECT_EQ(
        usvsim("bench merge " + bad.string() + " --no-figures --out " + (d / "m").string(), log), 2)
        << t.field << ": " << slurp(log);
    const std::string expect = (bad / "shard.json").string() + ": " + t.field + ": " + t.why;
    EXPECT_NE(slurp(log).find(expect), std::string::npos) << expect << "\n" << slurp(log);
  }
  // The shard as written merges.
  EXPECT_EQ(
      usvsim("bench merge " + (d / "s").string() + " --no-figures --out " + (d / "m").string(),
             d / "merge.log"),
      0)
      << slurp(d / "merge.log");
}

// --repeats and the plan are bounded: a clear error that gives the limit, exit 2, instead of
// running out of memory.
TEST(BenchShard, RepeatsAndThePlanAreBounded) {
  const fs::path d = tmp("bounded");
  const std::string suite = tiny_suite(d).string();
  const fs::path log = d / "log";
  EXPECT_EQ(
      usvsim("bench " + suite + " --quiet --out " + (d / "o").string() + " --repeats 100000000",
             log),
      2);
  EXPECT_NE(slurp(log).find("--repeats must be an integer in [1, 100000]"), std::string::npos)
      << slurp(log);
  // 4 pairs x 50000 repetitions: each bound alone holds, the plan does not.
  EXPECT_EQ(
      usvsim("bench " + suite + " --quiet --out " + (d / "o").string() + " --repeats 50000", log),
      2);
  EXPECT_NE(slurp(log).find("4 case x controller pair(s) x 50000 repetitions (200000 runs), "
                            "more than the 100000 runs a bench may plan"),
            std::string::npos)
      << slurp(log);
}

TEST(BenchShard, SlurmWritesAnArrayJobAndADependentMerge) {
  const fs::path d = tmp("slurm");
  const std::string suite = tiny_suite(d).string();
  const fs::path log = d / "log";
  ASSERT_EQ(usvsim("bench " + suite + " --slurm --shards 4 --jobs 2 --duration 20 " +
                       "--sbatch-arg=--partition=short --slurm-setup 'module load gcc' --out " +
                       (d / "o").string(),
                   log),
            0)
      << slurp(log);
  const std::string arr = slurp(d / "o/slurm/bench_array.sbatch");
  const std::string mrg = slurp(d / "o/slurm/merge.sbatch");
  EXPECT_NE(arr.find("#SBATCH --array=1-4\n"), std::string::npos) << arr;
  EXPECT_NE(arr.find("#SBATCH --cpus-per-task=2\n"), std::string::npos) << arr;
  EXPECT_NE(arr.find("#SBATCH --partition=short\n"), std::string::npos) << arr;
  EXPECT_NE(arr.find("module load gcc\n"), std::string::npos) << arr;
  EXPECT_NE(arr.find("--shard \"$K/4\""), std::string::npos) << arr;
  EXPECT_NE(arr.find("--duration 20"), std::string::npos) << arr;
  EXPECT_NE(mrg.find("bench merge"), std::string::npos) << mrg;
  EXPECT_NE(slurp(log).find("--dependency=afterok:"), std::string::npos) << slurp(log);
  // Both scripts are valid bash.
  EXPECT_EQ(std::system(("bash -n " + (d / "o/slurm/bench_array.sbatch").string() + " && bash -n " +
                         (d / "o/slurm/merge.sbatch").string())
                            .c_str()),
            0);
}

}  // namespace
