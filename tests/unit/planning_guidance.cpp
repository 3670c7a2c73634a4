// Guidance laws against analytic cases, with a kinematic vessel: the L1 distance rule and the
// intercept limit; l1: convergence from an offset with the damping ratio and period that the
// period/damping rule predicts, steady circle following at radius R, zero steady cross-track
// error in a beam current with heading - course = asin(Vc / U); pursuit: the documented
// offset in a beam current; corner slow-down; coming back after being thrown off near a fold
// of the route (the fold rule); no allocation per update.
#include "usvsim/guidance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include "support/alloc_counter.hpp"
#include "usvsim/hydro/units.hpp"

namespace {

using usvsim::GuidanceInput;
using usvsim::GuidanceLaw;
using usvsim::GuidanceLawKind;
using usvsim::GuidanceParams;
using usvsim::Path;
using usvsim::Pose2N;
using usvsim::wrap_pi;

using usvsim::hydro::kPi;
constexpr double kDt = 0.05;  // s, guidance and kinematics step (the paper's 20 Hz)

GuidanceParams law(GuidanceLawKind k, bool crab = true) {
  GuidanceParams p;
  p.law = k;
  p.crab_compensation = crab;
  return p;
}

// Kinematic vessel: surge speed u = u_ref through the water (instant), heading following
// psi_ref through a first-order response of time constant tau_psi with a yaw-rate limit,
// plus a uniform current (c_N, c_E) over ground. Forward Euler at kDt.
struct Sim {
  double x = 0, y = 0, psi = 0;
  double tau_psi = 2.0;  // s
  double r_max = 0.5;    // rad/s, yaw-rate limit
  double c_N = 0, c_E = 0;
  double u = 1.4;
  bool first = true;
  void step(const usvsim::GuidanceOutput& g) {
    u = g.u_ref;
    const double r = std::clamp(wrap_pi(g.psi_ref - psi) / tau_psi, -r_max, r_max);
    psi = wrap_pi(psi + kDt * r);
    x += kDt * (u * std::cos(psi) + c_N);
    y += kDt * (u * std::sin(psi) + c_E);
  }
  [[nodiscard]] GuidanceInput input() {
    const double dt = first ? 0.0 : kDt;
    first = false;
    return {x, y, psi, u * std::cos(psi) + c_N, u * std::sin(psi) + c_E, dt};
  }
  [[nodiscard]] double course() const {
    return std::atan2(u * std::sin(psi) + c_E, u * std::cos(psi) + c_N);
  }
};

Path north_line(double len) {
  Path p(Pose2N{0, 0, 0});
  p.line(len);
  return p;
}

TEST(Guidance, FactoryAndNames) {
  const Path p = north_line(10);
  EXPECT_EQ(usvsim::make_guidance(p, 1.4, law(GuidanceLawKind::l1))->kind(), GuidanceLawKind::l1);
  EXPECT_EQ(usvsim::make_guidance(p, 1.4, law(GuidanceLawKind::pursuit))->kind(),
            GuidanceLawKind::pursuit);
  EXPECT_EQ(usvsim::to_string(GuidanceLawKind::l1), "l1");
  EXPECT_EQ(usvsim::to_string(GuidanceLawKind::pursuit), "pursuit");
}

TEST(Guidance, DistanceRuleAndLateralAcceleration) {
  const GuidanceParams prm;  // period 20 s, damping 0.75, min 3 m
  // PX4: L1 = damping * period * V / pi.
  EXPECT_NEAR(usvsim::l1_distance(prm, 1.4), 0.75 * 20.0 * 1.4 / kPi, 1e-12);
  EXPECT_NEAR(usvsim::l1_distance(prm, 1.4), 6.6845, 1e-4);
  EXPECT_NEAR(usvsim::l1_distance(prm, 0.1), 3.0, 1e-12);  // floor
  EXPECT_NEAR(usvsim::l1_distance(prm, 0.0), 3.0, 1e-12);

  for (auto k : {GuidanceLawKind::l1, GuidanceLawKind::pursuit}) {
    // The reference point lies L1 from the vessel, ahead on the path.
    const Path p = north_line(200);
    auto g = usvsim::make_guidance(p, 1.4, law(k));
    const auto& out = g->update({50, 2, 0, 1.4, 0, 0});
    EXPECT_NEAR(out.l1_distance, usvsim::l1_distance(prm, 1.4), 1e-12);
    EXPECT_NEAR(std::hypot(out.ref_point_N.x() - 50, out.ref_point_N.y() - 2), out.l1_distance,
                1e-6);
    EXPECT_NEAR(out.ref_point_N.y(), 0.0, 1e-9);
    EXPECT_NEAR(out.ref_s, 50.0 + std::sqrt(out.l1_distance * out.l1_distance - 4.0), 1e-6);
    // Vessel 2 m to starboard heading north: the L1 point is to port, eta < 0, turn to port.
    EXPECT_LT(out.eta, 0.0);
    EXPECT_LT(out.a_lat_cmd, 0.0);
    EXPECT_EQ(out.lateral_offset_ref, 0.0);
    // a = 4 zeta^2 V^2 / L1 sin(eta) on a straight line (Park's K = 2 at zeta = 1/sqrt 2).
    EXPECT_NEAR(out.a_lat_cmd, 4 * 0.75 * 0.75 * 1.4 * 1.4 / out.l1_distance * std::sin(out.eta),
                1e-12);
    const double bearing = std::atan2(-2.0, out.ref_point_N.x() - 50);
    if (k == GuidanceLawKind::pursuit) {
      EXPECT_NEAR(out.psi_ref, bearing, 1e-9);  // bow at the L1 point
    } else {
      // l1: course setpoint = measured course (0), plus the heading lead tau * a / V.
      EXPECT_NEAR(out.course_ref, 0.0, 1e-12);
      EXPECT_NEAR(out.psi_ref, prm.heading_lead_time * out.a_lat_cmd / 1.4, 1e-12);
    }
  }
}

TEST(Guidance, InterceptAngleIsCappedFarFromThePath) {
  // 20 m to starboard of a north line: L1_eff = 20 / sin 45 = 28.3 m; pursuit's heading
  // setpoint is 45 deg towards the path (to port), not 90 deg.
  const Path p = north_line(500);
  auto g = usvsim::make_guidance(p, 1.4, law(GuidanceLawKind::pursuit));
  const auto& out = g->update({50, 20, 0, 1.4, 0, 0});
  EXPECT_NEAR(out.l1_distance, 20.0 / std::sin(kPi / 4), 1e-9);
  EXPECT_NEAR(out.psi_ref, -kPi / 4, 1e-6);
}

// Linearised on a straight line, Park's law with K = 4 zeta^2 and L1 = zeta T V / pi is
// d'' + 2 zeta wn d' + wn^2 d = 0 with wn = 2 pi / T. From d(0) = d0, d'(0) = 0 the first
// overshoot is d0 exp(-pi zeta / sqrt(1 - zeta^2)) at t_p = pi / wd, wd = wn sqrt(1 - zeta^2),
// and each later extremum is that ratio times the previous one. The kinematic vessel's heading
// lag equals the law's heading_lead_time, which the lead cancels exactly in the discrete loop
// (psi_k = chi_d,k - beta at every step), so what is measured is the guidance law itself.
TEST(L1Guidance, ConvergesFromAnOffsetWithThePredictedDampingAndPeriod) {
  const Path p = north_line(3000);
  for (double zeta : {0.4, 0.6, 0.75}) {
    GuidanceParams prm = law(GuidanceLawKind::l1);
    prm.damping = zeta;
    prm.heading_lead_time = 2.0;
    auto g = usvsim::make_guidance(p, 1.4, prm);
    Sim sim;
    sim.tau_psi = 2.0;
    const double d0 = 0.5;  // m: eta ~ d0 / L1 <= 0.14 rad, so sin(eta) = eta within 0.4%
    sim.y = d0;
    sim.x = 10.0;
    // Extrema of xte(t): sign changes of the discrete derivative.
    double prev = d0, prev2 = d0;
    double t = 0.0;
    std::vector<std::pair<double, double>> extrema;         // (t, xte)
    for (int i = 0; i < 3000 && extrema.size() < 2; ++i) {  // 150 s
      const auto& out = g->update(sim.input());
      const double xte = out.track.xte;
      if (i >= 2 && (xte - prev) * (prev - prev2) < 0.0) extrema.emplace_back(t - kDt, prev);
      prev2 = prev;
      prev = xte;
      sim.step(out);
      t += kDt;
    }
    ASSERT_GE(extrema.size(), 1u) << "zeta " << zeta;
    const double wn = 2.0 * kPi / prm.period;
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    const double mp = std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta));
    const double overshoot = -extrema[0].second / d0;
    // Damping ratio from the measured overshoot, inverted from the formula above.
    const double ln = std::log(overshoot);
    const double zeta_meas = -ln / std::sqrt(kPi * kPi + ln * ln);
    // Tolerances: the loop is the exact nonlinear law sampled at 20 Hz; the departures from
    // the linear second-order model are the O(eta^2) <= 0.7% of sin and of the course
    // projection, and forward Euler at wn dt = 0.016 rad (phase error of order wn dt / 2 per
    // radian of response, ~1%). 5% on the overshoot and the peak time bounds both with margin
    // (and 0.02 on zeta); a law with another K or L1 rule (e.g. Park's fixed K = 2 at
    // zeta = 0.4: overshoot 4.3% instead of 25%) fails by far.
    EXPECT_NEAR(overshoot, mp, 0.05 * mp) << "zeta " << zeta;
    EXPECT_NEAR(zeta_meas, zeta, 0.02) << "zeta " << zeta;
    EXPECT_NEAR(extrema[0].first, kPi / wd, 0.05 * kPi / wd) << "zeta " << zeta;
    if (zeta < 0.5) {
      // Decay ratio of successive extrema = mp (measurable above the 1e-3 m level only for
      // the lightly damped case: 0.5 m * 0.25^2 = 3 cm at zeta = 0.4).
      ASSERT_EQ(extrema.size(), 2u);
      EXPECT_NEAR(-extrema[1].second / extrema[0].second, mp, 0.05 * mp);
      EXPECT_NEAR(extrema[1].first - extrema[0].first, kPi / wd, 0.05 * kPi / wd);
    }
  }
}

TEST(Guidance, BothLawsConvergeOntoAStraightLineFromALargeOffset) {
  const Path p = north_line(600);
  for (auto k : {GuidanceLawKind::l1, GuidanceLawKind::pursuit}) {
    auto g = usvsim::make_guidance(p, 1.4, law(k));
    Sim sim;
    sim.y = 20.0;  // 20 m to starboard: far outside the linear range, the intercept cap binds
    double min_xte = 1e9;
    double max_rel_heading = 0.0;
    for (int i = 0; i < 4000; ++i) {  // 200 s
      const auto& out = g->update(sim.input());
      min_xte = std::min(min_xte, out.track.xte);
      max_rel_heading = std::max(max_rel_heading, std::abs(wrap_pi(sim.psi)));
      sim.step(out);
    }
    const auto& out = g->update(sim.input());
    // l1 decays at zeta wn = 0.24 1/s, pursuit (L1 = 6.7 m, heading lag 2 s: wn = 0.32 rad/s,
    // zeta 0.77) similarly; after ~150 s of convergence the offset is far below 5 cm, and the
    // overshoot (2.8% of the linear part, which starts at ~L1 sin 45 deg = 4.7 m) below 0.5 m.
    EXPECT_LT(std::abs(out.track.xte), 0.05) << usvsim::to_string(k);
    EXPECT_GT(min_xte, -0.5) << usvsim::to_string(k);
    // The intercept stays near the 45 deg cap; the margin is the heading lag's overshoot.
    EXPECT_LT(max_rel_heading, kPi / 4 + 0.15) << usvsim::to_string(k);
    EXPECT_FALSE(out.track.finished);
  }
}

// Park et al.: on a circle of radius R the vessel on the circle sees sin(eta) = L1 / (2R), so
// the law asks for a = V^2 / R; with the curvature feed-forward this holds for every damping
// (without it, zeta = 0.9 would settle at sqrt(R^2 + L1^2 (2/K - 1)) = 8.7 m for R = 10 m, 1.3 m
// inside). The course state integrates a / V, so the equilibrium does not depend on the
// heading loop: it also holds when the lead does not match the vessel's heading lag.
TEST(L1Guidance, FollowsACircleAtItsRadius) {
  for (double R : {10.0, 25.0}) {
    for (double zeta : {1.0 / std::sqrt(2.0), 0.75, 0.9}) {
      for (double lead : {2.0, 0.0}) {
        Path p(Pose2N{0, 0, 0});
        for (int lap = 0; lap < 4; ++lap) p.right(R, 2 * kPi);
        GuidanceParams prm = law(GuidanceLawKind::l1);
        prm.damping = zeta;
        prm.heading_lead_time = lead;
        auto g = usvsim::make_guidance(p, 1.4, prm);
        Sim sim;
        sim.tau_psi = 1.0;
        double max_abs = 0.0;
        const double lap_len = 2 * kPi * R;
        for (int i = 0; i < 40000 && !g->last().track.finished; ++i) {
          const auto& out = g->update(sim.input());
          // Last full lap but one (the path end's straight extension is not a circle).
          if (out.track.s > 2 * lap_len && out.track.s < 3 * lap_len)
            max_abs = std::max(max_abs, std::abs(out.track.xte));
          sim.step(out);
        }
        // The steady state is the law's equilibrium on the circle up to the sampling: the law
        // sees the course of the previous step, i.e. late by dt/2 .. dt, so on a circle
        // (course rate w = V / R) it misreads the course by delta ~ w dt / 2, and a course bias
        // delta shifts the equilibrium by about L1 delta (linearising sin(eta) = L1 / 2R + e / L1
        // about the circle). That offset is O(dt): 16 mm at R = 10 m, dt = 0.05 s, 3 mm at
        // dt = 0.01 s. Bound: L1 w dt (twice the estimate), 30 to 100x below what the law
        // without the curvature feed-forward gives at zeta = 0.9 (1.3 m at R = 10 m).
        const double V = usvsim::corner_speed(prm, 1.4, 1.0 / R);
        const double tol = usvsim::l1_distance(prm, V) * V / R * kDt;
        EXPECT_LT(max_abs, tol) << "R " << R << " zeta " << zeta << " lead " << lead;
      }
    }
  }
}

// A beam current of Vc across a north leg, the vessel at U through the water. In steady state
// on the path the course is north and U sin(psi) = Vc: heading - course = asin(Vc / U), the
// drift angle is -asin(Vc / U) and the cross-track error is zero (the law's equilibrium
// eta = 0 and chi_d = path heading, whatever the drift estimate's filter).
TEST(L1Guidance, BeamCurrentGivesZeroSteadyXteAndTheCrabAngle) {
  const Path p = north_line(2000);
  for (double vc : {0.3, 0.5}) {
    for (bool crab : {true, false}) {
      auto g = usvsim::make_guidance(p, 1.4, law(GuidanceLawKind::l1, crab));
      Sim sim;
      sim.c_E = -vc;  // flowing west: a current from the east
      for (int i = 0; i < 6000; ++i) sim.step(g->update(sim.input()));  // 300 s
      const auto& out = g->update(sim.input());
      const double crab_angle = std::asin(vc / 1.4);
      // The transient decays at zeta wn = 0.24 1/s (and the drift filter at 1 / 2 s): after
      // 300 s nothing of it is left above rounding; the tolerances are the sub-millimetre /
      // sub-milliradian level at which the forward-Euler kinematics are exact.
      EXPECT_NEAR(out.track.xte, 0.0, 1e-3) << "Vc " << vc << " crab " << crab;
      EXPECT_NEAR(wrap_pi(sim.psi - sim.course()), crab_angle, 1e-3)
          << "Vc " << vc << " crab " << crab;
      EXPECT_NEAR(sim.course(), 0.0, 1e-3);
      EXPECT_NEAR(out.drift, -crab_angle, 1e-3);
      EXPECT_NEAR(out.course_ref, crab ? 0.0 : crab_angle, 1e-3);
    }
  }
}

// When the vessel runs into a beam current, the crab feed-forward turns the bow into it within
// the drift filter's time; without it only the path-convergence loop (period 20 s) does. Both
// reach zero offset (test above); the feed-forward gives the smaller excursion.
TEST(L1Guidance, CrabCompensationLimitsTheOffsetWhenACurrentSetsIn) {
  const Path p = north_line(2000);
  double peak[2] = {0, 0};
  for (bool crab : {true, false}) {
    auto g = usvsim::make_guidance(p, 1.4, law(GuidanceLawKind::l1, crab));
    Sim sim;
    for (int i = 0; i < 6000; ++i) {
      if (i == 1000) sim.c_E = -0.5;  // the current sets in at t = 50 s
      const auto& out = g->update(sim.input());
      peak[crab ? 1 : 0] = std::max(peak[crab ? 1 : 0], std::abs(out.track.xte));
      sim.step(out);
    }
  }
  EXPECT_LT(peak[1], peak[0]) << "crab on " << peak[1] << " m, off " << peak[0] << " m";
}

TEST(PursuitGuidance, BeamCurrentLeavesTheDocumentedOffsetUnlessCrabIsCompensated) {
  // Current 0.3 m/s flowing west across a north leg. Heading at the L1 point (the previous
  // release's arrangement): in steady state U sin(psi) = 0.3, the vessel sits where the L1
  // point bears psi, i.e. xte = -L1 * 0.3 / U with L1 from the ground speed U cos(psi).
  const Path p = north_line(2000);
  for (bool crab : {false, true}) {
    const GuidanceParams prm = law(GuidanceLawKind::pursuit, crab);
    auto g = usvsim::make_guidance(p, 1.4, prm);
    Sim sim;
    sim.c_E = -0.3;
    for (int i = 0; i < 6000; ++i) sim.step(g->update(sim.input()));
    const auto& out = g->update(sim.input());
    const double psi_ss = std::asin(0.3 / 1.4);
    const double l1 = usvsim::l1_distance(prm, 1.4 * std::cos(psi_ss));
    if (!crab) {
      EXPECT_NEAR(out.track.xte, -l1 * 0.3 / 1.4, 0.02) << "crab compensation off";
    } else {
      EXPECT_NEAR(out.track.xte, 0.0, 0.02) << "crab compensation on";
      EXPECT_NEAR(sim.psi, psi_ss, 0.01);  // the bow points into the current
    }
  }
}

TEST(Guidance, CornerSpeedRule) {
  const GuidanceParams prm;
  const double R = usvsim::auto_turning_radius(1.4);
  EXPECT_NEAR(R, 1.4 * 1.4 / 0.25, 1e-12);  // 7.84 m
  // u = sqrt(a / kappa) = sqrt(0.15 * 7.84) = 1.084 m/s.
  EXPECT_NEAR(usvsim::corner_speed(prm, 1.4, 1.0 / R), std::sqrt(0.15 * R), 1e-12);
  EXPECT_NEAR(usvsim::corner_speed(prm, 1.4, 0.0), 1.4, 1e-12);
  EXPECT_NEAR(usvsim::corner_speed(prm, 1.4, 10.0), 0.4 * 1.4, 1e-12);  // floor
  EXPECT_NEAR(usvsim::corner_speed(prm, 1.4, 1e-4), 1.4, 1e-12);        // gentle: no reduction
}

TEST(Guidance, SlowsDownInCornersAndRecovers) {
  const double R = usvsim::auto_turning_radius(1.4);
  const auto rp = usvsim::build_route_path({{0, 0}, {100, 0}, {100, 100}}, R);
  const Path& p = rp.path;
  const double arc_s0 = p.segments()[1].s0;
  const double arc_s1 = arc_s0 + p.segments()[1].length;
  for (auto k : {GuidanceLawKind::l1, GuidanceLawKind::pursuit}) {
    auto g = usvsim::make_guidance(p, 1.4, law(k));
    Sim sim;
    sim.tau_psi = 1.0;
    double u_min = 10.0;
    double u_before = 0.0, u_after = 0.0, u_early = 0.0;
    for (int i = 0; i < 6000 && !g->last().track.finished; ++i) {
      const auto& out = g->update(sim.input());
      const double s = out.track.s;
      if (s < 20.0) u_early = out.u_ref;
      if (s > arc_s0 - 4.0 && s < arc_s0 - 3.0) u_before = out.u_ref;
      if (s > arc_s1 + 20.0 && s < arc_s1 + 21.0) u_after = out.u_ref;
      u_min = std::min(u_min, out.u_ref);
      sim.step(out);
    }
    EXPECT_TRUE(g->last().track.finished);
    EXPECT_NEAR(u_early, 1.4, 1e-12);
    EXPECT_NEAR(u_min, std::sqrt(0.15 * R), 1e-9);
    EXPECT_NEAR(u_before, std::sqrt(0.15 * R), 1e-9);  // looked ahead: slows before the arc
    EXPECT_NEAR(u_after, 1.4, 1e-12);
  }
}

TEST(Guidance, TracksAFilletedZigZagRoute) {
  // Acute and right-angle corners at the auto radius; the kinematic vessel finishes the route
  // and stays close to it (a sanity bound, not a controller benchmark).
  const double R = usvsim::auto_turning_radius(1.4);
  const auto rp =
      usvsim::build_route_path({{0, 0}, {0, 150}, {80, 150}, {20, 60}, {20, 200}, {120, 200}}, R);
  for (auto k : {GuidanceLawKind::l1, GuidanceLawKind::pursuit}) {
    auto g = usvsim::make_guidance(rp.path, 1.4, law(k));
    Sim sim;
    sim.tau_psi = 1.0;
    sim.psi = kPi / 2;
    double sum2 = 0.0, max_abs = 0.0;
    int n = 0, held = 0;
    for (int i = 0; i < 20000 && !g->last().track.finished; ++i) {
      const auto& out = g->update(sim.input());
      held += out.ref_held ? 1 : 0;
      sum2 += out.track.xte * out.track.xte;
      max_abs = std::max(max_abs, std::abs(out.track.xte));
      ++n;
      sim.step(out);
    }
    EXPECT_TRUE(g->last().track.finished) << usvsim::to_string(k);
    const double rms = std::sqrt(sum2 / n);
    EXPECT_LT(rms, 1.0) << usvsim::to_string(k) << " max " << max_abs;
    EXPECT_LT(max_abs, 5.0) << usvsim::to_string(k);
    EXPECT_EQ(held, 0) << usvsim::to_string(k) << ": the fold rule acts only far off the path";
  }
}

// The paper's Derde Haven route folds back at waypoint 4: legs 4, 5 and 6 form a Z, legs 4
// and 6 65 m apart. A vessel thrown far off leg 4 towards the fold (a broach in sea state 4
// does this, docs/TUNING.md) gets L1_eff = |xte| / sin 45 deg so large that the first point of
// the path at that distance lies on leg 6, across the fold, while the tracker, which moves only
// across end normals, stays on leg 4. Guidance must bring the vessel back to the route where
// its progress is and let it finish, not steer it along leg 6 and past the path end.
TEST(Guidance, ComesBackToTheRouteAfterBeingThrownOffNearAFold) {
  const double R = usvsim::auto_turning_radius(1.4);
  const auto rp = usvsim::build_route_path(
      {{125, 40}, {30, 40}, {30, 300}, {120, 300}, {120, 170}, {55, 245}, {55, 70}}, R);
  constexpr std::size_t kLeg4 = 6;  // segments: line, arc, line, arc, line, arc, leg 4, ...
  for (auto k : {GuidanceLawKind::l1, GuidanceLawKind::pursuit}) {
    auto g = usvsim::make_guidance(rp.path, 1.4, law(k));
    Sim sim;
    sim.tau_psi = 1.0;
    sim.x = 125;
    sim.y = 40;
    sim.psi = kPi;
    for (int i = 0; i < 20000; ++i) {
      const auto& out = g->update(sim.input());
      if (out.track.segment == kLeg4 && sim.y < 269.0) break;
      sim.step(out);
    }
    ASSERT_EQ(g->last().track.segment, kLeg4) << usvsim::to_string(k);
    // Thrown over 35 s to 47 m south of leg 4, at leg 5's end, where SS4 seed 1 of adrc_prefilter
    // was at t = 500 s.
    const double x0 = sim.x, y0 = sim.y;
    constexpr int kThrow = 700;
    for (int j = 1; j <= kThrow; ++j) {
      sim.x = x0 + (73.0 - x0) * j / kThrow;
      sim.y = y0 + (226.0 - y0) * j / kThrow;
      (void)g->update(sim.input());
    }
    ASSERT_EQ(g->last().track.segment, kLeg4) << usvsim::to_string(k);
    ASSERT_NEAR(g->last().track.xte, -47.0, 1.0) << usvsim::to_string(k);
    // Back on the route within a few hundred metres and then through to its end: the leg
    // lengths left are 30 + 19 + 57 + 19 + 154 m, ~280 m or 200 s at 1.4 m/s; 600 s is ample.
    double max_late_xte = 0.0;
    int steps = 0, held = 0;
    for (; steps < 12000 && !g->last().track.finished; ++steps) {
      const auto& out = g->update(sim.input());
      held += out.ref_held ? 1 : 0;
      if (out.track.segment > kLeg4 + 2)
        max_late_xte = std::max(max_late_xte, std::abs(out.track.xte));
      sim.step(out);
    }
    EXPECT_TRUE(g->last().track.finished) << usvsim::to_string(k) << " at (" << sim.x << ", "
                                          << sim.y << "), s " << g->last().track.s;
    // Once on leg 6 it follows it as on any leg (the zig-zag test's bound).
    EXPECT_LT(max_late_xte, 5.0) << usvsim::to_string(k);
    EXPECT_GT(held, 0) << usvsim::to_string(k) << ": the fold rule was what brought it back";
  }
}

TEST(Guidance, UpdateDoesNotAllocate) {
  const auto rp = usvsim::build_route_path({{0, 0}, {0, 150}, {80, 150}, {20, 60}}, 7.84);
  for (auto k : {GuidanceLawKind::l1, GuidanceLawKind::pursuit}) {
    auto g = usvsim::make_guidance(rp.path, 1.4, law(k));
    Sim sim;
    sim.psi = kPi / 2;
    sim.c_E = 0.2;
    g->update(sim.input());
    const long before = g_allocs.load();
    for (int i = 0; i < 5000; ++i) sim.step(g->update(sim.input()));
    EXPECT_EQ(g_allocs.load() - before, 0) << usvsim::to_string(k);
  }
}

TEST(Guidance, RejectsBadParameters) {
  const Path p = north_line(10);
  GuidanceParams prm;
  prm.period = 0.0;
  EXPECT_THROW((void)usvsim::make_guidance(p, 1.4, prm), std::invalid_argument);
  prm = GuidanceParams{};
  prm.min_speed_fraction = 1.5;
  EXPECT_THROW((void)usvsim::make_guidance(p, 1.4, prm), std::invalid_argument);
  prm = GuidanceParams{};
  prm.crab_filter_time = -1.0;
  EXPECT_THROW((void)usvsim::make_guidance(p, 1.4, prm), std::invalid_argument);
  prm = GuidanceParams{};
  prm.heading_lead_time = std::nan("");
  EXPECT_THROW((void)usvsim::make_guidance(p, 1.4, prm), std::invalid_argument);
  EXPECT_THROW((void)usvsim::make_guidance(p, 0.0, GuidanceParams{}), std::invalid_argument);
}

}  // namespace
