// The argument checks of the environment models: see checks_internal.hpp.
#include "checks_internal.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace usvsim::hydro::detail {

[[noreturn]] void bad(const char* field, double value, const char* why) {
  std::ostringstream os;
  os.precision(17);
  os << field << " = " << value << ": " << why;
  throw std::invalid_argument(os.str());
}

void require_finite(const char* field, double v) {
  if (!std::isfinite(v)) bad(field, v, "must be a finite number");
}

void require_nonneg(const char* field, double v, const char* why) {
  if (!std::isfinite(v) || v < 0.0) bad(field, v, why);
}

void require_positive(const char* field, double v, const char* why) {
  if (!std::isfinite(v) || !(v > 0.0)) bad(field, v, why);
}

void require_direction(const char* field, double deg) {
  if (!std::isfinite(deg) || deg < 0.0 || deg >= 360.0) {
    bad(field, deg, "direction must be in [0, 360) degrees");
  }
}

Eigen::Vector3d flow_direction_N(double from_deg) {
  const double from = from_deg * std::numbers::pi / 180.0;
  // Minus the unit vector it comes from.
  return Eigen::Vector3d(-std::cos(from), -std::sin(from), 0.0);
}

}  // namespace usvsim::hydro::detail
