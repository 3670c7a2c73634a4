// Frames, cameras, meshes and the font: the renderer's CPU side, no GL context needed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "render/test_scene.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/render/camera.hpp"
#include "usvsim/render/font.hpp"
#include "usvsim/render/frames.hpp"
#include "usvsim/render/mesh.hpp"

namespace usvsim::render {
namespace {

using test::mesh_volume;
using usvsim::hydro::kPi;

TEST(RenderFrames, NedToGlAxes) {
  const Eigen::Matrix4d c = gl_from_ned();
  auto map = [&](double x, double y, double z) {
    return Eigen::Vector3d((c * Eigen::Vector4d(x, y, z, 1.0)).head<3>());
  };
  EXPECT_TRUE(map(1, 0, 0).isApprox(Eigen::Vector3d(0, 0, -1)));  // north -> -z_GL (into screen)
  EXPECT_TRUE(map(0, 1, 0).isApprox(Eigen::Vector3d(1, 0, 0)));   // east -> +x_GL (right)
  EXPECT_TRUE(map(0, 0, 1).isApprox(Eigen::Vector3d(0, -1, 0)));  // down -> -y_GL
  const Eigen::Matrix3d r = c.block<3, 3>(0, 0);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);  // a rotation: handedness kept
  EXPECT_TRUE((r * r.transpose()).isIdentity(1e-15));
  EXPECT_TRUE(c.col(3).isApprox(Eigen::Vector4d(0, 0, 0, 1)));
}

TEST(RenderFrames, RotationZyxFollowsFossen) {
  // Yaw 90 deg: the bow (body x) points east.
  EXPECT_TRUE((rotation_ned_from_body(0, 0, kPi / 2) * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // Pitch > 0: bow up (negative NED z).
  EXPECT_LT((rotation_ned_from_body(0, 0.2, 0) * Eigen::Vector3d::UnitX()).z(), 0.0);
  // Roll > 0: starboard (body y) down.
  EXPECT_GT((rotation_ned_from_body(0.2, 0, 0) * Eigen::Vector3d::UnitY()).z(), 0.0);
  // Same as Eigen's composition Rz * Ry * Rx.
  const double r = 0.3, p = -0.4, y = 2.1;
  const Eigen::Matrix3d ref = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  EXPECT_TRUE(rotation_ned_from_body(r, p, y).isApprox(ref, 1e-14));
}

TEST(RenderCamera, LookAtPutsTheTargetStraightAhead) {
  const Eigen::Vector3d eye(1, 2, 3), target(4, -2, 3), up(0, 1, 0);
  const Eigen::Matrix4d v = look_at(eye, target, up);
  const Eigen::Vector4d t = v * Eigen::Vector4d(target.x(), target.y(), target.z(), 1.0);
  EXPECT_NEAR(t.x(), 0.0, 1e-12);
  EXPECT_NEAR(t.y(), 0.0, 1e-12);
  EXPECT_NEAR(t.z(), -5.0, 1e-12);  // distance 5, in front (-z in eye space)
}

TEST(RenderCamera, ChaseHeadingFollowsWithFirstOrderLag) {
  CameraOptions o;
  o.chase_heading_tau = 2.0;
  CameraRig rig(o);
  VesselPose pose;
  rig.update(pose, 0.0, 16.0 / 9.0);  // first frame: snaps to yaw 0
  pose.yaw = 1.0;
  CameraView v;
  for (int k = 1; k <= 20; ++k) v = rig.update(pose, 0.1 * k, 16.0 / 9.0);  // t = 2 s = tau
  // After one time constant the camera heading has covered 1 - 1/e of the step.
  const Eigen::Vector3d back = v.target_N - v.eye_N;
  const double cam_yaw = std::atan2(back.y(), back.x());
  EXPECT_NEAR(cam_yaw, 1.0 - std::exp(-1.0), 1e-9);
  // Going back in time (a new run, a seek) snaps to the vessel's heading.
  v = rig.update(pose, 0.0, 16.0 / 9.0);
  const Eigen::Vector3d b2 = v.target_N - v.eye_N;
  EXPECT_NEAR(std::atan2(b2.y(), b2.x()), 1.0, 1e-12);
  EXPECT_NEAR(v.eye_N.z(), -o.chase_height, 1e-12);  // above the water
}

TEST(RenderCamera, HeadingWrapsTheShortWay) {
  CameraOptions o;
  CameraRig rig(o);
  VesselPose pose;
  pose.yaw = kPi - 0.05;
  rig.update(pose, 0.0, 1.0);
  pose.yaw = -kPi + 0.05;  // 0.1 rad further, across the +-pi cut
  const CameraView v = rig.update(pose, 0.1, 1.0);
  const Eigen::Vector3d d = v.target_N - v.eye_N;
  const double yaw = std::atan2(d.y(), d.x());
  EXPECT_LT(std::abs(std::remainder(yaw - (kPi - 0.05), 2 * kPi)), 0.1);
}

// --- Hull mesh -------------------------------------------------------------------------

// Closed and consistently oriented: every directed edge appears once and its reverse once.
bool closed_and_oriented(const Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = m.indices[t + static_cast<std::size_t>(k)];
      const std::uint32_t b = m.indices[t + static_cast<std::size_t>((k + 1) % 3)];
      if (a != b) ++edges[{a, b}];
    }
  }
  for (const auto& [e, n] : edges) {
    if (n != 1) return false;
    const auto it = edges.find({e.second, e.first});
    if (it == edges.end() || it->second != 1) return false;
  }
  return true;
}

double polygon_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * std::abs(a);
}

// The test hull's sections differ only by their beam (y scaled, z fixed), so the area varies
// linearly between stations and the lofted volume is exactly the trapezoid rule over them.
TEST(RenderMesh, HullIsClosedWithTheSectionsVolume) {
  const auto hull = test::test_hull();
  const Mesh m = build_hull_mesh(hull);
  EXPECT_TRUE(closed_and_oriented(m));
  double v = 0.0;
  for (std::size_t i = 0; i + 1 < hull.size(); ++i)
    v += 0.5 * (polygon_area(hull[i].yz) + polygon_area(hull[i + 1].yz)) *
         (hull[i + 1].x_B - hull[i].x_B);
  EXPECT_NEAR(mesh_volume(m), v, 1e-5 * v);  // float vertex positions
}

TEST(RenderMesh, HullAcceptsMixedOrientationsCountsAndAPointedBow) {
  std::vector<hydro::HullSection> h;
  // Transom: a rectangle given clockwise with a repeated closing vertex.
  h.push_back({-1.0, 0.1, {{-0.4, -0.2}, {0.4, -0.2}, {0.4, 0.2}, {-0.4, 0.2}, {-0.4, -0.2}}});
  // Midship: a counter-clockwise octagon (different vertex count).
  std::vector<Eigen::Vector2d> oct;
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * kPi * k / 8;
    oct.emplace_back(0.5 * std::cos(a), 0.25 * std::sin(a));
  }
  h.push_back({0.0, 0.1, oct});
  h.push_back({1.0, 0.1, {{0.0, 0.0}}});  // stem: a point
  const Mesh m = build_hull_mesh(h);
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_GT(mesh_volume(m), 0.0);
  // Every section's own vertices are in the mesh (its corners are kept).
  for (const auto& q : oct) {
    const bool found = std::any_of(m.positions.begin(), m.positions.end(), [&](const auto& p) {
      return std::abs(p.x()) < 1e-6f &&
             (p.template tail<2>().template cast<double>() - q).norm() < 1e-6;
    });
    EXPECT_TRUE(found) << q.transpose();
  }
}

TEST(RenderMesh, BadHullIsAClearError) {
  std::vector<hydro::HullSection> one = {{0.0, 0.1, {{0, 0}, {1, 0}, {0, 1}}}};
  EXPECT_THROW(build_hull_mesh(one), std::invalid_argument);
  std::vector<hydro::HullSection> empty = {{0.0, 0.1, {{0, 0}, {1, 0}, {0, 1}}}, {1.0, 0.1, {}}};
  try {
    build_hull_mesh(empty);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("section 1"), std::string::npos) << e.what();
  }
}

TEST(RenderMesh, EarClippingCoversAConcavePolygon) {
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};
  for (bool reversed : {false, true}) {
    std::vector<Eigen::Vector2d> p = l;
    if (reversed) std::reverse(p.begin(), p.end());
    const auto idx = triangulate_polygon(p);
    ASSERT_EQ(idx.size(), 3 * (p.size() - 2));
    double area = 0.0;
    for (std::size_t t = 0; t < idx.size(); t += 3) {
      const auto &a = p[idx[t]], &b = p[idx[t + 1]], &c = p[idx[t + 2]];
      area += std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x()) / 2;
    }
    EXPECT_NEAR(area, 6.0, 1e-12);  // no overlap, nothing missing
  }
}

TEST(RenderMesh, QuayIsAClosedPrism) {
  QuayVisual q{{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}, -1.0, 2.0};
  const Mesh m = build_quay_mesh(q);
  EXPECT_EQ(m.positions.size(), 12u);
  EXPECT_NEAR(
      mesh_volume(Mesh{m.positions,
                       [&] {
                         // close the bottom too for the volume check
                         auto idx = m.indices;
                         const auto cap = triangulate_polygon(q.outline_N);
                         for (std::size_t t = 0; t < cap.size(); t += 3)
                           idx.insert(idx.end(), {cap[t] + 6, cap[t + 2] + 6, cap[t + 1] + 6});
                         return idx;
                       }()}),
      6.0 * 3.0, 1e-4);
  EXPECT_THROW(build_quay_mesh(QuayVisual{{{0, 0}, {1, 0}}, -1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(build_quay_mesh(QuayVisual{q.outline_N, 2.0, 1.0}), std::invalid_argument);
}

// --- Font -------------------------------------------------------------------------------

TEST(RenderFont, EveryPrintableCharacterHasADistinctGlyph) {
  const auto& g = font::glyphs();
  std::set<std::string> seen;
  for (int c = 0; c < font::kCount; ++c) {
    std::string all;
    for (const char* row : g[static_cast<std::size_t>(c)]) {
      ASSERT_EQ(std::string(row).size(), static_cast<std::size_t>(font::kGlyphW)) << char(c + 32);
      ASSERT_EQ(std::string(row).find_first_not_of(".#"), std::string::npos) << char(c + 32);
      all += row;
    }
    const bool blank = all.find('#') == std::string::npos;
    EXPECT_EQ(blank, c == 0) << "glyph '" << char(c + 32) << "'";
    EXPECT_TRUE(seen.insert(all).second) << "glyph '" << char(c + 32) << "' repeats another";
  }
  const auto atlas = font::atlas();
  EXPECT_EQ(atlas.size(), static_cast<std::size_t>(font::kAtlasW * font::kAtlasH));
}

}  // namespace
}  // namespace usvsim::render
