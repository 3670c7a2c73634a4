// Output is never silently lost: a write error is a failed run / non-zero exit naming the
// file and errno; SIGINT during bench writes the finished runs' results and exits 130.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

#include "support/cli.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using namespace usvsim_test;

TEST(DurableOutput, TelemetryWriteErrorFailsTheRun) {
  const fs::path dir = tmp("full_telemetry");
  fs::create_directories(dir / "out");
  fs::create_symlink("/dev/full", dir / "out/telemetry.csv");
  const int rc = usvsim("run " + (kSrc / "scenarios/paper/calm.yaml").string() +
                            " --duration 2 --out " + (dir / "out").string(),
                        dir / "log.txt");
  const std::string log = slurp(dir / "log.txt");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_THAT(log,
              HasSubstr("cannot write telemetry file " + (dir / "out/telemetry.csv").string()));
  EXPECT_THAT(log, HasSubstr("No space left on device"));
}

TEST(DurableOutput, SummaryWriteErrorFailsTheRun) {
  const fs::path dir = tmp("full_summary");
  fs::create_directories(dir / "out");
  fs::create_symlink("/dev/full", dir / "out/summary.json");
  const int rc = usvsim("run " + (kSrc / "scenarios/paper/calm.yaml").string() +
                            " --duration 2 --out " + (dir / "out").string(),
                        dir / "log.txt");
  const std::string log = slurp(dir / "log.txt");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_THAT(log, HasSubstr("cannot write " + (dir / "out/summary.json").string()));
  EXPECT_THAT(log, HasSubstr("No space left on device"));
}

TEST(DurableOutput, BenchResultsWriteErrorIsAnError) {
  const fs::path dir = tmp("full_results");
  fs::create_directories(dir / "out");
  fs::create_symlink("/dev/full", dir / "out/results.csv");
  const int rc =
      usvsim("bench " + (kSrc / "scenarios/paper/suite.yaml").string() +
                 " --repeats 1 --filter 'calm/adrc' --duration 1 --no-figures -q --out " +
                 (dir / "out").string(),
             dir / "log.txt");
  const std::string log = slurp(dir / "log.txt");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_THAT(log, HasSubstr("cannot write " + (dir / "out/results.csv").string()));
}

// jobs 1: calm/adrc finishes, then calm/faulty_hang never does (no timeout); SIGINT once the
// first run's summary exists must give exit 130 and the finished run in results.csv.
TEST(DurableOutput, SigintDuringBenchWritesTheFinishedRuns) {
  const fs::path dir = tmp("sigint");
  std::ofstream(dir / "hang.yaml") << "controller: {plugin: faulty_hang}\n";
  std::ofstream(dir / "suite.yaml")
      << "name: sigint\nrepetitions: 1\nseed: 1\ncases:\n  - {name: calm, scenario: "
      << (kSrc / "scenarios/paper/calm.yaml").string() << "}\ncontrollers:\n  - {name: adrc, file: "
      << (kSrc / "scenarios/paper/controllers/adrc.yaml").string()
      << "}\n  - {name: hang, file: " << (dir / "hang.yaml").string() << "}\n";
  setenv("USVSIM_PLUGIN_PATH", plugin_path().c_str(), 1);
  const std::string exe = (kBin / "bin/usvsim").string();
  const std::string suite = (dir / "suite.yaml").string(), out = (dir / "out").string();
  std::vector<std::string> args{exe,         "bench", suite,        "--jobs", "1",
                                "--timeout", "0",     "--duration", "5",      "--no-figures",
                                "-q",        "--out", out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  // Wait (a guard, not a timed assertion) until the hanging run has started.
  const fs::path started = dir / "out/runs/calm/hang/rep0/telemetry.csv";
  for (int i = 0; i < 1200 && !fs::exists(started); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(started));
  ASSERT_TRUE(fs::exists(dir / "out/runs/calm/adrc/rep0/summary.json"));
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string results = slurp(dir / "out/results.csv");
  EXPECT_THAT(results, HasSubstr("\ncalm,adrc,0,"));
  EXPECT_THAT(results, ::testing::Not(HasSubstr("calm,hang")));
  EXPECT_TRUE(fs::exists(dir / "out/summary.csv"));
  EXPECT_THAT(slurp(dir / "out/report.md"), HasSubstr("**Interrupted**"));
}

}  // namespace
