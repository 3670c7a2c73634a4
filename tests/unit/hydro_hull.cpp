// Strip hull model: polygon clipping, Lewis added mass, hydrostatics of a box hull (closed
// form), buoyancy and restoring of HullModel, wave coupling, added-mass scaling, and that
// compute() allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/waves.hpp"

#include "support/alloc_counter.hpp"
#include "usvsim/hydro/units.hpp"

namespace usvsim::hydro {
namespace {

using usvsim::hydro::kPi;

// Rectangle [y0, y1] x [z0, z1], counter-clockwise in (y, z).
struct Poly {
  std::vector<double> y, z;
};
Poly rect(double y0, double y1, double z0, double z1) {
  return Poly{{y0, y1, y1, y0}, {z0, z0, z1, z1}};
}

TEST(ClipSection, FullAndEmpty) {
  const Poly p = rect(-1.0, 1.0, -0.5, 0.5);
  // Submerged where c0 + z > 0: c0 = 10 -> all; c0 = -10 -> none.
  const SectionClip all = clip_section(p.y.data(), p.z.data(), 4, 10.0, 0.0, 1.0);
  EXPECT_NEAR(all.area, 2.0, 1e-14);
  EXPECT_NEAR(all.centroid.x(), 0.0, 1e-14);
  EXPECT_NEAR(all.centroid.y(), 0.0, 1e-14);
  EXPECT_NEAR(all.girth, 6.0, 1e-14);  // whole perimeter
  EXPECT_NEAR(all.chord, 0.0, 1e-14);
  const SectionClip none = clip_section(p.y.data(), p.z.data(), 4, -10.0, 0.0, 1.0);
  EXPECT_EQ(none.area, 0.0);
  EXPECT_EQ(none.girth, 0.0);
}

TEST(ClipSection, RectangleAtWaterline) {
  // Box of beam 2, z from -0.5 (deck) to 0.5 (keel); water line z = 0.2 (submerged z > 0.2).
  const Poly p = rect(-1.0, 1.0, -0.5, 0.5);
  const SectionClip c = clip_section(p.y.data(), p.z.data(), 4, -0.2, 0.0, 1.0);
  EXPECT_NEAR(c.area, 2.0 * 0.3, 1e-14);
  EXPECT_NEAR(c.centroid.x(), 0.0, 1e-14);
  EXPECT_NEAR(c.centroid.y(), 0.35, 1e-14);
  EXPECT_NEAR(c.girth, 2.0 + 2 * 0.3, 1e-14);
  EXPECT_NEAR(c.chord, 2.0, 1e-14);
  EXPECT_NEAR(c.chord_m1, 0.0, 1e-14);        // symmetric about y = 0
  EXPECT_NEAR(c.chord_m2, 2.0 / 3.0, 1e-14);  // int_-1^1 y^2 dy
  EXPECT_NEAR(c.y_max - c.y_min, 2.0, 1e-14);
  EXPECT_NEAR(c.z_max - c.z_min, 0.3, 1e-14);
}

TEST(ClipSection, TriangleByInclinedLine) {
  // Right triangle (0,0), (1,0), (0,1); keep y + z < 1/2, i.e. 0.5 - y - z > 0: a similar
  // triangle with legs 1/2: area 1/8, centroid (1/6, 1/6).
  const std::vector<double> y{0.0, 1.0, 0.0}, z{0.0, 0.0, 1.0};
  const SectionClip c = clip_section(y.data(), z.data(), 3, 0.5, -1.0, -1.0);
  EXPECT_NEAR(c.area, 0.125, 1e-14);
  EXPECT_NEAR(c.centroid.x(), 1.0 / 6.0, 1e-14);
  EXPECT_NEAR(c.centroid.y(), 1.0 / 6.0, 1e-14);
  EXPECT_NEAR(c.chord, std::sqrt(0.5), 1e-14);  // hypotenuse of the small triangle
  EXPECT_NEAR(c.girth, 1.0, 1e-14);             // the two legs of 1/2
}

TEST(ClipSection, NonConvexCatamaranSection) {
  // A U shape: two 1 x 1 pontoons (y in [-2,-1] and [1,2], z in [0, 1]) joined by a bridge
  // (z in [-1, 0]); water line z = 0.5: two wet rectangles 1 x 0.5.
  // Listed counter-clockwise in (y, z) (the outline traversed the other way round would give
  // a negative area, which clip_section treats as no polygon).
  const std::vector<double> y{1, 1, -1, -1, -2, -2, 2, 2};
  const std::vector<double> z{1, 0, 0, 1, 1, -1, -1, 1};
  const SectionClip all = clip_section(y.data(), z.data(), 8, 10.0, 0.0, 1.0);
  ASSERT_GT(all.area, 0.0) << "test polygon orientation";
  const SectionClip c = clip_section(y.data(), z.data(), 8, -0.5, 0.0, 1.0);
  EXPECT_NEAR(c.area, 1.0, 1e-14);
  EXPECT_NEAR(c.centroid.x(), 0.0, 1e-14);
  EXPECT_NEAR(c.centroid.y(), 0.75, 1e-14);
  EXPECT_NEAR(c.chord, 2.0, 1e-14);                         // two chords of 1, not the 4 m span
  EXPECT_NEAR(c.chord_m2, 2.0 * (8.0 - 1.0) / 3.0, 1e-13);  // 2 int_1^2 y^2 dy
  EXPECT_NEAR(c.girth, 2.0 * (1.0 + 0.5 + 0.5), 1e-14);
}

TEST(Ittc57, KnownValues) {
  EXPECT_NEAR(ittc57_cf(1e7), 0.075 / 25.0, 1e-15);
  EXPECT_NEAR(ittc57_cf(1e6), 0.075 / 16.0, 1e-15);
  EXPECT_NEAR(ittc57_cf(10.0), ittc57_cf(1e5), 1e-15);  // held below min Re
}

TEST(Lewis, CircleIsExact) {
  // Semicircle of radius r: a33 = a22 = rho pi r^2 / 2 (half the circle's rho pi r^2), no roll
  // added inertia (a circle rotating about its centre moves no fluid).
  const double r = 0.3, rho = 1025.0;
  const LewisAddedMass a = lewis_added_mass(r, r, 0.5 * kPi * r * r, rho);
  EXPECT_NEAR(a.a33, rho * kPi * r * r / 2.0, 1e-9);
  EXPECT_NEAR(a.a22, rho * kPi * r * r / 2.0, 1e-9);
  EXPECT_NEAR(a.a44, 0.0, 1e-12);
}

TEST(Lewis, EllipseRollAndSquare) {
  const double rho = 1025.0;
  // Half ellipse, half-beam a = 0.5, draft b = 0.2: a33 = rho pi a^2/2; a22 = rho pi b^2/2;
  // a44 = half of the ellipse's rho pi (a^2 - b^2)^2 / 8 (Newman 1977, Table 4.2).
  const double a = 0.5, b = 0.2;
  const LewisAddedMass e = lewis_added_mass(a, b, 0.5 * kPi * a * b, rho);
  EXPECT_NEAR(e.a33, rho * kPi * a * a / 2.0, 1e-9);
  EXPECT_NEAR(e.a22, rho * kPi * b * b / 2.0, 1e-9);
  EXPECT_NEAR(e.a44, rho * kPi * std::pow(a * a - b * b, 2) / 16.0, 1e-9);
  // Half square (B/T = 2, sigma = 1): the Lewis form rounds the corners, so its heave
  // coefficient C = a33 / (rho pi b^2 / 2) lies a little below the exact square's 1.51
  // (DNV-RP-C205 (2021) Table A-1); the classical Lewis value is 1.43.
  const LewisAddedMass s = lewis_added_mass(1.0, 1.0, 2.0, rho);
  const double C = s.a33 / (rho * kPi / 2.0);
  EXPECT_GT(C, 1.35);
  EXPECT_LT(C, 1.51);
}

// Box hull L x B x D (sections of a rectangle), CG at (0, 0, zg).
VesselParams box_vessel(double L, double B, double D, double mass, double zg, int n) {
  VesselParams p;
  p.name = "box";
  p.length_oa = L;
  p.beam = B;
  p.mass = mass;
  p.r_cg_B = Eigen::Vector3d(0.0, 0.0, zg);
  p.inertia_cg_B = Eigen::Vector3d(0.1 * mass, 0.5 * mass, 0.55 * mass).asDiagonal();
  const double dx = L / n;
  // Body z: keel at z = +0.5 D, deck at -0.5 D (the design waterline is arbitrary here).
  for (int i = 0; i < n; ++i) {
    HullSection s;
    s.x_B = -0.5 * L + (i + 0.5) * dx;
    s.dx = dx;
    s.yz = {{-0.5 * B, 0.5 * D}, {0.5 * B, 0.5 * D}, {0.5 * B, -0.5 * D}, {-0.5 * B, -0.5 * D}};
    // This order runs clockwise in (y, z): the model must not care once normalised, so
    // normalise here as the loader does.
    std::reverse(s.yz.begin(), s.yz.end());
    p.hull.push_back(s);
  }
  return p;
}

TEST(Hydrostatics, BoxHullClosedForm) {
  const double L = 2.0, B = 0.8, D = 0.6, m = 200.0, rho = 1025.0, g = 9.80665;
  const double zg = -0.1;
  const int n = 40;
  const VesselParams p = box_vessel(L, B, D, m, zg, n);
  const HydrostaticSummary hs = compute_hydrostatics(p, FluidProperties{rho, 1.19e-6, g});
  const double T = m / (rho * L * B);
  EXPECT_NEAR(hs.volume, m / rho, 1e-9);
  EXPECT_NEAR(hs.draft, T, 1e-9);
  // The waterline sits at body z = 0.5 D - T, i.e. the reference point at depth T - 0.5 D.
  EXPECT_NEAR(hs.z_ref, T - 0.5 * D, 1e-9);
  EXPECT_NEAR(hs.pitch, 0.0, 1e-9);
  EXPECT_NEAR(hs.roll, 0.0, 1e-9);
  EXPECT_NEAR(hs.waterplane_area, L * B, 1e-9);
  EXPECT_NEAR(hs.wetted_surface, L * (B + 2 * T), 1e-9);
  // KB = T/2 above the keel; G at z_g: BG = (0.5 D - T/2) - z_g.
  const double bg = (0.5 * D - 0.5 * T) - zg;
  const double it = L * B * B * B / 12.0;
  // Midpoint strips: I_L = sum B dx x_i^2 = B L^3/12 - B L dx^2/12.
  const double dx = L / n;
  const double il = B * L * L * L / 12.0 - B * L * dx * dx / 12.0;
  EXPECT_NEAR(hs.i_t, it, 1e-9);
  EXPECT_NEAR(hs.i_l, il, 1e-9);
  EXPECT_NEAR(hs.gm_t, it / (m / rho) - bg, 1e-8);
  EXPECT_NEAR(hs.gm_l, il / (m / rho) - bg, 1e-8);
  EXPECT_NEAR(hs.c33, rho * g * L * B, 1e-6);
  EXPECT_NEAR(hs.t_heave, 2 * kPi * std::sqrt((m + hs.added_mass[2]) / (rho * g * L * B)), 1e-9);
}

TEST(Hydrostatics, TooHeavySinks) {
  const VesselParams p = box_vessel(2.0, 0.8, 0.6, 2000.0, 0.0, 10);  // holds 0.96 m^3
  try {
    compute_hydrostatics(p);
    FAIL() << "expected a sinking hull to throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sinks: needs 1.951 m^3, hull holds 0.96 m^3"),
              std::string::npos)
        << e.what();
  }
}

BodyState at_pose(const HullModel& h, const Eigen::Vector3d& p_NR, const Eigen::Quaterniond& q) {
  BodyState s;
  s.q_NB = q;
  s.p_NC_N = p_NR + q.toRotationMatrix() * h.r_cg_B();
  return s;
}

// The hydrostatics given to HullModel are used as given (the engine passes the
// loader's): none computed, a changed value shows in the model, and the loader's own result
// gives the model of HullModel(p) to the bit.
TEST(HullModel, UsesTheGivenHydrostatics) {
  const VesselParams p = box_vessel(2.0, 0.8, 0.6, 200.0, -0.1, 40);
  const HydrostaticSummary hs = compute_hydrostatics(p);
  HydrostaticSummary changed = hs;
  changed.added_mass[2] *= 2.0;
  changed.d44 += 1.0;
  const std::size_t before = hydrostatics_computations();
  const HullModel given(p, changed);
  const HullModel reused(p, hs);
  EXPECT_EQ(hydrostatics_computations(), before);
  EXPECT_EQ(given.added_mass()[2], changed.added_mass[2]);
  EXPECT_EQ(given.hydrostatics().d44, changed.d44);
  Wrench heave;
  heave.F_B.z() = 100.0;
  EXPECT_NE(given.added_mass_scaled(heave).F_B.z(), reused.added_mass_scaled(heave).F_B.z());
  const HullModel own(p);
  EXPECT_EQ(hydrostatics_computations(), before + 1);
  BodyState s = at_pose(own, Eigen::Vector3d(0.1, 0.0, hs.z_ref + 0.02),
                        Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())));
  s.v_NC_B = Eigen::Vector3d(1.0, 0.2, 0.1);
  s.w_NB_B = Eigen::Vector3d(0.1, 0.05, 0.2);
  Wrench a, b;
  own.compute(s, WaterSurfaceView{}, 0.0, a);
  reused.compute(s, WaterSurfaceView{}, 0.0, b);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.F_B[i], b.F_B[i]);
    EXPECT_EQ(a.M_B[i], b.M_B[i]);
  }
}

TEST(HullModel, BuoyancyBalancesWeightAtEquilibrium) {
  const VesselParams p = box_vessel(2.0, 0.8, 0.6, 200.0, -0.1, 40);
  const HullModel h(p);
  const HydrostaticSummary& hs = h.hydrostatics();
  Wrench w;
  HullDiagnostics d;
  h.compute(at_pose(h, {0, 0, hs.z_ref}, Eigen::Quaterniond::Identity()), {}, 0.0, w, &d);
  const Wrench g = h.gravity(Eigen::Quaterniond::Identity());
  EXPECT_NEAR(w.F_B.z() + g.F_B.z(), 0.0, 1e-9 * p.mass * 9.81);
  EXPECT_NEAR(w.F_B.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.F_B.y(), 0.0, 1e-12);
  EXPECT_NEAR(w.M_B.norm(), 0.0, 1e-9);
  EXPECT_NEAR(d.added_mass_factor, 1.0, 1e-12);
  // Heave stiffness: 1 mm deeper -> extra rho g Awp * 1 mm upward (box: exact).
  h.compute(at_pose(h, {0, 0, hs.z_ref + 1e-3}, Eigen::Quaterniond::Identity()), {}, 0.0, w, &d);
  EXPECT_NEAR(-(w.F_B.z() + g.F_B.z()), hs.c33 * 1e-3, 1e-6 * hs.c33 * 1e-3);
  // Roll stiffness: rho g V GM_T phi for a small heel (the box's GM_T is exact to O(phi^2)).
  const double phi = 1e-4;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()));
  h.compute(at_pose(h, {0, 0, hs.z_ref}, q), {}, 0.0, w, &d);
  EXPECT_NEAR(-w.M_B.x(), hs.c44 * phi, 1e-4 * hs.c44 * phi);
}

TEST(HullModel, CrossFlowDragSwayAndYaw) {
  const VesselParams p = box_vessel(2.0, 0.8, 0.6, 200.0, -0.1, 40);
  const HullModel h(p);
  const HydrostaticSummary& hs = h.hydrostatics();
  BodyState s = at_pose(h, {0, 0, hs.z_ref}, Eigen::Quaterniond::Identity());
  s.v_NC_B = Eigen::Vector3d(0.0, 0.5, 0.0);
  Wrench w;
  h.compute(s, {}, 0.0, w);
  const Wrench g = h.gravity(s.q_NB);
  // Y = -1/2 rho Cd (L T) |v| v (the C_A force -w x A v vanishes with w = 0).
  const double T = hs.draft;
  const double expect = -0.5 * 1025.0 * p.hull_coefficients.cd_sway * 2.0 * T * 0.25;
  EXPECT_NEAR(w.F_B.y(), expect, 1e-9 * std::abs(expect));
  EXPECT_NEAR(w.F_B.z() + g.F_B.z(), 0.0, 1e-6);
  // The same motion as a current from the other side gives the same force.
  s.v_NC_B.setZero();
  WaterSurfaceView water;
  water.current_N = Eigen::Vector3d(0.0, -0.5, 0.0);
  h.compute(s, water, 0.0, w);
  EXPECT_NEAR(w.F_B.y(), expect, 1e-9 * std::abs(expect));
  // Pure yaw: symmetric about midship, no net sway force, yaw moment
  // -1/2 rho Cd T sum |x r| x r x dx.
  s.w_NB_B = Eigen::Vector3d(0.0, 0.0, 0.3);
  h.compute(s, {}, 0.0, w);
  double n_expect = 0.0;
  for (const auto& sec : p.hull) {
    const double u = sec.x_B * 0.3;
    n_expect -= 0.5 * 1025.0 * p.hull_coefficients.cd_sway * T * sec.dx * std::abs(u) * u * sec.x_B;
  }
  EXPECT_NEAR(w.F_B.y(), 0.0, 1e-9);
  EXPECT_NEAR(w.M_B.z(), n_expect, 1e-9 * std::abs(n_expect));
}

TEST(HullModel, LongWaveLiftsLikeDeeperWater) {
  // A very long regular wave (period 200 s, wavelength 62 km) is locally a raised surface:
  // eta > 0 (up) must give more buoyancy, C33 eta, exactly as if the hull sat eta deeper.
  const VesselParams p = box_vessel(2.0, 0.8, 0.6, 200.0, -0.1, 40);
  const HullModel h(p);
  const HydrostaticSummary& hs = h.hydrostatics();
  const WaveComponent c{0.01, 2 * kPi / 200.0, 0.0, 0.0, 0.0};
  const WaveField field = WaveField::from_components(std::span<const WaveComponent>(&c, 1));
  WaterSurfaceView water;
  water.waves = &field;
  Wrench w, w0;
  const BodyState s = at_pose(h, {0, 0, hs.z_ref}, Eigen::Quaterniond::Identity());
  h.compute(s, water, 0.0, w);  // eta = a cos(0) = 0.01 m
  h.compute(s, {}, 0.0, w0);
  EXPECT_NEAR(w0.F_B.z() - w.F_B.z(), hs.c33 * 0.01, 1e-3 * hs.c33 * 0.01);
}

TEST(HullModel, AddedMassScalingAndFrameTerms) {
  VesselParams p = box_vessel(2.0, 0.8, 0.6, 200.0, -0.1, 20);
  p.hull_coefficients.added_mass = std::array<double, 6>{20, 100, 300, 5, 50, 40};
  const HullModel h(p);
  Wrench net;
  net.F_B = Eigen::Vector3d(220, 300, 500);
  net.M_B = Eigen::Vector3d(25, 150, 95);
  const Wrench s = h.added_mass_scaled(net, 1.0);
  const Eigen::Vector3d I = p.inertia_cg_B.diagonal();
  EXPECT_NEAR(s.F_B.x(), 220 * 200.0 / 220.0, 1e-12);
  EXPECT_NEAR(s.F_B.y(), 300 * 200.0 / 300.0, 1e-12);
  EXPECT_NEAR(s.F_B.z(), 500 * 200.0 / 500.0, 1e-12);
  EXPECT_NEAR(s.M_B.x(), 25 * I.x() / (I.x() + 5), 1e-12);
  EXPECT_NEAR(s.M_B.y(), 150 * I.y() / (I.y() + 50), 1e-12);
  EXPECT_NEAR(s.M_B.z(), 95 * I.z() / (I.z() + 40), 1e-12);
  // Out of the water (f = 0) nothing is scaled.
  const Wrench s0 = h.added_mass_scaled(net, 0.0);
  EXPECT_EQ(s0.F_B, net.F_B);
  EXPECT_EQ(s0.M_B, net.M_B);
  // Planar check of the frame terms (derivation in hull.cpp): an integrator of m (v_dot +
  // w x v) = scaled(G), G = -C_A nu + frame_terms, must reproduce Fossen's
  // (m + A11) u_dot = (m + A22) v r and (m + A22) v_dot = -(m + A11) u r (no other forces).
  const Eigen::Vector3d v(1.2, 0.3, 0.0), w(0.0, 0.0, 0.4);
  const Wrench ft = h.frame_terms(v, w, 1.0);
  const double r = w.z();
  EXPECT_NEAR(ft.F_B.x(), 20.0 * (-r * v.y()), 1e-12);  // A11 (w x v)_x
  EXPECT_NEAR(ft.F_B.y(), 100.0 * (r * v.x()), 1e-12);  // A22 (w x v)_y
  const double m = 200.0;
  // Hull C_A force for this motion (no water contact terms matter for the planar identity):
  const Eigen::Vector3d ca = -w.cross(Eigen::Vector3d(20.0 * v.x(), 100.0 * v.y(), 0.0));
  const double vdot_x = (ca.x() + ft.F_B.x()) / (m + 20.0) + r * v.y();
  const double vdot_y = (ca.y() + ft.F_B.y()) / (m + 100.0) - r * v.x();
  EXPECT_NEAR(vdot_x, (m + 100.0) * v.y() * r / (m + 20.0), 1e-12);
  EXPECT_NEAR(vdot_y, -(m + 20.0) * v.x() * r / (m + 100.0), 1e-12);
}

TEST(HullModel, ComputeDoesNotAllocate) {
  const VesselParams p = box_vessel(2.0, 0.8, 0.6, 200.0, -0.1, 40);
  const HullModel h(p);
  const WaveComponent c{0.1, 1.5, 0.0, 0.3, 0.2};
  const WaveField field = WaveField::from_components(std::span<const WaveComponent>(&c, 1));
  WaterSurfaceView water;
  water.waves = &field;
  BodyState s = at_pose(h, {0, 0, h.hydrostatics().z_ref}, Eigen::Quaterniond::Identity());
  s.v_NC_B = Eigen::Vector3d(1.0, 0.1, 0.05);
  s.w_NB_B = Eigen::Vector3d(0.01, 0.02, 0.1);
  Wrench w;
  HullDiagnostics d;
  const long before = g_allocs.load();
  for (int i = 0; i < 100; ++i) h.compute(s, water, 0.01 * i, w, &d);
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_TRUE(w.F_B.allFinite());
}

}  // namespace
}  // namespace usvsim::hydro
