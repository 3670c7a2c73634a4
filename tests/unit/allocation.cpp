// The study's control mixer, the exact constrained allocation and the delay compensator
// (engine/sim/include/usvsim/allocation.hpp).
#include "usvsim/allocation.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// V2500-like geometry (DESIGN.md §4.4), distances from the CG.
usvsim::MixerParams v2500() { return {.alpha = 10.0 * kDeg, .x_bt = 0.95, .y_st = 0.30}; }

// The V2500's real layout about its CG (x_G = -0.1659 m): stern thrusters at x = -1.1 m,
// y = -+0.30 m toed in by `alpha`, bow thruster at x = 0.95 m; limits 100 / -60 N, +-25 N.
usvsim::ExactMixerParams v2500_exact(double alpha) {
  const double xg = -0.1659;
  const double c = std::cos(alpha), s = std::sin(alpha);
  usvsim::ExactMixerParams p;
  p.thrusters[0] = {.x = -1.1 - xg, .y = -0.30, .dx = c, .dy = s, .min = -60.0, .max = 100.0};
  p.thrusters[1] = {.x = -1.1 - xg, .y = 0.30, .dx = c, .dy = -s, .min = -60.0, .max = 100.0};
  p.thrusters[2] = {.x = 0.95 - xg, .y = 0.0, .dx = 0.0, .dy = 1.0, .min = -25.0, .max = 25.0};
  return p;
}

std::array<double, 3> delivered(const usvsim::ExactMixerParams& p, const std::array<double, 3>& t) {
  return usvsim::recompose_exact(p.thrusters, t);
}

TEST(Mixer, RecomposesTheDemandWhenUnsaturated) {
  const auto p = v2500();
  for (double fx : {-80.0, 0.0, 35.0, 150.0}) {
    for (double fy : {-20.0, 0.0, 12.5}) {
      for (double mz : {-30.0, 0.0, 8.0, 25.0}) {
        const auto t = usvsim::mix(p, fx, fy, mz);
        // Pick demands the V2500 can give: stern 100 N forward / 60 N reverse, bow +-25 N.
        if (t[0] > 100.0 || t[1] > 100.0 || t[0] < -60.0 || t[1] < -60.0) continue;
        ASSERT_LE(std::abs(t[2]), 25.0);
        const auto g = usvsim::recompose(p, t);
        // Exact inverse up to rounding of O(100 N) values.
        EXPECT_NEAR(g[0], fx, 1e-12);
        EXPECT_NEAR(g[1], fy, 1e-12);
        EXPECT_NEAR(g[2], mz, 1e-12);
      }
    }
  }
}

// Sum of forces and FRD moments Mz = x Fy - y Fx of the three thrusters placed on the hull,
// independent of recompose(): stern thrusters at (-1.1, -+y_ST) pushing along +x (toe-in 0),
// bow thruster at (x_BT, 0) pushing along +y.
std::array<double, 3> physical_wrench(const usvsim::MixerParams& p,
                                      const std::array<double, 3>& t) {
  struct Thr {
    double x, y, dx, dy;
  };
  const Thr thr[3] = {{-1.1, -p.y_st, 1.0, 0.0}, {-1.1, p.y_st, 1.0, 0.0}, {p.x_bt, 0.0, 0.0, 1.0}};
  std::array<double, 3> w{};
  for (int i = 0; i < 3; ++i) {
    const double fx = t[static_cast<size_t>(i)] * thr[i].dx;
    const double fy = t[static_cast<size_t>(i)] * thr[i].dy;
    w[0] += fx;
    w[1] += fy;
    w[2] += thr[i].x * fy - thr[i].y * fx;
  }
  return w;
}

TEST(Mixer, SignsFollowFrd) {
  auto p = v2500();
  p.alpha = 0.0;  // with no toe-in the small-angle model is exact
  // A positive yaw moment (bow to starboard) is made by the port ("left") stern thruster.
  auto t = usvsim::mix(p, 0.0, 0.0, 10.0);
  EXPECT_GT(t[0], 0.0);
  EXPECT_LT(t[1], 0.0);
  EXPECT_EQ(t[2], 0.0);
  // A pure sway demand: the bow thruster pushes to starboard and the stern pair cancels its
  // moment Fy x_BT, so the hull feels no yaw.
  t = usvsim::mix(p, 0.0, 20.0, 0.0);
  EXPECT_EQ(t[2], 20.0);
  EXPECT_LT(t[0], t[1]);
  for (const auto& d :
       {std::array<double, 3>{0.0, 20.0, 0.0}, std::array<double, 3>{50.0, -7.0, 12.0},
        std::array<double, 3>{-30.0, 15.0, -9.0}}) {
    const auto w = physical_wrench(p, usvsim::mix(p, d[0], d[1], d[2]));
    EXPECT_NEAR(w[0], d[0], 1e-12);
    EXPECT_NEAR(w[1], d[1], 1e-12);
    EXPECT_NEAR(w[2], d[2], 1e-12);
  }
  // The toe-in only scales the stern pair by 1 / cos(alpha).
  const auto t0 = usvsim::mix(p, 60.0, 0.0, 0.0);
  const auto ta = usvsim::mix(v2500(), 60.0, 0.0, 0.0);
  EXPECT_NEAR(ta[0] * std::cos(10.0 * kDeg), t0[0], 1e-12);
}

TEST(ExactMixer, RecomposeExactMatchesTheToeInFreePaperModel) {
  // With no toe-in the real geometry and the paper's model agree (positions from the CG).
  const auto e = v2500_exact(0.0);
  const usvsim::MixerParams p{.alpha = 0.0, .x_bt = 0.95 + 0.1659, .y_st = 0.30};
  const std::array<double, 3> t = {37.0, -12.0, 9.0};
  const auto a = delivered(e, t);
  const auto b = usvsim::recompose(p, t);
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12);
}

TEST(ExactMixer, ReproducesUnconstrainedDemandsExactly) {
  for (double alpha_deg : {0.0, 2.0, 5.0, 10.0, 12.0}) {
    const auto p = v2500_exact(alpha_deg * kDeg);
    int checked = 0;
    for (double fx : {-60.0, 0.0, 35.0, 120.0}) {
      for (double fy : {-15.0, 0.0, 8.0}) {
        for (double mz : {-12.0, 0.0, 5.0, 10.0}) {
          const auto t = usvsim::allocate_exact(p, fx, fy, mz);
          const auto w = delivered(p, t);
          bool interior = true;
          for (size_t i = 0; i < 3; ++i) {
            interior = interior && t[i] > p.thrusters[i].min && t[i] < p.thrusters[i].max;
          }
          if (!interior) continue;  // the demand needs more than the thrusters give
          ++checked;
          // B^-1 tau by Gaussian elimination: rounding of O(100 N) values (det B is far from 0
          // at these angles: >= 0.19 of its value at 0 deg).
          EXPECT_NEAR(w[0], fx, 1e-9) << alpha_deg;
          EXPECT_NEAR(w[1], fy, 1e-9) << alpha_deg;
          EXPECT_NEAR(w[2], mz, 1e-9) << alpha_deg;
        }
      }
    }
    // Most of the grid is feasible; near the 8.3 deg singularity of B (10, 12 deg) the same
    // demands need larger thrusts and fewer fit.
    EXPECT_GE(checked, alpha_deg < 8.0 ? 20 : 12) << alpha_deg;
  }
}

TEST(ExactMixer, AYawMomentDemandGivesThatMomentForTheRealToeIn) {
  for (double alpha_deg : {2.0, 10.0}) {
    const auto p = v2500_exact(alpha_deg * kDeg);
    const auto t = usvsim::allocate_exact(p, 60.0, 0.0, 8.0);
    const auto w = delivered(p, t);
    EXPECT_NEAR(w[2], 8.0, 1e-9) << alpha_deg;
    EXPECT_NEAR(w[1], 0.0, 1e-9) << alpha_deg;
    // The paper's small-angle mixer on the same hull delivers another moment: with 10 deg of
    // toe-in its stern pair has a yaw arm of 0.13 m, not 0.295 m, and its lateral force
    // sin(a) (F_SL - F_SR) is not cancelled.
    const usvsim::MixerParams mp{.alpha = alpha_deg * kDeg, .x_bt = 0.95 + 0.1659, .y_st = 0.30};
    const auto wp = delivered(p, usvsim::mix(mp, 60.0, 0.0, 8.0));
    if (alpha_deg == 10.0) {
      EXPECT_LT(wp[2], 0.6 * 8.0);
      EXPECT_GT(std::abs(wp[1]), 1.0);
    } else {
      EXPECT_NEAR(wp[2], 8.0, 0.15 * 8.0);  // 2 deg: sin(a) ~ 0 holds to ~10 %
    }
  }
}

// The constrained optimum against brute force on a grid of the whole box: no grid point may
// beat the solver (the solver's answer is feasible and optimal), and the best grid point is
// within the grid's resolution of it.
TEST(ExactMixer, BoundedResultIsTheConstrainedOptimum) {
  const std::array<std::array<double, 3>, 6> demands = {{{250.0, 0.0, 10.0},
                                                         {150.0, 30.0, 0.0},
                                                         {-150.0, -10.0, 25.0},
                                                         {80.0, 40.0, -40.0},
                                                         {0.0, 0.0, 60.0},
                                                         {190.0, -26.0, -14.0}}};
  for (double alpha_deg : {2.0, 10.0}) {
    const auto p = v2500_exact(alpha_deg * kDeg);
    for (const auto& d : demands) {
      const auto t = usvsim::allocate_exact(p, d[0], d[1], d[2]);
      for (size_t i = 0; i < 3; ++i) {
        ASSERT_GE(t[i], p.thrusters[i].min);
        ASSERT_LE(t[i], p.thrusters[i].max);
      }
      const double j = usvsim::allocation_cost(p, t, d[0], d[1], d[2]);
      double best = std::numeric_limits<double>::infinity();
      std::array<double, 3> tb{};
      const double hs = 1.0, hb = 0.5;  // N, grid steps (stern, bow)
      for (double a = -60.0; a <= 100.0; a += hs) {
        for (double b = -60.0; b <= 100.0; b += hs) {
          for (double c = -25.0; c <= 25.0; c += hb) {
            const double jg = usvsim::allocation_cost(p, {a, b, c}, d[0], d[1], d[2]);
            if (jg < best) {
              best = jg;
              tb = {a, b, c};
            }
          }
        }
      }
      // No feasible point is better (relative rounding of the cost sums only).
      EXPECT_LE(j, best * (1.0 + 1e-12) + 1e-12) << alpha_deg << " " << d[0];
      // The grid's best is within two steps of the optimum in every thruster: the cost is
      // strictly convex (B invertible), so a distant grid point cannot be best.
      EXPECT_NEAR(tb[0], t[0], 2.0 * hs) << alpha_deg << " " << d[0];
      EXPECT_NEAR(tb[1], t[1], 2.0 * hs) << alpha_deg << " " << d[0];
      EXPECT_NEAR(tb[2], t[2], 2.0 * hb) << alpha_deg << " " << d[0];
    }
  }
}

TEST(ExactMixer, SaturatedDemandsKeepYawAndSwayFirst) {
  const auto p = v2500_exact(2.0 * kDeg);
  // Full ahead (more than 2 x 100 N) with a yaw moment: surge gives way, the moment is kept.
  // With the default weights a surge residual of ~110 N trades against about
  // 110 / 300^2 / 0.27 = 5e-3 N m of yaw and 110 / 100^2 ~ 0.01-0.06 N of sway. The stern
  // pair gives the moment with F_SL - F_SR = 13.75 N m / 0.267 m (12 N m plus the bow
  // thruster's moment while it cancels the pair's sin(a) sway force): Fx = 148 N.
  auto w = delivered(p, usvsim::allocate_exact(p, 260.0, 0.0, 12.0));
  EXPECT_NEAR(w[2], 12.0, 0.01);
  EXPECT_NEAR(w[1], 0.0, 0.1);
  EXPECT_NEAR(w[0], 148.0, 2.0);
  // More sway than the bow thruster's 25 N: it sits at its limit and the stern pair cancels
  // its 27.9 N m of yaw moment with F_SR - F_SL = 27.9 / 0.267 = 104 N, whose toe-in
  // component sin(2 deg) * 104 = 3.6 N pushes to port: 21.4 N of sway remain. Sway and yaw
  // are in the same tier, so the optimum leaves a little yaw, about (18.6 N * 100^2 * 0.035)
  // / (300^2 * 0.27) = 0.27 N m, to win a little sway; the surge force stays.
  const auto t = usvsim::allocate_exact(p, 80.0, 40.0, 0.0);
  w = delivered(p, t);
  EXPECT_EQ(t[2], 25.0);
  EXPECT_LT(std::abs(w[2]), 0.3);
  EXPECT_NEAR(w[1], 21.4, 0.3);
  EXPECT_NEAR(w[0], 80.0, 1.0);
  // The paper's mixer with the same demand would clip the bow thruster at 25 N after mixing
  // the stern pair for 40 N: 15 N x 1.116 m = 17 N m of unwanted yaw.
}

// ---- delay compensator ------------------------------------------------------------------

// Gain and phase (deg) of the compensator channel `ch` at frequency f (Hz), measured by
// driving it with a cosine and fitting a cos + b sin to its output after the transient.
struct Response {
  double gain = 0.0, phase_deg = 0.0;
};
Response response(const usvsim::DelayCompensatorParams& dp, double h, size_t ch, double f) {
  usvsim::DelayCompensator dc(dp, h);
  const double w = 2.0 * std::numbers::pi * f;
  const int n_settle = 400, n_fit = 2000;  // 20 s settling (>> tau_f), 100 s fitted
  double scc = 0, sss = 0, scs = 0, syc = 0, sys = 0;
  for (int k = 0; k < n_settle + n_fit; ++k) {
    const double t = k * h;
    std::array<double, 3> g{};
    g[ch] = std::cos(w * t);
    const double y = dc.compensate(g)[ch];
    if (k < n_settle) continue;
    const double c = std::cos(w * t), s = std::sin(w * t);
    scc += c * c;
    sss += s * s;
    scs += c * s;
    syc += y * c;
    sys += y * s;
  }
  Response r;
  if (sss < 1e-9 * scc) {  // the Nyquist frequency: only the cosine is observable
    r.gain = std::abs(syc / scc);
    r.phase_deg = syc >= 0.0 ? 0.0 : 180.0;
    return r;
  }
  const double det = scc * sss - scs * scs;
  const double a = (syc * sss - sys * scs) / det;
  const double b = (sys * scc - syc * scs) / det;
  // y = a cos + b sin = G cos(wt + phi): a = G cos(phi), b = -G sin(phi).
  r.gain = std::hypot(a, b);
  r.phase_deg = std::atan2(-b, a) * 180.0 / std::numbers::pi;
  return r;
}

usvsim::DelayCompensatorParams paper_compensator() {
  usvsim::DelayCompensatorParams dp;
  dp.enabled = true;
  dp.tau_d = {0.5, 0.5, 0.25};  // s, paper
  dp.lead_ratio = 1.5;
  return dp;
}

TEST(DelayCompensator, NoiseGainBetween1And10HzIsAtMost1p5) {
  const double h = 0.05;  // 20 Hz controller: 10 Hz is the Nyquist frequency
  const auto dp = paper_compensator();
  for (size_t ch = 0; ch < 3; ++ch) {
    double worst = 0.0;
    for (double f = 1.0; f <= 10.0 + 1e-9; f += 0.25) {
      worst = std::max(worst, response(dp, h, ch, f).gain);
    }
    EXPECT_LE(worst, 1.5) << "thruster " << ch;
    // It is a lead: it does raise the gain in the band (the compensator is on).
    EXPECT_GT(worst, 1.3) << "thruster " << ch;
  }
}

TEST(DelayCompensator, PhaseAdvanceAtTheThrusterTimeConstants) {
  const double h = 0.05;
  const auto dp = paper_compensator();
  for (size_t ch = 0; ch < 3; ++ch) {
    const double tau_d = dp.tau_d[ch];
    // The continuous lead (1 + tau_d s) / (1 + tau_d s / N) advances the phase at the
    // thruster's corner frequency omega = 1 / tau (= 1 / tau_d) by 45 deg - atan(1 / N).
    const double design = 45.0 - std::atan(1.0 / dp.lead_ratio) * 180.0 / std::numbers::pi;
    const Response r = response(dp, h, ch, 1.0 / (2.0 * std::numbers::pi * tau_d));
    // 20 Hz discretisation: the low-pass part sees the newest sample, which removes about
    // half a period of its lag, (N - 1) h / 2 of advance: 0.7 deg (stern) to 1.4 deg (bow).
    EXPECT_NEAR(r.phase_deg, design, 1.6) << "thruster " << ch;
    EXPECT_GT(r.phase_deg, 9.0) << "thruster " << ch;
    EXPECT_NEAR(r.gain, std::hypot(1.0, 1.0) / std::hypot(1.0, 1.0 / dp.lead_ratio), 0.03);
  }
}

TEST(DelayCompensator, ShortensAFirstOrderThrusterLagByTheLeadRatio) {
  // A thruster with time constant tau (exact discretisation, zero-order hold) driven by a
  // ramp lags it by tau - h/2 in steady state; driven by the compensated command with
  // tau_d = tau it lags by about tau / N (the lead zero cancels the thruster pole and leaves
  // the compensator's own pole tau_f = tau / N).
  const double h = 0.05;
  const double tau = 0.5;
  usvsim::DelayCompensatorParams dp;
  dp.enabled = true;
  dp.tau_d = {tau, tau, tau};
  dp.lead_ratio = 1.5;
  usvsim::DelayCompensator dc(dp, h);
  const double a = std::exp(-h / tau);
  double y_plain = 0.0;
  double y_comp = 0.0;
  double gamma = 0.0;
  const double slope = 20.0;  // N/s
  for (int k = 0; k < 400; ++k) {
    gamma = slope * k * h;
    const double cmd = dc.compensate({gamma, gamma, gamma})[0];
    y_plain = a * y_plain + (1.0 - a) * gamma;
    y_comp = a * y_comp + (1.0 - a) * cmd;
  }
  const double next = slope * 400 * h;  // value of the ramp when the last hold ends
  const double lag_plain = (next - y_plain) / slope;
  const double lag_comp = (next - y_comp) / slope;
  EXPECT_NEAR(lag_plain, tau, h);
  // tau / N = 0.333 s, less the low-pass part's half-sample advance (N - 1) h / 2 = 0.0125 s.
  EXPECT_NEAR(lag_comp, tau / dp.lead_ratio, h);
  EXPECT_LT(lag_comp, 0.75 * lag_plain);
}

TEST(DelayCompensator, DisabledPassesThroughAndStartsWithoutKick) {
  usvsim::DelayCompensatorParams off;
  off.enabled = false;
  usvsim::DelayCompensator pass(off, 0.05);
  const std::array<double, 3> g = {10.0, -4.0, 2.0};
  EXPECT_EQ(pass.compensate(g), g);

  usvsim::DelayCompensatorParams on;
  on.enabled = true;
  usvsim::DelayCompensator dc(on, 0.05);
  EXPECT_EQ(dc.compensate(g), g);  // first call: the filter starts at the input
  const auto up = dc.compensate({20.0, -4.0, 2.0});
  EXPECT_GT(up[0], 20.0);               // a rising command leads
  EXPECT_LE(up[0], 10.0 + 1.5 * 10.0);  // by at most N times the step
  dc.reset();
  EXPECT_EQ(dc.compensate(g), g);
}

TEST(Allocator, MixesThenCompensatesAndChecksParameters) {
  usvsim::DelayCompensatorParams off;
  usvsim::Allocator alloc(v2500(), off, 0.05);
  const auto t = alloc.allocate(50.0, 5.0, 10.0);
  EXPECT_EQ(t, usvsim::mix(v2500(), 50.0, 5.0, 10.0));
  EXPECT_EQ(alloc.mixed(), t);

  usvsim::Allocator exact(usvsim::MixerKind::Exact, {}, v2500_exact(2.0 * kDeg), off, 0.05);
  EXPECT_EQ(exact.allocate(50.0, 5.0, 10.0),
            usvsim::allocate_exact(v2500_exact(2.0 * kDeg), 50.0, 5.0, 10.0));

  auto bad = v2500();
  bad.y_st = 0.0;
  EXPECT_THROW(usvsim::Allocator(bad, off, 0.05), std::invalid_argument);
  bad = v2500();
  bad.alpha = 2.0;
  EXPECT_THROW(usvsim::Allocator(bad, off, 0.05), std::invalid_argument);
  usvsim::DelayCompensatorParams neg;
  neg.tau_d = {0.5, -0.1, 0.25};
  EXPECT_THROW(usvsim::Allocator(v2500(), neg, 0.05), std::invalid_argument);
  usvsim::DelayCompensatorParams low;
  low.lead_ratio = 0.5;
  EXPECT_THROW(usvsim::Allocator(v2500(), low, 0.05), std::invalid_argument);
  EXPECT_THROW(usvsim::Allocator(v2500(), off, 0.0), std::invalid_argument);
  auto e = v2500_exact(0.0);
  e.thrusters[2].max = 0.0;
  EXPECT_THROW(usvsim::Allocator(usvsim::MixerKind::Exact, {}, e, off, 0.05),
               std::invalid_argument);
}

}  // namespace
