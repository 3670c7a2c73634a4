// Unit tests of the controller building blocks (controllers/blocks): fhan in both forms,
// tracking differentiator, fal, the nonlinear ESOs, NLSEF, angle helpers, the lateral
// force projection, the config reader and the force limits.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "support/v2500_like_constants.hpp"
#include "usvsim/blocks/blocks.hpp"

namespace ub = usvsim::blocks;

namespace {

// ---------------------------------------------------------------------------------------
// fhan

TEST(Fhan, PiecewiseAndBranchFreeFormsAgree) {
  // Grid over both linear zones, both saturated zones and their borders, for small and
  // large r and h. Both forms compute the same continuous function with different
  // roundings; 1e-12 is ~1e4 ulp of the largest |fhan| = r = 20.
  double worst = 0.0;
  for (double r : {0.1, 1.0, 20.0}) {
    for (double h : {0.01, 0.05, 0.5}) {
      for (int i = -120; i <= 120; ++i) {
        for (int j = -120; j <= 120; ++j) {
          const double x1 = 0.0173 * i;
          const double x2 = 0.0191 * j;
          const double a = ub::fhan_piecewise(x1, x2, r, h);
          const double b = ub::fhan_branchfree(x1, x2, r, h);
          worst = std::max(worst, std::abs(a - b));
        }
      }
      // Exactly on the zone borders |y| = d0 and |a| = d, where the branch-free sign
      // indicators take the value 1/2.
      const double d0 = r * h * h;
      for (double x2 : {-1.0, 0.0, 0.3}) {
        for (double s : {-1.0, 1.0}) {
          const double x1 = s * d0 - h * x2;
          worst = std::max(worst, std::abs(ub::fhan_piecewise(x1, x2, r, h) -
                                           ub::fhan_branchfree(x1, x2, r, h)));
        }
      }
    }
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(Fhan, BoundedOddAndZeroAtOrigin) {
  const double r = 3.0;
  const double h = 0.05;
  EXPECT_EQ(ub::fhan(0.0, 0.0, r, h), 0.0);
  for (double x1 : {-5.0, -0.01, 0.002, 0.7, 40.0}) {
    for (double x2 : {-3.0, -0.1, 0.0, 0.05, 2.0}) {
      const double f = ub::fhan(x1, x2, r, h);
      EXPECT_LE(std::abs(f), r + 1e-15);
      EXPECT_NEAR(ub::fhan(-x1, -x2, r, h), -f, 1e-14);
    }
  }
  // Far from the target the synthesis saturates at -r sign(x1).
  EXPECT_DOUBLE_EQ(ub::fhan(100.0, 0.0, r, h), -r);
  EXPECT_DOUBLE_EQ(ub::fhan(-100.0, 0.0, r, h), r);
}

// ---------------------------------------------------------------------------------------
// Tracking differentiator

TEST(TrackingDifferentiator, StepReachesSetpointTimeOptimallyWithoutOvershoot) {
  for (double r : {0.3, 2.0, 10.0}) {
    for (double h : {0.01, 0.05}) {
      for (double step : {1.0, -3.0, 0.2, 7.5}) {
        ub::TrackingDifferentiator td(r, h, h);  // r0 = r, h0 = h
        td.reset(0.0, 0.0);
        double overshoot = 0.0;
        int reached = -1;
        for (int k = 1; k < 100000 && reached < 0; ++k) {
          td.update(step);
          overshoot = std::max(overshoot, (td.v1() - step) * ub::sign(step));
          if (std::abs(td.v1() - step) <= 1e-12 * std::abs(step) && std::abs(td.v2()) <= 1e-9) {
            reached = k;
          }
        }
        ASSERT_GT(reached, 0) << "r=" << r << " h=" << h << " step=" << step;
        // Continuous time-optimal (bang-bang) time 2 sqrt(|step| / r); the discrete profile
        // needs at most ~2.2 more samples for its deadbeat finish (scan of 54000 cases),
        // so 3 samples of slack.
        const double t_opt = 2.0 * std::sqrt(std::abs(step) / r);
        EXPECT_LE(reached * h, t_opt + 3.0 * h) << "r=" << r << " h=" << h << " step=" << step;
        EXPECT_GE(reached * h, t_opt - h);
        // No overshoot: the only excursion past the setpoint is the one sample of fhan's
        // two-step deadbeat finish (x1 -> x1 + h x2 -> 0), bounded by r h^2 / 8 (the
        // supremum found over 54000 cases; it vanishes as h -> 0). A wrong sign or a
        // mismatched r0/h0 gives a genuine overshoot of order r h^2 or larger.
        EXPECT_LE(overshoot, 0.125 * r * h * h * (1.0 + 1e-9)) << r << " " << h << " " << step;
        // After reaching, it stays.
        for (int k = 0; k < 50; ++k) td.update(step);
        EXPECT_NEAR(td.v1(), step, 1e-12 * std::abs(step));
      }
    }
  }
}

TEST(TrackingDifferentiator, FollowsRampWithExactRate) {
  // In fhan's linear zone the TD is type 2: for v = k t it settles at v2 = k exactly; at
  // equilibrium fhan(v1 - v, k) = 0 needs v1 - v = -2 h k before the update, so after the
  // update with v(t) the state is v1 = v(t) - h k.
  const double h = 0.02;
  const double k = 0.7;
  ub::TrackingDifferentiator td(50.0, h, h);
  td.reset(0.0, 0.0);
  double t = 0.0;
  for (int i = 0; i < 500; ++i) {
    t += h;
    td.update(k * t);
  }
  EXPECT_NEAR(td.v2(), k, 1e-9);
  EXPECT_NEAR(td.v1(), k * t - h * k, 1e-9);
}

// ---------------------------------------------------------------------------------------
// fal

TEST(Fal, ContinuousAtDeltaOddAndMonotonic) {
  for (double alpha : {0.25, 0.5, 0.75, 1.0}) {
    for (double delta : {0.01, 0.1, 1.0, 3.0}) {
      for (double s : {-1.0, 1.0}) {
        const double e = s * delta;
        const double inside = ub::fal(e, alpha, delta);
        const double outside = ub::fal(std::nextafter(e, 2.0 * e), alpha, delta);
        // Both branches meet at sign(e) delta^alpha.
        EXPECT_NEAR(inside, s * std::pow(delta, alpha), 1e-14);
        EXPECT_NEAR(outside, inside, 1e-12);
        // Approaching from inside with a small step: the jump is bounded by the slope.
        const double eps = 1e-9 * delta;
        EXPECT_NEAR(ub::fal(e - s * eps, alpha, delta), inside,
                    2.0 * eps * std::pow(delta, alpha - 1.0));
      }
      double last = -1e300;
      for (int i = -400; i <= 400; ++i) {
        const double e = 0.01 * i * delta;
        const double f = ub::fal(e, alpha, delta);
        EXPECT_GE(f, last);
        EXPECT_NEAR(ub::fal(-e, alpha, delta), -f, 1e-15);
        last = f;
      }
    }
  }
  // Linear zone slope delta^(alpha - 1) (Han 2009; the paper's exponent alpha - 1 in the
  // denominator is a typo that breaks continuity).
  EXPECT_NEAR(ub::fal(0.001, 0.5, 0.01), 0.001 / std::sqrt(0.01), 1e-15);
}

// ---------------------------------------------------------------------------------------
// ESO on a simulated double integrator y'' = d(t) + b u

struct EsoRun {
  double settle_2pct = -1.0;  // first time after which |z3 - d| < 2% |d| held to the end
  double amp_ratio = 0.0;     // fitted amplitude of z3 / amplitude of d
  double lag = 0.0;           // s, fitted delay of z3 behind d
};

// Closed loop u = (-kp z1 - kd z2 - z3) / b0 with b0 = b (ADRC); the plant is integrated
// exactly over 10 sub-steps per controller period with the control held (zero-order hold).
EsoRun simulate_eso(double wo, double h, double delta, double amp, double omega, double t_end) {
  const double b = 2.0;
  ub::ExtendedStateObserver eso(ub::EsoParams::from_bandwidth(wo, b, delta, h));
  eso.reset(0.0, 0.0, 0.0);
  double x1 = 1.0;  // start off target: the loop must also move the plant
  double x2 = 0.0;
  double u = 0.0;
  EsoRun res;
  double s11 = 0, s12 = 0, s22 = 0, sy1 = 0, sy2 = 0;
  const int n = static_cast<int>(std::lround(t_end / h));
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    eso.update(x1, u);
    const double d_now = omega > 0.0 ? amp * std::sin(omega * t) : amp;
    if (omega == 0.0) {
      const bool in = std::abs(eso.z3() - amp) < 0.02 * std::abs(amp);
      if (!in) {
        res.settle_2pct = -1.0;
      } else if (res.settle_2pct < 0.0) {
        res.settle_2pct = t;
      }
    } else if (t > t_end / 2.0) {
      const double sn = std::sin(omega * t);
      const double cs = std::cos(omega * t);
      s11 += sn * sn;
      s12 += sn * cs;
      s22 += cs * cs;
      sy1 += eso.z3() * sn;
      sy2 += eso.z3() * cs;
    }
    (void)d_now;
    u = (-1.0 * eso.z1() - 2.0 * eso.z2() - eso.z3()) / b;
    const int sub = 10;
    const double hs = h / sub;
    for (int j = 0; j < sub; ++j) {
      const double tj = t + (j + 0.5) * hs;
      const double dj = omega > 0.0 ? amp * std::sin(omega * tj) : amp;
      const double a = dj + b * u;
      x1 += hs * x2 + 0.5 * hs * hs * a;
      x2 += hs * a;
    }
  }
  if (omega > 0.0) {
    const double det = s11 * s22 - s12 * s12;
    const double a_sin = (sy1 * s22 - sy2 * s12) / det;
    const double a_cos = (s11 * sy2 - s12 * sy1) / det;
    res.amp_ratio = std::hypot(a_sin, a_cos) / amp;
    res.lag = -std::atan2(a_cos, a_sin) / omega;  // z3 = A' sin(omega (t - lag))
  }
  return res;
}

TEST(ExtendedStateObserver, EstimatesConstantDisturbanceWithin2Percent) {
  // wo = 10 rad/s, h = 0.01 s: measured settling into the 2 % band at 1.9 s; the linear
  // ESO with three poles at -wo needs ~(3 + ln 50)/wo ~ 0.7 s, fal's lower gain outside
  // the linear zone slows the start. Stated time: 2.5 s.
  const EsoRun fast = simulate_eso(10.0, 0.01, 0.05, 0.5, 0.0, 20.0);
  ASSERT_GE(fast.settle_2pct, 0.0);
  EXPECT_LE(fast.settle_2pct, 2.5);
  // Heading-like setting of the adrc plugin: wo = 3 rad/s, period 0.05 s. Measured 3.3 s;
  // stated time 4.5 s.
  const EsoRun slow = simulate_eso(3.0, 0.05, 0.05, -0.8, 0.0, 30.0);
  ASSERT_GE(slow.settle_2pct, 0.0);
  EXPECT_LE(slow.settle_2pct, 4.5);
}

TEST(ExtendedStateObserver, TracksSinusoidalDisturbanceWithBoundedLag) {
  // For a linear ESO with all poles at -wo, z3 / x3 = wo^3 / (s + wo)^3: at omega = 1 rad/s
  // and wo = 10 rad/s, amplitude 0.985 and delay 3 atan(omega / wo) / omega = 0.299 s.
  // The errors stay mostly inside fal's linear zone, so the nonlinear ESO must match within
  // 5 % in amplitude and 10 % in delay (measured 0.986 and 0.297 s).
  const double wo = 10.0;
  const double omega = 1.0;
  const EsoRun r = simulate_eso(wo, 0.01, 0.05, 0.5, omega, 30.0);
  const std::complex<double> g = std::pow(wo / std::complex<double>(wo, omega), 3);
  const double amp_lin = std::abs(g);
  const double lag_lin = -std::arg(g) / omega;
  EXPECT_NEAR(r.amp_ratio, amp_lin, 0.05);
  EXPECT_NEAR(r.lag, lag_lin, 0.1 * lag_lin);
  EXPECT_GT(r.lag, 0.0);
}

TEST(ExtendedStateObserver2, EstimatesConstantDisturbanceOfFirstOrderPlant) {
  // y' = d + b u, u = (kp (0 - z1) - z2) / b: z2 -> d. Poles at -wo = -4 rad/s, h = 0.05.
  const double b = 0.005;
  const double d = -0.2;
  const double h = 0.05;
  ub::ExtendedStateObserver2 eso(ub::Eso2Params::from_bandwidth(4.0, b, 0.05, h));
  eso.reset(1.0, 0.0);
  double y = 1.0;
  double u = 0.0;
  for (int k = 0; k < 400; ++k) {  // 20 s
    eso.update(y, u);
    u = (1.0 * (0.0 - eso.z1()) - eso.z2()) / b;
    y += h * (d + b * u);
  }
  EXPECT_NEAR(eso.z2(), d, 0.02 * std::abs(d));
  EXPECT_NEAR(y, 0.0, 1e-3);
}

// ---------------------------------------------------------------------------------------
// NLSEF

TEST(Nlsef, SignSaturationAndLinearZone) {
  const ub::Nlsef law(1.2, 0.4, 1.5);  // c, r1, h1
  EXPECT_EQ(law(0.0, 0.0), 0.0);
  // Reference ahead of the estimate -> positive demand; behind -> negative.
  EXPECT_GT(law(0.1, 0.0), 0.0);
  EXPECT_LT(law(-0.1, 0.0), 0.0);
  EXPECT_GT(law(0.0, 0.05), 0.0);  // reference moving away faster -> accelerate
  // Saturation at r1 far away.
  EXPECT_DOUBLE_EQ(law(50.0, 0.0), 0.4);
  EXPECT_DOUBLE_EQ(law(-50.0, 0.0), -0.4);
  for (double e1 : {-3.0, -0.2, 0.5, 9.0}) {
    for (double e2 : {-1.0, 0.0, 0.4}) EXPECT_LE(std::abs(law(e1, e2)), 0.4 + 1e-15);
  }
  // Small errors: u0 = e1 / h1^2 + 2 c e2 / h1 (a PD loop, natural frequency 1/h1, damping c).
  const double e1 = 0.01;
  const double e2 = -0.004;
  EXPECT_NEAR(law(e1, e2), e1 / (1.5 * 1.5) + 2.0 * 1.2 * e2 / 1.5, 1e-15);
}

// ---------------------------------------------------------------------------------------
// Angles and projection

TEST(Angles, WrapAndUnwrap) {
  EXPECT_NEAR(ub::wrap_angle(3.0 * ub::kPi), ub::kPi, 1e-12);
  EXPECT_NEAR(ub::wrap_angle(-ub::kPi), ub::kPi, 1e-12);  // (-pi, pi]
  EXPECT_NEAR(ub::wrap_angle(-3.5), -3.5 + ub::kTwoPi, 1e-12);
  EXPECT_NEAR(ub::wrap_angle(0.3 + 10.0 * ub::kTwoPi), 0.3, 1e-11);
  ub::AngleUnwrapper un;
  double truth = 2.5;
  un.update(ub::wrap_angle(truth));
  for (int i = 0; i < 1000; ++i) {  // three and a bit turns clockwise
    truth += 0.02;
    EXPECT_NEAR(un.update(ub::wrap_angle(truth)), truth, 1e-9);
  }
}

TEST(Projection, LateralForceIntoBody) {
  // Path to the north, vessel heading north: all of it is sway.
  auto f = ub::project_lateral_force(10.0, 0.0, 0.0);
  EXPECT_NEAR(f.fx, 0.0, 1e-12);
  EXPECT_NEAR(f.fy, 10.0, 1e-12);
  // Path north, vessel heading east: the path's starboard normal (east) is the bow.
  f = ub::project_lateral_force(10.0, 0.5 * ub::kPi, 0.0);
  EXPECT_NEAR(f.fx, 10.0, 1e-12);
  EXPECT_NEAR(f.fy, 0.0, 1e-12);
  // Vessel heading against the path: the path's starboard is the vessel's port.
  f = ub::project_lateral_force(10.0, ub::kPi, 0.0);
  EXPECT_NEAR(f.fy, -10.0, 1e-12);
  // 30 deg off a path heading 100 deg.
  const double chi = 100.0 * ub::kPi / 180.0;
  f = ub::project_lateral_force(4.0, chi + ub::kPi / 6.0, chi);
  EXPECT_NEAR(f.fy, 4.0 * std::cos(ub::kPi / 6.0), 1e-12);
  EXPECT_NEAR(f.fx, 2.0, 1e-12);
}

// ---------------------------------------------------------------------------------------
// Config reader

TEST(Config, FlowStyle) {
  auto cfg = ub::Config::parse("{heading: {b0: 0.01, r1: 2.0}, surge: {kp: 300}, gain: -1e-3}");
  EXPECT_EQ(cfg.entries().size(), 4u);
  EXPECT_DOUBLE_EQ(cfg.number("heading.b0", 0.0), 0.01);
  EXPECT_DOUBLE_EQ(cfg.number("heading.r1", 0.0), 2.0);
  EXPECT_DOUBLE_EQ(cfg.number("surge.kp", 0.0), 300.0);
  EXPECT_DOUBLE_EQ(cfg.number("gain", 0.0), -1e-3);
  EXPECT_DOUBLE_EQ(cfg.number("lateral.kp", 7.0), 7.0);  // absent -> default
  EXPECT_NO_THROW(cfg.finish());
}

TEST(Config, BlockStyleWithCommentsAndMixedFlow) {
  const char* text =
      "---\n"
      "# gains\n"
      "heading:\n"
      "  b0: 0.01   # 1/(kg m^2)\n"
      "  r1: +2\n"
      "\n"
      "surge: {kp: 300, enabled: false}\n"
      "lateral:\n"
      "    c: 1.5\n"
      "top: 4\n";
  auto cfg = ub::Config::parse(text);
  EXPECT_DOUBLE_EQ(cfg.number("heading.b0", 0.0), 0.01);
  EXPECT_DOUBLE_EQ(cfg.number("heading.r1", 0.0), 2.0);
  EXPECT_DOUBLE_EQ(cfg.number("surge.kp", 0.0), 300.0);
  EXPECT_FALSE(cfg.flag("surge.enabled", true));
  EXPECT_DOUBLE_EQ(cfg.number("lateral.c", 0.0), 1.5);
  EXPECT_DOUBLE_EQ(cfg.number("top", 0.0), 4.0);
  EXPECT_NO_THROW(cfg.finish());
}

TEST(Config, EmptyTexts) {
  for (const char* t : {"", "{}", "  \n", "# nothing\n", "--- {}\n"}) {
    auto cfg = ub::Config::parse(t);
    EXPECT_TRUE(cfg.entries().empty()) << t;
    EXPECT_NO_THROW(cfg.finish());
  }
}

TEST(Config, MultiLineFlow) {
  auto cfg = ub::Config::parse("{heading: {b0: 0.01,\n   r1: 2},\n surge: {kp: 3},}\n");
  EXPECT_DOUBLE_EQ(cfg.number("heading.r1", 0.0), 2.0);
  EXPECT_DOUBLE_EQ(cfg.number("surge.kp", 0.0), 3.0);
  EXPECT_DOUBLE_EQ(cfg.number("heading.b0", 0.0), 0.01);
}

std::string parse_error(const std::string& text) {
  try {
    ub::Config::parse(text);
  } catch (const ub::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, SyntaxErrorsNameLineAndColumn) {
  EXPECT_NE(parse_error("{heading: {b0: abc}}")
                .find("value 'abc' of key 'heading.b0' is not a "
                      "number"),
            std::string::npos);
  EXPECT_NE(parse_error("{a: {b: {c: 1}}}").find("nest at most one level"), std::string::npos);
  EXPECT_NE(parse_error("a:\n  b:\n    c: 1\n").find("nest at most one level"), std::string::npos);
  EXPECT_NE(parse_error("{a: 1, a: 2}").find("duplicate key 'a'"), std::string::npos);
  EXPECT_NE(parse_error("{a: [1, 2]}").find("sequences are not supported"), std::string::npos);
  EXPECT_NE(parse_error("{a: .inf}").find("not a number"), std::string::npos);
  EXPECT_NE(parse_error("{a: nan}").find("not a number"), std::string::npos);
  EXPECT_NE(parse_error("{a: 1").find("missing '}'"), std::string::npos);
  EXPECT_NE(parse_error("heading:\n").find("key 'heading' has no value"), std::string::npos);
  const std::string e = parse_error("surge:\n  kp: 1\n  ki: x\n");
  EXPECT_NE(e.find("line 3, column 7"), std::string::npos) << e;
}

TEST(Config, UnknownKeyNamesKeyAndValidKeys) {
  auto cfg = ub::Config::parse("{heading: {b0: 1, bogus: 2}, surgee: {kp: 3}}");
  cfg.number("heading.b0", 0.0);
  cfg.number("heading.r1", 0.0);
  cfg.number("surge.kp", 0.0);
  try {
    cfg.finish();
    FAIL() << "finish() accepted unknown keys";
  } catch (const ub::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown key 'heading.bogus'"), std::string::npos) << m;
    EXPECT_NE(m.find("valid keys of 'heading': b0, r1"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown key 'surgee.kp'"), std::string::npos) << m;
    EXPECT_NE(m.find("valid sections: heading, surge"), std::string::npos) << m;
  }
}

TEST(Config, RangeChecked) {
  auto cfg = ub::Config::parse("{heading: {b0: -1}}");
  try {
    cfg.number("heading.b0", 1.0, ub::Bounds::positive());
    FAIL();
  } catch (const ub::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'heading.b0' must be > 0"), std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------------------------------
// Force limits

TEST(ForceLimits, FromV2500LikeConstants) {
  usvsim_vessel_constants v = usvsim_test::v2500_like_constants();
  const auto l = ub::force_limits(v);
  const double ca = std::cos(v.alpha_stern);
  EXPECT_NEAR(l.fx_max, 200.0 * ca, 1e-12);
  EXPECT_NEAR(l.fx_min, -120.0 * ca, 1e-12);
  EXPECT_NEAR(l.mz_max, 0.30 * ca * 160.0, 1e-12);
  EXPECT_EQ(l.fy_max, 25.0);
  EXPECT_EQ(l.fy_min, -25.0);
  v.n_thrusters = 1;
  EXPECT_THROW(ub::force_limits(v), ub::InputError);
}

}  // namespace

// ABI 1.1 helpers: a 1.0 host's shorter structs are accepted and report no 1.1 fields; a
// 1.1 host's realised forces and added masses are seen.
namespace {
usvsim_controller_input abi_input() {
  usvsim_controller_input in{};
  in.struct_size = sizeof(in);
  in.period = 0.05;
  in.vessel.struct_size = sizeof(in.vessel);
  return in;
}
}  // namespace

TEST(PluginAbi, OlderHostStructsAreAcceptedWithout11Fields) {
  namespace ub = usvsim::blocks;
  auto in = abi_input();
  in.input_flags = USVSIM_IN_REALISED;  // garbage beyond a 1.0 host's size must be ignored
  in.vessel.added_mass_surge = in.vessel.added_mass_sway = in.vessel.added_inertia_yaw = 10.0;
  in.struct_size = static_cast<uint32_t>(ub::kInputSize_1_0);
  in.vessel.struct_size = static_cast<uint32_t>(ub::kVesselSize_1_0);
  EXPECT_NO_THROW(ub::check_input(in));
  EXPECT_FALSE(ub::has_realised_forces(in));
  EXPECT_FALSE(ub::added_mass(in.vessel).known);
  in.struct_size = static_cast<uint32_t>(ub::kInputSize_1_0 - 8);
  EXPECT_THROW(ub::check_input(in), ub::InputError);
}

TEST(PluginAbi, NewHostFieldsAreSeen) {
  namespace ub = usvsim::blocks;
  auto in = abi_input();
  EXPECT_FALSE(ub::has_realised_forces(in));  // flag not set
  in.input_flags = USVSIM_IN_REALISED;
  EXPECT_TRUE(ub::has_realised_forces(in));
  in.vessel.added_mass_surge = 24.4;
  in.vessel.added_mass_sway = 110.6;
  EXPECT_FALSE(ub::added_mass(in.vessel).known);  // a zero entry: not given
  in.vessel.added_inertia_yaw = 49.9;
  const auto a = ub::added_mass(in.vessel);
  EXPECT_TRUE(a.known);
  EXPECT_EQ(a.sway, 110.6);
  EXPECT_EQ(a.yaw, 49.9);
}
