// The statistics of bench reports (usvsim/bench_stats.hpp) on data with known answers:
// closed forms of Student's t for 1 and 2 degrees of freedom, reference values computed
// with SciPy 1.10.1 (scipy.stats.t, scipy.stats.beta, scipy.stats.ttest_rel), and bootstrap
// cases whose percentiles are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "usvsim/bench_stats.hpp"

namespace st = usvsim::stats;

namespace {

// The continued fraction is iterated to a relative step of 1e-15; 1e-12 leaves room for the
// rounding of lgamma/exp, far below any digit a report prints.
constexpr double kTight = 1e-12;

TEST(BenchStats, StudentTCdfMatchesClosedForms) {
  for (double t : {-30.0, -3.0, -1.0, -0.2, 0.0, 0.5, 1.0, 2.5, 12.0}) {
    // df = 1 is the Cauchy distribution; df = 2 has F(t) = 1/2 + t / (2 sqrt(2 + t^2)).
    EXPECT_NEAR(st::student_t_cdf(t, 1.0), 0.5 + std::atan(t) / std::numbers::pi, kTight) << t;
    EXPECT_NEAR(st::student_t_cdf(t, 2.0), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), kTight) << t;
  }
}

TEST(BenchStats, MatchesSciPyReferenceValues) {
  EXPECT_NEAR(st::student_t_cdf(1.5, 3.0), 0.8847080673775886, kTight);
  EXPECT_NEAR(st::student_t_cdf(-2.2, 7.5), 0.030599732953058022, kTight);
  EXPECT_NEAR(st::incomplete_beta(0.3, 2.5, 4.0), 0.3521975859067672, kTight);
  // Quantiles by bisection to 1e-14 relative.
  EXPECT_NEAR(st::student_t_quantile(0.975, 1.0), 12.706204736432095, 1e-9);
  EXPECT_NEAR(st::student_t_quantile(0.975, 4.0), 2.7764451051977987, 1e-10);
  EXPECT_NEAR(st::student_t_quantile(0.975, 29.0), 2.045229642132703, 1e-10);
  EXPECT_NEAR(st::student_t_quantile(0.025, 4.0), -2.7764451051977987, 1e-10);
}

TEST(BenchStats, PairedTTestMatchesSciPy) {
  // scipy.stats.ttest_rel(a, b): statistic 0.8583950752789506, pvalue 0.4390679909357405;
  // the 95 % interval mean(d) -/+ t.ppf(0.975, 4) sd(d)/sqrt(5).
  const std::vector<double> a{5.1, 2.9, 9.1, 4.0, 7.2}, b{5.0, 2.8, 8.5, 4.4, 6.9};
  const auto r = st::paired_t_test(a, b);
  EXPECT_EQ(r.n, 5);
  EXPECT_NEAR(r.mean_diff, 0.14, 1e-12);
  EXPECT_NEAR(r.t, 0.8583950752789506, 1e-10);
  EXPECT_NEAR(r.p, 0.4390679909357405, 1e-10);
  EXPECT_NEAR(r.lo, -0.31282449296598736, 1e-10);
  EXPECT_NEAR(r.hi, 0.5928244929659869, 1e-10);
  // A clear difference (the shape of the paper's calm case): t = -258.5, p = 1.34359e-9.
  const std::vector<double> x{0.0115, 0.0111, 0.0117, 0.0113, 0.0116},
      y{0.0321, 0.0317, 0.0327, 0.0319, 0.0322};
  const auto c = st::paired_t_test(x, y);
  EXPECT_NEAR(c.t, -258.50000000000097, 1e-6);
  EXPECT_NEAR(c.p / 1.3435868157446974e-09, 1.0, 1e-6);
  EXPECT_LT(c.hi, 0.0);
}

TEST(BenchStats, PairedTTestEdgeCases) {
  EXPECT_TRUE(std::isnan(st::paired_t_test({1.0}, {0.0}).p));  // one pair: no test
  const auto same = st::paired_t_test({1.0, 2.0, 3.0}, {1.0, 2.0, 3.0});
  EXPECT_EQ(same.p, 1.0);
  EXPECT_EQ(same.mean_diff, 0.0);
  const auto shift = st::paired_t_test({2.0, 3.0, 4.0}, {1.0, 2.0, 3.0});  // equal differences
  EXPECT_EQ(shift.p, 0.0);
  EXPECT_THROW(st::paired_t_test({1.0}, {1.0, 2.0}), std::invalid_argument);
}

TEST(BenchStats, PowerSampleSizeMatchesTheTextbookValue) {
  // Differences with mean 1 and standard deviation 1 (effect size d_z = 1): the paired t-test
  // needs n = 10 pairs for 80 % power at 5 % two-sided. Exact power from the noncentral t
  // (scipy.stats.nct, noncentrality sqrt(n)): 0.748 at n = 9, 0.803 at n = 10.
  const auto r = st::paired_t_test({0.0, 1.0, 2.0}, {0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(r.sd_diff, 1.0);
  EXPECT_EQ(r.n_for_power80, 10.0);
}

TEST(BenchStats, BootstrapOfTwoPointsHasExactPercentiles) {
  // Resampled means of {0, 1} are 0, 0.5, 1 with probabilities 1/4, 1/2, 1/4: the 2.5 % and
  // 97.5 % quantiles of 10 000 of them are 0 and 1 (about 2500 of each, far above the 250
  // needed, whatever the seed).
  for (uint64_t seed : {1ull, 2ull, 12345ull}) {
    const auto r = st::bootstrap_mean_ci({0.0, 1.0}, seed);
    EXPECT_EQ(r.n, 2);
    EXPECT_EQ(r.mean, 0.5);
    EXPECT_EQ(r.lo, 0.0);
    EXPECT_EQ(r.hi, 1.0);
  }
  const auto c = st::bootstrap_mean_ci({3.0, 3.0, 3.0}, 7);
  EXPECT_EQ(c.lo, 3.0);
  EXPECT_EQ(c.hi, 3.0);
  EXPECT_TRUE(std::isnan(st::bootstrap_mean_ci({1.0}, 7).lo));
}

TEST(BenchStats, BootstrapIsSeededAndMatchesTheNormalIntervalForLargeSamples) {
  std::mt19937_64 gen(42);  // std::mt19937_64's sequence is fixed by the standard
  std::vector<double> v;
  for (int i = 0; i < 400; ++i) {
    // Box-Muller from two uniforms in (0, 1].
    const double u1 = (static_cast<double>(gen() >> 11) + 1.0) / 9007199254740992.0;
    const double u2 = static_cast<double>(gen() >> 11) / 9007199254740992.0;
    v.push_back(10.0 +
                2.0 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2));
  }
  const auto a = st::bootstrap_mean_ci(v, 99), b = st::bootstrap_mean_ci(v, 99);
  EXPECT_EQ(a.lo, b.lo);  // same seed, same interval
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_NE(st::bootstrap_mean_ci(v, 100).lo, a.lo);
  double m = 0.0, ss = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) ss += (x - m) * (x - m);
  const double se =
      std::sqrt(ss / (static_cast<double>(v.size()) - 1.0) / static_cast<double>(v.size()));
  // For n = 400 the mean is normal to within a fraction of a percent, so the percentile
  // interval is mean -/+ 1.96 se; 10 000 resamples estimate a 2.5 % quantile with a standard
  // error of about 2.5 % of the half-width, so 10 % is four of those errors.
  EXPECT_NEAR(a.hi - a.mean, 1.959964 * se, 0.10 * 1.959964 * se);
  EXPECT_NEAR(a.mean - a.lo, 1.959964 * se, 0.10 * 1.959964 * se);
}

}  // namespace

namespace {

// A metric without data is NaN: it is left out of a mean, a CI and a paired test, never a 0.
TEST(BenchStats, MissingValuesAreLeftOutNotCountedAsZero) {
  const double nan = std::nan("");
  const auto ci = st::bootstrap_mean_ci({2.0, nan, 4.0, nan}, 5);
  EXPECT_EQ(ci.n, 2);
  EXPECT_DOUBLE_EQ(ci.mean, 3.0);
  EXPECT_EQ(ci.lo, st::bootstrap_mean_ci({2.0, 4.0}, 5).lo);
  const auto none = st::bootstrap_mean_ci({nan, nan}, 5);
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  // The pairs (1, 0) and (3, 1) with data; (nan, 5) and (7, nan) left out.
  const auto t = st::paired_t_test({1.0, nan, 3.0, 7.0}, {0.0, 5.0, 1.0, nan});
  const auto ref = st::paired_t_test({1.0, 3.0}, {0.0, 1.0});
  EXPECT_EQ(t.n, 2);
  EXPECT_DOUBLE_EQ(t.mean_diff, 1.5);
  EXPECT_EQ(t.p, ref.p);
  EXPECT_TRUE(std::isnan(st::paired_t_test({nan}, {1.0}).mean_diff));
}

}  // namespace
