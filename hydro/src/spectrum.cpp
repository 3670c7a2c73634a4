// The wave spectra (Pierson-Moskowitz in its Hs and wind forms, JONSWAP), their validation,
// resolution and integration; the wave field built from them is waves.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "spectrum_internal.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/hydro/waves.hpp"

namespace usvsim::hydro {

namespace {

using usvsim::hydro::kPi;
constexpr double kTwoPi = 2.0 * kPi;

// Pierson–Moskowitz (1964) wind-form constants (Fossen 2021 §10.2).
constexpr double kPmAlpha = 8.1e-3;
constexpr double kPmBeta = 0.74;
// wp = 0.40 sqrt(g/Hs): the PM relation between peak frequency and Hs (DESIGN.md §4.6). From
// the wind form: Hs = 2 sqrt(alpha/beta) U^2/g and wp = (4 beta / 5)^(1/4) g/U give
// wp = (4 beta/5)^(1/4) sqrt(2 sqrt(alpha/beta)) sqrt(g/Hs) = 0.401 sqrt(g/Hs).
constexpr double kPmPeakFactor = 0.40;

}  // namespace

namespace detail {

// PM in its Hs / peak-frequency form (DNV-RP-C205 §3.5.5): integrates to Hs^2/16 exactly.
double pm_hs_form(double hs, double wp, double w) {
  const double r = wp / w;
  const double r4 = (r * r) * (r * r);
  return 5.0 / 16.0 * hs * hs * r4 / w * std::exp(-1.25 * r4);
}

// PM wind form (Pierson & Moskowitz 1964): alpha g^2 w^-5 exp(-beta (g/(U w))^4).
double pm_wind_form(double u195, double g, double w) {
  const double w2 = w * w;
  const double q = g / (u195 * w);
  const double q4 = (q * q) * (q * q);
  return kPmAlpha * g * g / (w2 * w2 * w) * std::exp(-kPmBeta * q4);
}

// JONSWAP (Hasselmann et al. 1973) with DNV-RP-C205's normalisation A_gamma = 1 - 0.287 ln gamma.
double jonswap(double hs, double wp, double gamma, double w) {
  const double sigma = (w <= wp) ? 0.07 : 0.09;
  const double d = (w - wp) / (sigma * wp);
  const double a_gamma = 1.0 - 0.287 * std::log(gamma);
  return a_gamma * pm_hs_form(hs, wp, w) * std::pow(gamma, std::exp(-0.5 * d * d));
}

double density(const ResolvedSea& sea, const WaveSpec& spec, double w) {
  if (!(w > 0.0)) return 0.0;
  switch (sea.kind) {
    case SpectrumKind::None:
      return 0.0;
    case SpectrumKind::PiersonMoskowitz:
      return sea.wind_form ? pm_wind_form(spec.wind_speed_19_5, spec.g, w)
                           : pm_hs_form(sea.hs, sea.omega_peak, w);
    case SpectrumKind::Jonswap:
      return jonswap(sea.hs, sea.omega_peak, spec.gamma, w);
  }
  return 0.0;
}

// Five-point Gauss–Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun 1964, Table 25.4).
constexpr std::array<double, 5> kGlX = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                        0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGlW = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                        0.4786286704993665, 0.2369268850561891};

// Integral of S over [lo, hi]: composite 5-point Gauss–Legendre on `pieces` sub-intervals.
double integrate(const ResolvedSea& sea, const WaveSpec& spec, double lo, double hi, int pieces) {
  const double h = (hi - lo) / pieces;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double mid = lo + (p + 0.5) * h;
    for (size_t q = 0; q < kGlX.size(); ++q) {
      sum += kGlW[q] * density(sea, spec, mid + 0.5 * h * kGlX[q]);
    }
  }
  return 0.5 * h * sum;
}

}  // namespace detail

using detail::bad;
using detail::density;
using detail::require_finite;

double douglas_sea_state_hs(int sea_state) {
  // Douglas sea scale, wave height at the top of each band (DESIGN.md §4.6).
  static constexpr std::array<double, 7> kTop = {0.0, 0.1, 0.5, 1.25, 2.5, 4.0, 6.0};
  if (sea_state < 0 || sea_state >= static_cast<int>(kTop.size())) {
    throw std::out_of_range("sea_state = " + std::to_string(sea_state) +
                            ": Douglas sea state must be 0..6");
  }
  return kTop[static_cast<size_t>(sea_state)];
}

void validate(const WaveSpec& spec) {
  check_fields(kWaveSpecFields, spec);
  require_finite("WaveSpec.depth_ref", spec.depth_ref);
  require_finite("WaveSpec.g", spec.g);
  if (spec.kind != SpectrumKind::None && spec.kind != SpectrumKind::PiersonMoskowitz &&
      spec.kind != SpectrumKind::Jonswap) {
    bad("WaveSpec.kind", static_cast<double>(spec.kind), "unknown spectrum kind");
  }
  if (spec.depth_ref < 0.0) {
    bad("WaveSpec.depth_ref", spec.depth_ref, "kinematics depth must be >= 0 m (below surface)");
  }
  if (!(spec.g > 0.0)) bad("WaveSpec.g", spec.g, "gravity must be > 0");
  if (spec.kind != SpectrumKind::None && spec.hs == 0.0 && spec.wind_speed_19_5 > 0.0) {
    if (spec.kind == SpectrumKind::Jonswap) {
      bad("WaveSpec.hs", spec.hs,
          "JONSWAP needs hs > 0 (the wind-speed form is Pierson–Moskowitz only)");
    }
    if (spec.tp != 0.0) {
      bad("WaveSpec.tp", spec.tp,
          "must be 0 with the Pierson–Moskowitz wind form (U19.5 fixes the peak)");
    }
  }
  if (auto v = check_sea_limits(spec)) {
    throw std::invalid_argument("WaveSpec." + v->field + ": " + v->message);
  }
}

std::optional<SeaLimitViolation> check_sea_limits(const WaveSpec& spec) {
  auto num = [](double v) {
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
  };
  if (spec.kind == SpectrumKind::None || !(spec.g > 0.0)) return std::nullopt;
  // The same Hs and peak as resolve() (without validating again).
  double hs = 0.0, omega_peak = 0.0;
  std::string_view hs_field = wave_key(&WaveSpec::hs);
  if (spec.hs > 0.0) {
    hs = spec.hs;
    omega_peak = spec.tp > 0.0 ? kTwoPi / spec.tp : kPmPeakFactor * std::sqrt(spec.g / spec.hs);
  } else if (spec.wind_speed_19_5 > 0.0) {
    const double u = spec.wind_speed_19_5;
    hs = 2.0 * std::sqrt(kPmAlpha / kPmBeta) * u * u / spec.g;
    omega_peak = std::pow(0.8 * kPmBeta, 0.25) * spec.g / u;
    hs_field = wave_key(&WaveSpec::wind_speed_19_5);
  } else {
    return std::nullopt;  // calm
  }
  if (!(hs <= kMaxSignificantWaveHeight)) {
    std::string why = "significant wave height " + num(hs) + " m";
    if (hs_field != wave_key(&WaveSpec::hs)) {
      why += " from the Pierson–Moskowitz wind form at " + num(spec.wind_speed_19_5) + " m/s";
    }
    return SeaLimitViolation{std::string(hs_field),
                             why + " is above the limit " + num(kMaxSignificantWaveHeight) + " m"};
  }
  const double tp = kTwoPi / omega_peak;
  const double lambda_p = spec.g * tp * tp / kTwoPi;  // deep water
  const double steepness = hs / lambda_p;
  if (!(steepness < kMaxWaveSteepness)) {
    return SeaLimitViolation{std::string(spec.tp > 0.0 ? wave_key(&WaveSpec::tp) : hs_field),
                             "steepness Hs / lambda_p = " + num(hs) + " m / " + num(lambda_p) +
                                 " m = " + num(steepness) + " (Tp " + num(tp) +
                                 " s, deep-water lambda_p = g Tp^2 / 2 pi) is " +
                                 "not below the breaking limit 1/7: the waves would break"};
  }
  return std::nullopt;
}

ResolvedSea resolve(const WaveSpec& spec) {
  validate(spec);
  ResolvedSea sea;
  if (spec.kind == SpectrumKind::None) return sea;
  if (spec.hs > 0.0) {
    sea.kind = spec.kind;
    sea.hs = spec.hs;
    sea.omega_peak = spec.tp > 0.0 ? kTwoPi / spec.tp : kPmPeakFactor * std::sqrt(spec.g / spec.hs);
  } else if (spec.wind_speed_19_5 > 0.0) {
    const double u = spec.wind_speed_19_5;
    sea.kind = SpectrumKind::PiersonMoskowitz;
    sea.wind_form = true;
    sea.hs = 2.0 * std::sqrt(kPmAlpha / kPmBeta) * u * u / spec.g;
    sea.omega_peak = std::pow(0.8 * kPmBeta, 0.25) * spec.g / u;
  }
  return sea;
}

double spectrum_density(const WaveSpec& spec, double omega) {
  const ResolvedSea sea = resolve(spec);
  if (!std::isfinite(omega)) bad("omega", omega, "frequency must be a finite number");
  return density(sea, spec, omega);
}

}  // namespace usvsim::hydro
