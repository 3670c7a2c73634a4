// Frequency-dependent radiation damping of the strip hull in the time domain (docs/WAVES.md,
// "Radiation damping").
//
// The linear radiation force of a floating body in the time domain is Cummins' (1962, "The
// impulse response function and ship motions", Schiffstechnik 9) convolution
//   F_rad(t) = -A_inf xi_ddot(t) - int_0^t K(t - tau) xi_dot(tau) dtau,
//   K(t) = (2 / pi) int_0^inf B(omega) cos(omega t) domega,
// with A_inf the infinite-frequency added mass (the Lewis strip values the hull already
// applies, hull.hpp) and B(omega) the radiation damping, which vanishes at low frequency. The
// convolution is replaced by a low-order state-space model whose transfer function
// approximates K(j omega) (Kristiansen, Egeland & Fossen 2005, "Identification and
// realization of a state-space model for the radiation force", Modeling, Identification and
// Control 26(1); Perez & Fossen 2008, "Time- vs. frequency-domain identification of
// parametric radiation force models for marine structures at zero speed", MIC 29(1);
// Perez & Fossen 2009, "A Matlab toolbox for parametric identification of radiation-force
// models of ships and offshore structures", MIC 30(1)). Here one model per degree of freedom
// (heave, roll, pitch), of second order,
//   K(s) = p s / (s^2 + q1 s + q0),   Re K(j omega) = p q1 omega^2 / ((q0 - omega^2)^2 +
//   q1^2 omega^2),
// which has the properties those papers require of a radiation model: a zero at s = 0 (no
// damping at zero frequency), relative degree 1 (K(t) finite at t = 0), stable and passive
// (Re K >= 0 for p, q0, q1 > 0). Its imaginary part is the frequency-dependent added mass
// A(omega) - A_inf = Im K(j omega) / omega that a causal model with that damping must have
// (Kramers-Kronig). The parameters (hull.cpp): the pole pair at the natural frequency,
// q0 = omega_n^2, so that Im K(j omega_n) = 0 and the added mass at resonance stays the strip
// value the hydrostatics and natural periods use; damping ratio q1 / (2 omega_n) = 3, i.e. a
// band-pass whose damping is within a factor 2 of its value at omega_n from 0.16 to 6.2
// omega_n and falls as omega^2 below (a lower ratio couples the model's own poles into the
// body's resonance: with 0.9, the V2500's heave decay splits into two modes of 0.85 and 1.9 s;
// with 3, one mode close to the frequency-independent equivalent); the gain p = q1 B(omega_n),
// B(omega_n) from the strips (heave, pitch: below) or the asset (roll). Below resonance it
// follows the strips' rise rho omega B^2 (V2500 heave at 0.75 rad/s: 0.42 of B(omega_n),
// strips 0.44); above it keeps damping where the 2-D strips' falls off (e^{-2 k T}): the
// response there is inertia-controlled. A higher-order fit of the whole curve (the toolbox's
// frequency-domain identification) would follow both sides; not done.
//
// Section damping: the 2-D heave damping of each strip from the closed-form amplitude ratio of
// Jensen, Mansour & Olsen (2004, "Estimation of ship motions using closed-form expressions",
// Ocean Engineering 31, 61-85, at zero speed): b33 = rho g^2 Abar^2 / omega^3 (the energy
// radiated by the two outgoing waves; e.g. Faltinsen 1990, "Sea loads on ships and offshore
// structures", ch. 3), with Abar = 2 sin(k B / 2) e^{-k T}, k = omega^2 / g (deep water),
// B the waterline beam and T the draft of an equivalent box section (here the section's mean
// depth A / B: the box of the same beam and area). At low frequency Abar -> k B and b33 ->
// rho omega B^2 (the Haskind limit of a body small against the wavelength, excitation
// rho g a B), at high frequency it decays as e^{-2 k T}.
#pragma once

#include <span>
#include <vector>

#include "usvsim/hydro/vessel.hpp"

namespace usvsim::hydro {

// 2-D heave radiation damping (N s/m per m of length) of a box of waterline beam `beam` and
// draft `depth` at frequency omega (Jensen, Mansour & Olsen 2004; see above). 0 for omega <= 0.
double section_heave_damping(double omega, double beam, double depth, const FluidProperties& f);

// K(s) = p s / (s^2 + q1 s + q0).
struct RadiationFit {
  double p = 0.0, q0 = 0.0, q1 = 0.0;
  [[nodiscard]] double damping(double omega) const;     // Re K(j omega)
  [[nodiscard]] double added_mass(double omega) const;  // Im K(j omega) / omega = A - A_inf
  [[nodiscard]] bool active() const { return p > 0.0; }
};

// The waterline of one section at equilibrium: the intervals (centre y, width) where the
// polygon (ys, zs) crosses the plane c0 + cy y + cz z = 0 (one for a monohull section, two for
// a catamaran's). Construction time only (allocates).
struct WaterlineInterval {
  double y_centre = 0.0, width = 0.0;
};
std::vector<WaterlineInterval> waterline_intervals(const double* ys, const double* zs,
                                                   std::size_t n, double c0, double cy, double cz);

// Per-section 2-D heave damping of a section with the given waterline intervals and mean depth
// (the sum over its demihulls, without their interaction), and its roll counterpart about
// y = y_axis: each interval heaving at its lever (an interval across the axis as its two
// halves, each at a quarter of the width), sum (y_j - y_axis)^2 b33(width_j).
double section_heave_damping(double omega, std::span<const WaterlineInterval> wl, double depth,
                             const FluidProperties& f);
double section_roll_damping(double omega, std::span<const WaterlineInterval> wl, double depth,
                            double y_axis, const FluidProperties& f);

// The frequency grid the fits use: 96 points, logarithmic from 0.1 to 60 rad/s (periods
// 0.1-60 s: the wave spectra of sea states 1-6 and the heave/roll/pitch resonances of
// 1-10 m craft).
std::vector<double> radiation_frequency_grid();

}  // namespace usvsim::hydro
