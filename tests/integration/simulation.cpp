// End-to-end runs through compile() and Simulation: telemetry format, determinism,
// closed-loop route completion, failures that keep the telemetry recorded so far.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "usvsim/hydro/hull.hpp"
#include "usvsim/model.hpp"
#include "usvsim/simulation.hpp"

#include "support/cli.hpp"
#include "support/fixtures.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace {

using usvsim_test::slurp;

const fs::path kSrc = USVSIM_SOURCE_DIR;

fs::path tmp(const std::string& name) {
  fs::path d = fs::path(USVSIM_TEST_TMP) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Plugins: the real ones in build/lib, the test ones in build/tests/plugins.
void set_plugin_path() { usvsim_test::fixtures::use_build_plugins(true); }

usvsim::RunResult run_file(const fs::path& scenario, const fs::path& out, double duration,
                           const std::vector<fs::path>& overlays = {}) {
  auto spec = usvsim::load_scenario(scenario, overlays);
  spec.simulation.duration = duration;
  usvsim::RunOptions ro;
  ro.out_dir = out;
  return usvsim::run(usvsim::compile(spec), ro);
}

TEST(Simulation, OpenLoopTelemetryHeaderAndSummary) {
  const auto out = tmp("openloop");
  const auto r = run_file(kSrc / "scenarios/manoeuvres/zigzag.yaml", out, 20.0);
  ASSERT_FALSE(r.failed) << r.failure_reason;
  EXPECT_TRUE(r.completed);
  EXPECT_NEAR(r.sim_time_s, 20.0, 1e-9);
  const std::string tel = slurp(out / "telemetry.csv");
  EXPECT_THAT(
      tel,
      StartsWith("t[s],x[m],y[m],z[m],roll[rad],pitch[rad],yaw[rad],u[m/s],v[m/s],w[m/s],p[rad/s],"
                 "q[rad/s],r[rad/s],thrust_cmd_"));
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  for (const char* key :
       {"scenario", "seed", "sim_time_s", "wall_time_s", "real_time_factor", "motor_Ah", "total_Ah",
        "motor_Wh", "total_Wh", "collisions", "completed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // Thrust on for 20 s: the vessel moved forward and drew charge.
  EXPECT_GT(j["motor_Ah"].get<double>(), 0.0);
}

// One definition of the battery: summary.json and the telemetry's charge columns
// come from the same integral, and total - motor is exactly the hotel load over the run.
TEST(Simulation, BatteryFiguresAgreeBetweenSummaryAndTelemetry) {
  const auto out = tmp("battery_defs");
  const fs::path sc = kSrc / "scenarios/manoeuvres/zigzag.yaml";
  const auto r = run_file(sc, out, 20.0);
  ASSERT_FALSE(r.failed) << r.failure_reason;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  // Last telemetry row: the end of the run (a row is always written on the final step).
  std::istringstream tel(slurp(out / "telemetry.csv"));
  std::string header, line, last;
  std::getline(tel, header);
  while (std::getline(tel, line)) {
    if (!line.empty()) last = line;
  }
  auto column = [&](const std::string& name) {
    std::istringstream h(header), v(last);
    std::string hc, vc;
    while (std::getline(h, hc, ',') && std::getline(v, vc, ',')) {
      if (hc == name) return std::stod(vc);
    }
    ADD_FAILURE() << "no column " << name;
    return std::nan("");
  };
  const double motor = j["motor_Ah"].get<double>(), total = j["total_Ah"].get<double>();
  // The CSV writes 9 significant digits (telemetry.hpp): a relative 1e-8 covers the rounding.
  EXPECT_NEAR(column("motor_charge[Ah]"), motor, 1e-8 * motor);
  EXPECT_NEAR(column("total_charge[Ah]"), total, 1e-8 * total);
  const double hotel_A =
      usvsim::compile(usvsim::load_scenario(sc))->vessel.electrical.hotel_current;
  ASSERT_GT(hotel_A, 0.0);
  // Rectangle rule over the steps: exact up to the summation's rounding.
  EXPECT_NEAR(total - motor, hotel_A * r.sim_time_s / 3600.0, 1e-9);
  EXPECT_NEAR(j["total_Wh"].get<double>() - j["motor_Wh"].get<double>(),
              hotel_A * usvsim::compile(usvsim::load_scenario(sc))->vessel.electrical.bus_voltage *
                  r.sim_time_s / 3600.0,
              1e-7);
}

// One definition of the hydrostatics: compile() computes them once, when it loads
// the vessel asset; the run's hull model reuses the Model's, computing nothing again.
TEST(Simulation, HydrostaticsComputedOncePerModel) {
  auto spec = usvsim::load_scenario(kSrc / "scenarios/manoeuvres/zigzag.yaml");
  spec.simulation.duration = 1.0;
  const std::size_t before = usvsim::hydro::hydrostatics_computations();
  const auto model = usvsim::compile(spec);
  EXPECT_EQ(usvsim::hydro::hydrostatics_computations(), before + 1);
  usvsim::RunOptions ro;
  ro.out_dir = tmp("hydrostatics_once");
  const auto r = usvsim::run(model, ro);
  ASSERT_FALSE(r.failed) << r.failure_reason;
  EXPECT_EQ(usvsim::hydro::hydrostatics_computations(), before + 1);
}

TEST(Simulation, SameSeedBitwiseIdenticalTelemetry) {
  const fs::path sc = kSrc / "scenarios/paper/current_waves.yaml";
  set_plugin_path();
  const auto a = tmp("det_a"), b = tmp("det_b");
  const auto ra = run_file(sc, a, 30.0);
  const auto rb = run_file(sc, b, 30.0);
  ASSERT_FALSE(ra.failed) << ra.failure_reason;
  ASSERT_FALSE(rb.failed) << rb.failure_reason;
  const std::string ta = slurp(a / "telemetry.csv"), tb = slurp(b / "telemetry.csv");
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_EQ(ta, tb);
  // A different seed changes the waves and the sensor noise.
  auto spec = usvsim::load_scenario(sc);
  spec.seed = 99;
  spec.simulation.duration = 30.0;
  const auto c = tmp("det_c");
  usvsim::RunOptions ro;
  ro.out_dir = c;
  ASSERT_FALSE(usvsim::run(usvsim::compile(spec), ro).failed);
  EXPECT_NE(ta, slurp(c / "telemetry.csv"));
}

// Closed loop on the short calm route: both controllers finish it with RMS XTE below 1 m
// (a 2.5 m vessel on a path with 7.8 m corner radii at 1.4 m/s).
class ClosedLoop : public ::testing::TestWithParam<const char*> {};

TEST_P(ClosedLoop, CalmShortRouteCompletes) {
  set_plugin_path();
  const auto dir = tmp(std::string("short_") + GetParam());
  std::ofstream(dir / "short.yaml") << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                                    << "\nname: short\nmission:\n  route: short\n";
  const auto r =
      run_file(dir / "short.yaml", dir / "out", 400.0,
               {kSrc / "scenarios/paper/controllers" / (std::string(GetParam()) + ".yaml")});
  ASSERT_FALSE(r.failed) << r.failure_reason;
  EXPECT_TRUE(r.completed);
  EXPECT_LT(r.metrics.rms_xte_m, 1.0);
  EXPECT_EQ(r.metrics.collisions, 0);
  const std::string tel = slurp(dir / "out/telemetry.csv");
  EXPECT_THAT(tel, HasSubstr("xte[m]"));
  if (std::string(GetParam()) == "adrc") {
    EXPECT_THAT(tel, HasSubstr(".z3[-]"));
  }
}
INSTANTIATE_TEST_SUITE_P(Controllers, ClosedLoop, ::testing::Values("adrc", "pid"));

TEST(Simulation, NanControllerStopsTheRunAndKeepsTelemetry) {
  set_plugin_path();
  const auto dir = tmp("nan");
  std::ofstream(dir / "ctrl.yaml") << "controller:\n  plugin: test_nan\n";
  const auto r =
      run_file(kSrc / "scenarios/paper/calm.yaml", dir / "out", 60.0, {dir / "ctrl.yaml"});
  EXPECT_TRUE(r.failed);
  EXPECT_FALSE(r.completed);
  EXPECT_THAT(r.failure_reason, HasSubstr("test_nan"));
  EXPECT_TRUE(fs::exists(dir / "out/telemetry.csv"));
  const auto j = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  EXPECT_TRUE(j["failed"].get<bool>());
  EXPECT_FALSE(j["completed"].get<bool>());
}

TEST(Simulation, MissingPluginIsAConfigError) {
  set_plugin_path();
  const auto dir = tmp("missing");
  std::ofstream(dir / "ctrl.yaml") << "controller:\n  plugin: no_such_controller\n";
  auto spec = usvsim::load_scenario(kSrc / "scenarios/paper/calm.yaml", {dir / "ctrl.yaml"});
  try {
    (void)usvsim::compile(spec);
    FAIL() << "expected ConfigError";
  } catch (const usvsim::ConfigError& e) {
    EXPECT_THAT(e.diagnostics().front().str(), HasSubstr("ctrl.yaml:2:"));
    EXPECT_THAT(e.diagnostics().front().message, HasSubstr("no_such_controller"));
  }
}

}  // namespace
