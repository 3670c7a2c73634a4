// Exact clearance of a path from the quays (clearance.hpp) and the plane predicates under it
// (planar.hpp): quays thinner than any sampling step, arcs against edges, the first offending
// point.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "usvsim/clearance.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/map.hpp"
#include "usvsim/path.hpp"
#include "usvsim/planar.hpp"

namespace {

using usvsim::hydro::kPi;
using V = Eigen::Vector2d;

usvsim::HarbourMap map_of(std::initializer_list<usvsim::Polygon> quays) {
  usvsim::HarbourMap m;
  m.quays = quays;
  return m;
}

// A quay wall 1 cm thick across x = 0 .. 0.01, from y = -50 to 50.
const usvsim::Polygon kThinWall{"thin", {{0, -50}, {0.01, -50}, {0.01, 50}, {0, 50}}};

TEST(PlaneSegments, CrossTouchAndMiss) {
  EXPECT_TRUE(usvsim::segments_intersect(V(0, 0), V(2, 2), V(0, 2), V(2, 0)));   // cross
  EXPECT_TRUE(usvsim::segments_intersect(V(0, 0), V(2, 0), V(1, 0), V(1, 5)));   // T touch
  EXPECT_TRUE(usvsim::segments_intersect(V(0, 0), V(2, 0), V(2, 0), V(3, 0)));   // end to end
  EXPECT_FALSE(usvsim::segments_intersect(V(0, 0), V(2, 0), V(3, 0), V(4, 0)));  // collinear gap
  EXPECT_FALSE(usvsim::segments_intersect(V(0, 0), V(2, 0), V(1, 1e-6), V(1, 5)));
  // The same configurations at a kilometre from the origin: the tolerance is relative.
  const V o(1000.0, -2000.0);
  EXPECT_TRUE(usvsim::segments_intersect(o + V(0, 0), o + V(2, 0), o + V(1, 0), o + V(1, 5)));
  EXPECT_FALSE(usvsim::segments_intersect(o + V(0, 0), o + V(2, 0), o + V(1, 1e-6), o + V(1, 5)));
  EXPECT_DOUBLE_EQ(usvsim::segment_distance(V(0, 0), V(2, 0), V(1, 3), V(5, 3)), 3.0);
  EXPECT_DOUBLE_EQ(usvsim::segment_distance(V(0, 0), V(2, 0), V(3, -1), V(3, 1)), 1.0);
  EXPECT_EQ(usvsim::segment_distance(V(0, 0), V(2, 2), V(0, 2), V(2, 0)), 0.0);
}

TEST(QuayClearanceGeometry, ALineThroughAThinQuayCrossesIt) {
  const auto m = map_of({kThinWall});
  // Northward along y = 3 from x = -10 to 10: through the 1 cm wall at x = 0.
  usvsim::Path p(usvsim::Pose2N{-10, 3, 0.0});
  p.line(20);
  const auto c = usvsim::min_clearance(p, m);
  EXPECT_EQ(c.min_distance, 0.0);
  EXPECT_NEAR(c.where_N.x(), 0.0, 1e-9);
  const auto v = usvsim::first_clearance_violation(p, m, 0.0);
  ASSERT_TRUE(v);
  ASSERT_TRUE(v->crossing_N);
  EXPECT_NEAR(v->crossing_N->x(), 0.0, 1e-9);
  EXPECT_NEAR(v->crossing_N->y(), 3.0, 1e-9);
  EXPECT_NEAR(v->s, 10.0, 1e-9);
  // With a clearance, the first point closer than it lies that far before the wall.
  const auto w = usvsim::first_clearance_violation(p, m, 2.5);
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->s, 7.5, 1e-9);
  EXPECT_EQ(w->distance, 0.0);
  ASSERT_TRUE(w->crossing_N);
}

TEST(QuayClearanceGeometry, AnArcThroughAThinQuayCrossesIt) {
  const auto m = map_of({kThinWall});
  // From (-10, 0) heading north, a right half-turn of radius 10 about (-10, 10): its
  // point furthest north, (0, 10), touches the wall's face x = 0.
  usvsim::Path p(usvsim::Pose2N{-10.0, 0.0, 0.0});
  p.right(10.0, kPi);
  EXPECT_NEAR(usvsim::min_clearance(p, m).min_distance, 0.0, 1e-12);
  // Radius 9.99 about (-10, 9.99): it reaches x = -0.01, 1 cm short of the wall.
  usvsim::Path r(usvsim::Pose2N{-10.0, 0.0, 0.0});
  r.right(9.99, kPi);
  EXPECT_NEAR(usvsim::min_clearance(r, m).min_distance, 0.01, 1e-12);
  EXPECT_FALSE(usvsim::first_clearance_violation(r, m, 0.01 - 1e-9));
  EXPECT_TRUE(usvsim::first_clearance_violation(r, m, 0.01 + 1e-9));
  // A bigger radius crosses the 1 cm wall (in at x = 0, out past x = 0.01 and back).
  usvsim::Path t(usvsim::Pose2N{-10.0, 0.0, 0.0});
  t.right(10.5, kPi);
  const auto v = usvsim::first_clearance_violation(t, m, 0.0);
  ASSERT_TRUE(v);
  ASSERT_TRUE(v->crossing_N);
  EXPECT_NEAR(v->crossing_N->x(), 0.0, 1e-9);
  // Entry on the circle about (-10, 10.5) of radius 10.5 at x = 0: y = 10.5 - sqrt(10.5^2 - 10^2).
  EXPECT_NEAR(v->crossing_N->y(), 10.5 - std::sqrt(10.5 * 10.5 - 100.0), 1e-9);
}

// The closed-form distance of an arc to an edge agrees with a dense sampling of the arc, for
// edges in every position about the circle (inside, outside, crossing, beyond its ends).
TEST(QuayClearanceGeometry, ArcDistanceMatchesDenseSampling) {
  usvsim::Path p(usvsim::Pose2N{0.0, 0.0, 0.3});
  p.left(7.0, 2.0);  // 115 deg of a circle of radius 7
  const usvsim::Segment& seg = p.segments().front();
  for (int k = 0; k < 40; ++k) {
    const double a = 0.37 * k, r0 = 1.0 + 0.5 * k;
    const V c = seg.centre_N;
    usvsim::Polygon tri{"t",
                        {c + r0 * V(std::cos(a), std::sin(a)),
                         c + (r0 + 2.0) * V(std::cos(a + 0.4), std::sin(a + 0.4)),
                         c + (r0 + 1.0) * V(std::cos(a - 0.5), std::sin(a - 0.5))}};
    const double exact = usvsim::piece_distance_to_quay(seg, 0.0, seg.length, tri);
    // Sampled every 1e-4 m: the sampled minimum exceeds the exact one by at most 5e-5 m.
    double sampled = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(seg.length / 1e-4);
    for (int i = 0; i <= n; ++i) {
      const usvsim::Pose2N q = seg.pose_at(seg.length * i / n);
      const V pt(q.x, q.y);
      const double d =
          usvsim::point_in_polygon(pt, tri) ? 0.0 : usvsim::distance_to_boundary(pt, tri);
      sampled = std::min(sampled, d);
    }
    EXPECT_LE(exact, sampled + 1e-12) << "k = " << k;
    EXPECT_GE(exact, sampled - 5e-5 - 1e-12) << "k = " << k;
  }
}

TEST(QuayClearanceGeometry, FirstViolationAlongThePath) {
  usvsim::HarbourMap m;
  m.quays.push_back({"a", {{0, 10}, {10, 10}, {10, 20}, {0, 20}}});    // y 10..20
  m.quays.push_back({"b", {{0, -20}, {10, -20}, {10, -5}, {0, -5}}});  // y -20..-5
  // Eastward along x = 5 from y = -30 (inside b from y = -20) to y = 30 (through a).
  usvsim::Path p(usvsim::Pose2N{5, -30, kPi / 2});
  p.line(60);
  // The first offending point is where the path comes within 2 m of quay b (y = -22).
  const auto v = usvsim::first_clearance_violation(p, m, 2.0);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->quay, 1u);
  EXPECT_NEAR(v->where_N.y(), -22.0, 1e-9);
  EXPECT_NEAR(v->s, 8.0, 1e-9);
  ASSERT_TRUE(v->crossing_N);
  EXPECT_NEAR(v->crossing_N->y(), -20.0, 1e-9);
  EXPECT_NEAR(v->crossing_s, 10.0, 1e-9);
  // A path between the two keeps 5 m at its ends: 5 m is kept, 5 m + 1 nm is not.
  usvsim::Path q(usvsim::Pose2N{5, 0, kPi / 2});
  q.line(5);  // y 0 .. 5
  EXPECT_FALSE(usvsim::first_clearance_violation(q, m, 5.0 - 1e-9));
  const auto w = usvsim::first_clearance_violation(q, m, 5.0 + 1e-9);
  ASSERT_TRUE(w);
  EXPECT_FALSE(w->crossing_N);
  EXPECT_NEAR(w->distance, 5.0, 1e-12);
  // No quays: nothing to violate.
  EXPECT_FALSE(usvsim::first_clearance_violation(p, usvsim::HarbourMap{}, 100.0));
}

}  // namespace
