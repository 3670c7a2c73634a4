// Harbour map asset: the Derde Haven map and its routes (a paper-like route, clear of the quays),
// the strict loader, and the geometry helpers.
#include "usvsim/map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "usvsim/clearance.hpp"
#include "usvsim/hydro/polygon.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/path.hpp"
#include "usvsim/yaml_reader.hpp"

namespace {

namespace fs = std::filesystem;
using usvsim::HarbourMap;

using usvsim::hydro::kPi;

const fs::path kMap = fs::path(USVSIM_SOURCE_DIR) / "assets/maps/derde_haven.yaml";

fs::path write_tmp(const std::string& name, const std::string& text) {
  const fs::path dir = USVSIM_TEST_TMP;
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// Loads `text` as a map and returns the first diagnostic (fails the test if it loads).
usvsim::Diagnostic first_error(const std::string& name, const std::string& text) {
  const fs::path p = write_tmp(name, text);
  try {
    (void)usvsim::load_map(p);
  } catch (const usvsim::ConfigError& e) {
    EXPECT_FALSE(e.diagnostics().empty());
    if (!e.diagnostics().empty()) {
      EXPECT_EQ(e.diagnostics().front().file, p.string());
      return e.diagnostics().front();
    }
  }
  ADD_FAILURE() << name << " loaded without error";
  return {};
}

std::vector<double> leg_headings_deg(const std::vector<Eigen::Vector2d>& w) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    double h = std::atan2(w[i + 1].y() - w[i].y(), w[i + 1].x() - w[i].x()) * 180.0 / kPi;
    if (h < 0) h += 360.0;
    out.push_back(h);
  }
  return out;
}

TEST(HarbourMap, DerdeHavenLoads) {
  const HarbourMap m = usvsim::load_map(kMap);
  EXPECT_EQ(m.name, "derde_haven");
  EXPECT_NE(m.description.find("pproximat"), std::string::npos);  // says it is approximate
  EXPECT_GE(m.quays.size(), 4u);
  ASSERT_EQ(m.routes.count("paper"), 1u);
  ASSERT_EQ(m.routes.count("short"), 1u);
  ASSERT_TRUE(m.routes.at("paper").speed.has_value());
  EXPECT_NEAR(*m.routes.at("paper").speed, 1.4, 1e-12);
  // Basin extents: about 150 m wide, a few hundred metres long (water between the quays).
  for (const auto& q : m.quays) EXPECT_GE(q.vertices_N.size(), 3u);
  const auto& wl = m.routes.at("paper").waypoint_lines;
  ASSERT_EQ(wl.size(), m.routes.at("paper").waypoints_N.size());
  EXPECT_GT(wl.front(), 0);
}

TEST(HarbourMap, PaperRouteHasItsLegsTurnsAndClearance) {
  const HarbourMap m = usvsim::load_map(kMap);
  const auto& route = m.routes.at("paper");
  const double R = usvsim::auto_turning_radius(1.4);
  const auto rp = usvsim::build_route_path(route.waypoints_N, R);
  EXPECT_TRUE(rp.warnings.empty()) << rp.warnings.front();
  // About 800 m (+-15%).
  EXPECT_NEAR(rp.path.length(), 800.0, 0.15 * 800.0);
  // At least 20 m from any quay everywhere after filleting (the exact distance).
  const auto c = usvsim::min_clearance(rp.path, m);
  EXPECT_GE(c.min_distance, 20.0) << "at s = " << c.s << " near " << m.quays[c.quay].name;
  // 90 deg corners and at least two acute turns (<= 45 deg between legs: |turn| >= 135 deg).
  int right_angles = 0, acute = 0;
  for (const auto& corner : rp.corners) {
    const double turn_deg = std::abs(corner.turn) * 180.0 / kPi;
    if (std::abs(turn_deg - 90.0) < 1.0) ++right_angles;
    if (180.0 - turn_deg <= 45.0) ++acute;
  }
  EXPECT_GE(right_angles, 2);
  EXPECT_GE(acute, 2);
  // Legs heading north, east, south and west, so a disturbance from the north meets the
  // vessel from ahead, astern, port and starboard.
  bool n = false, e = false, s = false, w = false;
  for (double h : leg_headings_deg(route.waypoints_N)) {
    n |= std::abs(h) < 1.0 || std::abs(h - 360.0) < 1.0;
    e |= std::abs(h - 90.0) < 1.0;
    s |= std::abs(h - 180.0) < 1.0;
    w |= std::abs(h - 270.0) < 1.0;
  }
  EXPECT_TRUE(n && e && s && w);
  // Every waypoint lies in the water (not inside a quay polygon).
  for (const auto& p : route.waypoints_N) {
    EXPECT_GT(usvsim::distance_to_nearest_quay(p, m).distance, 20.0);
  }
}

TEST(HarbourMap, ShortRoute) {
  const HarbourMap m = usvsim::load_map(kMap);
  const auto rp =
      usvsim::build_route_path(m.routes.at("short").waypoints_N, usvsim::auto_turning_radius(1.4));
  EXPECT_TRUE(rp.warnings.empty());
  EXPECT_GE(rp.path.length(), 150.0);
  EXPECT_LE(rp.path.length(), 200.0);
  int right_angles = 0, acute = 0;
  for (const auto& corner : rp.corners) {
    const double turn_deg = std::abs(corner.turn) * 180.0 / kPi;
    if (std::abs(turn_deg - 90.0) < 1.0) ++right_angles;
    if (180.0 - turn_deg <= 45.0) ++acute;
  }
  EXPECT_EQ(right_angles, 1);
  EXPECT_EQ(acute, 1);
  EXPECT_GE(usvsim::min_clearance(rp.path, m).min_distance, 20.0);
}

TEST(HarbourMap, GeometryHelpers) {
  usvsim::Polygon sq{"sq", {{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
  EXPECT_TRUE(usvsim::point_in_polygon({5, 5}, sq));
  EXPECT_FALSE(usvsim::point_in_polygon({15, 5}, sq));
  EXPECT_NEAR(usvsim::distance_to_boundary({15, 5}, sq), 5.0, 1e-12);
  EXPECT_NEAR(usvsim::distance_to_boundary({13, 14}, sq), 5.0, 1e-12);  // to the corner
  EXPECT_NEAR(std::abs(usvsim::hydro::signed_area(sq.vertices_N)), 100.0, 1e-12);
  HarbourMap m;
  m.quays.push_back(sq);
  EXPECT_NEAR(usvsim::distance_to_nearest_quay({5, 8}, m).distance, -2.0, 1e-12);  // inside
  // A path running through the quay has clearance 0, first at the point where it enters.
  usvsim::Path p(usvsim::Pose2N{5, -20, kPi / 2});
  p.line(40);
  const auto c = usvsim::min_clearance(p, m);
  EXPECT_EQ(c.min_distance, 0.0);
  EXPECT_NEAR(c.where_N.y(), 0.0, 1e-9);
  EXPECT_NEAR(c.s, 20.0, 1e-9);
}

// A bad map: its file name, text, the line of the first diagnostic (0: not checked) and what
// the message must name.
struct BadMap {
  std::string file;
  std::string text;
  int line = 0;
  std::vector<std::string> says;
};

const std::string kBad = "name: bad\n";
const std::string kBadRoute = kBad + "quays: []\nroutes:\n  r:\n";

const BadMap kBadMaps[] = {
    {"two_vertices",
     kBad + "quays:\n  - name: q\n    vertices: [[0, 0], [10, 0]]\n",
     4,
     {"quays[0].vertices", "at least 3"}},
    {"unknown_key",
     kBad + "quays:\n  - name: q\n    colour: red\n    vertices: [[0, 0], [10, 0], [10, 10]]\n",
     4,
     {"unknown key 'quays[0].colour'"}},
    {"unknown_top", kBad + "quays: []\nrootes: {}\n", 3, {"rootes"}},
    {"one_waypoint",
     kBadRoute + "    speed: 1.4\n    waypoints: [[0, 0]]\n",
     6,
     {"routes.r.waypoints", "at least 2"}},
    {"bad_number",
     kBadRoute + "    waypoints:\n      - [0, 0]\n      - [10, north]\n",
     7,
     {"routes.r.waypoints[1][1]"}},
    {"bad_speed",
     kBadRoute + "    speed: -1\n    waypoints: [[0, 0], [1, 0]]\n",
     5,
     {"routes.r.speed"}},
    {"bowtie", kBad + "quays:\n  - vertices: [[0, 0], [10, 10], [10, 0], [0, 10]]\n", 0, {"cross"}},
    {"reversal",
     kBadRoute + "    waypoints:\n      - [0, 0]\n      - [10, 0]\n      - [5, 0]\n",
     7,
     {"reverses"}},
    {"collinear", kBad + "quays:\n  - vertices: [[0, 0], [5, 0], [10, 0]]\n", 0, {"degenerate"}},
    {"no_name", "quays: []\n", 0, {"name"}},
    {"control_in_route_name",
     kBad + "quays: []\nroutes:\n  \"r\\u0085\": {waypoints: [[0, 0], [1, 0]]}\n",
     4,
     {"route name must be text", "U+0085"}},
    {"control_in_quay_name",
     kBad + "quays:\n  - name: \"q\\x9b\"\n    vertices: [[0, 0], [10, 0], [10, 10]]\n",
     3,
     {"quays[0].name", "U+009B"}},
};

// The case's name in test output (without it GoogleTest prints the struct's bytes).
void PrintTo(const BadMap& b, std::ostream* os) { *os << b.file; }

class BadMapFile : public ::testing::TestWithParam<BadMap> {};

// Each bad map is refused with its first diagnostic at the offending line, naming the key.
TEST_P(BadMapFile, IsAnErrorNamingTheKey) {
  const BadMap& b = GetParam();
  const auto d = first_error(b.file + ".yaml", b.text);
  if (b.line > 0) {
    EXPECT_EQ(d.line, b.line) << d.str();
  }
  for (const auto& part : b.says) {
    EXPECT_NE(d.message.find(part), std::string::npos) << d.str();
  }
}

INSTANTIATE_TEST_SUITE_P(HarbourMap, BadMapFile, ::testing::ValuesIn(kBadMaps),
                         [](const auto& c) { return c.param.file; });

TEST(HarbourMap, MissingFileIsAnError) {
  const fs::path p = fs::path(USVSIM_TEST_TMP) / "does_not_exist.yaml";
  try {
    (void)usvsim::load_map(p);
    ADD_FAILURE() << "missing file loaded";
  } catch (const usvsim::ConfigError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_EQ(e.diagnostics().front().file, p.string());
    EXPECT_NE(std::string(e.what()).find("does_not_exist.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
