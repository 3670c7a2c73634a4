// Statistics of `usvsim bench` reports: a seeded percentile bootstrap of the mean over
// repetitions, and the paired comparison of a controller with the baseline over the seeds
// both ran (Student's paired t-test). Deterministic: the same data and seed give the same
// interval on every machine (own generator, no std:: distributions).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace usvsim::stats {

// Student's t distribution with `df` degrees of freedom (df > 0): P(T <= t).
double student_t_cdf(double t, double df);
// The quantile: the t with student_t_cdf(t, df) = p, for 0 < p < 1.
double student_t_quantile(double p, double df);
// The regularized incomplete beta function I_x(a, b), 0 <= x <= 1, a, b > 0.
double incomplete_beta(double x, double a, double b);

struct MeanCI {
  int n = 0;
  double mean = 0.0;
  double lo = 0.0, hi = 0.0;  // NaN when n < 2
};

// Percentile bootstrap of the mean: `resamples` resamples with replacement drawn with a
// splitmix64 generator from `seed`; the interval is the (1-level)/2 and (1+level)/2
// quantiles of the resampled means (linear interpolation between order statistics). NaN values
// (metrics without data) are left out: n counts the others.
MeanCI bootstrap_mean_ci(const std::vector<double>& values, uint64_t seed, int resamples = 10000,
                         double level = 0.95);

struct PairedTest {
  int n = 0;                   // pairs
  double mean_diff = 0.0;      // mean of a[i] - b[i]
  double sd_diff = 0.0;        // sample standard deviation of the differences
  double lo = 0.0, hi = 0.0;   // t interval of the mean difference (NaN when n < 2)
  double t = 0.0;              // t statistic (inf when every difference is equal and non-zero)
  double p = 0.0;              // two-sided p-value (NaN when n < 2)
  double n_for_power80 = 0.0;  // pairs for 80 % power at this difference (t-corrected)
};

// Student's paired t-test of mean(a - b) = 0, a and b of equal length (pairs). A pair with a NaN
// (a metric without data) is left out: n counts the others.
PairedTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b,
                         double level = 0.95);

// A 64-bit FNV-1a hash of a string (seeds of the bootstrap per group).
uint64_t fnv1a(const std::string& s, uint64_t h = 14695981039346656037ull);

}  // namespace usvsim::stats
