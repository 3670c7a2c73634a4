#include "usvsim/hydro/current.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "checks_internal.hpp"

namespace usvsim::hydro {

using detail::require_positive;

void validate(const CurrentSpec& spec) {
  check_fields(kCurrentSpecFields, spec);
  require_positive("CurrentSpec.exponent", spec.exponent,
                   "power-law exponent must be a finite number > 0");
}

CurrentModel::CurrentModel(const CurrentSpec& spec) : spec_(spec) {
  validate(spec);
  surface_N_ = spec.speed * detail::flow_direction_N(spec.from_deg);
}

Eigen::Vector3d CurrentModel::velocity_N(double depth) const {
  const double d = depth > 0.0 ? depth : 0.0;  // NaN depth also lands here: surface value
  const double h = spec_.reference_depth;
  double f = 1.0;
  switch (spec_.profile) {
    case CurrentSpec::Profile::Uniform:
      break;
    case CurrentSpec::Profile::Linear:
      f = d < h ? 1.0 - d / h : 0.0;
      break;
    case CurrentSpec::Profile::PowerLaw:
      f = d < h ? std::pow((h - d) / h, spec_.exponent) : 0.0;
      break;
  }
  return f * surface_N_;
}

}  // namespace usvsim::hydro
