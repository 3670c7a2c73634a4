// Two runs that must be the same computation: every metric compared as exact doubles, the
// scalar ones from the table summary.json uses (for_each_scalar_metric), so a new metric is
// compared too. Shared by the checkpoint and plugin-configuration tests.
#pragma once

#include <gtest/gtest.h>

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
  usvsim::for_each_scalar_metric(
      a.metrics, [&](const char* name, double v) { EXPECT_EQ(v, of_b[i++]) << name; });
  EXPECT_EQ(a.metrics.path_time_s, b.metrics.path_time_s);
  EXPECT_EQ(a.metrics.saturation_fraction, b.metrics.saturation_fraction);
  EXPECT_EQ(a.metrics.collisions, b.metrics.collisions);
  EXPECT_EQ(a.completed, b.completed);
  EXPECT_EQ(a.failed, b.failed);
}

}  // namespace usvsim_test
