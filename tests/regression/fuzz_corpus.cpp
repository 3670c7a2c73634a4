// Replays the fuzzer's committed reproducers (tests/fuzz/corpus) through the loaders in the
// main build: each input loads or fails with a ConfigError, nothing else (tools/fuzz does
// the same under libFuzzer with address+undefined sanitizers).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "usvsim/map.hpp"
#include "usvsim/mission.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/vessel_asset.hpp"

namespace fs = std::filesystem;

namespace {

template <class F>
std::string outcome(F&& f) {
  try {
    f();
  } catch (const usvsim::ConfigError&) {
    return "";
  } catch (const std::exception& e) {
    return std::string("unexpected exception: ") + e.what();
  }
  return "";
}

TEST(FuzzCorpus, EveryReproducerGivesAConfigErrorOrLoads) {
  const fs::path src = USVSIM_SOURCE_DIR;
  // Inside a copy of scenarios/ and assets/, as the fuzzer runs, so relative references resolve.
  const fs::path root = fs::path(USVSIM_TEST_TMP) / "tree";
  fs::remove_all(root);
  fs::create_directories(root);
  fs::copy(src / "scenarios", root / "scenarios", fs::copy_options::recursive);
  fs::copy(src / "assets", root / "assets", fs::copy_options::recursive);
  const fs::path input = root / "scenarios/paper/fuzz_input.yaml";
  int n = 0;
  for (const auto& e : fs::directory_iterator(src / "tests/fuzz/corpus")) {
    fs::copy_file(e.path(), input, fs::copy_options::overwrite_existing);
    const std::string name = e.path().filename().string();
    EXPECT_EQ(outcome([&] {
                const usvsim::ScenarioSpec spec = usvsim::load_scenario(input);
                if (!spec.mission) return;
                std::vector<usvsim::Diagnostic> diags;  // as fuzz_loaders.cpp: mission checks
                const auto rm = usvsim::resolve_mission(*spec.mission, 2.5, diags);
                if (rm.map) (void)usvsim::check_start_position(*rm.map, spec.initial, {});
              }),
              "")
        << name;
    EXPECT_EQ(outcome([&] { (void)usvsim::load_suite(input); }), "") << name;
    EXPECT_EQ(outcome([&] { (void)usvsim::load_map(input); }), "") << name;
    EXPECT_EQ(outcome([&] { (void)usvsim::load_vessel(input); }), "") << name;
    ++n;
  }
  EXPECT_GE(n, 13);
}

}  // namespace
