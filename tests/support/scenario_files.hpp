// Scenario files written by a test and the first loader error they give: what several loader
// tests share (each test program has its own USVSIM_TEST_TMP folder).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "usvsim/scenario.hpp"

namespace usvsim_test {

// Writes `text` to USVSIM_TEST_TMP/name and returns that path.
inline std::filesystem::path write(const std::string& name, const std::string& text) {
  const std::filesystem::path d = std::filesystem::path(USVSIM_TEST_TMP);
  std::filesystem::create_directories(d);
  std::ofstream(d / name) << text;
  return d / name;
}

// The first diagnostic of loading `f` as a scenario, as printed; "" when it loads.
inline std::string first_error(const std::filesystem::path& f) {
  try {
    (void)usvsim::load_scenario(f);
  } catch (const usvsim::ConfigError& e) {
    return e.diagnostics().front().str();
  }
  return "";
}

}  // namespace usvsim_test
