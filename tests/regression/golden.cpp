// Golden results: a 120 s version of each paper case with each controller. Key metrics
// (with a tolerance for another toolchain) and, as a separate same-toolchain check, a hash
// of the whole telemetry are compared with tests/data/golden/paper_120s.json.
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

#include "support/cli.hpp"
#include "support/fixtures.hpp"
#include "usvsim/model.hpp"
#include "usvsim/simulation.hpp"

namespace fs = std::filesystem;

namespace {

using usvsim_test::slurp;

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

nlohmann::ordered_json run_all() {
  usvsim_test::fixtures::use_build_plugins();
  nlohmann::ordered_json out;
  for (const char* c : {"calm", "current", "waves", "current_waves"}) {
    for (const char* k : {"adrc", "pid", "adrc_model"}) {
      auto spec = usvsim::load_scenario(
          kSrc / "scenarios/paper" / (std::string(c) + ".yaml"),
          {kSrc / "scenarios/paper/controllers" / (std::string(k) + ".yaml")});
      spec.simulation.duration = 120.0;
      // One folder per test: ctest runs this program's tests in parallel (-j).
      const fs::path dir = fs::path(USVSIM_TEST_TMP) /
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() /
                           (std::string(c) + "_" + k);
      fs::remove_all(dir);
      usvsim::RunOptions ro;
      ro.out_dir = dir;
      const auto r = usvsim::run(usvsim::compile(spec), ro);
      EXPECT_FALSE(r.failed) << c << "/" << k << ": " << r.failure_reason;
      nlohmann::ordered_json j;
      j["rms_xte_m"] = r.metrics.rms_xte_m;
      j["max_xte_m"] = r.metrics.max_xte_m;
      j["motor_Ah"] = r.metrics.motor_Ah;
      j["total_Ah"] = r.metrics.total_Ah;
      j["path_time_s"] = r.metrics.path_time_s;
      j["telemetry_fnv1a"] = std::to_string(fnv1a(slurp(dir / "telemetry.csv")));
      out[std::string(c) + "/" + k] = j;
    }
  }
  return out;
}

// The file on disk, or regenerate it (USVSIM_REGEN_GOLDEN=1) and skip.
nlohmann::json golden_or_regen(const nlohmann::ordered_json& now) {
  if (std::getenv("USVSIM_REGEN_GOLDEN")) {
    std::ofstream(kGolden) << now.dump(2) << '\n';
    return {};
  }
  if (!fs::exists(kGolden)) {
    ADD_FAILURE() << "missing " << kGolden << "; run tools/regen-golden";
    return {};
  }
  return nlohmann::json::parse(slurp(kGolden));
}

// The golden file covers exactly the cases run_all() runs: an empty file, a missing case or a
// case nobody runs any more is a failure, not a pass over fewer comparisons.
bool golden_covers(const nlohmann::json& golden, const nlohmann::ordered_json& now) {
  if (!golden.is_object() || golden.empty()) {
    ADD_FAILURE() << kGolden << " holds no cases; run tools/regen-golden";
    return false;
  }
  bool ok = true;
  for (const auto& [key, value] : now.items()) {
    if (!golden.contains(key)) {
      ADD_FAILURE() << kGolden << " lacks the case " << key << "; run tools/regen-golden";
      ok = false;
    }
  }
  for (const auto& [key, value] : golden.items()) {
    if (!now.contains(key)) {
      ADD_FAILURE() << kGolden << " holds the case " << key << ", which is no longer run";
      ok = false;
    }
  }
  return ok;
}

// The metrics, with a tolerance for another compiler or flags: a different order of the
// floating-point operations (vectorisation, FMA contraction) changes a step's result by a
// few units in the last place (1e-16 relative). The closed loop is stable, so such a
// difference is damped rather than amplified; summed over the 12 000 physics steps of a
// 120 s run it stays below about 1e-11 relative. 1e-6 leaves five orders of magnitude for
// the transient growth of a stable but non-normal loop, and is still far below any change
// of physics or control (those move the RMS XTE in the third digit or earlier).
TEST(Golden, PaperCases120sMetrics) {
  const auto now = run_all();
  const auto golden = golden_or_regen(now);
  if (golden.is_null()) GTEST_SKIP() << "regenerated " << kGolden;
  ASSERT_TRUE(golden_covers(golden, now));
  for (const auto& [key, g] : golden.items()) {
    const auto& n = now[key];
    for (const char* m : {"rms_xte_m", "max_xte_m", "motor_Ah", "total_Ah", "path_time_s"}) {
      ASSERT_TRUE(g.contains(m)) << key << ": golden file lacks " << m << "; tools/regen-golden";
      const double a = g[m].get<double>(), b = n[m].get<double>();
      EXPECT_NEAR(b, a, 1e-6 * std::max(1.0, std::abs(a))) << key << " " << m;
    }
  }
}

// SAME-TOOLCHAIN CHECK: the hash of every telemetry byte. The same binary and inputs give
// bitwise identical telemetry (the simulation is deterministic), so with the compiler and
// flags that wrote the golden file this catches any change at all, telemetry format
// included. Another compiler may legitimately fail this one while the metrics test passes.
TEST(Golden, PaperCases120sTelemetryHashSameToolchain) {
  const auto now = run_all();
  const auto golden = golden_or_regen(now);
  if (golden.is_null()) GTEST_SKIP() << "regenerated " << kGolden;
  ASSERT_TRUE(golden_covers(golden, now));
  for (const auto& [key, g] : golden.items()) {
    ASSERT_TRUE(g.contains("telemetry_fnv1a")) << key << ": golden file lacks its hash";
    EXPECT_EQ(now[key]["telemetry_fnv1a"].get<std::string>(),
              g["telemetry_fnv1a"].get<std::string>())
        << key << ": telemetry changed (regenerate deliberately with tools/regen-golden)";
  }
}

}  // namespace

namespace {

// Paper-level sanity on the full route (not tuned to pass): in the 0.5 m/s current from the
// north both controllers complete the route without touching a quay. Under L1 guidance with crab
// compensation and exact allocation the vessel crabs on the cross-current legs instead of
// holding its bow on the path with the bow thruster (25 N against the ~39 N of cross-flow drag
// of a beam-on 0.5 m/s current), so the bow thruster is at its limit for at most a quarter of the
// route (under the pursuit law with the exact mixer it is 85-100 % of the cross legs).
TEST(PaperSanity, CurrentCaseCompletesAndCrabsWithoutBowSaturation) {
  usvsim_test::fixtures::use_build_plugins();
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

// The paper's two wave cases with the wave filter of docs/studies/waves_diagnosis.md (a notch at
// the sea's peak frequency on the measured u, v:
// scenarios/studies/waves_diagnosis/paper_*_wf.yaml), seeds 1-5 as the paper suite's repetitions:
// every run of both controllers completes the route, and at most one run of the 20 touches a quay,
// once. Measured: ADRC sea state 4 seed 5 touches once (without the reflection drift of
// docs/WAVES.md, none does); without the filter 3 of these 20 runs touch a quay (4, 3 and 9
// contacts) and 2 of them capsize, which is what this test tells apart. "All 40 runs complete, no
// vessel on a quay" holds with the filter only as "all complete, one contact".
TEST(PaperSanity, WaveCasesWithTheWaveFilterAllComplete) {
  usvsim_test::fixtures::use_build_plugins();
  const fs::path dir = kSrc / "scenarios/studies/waves_diagnosis";
  long contacts = 0;
  int runs_with_contact = 0;
  for (const char* c : {"paper_waves_wf.yaml", "paper_current_waves_wf.yaml"}) {
    for (const char* k : {"adrc", "pid"}) {
      for (uint64_t seed = 1; seed <= 5; ++seed) {
        auto spec = usvsim::load_scenario(
            dir / c, {kSrc / "scenarios/paper/controllers" / (std::string(k) + ".yaml")});
        spec.seed = seed;
        const auto r = usvsim::run(usvsim::compile(spec), usvsim::RunOptions{});
        const std::string what = std::string(c) + " " + k + " seed " + std::to_string(seed);
        ASSERT_FALSE(r.failed) << what << ": " << r.failure_reason;
        EXPECT_TRUE(r.completed) << what;
        contacts += r.metrics.collisions;
        runs_with_contact += r.metrics.collisions > 0 ? 1 : 0;
      }
    }
  }
  EXPECT_LE(runs_with_contact, 1);
  EXPECT_LE(contacts, 1);
}

}  // namespace
