// Golden results: a 120 s version of each paper case with each controller. Key metrics
// and a hash of the whole telemetry are compared with tests/data/golden/paper_120s.json.
// Any change of physics, guidance, controllers or telemetry format changes the hash; a
// deliberate change regenerates the file with
//   USVSIM_REGEN_GOLDEN=1 build/tests/regression_golden
// (tools/regen-golden does exactly that) and the diff is reviewed like code.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "usvsim/model.hpp"
#include "usvsim/simulation.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSrc = USVSIM_SOURCE_DIR;
const fs::path kGolden = kSrc / "tests/data/golden/paper_120s.json";

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::ordered_json run_all() {
  const std::string plugins = std::string(USVSIM_BINARY_DIR) + "/lib";
  setenv("USVSIM_PLUGIN_PATH", plugins.c_str(), 1);
  nlohmann::ordered_json out;
  for (const char* c : {"calm", "current", "waves", "current_waves"}) {
    for (const char* k : {"adrc", "pid"}) {
      auto spec = usvsim::load_scenario(
          kSrc / "scenarios/paper" / (std::string(c) + ".yaml"),
          {kSrc / "scenarios/paper/controllers" / (std::string(k) + ".yaml")});
      spec.simulation.duration = 120.0;
      const fs::path dir = fs::path(USVSIM_TEST_TMP) / (std::string(c) + "_" + k);
      fs::remove_all(dir);
      usvsim::RunOptions ro;
      ro.out_dir = dir;
      const auto r = usvsim::run(usvsim::compile(spec), ro);
      EXPECT_FALSE(r.failed) << c << "/" << k << ": " << r.failure_reason;
      nlohmann::ordered_json j;
      j["rms_xte_m"] = r.metrics.rms_xte_m;
      j["max_xte_m"] = r.metrics.max_xte_m;
      j["battery_Ah"] = r.metrics.battery_Ah;
      j["path_time_s"] = r.metrics.path_time_s;
      j["telemetry_fnv1a"] = std::to_string(fnv1a(slurp(dir / "telemetry.csv")));
      out[std::string(c) + "/" + k] = j;
    }
  }
  return out;
}

TEST(Golden, PaperCases120s) {
  const auto now = run_all();
  if (std::getenv("USVSIM_REGEN_GOLDEN")) {
    std::ofstream(kGolden) << now.dump(2) << '\n';
    GTEST_SKIP() << "regenerated " << kGolden;
  }
  ASSERT_TRUE(fs::exists(kGolden)) << "missing " << kGolden << "; run USVSIM_REGEN_GOLDEN=1 "
                                   << "build/tests/regression_golden";
  const auto golden = nlohmann::json::parse(slurp(kGolden));
  for (const auto& [key, g] : golden.items()) {
    ASSERT_TRUE(now.contains(key)) << key;
    const auto& n = now[key];
    // Same binary and inputs give bitwise identical telemetry; across compilers the
    // metrics may move in the last digits, hence a relative 1e-9 on them and the hash
    // reported separately.
    for (const char* m : {"rms_xte_m", "max_xte_m", "battery_Ah"}) {
      const double a = g[m].get<double>(), b = n[m].get<double>();
      EXPECT_NEAR(b, a, 1e-9 * std::max(1.0, std::abs(a))) << key << " " << m;
    }
    EXPECT_EQ(n["telemetry_fnv1a"].get<std::string>(), g["telemetry_fnv1a"].get<std::string>())
        << key << ": telemetry changed (regenerate deliberately with USVSIM_REGEN_GOLDEN=1)";
  }
}

}  // namespace

namespace {

// Paper-level sanity on the full route (not tuned to pass): in the 0.5 m/s current from the
// north both controllers complete the route without touching a quay. Under L1 guidance with crab
// compensation and exact allocation the vessel crabs on the cross-current legs instead of
// holding its bow on the path with the bow thruster (25 N against the ~39 N of cross-flow drag
// of a beam-on 0.5 m/s current), so the bow thruster is at its limit for at most a quarter of the
// route (issue 11's criterion; under the paper's pursuit law it was 85-100 % of the cross legs).
TEST(PaperSanity, CurrentCaseCompletesAndCrabsWithoutBowSaturation) {
  const std::string plugins = std::string(USVSIM_BINARY_DIR) + "/lib";
  setenv("USVSIM_PLUGIN_PATH", plugins.c_str(), 1);
  for (const char* k : {"adrc", "pid"}) {
    auto spec =
        usvsim::load_scenario(kSrc / "scenarios/paper/current.yaml",
                              {kSrc / "scenarios/paper/controllers" / (std::string(k) + ".yaml")});
    const auto r = usvsim::run(usvsim::compile(spec), usvsim::RunOptions{});
    ASSERT_FALSE(r.failed) << k << ": " << r.failure_reason;
    EXPECT_TRUE(r.completed) << k;
    ASSERT_EQ(r.metrics.saturation_fraction.size(), 3u);
    EXPECT_LT(r.metrics.saturation_fraction[2], 0.25) << k << ": bow thruster saturation fraction";
    EXPECT_EQ(r.metrics.collisions, 0) << k;
  }
}

}  // namespace
