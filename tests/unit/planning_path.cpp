// Path segments, route fillets, and the progress-tracking cross-track-error query.
#include "usvsim/path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include "usvsim/hydro/units.hpp"

namespace {

using usvsim::Path;
using usvsim::PathTracker;
using usvsim::Pose2N;
using usvsim::SegmentType;
using usvsim::wrap_pi;

using usvsim::hydro::kPi;
// Geometry from a handful of trigonometric evaluations on O(100 m) values: 1e-9 m is far
// above rounding and far below any construction error worth catching.
constexpr double kTol = 1e-9;

// Position and heading continuity between consecutive segments (G1).
void expect_g1(const Path& p) {
  const auto& s = p.segments();
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    EXPECT_NEAR(s[k].end.x, s[k + 1].start.x, kTol) << "segment " << k;
    EXPECT_NEAR(s[k].end.y, s[k + 1].start.y, kTol) << "segment " << k;
    EXPECT_NEAR(wrap_pi(s[k].end.psi - s[k + 1].start.psi), 0.0, kTol) << "segment " << k;
    EXPECT_NEAR(s[k].s0 + s[k].length, s[k + 1].s0, kTol);
  }
}

// Distance from a point to the infinite line through a with heading psi.
double line_distance(const Eigen::Vector2d& c, const Eigen::Vector2d& a, double psi) {
  return std::abs(-(c.x() - a.x()) * std::sin(psi) + (c.y() - a.y()) * std::cos(psi));
}

TEST(Path, SegmentsAndCurvatureSign) {
  Path p(Pose2N{0, 0, 0});
  p.line(10).right(5, kPi / 2).left(5, kPi / 2);
  ASSERT_EQ(p.segments().size(), 3u);
  const auto& r = p.segments()[1];
  EXPECT_EQ(r.type, SegmentType::RightArc);
  EXPECT_NEAR(r.curvature(), 1.0 / 5.0, kTol);  // + = right turn
  EXPECT_NEAR(r.centre_N.x(), 10.0, kTol);      // centre to starboard (east) of a north heading
  EXPECT_NEAR(r.centre_N.y(), 5.0, kTol);
  EXPECT_NEAR(r.end.psi, kPi / 2, kTol);  // right turn: psi increases, north -> east
  const auto& l = p.segments()[2];
  EXPECT_NEAR(l.curvature(), -1.0 / 5.0, kTol);
  EXPECT_NEAR(wrap_pi(l.end.psi), 0.0, kTol);  // left turn back to north
  EXPECT_NEAR(p.length(), 10 + 5 * kPi, kTol);
  EXPECT_NEAR(p.curvature_at(12.0), 0.2, kTol);
  EXPECT_NEAR(p.curvature_at(10 + 2.5 * kPi + 1.0), -0.2, kTol);
  EXPECT_NEAR(p.max_abs_curvature(0.0, 9.0), 0.0, kTol);
  EXPECT_NEAR(p.max_abs_curvature(9.0, 11.0), 0.2, kTol);
  expect_g1(p);
  // Beyond the ends the path extends straight.
  const Pose2N before = p.pose_at(-3.0);
  EXPECT_NEAR(before.x, -3.0, kTol);
  const Pose2N after = p.pose_at(p.length() + 2.0);
  EXPECT_NEAR(after.x, p.end().x + 2.0, kTol);
  EXPECT_NEAR(after.y, p.end().y, kTol);
}

TEST(Path, NinetyDegreeFilletIsTangentToBothLegs) {
  // North 100 m, then east 100 m: a right turn of 90 deg; tangent length R tan(45) = R.
  const double R = 10.0;
  const auto rp = usvsim::build_route_path({{0, 0}, {100, 0}, {100, 100}}, R);
  const auto& segs = rp.path.segments();
  ASSERT_EQ(segs.size(), 3u);
  EXPECT_TRUE(rp.warnings.empty());
  EXPECT_EQ(segs[0].type, SegmentType::Line);
  EXPECT_EQ(segs[1].type, SegmentType::RightArc);
  EXPECT_EQ(segs[2].type, SegmentType::Line);
  EXPECT_NEAR(segs[0].length, 90.0, kTol);
  EXPECT_NEAR(segs[1].radius, R, kTol);
  EXPECT_NEAR(segs[1].angle(), kPi / 2, kTol);
  EXPECT_NEAR(segs[1].centre_N.x(), 90.0, kTol);
  EXPECT_NEAR(segs[1].centre_N.y(), 10.0, kTol);
  // The centre is R from both legs (tangency), the arc ends on the second leg.
  EXPECT_NEAR(line_distance(segs[1].centre_N, {0, 0}, 0.0), R, kTol);
  EXPECT_NEAR(line_distance(segs[1].centre_N, {100, 0}, kPi / 2), R, kTol);
  EXPECT_NEAR(segs[1].end.x, 100.0, kTol);
  EXPECT_NEAR(segs[1].end.y, 10.0, kTol);
  EXPECT_NEAR(rp.path.end().x, 100.0, kTol);
  EXPECT_NEAR(rp.path.end().y, 100.0, kTol);
  EXPECT_NEAR(rp.path.length(), 200.0 - 2 * R + kPi / 2 * R, kTol);
  expect_g1(rp.path);
  ASSERT_EQ(rp.corners.size(), 1u);
  EXPECT_NEAR(rp.corners[0].turn, kPi / 2, kTol);
  EXPECT_FALSE(rp.corners[0].reduced);
}

TEST(Path, AcuteFilletGeometry) {
  // East 100 m, then back towards the west-south-west: a left turn of 150 deg (legs 30 deg
  // apart). Tangent points R tan(75 deg) from the corner along each leg.
  const double R = 8.0;
  const double out_psi = kPi / 2 - 5 * kPi / 6;  // east (90 deg) turned left by 150 deg
  const Eigen::Vector2d c{0, 100};
  const Eigen::Vector2d end{c.x() + 100 * std::cos(out_psi), c.y() + 100 * std::sin(out_psi)};
  const auto rp = usvsim::build_route_path({{0, 0}, c, end}, R);
  ASSERT_EQ(rp.path.segments().size(), 3u);
  const auto& arc = rp.path.segments()[1];
  EXPECT_EQ(arc.type, SegmentType::LeftArc);
  EXPECT_NEAR(arc.angle(), 5 * kPi / 6, kTol);
  const double T = R * std::tan(5 * kPi / 12);
  EXPECT_NEAR(rp.corners[0].tangent_length, T, kTol);
  EXPECT_NEAR(arc.start.y, 100.0 - T, kTol);
  EXPECT_NEAR(std::hypot(arc.end.x - c.x(), arc.end.y - c.y()), T, kTol);
  EXPECT_NEAR(line_distance(arc.centre_N, {0, 0}, kPi / 2), R, kTol);
  EXPECT_NEAR(line_distance(arc.centre_N, c, out_psi), R, kTol);
  EXPECT_NEAR(wrap_pi(arc.end.psi - out_psi), 0.0, kTol);
  expect_g1(rp.path);
}

TEST(Path, TightCornerShrinksTheRadiusWithAWarning) {
  // A 90 deg corner with 5 m legs cannot take R = 10 (needs 10 m of each leg).
  const auto rp = usvsim::build_route_path({{0, 0}, {5, 0}, {5, 5}}, 10.0);
  ASSERT_EQ(rp.warnings.size(), 1u);
  EXPECT_NE(rp.warnings[0].find("waypoint 1"), std::string::npos) << rp.warnings[0];
  ASSERT_EQ(rp.corners.size(), 1u);
  EXPECT_TRUE(rp.corners[0].reduced);
  EXPECT_NEAR(rp.corners[0].radius, 5.0, kTol);
  expect_g1(rp.path);
  EXPECT_NEAR(rp.path.end().x, 5.0, kTol);
  EXPECT_NEAR(rp.path.end().y, 5.0, kTol);
  // Two corners sharing a short leg: max-min fair split keeps the small one whole.
  // Corner 1: 90 deg (T = R = 4); corner 2: 150 deg (T = 4 tan 75 = 14.9) on a 12 m leg.
  const double psi3 = kPi / 2 + 5 * kPi / 6;
  const auto rp2 = usvsim::build_route_path(
      {{0, 0}, {20, 0}, {20, 12}, {20 + 30 * std::cos(psi3), 12 + 30 * std::sin(psi3)}}, 4.0);
  ASSERT_EQ(rp2.corners.size(), 2u);
  EXPECT_FALSE(rp2.corners[0].reduced);
  EXPECT_TRUE(rp2.corners[1].reduced);
  EXPECT_NEAR(rp2.corners[1].tangent_length, 12.0 - 4.0, kTol);
  expect_g1(rp2.path);
}

TEST(Path, ImpossibleRoutesAreErrors) {
  EXPECT_THROW((void)usvsim::build_route_path({{0, 0}}, 5.0), usvsim::PathError);
  try {
    (void)usvsim::build_route_path({{0, 0}, {10, 0}, {10, 0}}, 5.0);
    ADD_FAILURE() << "coincident waypoints accepted";
  } catch (const usvsim::PathError& e) {
    EXPECT_EQ(e.waypoint(), 2u);
  }
  try {
    (void)usvsim::build_route_path({{0, 0}, {10, 0}, {5, 0}}, 5.0);  // 180 deg reversal
    ADD_FAILURE() << "reversal accepted";
  } catch (const usvsim::PathError& e) {
    EXPECT_EQ(e.waypoint(), 1u);
    EXPECT_NE(std::string(e.what()).find("reverses"), std::string::npos);
  }
  // 179 deg on 0.1 m legs would need a radius of 1e-3 m: below the 0.5 m minimum.
  const double psi = kPi * 179.0 / 180.0;
  EXPECT_THROW((void)usvsim::build_route_path(
                   {{0, 0}, {0.1, 0}, {0.1 + 0.1 * std::cos(psi), 0.1 * std::sin(psi)}}, 5.0),
               usvsim::PathError);
}

TEST(Path, CollinearWaypointsGiveOneStraight) {
  const auto rp = usvsim::build_route_path({{0, 0}, {10, 0}, {30, 0}}, 5.0);
  ASSERT_EQ(rp.path.segments().size(), 2u);  // two lines, no arc
  EXPECT_NEAR(rp.path.length(), 30.0, kTol);
}

TEST(PathTracker, XteSignIsPositiveToStarboard) {
  Path p(Pose2N{0, 0, 0});  // heading north: starboard is east (+y)
  p.line(100);
  PathTracker t(p);
  EXPECT_NEAR(t.update(50, 3).xte, 3.0, kTol);
  EXPECT_NEAR(t.last().s, 50.0, kTol);
  EXPECT_NEAR(t.update(50, -3).xte, -3.0, kTol);

  // Heading east: starboard is south (-x).
  Path e(Pose2N{0, 0, kPi / 2});
  e.line(100);
  PathTracker te(e);
  EXPECT_NEAR(te.update(-2, 40).xte, 2.0, kTol);

  // Right arc: inside the turn is starboard; left arc: inside is port.
  Path r(Pose2N{0, 0, 0});
  r.right(10, kPi);
  PathTracker tr(r);
  tr.update(0.1, 0.5);  // inside (towards the centre at (0, 10))
  EXPECT_NEAR(tr.last().xte, 10.0 - std::hypot(0.1, 9.5), kTol);
  EXPECT_GT(tr.last().xte, 0.0);
  EXPECT_GT(tr.last().curvature, 0.0);
  Path l(Pose2N{0, 0, 0});
  l.left(10, kPi);
  PathTracker tl(l);
  tl.update(0.1, -0.5);  // inside the left turn: to port
  EXPECT_LT(tl.last().xte, 0.0);
  EXPECT_LT(tl.last().curvature, 0.0);
}

TEST(PathTracker, HairpinKeepsTheOutboundLeg) {
  // North 100 m, right half turn of radius 5, south 100 m: the legs are 10 m apart.
  Path p(Pose2N{0, 0, 0});
  p.line(100).right(5, kPi).line(100);
  PathTracker t(p);
  for (double x = 0.0; x <= 12.0; x += 0.1) t.update(x, 0.2);
  EXPECT_EQ(t.last().segment, 0u);
  // Now a point 0.5 m from the return leg: the nearest path point is on the return leg, but
  // the vessel is on its way out: the tracker must stay on the outbound leg.
  const auto& tp = t.update(12.0, 9.5);
  EXPECT_EQ(tp.segment, 0u);
  EXPECT_NEAR(tp.s, 12.0, kTol);
  EXPECT_NEAR(tp.xte, 9.5, kTol);
  // Also near the end of the outbound leg, where the arc is inside the search window.
  for (double x = 12.0; x <= 99.0; x += 0.1) t.update(x, 0.0);
  const auto& tp2 = t.update(99.0, 9.5);
  EXPECT_EQ(tp2.segment, 0u);
  EXPECT_NEAR(tp2.s, 99.0, 1e-6);
  EXPECT_FALSE(tp2.finished);
}

TEST(PathTracker, FollowsAWholeHairpinAtAnOffset) {
  // Drive the whole hairpin 1 m to starboard of the path: xte stays +1, s increases
  // monotonically and the end is detected only at the end.
  Path p(Pose2N{0, 0, 0});
  p.line(100).right(5, kPi).line(100);
  PathTracker t(p);
  double s_prev = -1.0;
  for (double s = 0.0; s <= p.length() - 0.5; s += 0.05) {
    const Pose2N q = p.pose_at(s);
    const double x = q.x - std::sin(q.psi) * 1.0;  // 1 m along starboard (-sin, cos)
    const double y = q.y + std::cos(q.psi) * 1.0;
    const auto& tp = t.update(x, y);
    ASSERT_NEAR(tp.xte, 1.0, 1e-9) << "s=" << s;
    ASSERT_NEAR(tp.s, s, 1e-6) << "s=" << s;
    ASSERT_GE(tp.s, s_prev - 1e-12);
    ASSERT_FALSE(tp.finished) << "s=" << s;
    s_prev = tp.s;
  }
  EXPECT_EQ(t.last().segment, 2u);
  const auto& done = t.update(p.end().x - 0.05, p.end().y + 1.0);  // within 0.1 m of the end
  EXPECT_TRUE(done.finished);
}

TEST(PathTracker, SelfCrossingPathKeepsItsLeg) {
  // North 50 m, right turn of 270 deg (R = 20), then west 40 m: the last leg crosses the first
  // at (30, 0). At the crossing the tracker must report whichever leg the vessel is on.
  Path p(Pose2N{0, 0, 0});
  p.line(50).right(20, 1.5 * kPi).line(40);
  ASSERT_NEAR(p.segments()[2].start.x, 30.0, 1e-9);
  ASSERT_NEAR(p.segments()[2].start.y, 20.0, 1e-9);
  PathTracker t(p);
  const auto& first = t.update(30.0, 0.0);
  EXPECT_EQ(first.segment, 0u);
  EXPECT_NEAR(first.s, 30.0, kTol);
  for (double s = 0.0; s <= p.segments()[2].s0 + 20.0; s += 0.1) {
    const Pose2N q = p.pose_at(s);
    t.update(q.x, q.y);
  }
  const auto& last = t.update(30.0, 0.0);
  EXPECT_EQ(last.segment, 2u);
  EXPECT_NEAR(last.s, p.segments()[2].s0 + 20.0, 1e-6);
  EXPECT_NEAR(last.xte, 0.0, 1e-6);
}

TEST(PathTracker, EndDetectionByNormalAndTolerance) {
  Path p(Pose2N{0, 0, 0});
  p.line(50);
  PathTracker t(p);
  EXPECT_FALSE(t.update(49.0, 4.0).finished);
  EXPECT_NEAR(t.last().distance_to_go, 1.0, kTol);
  EXPECT_TRUE(t.update(50.5, 4.0).finished);  // passed the final normal, 4 m to the side
  EXPECT_GT(t.last().s, 50.0);                // beyond the end the path extends straight
  EXPECT_NEAR(t.last().distance_to_go, 0.0, kTol);
  EXPECT_TRUE(t.update(49.0, 0.0).finished);  // latched
  t.reset();
  EXPECT_FALSE(t.last().finished);
  EXPECT_TRUE(t.update(49.95, 0.0).finished);  // within end_tolerance (0.1 m)
}

TEST(PathTracker, BeforeTheStartUsesTheStraightExtension) {
  Path p(Pose2N{0, 0, 0});
  p.right(10, kPi / 2);  // a path that starts with an arc
  PathTracker t(p);
  const auto& tp = t.update(-5.0, 2.0);
  EXPECT_NEAR(tp.s, -5.0, kTol);
  EXPECT_NEAR(tp.xte, 2.0, kTol);
  EXPECT_NEAR(tp.path_heading, 0.0, kTol);
}

TEST(PathTracker, FilletedRouteProgressIsMonotone) {
  // A zig-zag route with acute turns, driven along the path with a slowly varying offset.
  const auto rp = usvsim::build_route_path({{0, 0}, {0, 100}, {40, 20}, {40, 120}, {90, 120}}, 8.0);
  const Path& p = rp.path;
  PathTracker t(p);
  double s_prev = -1e9;
  for (double s = 0.0; s < p.length() - 0.2; s += 0.07) {
    const Pose2N q = p.pose_at(s);
    const double off = 2.0 * std::sin(s / 15.0);  // |off| < R, so the closest point is unique
    const auto& tp = t.update(q.x - std::sin(q.psi) * off, q.y + std::cos(q.psi) * off);
    ASSERT_NEAR(tp.s, s, 1e-6);
    ASSERT_NEAR(tp.xte, off, 1e-6);
    ASSERT_GE(tp.s, s_prev);
    s_prev = tp.s;
  }
  EXPECT_FALSE(t.last().finished);
}

}  // namespace
