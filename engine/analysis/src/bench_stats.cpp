#include "usvsim/bench_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace usvsim::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// splitmix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014): fully specified, so the bootstrap is the same on every platform.
struct SplitMix64 {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

// Quantile q of sorted values, linear interpolation between order statistics (the "type 7"
// definition of Hyndman and Fan, 1996, the default of R and numpy).
double quantile_sorted(const std::vector<double>& v, double q) {
  const double h = (static_cast<double>(v.size()) - 1.0) * q;
  const auto i = static_cast<size_t>(std::floor(h));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (h - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

// The continued fraction of I_x(a, b) (Abramowitz and Stegun 26.5.8), evaluated by the
// modified Lentz method (Press et al., Numerical Recipes, 3rd ed., section 6.4); converges
// fast for x < (a + 1) / (a + b + 2).
double beta_continued_fraction(double x, double a, double b) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    // Even step d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m)).
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    // Odd step d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)).
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) break;
  }
  return h;
}

}  // namespace

uint64_t fnv1a(const std::string& s, uint64_t h) {
  for (const char c : s) {
    h ^= static_cast<uint64_t>(static_cast<unsigned char>(c));
    h *= 1099511628211ull;
  }
  return h;
}

double incomplete_beta(double x, double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(x <= 1.0)) return kNaN;
  if (x == 0.0 || x == 1.0) return x;
  const double ln_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  // I_x(a, b) = 1 - I_{1-x}(b, a): use the side on which the fraction converges.
  if (x < (a + 1.0) / (a + b + 2.0))
    return std::exp(ln_front) * beta_continued_fraction(x, a, b) / a;
  return 1.0 - std::exp(ln_front) * beta_continued_fraction(1.0 - x, b, a) / b;
}

double student_t_cdf(double t, double df) {
  if (std::isnan(t) || !(df > 0.0)) return kNaN;
  if (std::isinf(t)) return t > 0.0 ? 1.0 : 0.0;
  // P(|T| > |t|) = I_{df/(df+t^2)}(df/2, 1/2) (Abramowitz and Stegun 26.7.1 with 26.5.27).
  const double tail = 0.5 * incomplete_beta(df / (df + t * t), 0.5 * df, 0.5);
  return t > 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0) || !(df > 0.0)) return kNaN;
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -student_t_quantile(1.0 - p, df);
  // Bisection on the monotone CDF: 200 halvings of [0, 1e8] reach double resolution.
  double lo = 0.0, hi = 1e8;
  for (int i = 0; i < 200 && hi - lo > 1e-14 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanCI bootstrap_mean_ci(const std::vector<double>& all_values, uint64_t seed, int resamples,
                         double level) {
  std::vector<double> values;  // the ones with data: a NaN is missing, never a 0
  for (const double v : all_values) {
    if (!std::isnan(v)) values.push_back(v);
  }
  MeanCI r;
  r.n = static_cast<int>(values.size());
  if (r.n == 0) {
    r.mean = r.lo = r.hi = kNaN;
    return r;
  }
  double sum = 0.0;
  for (const double v : values) sum += v;
  r.mean = sum / r.n;
  if (r.n < 2 || resamples < 2) {
    r.lo = r.hi = kNaN;
    return r;
  }
  SplitMix64 rng{seed};
  std::vector<double> means(static_cast<size_t>(resamples));
  const auto n = static_cast<uint64_t>(r.n);
  for (auto& m : means) {
    double s = 0.0;
    // The modulo bias of rng() % n is below n / 2^64: negligible for any repetition count.
    for (int k = 0; k < r.n; ++k) s += values[static_cast<size_t>(rng.next() % n)];
    m = s / r.n;
  }
  std::sort(means.begin(), means.end());
  r.lo = quantile_sorted(means, 0.5 * (1.0 - level));
  r.hi = quantile_sorted(means, 0.5 * (1.0 + level));
  return r;
}

PairedTest paired_t_test(const std::vector<double>& all_a, const std::vector<double>& all_b,
                         double level) {
  if (all_a.size() != all_b.size()) throw std::invalid_argument("paired_t_test: unequal lengths");
  std::vector<double> a, b;  // the pairs with both values: a NaN is missing, never a 0
  for (size_t i = 0; i < all_a.size(); ++i) {
    if (!std::isnan(all_a[i]) && !std::isnan(all_b[i])) {
      a.push_back(all_a[i]);
      b.push_back(all_b[i]);
    }
  }
  PairedTest r;
  r.n = static_cast<int>(a.size());
  if (r.n == 0) {
    r.mean_diff = r.sd_diff = r.lo = r.hi = r.t = r.p = r.n_for_power80 = kNaN;
    return r;
  }
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += a[i] - b[i];
  r.mean_diff = sum / r.n;
  if (r.n < 2) {
    r.sd_diff = r.lo = r.hi = r.t = r.p = r.n_for_power80 = kNaN;
    return r;
  }
  double ss = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double e = a[i] - b[i] - r.mean_diff;
    ss += e * e;
  }
  const double df = r.n - 1.0;
  r.sd_diff = std::sqrt(ss / df);
  const double se = r.sd_diff / std::sqrt(static_cast<double>(r.n));
  const double tq = student_t_quantile(0.5 * (1.0 + level), df);
  r.lo = r.mean_diff - tq * se;
  r.hi = r.mean_diff + tq * se;
  if (se > 0.0) {
    r.t = r.mean_diff / se;
    r.p = 2.0 * student_t_cdf(-std::abs(r.t), df);
  } else {
    r.t = r.mean_diff == 0.0 ? 0.0
                             : std::copysign(std::numeric_limits<double>::infinity(), r.mean_diff);
    r.p = r.mean_diff == 0.0 ? 1.0 : 0.0;
  }
  // Pairs for 80 % power of the two-sided 5 % paired t-test at the observed effect: the
  // smallest n with n >= ((t_{0.975,n-1} + t_{0.80,n-1}) sd / |mean|)^2, the usual t-corrected
  // form of the normal sample-size formula, started from the normal value
  // ((1.959964 + 0.841621) sd / |mean|)^2 and stepped up one pair at a time.
  if (r.mean_diff == 0.0) {
    r.n_for_power80 = std::numeric_limits<double>::infinity();
  } else {
    const double ratio = r.sd_diff / std::abs(r.mean_diff);
    double n = std::max(2.0, std::ceil(std::pow((1.959964 + 0.841621) * ratio, 2)));
    for (int it = 0; it < 1000 && n < 1e9; ++it) {
      const double need = std::pow(
          (student_t_quantile(0.975, n - 1.0) + student_t_quantile(0.8, n - 1.0)) * ratio, 2);
      if (n >= need) break;
      n += 1.0;  // the correction adds a few pairs: step, do not overshoot
    }
    r.n_for_power80 = n;
  }
  return r;
}

}  // namespace usvsim::stats
