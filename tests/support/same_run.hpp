// Two runs that must be the same computation: every metric compared as exact doubles, the
// scalar ones from the metrics table (for_each_scalar_metric), so a new metric is compared too.
// Shared by the checkpoint and plugin-configuration tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "usvsim/metrics.hpp"
#include "usvsim/simulation.hpp"

namespace usvsim_test {

inline void expect_same_metrics(const usvsim::RunResult& a, const usvsim::RunResult& b) {
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  std::vector<double> of_b;
  usvsim::for_each_scalar_metric(b.metrics, [&](const char*, double v) { of_b.push_back(v); });
  std::size_t i = 0;
  // Equal, or both without data (NaN: the XTE of a run that never was on a path).
  usvsim::for_each_scalar_metric(a.metrics, [&](const char* name, double v) {
    const double w = of_b[i++];
    EXPECT_TRUE(v == w || (std::isnan(v) && std::isnan(w))) << name << ": " << v << " vs " << w;
  });
  EXPECT_EQ(a.metrics.saturation_fraction, b.metrics.saturation_fraction);
  EXPECT_EQ(a.metrics.collisions, b.metrics.collisions);
  EXPECT_EQ(a.completed, b.completed);
  EXPECT_EQ(a.failed, b.failed);
}

}  // namespace usvsim_test
