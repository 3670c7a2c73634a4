// Vessel assets (assets/vessels/*.yaml): strict loader into hydro::VesselParams. The schema,
// key by key with units, defaults and ranges, is documented in assets/vessels/README.md.
//
// Every problem is a diagnostic naming FILE:LINE:COL and the key (an unknown key, a wrong type,
// a value out of range), plus the physical checks: a section polygon that does not close,
// has fewer than 3 vertices, zero area or intersects itself; sections out of order or
// overlapping; non-positive or unphysical inertia (a principal moment larger than the sum of
// the other two); a CG or a thruster outside the hull's bounding box (with a 0.25 m margin for
// propellers below the keel or behind the transom); a hull too heavy to float ("sinks: needs X
// m^3, hull holds Y m^3"); no stable upright equilibrium (GM <= 0). All are collected, then
// thrown together as one ConfigError.
#pragma once

#include <filesystem>

#include "usvsim/diagnostic.hpp"  // ConfigError
#include "usvsim/hydro/vessel.hpp"

namespace usvsim {

// Loads and checks a vessel asset; fills VesselParams::hydrostatics for `fluid`.
// Throws ConfigError with every diagnostic.
hydro::VesselParams load_vessel(const std::filesystem::path& path,
                                const hydro::FluidProperties& fluid = {});

// Margin (m) around the hull's bounding box inside which thrusters (and the CG) must lie.
inline constexpr double kThrusterBoxMargin = 0.25;

}  // namespace usvsim
