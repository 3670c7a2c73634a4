// Building blocks of the reliability checks: the capsize monitor, CSV escaping of
// names (telemetry headers, results.csv). The quay clearance of a path is in
// planning_clearance.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace
