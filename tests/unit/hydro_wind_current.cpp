// Current and wind models (hydro/include/usvsim/hydro/current.hpp, wind.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/wave_specs.hpp"
#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/rng.hpp"
#include "usvsim/hydro/wind.hpp"

namespace {

using namespace usvsim::hydro;

using usvsim_test::error_of;

// ---- current -------------------------------------------------------------------------------

TEST(Current, FromNorthFlowsSouthFromEastFlowsWest) {
  CurrentSpec spec;
  spec.speed = 0.5;
  spec.from_deg = 0.0;
  const Eigen::Vector3d v = CurrentModel(spec).velocity_N();
  EXPECT_NEAR(v.x(), -0.5, 1e-15);
  EXPECT_NEAR(v.y(), 0.0, 1e-15);
  EXPECT_EQ(v.z(), 0.0);
  spec.from_deg = 90.0;
  const Eigen::Vector3d w = CurrentModel(spec).velocity_N(3.0);
  EXPECT_NEAR(w.x(), 0.0, 1e-15);
  EXPECT_NEAR(w.y(), -0.5, 1e-15);
  spec.from_deg = 225.0;  // from south-west: flows north-east
  const Eigen::Vector3d u = CurrentModel(spec).velocity_N();
  EXPECT_NEAR(u.x(), 0.5 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(u.y(), 0.5 / std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(CurrentModel().velocity_N().isZero());
}

TEST(Current, DepthProfiles) {
  CurrentSpec spec;
  spec.speed = 1.0;
  spec.from_deg = 180.0;  // flows north, +x
  spec.reference_depth = 8.0;
  EXPECT_NEAR(CurrentModel(spec).velocity_N(100.0).x(), 1.0, 1e-15);  // uniform
  spec.profile = CurrentSpec::Profile::Linear;
  const CurrentModel lin(spec);
  EXPECT_NEAR(lin.velocity_N(0.0).x(), 1.0, 1e-15);
  EXPECT_NEAR(lin.velocity_N(-0.5).x(), 1.0, 1e-15);  // in a crest: surface value
  EXPECT_NEAR(lin.velocity_N(4.0).x(), 0.5, 1e-15);
  EXPECT_EQ(lin.velocity_N(9.0).x(), 0.0);
  spec.profile = CurrentSpec::Profile::PowerLaw;
  const CurrentModel pow7(spec);
  EXPECT_NEAR(pow7.velocity_N(4.0).x(), std::pow(0.5, 1.0 / 7.0), 1e-15);
  EXPECT_NEAR(pow7.velocity_N(0.0).x(), 1.0, 1e-15);
  EXPECT_EQ(pow7.velocity_N(8.0).x(), 0.0);
  // Monotone decrease with depth.
  double prev = 2.0;
  for (double d = 0.0; d < 8.0; d += 0.25) {
    const double u = pow7.velocity_N(d).x();
    EXPECT_LT(u, prev);
    prev = u;
  }
}

TEST(Current, BadInputNamesTheField) {
  CurrentSpec s;
  s.speed = -0.1;
  EXPECT_NE(error_of([&] { CurrentModel m(s); }).find("CurrentSpec.speed"), std::string::npos);
  s = CurrentSpec{};
  s.from_deg = 360.0;
  EXPECT_NE(error_of([&] { CurrentModel m(s); }).find("CurrentSpec.from_deg"), std::string::npos);
  s.from_deg = -1.0;
  EXPECT_THROW(CurrentModel{s}, std::invalid_argument);
  s = CurrentSpec{};
  s.reference_depth = 0.0;
  EXPECT_NE(error_of([&] { CurrentModel m(s); }).find("CurrentSpec.reference_depth"),
            std::string::npos);
  s = CurrentSpec{};
  s.exponent = std::nan("");
  EXPECT_NE(error_of([&] { CurrentModel m(s); }).find("CurrentSpec.exponent"), std::string::npos);
}

// ---- wind: mean and gusts ------------------------------------------------------------------

TEST(Wind, MeanVelocityIsWhereTheAirGoes) {
  WindSpec spec;
  spec.speed = 8.0;
  spec.from_deg = 0.0;
  WindModel north(spec, 1);
  EXPECT_NEAR(north.velocity_N().x(), -8.0, 1e-14);
  EXPECT_NEAR(north.velocity_N().y(), 0.0, 1e-14);
  spec.from_deg = 270.0;  // from the west: blows east
  WindModel west(spec, 1);
  EXPECT_NEAR(west.velocity_N().x(), 0.0, 1e-14);
  EXPECT_NEAR(west.velocity_N().y(), 8.0, 1e-14);
  west.step(0.1);
  EXPECT_NEAR(west.velocity_N().y(), 8.0, 1e-14);  // gust_sigma = 0: no gusts
  EXPECT_TRUE(WindModel().velocity_N().isZero());
}

// Stationary std and autocorrelation exp(-lag/tau) of the Gauss–Markov gust process.
struct GustStats {
  double mean, std, r1, r_tau;
};

GustStats gust_stats(double sigma, double tau, double dt, int n, uint64_t seed) {
  WindSpec spec;
  spec.speed = 20.0;  // far from the max(0, .) clamp: P(b < -20) at sigma 2 is ~1e-23
  spec.gust_sigma = sigma;
  spec.gust_tau = tau;
  WindModel w(spec, seed);
  std::vector<double> b(static_cast<size_t>(n));
  for (auto& x : b) {
    x = w.gust();
    w.step(dt);
  }
  double m = 0.0;
  for (double x : b) m += x;
  m /= n;
  auto cov = [&](size_t lag) {
    double s = 0.0;
    for (size_t i = 0; i + lag < b.size(); ++i) s += (b[i] - m) * (b[i + lag] - m);
    return s / static_cast<double>(b.size() - lag);
  };
  const double c0 = cov(0);
  const size_t lag_tau = static_cast<size_t>(std::lround(tau / dt));
  return {m, std::sqrt(c0), cov(1) / c0, cov(lag_tau) / c0};
}

TEST(Wind, GaussMarkovGustsHaveTheStatedStdAndCorrelation) {
  // 200000 steps of 0.5 s = 10^4 correlation times. Standard errors: std ~ sigma/sqrt(2 N_eff)
  // with N_eff = T/(2 tau) = 5000 -> 1 %; autocorrelation at lag tau ~ 0.015. Tolerances 4-5 se.
  const GustStats g = gust_stats(2.0, 10.0, 0.5, 200000, stream_seed(3, "gusts"));
  EXPECT_NEAR(g.mean, 0.0, 0.15);
  EXPECT_NEAR(g.std, 2.0, 0.1);
  EXPECT_NEAR(g.r1, std::exp(-0.05), 0.01);
  EXPECT_NEAR(g.r_tau, std::exp(-1.0), 0.07);
  // The exact discretisation gives the same statistics at a coarse step (dt = tau/2).
  const GustStats c = gust_stats(2.0, 10.0, 5.0, 40000, stream_seed(4, "gusts"));
  EXPECT_NEAR(c.std, 2.0, 0.1);
  EXPECT_NEAR(c.r1, std::exp(-0.5), 0.03);
}

TEST(Wind, GustsAreSeededAndAlongTheMeanDirection) {
  WindSpec spec;
  spec.speed = 10.0;
  spec.from_deg = 45.0;
  spec.gust_sigma = 1.5;
  WindModel a(spec, 11), b(spec, 11), c(spec, 12);
  bool any_diff = false;
  for (int i = 0; i < 100; ++i) {
    a.step(0.01);
    b.step(0.01);
    c.step(0.01);
    ASSERT_EQ(a.velocity_N(), b.velocity_N());
    any_diff = any_diff || (a.gust() != c.gust());
    const Eigen::Vector3d v = a.velocity_N();
    EXPECT_NEAR(v.x(), v.y(), 1e-12);  // still from 045: along (-1, -1)/sqrt 2
    EXPECT_LT(v.x(), 0.0);
    EXPECT_NEAR(v.norm(), a.speed(), 1e-12);
  }
  EXPECT_TRUE(any_diff);
}

TEST(Wind, BadInputNamesTheField) {
  WindSpec s;
  s.gust_tau = 0.0;
  EXPECT_NE(error_of([&] { WindModel w(s, 0); }).find("WindSpec.gust_tau"), std::string::npos);
  s = WindSpec{};
  s.from_deg = 400.0;
  EXPECT_NE(error_of([&] { WindModel w(s, 0); }).find("WindSpec.from_deg"), std::string::npos);
  s = WindSpec{};
  s.gust_sigma = -1.0;
  EXPECT_NE(error_of([&] { WindModel w(s, 0); }).find("WindSpec.gust_sigma"), std::string::npos);
  s = WindSpec{};
  s.speed = std::nan("");
  EXPECT_NE(error_of([&] { WindModel w(s, 0); }).find("WindSpec.speed"), std::string::npos);
  WindModel ok(WindSpec{}, 0);
  EXPECT_THROW(ok.step(0.0), std::invalid_argument);
  WindageParams p;
  p.lateral_area = -2.0;
  EXPECT_NE(error_of([&] { validate(p); }).find("WindageParams.lateral_area"), std::string::npos);
}

// ---- wind force on a vessel -----------------------------------------------------------------

WindageParams small_usv() {
  WindageParams p;
  p.frontal_area = 0.4;
  p.lateral_area = 1.0;
  p.length_oa = 2.5;
  p.cx = 0.7;
  p.cy = 0.8;
  p.cn = 0.1;
  p.z_centroid_B = -0.3;  // 0.3 m above the reference point
  return p;
}

// The vessel heads north at rest (R_NB = I, v_NB = 0), so v_rel_air_B is the wind velocity.
Eigen::Vector3d rel_air_at_rest(double speed, double from_deg) {
  WindSpec spec;
  spec.speed = speed;
  spec.from_deg = from_deg;
  return WindModel(spec, 0).velocity_N();
}

TEST(WindForce, HeadWindPushesAftAndPitchesBowUp) {
  const WindageParams p = small_usv();
  const double rho = 1.225, U = 10.0;
  const auto tau = wind_wrench_B(p, rho, rel_air_at_rest(U, 0.0));  // from the bow
  const double q = 0.5 * rho * U * U;
  EXPECT_NEAR(tau(0), -q * p.cx * p.frontal_area, 1e-12);  // X < 0: aft
  EXPECT_NEAR(tau(1), 0.0, 1e-12);
  EXPECT_EQ(tau(2), 0.0);
  EXPECT_NEAR(tau(3), 0.0, 1e-12);
  EXPECT_GT(tau(4), 0.0);  // M > 0: bow up (force aft acting above the reference point)
  EXPECT_NEAR(tau(5), 0.0, 1e-10);
  // A following wind pushes forward; a vessel moving at the wind's speed feels none.
  EXPECT_GT(wind_wrench_B(p, rho, rel_air_at_rest(U, 180.0))(0), 0.0);
  EXPECT_TRUE(wind_wrench_B(p, rho, Eigen::Vector3d::Zero()).isZero());
}

TEST(WindForce, BeamWindPushesDownwindAndHeelsToLeeward) {
  const WindageParams p = small_usv();
  const double rho = 1.225, U = 10.0, q = 0.5 * rho * U * U;
  const auto from_port = wind_wrench_B(p, rho, rel_air_at_rest(U, 270.0));  // air moves +y
  EXPECT_NEAR(from_port(0), 0.0, 1e-12);
  EXPECT_NEAR(from_port(1), q * p.cy * p.lateral_area, 1e-12);  // Y > 0: to starboard
  EXPECT_GT(from_port(3), 0.0);  // K > 0: starboard side down (leeward)
  EXPECT_NEAR(from_port(5), 0.0, 1e-10);
  const auto from_stbd = wind_wrench_B(p, rho, rel_air_at_rest(U, 90.0));
  EXPECT_NEAR(from_stbd(1), -q * p.cy * p.lateral_area, 1e-12);  // to port, downwind
  EXPECT_LT(from_stbd(3), 0.0);
}

TEST(WindForce, YawMomentTurnsTheWindwardEndDownwind) {
  // Fossen's C_N = c_n sin(2 gamma), c_n > 0: for a bow-quartering wind the pressure centre is
  // forward of midship, so the bow is pushed downwind (the vessel turns away from the wind);
  // for a stern-quartering wind the stern is pushed downwind.
  const WindageParams p = small_usv();
  const double rho = 1.225, U = 10.0, q = 0.5 * rho * U * U;
  const auto port_bow = wind_wrench_B(p, rho, rel_air_at_rest(U, 315.0));    // from NW
  EXPECT_GT(port_bow(1), 0.0);                                               // pushed to starboard
  EXPECT_NEAR(port_bow(5), q * p.cn * p.lateral_area * p.length_oa, 1e-10);  // bow to starboard
  const auto stbd_bow = wind_wrench_B(p, rho, rel_air_at_rest(U, 45.0));     // from NE
  EXPECT_LT(stbd_bow(5), 0.0);                                               // bow to port
  const auto port_quarter = wind_wrench_B(p, rho, rel_air_at_rest(U, 225.0));  // from SW
  EXPECT_LT(port_quarter(5), 0.0);  // stern pushed to starboard = bow turns to port
  // Relative wind of a vessel moving through still air: same as a head wind.
  const auto moving = wind_wrench_B(p, rho, Eigen::Vector3d(-U, 0.0, 0.0));
  EXPECT_NEAR(moving(0), -q * p.cx * p.frontal_area, 1e-12);
  // Symmetry: mirrored wind gives mirrored sway force and yaw moment, same surge force.
  EXPECT_NEAR(port_bow(0), stbd_bow(0), 1e-12);
  EXPECT_NEAR(port_bow(1), -stbd_bow(1), 1e-12);
  EXPECT_NEAR(port_bow(5), -stbd_bow(5), 1e-10);
}

}  // namespace
