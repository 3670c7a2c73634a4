// Failed runs in a bench never look like good ones, and a plugin's error text cannot change
// the structure of any output: a suite of two controllers whose every run fails, one killed by
// a crash (faulty_segv), one failing in-process with an error text full of Markdown, CSV and
// terminal structure (hostile_text, tests/plugins/hostile_text_plugin.c). Drives the CLI.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "support/cli.hpp"

namespace {

using namespace usvsim_test;
using ::testing::HasSubstr;
using ::testing::Not;

// A suite of case calm and the given plugins (1 repetition, each a controller of its name).
fs::path suite_of(const fs::path& dir, const std::vector<std::string>& plugins) {
  std::ofstream f(dir / "suite.yaml");
  f << "name: failing\nrepetitions: 1\nseed: 1\ncases:\n  - {name: calm, scenario: "
    << (kSrc / "scenarios/paper/calm.yaml").string() << "}\ncontrollers:\n";
  for (const auto& p : plugins) {
    std::ofstream(dir / (p + ".yaml")) << "controller: {plugin: " << p << "}\n";
    f << "  - {name: " << p << ", file: " << (dir / (p + ".yaml")).string() << "}\n";
  }
  return dir / "suite.yaml";
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) v.push_back(line);
  return v;
}

// The row of results.csv whose controller column is `ctrl`, split at commas (the reason has no
// comma left: results.csv writes them as ';').
std::vector<std::string> result_row(const fs::path& csv, const std::string& ctrl) {
  for (const auto& line : lines_of(slurp(csv))) {
    if (line.rfind("calm," + ctrl + ",", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream in(line);
    for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
    return cells;
  }
  return {};
}

// Each test runs the bench in its own folder (CTest runs the tests as parallel processes).
class BenchFailedRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = tmp(::testing::UnitTest::GetInstance()->current_test_info()->name());
    rc_ = usvsim("bench " + suite_of(dir_, {"faulty_segv", "hostile_text"}).string() +
                     " --duration 5 --jobs 2 --no-figures --out " + (dir_ / "out").string(),
                 dir_ / "log.txt");
  }
  fs::path dir_;
  int rc_ = -1;
};

TEST_F(BenchFailedRuns, ExitsOneAndEveryOutputIsWritten) {
  EXPECT_EQ(rc_, 1) << slurp(dir_ / "log.txt");
  for (const char* f : {"results.csv", "summary.csv", "stats.csv", "report.md", "shard.json"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
}

// A crash leaves no metrics: empty cells and nulls, not zeros. A run that failed in-process
// keeps the metrics it had up to the failure.
TEST_F(BenchFailedRuns, ACrashedRunHasNoMetricsNotZeros) {
  const auto header = result_row(dir_ / "out/results.csv", "faulty_segv");
  ASSERT_GT(header.size(), 8u) << slurp(dir_ / "out/results.csv");
  for (size_t i = 4; i < 12; ++i) EXPECT_EQ(header[i], "") << "column " << i;
  const auto j = nlohmann::json::parse(slurp(dir_ / "out/runs/calm/faulty_segv/rep0/summary.json"));
  EXPECT_TRUE(j.at("rms_xte_m").is_null()) << j.dump();
  EXPECT_TRUE(j.at("motor_Ah").is_null()) << j.dump();
  const auto hostile = result_row(dir_ / "out/results.csv", "hostile_text");
  ASSERT_GT(hostile.size(), 8u);
  EXPECT_NE(hostile[6], "");  // motor_Ah up to t = 2 s
  EXPECT_GT(std::stod(hostile[6]), 0.0);
}

// Every run of both controllers failed: no mean, shown as "—" with the failure count.
TEST_F(BenchFailedRuns, AControllerWhoseRunsAllFailedHasNoMeanNotZero) {
  const std::string summary = slurp(dir_ / "out/summary.csv");
  EXPECT_THAT(summary, HasSubstr("calm,faulty_segv,1,1,,,,"));
  EXPECT_THAT(summary, HasSubstr("calm,hostile_text,1,1,,,,"));
  const std::string report = slurp(dir_ / "out/report.md");
  EXPECT_THAT(report, HasSubstr("| calm | faulty_segv | 1 | — (1 failed) |"));
  EXPECT_THAT(report, Not(HasSubstr("0 (0–0)")));
  const std::string stats = slurp(dir_ / "out/stats.csv");
  EXPECT_THAT(stats, HasSubstr("calm,faulty_segv,rms_xte_m,0,,,"));
  // The console table too.
  EXPECT_THAT(slurp(dir_ / "log.txt"), HasSubstr("—"));
}

// The hostile text reaches each output as one line of plain text.
TEST_F(BenchFailedRuns, APluginsErrorTextCannotInjectStructure) {
  const std::string report = slurp(dir_ / "out/report.md");
  EXPECT_THAT(report, HasSubstr("gain out of range"));
  for (const auto& line : lines_of(report)) {
    EXPECT_EQ(line.rfind("## INJECTED", 0), std::string::npos) << line;
    EXPECT_EQ(line.rfind("| a |", 0), std::string::npos) << line;
  }
  EXPECT_THAT(report, HasSubstr("\\#\\# INJECTED HEADING \\| a \\| b \\|"));
  const std::string all = report + slurp(dir_ / "out/results.csv") + slurp(dir_ / "log.txt") +
                          slurp(dir_ / "out/runs/calm/hostile_text/rep0/summary.json") +
                          slurp(dir_ / "out/shard.json");
  for (const char bad : {'\x1b', '\r', '\x85'}) {
    EXPECT_EQ(all.find(bad), std::string::npos) << "byte " << static_cast<int>(bad & 0xff);
  }
  EXPECT_EQ(all.find("\xc2\x85"), std::string::npos);  // U+0085 (NEL)
  // results.csv: one record per run, the reason in one field.
  EXPECT_EQ(wellformed_rows(dir_ / "out/results.csv"), 2) << slurp(dir_ / "out/results.csv");
  const auto j =
      nlohmann::json::parse(slurp(dir_ / "out/runs/calm/hostile_text/rep0/summary.json"));
  EXPECT_THAT(j.at("failure_reason").get<std::string>(),
              HasSubstr("gain out of range ## INJECTED HEADING | a | b | |---|---| red text "
                        "carriage, comma \"quoted\" \xEF\xBF\xBD  end"));
}

}  // namespace
