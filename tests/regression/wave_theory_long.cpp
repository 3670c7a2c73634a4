// The wave-hull model against theory, the long irregular-sea runs (docs/WAVES.md): free drift in
// long-crested Pierson-Moskowitz seas against the Stokes drift of the same discretised sea, and
// the V2500 beam-on in sea states 2-4 for 30 minutes. Label regression (not run under ASan):
// about 25 000 simulated seconds, ~30 s of CPU in Release.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <string>

#include "wave_experiments.hpp"

namespace usvsim {
namespace {

using namespace wave_experiments;

// Free drift, head seas (the vessel starts bow into the waves), 15 min, statistics after the
// first 100 s. Theory for a body small against the wavelength, one that follows the waves: it is
// carried at the Stokes drift, here taken at the depth of its centre of buoyancy (0.065 m on
// both vessels), from the same 64 components. The check: the mean downwave drift
// of each sea state (over its three seeds) within +-35 % of the Stokes drift; each seed must
// drift downwave. One 15-minute record of a free hull is not enough for +-35 % per seed: the
// hull's heading wanders (it turns beam-on, or not), and the seeds of one sea state spread by
// up to 0.36 of the Stokes drift (V2500 SS2 0.57-0.92).
//
// A hull also reflects the waves short against it, and that adds a downwave force the Stokes
// drift does not hold (reflection.hpp). The Otter stays head-on and its narrow bows reflect
// little, so its whole model is checked against the Stokes drift. The V2500 turns beam-on
// (the reflection's yaw moment makes head seas unstable) and its 2.4 m flat side reflects the
// short waves of sea states 2 and 3: 2.8 N downwave in SS2 seed 1, against 0.7 N of drag without
// it. So for the V2500 the Stokes check is of the strip model alone (wave_reflection off), and
// the whole model must drift downwave at least as fast (V2500ReflectionAddsDownwaveDrift).
// Measured (mean downwave drift / Stokes drift, seeds 1, 2, 3; mean):
//   Otter  SS2 1.06 1.05 1.06 (1.05) | SS3 1.03 0.98 1.02 (1.01) | SS4 1.12 1.17 1.29 (1.19) |
//          SS5 1.42 1.22 1.17 (1.27)   (without reflection: 0.95, 1.01, 1.19, 1.27)
//   V2500  strips only: SS2 0.89 0.92 0.56 (0.79) | SS3 1.05 0.77 0.79 (0.87) | SS4 1.22 1.17
//          1.35 (1.25) | SS5 0.94 1.53 1.30 (1.26)
//          whole model: SS2 3.18 3.27 3.03 (3.16) | SS3 1.69 1.31 1.15 (1.38) | SS4 1.22 1.51
//          1.03 (1.25) | SS5 1.33 1.53 1.30 (1.39)
// With the wave sample line through the reference point instead of the CG (it swings with the
// roll, docs/studies/drift.md): V2500 SS2 -0.32 -0.37 -0.26 | SS3 0.58 0.61 0.54 | SS4 1.23 1.15
// 1.02 | SS5 1.84 1.54 1.28, as measured by build/bin/wave_forces --free --hs HS --seed N
// --seconds 900 --skip 100 (the initial model of CHANGELOG.md: Otter 1.0-2.5, V2500 1.9-10 and
// negative in SS5).
constexpr std::array<double, 4> kSeaStates = {0.5, 1.25, 2.5, 4.0};  // Hs of SS2-SS5, m

// The mean drift / Stokes ratio of each sea state over seeds 1-3 (each seed checked downwave).
std::array<double, 4> free_drift_ratios(const hydro::VesselParams& v, const std::string& label) {
  const double d = centre_of_buoyancy_depth(v);
  std::array<double, 4> out{};
  for (size_t i = 0; i < kSeaStates.size(); ++i) {
    const double hs = kSeaStates[i];
    double sum = 0.0;
    for (uint64_t seed : {1u, 2u, 3u}) {
      const hydro::WaveField waves = pm_sea(hs, seed);
      const RunResult r = run(v, &waves, kPi, Restraint::Free, 900.0, 100.0);
      EXPECT_TRUE(r.finite);
      const double us = stokes_drift(waves, d);
      const double ratio = r.mean_u_N / us;
      std::cout << label << ": Hs " << hs << " m seed " << seed << ": drift " << r.mean_u_N
                << " m/s, Stokes " << us << " m/s at " << d << " m, ratio " << ratio << "\n";
      EXPECT_GT(ratio, 0.0) << label << " Hs " << hs << " seed " << seed << " drifts upwave";
      sum += ratio;
    }
    out[i] = sum / 3.0;
    std::cout << label << ": Hs " << hs << " m: mean ratio " << out[i] << "\n";
  }
  return out;
}

void expect_stokes_drift(const std::array<double, 4>& ratios, const std::string& label) {
  for (size_t i = 0; i < ratios.size(); ++i) {
    EXPECT_NEAR(ratios[i], 1.0, 0.35) << label << " Hs " << kSeaStates[i];
  }
}

hydro::VesselParams without_reflection(const std::string& name) {
  hydro::VesselParams v = vessel(name);
  v.hull_coefficients.wave_reflection = false;
  return v;
}

TEST(WaveTheoryLong, OtterFreeDriftIsTheStokesDrift) {
  expect_stokes_drift(free_drift_ratios(vessel("otter"), "otter"), "otter");
}

TEST(WaveTheoryLong, V2500StripFreeDriftIsTheStokesDrift) {
  expect_stokes_drift(free_drift_ratios(without_reflection("v2500"), "v2500 strips"),
                      "v2500 strips");
}

TEST(WaveTheoryLong, V2500ReflectionAddsDownwaveDrift) {
  // The whole model drifts downwave in every seed, and in each sea state at least as fast as the
  // Stokes check's lower edge (0.65); where the sea holds waves short against the hull (SS2, 3)
  // the reflection carries it well beyond the strips' drift (above).
  const std::array<double, 4> r = free_drift_ratios(vessel("v2500"), "v2500");
  for (size_t i = 0; i < r.size(); ++i) EXPECT_GT(r[i], 0.65) << "Hs " << kSeaStates[i];
  EXPECT_GT(r[0], 1.35) << "SS2: no reflection drift";
}

TEST(WaveTheoryLong, OtterFreeDriftIsDownwaveAndGrowsWithTheSea) {
  // What holds today (see above): the Otter drifts downwave, within a factor 1.5 of the Stokes
  // drift, and faster in a higher sea (mean over three seeds).
  const hydro::VesselParams& v = vessel("otter");
  const double d = centre_of_buoyancy_depth(v);
  double prev = 0.0;
  for (double hs : {0.5, 1.25, 2.5, 4.0}) {
    double sum = 0.0;
    for (uint64_t seed : {1u, 2u, 3u}) {
      const hydro::WaveField waves = pm_sea(hs, seed);
      const RunResult r = run(v, &waves, kPi, Restraint::Free, 900.0, 100.0);
      ASSERT_TRUE(r.finite);
      const double ratio = r.mean_u_N / stokes_drift(waves, d);
      EXPECT_GT(ratio, 1.0 / 1.5) << "Hs " << hs << " seed " << seed;
      EXPECT_LT(ratio, 1.5) << "Hs " << hs << " seed " << seed;
      sum += r.mean_u_N;
    }
    EXPECT_GT(sum / 3.0, prev) << "Hs " << hs;
    prev = sum / 3.0;
  }
}

TEST(WaveTheoryLong, V2500BeamOnSurvivesSeaStates2To4) {
  // Free in surge, sway, heave, roll and pitch, heading held beam-on (waves from port) by a
  // soft yaw spring (30 s period): 30 minutes in each of sea states 2, 3, 4, three seeds. It
  // must never capsize (deck below keel); the roll standard deviation is what the README states.
  const hydro::VesselParams& v = vessel("v2500");
  for (double hs : {0.5, 1.25, 2.5}) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      const hydro::WaveField waves = pm_sea(hs, seed);
      const RunResult r = run(v, &waves, 0.5 * kPi, Restraint::HeadingHeld, 1800.0, 60.0);
      ASSERT_TRUE(r.finite) << "Hs " << hs << " seed " << seed;
      std::cout << "v2500 beam-on Hs " << hs << " m seed " << seed << ": roll std "
                << r.roll_std * 180.0 / kPi << " deg, max |roll| " << r.max_abs_roll * 180.0 / kPi
                << " deg\n";
      EXPECT_FALSE(r.capsized) << "Hs " << hs << " seed " << seed;
      // Well short of the angle of vanishing stability of a hull with GM_T 0.34 m and
      // freeboard 0.3 m: a roll beyond 60 deg would be a capsize in all but name.
      EXPECT_LT(r.max_abs_roll, 60.0 * kPi / 180.0) << "Hs " << hs << " seed " << seed;
    }
  }
}

TEST(WaveTheoryLong, V2500FreeSurvivesSeaStates2To4) {
  // Left free (no thrust, no restraint; it starts bow into the waves and turns as the waves
  // turn it): 30 minutes in each of sea states 2, 3, 4, three seeds. It must never capsize and
  // never roll beyond the capsize monitor's 60 deg (hydro::CapsizeLimits). Measured (seeds
  // 1-3): roll std 9.1-9.5 deg, max |roll| 39-43 deg (SS2); 9.4-9.7, 42-44 (SS3); 6.7-7.0, 33
  // (SS4). The initial model's free V2500 (CHANGELOG.md) rolled 18-22 deg (std) in SS2 and
  // capsized.
  const hydro::VesselParams& v = vessel("v2500");
  for (double hs : {0.5, 1.25, 2.5}) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      const hydro::WaveField waves = pm_sea(hs, seed);
      const RunResult r = run(v, &waves, kPi, Restraint::Free, 1800.0, 60.0);
      ASSERT_TRUE(r.finite) << "Hs " << hs << " seed " << seed;
      std::cout << "v2500 free Hs " << hs << " m seed " << seed << ": roll std "
                << r.roll_std * 180.0 / kPi << " deg, max |roll| " << r.max_abs_roll * 180.0 / kPi
                << " deg\n";
      EXPECT_FALSE(r.capsized) << "Hs " << hs << " seed " << seed;
      EXPECT_LT(r.max_abs_roll, 60.0 * kPi / 180.0) << "Hs " << hs << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace usvsim
