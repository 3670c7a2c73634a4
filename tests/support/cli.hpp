// Shared helpers of the tests that drive the usvsim CLI as a user would: read a file, make a
// clean per-test folder, run a usvsim command with the build's plugins on the search path.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace usvsim_test {

namespace fs = std::filesystem;

inline const fs::path kSrc = USVSIM_SOURCE_DIR;
inline const fs::path kBin = USVSIM_BINARY_DIR;

inline std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// An empty folder under the test's own temporary folder (USVSIM_TEST_TMP).
inline fs::path tmp(const std::string& name) {
  fs::path d = fs::path(USVSIM_TEST_TMP) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The real plugins first, then the test plugins (tests/plugins).
inline std::string plugin_path() {
  return (kBin / "lib").string() + ":" + (kBin / "tests/plugins").string();
}

// Runs `usvsim ARGS` with stdout and stderr to LOG; its exit status, or -1 when it did not exit
// normally.
inline int usvsim(const std::string& args, const fs::path& log) {
  const std::string cmd = "USVSIM_PLUGIN_PATH=" + plugin_path() + " " +
                          (kBin / "bin/usvsim").string() + " " + args + " > " + log.string() +
                          " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Every line of a CSV complete (ends with '\n') with as many fields as the header (no quoted
// fields); the number of data rows, or -1 when malformed.
inline int wellformed_rows(const fs::path& csv) {
  const std::string s = slurp(csv);
  if (s.empty() || s.back() != '\n') return -1;
  std::istringstream in(s);
  std::string line;
  std::getline(in, line);
  const auto fields = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  while (std::getline(in, line)) {
    if (std::count(line.begin(), line.end(), ',') != fields) return -1;
    ++rows;
  }
  return rows;
}

}  // namespace usvsim_test
