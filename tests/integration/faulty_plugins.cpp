// Containment of faulty controller plugins (tests/plugins/faulty_plugin.c): each fault gives
// a failed run whose reason names the plugin and the fault, a telemetry.csv of complete
// lines with every row up to within one control period of the fault (also when the plugin
// restored the default SIGSEGV action, blocked SIGTERM or closed every descriptor), and a
// summary.json with completed: false; in `bench` the other runs complete and the report is
// written. Drives the CLI, as a user would.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>

#include "support/cli.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using namespace usvsim_test;

fs::path scenario_with(const fs::path& dir, const std::string& plugin) {
  const fs::path f = dir / (plugin + ".yaml");
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                   << "\nname: " << plugin << "\ncontroller: {plugin: " << plugin << "}\n";
  return f;
}

struct Fault {
  const char* plugin;
  const char* reason;  // expected in the failure reason
};

// The plugins misbehave from the controller tick at t = 3 s (faulty_plugin.c); the scenario's
// controller period is 0.05 s (scenarios/paper/base.yaml).
constexpr double kFaultT = 3.0;
constexpr double kControlPeriod = 0.05;

// The time (first field) of the last row of a telemetry file; -1 when it has no rows.
double last_row_time(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line, last;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) last = line;
  return last.empty() ? -1.0 : std::stod(last.substr(0, last.find(',')));
}

// The case in test output (without it GoogleTest prints the struct's bytes).
void PrintTo(const Fault& f, std::ostream* os) { *os << f.plugin; }

class FaultyPlugin : public ::testing::TestWithParam<Fault> {};

// The reason a run must give. In an AddressSanitizer build the big error-buffer overrun (a
// memset of err_len + 8192 bytes) is caught by ASan's memset interceptor, which checks the whole
// range before writing: when the range beyond the host's guard page is memory ASan holds as
// poisoned, ASan reports the overflow and aborts before the write reaches the guard page. Both
// are the same overrun stopped inside the step; either reason names the plugin, the call and t.
::testing::Matcher<std::string> reason_of(const Fault& f) {
#if defined(__SANITIZE_ADDRESS__)
  if (std::string(f.plugin) == "faulty_err_overrun_big") {
    return ::testing::AnyOf(
        HasSubstr(f.reason),
        HasSubstr("plugin faulty_err_overrun_big: SIGABRT in step at t = 3.00 s"));
  }
#endif
  return HasSubstr(f.reason);
}

TEST_P(FaultyPlugin, RunFailsWithReasonAndKeepsWellFormedTelemetry) {
  const Fault f = GetParam();
  const fs::path dir = tmp(std::string("run_") + f.plugin);
  const fs::path sc = scenario_with(dir, f.plugin);
  const int rc =
      usvsim("run " + sc.string() + " --duration 10 --timeout 3 --out " + (dir / "out").string(),
             dir / "log.txt");
  const std::string log = slurp(dir / "log.txt");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_THAT(log, reason_of(f));
  const auto j = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_TRUE(j["failed"].get<bool>());
  EXPECT_THAT(j["failure_reason"].get<std::string>(), reason_of(f));
  if (std::string(f.plugin) == "faulty_ctor") {
    EXPECT_FALSE(fs::exists(dir / "out/telemetry.csv"));  // it never got to the first row
  } else {
    // Telemetry at 10 Hz from t = 0 up to the fault at t = 3 s: every row kept, the last one
    // within a control period of the fault (half a millisecond of slack for the 9-digit text).
    const int rows = wellformed_rows(dir / "out/telemetry.csv");
    EXPECT_GE(rows, 30) << slurp(dir / "out/telemetry.csv").substr(0, 400);
    EXPECT_GE(last_row_time(dir / "out/telemetry.csv"), kFaultT - kControlPeriod - 5e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Faults, FaultyPlugin,
    ::testing::Values(
        Fault{"faulty_segv", "plugin faulty_segv: SIGSEGV in step at t = 3.00 s"},
        Fault{"faulty_abort", "plugin faulty_abort: SIGABRT in step at t = 3.00 s"},
        Fault{"faulty_exit0", "plugin faulty_exit0: called exit(0) in step at t = 3.00 s"},
        Fault{"faulty_hang", "timeout after 3 s at t = 3.00 s (in plugin faulty_hang step)"},
        Fault{"faulty_nan_diag", "returned a non-finite diagnostic 'faulty.e' (nan)"},
        Fault{"faulty_err_overrun",
              "wrote past the end of its error buffer (err_len = 1024 bytes) in step"},
        Fault{"faulty_err_overrun_big",
              "plugin faulty_err_overrun_big: SIGSEGV in step at t = 3.00 s (wrote past the end of "
              "its error buffer"},
        Fault{"faulty_ctor", "plugin usvsim_controller_faulty_ctor.so: SIGSEGV in dlopen"},
        Fault{"faulty_segv_dfl", "plugin faulty_segv_dfl: SIGSEGV in step at t = 3.00 s"},
        Fault{"faulty_term_blocked",
              "timeout after 3 s at t = 3.00 s (in plugin faulty_term_blocked step), SIGTERM "
              "blocked or ignored: killed by SIGKILL"},
        Fault{"faulty_close_fds", "plugin faulty_close_fds closed the host's descriptors"}),
    [](const ::testing::TestParamInfo<Fault>& p) { return std::string(p.param.plugin); });

TEST(FaultyPluginBench, OtherRunsCompleteAndTheReportIsWritten) {
  const fs::path dir = tmp("bench");
  const char* faults[] = {
      "faulty_segv",     "faulty_abort",        "faulty_exit0",           "faulty_hang",
      "faulty_nan_diag", "faulty_err_overrun",  "faulty_err_overrun_big", "faulty_ctor",
      "faulty_segv_dfl", "faulty_term_blocked", "faulty_close_fds"};
  std::ofstream suite(dir / "suite.yaml");
  suite << "name: faulty\nrepetitions: 1\nseed: 1\ncases:\n  - {name: calm, scenario: "
        << (kSrc / "scenarios/paper/calm.yaml").string()
        << "}\ncontrollers:\n  - {name: adrc, file: "
        << (kSrc / "scenarios/paper/controllers/adrc.yaml").string() << "}\n";
  for (const char* f : faults) {
    std::ofstream(dir / (std::string(f) + ".yaml")) << "controller: {plugin: " << f << "}\n";
    suite << "  - {name: " << f << ", file: " << (dir / (std::string(f) + ".yaml")).string()
          << "}\n";
  }
  suite.close();
  const int rc =
      usvsim("bench " + (dir / "suite.yaml").string() +
                 " --duration 10 --timeout 3 --jobs 2 --no-figures --out " + (dir / "out").string(),
             dir / "log.txt");
  EXPECT_EQ(rc, 1) << slurp(dir / "log.txt");  // runs failed
  const std::string results = slurp(dir / "out/results.csv");
  ASSERT_FALSE(results.empty()) << slurp(dir / "log.txt");
  EXPECT_TRUE(fs::exists(dir / "out/summary.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/report.md"));
  std::istringstream in(results);
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (line.rfind("calm,adrc,", 0) == 0) {
      EXPECT_THAT(line, HasSubstr(",0,,runs/")) << line;  // not failed, no reason
    } else {
      EXPECT_THAT(line, HasSubstr(",0,1,")) << line;  // failed
    }
  }
  EXPECT_EQ(rows, 12);
  EXPECT_THAT(results, HasSubstr("plugin faulty_segv: SIGSEGV in step at t = 3.00 s"));
  EXPECT_THAT(results, HasSubstr("timeout after 3 s"));
  EXPECT_THAT(results, HasSubstr("plugin faulty_exit0: called exit(0)"));
  EXPECT_THAT(results, HasSubstr("plugin faulty_segv_dfl: SIGSEGV in step at t = 3.00 s"));
  EXPECT_THAT(results, HasSubstr("plugin faulty_close_fds closed the host's descriptors"));
  EXPECT_THAT(slurp(dir / "out/report.md"), HasSubstr("## Failed runs"));
  for (const char* f : faults) {
    if (std::string(f) == "faulty_ctor") continue;
    EXPECT_GE(wellformed_rows(dir / "out/runs/calm" / f / "rep0/telemetry.csv"), 30) << f;
    EXPECT_GE(last_row_time(dir / "out/runs/calm" / f / "rep0/telemetry.csv"),
              kFaultT - kControlPeriod - 5e-4)
        << f;
    const auto j = nlohmann::json::parse(slurp(dir / "out/runs/calm" / f / "rep0/summary.json"));
    EXPECT_FALSE(j["completed"].get<bool>()) << f;
  }
}

}  // namespace
