// Internal to hydro/src: the argument checks of the environment models (spectrum.cpp,
// waves.cpp, current.cpp, wind.cpp), one wording for each kind of bad value.
#pragma once

#include <Eigen/Core>

namespace usvsim::hydro::detail {

// Throws std::invalid_argument "field = value: why" (the value to 17 digits).
[[noreturn]] void bad(const char* field, double value, const char* why);
// Throws std::invalid_argument naming `field` unless v is finite.
void require_finite(const char* field, double v);
// bad(field, v, why) unless v is finite and >= 0.
void require_nonneg(const char* field, double v, const char* why);
// bad(field, v, why) unless v is finite and > 0.
void require_positive(const char* field, double v, const char* why);
// bad(...) unless `deg`, a compass direction, is in [0, 360) degrees.
void require_direction(const char* field, double deg);
// The unit vector (N frame, horizontal) of a flow that comes from `from_deg` (compass degrees,
// the meteorological convention): it goes towards from + 180 deg.
Eigen::Vector3d flow_direction_N(double from_deg);

}  // namespace usvsim::hydro::detail
