// Diagnostic formatting and ConfigError (diagnostic.hpp).
#include "usvsim/diagnostic.hpp"

#include <sstream>
#include <utility>

namespace usvsim {

std::string Diagnostic::str() const {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ':' << line << ':' << col;
  os << ": error: " << message;
  return os.str();
}

ConfigError::ConfigError(std::vector<Diagnostic> diags)
    : std::runtime_error(diags.empty() ? std::string("configuration error") : diags.front().str()),
      diags_(std::move(diags)) {}

}  // namespace usvsim
