// The batch runner's pure parts (usvsim/bench.hpp), without running a simulation: the plan a
// suite expands to, the summary table and the output files written from a report with known
// numbers, and the suite identity that sharded runs are matched by.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "usvsim/bench.hpp"
#include "usvsim/metrics.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using usvsim_test::slurp;

namespace {

usvsim::SuiteSpec suite_of(int cases, int controllers, int repetitions, uint64_t seed = 11) {
  usvsim::SuiteSpec s;
  s.file = "suite.yaml";
  s.name = "t";
  s.repetitions = repetitions;
  s.seed = seed;
  const char* case_names[] = {"calm", "current", "waves"};
  const char* ctrl_names[] = {"pid", "adrc", "adrc_model"};
  for (int i = 0; i < cases; ++i) {
    s.cases.push_back({case_names[i], std::string(case_names[i]) + ".yaml"});
  }
  for (int i = 0; i < controllers; ++i) {
    s.controllers.push_back({ctrl_names[i], std::string(ctrl_names[i]) + ".yaml"});
  }
  return s;
}

TEST(PlanBench, CasesTimesControllersTimesRepetitionsInSuiteOrder) {
  const auto suite = suite_of(2, 3, 4);
  usvsim::BenchOptions o;
  o.out_dir = "out";
  const auto plan = usvsim::plan_bench(suite, o);
  ASSERT_EQ(plan.size(), 24U);
  size_t i = 0;
  for (const auto& c : suite.cases) {
    for (const auto& k : suite.controllers) {
      for (int rep = 0; rep < 4; ++rep, ++i) {
        const auto& r = plan[i];
        EXPECT_EQ(r.plan_index, i);
        EXPECT_EQ(r.case_name, c.name);
        EXPECT_EQ(r.controller_name, k.name);
        EXPECT_EQ(r.repetition, rep);
        // Repetition i runs with seed + i for every controller: the comparison is paired
        // (same sea, same sensor noise stream seeds) across controllers.
        EXPECT_EQ(r.seed, 11U + static_cast<uint64_t>(rep));
        EXPECT_EQ(r.scenario, c.scenario);
        EXPECT_EQ(r.controller_file, k.file);
        EXPECT_EQ(r.run_dir,
                  fs::path("out/runs") / c.name / k.name / ("rep" + std::to_string(rep)));
      }
    }
  }
}

TEST(PlanBench, RepeatsAndFilterSelectRuns) {
  const auto suite = suite_of(3, 3, 5);
  usvsim::BenchOptions o;
  o.repeats = 2;
  EXPECT_EQ(usvsim::plan_bench(suite, o).size(), 18U);
  o.filter = "calm/*";
  auto plan = usvsim::plan_bench(suite, o);
  ASSERT_EQ(plan.size(), 6U);
  for (const auto& r : plan) EXPECT_EQ(r.case_name, "calm");
  o.filter = "*/pid";
  plan = usvsim::plan_bench(suite, o);
  ASSERT_EQ(plan.size(), 6U);
  std::set<std::string> cases;
  for (const auto& r : plan) {
    EXPECT_EQ(r.controller_name, "pid");
    cases.insert(r.case_name);
  }
  EXPECT_EQ(cases.size(), 3U);
  // Plan indices are positions in the filtered plan, 0..n-1.
  for (size_t i = 0; i < plan.size(); ++i) EXPECT_EQ(plan[i].plan_index, i);
  o.filter = "nothing/*";
  EXPECT_TRUE(usvsim::plan_bench(suite, o).empty());
}

// A report with known metrics: PID 1 and 3 m, ADRC 1 m and a failed run (excluded from the
// means, counted as failed).
usvsim::BenchReport known_report(const usvsim::SuiteSpec& suite, const usvsim::BenchOptions& o) {
  usvsim::BenchReport rep;
  rep.runs = usvsim::plan_bench(suite, o);
  const double xte[] = {1.0, 3.0, 1.0, 100.0};
  const double ah[] = {2.0, 2.0, 3.0, 50.0};
  for (size_t i = 0; i < rep.runs.size(); ++i) {
    auto& r = rep.runs[i].result;
    r.metrics.rms_xte_m = xte[i];
    r.metrics.max_xte_m = 2.0 * xte[i];
    r.metrics.motor_Ah = ah[i];
    r.metrics.total_Ah = ah[i] + 0.5;
    r.metrics.completion_time_s = 600.0;
    r.metrics.saturation_fraction = {0.01, 0.02, 0.5};
    r.completed = true;
  }
  rep.runs[3].result.failed = true;
  rep.runs[3].result.completed = false;
  rep.runs[3].result.failure_reason = "capsized: |roll| 61 deg > 60,\nfor 2 s";
  rep.failed = 1;
  rep.planned = rep.runs.size();
  rep.wall_time_s = 1.5;
  return rep;
}

TEST(BenchSummary, MeansOverSuccessfulRunsAndChangeAgainstPid) {
  const auto suite = suite_of(1, 2, 2);
  usvsim::BenchOptions o;
  const auto rep = known_report(suite, o);
  const std::string table = usvsim::bench_summary_table(rep);
  std::istringstream in(table);
  std::string header, pid, adrc;
  std::getline(in, header);
  std::getline(in, pid);
  std::getline(in, adrc);
  EXPECT_THAT(header, HasSubstr("rms_xte_m"));
  const auto tokens = [](const std::string& line) {
    std::vector<std::string> t;
    std::istringstream ls(line);
    for (std::string w; ls >> w;) t.push_back(w);
    return t;
  };
  // case ctrl runs rms_xte vs_pid max_xte motor_Ah vs_pid time failed; the baseline's own
  // row has no change columns.
  EXPECT_THAT(tokens(pid),
              ::testing::ElementsAre("calm", "pid", "2", "2.000", "4.000", "2.0000", "600.0", "0"));
  // ADRC: the failed run's 100 m is left out of the means; XTE (1 - 2) / 2 = -50 %, battery
  // (3 - 2) / 2 = +50 % against PID; one failed run.
  EXPECT_THAT(tokens(adrc), ::testing::ElementsAre("calm", "adrc", "2", "1.000", "-50", "2.000",
                                                   "3.0000", "50", "600.0", "1"));
}

TEST(BenchOutputs, ResultsSummaryAndReportFromOneReport) {
  const auto suite = suite_of(1, 2, 2);
  usvsim::BenchOptions o;
  o.out_dir = usvsim_test::tmp("bench_outputs");
  const auto rep = known_report(suite, o);
  usvsim::write_bench_outputs(suite, o, rep);

  const std::string results = slurp(o.out_dir / "results.csv");
  // One row per run, every row as many fields as the header: the failure reason's comma and
  // line break do not split it.
  EXPECT_EQ(usvsim_test::wellformed_rows(o.out_dir / "results.csv"), 4);
  EXPECT_THAT(results, HasSubstr("motor_Ah,total_Ah"));
  EXPECT_THAT(results, HasSubstr("saturation_0,saturation_1,saturation_2"));
  EXPECT_THAT(results, HasSubstr("capsized: |roll| 61 deg > 60; for 2 s"));
  EXPECT_THAT(results, HasSubstr("calm,adrc,1,12,100,200,50,50.5"));  // exact numbers
  EXPECT_THAT(results, HasSubstr("runs/calm/adrc/rep1"));  // relative to the output folder

  const std::string summary = slurp(o.out_dir / "summary.csv");
  EXPECT_EQ(usvsim_test::wellformed_rows(o.out_dir / "summary.csv"), 2);
  // ADRC: runs 2, failed 1, RMS XTE mean/min/max over the successful run, -50 % vs PID.
  EXPECT_THAT(summary, HasSubstr("calm,adrc,2,1,1,1,1,-50,"));
  EXPECT_THAT(summary, HasSubstr("calm,pid,2,0,2,1,3,,"));  // the baseline has no change

  const std::string report = slurp(o.out_dir / "report.md");
  EXPECT_THAT(report, HasSubstr("4 runs in 1.5 s wall time, 1 failed"));
  EXPECT_THAT(report, HasSubstr("| calm | adrc | 2 | 1 (1–1) | -50 % |"));
  EXPECT_TRUE(fs::exists(o.out_dir / "stats.csv"));
}

TEST(SuiteIdentity, DependsOnThePlanNotOnTheRun) {
  const auto suite = usvsim::load_suite(usvsim_test::kSrc / "scenarios/paper/suite.yaml");
  usvsim::BenchOptions o;
  const std::string id = usvsim::suite_identity(suite, o);
  EXPECT_EQ(id.size(), 16U);  // FNV-1a 64 in hex
  EXPECT_EQ(usvsim::suite_identity(suite, o), id);
  usvsim::BenchOptions jobs = o;
  jobs.jobs = 7;  // how it is run: same plan
  jobs.out_dir = "elsewhere";
  jobs.keep_telemetry = false;
  EXPECT_EQ(usvsim::suite_identity(suite, jobs), id);
  usvsim::BenchOptions reps = o;
  reps.repeats = 2;  // what is run: another plan
  EXPECT_NE(usvsim::suite_identity(suite, reps), id);
  usvsim::BenchOptions filt = o;
  filt.filter = "calm/*";
  EXPECT_NE(usvsim::suite_identity(suite, filt), id);
  usvsim::BenchOptions dur = o;
  dur.duration = 60.0;
  EXPECT_NE(usvsim::suite_identity(suite, dur), id);
}

// Every run of ADRC failed, one by a crash (no metrics at all: NaN), one in-process (metrics up
// to the failure): ADRC has no mean, shown as "—" with the failures, never as 0.
TEST(BenchOutputs, AControllerWhoseRunsAllFailedHasNoMean) {
  const auto suite = suite_of(1, 2, 2);
  usvsim::BenchOptions o;
  o.out_dir = usvsim_test::tmp("bench_all_failed");
  auto rep = known_report(suite, o);
  rep.runs[2].result.failed = true;
  rep.runs[2].result.failure_reason = "step failed";
  rep.runs[3].result.metrics = usvsim::RunMetrics{};  // a crash: the parent has no metrics
  rep.failed = 2;
  usvsim::write_bench_outputs(suite, o, rep);
  const std::string results = slurp(o.out_dir / "results.csv");
  // crash: an empty cell for each results.csv metric and saturation column
  std::string crash_row = "calm,adrc,1,12,";
  for (const auto& f : usvsim::kRunMetricFields) {
    if ((f.shown & usvsim::kNotInResults) == 0) crash_row += ",";
  }
  crash_row += ",,,0,0,1,";  // three thrusters' saturation, collisions, completed, failed
  EXPECT_THAT(results, HasSubstr(crash_row));
  EXPECT_THAT(results, HasSubstr("calm,adrc,0,11,1,2,3,3.5,"));  // in-process: kept
  const std::string summary = slurp(o.out_dir / "summary.csv");
  EXPECT_THAT(summary, HasSubstr("calm,adrc,2,2,,,,,"));
  EXPECT_THAT(slurp(o.out_dir / "stats.csv"), HasSubstr("calm,adrc,rms_xte_m,0,,,,pid,0,"));
  const std::string report = slurp(o.out_dir / "report.md");
  EXPECT_THAT(report, HasSubstr("| calm | adrc | 2 | — (2 failed) | — | — (2 failed) |"));
  EXPECT_THAT(report, ::testing::Not(HasSubstr("0 (0–0)")));
  std::istringstream table(usvsim::bench_summary_table(rep));
  std::string line, adrc;
  while (std::getline(table, line)) {
    if (line.rfind("calm  adrc", 0) == 0) adrc = line;
  }
  EXPECT_THAT(adrc, HasSubstr("—")) << usvsim::bench_summary_table(rep);
  EXPECT_THAT(adrc, ::testing::Not(HasSubstr("0.000")));
}

// Names longer than any fixed column still leave two spaces before the next column.
TEST(BenchSummary, LongNamesDoNotRunTogether) {
  auto suite = suite_of(1, 2, 1);
  suite.cases[0].name = "a_case_name_longer_than_fifteen";
  suite.controllers[1].name = "a_controller_called_long";
  usvsim::BenchOptions o;
  usvsim::BenchReport rep;
  rep.runs = usvsim::plan_bench(suite, o);
  for (auto& r : rep.runs) r.result.metrics.rms_xte_m = 1.0;
  const std::string table = usvsim::bench_summary_table(rep);
  EXPECT_THAT(table, HasSubstr("a_case_name_longer_than_fifteen  a_controller_called_long  "))
      << table;
  EXPECT_THAT(table, HasSubstr("a_case_name_longer_than_fifteen  pid  ")) << table;
}

// report.md links the figures only when they are drawn.
TEST(BenchOutputs, ReportLinksFiguresOnlyWhenDrawn) {
  const auto suite = suite_of(1, 2, 2);
  usvsim::BenchOptions o;
  o.out_dir = usvsim_test::tmp("bench_figures");
  const auto rep = known_report(suite, o);
  o.figures = false;
  usvsim::write_bench_outputs(suite, o, rep);
  EXPECT_THAT(slurp(o.out_dir / "report.md"), ::testing::Not(HasSubstr("figures/")));
  o.figures = true;
  usvsim::write_bench_report_md(suite, o, rep);
  EXPECT_THAT(slurp(o.out_dir / "report.md"), HasSubstr("](figures/xte.png)"));
}

// The plan is bounded before it is allocated: the error gives its size and the limit.
TEST(PlanBench, APlanOverTheLimitIsRefusedWithTheLimit) {
  const auto suite = suite_of(2, 3, 1);
  usvsim::BenchOptions o;
  o.repeats = 100000000;
  try {
    (void)usvsim::plan_bench(suite, o);
    ADD_FAILURE() << "no error";
  } catch (const usvsim::BenchPlanError& e) {
    EXPECT_THAT(e.what(), HasSubstr("6 case x controller pair(s) x 100000000 repetitions"));
    EXPECT_THAT(e.what(), HasSubstr(std::to_string(usvsim::kMaxPlannedRuns)));
  }
  o.repeats = static_cast<int>(usvsim::kMaxPlannedRuns / 6);  // at the limit: planned
  EXPECT_EQ(usvsim::plan_bench(suite, o).size(), usvsim::kMaxPlannedRuns / 6 * 6);
  o.filter = "calm/pid";  // the filter counts: 1 pair
  o.repeats = static_cast<int>(usvsim::kMaxPlannedRuns);
  EXPECT_EQ(usvsim::plan_bench(suite, o).size(), usvsim::kMaxPlannedRuns);
}

}  // namespace
