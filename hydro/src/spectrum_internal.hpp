// Internal to hydro/src: what waves.cpp (the wave field) takes from spectrum.cpp (the spectra).
#pragma once

#include "checks_internal.hpp"
#include "usvsim/hydro/waves.hpp"

namespace usvsim::hydro::detail {

// S(w) of the resolved sea, m^2 s (0 for w <= 0 and in calm water).
double density(const ResolvedSea& sea, const WaveSpec& spec, double w);
// Integral of S over [lo, hi]: composite 5-point Gauss-Legendre on `pieces` sub-intervals.
double integrate(const ResolvedSea& sea, const WaveSpec& spec, double lo, double hi, int pieces);

}  // namespace usvsim::hydro::detail
