// libFuzzer harness over the YAML loaders: each input is written to a file inside a copy of
// the source tree's scenarios/ and assets/ (so the relative base/vessel/map references of a
// mutated shipped scenario resolve), then loaded as a scenario, a suite, a harbour map and
// a vessel asset. A ConfigError is the expected outcome for bad input; anything else (a
// crash, a sanitizer report, another exception type escaping) is a finding. The same input,
// parsed as JSON, goes through `bench merge`'s shard manifest check, whose bad-input outcome is
// std::invalid_argument (tests/fuzz/corpus/shard_manifest.json seeds it).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shard_manifest_check.hpp"
#include "usvsim/map.hpp"
#include "usvsim/mission.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/vessel_asset.hpp"

namespace fs = std::filesystem;

namespace {

fs::path g_input;

void setup() {
  const fs::path root = fs::temp_directory_path() / ("usvsim_fuzz_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path src = USVSIM_SOURCE_DIR;
  fs::copy(src / "scenarios", root / "scenarios", fs::copy_options::recursive);
  fs::copy(src / "assets", root / "assets", fs::copy_options::recursive);
  g_input = root / "scenarios/paper/fuzz_input.yaml";
}

template <class F>
void expect_config_error_only(F&& f) {
  try {
    f();
  } catch (const usvsim::ConfigError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (g_input.empty()) setup();
  {
    std::ofstream out(g_input, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  expect_config_error_only([] {
    // A scenario that loads goes on to its mission checks (map, path, exact quay clearance,
    // start position), as compile() runs them: they report diagnostics, never throw.
    const usvsim::ScenarioSpec spec = usvsim::load_scenario(g_input);
    if (!spec.mission) return;
    std::vector<usvsim::Diagnostic> diags;
    const usvsim::ResolvedMission rm = usvsim::resolve_mission(*spec.mission, 2.5, diags);
    if (rm.map) (void)usvsim::check_start_position(*rm.map, spec.initial, usvsim::Pose2N{});
  });
  expect_config_error_only([] { (void)usvsim::load_suite(g_input); });
  expect_config_error_only([] { (void)usvsim::load_map(g_input); });
  expect_config_error_only([] { (void)usvsim::load_vessel(g_input); });
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (!j.is_discarded()) {
    try {
      usvsim::check_shard_manifest(j, "fuzz_input.json", 100000);
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
