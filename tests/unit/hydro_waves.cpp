// Wave spectra, their discretisation and the wave field (hydro/include/usvsim/hydro/waves.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/alloc_counter.hpp"
#include "support/wave_specs.hpp"
#include "usvsim/hydro/rng.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/hydro/waves.hpp"

namespace {

using namespace usvsim::hydro;
using namespace usvsim_test;  // pm, jonswap, error_of (support/wave_specs.hpp)
constexpr double kG = kStandardGravity;

// ---- Douglas table and spectra ---------------------------------------------------------------

TEST(Waves, SampledVarianceIsHsSquaredOver16Within1Percent) {
  // The requirement: sum a_i^2/2 = Hs^2/16 within 1 %, at the default 64 components.
  // With exact bin energies and 0.3 % of the energy left above w_hi, PM sits at -0.3 % and
  // JONSWAP (gamma 3.3, A_gamma +0.24 %) at -0.06 %, whatever the seed.
  for (int ss = 1; ss <= 5; ++ss) {
    const double hs = douglas_sea_state_hs(ss);
    for (uint64_t seed : {1ULL, 2ULL, 3ULL}) {
      const WaveField f = WaveField::build(pm(hs), stream_seed(seed, "waves"));
      ASSERT_EQ(f.size(), 64u);
      EXPECT_NEAR(f.m0() / (hs * hs / 16.0), 1.0, 0.01) << "sea state " << ss;
      double sum = 0.0;
      for (size_t i = 0; i < f.size(); ++i) sum += 0.5 * std::pow(f.component(i).amplitude, 2);
      EXPECT_NEAR(sum, f.m0(), 1e-15);
    }
  }
  const WaveField j = WaveField::build(jonswap(2.5, 3.3), stream_seed(1, "waves"));
  EXPECT_NEAR(j.m0() / (2.5 * 2.5 / 16.0), 1.0, 0.01);
}

TEST(Waves, ComponentsAreJitteredDeepWaterAndCoverTheSpectrum) {
  const WaveSpec s = pm(2.5);
  const WaveField f = WaveField::build(s, stream_seed(8, "waves"));
  const double wp = resolve(s).omega_peak;
  std::vector<double> w;
  for (size_t i = 0; i < f.size(); ++i) {
    const WaveComponent c = f.component(i);
    EXPECT_NEAR(c.k, c.omega * c.omega / kG, 1e-15);  // deep-water dispersion
    EXPECT_GE(c.phase, 0.0);
    EXPECT_LT(c.phase, 2.0 * kPi);
    w.push_back(c.omega);
  }
  ASSERT_TRUE(std::is_sorted(w.begin(), w.end()));
  EXPECT_LT(f.component(0).omega, 0.65 * wp);
  EXPECT_GT(f.component(f.size() - 1).omega, 4.0 * wp);
  // Not on a regular grid: the spacings differ (jitter), so the record has no 2 pi/dw repeat.
  // A regular geometric grid would have constant ratios w[i+1]/w[i].
  double rmin = 10.0, rmax = 0.0;
  for (size_t i = 1; i < w.size(); ++i) {
    rmin = std::min(rmin, w[i] / w[i - 1]);
    rmax = std::max(rmax, w[i] / w[i - 1]);
  }
  EXPECT_GT(rmax - rmin, 0.02);
  EXPECT_THROW(f.component(64), std::out_of_range);
}

// Radix-2 FFT (in place, length a power of two) for the periodogram below.
void fft(std::vector<std::complex<double>>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2.0 * kPi / static_cast<double>(len);
    const std::complex<double> wl(std::cos(ang), std::sin(ang));
    for (size_t i = 0; i < n; i += len) {
      std::complex<double> w(1.0, 0.0);
      for (size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

struct RecordStats {
  double hs;  // 4 std(eta)
  double tp;  // 2 pi / (peak of the smoothed periodogram)
};

// A 30-minute record of eta at a fixed point, sampled at dt = min(0.25 s, Tp/16); Hs from its
// standard deviation; the peak frequency from the periodogram smoothed with a Gaussian kernel of
// standard deviation 0.1 wp (band averaging, as in Welch-type estimates: a raw periodogram of
// 64 lines is too spiky to have a meaningful maximum).
RecordStats measure_record(const WaveField& f, double x, double y) {
  const double T = 1800.0;
  const double dt = std::min(0.25, f.tp_target() / 16.0);
  const size_t n = static_cast<size_t>(T / dt);
  std::vector<double> eta(n);
  double mean = 0.0;
  for (size_t i = 0; i < n; ++i) {
    eta[i] = f.elevation(x, y, static_cast<double>(i) * dt);
    mean += eta[i];
  }
  mean /= static_cast<double>(n);
  double var = 0.0;
  for (double e : eta) var += (e - mean) * (e - mean);
  var /= static_cast<double>(n);

  size_t m = 1;
  while (m < n) m <<= 1;
  std::vector<std::complex<double>> a(m, 0.0);
  for (size_t i = 0; i < n; ++i) a[i] = eta[i] - mean;
  fft(a);
  const double dw = 2.0 * kPi / (static_cast<double>(m) * dt);
  const double wp = 2.0 * kPi / f.tp_target();
  const double sigma = 0.1 * wp;
  const long half = static_cast<long>(4.0 * sigma / dw);
  double best = -1.0, w_best = 0.0;
  for (size_t k = static_cast<size_t>(0.4 * wp / dw); k < static_cast<size_t>(2.5 * wp / dw); ++k) {
    double s = 0.0;
    for (long q = -half; q <= half; ++q) {
      const long idx = static_cast<long>(k) + q;
      if (idx <= 0 || idx >= static_cast<long>(m / 2)) continue;
      const double g = std::exp(-0.5 * std::pow(static_cast<double>(q) * dw / sigma, 2));
      s += g * std::norm(a[static_cast<size_t>(idx)]);
    }
    if (s > best) {
      best = s;
      w_best = static_cast<double>(k) * dw;
    }
  }
  return {4.0 * std::sqrt(var), 2.0 * kPi / w_best};
}

TEST(Waves, ThirtyMinuteRecordHasTargetHsAndPeakPeriod) {
  // Required: measured Hs (4 std) within 5 %, measured peak period within 10 %, sea states 1-5 and
  // JONSWAP gamma = 3.3. The smoothing shifts the PM peak by about +3 % in frequency (the
  // spectrum is skewed to high frequencies); the jitter adds a few % scatter.
  std::vector<std::pair<std::string, WaveSpec>> cases;
  for (int ss = 1; ss <= 5; ++ss) {
    WaveSpec s = pm(douglas_sea_state_hs(ss));
    s.spreading_s = 10.0;
    cases.emplace_back("PM sea state " + std::to_string(ss), s);
  }
  cases.emplace_back("JONSWAP gamma 3.3, Hs 2.5", jonswap(2.5, 3.3));
  uint64_t seed = 100;
  for (const auto& [name, spec] : cases) {
    const WaveField f = WaveField::build(spec, stream_seed(seed++, "waves"));
    const RecordStats r = measure_record(f, 3.0, -7.0);
    EXPECT_NEAR(r.hs / f.hs_target(), 1.0, 0.05) << name;
    EXPECT_NEAR(r.tp / f.tp_target(), 1.0, 0.10) << name;
  }
}

// ---- direction ----------------------------------------------------------------------------------

TEST(Waves, WavesFromNorthTravelSouth) {
  WaveSpec s = pm(2.5);
  s.from_deg = 0.0;
  const WaveField f = WaveField::build(s, stream_seed(4, "waves"));
  for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f.component(i).direction, kPi, 1e-12);

  // Cross-correlation of records 5 m apart along x: the point to the south (x = -5) sees the
  // same waves later. For this dispersive sea the correlation peaks at the lag that maximises
  // R(tau) = sum a^2/2 cos(k D - w tau) (high frequencies are slower, so it lies above the
  // peak-frequency phase delay D / c_p = 0.40 s); both the sign and the value must match.
  const double D = 5.0, dt = 0.05;
  const size_t n = 12000;  // 600 s
  std::vector<double> e0(n), e1(n);
  for (size_t i = 0; i < n; ++i) {
    e0[i] = f.elevation(0.0, 0.0, static_cast<double>(i) * dt);
    e1[i] = f.elevation(-D, 0.0, static_cast<double>(i) * dt);
  }
  auto best_lag = [&](auto&& corr) {
    double best = -1e300;
    long lag_best = 0;
    for (long lag = -40; lag <= 40; ++lag) {
      const double c = corr(lag);
      if (c > best) {
        best = c;
        lag_best = lag;
      }
    }
    return static_cast<double>(lag_best) * dt;
  };
  const double tau = best_lag([&](long lag) {
    double c = 0.0;
    for (size_t i = 40; i + 40 < n; ++i) {
      c += e0[i] * e1[static_cast<size_t>(static_cast<long>(i) + lag)];
    }
    return c;
  });
  const double tau_theory = best_lag([&](long lag) {
    double c = 0.0;
    for (size_t i = 0; i < f.size(); ++i) {
      const WaveComponent w = f.component(i);
      c += 0.5 * w.amplitude * w.amplitude *
           std::cos(w.k * D - w.omega * static_cast<double>(lag) * dt);
    }
    return c;
  });
  EXPECT_GT(tau, 0.0);
  EXPECT_NEAR(tau, tau_theory, 2.5 * dt);  // a 600 s record: a sample or two of scatter
  EXPECT_GT(tau, 0.9 * D / (kG / resolve(s).omega_peak));  // no faster than the peak waves
}

TEST(Waves, PatternAndEnergyMoveTheWayTheWavesTravel) {
  WaveSpec s = pm(2.5);
  s.from_deg = 0.0;
  const WaveField f = WaveField::build(s, stream_seed(4, "waves"));
  // A regular wave from the north: the pattern at t + dt is the pattern at t moved south by
  // c_p dt (eta(x - c dt, t + dt) = eta(x, t)), and not moved north.
  WaveComponent reg;
  reg.amplitude = 1.0;
  reg.omega = 0.8;
  reg.direction = kPi;  // from north = towards south
  const WaveComponent regs[] = {reg};
  const WaveField r = WaveField::from_components(regs);
  const double c_p = kG / reg.omega, shift = 0.7;
  double moved_south = 0.0, moved_north = 0.0;
  for (double x = -50.0; x < 50.0; x += 1.3) {
    const double e = r.elevation(x, 4.0, 2.0);
    moved_south =
        std::max(moved_south, std::abs(r.elevation(x - c_p * shift, 4.0, 2.0 + shift) - e));
    moved_north =
        std::max(moved_north, std::abs(r.elevation(x + c_p * shift, 4.0, 2.0 + shift) - e));
  }
  EXPECT_LT(moved_south, 1e-12);
  EXPECT_GT(moved_north, 0.5);

  // Energy flux direction: <eta u_N> = sum a^2 w e^{-kd} cos(theta) / 2 < 0 (southward).
  double flux_n = 0.0, flux_e = 0.0;
  for (size_t i = 0; i < 4000; ++i) {
    const WaveSample w = f.sample(0.0, 0.0, 0.25 * static_cast<double>(i));
    flux_n += w.eta * w.vel_N.x();
    flux_e += w.eta * w.vel_N.y();
  }
  EXPECT_LT(flux_n, 0.0);
  EXPECT_NEAR(flux_e / flux_n, 0.0, 1e-9);  // long-crested: no east component at all

  // From the east (090): towards the west, -y.
  s.from_deg = 90.0;
  const WaveField g = WaveField::build(s, stream_seed(4, "waves"));
  for (size_t i = 0; i < g.size(); ++i) {
    const WaveComponent c = g.component(i);
    EXPECT_NEAR(c.direction, 1.5 * kPi, 1e-12);
    EXPECT_NEAR(g.sample(0.0, 0.0, 1.0).vel_N.x(), 0.0, 1e-9);
  }
}

TEST(Waves, SpreadingIsSymmetricAndWidensAsSFalls) {
  // For D ∝ cos^{2s}(dtheta/2) the first circular moment is E[cos dtheta] = s/(s+1) and
  // E[sin dtheta] = 0 (Longuet-Higgins et al. 1963). 4000 components: standard errors
  // <= 0.5/sqrt(4000) = 0.008; tolerance 0.03.
  double prev_spread = -1.0;
  for (double spreading : {16.0, 4.0, 1.0}) {
    WaveSpec s = pm(2.5);
    s.from_deg = 30.0;  // mean travel direction 210 deg
    s.spreading_s = spreading;
    s.n_components = 4000;
    const WaveField f = WaveField::build(s, stream_seed(11, "waves"));
    const double theta0 = 210.0 * kPi / 180.0;
    double ms = 0.0, mc = 0.0;
    for (size_t i = 0; i < f.size(); ++i) {
      const double d = f.component(i).direction - theta0;
      ms += std::sin(d);
      mc += std::cos(d);
    }
    ms /= static_cast<double>(f.size());
    mc /= static_cast<double>(f.size());
    EXPECT_NEAR(ms, 0.0, 0.03) << "s = " << spreading;
    EXPECT_NEAR(mc, spreading / (spreading + 1.0), 0.03) << "s = " << spreading;
    const double spread = 1.0 - mc;  // circular variance
    EXPECT_GT(spread, prev_spread);
    prev_spread = spread;
  }
}

// ---- linear theory, single component -------------------------------------------------------

TEST(Waves, SingleComponentLinearTheory) {
  WaveComponent c;
  c.amplitude = 0.5;
  c.omega = 1.2;
  c.direction = 0.7;  // to 40 deg
  c.phase = 0.3;
  const double d = 1.5;
  const WaveComponent cs[] = {c};
  const WaveField f = WaveField::from_components(cs, d);
  const double k = c.omega * c.omega / kG;
  const double u_amp = c.amplitude * c.omega * std::exp(-k * d);  // a w e^{-k d}
  const Eigen::Vector3d dir(std::cos(c.direction), std::sin(c.direction), 0.0);
  EXPECT_NEAR(f.hs_target(), 4.0 * std::sqrt(0.125), 1e-14);

  double u_max = 0.0, w_max = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double t = 0.01 * i, x = 3.0, y = -2.0;
    const WaveSample s = f.sample(x, y, t);
    // Horizontal velocity in phase with the elevation, along the travel direction.
    EXPECT_NEAR(s.vel_N.dot(dir), u_amp * s.eta / c.amplitude, 1e-12);
    EXPECT_NEAR(s.vel_N.x() * dir.y() - s.vel_N.y() * dir.x(), 0.0, 1e-12);
    u_max = std::max(u_max, std::abs(s.vel_N.dot(dir)));
    w_max = std::max(w_max, std::abs(s.vel_N.z()));
    // The acceleration is the time derivative of the velocity (central difference, h = 1e-4:
    // error ~ a w^3 h^2 ~ 1e-9).
    const double h = 1e-4;
    const Eigen::Vector3d dv =
        (f.sample(x, y, t + h).vel_N - f.sample(x, y, t - h).vel_N) / (2 * h);
    EXPECT_NEAR((s.acc_N - dv).norm(), 0.0, 1e-8);
    // Slopes are the spatial derivatives of eta.
    const double ex = (f.elevation(x + h, y, t) - f.elevation(x - h, y, t)) / (2 * h);
    const double ey = (f.elevation(x, y + h, t) - f.elevation(x, y - h, t)) / (2 * h);
    EXPECT_NEAR(s.deta_dx, ex, 1e-9);
    EXPECT_NEAR(s.deta_dy, ey, 1e-9);
  }
  // Amplitudes a w e^{-kd} horizontally and vertically (2000 samples of 0.01 s over 3.8
  // periods reach the maximum to within 1 - cos(0.006) ~ 2e-5).
  EXPECT_NEAR(u_max, u_amp, 1e-4 * u_amp);
  EXPECT_NEAR(w_max, u_amp, 1e-4 * u_amp);

  // At the crest (psi = 0) eta = a, the horizontal velocity is forward and maximal, the
  // vertical velocity zero, and the vertical acceleration points down at a w^2 e^{-kd}
  // (NED: +). Crest at t where psi = k.x - w t + phase = 0 for x = 0: t = phase / w.
  const WaveSample crest = f.sample(0.0, 0.0, c.phase / c.omega);
  EXPECT_NEAR(crest.eta, c.amplitude, 1e-12);
  EXPECT_NEAR(crest.vel_N.dot(dir), u_amp, 1e-12);
  EXPECT_NEAR(crest.vel_N.z(), 0.0, 1e-12);
  EXPECT_NEAR(crest.acc_N.z(), u_amp * c.omega, 1e-12);

  // Kinematic surface condition (linear): at d = 0, the upward velocity is d(eta)/dt, i.e.
  // vel_N.z = -d(eta)/dt in NED.
  const WaveField surf = WaveField::from_components(cs, 0.0);
  for (double t : {0.1, 1.7, 4.2}) {
    const double h = 1e-5;
    const double deta_dt =
        (surf.elevation(1.0, 2.0, t + h) - surf.elevation(1.0, 2.0, t - h)) / (2 * h);
    EXPECT_NEAR(surf.sample(1.0, 2.0, t).vel_N.z(), -deta_dt, 1e-9);
  }
}

TEST(Waves, SampleTrigIsAccurateForLargePhases) {
  // sample() uses its own branch-free sin/cos (vectorisable). With omega = sqrt(g), k = 1, so
  // at x = y = 0: eta = a cos(psi), deta_dx = -a sin(psi), psi = -omega t + phase, computed the
  // same way here. Compare with libm over |psi| up to 4e5 rad.
  WaveComponent c;
  c.amplitude = 1.0;
  c.omega = std::sqrt(kG);
  c.direction = 0.0;
  c.phase = 0.123;
  const WaveComponent cs[] = {c};
  const WaveField f = WaveField::from_components(cs, 0.0);
  ASSERT_DOUBLE_EQ(f.component(0).k, 1.0);
  double worst = 0.0;
  usvsim::hydro::Rng rng(5);
  for (int i = 0; i < 20000; ++i) {
    const double t = (i < 10000) ? rng.uniform(-10.0, 10.0) : rng.uniform(-1.3e5, 1.3e5);
    const double psi = 0.0 * f.component(0).k + 0.0 * 0.0 - c.omega * t + c.phase;
    const WaveSample s = f.sample(0.0, 0.0, t);
    worst = std::max(worst, std::abs(s.eta - std::cos(psi)));
    worst = std::max(worst, std::abs(s.deta_dx + std::sin(psi)));
  }
  EXPECT_LT(worst, 2e-15);  // a few ulp of 1
}

// ---- the fast paths agree with the reference ---------------------------------------------

TEST(Waves, SampleLineAndGridMatchSample) {
  WaveSpec s = pm(2.5);
  s.spreading_s = 4.0;
  s.from_deg = 300.0;
  const WaveField f = WaveField::build(s, stream_seed(21, "waves"));
  double sum_a = 0.0;
  for (size_t i = 0; i < f.size(); ++i) sum_a += f.component(i).amplitude;
  // The line path works in float after a double-precision phase reduction: each term's
  // cos/sin is good to ~1e-7 at the seed and the recurrence adds ~3e-7 per step over at most
  // 63 steps, so the error is below 2e-5 of sum(a) even if every term erred the same way.
  // In practice it is ~1e-6 m. The reference sample() is double throughout.
  const double tol_eta = 2e-5 * sum_a;
  std::vector<WaveSample> line(300);
  double worst = 0.0;
  for (double t : {0.0, 13.7, 1234.5, 10000.0}) {  // omega t up to 4e4 rad
    const double x0 = 250.0, y0 = -40.0, dx = 0.11, dy = -0.07;
    f.sample_line(x0, y0, dx, dy, line.size(), t, line.data());
    for (size_t i = 0; i < line.size(); ++i) {
      const WaveSample r =
          f.sample(x0 + static_cast<double>(i) * dx, y0 + static_cast<double>(i) * dy, t);
      worst = std::max(worst, std::abs(line[i].eta - r.eta));
      ASSERT_NEAR(line[i].eta, r.eta, tol_eta) << i << " t=" << t;
      // Same relative bound for the other outputs, scaled by their coefficients k, w, w^2.
      ASSERT_NEAR(line[i].deta_dx, r.deta_dx, 2e-5 * sum_a * 0.5);
      ASSERT_NEAR(line[i].deta_dy, r.deta_dy, 2e-5 * sum_a * 0.5);
      ASSERT_LT((line[i].vel_N - r.vel_N).norm(), 2e-5 * sum_a * 4.0);
      ASSERT_LT((line[i].acc_N - r.acc_N).norm(), 2e-5 * sum_a * 16.0);
      EXPECT_NEAR(
          f.elevation(x0 + static_cast<double>(i) * dx, y0 + static_cast<double>(i) * dy, t), r.eta,
          1e-12);
    }
  }
  EXPECT_LT(worst, 1e-5);  // what it really is (~1e-6 m at Hs 2.5 m)

  const size_t nx = 70, ny = 5;
  std::vector<float> grid(nx * ny);
  f.elevation_grid(-10.0, 5.0, 0.5, 0.7, nx, ny, 321.0, grid.data());
  for (size_t j = 0; j < ny; ++j) {
    for (size_t i = 0; i < nx; ++i) {
      const double r = f.elevation(-10.0 + 0.5 * static_cast<double>(i),
                                   5.0 + 0.7 * static_cast<double>(j), 321.0);
      ASSERT_NEAR(grid[j * nx + i], r, tol_eta + 1e-6);
    }
  }
}

TEST(Waves, HotPathsDoNotAllocate) {
  const WaveField f = WaveField::build(pm(2.5), stream_seed(2, "waves"));
  std::vector<WaveSample> line(32);
  std::vector<float> grid(64 * 8);
  const long before = g_allocs.load();
  double acc = 0.0;
  for (int step = 0; step < 100; ++step) {
    const double t = 0.01 * step;
    f.sample_line(0.0, 0.0, 0.08, 0.0, line.size(), t, line.data());
    acc += f.sample(1.0, 1.0, t).eta + f.elevation(2.0, 2.0, t) + line[5].eta;
  }
  f.elevation_grid(0.0, 0.0, 1.0, 1.0, 64, 8, 0.0, grid.data());
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_TRUE(std::isfinite(acc));
}

// ---- seeds ---------------------------------------------------------------------------------

TEST(Waves, SameSeedSameWavesDifferentSeedSameStatistics) {
  WaveSpec s = pm(2.5);
  s.spreading_s = 8.0;
  const WaveField a = WaveField::build(s, stream_seed(42, "waves"));
  const WaveField b = WaveField::build(s, stream_seed(42, "waves"));
  const WaveField c = WaveField::build(s, stream_seed(43, "waves"));
  int differ = 0;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.37 * i, x = 0.5 * i;
    const WaveSample sa = a.sample(x, -x, t), sb = b.sample(x, -x, t);
    ASSERT_EQ(sa.eta, sb.eta);  // bitwise
    ASSERT_EQ(sa.vel_N, sb.vel_N);
    ASSERT_EQ(sa.acc_N, sb.acc_N);
    differ += (std::abs(sa.eta - c.sample(x, -x, t).eta) > 1e-6) ? 1 : 0;
  }
  EXPECT_GT(differ, 190);
  // Different realisation, same statistics.
  EXPECT_NEAR(c.m0() / a.m0(), 1.0, 0.01);
  const RecordStats ra = measure_record(a, 0.0, 0.0), rc = measure_record(c, 0.0, 0.0);
  EXPECT_NEAR(ra.hs / 2.5, 1.0, 0.05);
  EXPECT_NEAR(rc.hs / 2.5, 1.0, 0.05);
  // Changing the spreading does not change frequencies or phases (separate sub-streams).
  s.spreading_s = 2.0;
  const WaveField d = WaveField::build(s, stream_seed(42, "waves"));
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.component(i).omega, d.component(i).omega);
    EXPECT_EQ(a.component(i).phase, d.component(i).phase);
  }
}

// ---- calm and bad input ------------------------------------------------------------------------

TEST(Waves, CalmSeaIsAnEmptyField) {
  const WaveField none;
  EXPECT_EQ(none.size(), 0u);
  EXPECT_EQ(none.sample(1.0, 2.0, 3.0).eta, 0.0);
  WaveSpec s;  // kind None
  s.hs = 2.0;
  EXPECT_TRUE(WaveField::build(s, 1).empty());
  const WaveField calm = WaveField::build(pm(0.0), 1);  // sea state 0
  EXPECT_TRUE(calm.empty());
  EXPECT_EQ(calm.hs_target(), 0.0);
  WaveSample out[3];
  calm.sample_line(0.0, 0.0, 1.0, 0.0, 3, 0.0, out);
  EXPECT_TRUE(out[2].vel_N.isZero());
  float g[4] = {1, 1, 1, 1};
  calm.elevation_grid(0.0, 0.0, 1.0, 1.0, 2, 2, 0.0, g);
  EXPECT_EQ(g[3], 0.0f);
}

}  // namespace
