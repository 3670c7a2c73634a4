// `usvsim validate` loads each referenced plugin (ABI check, create with the config,
// destroy) in a child process, and maps a config error to the scenario's file:line:col.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

#include "support/cli.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using namespace usvsim_test;

int validate(const fs::path& file, const fs::path& log) {
  return usvsim("validate " + file.string(), log);
}

struct Case {
  const char* name;
  const char* controller;  // YAML of the controller section
  const char* expected;    // in the output, after "FILE:"
};

// The case in test output (without it GoogleTest prints the struct's bytes).
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ValidatePlugin : public ::testing::TestWithParam<Case> {};

TEST_P(ValidatePlugin, ReportsThePluginProblemAtTheScenarioPosition) {
  const Case c = GetParam();
  const fs::path dir = fs::path(USVSIM_TEST_TMP) / c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path f = dir / "s.yaml";
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string() << "\n"
                   << c.controller;
  const int rc = validate(f, dir / "log.txt");
  const std::string log = slurp(dir / "log.txt");
  EXPECT_EQ(rc, 2) << log;
  EXPECT_THAT(log, HasSubstr(f.string() + ":" + c.expected)) << log;
}

INSTANTIATE_TEST_SUITE_P(
    Plugins, ValidatePlugin,
    ::testing::Values(
        Case{"config_typo", "controller:\n  plugin: adrc\n  config:\n    heading: {wox: 3}\n",
             "5:15: error: controller.config.heading.wox: "},
        Case{"abi", "controller: {plugin: test_abi99}\n", "2:13: error: controller: "},
        Case{"not_a_plugin", "controller: {plugin: /etc/hostname}\n",
             "2:13: error: controller: cannot load controller plugin library"},
        Case{"crashing_constructor", "controller: {plugin: faulty_ctor}\n",
             "2:13: error: controller: plugin usvsim_controller_faulty_ctor.so: SIGSEGV in "
             "dlopen"},
        Case{"create_fails", "controller: {plugin: test_create_fails}\n",
             "2:13: error: controller: controller plugin 'test_create_fails'"}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

TEST(ValidatePlugin, ShippedSuiteIsOk) {
  const fs::path dir = fs::path(USVSIM_TEST_TMP);
  fs::create_directories(dir);
  EXPECT_EQ(validate(kSrc / "scenarios/paper/suite.yaml", dir / "suite.txt"), 0)
      << slurp(dir / "suite.txt");
}

// The field-trial suite and the k_ff study (docs/ADRC_MODEL.md) validate with every controller file
// and the adrc_model plugin loaded; a k_ff out of [0, 1] is an error at its key.
TEST(ValidatePlugin, FieldSuiteAndKffStudyAreOk) {
  const fs::path dir = fs::path(USVSIM_TEST_TMP);
  fs::create_directories(dir);
  EXPECT_EQ(validate(kSrc / "scenarios/field/suite.yaml", dir / "field.txt"), 0)
      << slurp(dir / "field.txt");
  EXPECT_EQ(validate(kSrc / "scenarios/studies/kff/suite.yaml", dir / "kff.txt"), 0)
      << slurp(dir / "kff.txt");
  const fs::path f = dir / "bad_kff.yaml";
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string() << "\n"
                   << "controller:\n  plugin: adrc_model\n  config:\n    lateral: {k_ff: 2}\n";
  EXPECT_EQ(validate(f, dir / "bad_kff.txt"), 2);
  EXPECT_THAT(slurp(dir / "bad_kff.txt"), HasSubstr("key 'lateral.k_ff' must be in [0, 1]"));
}

}  // namespace
