// The short-wave reflection drift (hydro/include/usvsim/hydro/reflection.hpp): Fujii &
// Takahashi's draft factor, the waterline integral against closed forms (a wall, a box at any
// heading, a vertical cylinder, a catamaran's shadowed lee hull), the equilibrium waterline of
// mono- and catamaran sections, and the term as the hull model applies it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/polygon.hpp"
#include "usvsim/hydro/reflection.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/hydro/waves.hpp"

namespace usvsim::hydro {
namespace {

using usvsim::hydro::kPi;

WaterlineContour box(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(ReflectionDraftFactor, LimitsAndAMidValue) {
  // alpha_T = pi^2 I1^2 / (pi^2 I1^2 + K1^2) at x = 1.5 k T. Small x: I1 ~ x/2, K1 ~ 1/x, so
  // alpha_T ~ pi^2 x^4 / 4 (relative error of order x^2 ln(2/x) from K1's next term: 1.5e-4 at
  // x = 0.005); large x: I1 K1 ~ 1/(2x) and I1/K1 ~ e^{2x}/pi, so alpha_T -> 1.
  const double x_small = 0.005;
  EXPECT_NEAR(reflection_draft_factor(x_small / 1.5, 1.0) / (kPi * kPi * std::pow(x_small, 4) / 4),
              1.0, 1e-3);
  EXPECT_NEAR(reflection_draft_factor(20.0, 1.0), 1.0, 1e-12);
  EXPECT_EQ(reflection_draft_factor(0.0, 0.2), 0.0);
  // x = 1: I1(1) = 0.565159104, K1(1) = 0.601907230 (Abramowitz & Stegun Tables 9.8, 9.11).
  const double p = kPi * kPi * 0.565159104 * 0.565159104;
  EXPECT_NEAR(reflection_draft_factor(1.0 / 1.5, 1.0), p / (p + 0.601907230 * 0.601907230), 1e-8);
}

TEST(ReflectionDraftFactor, TableFollowsTheBesselForm) {
  // The table is linear in ln x with 256 points over ln 0.01..ln 30 (step 0.031): the
  // interpolation error is about step^2 / 8 |d^2 alpha / d(ln x)^2| <= 16 alpha step^2 / 8,
  // 0.2 % of alpha where alpha ~ x^4 and less above; 0.3 % bounds it everywhere.
  const WaveReflection r({box(-1, 1, -0.5, 0.5)}, Eigen::Vector2d::Zero(), 0.0, 0.2);
  for (double k = 0.05; k < 100.0; k *= 1.07) {
    const double exact = reflection_draft_factor(k, 0.2);
    EXPECT_NEAR(r.draft_factor(k), exact, 3e-3 * exact + 1e-12) << "k = " << k;
  }
}

TEST(WaveReflection, BoxAtAnyHeadingIsTheProjectedLitFaces) {
  // Box 2 x 0.8 m about the CG. Waves travelling along d = (cos b, sin b): each lit face (n . d <
  // 0) pushes along -n with (n . d)^2 times its length.
  const double L = 2.0, B = 0.8;
  const WaveReflection r({box(-0.5 * L, 0.5 * L, -0.5 * B, 0.5 * B)}, Eigen::Vector2d::Zero(), 0.0,
                         0.2);
  for (double deg = 0.0; deg < 360.0; deg += 7.5) {
    const double b = deg * kPi / 180.0, c = std::cos(b), s = std::sin(b);
    // The faces across x (length B) see (n . d)^2 = c^2, those across y (length L) s^2.
    const Eigen::Vector3d want(B * c * c * (c > 0 ? 1 : -1) * (std::abs(c) > 1e-12 ? 1 : 0),
                               L * s * s * (s > 0 ? 1 : -1) * (std::abs(s) > 1e-12 ? 1 : 0), 0.0);
    const Eigen::Vector3d got = r.coefficients_exact(b);
    EXPECT_NEAR(got.x(), want.x(), 1e-12) << deg;
    EXPECT_NEAR(got.y(), want.y(), 1e-12) << deg;
    EXPECT_NEAR(got.z(), 0.0, 1e-12) << deg;  // symmetric about the CG
    // The table interpolates linearly over h = 1 deg: error <= h^2 / 8 max|f''|, with
    // f = L s |s| (|f''| <= 2 L) and B c |c| (<= 2 B).
    const double h = kPi / 180.0;
    const Eigen::Vector3d tab = r.coefficients(b);
    EXPECT_NEAR(tab.x(), want.x(), h * h / 8.0 * 2.0 * B) << deg;
    EXPECT_NEAR(tab.y(), want.y(), h * h / 8.0 * 2.0 * L) << deg;
  }
  // Head waves (travelling aft, b = 180 deg): the bow face alone, F = -B along x (aft).
  EXPECT_NEAR(r.coefficients(kPi).x(), -B, 1e-12);
}

TEST(WaveReflection, VerticalCylinderGetsTwoThirdsOfRhoGA2R) {
  // Short-wave limit for a vertical circular cylinder (Faltinsen 1990 §5.2):
  // F = 2/3 rho g a^2 R along d, i.e. 4 R / 3 per unit 1/2 rho g a^2. 720 facets: the polygon's
  // error is O((2 pi / 720)^2) = 8e-5 relative.
  const double R = 0.7;
  WaterlineContour c;
  for (int i = 0; i < 720; ++i) {
    const double t = 2.0 * kPi * i / 720.0;
    c.emplace_back(R * std::cos(t), R * std::sin(t));
  }
  const WaveReflection r({c}, Eigen::Vector2d::Zero(), 0.0, 0.2);
  for (double b : {0.0, 0.3, 2.0, 4.4}) {
    const Eigen::Vector3d g = r.coefficients_exact(b);
    EXPECT_NEAR(g.x(), 4.0 * R / 3.0 * std::cos(b), 2e-4) << b;
    EXPECT_NEAR(g.y(), 4.0 * R / 3.0 * std::sin(b), 2e-4) << b;
    EXPECT_NEAR(g.z(), 0.0, 1e-9) << b;
  }
}

TEST(WaveReflection, CatamaranLeeHullIsShadowedInBeamSeas) {
  // Two pontoons 2 m x 0.3 m, 1 m apart. Beam waves travelling to starboard (+y): the port
  // pontoon's outer side is lit; the starboard pontoon's inner side faces the waves too but lies
  // in the port pontoon's shadow, so the force is one pontoon's L, not two. Head waves reach
  // both bows: 2 x 0.3 m.
  const std::vector<WaterlineContour> cat = {box(-1.0, 1.0, -0.8, -0.5), box(-1.0, 1.0, 0.5, 0.8)};
  const WaveReflection r(cat, Eigen::Vector2d::Zero(), 0.0, 0.2);
  EXPECT_NEAR(r.coefficients_exact(0.5 * kPi).y(), 2.0, 1e-12);
  EXPECT_NEAR(r.coefficients_exact(1.5 * kPi).y(), -2.0, 1e-12);
  EXPECT_NEAR(r.coefficients_exact(kPi).x(), -0.6, 1e-12);
}

TEST(WaveReflection, YawMomentIsAboutTheCg) {
  // A box whose centre lies 0.4 m ahead of the CG: in beam seas its lit side pushes with L at
  // x = 0.4, Mz = x Fy = 0.4 L. The roll moment of the force at the waterline, z_arm below the
  // CG along z, is -z_arm Fy (wrench_H, checked through the hull model below).
  const WaveReflection r({box(-0.6, 1.4, -0.4, 0.4)}, Eigen::Vector2d::Zero(), 0.0, 0.2);
  const Eigen::Vector3d g = r.coefficients_exact(0.5 * kPi);
  EXPECT_NEAR(g.y(), 2.0, 1e-12);
  EXPECT_NEAR(g.z(), 0.4 * 2.0, 1e-12);
}

// A hull of n prismatic sections with the (y, z) polygon `yz`, L long (stored counter-clockwise,
// as the loader leaves it).
VesselParams prism(const std::vector<Eigen::Vector2d>& yz, double L, double mass, int n) {
  VesselParams p;
  p.name = "prism";
  p.length_oa = L;
  p.beam = 1.0;
  p.mass = mass;
  p.r_cg_B = Eigen::Vector3d(0.0, 0.0, -0.1);
  p.inertia_cg_B = Eigen::Vector3d(0.3 * mass, 0.5 * mass, 0.55 * mass).asDiagonal();
  for (int i = 0; i < n; ++i) {
    HullSection s;
    s.x_B = -0.5 * L + (i + 0.5) * L / n;
    s.dx = L / n;
    s.yz = yz;
    if (signed_area(s.yz) < 0.0) std::reverse(s.yz.begin(), s.yz.end());
    p.hull.push_back(s);
  }
  return p;
}

TEST(EquilibriumWaterline, BoxAndCatamaranSections) {
  const double rho = 1025.0;
  // Box 2 m x 0.8 m: one contour, the rectangle itself (ends at the end strips' outer edges).
  {
    VesselParams p = prism({{-0.4, 0.3}, {0.4, 0.3}, {0.4, -0.3}, {-0.4, -0.3}}, 2.0, 200.0, 20);
    p.hydrostatics = compute_hydrostatics(p);
    double z_wl = 0.0;
    const auto wl = equilibrium_waterline(p, p.hydrostatics, &z_wl);
    ASSERT_EQ(wl.size(), 1u);
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (const auto& q : wl[0]) {
      xmin = std::min(xmin, q.x());
      xmax = std::max(xmax, q.x());
      ymin = std::min(ymin, q.y());
      ymax = std::max(ymax, q.y());
    }
    EXPECT_NEAR(xmin, -1.0, 1e-12);
    EXPECT_NEAR(xmax, 1.0, 1e-12);
    EXPECT_NEAR(ymin, -0.4, 1e-9);
    EXPECT_NEAR(ymax, 0.4, 1e-9);
    // Level box: draft m / (rho L B), waterline at keel (z = 0.3) minus the draft.
    EXPECT_NEAR(z_wl, 0.3 - 200.0 / (rho * 2.0 * 0.8), 1e-6);
  }
  // Pontoons |y| in [0.6, 1.0] down to z = 0.3, joined by a deck above z = -0.2: two contours.
  {
    VesselParams p = prism({{-1.0, 0.3},
                            {-0.6, 0.3},
                            {-0.6, -0.2},
                            {0.6, -0.2},
                            {0.6, 0.3},
                            {1.0, 0.3},
                            {1.0, -0.4},
                            {-1.0, -0.4}},
                           2.0, 200.0, 16);
    p.hydrostatics = compute_hydrostatics(p);
    const auto wl = equilibrium_waterline(p, p.hydrostatics);
    ASSERT_EQ(wl.size(), 2u);
    const WaveReflection r(wl, Eigen::Vector2d::Zero(), 0.0, p.hydrostatics.draft);
    EXPECT_NEAR(r.coefficients_exact(0.5 * kPi).y(), 2.0, 1e-9);  // one lit side: lee shadowed
    EXPECT_NEAR(r.coefficients_exact(kPi).x(), -0.8, 1e-9);       // two bows of 0.4 m
  }
}

TEST(WaveReflection, HullModelAppliesItInTheWaves) {
  // A box hull floating level, head waves of 1 s (k = 4.02 rad/m, alpha_T at its draft) and
  // amplitude 0.02 m: the hull's reflection wrench is -1/2 rho g a^2 alpha_T B along x; with
  // wave_reflection off it is zero and nothing else changes.
  VesselParams p = prism({{-0.4, 0.3}, {0.4, 0.3}, {0.4, -0.3}, {-0.4, -0.3}}, 2.0, 200.0, 20);
  p.hydrostatics = compute_hydrostatics(p);
  const double a = 0.02, w = 2.0 * kPi / 1.0;
  const WaveComponent wc{a, w, 0.0, kPi, 0.0};  // travelling south: head waves at heading 0
  const WaveField waves = WaveField::from_components(std::span<const WaveComponent>(&wc, 1));
  const HullModel hull(p, p.hydrostatics);
  BodyState s;
  s.p_NC_N = Eigen::Vector3d(0.0, 0.0, p.hydrostatics.z_ref + p.r_cg_B.z());
  WaterSurfaceView view;
  view.waves = &waves;
  Wrench out;
  HullDiagnostics dg;
  hull.compute(s, view, 0.0, out, &dg);
  const FluidProperties fl;
  const double k = w * w / fl.g;
  const double want =
      -0.5 * fl.rho * fl.g * a * a * reflection_draft_factor(k, p.hydrostatics.draft) * 0.8;
  EXPECT_NEAR(dg.reflection_wrench.F_B.x(), want, 3e-3 * std::abs(want));  // the table's bound
  EXPECT_NEAR(dg.reflection_wrench.F_B.y(), 0.0, 1e-9);
  EXPECT_NEAR(dg.reflection_wrench.M_B.z(), 0.0, 1e-9);
  // Pitch moment of a force at the waterline, below the CG by z_wl - z_G along z.
  const double z_arm = 0.3 - 200.0 / (fl.rho * 2.0 * 0.8) - p.r_cg_B.z();
  EXPECT_NEAR(dg.reflection_wrench.M_B.y(), z_arm * dg.reflection_wrench.F_B.x(), 1e-6);

  // The per-run precomputed part (as PhysicsWorld holds it) gives the same wrench, bit for bit.
  const ReflectionSea sea(hull.reflection(), waves);
  WaterSurfaceView view_sea = view;
  view_sea.reflection = &sea;
  Wrench out_sea;
  hull.compute(s, view_sea, 0.0, out_sea);
  EXPECT_EQ(out_sea.F_B, out.F_B);
  EXPECT_EQ(out_sea.M_B, out.M_B);

  VesselParams q = p;
  q.hull_coefficients.wave_reflection = false;
  const HullModel off(q, q.hydrostatics);
  Wrench out_off;
  HullDiagnostics dg_off;
  off.compute(s, view, 0.0, out_off, &dg_off);
  EXPECT_EQ(dg_off.reflection_wrench.F_B.norm(), 0.0);
  EXPECT_NEAR((out.F_B - out_off.F_B - dg.reflection_wrench.F_B).norm(), 0.0, 1e-9);
}

TEST(WaveReflection, PrecomputedSeaMatchesTheFieldInShortCrestedWaves) {
  // Spread directions (cos-2s, s = 4): every component has its own direction, so the sum looks
  // up the table per component; the precomputed part must give the same wrench, bit for bit,
  // and a non-zero one in sea state 2 (its short waves reach the box's draft factor).
  VesselParams p = prism({{-0.4, 0.3}, {0.4, 0.3}, {0.4, -0.3}, {-0.4, -0.3}}, 2.0, 200.0, 20);
  p.hydrostatics = compute_hydrostatics(p);
  WaveSpec spec;
  spec.kind = SpectrumKind::PiersonMoskowitz;
  spec.hs = 0.5;
  spec.spreading_s = 4.0;
  const WaveField waves = WaveField::build(spec, 7);
  const HullModel hull(p, p.hydrostatics);
  BodyState s;
  s.p_NC_N = Eigen::Vector3d(0.0, 0.0, p.hydrostatics.z_ref + p.r_cg_B.z());
  s.q_NB = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  WaterSurfaceView view;
  view.waves = &waves;
  Wrench a, b;
  HullDiagnostics dg;
  hull.compute(s, view, 3.0, a, &dg);
  const ReflectionSea sea(hull.reflection(), waves);
  view.reflection = &sea;
  hull.compute(s, view, 3.0, b);
  EXPECT_EQ(a.F_B, b.F_B);
  EXPECT_EQ(a.M_B, b.M_B);
  EXPECT_GT(dg.reflection_wrench.F_B.norm(), 0.0);
}

}  // namespace
}  // namespace usvsim::hydro
