// Ocean / harbour current (DESIGN.md §4.6): a horizontal water velocity that enters every drag
// term through the relative velocity, never as a push force.
#pragma once

#include <Eigen/Core>
#include <span>

#include "usvsim/hydro/fields.hpp"

namespace usvsim::hydro {

struct CurrentSpec {
  double speed = 0.0;     // m/s (>= 0), speed at the surface
  double from_deg = 0.0;  // deg clockwise from north, [0, 360): where the current comes FROM
  // Depth profile of the speed (the direction does not change with depth):
  //   Uniform:  U(d) = speed
  //   Linear:   U(d) = speed (1 - d / reference_depth) for d < reference_depth, 0 below
  //   PowerLaw: U(d) = speed ((h - d) / h)^exponent, h = reference_depth the water depth, 0 below
  //             (the 1/7 power law of a tidal current over the sea bed, DNV-RP-C205 (2021)
  //             ch. 4 "Current conditions").
  // d < 0 (above the mean surface, in a wave crest) is taken as d = 0.
  enum class Profile { Uniform, Linear, PowerLaw };
  Profile profile = Profile::Uniform;
  double reference_depth = 10.0;  // m (> 0)
  double exponent = 1.0 / 7.0;    // PowerLaw exponent (> 0)
};

inline constexpr EnumName<CurrentSpec::Profile> kCurrentProfileNames[] = {
    {CurrentSpec::Profile::Uniform, "uniform"},
    {CurrentSpec::Profile::Linear, "linear"},
    {CurrentSpec::Profile::PowerLaw, "power-law"}};
constexpr std::span<const EnumName<CurrentSpec::Profile>> enum_names(CurrentSpec::Profile) {
  return kCurrentProfileNames;
}

// The fields of environment.current in a scenario (the exponent is not a scenario key).
inline constexpr auto kCurrentSpecFields = make_fields<CurrentSpec>(
    "CurrentSpec",
    Field<CurrentSpec, double>{"speed", &CurrentSpec::speed, "m/s", Bounds::closed(0.0, 5.0),
                               "speed at the surface"},
    Field<CurrentSpec, double>{"from_deg", &CurrentSpec::from_deg, "deg", Bounds::direction(),
                               "direction the current comes from, clockwise from north"},
    Field<CurrentSpec, CurrentSpec::Profile>{
        "profile",
        &CurrentSpec::profile,
        "-",
        {},
        "depth profile of the speed (power-law: the 1/7 law of a tidal current)"},
    Field<CurrentSpec, double>{"reference_depth", &CurrentSpec::reference_depth, "m",
                               Bounds::positive(),
                               "depth over which the linear and power-law profiles decay"});

// Throws std::invalid_argument naming the field ("CurrentSpec.speed = -1: ...") for a value
// outside kCurrentSpecFields or exponent <= 0.
void validate(const CurrentSpec& spec);

class CurrentModel {
 public:
  CurrentModel() = default;                        // no current
  explicit CurrentModel(const CurrentSpec& spec);  // validates

  // Water velocity in NED at `depth` m below the mean surface (horizontal; z component 0).
  // A current from the north flows south: velocity_N = (-speed, 0, 0).
  Eigen::Vector3d velocity_N(double depth = 0.0) const;

  const CurrentSpec& spec() const { return spec_; }

 private:
  CurrentSpec spec_;
  Eigen::Vector3d surface_N_ = Eigen::Vector3d::Zero();  // velocity at d = 0
};

}  // namespace usvsim::hydro
