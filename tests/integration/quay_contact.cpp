// Quays as walls in the physics world (physics_world.hpp): a quay thinner than its collision
// boxes, or thinner than the hull's travel per step, still stops the vessel and counts one
// collision, whichever side it is approached from; a thick quay behaves as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "usvsim/hydro/units.hpp"
#include "usvsim/physics_world.hpp"

#include "support/fixtures.hpp"

namespace {

using usvsim::InitialPose;
using usvsim::PhysicsWorld;
using usvsim::QuayList;
namespace hydro = usvsim::hydro;

struct Outcome {
  double max_bow_x = -1e9;  // m, furthest north the bow (reference + L/2) got
  double min_stern_x = 1e9;
  int collisions = 0;
};

// The V2500 from x = 0 heading `psi` at full stern thrust (60 N each) for 30 s.
Outcome drive(const QuayList& quays, double psi, double u0 = 0.0) {
  const hydro::VesselParams& v = usvsim_test::fixtures::shipped_vessel("v2500");
  InitialPose pose;
  pose.psi = psi;
  pose.u = u0;
  PhysicsWorld w(v, {}, quays, 0.01, pose);
  const std::vector<double> c{60.0, 60.0, 0.0};
  w.set_thruster_commands(c);
  Outcome o;
  for (int i = 0; i < 3000; ++i) {
    w.step();
    const double x = w.reference().p_NR_N.x();
    o.max_bow_x = std::max(o.max_bow_x, x + 0.5 * v.length_oa);
    o.min_stern_x = std::min(o.min_stern_x, x - 0.5 * v.length_oa);
  }
  EXPECT_TRUE(w.finite());
  o.collisions = w.collisions();
  return o;
}

// A wall across the course at x = 12 .. 12 + t, 40 m wide.
QuayList wall(double thickness) {
  return {{{12.0, -20.0}, {12.0 + thickness, -20.0}, {12.0 + thickness, 20.0}, {12.0, 20.0}}};
}

TEST(QuayContact, AThinWallStopsTheVessel) {
  for (const double t : {0.2, 0.05, 0.001}) {
    const Outcome o = drive(wall(t), 0.0);
    EXPECT_EQ(o.collisions, 1) << "thickness " << t;
    EXPECT_LT(o.max_bow_x, 12.0 + 0.05) << "thickness " << t;  // at the face (contact margin)
    EXPECT_GT(o.max_bow_x, 11.5) << "thickness " << t;
  }
}

TEST(QuayContact, AThinWallStopsTheVesselFromItsOtherSide) {
  // From x = 0 heading south towards a wall at x = -12 - t .. -12.
  for (const double t : {0.2, 0.001}) {
    const QuayList q{{{-12.0 - t, -20.0}, {-12.0, -20.0}, {-12.0, 20.0}, {-12.0 - t, 20.0}}};
    const Outcome o = drive(q, usvsim::hydro::kPi);
    EXPECT_EQ(o.collisions, 1) << "thickness " << t;
    EXPECT_GT(o.min_stern_x, -12.0 - 0.05) << "thickness " << t;  // the bow, heading south
    EXPECT_LT(o.min_stern_x, -11.5) << "thickness " << t;
  }
}

TEST(QuayContact, AThickQuayIsUnchanged) {
  const Outcome o = drive(wall(18.0), 0.0);
  EXPECT_EQ(o.collisions, 1);
  EXPECT_LT(o.max_bow_x, 12.0 + 0.05);
  EXPECT_GT(o.max_bow_x, 11.5);
}

}  // namespace
