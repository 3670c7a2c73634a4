// Strict scenario loading: every bad input is reported with file, line, column and the
// key, never a crash or a silent default.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "usvsim/hydro/waves.hpp"
#include "usvsim/scenario.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

class ScenarioLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs the tests of this file as parallel processes.
    dir_ =
        fs::path(USVSIM_TEST_TMP) / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
    write("vessel.yaml", "name: dummy\n");
    write("map.yaml", "name: dummy\n");
  }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  // A valid open-loop scenario; `extra` is appended (later keys of the same name are a
  // YAML duplicate, so tests replace whole lines through `body`).
  static std::string valid(const std::string& body = "") {
    return "name: ok\n"
           "seed: 7\n"
           "vessel: vessel.yaml\n"
           "simulation:\n"
           "  dt: 0.01\n"
           "  duration: 10\n" +
           body +
           "thrust_program:\n"
           "  commands:\n"
           "    - {t: 0, thrust: [10, 10, 0]}\n";
  }
  // Loads text and returns the single expected diagnostic.
  usvsim::Diagnostic first_error(const std::string& text) {
    const fs::path p = write("case.yaml", text);
    try {
      (void)usvsim::load_scenario(p);
    } catch (const usvsim::ConfigError& e) {
      EXPECT_FALSE(e.diagnostics().empty());
      return e.diagnostics().front();
    }
    ADD_FAILURE() << "expected a ConfigError for:\n" << text;
    return {};
  }
  void expect_error(const std::string& text, int line, const std::string& key_substring,
                    const std::string& form_substring = "") {
    const auto d = first_error(text);
    EXPECT_EQ(d.line, line) << d.str();
    EXPECT_GT(d.col, 0) << d.str();
    EXPECT_THAT(d.message, HasSubstr(key_substring)) << d.str();
    if (!form_substring.empty()) {
      EXPECT_THAT(d.message, HasSubstr(form_substring)) << d.str();
    }
    EXPECT_THAT(d.str(), HasSubstr("case.yaml:" + std::to_string(line) + ":")) << d.str();
  }
  fs::path dir_;
};

TEST_F(ScenarioLoader, ValidScenarioLoads) {
  const auto spec = usvsim::load_scenario(write("good.yaml", valid()));
  EXPECT_EQ(spec.name, "ok");
  EXPECT_EQ(spec.seed, 7u);
  EXPECT_DOUBLE_EQ(spec.simulation.dt, 0.01);
  ASSERT_TRUE(spec.thrust_program.has_value());
  EXPECT_EQ(spec.thrust_program->commands.size(), 1u);
  EXPECT_DOUBLE_EQ(spec.environment.water_density, 1025.0);  // documented default
}

// Twenty-plus distinct bad inputs, each naming the key and the line.
TEST_F(ScenarioLoader, MisspeltTopLevelKey) {
  expect_error("nmae: x\n" + valid(), 1, "unknown key 'nmae'");
}
TEST_F(ScenarioLoader, MisspeltNestedKey) {
  expect_error(valid("  controler_period: 0.05\n"), 7, "simulation.controler_period");
}
TEST_F(ScenarioLoader, NegativeDt) {
  expect_error("name: ok\nvessel: vessel.yaml\nsimulation:\n  dt: -0.01\n", 4, "simulation.dt",
               "[0.001, 0.02]");
}
TEST_F(ScenarioLoader, DtNotANumber) {
  expect_error("name: ok\nvessel: vessel.yaml\nsimulation:\n  dt: fast\n", 4, "simulation.dt",
               "'fast'");
}
TEST_F(ScenarioLoader, SeaStateNine) {
  expect_error(valid("environment:\n  waves:\n    spectrum: pierson-moskowitz\n    sea_state: 9\n"),
               10, "environment.waves.sea_state", "[0, 6]");
}
TEST_F(ScenarioLoader, DensityZero) {
  expect_error(valid("environment:\n  water_density: 0\n"), 8, "environment.water_density",
               "kg/m^3");
}
TEST_F(ScenarioLoader, UnknownSpectrum) {
  expect_error(valid("environment:\n  waves:\n    spectrum: bretschneider\n    hs: 1\n"), 9,
               "environment.waves.spectrum", "pierson-moskowitz | jonswap");
}
TEST_F(ScenarioLoader, WaveDirectionOutOfRange) {
  expect_error(
      valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 1\n    from_deg: 400\n"), 11,
      "environment.waves.from_deg", "deg");
}
TEST_F(ScenarioLoader, JonswapGammaBelowOne) {
  expect_error(valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 1\n    gamma: 0.5\n"),
               11, "environment.waves.gamma");
}
TEST_F(ScenarioLoader, ZeroWaveComponents) {
  expect_error(
      valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 1\n    components: 0\n"), 11,
      "environment.waves.components", "integer");
}
TEST_F(ScenarioLoader, NegativeHs) {
  expect_error(valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: -1\n"), 10,
               "environment.waves.hs");
}
TEST_F(ScenarioLoader, SpectrumWithoutHeight) {
  expect_error(valid("environment:\n  waves:\n    spectrum: jonswap\n"), 9, "environment.waves",
               "sea_state");
}
TEST_F(ScenarioLoader, NegativeCurrent) {
  expect_error(valid("environment:\n  current:\n    speed: -0.5\n"), 9,
               "environment.current.speed");
}
TEST_F(ScenarioLoader, WindGustTauZero) {
  expect_error(valid("environment:\n  wind:\n    gust_tau: 0\n"), 9, "environment.wind.gust_tau",
               "> 0");
}
TEST_F(ScenarioLoader, MissingVesselFile) {
  expect_error("name: ok\nvessel: nowhere.yaml\n", 2, "vessel", "does not exist");
}
TEST_F(ScenarioLoader, SectionNotAMap) {
  expect_error(valid("sensors: 3\n"), 7, "sensors", "expected a map");
}
TEST_F(ScenarioLoader, WrongTypeBoolean) {
  expect_error("name: ok\nvessel: vessel.yaml\nsimulation:\n  stop_at_path_end: maybe\n", 4,
               "simulation.stop_at_path_end", "true or false");
}
TEST_F(ScenarioLoader, SeedNegative) {
  expect_error("name: ok\nseed: -3\nvessel: vessel.yaml\n", 2, "seed");
}
TEST_F(ScenarioLoader, ThrustTimesNotIncreasing) {
  expect_error(
      "name: ok\nvessel: vessel.yaml\nthrust_program:\n  commands:\n    - {t: 5, thrust: [1]}\n    "
      "- {t: 2, "
      "thrust: [1]}\n",
      6, "thrust_program.commands[1].t", "increase");
}
TEST_F(ScenarioLoader, ThrustNotANumber) {
  expect_error(
      "name: ok\nvessel: vessel.yaml\nthrust_program:\n  commands:\n    - {t: 0, thrust: [1, x]}\n",
      5, "thrust_program.commands[0].thrust[1]");
}
TEST_F(ScenarioLoader, WaypointMalformed) {
  expect_error(
      "name: ok\nvessel: vessel.yaml\nmission:\n  waypoints:\n    - [0, 0]\n    - "
      "[10]\ncontroller: {plugin: "
      "adrc}\n",
      6, "mission.waypoints[1]", "[x_north_m, y_east_m]");
}
TEST_F(ScenarioLoader, TurningRadiusBad) {
  expect_error(
      "name: ok\nvessel: vessel.yaml\nmission:\n  waypoints: [[0, 0], [10, 0]]\n  turning_radius: "
      "tight\n"
      "controller: {plugin: adrc}\n",
      5, "mission.turning_radius", "auto");
}
TEST_F(ScenarioLoader, RouteWithoutMap) {
  expect_error(
      "name: ok\nvessel: vessel.yaml\nmission:\n  route: paper\ncontroller: {plugin: adrc}\n", 4,
      "mission.route", "mission.map");
}
TEST_F(ScenarioLoader, ControllerWithoutPlugin) {
  expect_error(
      "name: ok\nvessel: vessel.yaml\nmission:\n  waypoints: [[0, 0], [10, 0]]\ncontroller:\n  "
      "config: {}\n",
      6, "controller", "plugin");
}
TEST_F(ScenarioLoader, ControllerConfigNotAMap) {
  expect_error(
      "name: ok\nvessel: vessel.yaml\nmission:\n  waypoints: [[0, 0], [10, 0]]\ncontroller:\n  "
      "plugin: pid\n  "
      "config: [1, 2]\n",
      7, "controller.config", "map");
}
TEST_F(ScenarioLoader, UnknownGuidanceLaw) {
  expect_error(valid("guidance:\n  law: los\n"), 8, "guidance.law", "l1 | pursuit");
}
TEST_F(ScenarioLoader, GuidanceKeysParse) {
  const auto spec = usvsim::load_scenario(
      write("g.yaml", valid("guidance:\n  law: pursuit\n  crab: false\n  l1_period: 15\n"
                            "  crab_filter_time: 0.5\n  heading_lead_time: 0\n")));
  EXPECT_EQ(spec.guidance.law, usvsim::GuidanceLawKind::pursuit);
  EXPECT_FALSE(spec.guidance.crab_compensation);
  EXPECT_DOUBLE_EQ(spec.guidance.period, 15.0);
  EXPECT_DOUBLE_EQ(spec.guidance.crab_filter_time, 0.5);
  EXPECT_DOUBLE_EQ(spec.guidance.heading_lead_time, 0.0);
  const auto dflt = usvsim::load_scenario(write("d.yaml", valid()));
  EXPECT_EQ(dflt.guidance.law, usvsim::GuidanceLawKind::l1);  // documented defaults
  EXPECT_TRUE(dflt.guidance.crab_compensation);
}
TEST_F(ScenarioLoader, GuidanceCrabNotABoolean) {
  expect_error(valid("guidance:\n  crab: sometimes\n"), 8, "guidance.crab", "true or false");
}
TEST_F(ScenarioLoader, TauDWrongLength) {
  expect_error(valid("allocation:\n  tau_d: [0.5, 0.5]\n"), 8, "allocation.tau_d", "3 numbers");
}
TEST_F(ScenarioLoader, UnknownMixer) {
  expect_error(valid("allocation:\n  mixer: optimal\n"), 8, "allocation.mixer", "exact");
}
TEST_F(ScenarioLoader, MixerAndCompensatorKeys) {
  const auto spec = usvsim::load_scenario(
      write("mix.yaml", valid("allocation:\n  mixer: exact\n  delay_compensation: false\n"
                              "  lead_ratio: 1.2\n  weights: [1, 50, 150]\n")));
  EXPECT_EQ(spec.allocation.mixer, usvsim::MixerChoice::Exact);
  EXPECT_FALSE(spec.allocation.delay_compensation);
  EXPECT_EQ(spec.allocation.lead_ratio, 1.2);
  EXPECT_EQ(spec.allocation.weights[1], 50.0);
  expect_error(valid("allocation:\n  lead_ratio: 0.5\n"), 8, "allocation.lead_ratio");
}
TEST_F(ScenarioLoader, UnknownChannel) {
  expect_error(valid("output:\n  channels: [pose, colours]\n"), 8, "output.channels[1]");
}
TEST_F(ScenarioLoader, YamlSyntaxError) {
  const auto d = first_error("name: ok\nsimulation: {dt: 0.01\n");
  EXPECT_THAT(d.message, HasSubstr("YAML syntax error"));
  EXPECT_GT(d.line, 0);
}
TEST_F(ScenarioLoader, MissingFile) {
  try {
    (void)usvsim::load_scenario(dir_ / "absent.yaml");
    FAIL() << "expected ConfigError";
  } catch (const usvsim::ConfigError& e) {
    EXPECT_THAT(e.diagnostics().front().str(), HasSubstr("absent.yaml: error: cannot open file"));
  }
}
TEST_F(ScenarioLoader, BothControllerAndProgram) {
  const auto d =
      first_error(valid("mission:\n  waypoints: [[0, 0], [10, 0]]\ncontroller: {plugin: adrc}\n"));
  EXPECT_THAT(d.message, HasSubstr("not both"));
}
TEST_F(ScenarioLoader, ControllerPeriodNotMultipleOfDt) {
  const auto d = first_error(valid("  controller_period: 0.055\n"));
  EXPECT_THAT(d.message, HasSubstr("whole multiple"));
}
TEST_F(ScenarioLoader, AllErrorsReportedTogether) {
  const fs::path p =
      write("many.yaml", "name: ok\nvessel: vessel.yaml\nsimulation:\n  dt: 5\n  durashun: 3\n");
  try {
    (void)usvsim::load_scenario(p);
    FAIL();
  } catch (const usvsim::ConfigError& e) {
    EXPECT_GE(e.diagnostics().size(), 2u);  // dt out of range and the unknown key
  }
}

TEST_F(ScenarioLoader, BaseFileLayering) {
  write("base.yaml", valid("environment:\n  current:\n    speed: 0.5\n    from_deg: 0\n"));
  const auto child = write(
      "child.yaml", "base: base.yaml\nname: child\nenvironment:\n  current:\n    speed: 0.2\n");
  const auto spec = usvsim::load_scenario(child);
  EXPECT_EQ(spec.name, "child");
  EXPECT_DOUBLE_EQ(spec.environment.current.speed, 0.2);  // overridden
  EXPECT_DOUBLE_EQ(spec.simulation.duration, 10.0);       // inherited
  EXPECT_EQ(spec.seed, 7u);
}

TEST_F(ScenarioLoader, ErrorInBaseNamesTheBaseFile) {
  write("badbase.yaml", "name: b\nvessel: vessel.yaml\nsimulation:\n  dtt: 1\n");
  const auto child = write("child2.yaml", "base: badbase.yaml\nname: child\n");
  try {
    (void)usvsim::load_scenario(child);
    FAIL();
  } catch (const usvsim::ConfigError& e) {
    EXPECT_THAT(e.diagnostics().front().str(),
                HasSubstr("badbase.yaml:4:3: error: unknown key 'simulation.dtt'"));
  }
}

TEST_F(ScenarioLoader, SuiteLoadsAndRejectsDuplicates) {
  write("c1.yaml", valid());
  write("ctrl.yaml", "controller: {plugin: adrc}\n");
  const auto good = write("suite.yaml",
                          "name: s\nrepetitions: 3\ncases:\n  - {name: a, scenario: c1.yaml}\n"
                          "controllers:\n  - {name: adrc, file: ctrl.yaml}\n");
  EXPECT_TRUE(usvsim::is_suite_file(good));
  const auto s = usvsim::load_suite(good);
  EXPECT_EQ(s.repetitions, 3);
  ASSERT_EQ(s.cases.size(), 1u);
  const auto bad =
      write("suite2.yaml",
            "name: s\ncases:\n  - {name: a, scenario: c1.yaml}\n  - {name: a, scenario: c1.yaml}\n"
            "controllers:\n  - {name: adrc, file: ctrl.yaml}\n");
  try {
    (void)usvsim::load_suite(bad);
    FAIL();
  } catch (const usvsim::ConfigError& e) {
    EXPECT_THAT(e.diagnostics().front().str(), HasSubstr("suite2.yaml:4:"));
    EXPECT_THAT(e.diagnostics().front().message, HasSubstr("duplicate case name"));
  }
}

// Wave limits (hydro/waves.hpp, one definition for the loader and the wave model): Hs <= 20 m
// whatever the input form, steepness Hs / lambda_p below 1/7, spreading and components.
TEST_F(ScenarioLoader, WindSpeedGivingHsAboveTwentyMetres) {
  // U19.5 = 40 m/s: Hs = 0.21 U^2 / g = 34 m, beyond the 20 m limit.
  expect_error(
      valid("environment:\n  waves:\n    spectrum: pierson-moskowitz\n    wind_speed: 40\n"), 10,
      "environment.waves.wind_speed", "above the limit 20 m");
  // 30 m/s gives 19.2 m: accepted.
  EXPECT_NO_THROW((void)usvsim::load_scenario(write(
      "ok.yaml",
      valid("environment:\n  waves:\n    spectrum: pierson-moskowitz\n    wind_speed: 30\n"))));
}
TEST_F(ScenarioLoader, HsAboveTwentyMetres) {
  expect_error(valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 21\n"), 10,
               "environment.waves.hs", "[0, 20]");
}
TEST_F(ScenarioLoader, BreakingSteepness) {
  // Hs 6 m at Tp 1 s: lambda_p = g / (2 pi) = 1.56 m, Hs / lambda_p = 3.8.
  expect_error(valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 6\n    tp: 1\n"), 11,
               "environment.waves.tp", "breaking limit 1/7");
  // A sea state with a short Tp: the error is on tp too.
  expect_error(valid("environment:\n  waves:\n    spectrum: pierson-moskowitz\n    sea_state: 6\n"
                     "    tp: 2\n"),
               11, "environment.waves.tp", "steepness");
  // Hs 1 m at Tp 3 s: lambda_p = 14.05 m, 0.071: accepted.
  EXPECT_NO_THROW((void)usvsim::load_scenario(write(
      "ok.yaml", valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 1\n    tp: 3\n"))));
}
TEST_F(ScenarioLoader, SteepnessFromABaseNamesTheOverridingKey) {
  write("wbase.yaml", valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 4\n"));
  expect_error("base: wbase.yaml\nenvironment:\n  waves:\n    tp: 1.5\n", 4, "environment.waves.tp",
               "breaking limit");
}
TEST_F(ScenarioLoader, SpreadingAndComponentsHaveOneLimit) {
  auto waves = [](const std::string& extra) {
    return valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 1\n" + extra);
  };
  EXPECT_NO_THROW((void)usvsim::load_scenario(write("ok.yaml", waves("    spreading_s: 100\n"))));
  expect_error(waves("    spreading_s: 101\n"), 11, "environment.waves.spreading_s", "[0, 100]");
  EXPECT_NO_THROW((void)usvsim::load_scenario(write("ok2.yaml", waves("    components: 4096\n"))));
  expect_error(waves("    components: 4097\n"), 11, "environment.waves.components", "4096");
  EXPECT_EQ(usvsim::hydro::kMaxSpreadingExponent, 100.0);
  EXPECT_EQ(usvsim::hydro::kMaxWaveComponents, 4096);
}

// Names become folder names, CSV fields and telemetry headers: valid UTF-8, no NUL or other
// control character (given as YAML escapes, which the file's own pre-scan cannot see).
TEST_F(ScenarioLoader, NameWithInvalidUtf8OrNulIsRefused) {
  auto with_name = [](const std::string& name_line) {
    std::string v = valid();
    v.replace(0, v.find('\n'), name_line);
    return v;
  };
  expect_error(with_name("name: \"a\\0b\""), 1, "name", "control character 0x00");
  expect_error(with_name("name: \"a\\x01\""), 1, "name", "control character 0x01");
  expect_error(with_name("name: ab\xff"), 1, "name", "invalid UTF-8");
  expect_error(with_name("name: a\xc3("), 1, "name", "invalid UTF-8");        // bad continuation
  expect_error(with_name("name: \xc0\xaf"), 1, "name", "invalid UTF-8");      // overlong '/'
  expect_error(with_name("name: \xed\xa0\x80"), 1, "name", "invalid UTF-8");  // a surrogate
  const auto d = first_error(with_name("name: \"x\\0\""));
  EXPECT_EQ(d.line, 1);
  EXPECT_EQ(d.col, 7);  // the value's position
  // Valid UTF-8 (2, 3 and 4 bytes) and a comma or quote are fine (CSV fields are escaped).
  const auto spec = usvsim::load_scenario(
      write("utf8.yaml", with_name("name: \"K\xc3\xb8"
                                   "benhavn \xe2\x80\x94 \xf0\x9f\x9a\xa2, \\\"q\\\"\"")));
  EXPECT_EQ(spec.name,
            "K\xc3\xb8"
            "benhavn \xe2\x80\x94 \xf0\x9f\x9a\xa2, \"q\"");
  // Suite case names too.
  write("c1.yaml", valid());
  write("ctrl.yaml", "controller: {plugin: adrc}\n");
  const auto suite = write("suite.yaml",
                           "name: s\ncases:\n  - {name: \"a\\0b\", scenario: c1.yaml}\n"
                           "controllers:\n  - {name: adrc, file: ctrl.yaml}\n");
  try {
    (void)usvsim::load_suite(suite);
    ADD_FAILURE() << "a NUL in a case name was accepted";
  } catch (const usvsim::ConfigError& e) {
    EXPECT_THAT(e.diagnostics().front().str(), HasSubstr("suite.yaml:3:"));
    EXPECT_THAT(e.diagnostics().front().message, HasSubstr("cases[0].name"));
  }
}

// An unknown key's "expected one of" list names every key the section allows, also those the
// file does not use (sections read only when present).
TEST_F(ScenarioLoader, UnknownKeyListsEveryAllowedKey) {
  const auto top = first_error("nmae: x\n" + valid());
  for (const char* k : {"allocation", "base", "controller", "description", "environment",
                        "guidance", "initial", "mission", "name", "output", "render", "seed",
                        "sensors", "simulation", "thrust_program", "vessel"}) {
    EXPECT_THAT(top.message, HasSubstr(k)) << top.str();
  }
  const auto waves =
      first_error(valid("environment:\n  waves:\n    spectrum: jonswap\n    hs: 1\n"
                        "    height: 2\n"));
  for (const char* k : {"components", "from_deg", "gamma", "hs", "sea_state", "spectrum",
                        "spreading_s", "tp", "wind_speed"}) {
    EXPECT_THAT(waves.message, HasSubstr(k)) << waves.str();
  }
  const auto env = first_error(valid("environment:\n  salinity: 35\n"));
  for (const char* k : {"air_density", "current", "gravity", "kinematic_viscosity", "water_density",
                        "waves", "wind"}) {
    EXPECT_THAT(env.message, HasSubstr(k)) << env.str();
  }
  const auto mission = first_error(
      "name: ok\nvessel: vessel.yaml\nmission:\n  waypoints: [[0, 0], [10, 0]]\n  sped: 1\n"
      "thrust_program:\n  commands:\n    - {t: 0, thrust: [10, 10, 0]}\n");
  for (const char* k :
       {"arrival_tolerance", "map", "route", "speed", "turning_radius", "waypoints"}) {
    EXPECT_THAT(mission.message, HasSubstr(k)) << mission.str();
  }
}

}  // namespace
