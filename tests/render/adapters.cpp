// From the engine's assets to what the renderer draws: the V2500 asset's hull and thrusters,
// the Derde Haven map's quays, a Dubins path as a polyline.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/test_scene.hpp"
#include "usvsim/map.hpp"
#include "usvsim/path.hpp"
#include "usvsim/render/adapters.hpp"
#include "usvsim/render/mesh.hpp"
#include "usvsim/vessel_asset.hpp"

namespace usvsim::render {
namespace {

using test::mesh_volume;

const std::filesystem::path kRoot(USVSIM_SOURCE_DIR);

TEST(RenderAdapters, V2500HullAndThrusters) {
  const hydro::VesselParams p = load_vessel(kRoot / "assets/vessels/v2500.yaml");
  const VesselVisual v = vessel_visual(p);
  ASSERT_EQ(v.hull.size(), p.hull.size());
  ASSERT_EQ(v.thrusters.size(), p.thrusters.size());
  for (std::size_t i = 0; i < p.thrusters.size(); ++i) {
    EXPECT_EQ(v.thrusters[i].p_B, p.thrusters[i].position_B);
    EXPECT_EQ(v.thrusters[i].max_forward, p.thrusters[i].max_thrust);
    EXPECT_EQ(v.thrusters[i].max_reverse, -p.thrusters[i].min_thrust);
  }
  // The drawn hull encloses the strips' volume: the loft joins the stations where the strips
  // are prisms dx long around them, so the two differ by about the end strips' half-lengths
  // (1/N of the volume for N sections, here 32), allowed 5 %.
  const Mesh m = build_hull_mesh(v.hull);
  EXPECT_NEAR(mesh_volume(m), p.hydrostatics.full_volume, 0.05 * p.hydrostatics.full_volume);
}

TEST(RenderAdapters, DerdeHavenQuays) {
  const HarbourMap map = load_map(kRoot / "assets/maps/derde_haven.yaml");
  const auto q = quay_visuals(map, -1.2, 4.0);
  ASSERT_EQ(q.size(), map.quays.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    ASSERT_EQ(q[i].outline_N.size(), map.quays[i].vertices_N.size());
    EXPECT_EQ(q[i].outline_N[0].x(), map.quays[i].vertices_N[0].x());
    EXPECT_EQ(q[i].top_z_N, -1.2);
    EXPECT_NO_THROW(build_quay_mesh(q[i]));
  }
}

TEST(RenderAdapters, PathPolylineLiesOnThePath) {
  Path path(Pose2N{1.0, 2.0, 0.3});
  path.line(10.0).right(5.0, std::numbers::pi / 2).line(4.0);
  const auto pts = path_polyline(path, 0.5);
  ASSERT_GE(pts.size(), 4u);
  EXPECT_NEAR(pts.front().x(), 1.0, 1e-12);
  EXPECT_NEAR((pts.back() - Eigen::Vector2d(path.end().x, path.end().y)).norm(), 0.0, 1e-9);
  const Segment& arc = path.segments()[1];
  int on_arc = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    EXPECT_LE((pts[i] - pts[i - 1]).norm(), 10.0 + 1e-9);
    const double r = (pts[i] - arc.centre_N).norm();
    if (std::abs(r - 5.0) < 1e-9) ++on_arc;
  }
  // The quarter circle (7.85 m) in steps of at most 0.5 m: at least 16 points on it.
  EXPECT_GE(on_arc, 16);
}

}  // namespace
}  // namespace usvsim::render
