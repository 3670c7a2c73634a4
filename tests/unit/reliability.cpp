// Building blocks of the reliability checks (docs/RELIABILITY.md): the capsize monitor, CSV
// escaping of names (telemetry headers, results.csv), the first point of a path that breaks the
// quay clearance.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "usvsim/clearance.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/map.hpp"
#include "usvsim/simulation.hpp"
#include "usvsim/telemetry.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using usvsim::hydro::kPi;
constexpr double kDeg = kPi / 180.0;

TEST(CapsizeMonitor, FiresAfterTheLimitTimeBeyondTheLimit) {
  usvsim::hydro::CapsizeLimits lim;  // defaults: 60 deg roll, 45 deg pitch, 2 s
  EXPECT_NEAR(lim.roll_limit, 60.0 * kDeg, 1e-15);
  EXPECT_NEAR(lim.pitch_limit, 45.0 * kDeg, 1e-15);
  EXPECT_EQ(lim.time, 2.0);
  usvsim::CapsizeMonitor m(lim);
  const double dt = 0.01;
  // Upside down (roll 172 deg) from t = 1 s: fires when it has lasted 2 s, at t = 3 s.
  std::optional<std::string> why;
  double t_fired = -1.0;
  for (int i = 0; i <= 500 && !why; ++i) {
    const double t = i * dt;
    why = m.update(t, t >= 1.0 - 1e-9 ? 172.0 * kDeg : 0.0, 0.0);
    if (why) t_fired = t;
  }
  ASSERT_TRUE(why);
  EXPECT_NEAR(t_fired, 3.0, 1e-9);
  EXPECT_EQ(*why, "capsized: roll 172.0 deg at t = 3.00 s (beyond 60 deg for 2.00 s)");
}

TEST(CapsizeMonitor, ShortExcursionsDoNotCountAndResetTheClock) {
  usvsim::CapsizeMonitor m(usvsim::hydro::CapsizeLimits{});
  const double dt = 0.01;
  // 1.5 s beyond, 0.01 s back within, 1.5 s beyond again: never 2 s in a row.
  for (int i = 0; i < 301; ++i) {
    const double t = i * dt;
    const bool beyond = i < 150 || i > 150;
    EXPECT_FALSE(m.update(t, beyond ? -70.0 * kDeg : 10.0 * kDeg, 0.0)) << t;
  }
  // Pitch counts on its own (limit 45 deg); negative angles too.
  usvsim::CapsizeMonitor p(usvsim::hydro::CapsizeLimits{});
  std::optional<std::string> why;
  for (int i = 0; i <= 300 && !why; ++i) why = p.update(i * dt, 0.0, -50.0 * kDeg);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("capsized: pitch -50.0 deg"));
  EXPECT_THAT(*why, HasSubstr("beyond 45 deg"));
  // time 0: the first step beyond the limit.
  usvsim::hydro::CapsizeLimits now;
  now.time = 0.0;
  usvsim::CapsizeMonitor z(now);
  EXPECT_FALSE(z.update(0.0, 59.0 * kDeg, 0.0));
  EXPECT_TRUE(z.update(0.01, 61.0 * kDeg, 0.0));
}

TEST(CsvEscaping, FieldsWithCommasQuotesOrLineBreaksAreQuoted) {
  EXPECT_EQ(usvsim::csv_field("heading.z3"), "heading.z3");
  EXPECT_EQ(usvsim::csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(usvsim::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(usvsim::csv_field("two\nlines"), "\"two\nlines\"");
}

TEST(CsvEscaping, TelemetryHeaderEscapesDiagnosticNames) {
  const fs::path dir = fs::path(USVSIM_TEST_TMP) / "csv";
  fs::create_directories(dir);
  {
    usvsim::TelemetryWriter w;
    w.open(dir / "t.csv", {"t[s]", "gain,k[-]", "\"q\"[-]"});
    const double row[3] = {0.0, 1.0, 2.0};
    w.row(row);
    w.close();
  }
  std::ifstream in(dir / "t.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t[s],\"gain,k[-]\",\"\"\"q\"\"[-]\"");
}

TEST(QuayClearanceGeometry, FirstViolationAlongThePath) {
  usvsim::HarbourMap m;
  m.quays.push_back({"a", {{0, 10}, {10, 10}, {10, 20}, {0, 20}}});    // y 10..20
  m.quays.push_back({"b", {{0, -20}, {10, -20}, {10, -5}, {0, -5}}});  // y -20..-5
  // Eastward along x = 5 from y = -30 (inside b from y = -20) to y = 30 (through a).
  usvsim::Path p(usvsim::Pose2N{5, -30, kPi / 2});
  p.line(60);
  // The first offending point is where the path comes within 2 m of quay b (y = -22; the first
  // 0.25 m sample past it), not the deepest one.
  const auto v = usvsim::first_clearance_violation(p, m, 2.0, 0.25);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->quay, 1u);
  EXPECT_NEAR(v->where.y, -21.75, 1e-9);
  EXPECT_NEAR(v->s, 8.25, 1e-9);
  EXPECT_GE(v->distance, 1.75 - 1e-9);
  EXPECT_LT(v->distance, 2.0);
  // A path between the two with 2.5 m to spare keeps 2 m; not 3 m.
  usvsim::Path q(usvsim::Pose2N{5, 0, kPi / 2});
  q.line(7.5 - 2.5);  // y 0 .. 5, which is 5 m from both quays at its ends
  EXPECT_FALSE(usvsim::first_clearance_violation(q, m, 5.0 - 1e-9, 0.25));
  EXPECT_TRUE(usvsim::first_clearance_violation(q, m, 5.0 + 1e-3, 0.25));
  // No quays: nothing to violate.
  EXPECT_FALSE(usvsim::first_clearance_violation(p, usvsim::HarbourMap{}, 100.0));
}

}  // namespace
