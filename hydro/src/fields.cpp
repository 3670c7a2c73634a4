// Field tables: the texts of their bounds and the error of check_fields (fields.hpp).
#include "usvsim/hydro/fields.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace usvsim::hydro {

namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::string bounds_text(const Bounds& b) {
  const bool has_lo = std::isfinite(b.lo);
  const bool has_hi = std::isfinite(b.hi);
  if (has_lo && has_hi) {
    return std::string(b.lo_open ? "(" : "[") + number_text(b.lo) + ", " + number_text(b.hi) +
           (b.hi_open ? ")" : "]");
  }
  if (has_lo) return (b.lo_open ? "> " : ">= ") + number_text(b.lo);
  if (has_hi) return (b.hi_open ? "< " : "<= ") + number_text(b.hi);
  return "";
}

std::string describe_bounds(const Bounds& b, std::string_view unit) {
  std::string out = "a number";
  const std::string interval = bounds_text(b);
  if (!interval.empty()) {
    out += (std::isfinite(b.lo) && std::isfinite(b.hi) ? " in " : " ") + interval;
  }
  if (!unit.empty()) out += " (" + std::string(unit) + ")";
  return out;
}

std::string describe_integer_bounds(const Bounds& b) {
  std::ostringstream os;
  os << "an integer in [" << static_cast<long long>(b.lo) << ", " << static_cast<long long>(b.hi)
     << "]";
  return os.str();
}

namespace detail {

void bad_field(std::string_view table, std::string_view key, double value,
               const std::string& expected) {
  std::ostringstream os;
  os.precision(17);
  os << table << "." << key << " = " << value << ": expected " << expected;
  throw std::invalid_argument(os.str());
}

}  // namespace detail

}  // namespace usvsim::hydro
