// Dubins paths: the six words against hand-derived closed forms, against an independent
// circle-tangent construction, the endpoint pose, and the shortest-word selection.
#include "usvsim/dubins.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include "usvsim/hydro/units.hpp"

namespace {

using usvsim::DubinsPath;
using usvsim::DubinsWord;
using usvsim::Pose2N;
using usvsim::wrap_2pi;
using usvsim::wrap_pi;

using usvsim::hydro::kPi;
// Closed forms are evaluated in double precision from O(1) trigonometry on O(100 m)
// coordinates: 1e-9 m is far above rounding (~1e-13) and far below any real error.
constexpr double kTol = 1e-9;

double word_len(const Pose2N& a, const Pose2N& b, double r, DubinsWord w) {
  const auto p = usvsim::dubins_path(a, b, r, w);
  return p ? p->length() : std::nan("");
}

// --- Hand-derived configurations (NED: x north, y east, psi clockwise from north). ---

TEST(Dubins, StraightAheadIsPureLine) {
  const Pose2N a{0, 0, 0}, b{50, 0, 0};
  EXPECT_NEAR(word_len(a, b, 5.0, DubinsWord::LSL), 50.0, kTol);
  EXPECT_NEAR(word_len(a, b, 5.0, DubinsWord::RSR), 50.0, kTol);
  const DubinsPath best = usvsim::dubins_shortest(a, b, 5.0);
  EXPECT_NEAR(best.length(), 50.0, kTol);
  EXPECT_NEAR(best.lengths[0], 0.0, kTol);
  EXPECT_NEAR(best.lengths[2], 0.0, kTol);
}

TEST(Dubins, RsrStraightThenRightUTurn) {
  // North for L, then a right half turn of radius R ends 2R east heading south.
  const double R = 4.0, L = 30.0;
  const Pose2N a{0, 0, 0}, b{L, 2 * R, kPi};
  const auto p = usvsim::dubins_path(a, b, R, DubinsWord::RSR);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->lengths[0], 0.0, kTol);
  EXPECT_NEAR(p->lengths[1], L, kTol);
  EXPECT_NEAR(p->lengths[2], kPi * R, kTol);
  EXPECT_NEAR(usvsim::dubins_shortest(a, b, R).length(), L + kPi * R, kTol);
  EXPECT_EQ(usvsim::dubins_shortest(a, b, R).word, DubinsWord::RSR);
}

TEST(Dubins, LslLeftUTurnThenStraight) {
  // Left half turn first (ends 2R west heading south), then south for L.
  const double R = 4.0, L = 30.0;
  const Pose2N a{0, 0, 0}, b{-L, -2 * R, kPi};
  const auto p = usvsim::dubins_path(a, b, R, DubinsWord::LSL);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->lengths[0], kPi * R, kTol);
  EXPECT_NEAR(p->lengths[1], L, kTol);
  EXPECT_NEAR(p->lengths[2], 0.0, kTol);
  EXPECT_EQ(usvsim::dubins_shortest(a, b, R).word, DubinsWord::LSL);
}

TEST(Dubins, RslAndLsrSCurves) {
  // Right quarter turn (to (R, R) heading east), east for L, left quarter turn: ends at
  // (2R, 2R + L) heading north. LSR is the mirror image (y -> -y).
  const double R = 5.0, L = 20.0;
  const Pose2N a{0, 0, 0};
  const auto rsl = usvsim::dubins_path(a, {2 * R, 2 * R + L, 0}, R, DubinsWord::RSL);
  ASSERT_TRUE(rsl);
  EXPECT_NEAR(rsl->lengths[0], kPi / 2 * R, kTol);
  EXPECT_NEAR(rsl->lengths[1], L, kTol);
  EXPECT_NEAR(rsl->lengths[2], kPi / 2 * R, kTol);
  const auto lsr = usvsim::dubins_path(a, {2 * R, -(2 * R + L), 0}, R, DubinsWord::LSR);
  ASSERT_TRUE(lsr);
  EXPECT_NEAR(lsr->length(), kPi * R + L, kTol);
  EXPECT_NEAR(lsr->lengths[1], L, kTol);
}

TEST(Dubins, TurnAroundOnTheSpotIsCcc) {
  // Reverse heading at the same point. Right circles of start and goal have centres (0, R)
  // and (0, -R); the middle circle touches both, so the three centres form an equilateral
  // triangle of side 2R: arcs of 60, 300 and 60 deg, length 7 pi R / 3 (RLR and LRL by
  // symmetry). CSC words: RSR = LSL = 3 pi R + 2R (two 270 deg arcs and 2R of line); LSR and
  // RSL have no solution (the circles coincide).
  const double R = 3.0;
  const Pose2N a{0, 0, 0}, b{0, 0, kPi};
  EXPECT_NEAR(word_len(a, b, R, DubinsWord::RLR), 7 * kPi * R / 3, kTol);
  EXPECT_NEAR(word_len(a, b, R, DubinsWord::LRL), 7 * kPi * R / 3, kTol);
  const auto rlr = usvsim::dubins_path(a, b, R, DubinsWord::RLR);
  ASSERT_TRUE(rlr);
  EXPECT_NEAR(rlr->lengths[0], kPi / 3 * R, kTol);
  EXPECT_NEAR(rlr->lengths[1], 5 * kPi / 3 * R, kTol);
  EXPECT_NEAR(rlr->lengths[2], kPi / 3 * R, kTol);
  EXPECT_NEAR(word_len(a, b, R, DubinsWord::RSR), 3 * kPi * R + 2 * R, kTol);
  EXPECT_NEAR(word_len(a, b, R, DubinsWord::LSL), 3 * kPi * R + 2 * R, kTol);
  EXPECT_FALSE(usvsim::dubins_path(a, b, R, DubinsWord::LSR));
  EXPECT_FALSE(usvsim::dubins_path(a, b, R, DubinsWord::RSL));
  const DubinsPath best = usvsim::dubins_shortest(a, b, R);
  EXPECT_NEAR(best.length(), 7 * kPi * R / 3, kTol);
  EXPECT_TRUE(best.word == DubinsWord::RLR || best.word == DubinsWord::LRL);
}

TEST(Dubins, CccInfeasibleWhenFarApart) {
  // RLR / LRL need the two end circles within 4R.
  const Pose2N a{0, 0, 0}, b{100, 0, kPi};
  EXPECT_FALSE(usvsim::dubins_path(a, b, 5.0, DubinsWord::RLR));
  EXPECT_FALSE(usvsim::dubins_path(a, b, 5.0, DubinsWord::LRL));
}

TEST(Dubins, LeftMeansCounterClockwiseSeenFromAbove) {
  // Heading north, a left quarter turn ends heading west (psi = -90 deg) at (R, -R).
  const double R = 10.0;
  const auto p = usvsim::dubins_path({0, 0, 0}, {R, -R, -kPi / 2}, R, DubinsWord::LSL);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length(), kPi / 2 * R, kTol);
  const usvsim::Path path = p->to_path();
  ASSERT_EQ(path.segments().size(), 1u);
  EXPECT_EQ(path.segments()[0].type, usvsim::SegmentType::LeftArc);
  EXPECT_NEAR(path.segments()[0].centre_N.x(), 0.0, kTol);
  EXPECT_NEAR(path.segments()[0].centre_N.y(), -R, kTol);
  EXPECT_LT(path.segments()[0].curvature(), 0.0);
}

// --- Independent construction: centres and tangents of the circles, in N. ---

Eigen::Vector2d centre(const Pose2N& p, double sigma, double r) {
  return {p.x - sigma * r * std::sin(p.psi), p.y + sigma * r * std::cos(p.psi)};
}

// sigma = +1 right, -1 left. Lengths of the word built from circle geometry.
std::optional<double> geometric_length(const Pose2N& a, const Pose2N& b, double r, DubinsWord w) {
  const char* n = usvsim::dubins_word_name(w);
  const double s0 = n[0] == 'R' ? 1.0 : -1.0;
  const double s1 = n[2] == 'R' ? 1.0 : -1.0;
  const Eigen::Vector2d c0 = centre(a, s0, r), c1 = centre(b, s1, r);
  const double dx = c1.x() - c0.x(), dy = c1.y() - c0.y();
  const double D = std::hypot(dx, dy);
  const double bearing = std::atan2(dy, dx);
  if (n[1] == 'S') {
    double h = 0.0, straight = 0.0;
    if (s0 == s1) {
      h = bearing;  // outer tangent is parallel to the line of centres
      straight = D;
    } else {
      if (D < 2 * r) return std::nullopt;
      straight = std::sqrt(D * D - 4 * r * r);
      // c1 - c0 = straight * u(h) - 2 s0 R stb(h)  =>  bearing = h + atan2(-2 s0 R, straight).
      h = bearing - std::atan2(-2 * s0 * r, straight);
    }
    const double a1 = wrap_2pi(s0 * (h - a.psi));
    const double a2 = wrap_2pi(s1 * (b.psi - h));
    return r * (a1 + a2) + straight;
  }
  // CCC: middle circle (turning -s0) touches both end circles.
  if (D > 4 * r) return std::nullopt;
  const double off = std::sqrt(std::max(4 * r * r - D * D / 4, 0.0));
  std::optional<double> best;
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector2d c2{(c0.x() + c1.x()) / 2 - side * off * dy / D,
                             (c0.y() + c1.y()) / 2 + side * off * dx / D};
    // Heading at a point q of a circle about c turning with sign s: q = c - s R stb(h).
    const auto heading_at = [&](const Eigen::Vector2d& c, const Eigen::Vector2d& q, double s) {
      const double sx = -s * (q.x() - c.x()) / r, sy = -s * (q.y() - c.y()) / r;  // = stb(h)
      return std::atan2(-sx, sy);  // stb(h) = (-sin h, cos h)
    };
    const Eigen::Vector2d j1{(c0.x() + c2.x()) / 2, (c0.y() + c2.y()) / 2};
    const Eigen::Vector2d j2{(c1.x() + c2.x()) / 2, (c1.y() + c2.y()) / 2};
    const double h1 = heading_at(c0, j1, s0);
    const double h2 = heading_at(c2, j2, -s0);
    const double a1 = wrap_2pi(s0 * (h1 - a.psi));
    const double a2 = wrap_2pi(-s0 * (h2 - h1));
    const double a3 = wrap_2pi(s0 * (b.psi - h2));
    // Dubins (1957): in an optimal CCC the middle arc exceeds pi; the word's closed form is
    // that branch.
    if (a2 >= kPi - 1e-9) best = r * (a1 + a2 + a3);
  }
  return best;
}

TEST(Dubins, ClosedFormsMatchCircleGeometryAndReachTheGoal) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> pos(-40.0, 40.0);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  std::uniform_real_distribution<double> rad(1.0, 12.0);
  int checked = 0, ccc = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Pose2N a{pos(rng), pos(rng), ang(rng)};
    const Pose2N b{pos(rng), pos(rng), ang(rng)};
    const double r = rad(rng);
    const auto all = usvsim::dubins_all(a, b, r);
    double shortest = 1e300;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const DubinsWord w = usvsim::kDubinsWords[i];
      const auto geo = geometric_length(a, b, r, w);
      // Skip configurations on a feasibility boundary (tangency) where either side may round.
      if (geo.has_value() != all[i].has_value()) {
        const double D = std::hypot(b.x - a.x, b.y - a.y);
        ADD_FAILURE() << "feasibility differs for " << usvsim::dubins_word_name(w) << " D=" << D
                      << " r=" << r;
        continue;
      }
      if (!all[i]) continue;
      const DubinsPath& p = *all[i];
      // Each piece at most a full turn (or the line); the sum matches the geometry.
      EXPECT_NEAR(p.length(), *geo, 1e-7 * (1.0 + *geo)) << usvsim::dubins_word_name(w);
      const usvsim::Path path = p.to_path();
      const Pose2N e = path.end();
      EXPECT_NEAR(e.x, b.x, 1e-7) << usvsim::dubins_word_name(w);
      EXPECT_NEAR(e.y, b.y, 1e-7) << usvsim::dubins_word_name(w);
      EXPECT_NEAR(wrap_pi(e.psi - b.psi), 0.0, 1e-8) << usvsim::dubins_word_name(w);
      EXPECT_NEAR(path.length(), p.length(), 1e-9 * (1.0 + p.length()));
      shortest = std::min(shortest, p.length());
      ++checked;
      if (i >= 4) ++ccc;
    }
    EXPECT_NEAR(usvsim::dubins_shortest(a, b, r).length(), shortest, 1e-12);
  }
  EXPECT_GT(checked, 1600);  // most CSC words are feasible
  EXPECT_GT(ccc, 20);        // and some CCC cases were exercised
}

TEST(Dubins, ShortestIsNeverLongerThanEuclideanPlusTwoTurns) {
  // A loose but always-true bound: turn to face the goal (<= 2 pi R), drive, turn to the goal
  // heading (<= 2 pi R) around a circle, plus the 2R detour: length <= D + 4 pi R + 4 R.
  // It also catches a selection that picks an infeasible or wrong word.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-100.0, 100.0);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const Pose2N a{pos(rng), pos(rng), ang(rng)}, b{pos(rng), pos(rng), ang(rng)};
    const double D = std::hypot(b.x - a.x, b.y - a.y);
    const double L = usvsim::dubins_shortest(a, b, 5.0).length();
    EXPECT_GE(L, D - 1e-9);
    EXPECT_LE(L, D + 4 * kPi * 5.0 + 4 * 5.0);
  }
}

TEST(Dubins, RejectsBadInput) {
  EXPECT_THROW((void)usvsim::dubins_shortest({0, 0, 0}, {10, 0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW((void)usvsim::dubins_shortest({0, 0, 0}, {10, 0, 0}, -1.0), std::invalid_argument);
  EXPECT_THROW((void)usvsim::dubins_shortest({0, std::nan(""), 0}, {10, 0, 0}, 1.0),
               std::invalid_argument);
}

}  // namespace
