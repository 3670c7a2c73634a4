// Metrics against hand computations.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "usvsim/metrics.hpp"

namespace {

TEST(Metrics, RmsAndMaxXteOverThePathOnly) {
  usvsim::MetricsAccumulator acc(1);
  const std::array<double, 1> t{0.0};
  const std::array<bool, 1> s{false};
  // 10 s at xte = +1, 10 s at xte = -3 on the path, then 5 s off the path at 100 (ignored).
  for (int k = 0; k < 1000; ++k) acc.add(0.01, 1.0, true, t, s);
  for (int k = 0; k < 1000; ++k) acc.add(0.01, -3.0, true, t, s);
  for (int k = 0; k < 500; ++k) acc.add(0.01, 100.0, false, t, s);
  const auto m = acc.result(20.0, 0, true, {});
  EXPECT_NEAR(m.rms_xte_m, std::sqrt((1.0 + 9.0) / 2.0), 1e-9);
  EXPECT_DOUBLE_EQ(m.max_xte_m, 3.0);
  EXPECT_NEAR(m.path_time_s, 20.0, 1e-9);
}

// The battery figures are the thruster bank's integral (one definition; its own test is in
// hydro_thruster.cpp): the metrics pass them through unchanged.
TEST(Metrics, EffortSaturationAndTheBanksBatteryFigures) {
  usvsim::MetricsAccumulator acc(3);
  const std::array<double, 3> thrust{50.0, -20.0, 5.0};
  const std::array<bool, 3> sat{false, true, false};
  for (int k = 0; k < 36000; ++k) acc.add(0.01, 0.0, true, thrust, sat);  // 360 s
  const usvsim::hydro::ChargeUsed used{1.5, 1.8, 72.0, 86.4};
  const auto m = acc.result(360.0, 2, false, used);
  EXPECT_EQ(m.motor_Ah, 1.5);
  EXPECT_EQ(m.total_Ah, 1.8);
  EXPECT_EQ(m.motor_Wh, 72.0);
  EXPECT_EQ(m.total_Wh, 86.4);
  EXPECT_NEAR(m.control_effort_Ns, 75.0 * 360.0, 1e-6);
  ASSERT_EQ(m.saturation_fraction.size(), 3u);
  EXPECT_NEAR(m.saturation_fraction[1], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.saturation_fraction[0], 0.0);
  EXPECT_EQ(m.collisions, 2);
  EXPECT_FALSE(m.completed);
}

}  // namespace

namespace {

// A run that was never on its path has no XTE: NaN (no data), not a perfect 0.
TEST(Metrics, NoPathSampleMeansNoXteNotZero) {
  usvsim::MetricsAccumulator acc(1);
  const std::array<double, 1> t{10.0};
  const std::array<bool, 1> s{false};
  for (int k = 0; k < 100; ++k) acc.add(0.01, 5.0, false, t, s);
  const auto m = acc.result(1.0, 0, false, {0.1, 0.2, 1.0, 2.0});
  EXPECT_TRUE(std::isnan(m.rms_xte_m));
  EXPECT_TRUE(std::isnan(m.max_xte_m));
  EXPECT_EQ(m.path_time_s, 0.0);
  EXPECT_EQ(m.motor_Ah, 0.1);  // the other metrics have their data
}

// A RunMetrics nobody filled (a run whose process died) has no data in any scalar metric.
TEST(Metrics, UnfilledMetricsHaveNoData) {
  usvsim::for_each_scalar_metric(
      usvsim::RunMetrics{}, [](const char* name, double v) { EXPECT_TRUE(std::isnan(v)) << name; });
}

// The table: every row found by its name and by its member, units in the names' suffixes.
TEST(Metrics, TheFieldTableFindsEachMetricByNameAndMember) {
  for (const auto& f : usvsim::kRunMetricFields) {
    EXPECT_TRUE(usvsim::find_metric(f.name) == &f) << f.name;
    EXPECT_TRUE(&usvsim::metric_field(f.member) == &f) << f.name;
    EXPECT_FALSE(f.doc.empty()) << f.name;
    EXPECT_FALSE(f.label.empty()) << f.name;
  }
  EXPECT_EQ(usvsim::find_metric("no_such_metric"), nullptr);
  const usvsim::MetricField* motor = usvsim::find_metric("motor_Ah");
  ASSERT_NE(motor, nullptr);
  EXPECT_TRUE(motor->member == &usvsim::RunMetrics::motor_Ah);
  EXPECT_EQ(usvsim::metric_field(&usvsim::RunMetrics::rms_xte_m).unit, "m");
}

}  // namespace
