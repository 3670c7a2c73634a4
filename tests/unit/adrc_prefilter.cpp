// The ADRC measurement prefilter (blocks::MeasurementPrefilter and its use in
// blocks::AdrcLoops, controllers/adrc/adrc.cpp documents the keys): the filter's gain and phase
// against the closed form of its discretisation, its noise reduction on the ESO's disturbance
// estimate, the lag compensation at the loops' crossover, and, with the prefilter off, plugin
// outputs bit-identical to the code before the prefilter existed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "support/vessel_constants.hpp"
#include "usvsim/blocks/adrc_loops.hpp"
#include "usvsim/hydro/maneuvering3dof.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/vessel_asset.hpp"

namespace {

namespace fs = std::filesystem;
using usvsim::hydro::PlanarState;

const std::string kLibDir = std::string(USVSIM_BINARY_DIR) + "/lib";

// The tuned gains of the paper suite before the prefilter (scenarios/paper/controllers/
// adrc.yaml and adrc_model.yaml at commit 30fa833).
const char* kAdrcGains =
    "heading: {b0_scale: 1, c: 1, delta: 0.05, h1: 0.75, r0: 0.1, r1: 0.6, wo: 6}, lateral: "
    "{b0_scale: 1, c: 0.0625, delta: 0.2, h1: 2.5, r0: 0.4, r1: 0.05, wo: 0.5}, surge: "
    "{b0_scale: 2, delta: 0.4, kp: 4, r0: 0.15, wo: 8}";
const char* kAdrcModelGains =
    "heading: {b0_scale: 2, c: 4, delta: 0.2, h1: 6, r0: 0.1, r1: 0.3, wo: 6}, lateral: "
    "{b0_scale: 4, c: 0.5, delta: 0.05, h1: 1.25, r0: 0.1, r1: 0.4, wo: 4}, surge: "
    "{b0_scale: 0.5, delta: 0.8, kp: 4, r0: 0.15, wo: 8}";

// The host's vessel constants (tests/support/vessel_constants.hpp).
const auto& constants = usvsim_test::v2500_constants;

// FNV-1a over the bit patterns of the doubles: equal hashes <=> (with overwhelming
// probability) bit-identical sequences.
struct BitHash {
  uint64_t h = 1469598103934665603ull;
  void add(double x) {
    uint64_t b = 0;
    std::memcpy(&b, &x, sizeof(b));
    for (int i = 0; i < 8; ++i) {
      h ^= (b >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
};

// A closed loop of the plugin on the V2500's 3-DOF model with noisy measurements (the paper
// suite's sigmas), setpoint steps and an external disturbance; hashes every force and
// diagnostic of every tick.
uint64_t closed_loop_hash(const std::string& plugin, const std::string& cfg) {
  const auto v = usvsim::load_vessel(fs::path(USVSIM_SOURCE_DIR) / "assets/vessels/v2500.yaml");
  usvsim::hydro::ManeuveringModel3Dof plant(v);
  plant.reset(PlanarState{0.0, 0.3, 0.05, 1.4, 0.0, 0.0});
  auto ctrl = usvsim::ControllerPlugin::load(kLibDir + "/usvsim_controller_" + plugin + ".so", cfg);
  ctrl->reset(1);
  usvsim_controller_input in{};
  in.struct_size = static_cast<uint32_t>(sizeof(in));
  const double h = 0.05;
  in.period = h;
  in.vessel = constants(v);
  EXPECT_TRUE(usvsim::fill_maneuvering_model(v, {}, in.model));
  in.input_flags = USVSIM_IN_REALISED | USVSIM_IN_MODEL;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double x_cg = v.r_cg_B.x();
  BitHash hash;
  for (uint32_t k = 0; k < 2400; ++k) {
    in.step_index = k;
    in.t = k * h;
    in.psi_ref = k < 800 ? 0.0 : (k < 1600 ? 0.6 : -2.9);
    in.u_ref = k < 1200 ? 1.4 : 0.9;
    const PlanarState& s = plant.state();
    const Eigen::Vector2d p = plant.reference_point_N();
    in.x_N = p.x() + 0.01 * n01(rng);
    in.y_N = p.y() + 0.01 * n01(rng);
    in.psi = s.psi + 0.1 * M_PI / 180.0 * n01(rng);
    in.u = s.u + 0.01 * n01(rng);
    in.v = s.v - x_cg * s.r + 0.01 * n01(rng);
    in.r = s.r + 0.002 * n01(rng);
    in.xte = in.y_N;
    in.path_heading = 0.0;
    in.path_curvature = 0.0;
    in.along_track = in.x_N;
    in.path_length = 1000.0;
    usvsim_controller_output out{};
    ctrl->step(in, out);
    hash.add(out.fx);
    hash.add(out.fy);
    hash.add(out.mz);
    for (uint32_t i = 0; i < out.n_diagnostics; ++i) hash.add(out.diag[i].value);
    const Eigen::Vector3d d(5.0 * std::sin(0.01 * k), 4.0, 2.0 * std::cos(0.02 * k));
    plant.step_with_tau(h, Eigen::Vector3d(out.fx, out.fy, out.mz) + d);
    in.fx_realised = out.fx;
    in.fy_realised = out.fy;
    in.mz_realised = out.mz;
  }
  return hash.h;
}

// Steady-state phasor (gain, phase) of x against sin(w t) over n samples that hold a whole
// number of periods (so that sin and cos are orthogonal on the grid).
struct Phasor {
  double gain = 0.0, phase = 0.0;
};
Phasor project(const std::vector<double>& x, const std::vector<double>& t, double w) {
  double a = 0.0, b = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    a += x[k] * std::sin(w * t[k]);
    b += x[k] * std::cos(w * t[k]);
  }
  a *= 2.0 / static_cast<double>(x.size());
  b *= 2.0 / static_cast<double>(x.size());
  return {std::hypot(a, b), std::atan2(b, a)};
}

// Gain and phase of the prefilter, and of its rate state, equal the closed form of the Tustin
// discretisation of F(s) = wf^2 / (s + wf)^2 at the paper suite's 20 Hz controller rate: gain
// 1 / (1 + (W/wf)^2), phase -2 atan(W/wf), W = (2/h) tan(w h/2); the rate state is jW times the
// value. So between 1 and 10 Hz its noise gain is at most the continuous filter's 1 / (1 +
// (w/wf)^2) (W >= w), and 0 at the Nyquist frequency. The tolerance is rounding: the
// transient (Tustin pole (1 - wf h/2) / (1 + wf h/2) <= 0.82 per step) has decayed below
// 1e-30 after the 400 samples discarded.
TEST(AdrcPrefilter, GainAndPhaseAreTheTustinClosedFormOneToTenHertz) {
  const double h = 0.05;
  for (const double wf : {usvsim::blocks::kPrefilterWf, 4.0}) {
    for (const double f_hz : {1.0, 2.0, 3.0, 5.0, 7.0, 9.0}) {
      const double w = 2.0 * M_PI * f_hz;
      usvsim::blocks::MeasurementPrefilter pf(wf, h);
      pf.reset(0.0, 0.0);
      std::vector<double> x, xd, t;
      for (int k = 0; k < 800; ++k) {
        const double tk = k * h;
        pf.update(std::sin(w * tk));
        if (k >= 400) {  // 20 s = 20 f whole periods
          x.push_back(pf.value());
          xd.push_back(pf.rate());
          t.push_back(tk);
        }
      }
      const double W = 2.0 / h * std::tan(0.5 * w * h);
      const double gain = 1.0 / (1.0 + (W / wf) * (W / wf));
      const Phasor px = project(x, t, w), pr = project(xd, t, w);
      EXPECT_NEAR(px.gain, gain, 1e-9) << "wf " << wf << " f " << f_hz;
      EXPECT_NEAR(px.phase, -2.0 * std::atan(W / wf), 1e-9) << "wf " << wf << " f " << f_hz;
      EXPECT_LE(px.gain, 1.0 / (1.0 + (w / wf) * (w / wf)) + 1e-9);
      EXPECT_NEAR(pr.gain, W * gain, 1e-9 * W);
      EXPECT_NEAR(usvsim::blocks::wrap_angle(pr.phase - px.phase), 0.5 * M_PI, 1e-9);
    }
    // Nyquist (10 Hz): the input alternates +-1; Tustin's double zero at z = -1 removes it.
    usvsim::blocks::MeasurementPrefilter pf(wf, h);
    pf.reset(0.0, 0.0);
    double tail = 0.0;
    for (int k = 0; k < 800; ++k) {
      pf.update(k % 2 == 0 ? 1.0 : -1.0);
      if (k >= 400) tail = std::max(tail, std::abs(pf.value()));
    }
    EXPECT_LT(tail, 1e-12) << "wf " << wf;
    // DC gain exactly 1: a step settles at the step.
    pf.reset(0.0, 0.0);
    for (int k = 0; k < 800; ++k) pf.update(0.7);
    EXPECT_NEAR(pf.value(), 0.7, 1e-14);  // a few ulps of rounding over 800 recursions
    EXPECT_NEAR(pf.rate(), 0.0, 1e-13);
  }
}

// Frequency response of the surge ESO's disturbance estimate z2 to the measurement (u = 0, fal
// in its linear zone: the discrete ESO is then the linear system z+ = Phi z + G y), as the
// predicted noise gain sqrt((1/pi) int_0^pi |H|^2 |F|^2 dtheta) for white noise.
double predicted_z2_noise_gain(double wo, double h, double wf) {
  const double b1 = 2.0 * wo, b2 = wo * wo;
  const int n = 20000;
  double acc = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = (i + 0.5) * M_PI / n;
    const std::complex<double> z = std::polar(1.0, th);
    // (zI - Phi) [z1; z2] = G y, Phi = [1 - h b1, h; -h b2, 1], G = [h b1; h b2].
    const std::complex<double> a11 = z - (1.0 - h * b1), a12 = -h, a21 = h * b2, a22 = z - 1.0;
    const std::complex<double> det = a11 * a22 - a12 * a21;
    const std::complex<double> z2 = (a11 * (h * b2) - a21 * (h * b1)) / det;
    double g2 = std::norm(z2);
    if (wf > 0.0) {
      const double W = 2.0 / h * std::tan(0.5 * th);
      g2 *= std::norm(1.0 / ((1.0 + std::complex<double>(0.0, W / wf)) *
                             (1.0 + std::complex<double>(0.0, W / wf))));
    }
    acc += g2;
  }
  return std::sqrt(acc / n);
}

// White measurement noise (the suite's 0.01 m/s on the speed) on the surge ESO of the
// constraint-free tuning (wo = 16 rad/s, the point whose surge command chattered between the
// thruster limits, docs/TUNING.md): the standard deviation of z2 with and without the
// prefilter equals the frequency-domain prediction (3 %: the sampling error of a standard
// deviation from 2e5 samples of a process correlated over ~1/wo, about 1 %, with margin), and
// the prefilter at its default bandwidth cuts it by more than half.
TEST(AdrcPrefilter, CutsTheNoiseOnTheDisturbanceEstimateAsPredicted) {
  const double h = 0.05, wo = 16.0, sigma = 0.01;
  double std_z2[3] = {0.0, 0.0, 0.0};
  const double wfs[3] = {0.0, usvsim::blocks::kPrefilterWf, 4.0};
  for (int c = 0; c < 3; ++c) {
    usvsim::blocks::ExtendedStateObserver2 eso(
        usvsim::blocks::Eso2Params::from_bandwidth(wo, 1.0 / 200.0, 1.0, h));
    usvsim::blocks::MeasurementPrefilter pf(wfs[c] > 0.0 ? wfs[c] : 1.0, h);
    pf.reset(0.0, 0.0);
    eso.reset(0.0, 0.0);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n01(0.0, 1.0);
    double s = 0.0, s2 = 0.0;
    const int n = 200000;
    for (int k = 0; k < n + 1000; ++k) {
      double y = sigma * n01(rng);
      if (wfs[c] > 0.0) y = pf.update(y);
      eso.update(y, 0.0);
      ASSERT_LT(std::abs(eso.z1() - y), 1.0);  // e stays inside fal's linear zone (delta 1)
      if (k >= 1000) {
        s += eso.z2();
        s2 += eso.z2() * eso.z2();
      }
    }
    std_z2[c] = std::sqrt(s2 / n - (s / n) * (s / n));
    const double predicted = sigma * predicted_z2_noise_gain(wo, h, wfs[c]);
    EXPECT_NEAR(std_z2[c], predicted, 0.03 * predicted) << "wf " << wfs[c];
  }
  EXPECT_LT(std_z2[1], 0.5 * std_z2[0]);
  EXPECT_LT(std_z2[2], std_z2[1]);
  std::printf("z2 noise std [m/s^2]: no prefilter %.4f, wf 10 %.4f, wf 4 %.4f\n", std_z2[0],
              std_z2[1], std_z2[2]);
}

// The lag at the loop's crossover: a heading channel (ESO wo 6, NLSEF h1 0.75 s, so the
// linear-zone crossover ~ 1/h1 = 1.33 rad/s; the tuned ADRC's heading loop) on the noise-free
// plant psi'' = b0 Mz with a sinusoidal moment at w = 1.257 rad/s (10 periods in 50 s). Without
// the lag compensation the estimate the control law uses lags the true heading by F's phase,
// -2 atan(W/wf) (14.3 deg at wf = 10, 34.9 deg at wf = 4; within 0.5 deg, the ESO's own
// tracking error of a sinusoid); with it the lag and the gain error are of order
// (w h)(w / wf) (0.45 deg at wf = 10, 1.1 deg at wf = 4; measured 0.28 and 1.2 deg).
TEST(AdrcPrefilter, LagCompensationRemovesTheFiltersPhaseAtTheCrossover) {
  const double h = 0.05, b0 = 1.0 / 125.9, w = 2.0 * M_PI * 10.0 / 50.0, amp = 20.0;
  for (const double wf : {usvsim::blocks::kPrefilterWf, 4.0}) {
    for (const bool comp : {false, true}) {
      usvsim::blocks::SecondOrderGains g = usvsim::blocks::heading_defaults();
      g.wo = 6.0;
      g.h1 = 0.75;
      g.delta = 10.0;  // linear ESO
      g.wf = wf;
      g.b0 = b0;
      usvsim::blocks::SecondOrderChannel ch;
      ch.configure(g, h, b0, "heading");
      ch.set_prefilter(true, comp);
      // psi'' = b0 amp sin(w t) with zero-order hold; the initial rate cancels the mean rate
      // that a sampled sine leaves (its sum has the offset h/2 per cos, h/2 cot(wh/2) per sin).
      double psi = 0.0, r = -b0 * amp * 0.5 * h / std::tan(0.5 * w * h);
      ch.start(psi, r);
      double u_prev = 0.0;
      std::vector<double> y, yh, t;
      for (int k = 0; k < 3000; ++k) {
        const double tk = k * h;
        ch.set_applied(u_prev);
        ch.update(0.0, psi, false, -1e9, 1e9);
        const double u = amp * std::sin(w * tk);
        psi += h * r + 0.5 * h * h * b0 * u;
        r += h * b0 * u;
        u_prev = u;
        // Han's discrete ESO: after the update with y_k its state estimates the next sample,
        // y_{k+1} (as in the plain ESO), so the estimate is compared with the plant's next
        // state.
        if (k >= 2000) {
          y.push_back(psi);
          yh.push_back(ch.y_hat());
          t.push_back(tk + h);
        }
      }
      const Phasor py = project(y, t, w), ph = project(yh, t, w);
      const double lag = usvsim::blocks::wrap_angle(ph.phase - py.phase);
      const double W = 2.0 / h * std::tan(0.5 * w * h);
      if (comp) {
        // What is left is of order (w h) (w / wf): the discrete filter does not commute
        // exactly with the sampled plant (Tustin on the samples against the ZOH-integrated
        // plant), and F^-1 is applied to the ESO's one-step prediction with this tick's
        // filtered input; twice that order is the bound.
        const double residual = 2.0 * (w * h) * (w / wf);
        EXPECT_NEAR(lag, 0.0, residual) << "wf " << wf;
        EXPECT_NEAR(ph.gain / py.gain, 1.0, residual) << "wf " << wf;
      } else {
        EXPECT_NEAR(lag, -2.0 * std::atan(W / wf), 0.5 * M_PI / 180.0) << "wf " << wf;
      }
      std::printf("wf %.0f comp %d: lag %.3f deg, gain %.4f\n", wf, comp, lag * 180.0 / M_PI,
                  ph.gain / py.gain);
    }
  }
}

// With the prefilter off, the plugins' outputs are bit for bit those of the plain ESO: hashes of
// every force and diagnostic over 2400 noisy closed-loop ticks, recorded from the plugins
// without the prefilter code with this same test harness (std::mt19937_64 and libstdc++'s
// normal_distribution are deterministic on a given standard library). Explicit `prefilter:
// false`, or its other keys set while it is off, change nothing; `prefilter: true` does.
TEST(AdrcPrefilter, OffIsBitIdenticalToThePlainEso) {
  const std::string adrc = std::string("{") + kAdrcGains + "}";
  const std::string model = std::string("{") + kAdrcModelGains + "}";
  const std::string model_kff =
      std::string("{heading: {k_ff: 0.5, ff_tau: 0.3}, ") + kAdrcModelGains + "}";
  EXPECT_EQ(closed_loop_hash("adrc", adrc), 0x5dec9d31f96ea3ecull);
  EXPECT_EQ(closed_loop_hash("adrc_model", model), 0x70e3643bda738a60ull);
  EXPECT_EQ(closed_loop_hash("adrc_model", model_kff), 0x4fb284a99bd0e014ull);
  const std::string off =
      std::string("{prefilter: false, prefilter_lag_comp: false, ") + kAdrcGains + "}";
  std::string off_wf = off;
  off_wf.replace(off_wf.find("wo: 8"), 5, "wo: 8, wf: 3");
  EXPECT_EQ(closed_loop_hash("adrc", off), 0x5dec9d31f96ea3ecull);
  EXPECT_EQ(closed_loop_hash("adrc", off_wf), 0x5dec9d31f96ea3ecull);
  EXPECT_NE(closed_loop_hash("adrc", std::string("{prefilter: true, ") + kAdrcGains + "}"),
            0x5dec9d31f96ea3ecull);
  EXPECT_NE(
      closed_loop_hash("adrc_model", std::string("{prefilter: true, ") + kAdrcModelGains + "}"),
      0x70e3643bda738a60ull);
}

// The new keys are checked like every other: a non-positive bandwidth names its key.
TEST(AdrcPrefilter, RejectsANonPositiveBandwidth) {
  try {
    usvsim::ControllerPlugin::load(kLibDir + "/usvsim_controller_adrc.so",
                                   "{prefilter: true, heading: {wf: 0}}");
    FAIL() << "accepted heading.wf = 0";
  } catch (const usvsim::PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("heading.wf"), std::string::npos) << e.what();
  }
}

}  // namespace
