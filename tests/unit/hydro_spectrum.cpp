// The wave spectra (hydro/src/spectrum.cpp): the Douglas table, the spectra's integrals and
// forms, and the errors and physical limits of their inputs. The wave field: hydro_waves.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/wave_specs.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/hydro/waves.hpp"

namespace {

using namespace usvsim::hydro;
using namespace usvsim_test;  // pm, jonswap, error_of (support/wave_specs.hpp)
constexpr double kG = kStandardGravity;

// Integral of S over (0, inf) by a fine trapezoid on a geometric grid 0.05 wp .. 100 wp.
double integrate_spectrum(const WaveSpec& s, double wp) {
  const int n = 200000;
  const double lo = 0.05 * wp, r = std::pow(2000.0, 1.0 / n);
  double sum = 0.0, w = lo, f = spectrum_density(s, w);
  for (int i = 0; i < n; ++i) {
    const double w2 = w * r, f2 = spectrum_density(s, w2);
    sum += 0.5 * (f + f2) * (w2 - w);
    w = w2;
    f = f2;
  }
  return sum;
}

// ---- Douglas table and spectra ---------------------------------------------------------------

TEST(Waves, DouglasTableTopOfBand) {
  const double expected[] = {0.0, 0.1, 0.5, 1.25, 2.5, 4.0, 6.0};
  for (int ss = 0; ss <= 6; ++ss) EXPECT_EQ(douglas_sea_state_hs(ss), expected[ss]);
  EXPECT_THROW(douglas_sea_state_hs(-1), std::out_of_range);
  EXPECT_THROW(douglas_sea_state_hs(7), std::out_of_range);
  EXPECT_NE(error_of([] { douglas_sea_state_hs(9); }).find("sea_state = 9"), std::string::npos);
}

TEST(Waves, SpectraIntegrateToHsSquaredOver16) {
  // PM in the Hs form integrates to Hs^2/16 exactly; the quadrature is good to ~1e-6.
  for (double hs : {0.1, 1.25, 2.5, 4.0}) {
    const ResolvedSea sea = resolve(pm(hs));
    EXPECT_NEAR(sea.omega_peak, 0.40 * std::sqrt(kG / hs), 1e-12);
    EXPECT_NEAR(integrate_spectrum(pm(hs), sea.omega_peak) / (hs * hs / 16.0), 1.0, 1e-5);
  }
  // JONSWAP with DNV's A_gamma = 1 - 0.287 ln gamma: +0.24 % at gamma = 3.3 (a property of the
  // published fit); gamma = 1 is PM.
  const WaveSpec j = jonswap(2.5, 3.3);
  EXPECT_NEAR(integrate_spectrum(j, resolve(j).omega_peak) / (2.5 * 2.5 / 16.0), 1.0, 0.004);
  const WaveSpec j1 = jonswap(2.5, 1.0);
  for (double w : {0.4, 0.79, 1.3, 3.0}) {
    EXPECT_NEAR(spectrum_density(j1, w), spectrum_density(pm(2.5), w), 1e-15);
  }
  // JONSWAP peak: S_J(wp) = A_gamma gamma S_PM(wp).
  const double wp = resolve(j).omega_peak;
  EXPECT_NEAR(spectrum_density(j, wp) / spectrum_density(pm(2.5), wp),
              (1.0 - 0.287 * std::log(3.3)) * 3.3, 1e-12);
  EXPECT_EQ(spectrum_density(j, 0.0), 0.0);
  EXPECT_EQ(spectrum_density(j, -1.0), 0.0);
}

TEST(Waves, PiersonMoskowitzWindForm) {
  WaveSpec s;
  s.kind = SpectrumKind::PiersonMoskowitz;
  s.wind_speed_19_5 = 15.0;
  const ResolvedSea sea = resolve(s);
  EXPECT_TRUE(sea.wind_form);
  // Hs = 0.21 U^2/g and wp = 0.88 g/U (Pierson & Moskowitz 1964, rounded forms).
  EXPECT_NEAR(sea.hs / (15.0 * 15.0 / kG), 0.209, 0.001);
  EXPECT_NEAR(sea.omega_peak / (kG / 15.0), 0.877, 0.001);
  // The wind form is the Hs form with those Hs and wp.
  WaveSpec h = pm(sea.hs);
  h.tp = 2.0 * kPi / sea.omega_peak;
  for (double w : {0.3, 0.57, 1.0, 2.0}) {
    EXPECT_NEAR(spectrum_density(s, w) / spectrum_density(h, w), 1.0, 1e-12);
  }
  // The maximum of the density is at wp.
  const double wp = sea.omega_peak;
  EXPECT_GT(spectrum_density(s, wp), spectrum_density(s, 0.99 * wp));
  EXPECT_GT(spectrum_density(s, wp), spectrum_density(s, 1.01 * wp));
  const WaveField f = WaveField::build(s, 5);
  EXPECT_NEAR(f.hs_target(), sea.hs, 1e-12);
  EXPECT_NEAR(f.m0() / (sea.hs * sea.hs / 16.0), 1.0, 0.01);
}

// ---- discretisation ---------------------------------------------------------------------------

// ---- Bad input and physical limits ------------------------------------------------------------

std::string build_error_text(const WaveSpec& s) {
  return error_of([&] { WaveField::build(s, 1); });
}

TEST(Waves, BadInputNamesTheField) {
  auto build_error = [](const WaveSpec& s) { return error_of([&] { WaveField::build(s, 1); }); };
  WaveSpec s = pm(-1.0);
  EXPECT_NE(build_error(s).find("WaveSpec.hs"), std::string::npos);
  s = pm(2.5);
  s.n_components = 0;
  EXPECT_NE(build_error(s).find("WaveSpec.components"), std::string::npos);
  s = pm(2.5);
  s.from_deg = 360.0;
  EXPECT_NE(build_error(s).find("WaveSpec.from_deg"), std::string::npos);
  s.from_deg = -0.5;
  EXPECT_NE(build_error(s).find("WaveSpec.from_deg"), std::string::npos);
  s = jonswap(2.5, 0.9);
  EXPECT_NE(build_error(s).find("WaveSpec.gamma"), std::string::npos);
  EXPECT_THROW(WaveField::build(s, 1), std::invalid_argument);
  EXPECT_THROW(spectrum_density(s, 1.0), std::invalid_argument);
  s = jonswap(2.5, 7.5);
  EXPECT_NE(build_error(s).find("WaveSpec.gamma"), std::string::npos);
  s = pm(2.5);
  s.tp = std::nan("");
  EXPECT_NE(build_error(s).find("WaveSpec.tp"), std::string::npos);
  s = pm(2.5);
  s.spreading_s = -1.0;
  EXPECT_NE(build_error(s).find("WaveSpec.spreading_s"), std::string::npos);
  s = pm(2.5);
  s.depth_ref = -0.1;
  EXPECT_NE(build_error(s).find("WaveSpec.depth_ref"), std::string::npos);
  s = jonswap(0.0, 3.3);  // JONSWAP has no wind form
  s.wind_speed_19_5 = 10.0;
  EXPECT_NE(build_error(s).find("WaveSpec.hs"), std::string::npos);
  s = pm(0.0);
  s.wind_speed_19_5 = 10.0;
  s.tp = 8.0;  // the wind fixes the peak
  EXPECT_NE(build_error(s).find("WaveSpec.tp"), std::string::npos);
  WaveComponent c;
  c.amplitude = 1.0;
  c.omega = -1.0;
  const WaveComponent cs[] = {c};
  EXPECT_NE(error_of([&] { WaveField::from_components(cs); }).find("WaveComponent.omega"),
            std::string::npos);
}

TEST(Waves, PhysicalLimitsWhateverTheInputForm) {
  // Hs above 20 m: given directly, or from the wind form (U19.5 = 40 m/s gives Hs = 0.21 U^2 / g
  // = 34 m).
  WaveSpec s = pm(20.0);
  EXPECT_FALSE(check_sea_limits(s));
  s = pm(20.5);
  ASSERT_TRUE(check_sea_limits(s));
  EXPECT_EQ(check_sea_limits(s)->field, "hs");
  EXPECT_NE(build_error_text(s).find("WaveSpec.hs"), std::string::npos);
  s = pm(0.0);
  s.wind_speed_19_5 = 40.0;
  ASSERT_TRUE(check_sea_limits(s));
  EXPECT_EQ(check_sea_limits(s)->field, "wind_speed");  // its scenario key
  EXPECT_NE(check_sea_limits(s)->message.find("34"), std::string::npos);
  s.wind_speed_19_5 = 30.0;  // Hs = 19.2 m: inside
  EXPECT_FALSE(check_sea_limits(s));
  // Steepness: Hs 6 m at Tp 1 s (lambda_p = 1.56 m) breaks; the limit Hs / lambda_p = 1/7 at
  // Hs 2.5 m sits at Tp = sqrt(7 * 2.5 * 2 pi / g) = 3.349 s.
  s = pm(6.0);
  s.tp = 1.0;
  ASSERT_TRUE(check_sea_limits(s));
  EXPECT_EQ(check_sea_limits(s)->field, "tp");
  EXPECT_THROW(WaveField::build(s, 1), std::invalid_argument);
  const double tp_limit = std::sqrt(7.0 * 2.5 * 2.0 * kPi / kG);
  s = pm(2.5);
  s.tp = tp_limit * 0.999;
  EXPECT_TRUE(check_sea_limits(s));
  s.tp = tp_limit * 1.001;
  EXPECT_FALSE(check_sea_limits(s));
  // The PM rule for Tp and the wind form sit at Hs / lambda_p = 0.16 / (2 pi) = 0.025.
  for (double hs : {0.1, 6.0, 20.0}) EXPECT_FALSE(check_sea_limits(pm(hs)));
  // Spreading and components: the bounds of their kWaveSpecFields rows, the loader's too.
  s = pm(2.5);
  s.spreading_s = kMaxSpreadingExponent;
  EXPECT_NO_THROW(validate(s));
  s.spreading_s = kMaxSpreadingExponent + 1.0;
  EXPECT_NE(build_error_text(s).find("WaveSpec.spreading_s"), std::string::npos);
  s = pm(2.5);
  s.n_components = kMaxWaveComponents + 1;
  EXPECT_NE(build_error_text(s).find("WaveSpec.components"), std::string::npos);
}

}  // namespace
