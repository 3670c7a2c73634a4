// A configuration problem at a file position (FILE:LINE:COL and a message naming the key),
// and the exception that carries every problem of a load. Kept apart from yaml_reader.hpp so
// that code which only reports or stores diagnostics (scenario.hpp, mission.hpp, the CLI)
// does not pull in yaml-cpp.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace usvsim {

struct Diagnostic {
  std::string file;
  int line = 0;  // 1-based; 0 when unknown
  int col = 0;   // 1-based
  std::string message;
  [[nodiscard]] std::string str() const;  // "FILE:LINE:COL: error: MESSAGE"
};

// The diagnostic at `where`'s position with `message`.
[[nodiscard]] inline Diagnostic at(const Diagnostic& where, std::string message) {
  Diagnostic d = where;
  d.message = std::move(message);
  return d;
}

// Thrown by loaders when a file (or a file it references) has errors.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diags);
  [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const { return diags_; }

 private:
  std::vector<Diagnostic> diags_;
};

}  // namespace usvsim
