// Fixtures several test files share: the shipped vessel assets, loaded once; the
// build's controller plugins on the search path; a paper scenario with a controller overlay.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "usvsim/hydro/vessel.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/vessel_asset.hpp"

namespace usvsim_test::fixtures {

inline const std::filesystem::path kSource = USVSIM_SOURCE_DIR;
inline const std::filesystem::path kBuild = USVSIM_BINARY_DIR;

// The build's plugins (build/lib) on USVSIM_PLUGIN_PATH, and the test plugins
// (build/tests/plugins) after them when `with_test_plugins`.
inline void use_build_plugins(bool with_test_plugins = false) {
  std::string p = (kBuild / "lib").string();
  if (with_test_plugins) p += ":" + (kBuild / "tests/plugins").string();
  setenv("USVSIM_PLUGIN_PATH", p.c_str(), 1);
}

// assets/vessels/NAME.yaml ("v2500" or "otter"), loaded once per test program.
inline const usvsim::hydro::VesselParams& shipped_vessel(const std::string& name) {
  static const usvsim::hydro::VesselParams v2500 =
      usvsim::load_vessel(kSource / "assets/vessels/v2500.yaml");
  static const usvsim::hydro::VesselParams otter =
      usvsim::load_vessel(kSource / "assets/vessels/otter.yaml");
  return name == "otter" ? otter : v2500;
}

// scenarios/paper/SCENARIO.yaml with scenarios/paper/controllers/CONTROLLER.yaml over it.
inline usvsim::ScenarioSpec paper_scenario(const std::string& scenario,
                                           const std::string& controller) {
  return usvsim::load_scenario(kSource / "scenarios/paper" / (scenario + ".yaml"),
                               {kSource / "scenarios/paper/controllers" / (controller + ".yaml")});
}

}  // namespace usvsim_test::fixtures
