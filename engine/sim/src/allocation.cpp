// The study's control mixer, the exact constrained allocation and the delay compensator;
// see allocation.hpp for the derivations and the choice of solver.
#include "usvsim/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace usvsim {

std::array<double, 3> mix(const MixerParams& p, double fx, double fy, double mz) {
  const double k = 1.0 / (2.0 * std::cos(p.alpha));
  const double m_stern = (mz - fy * p.x_bt) / p.y_st;  // yaw left to the stern pair
  return {k * (fx + m_stern), k * (fx - m_stern), fy};
}

std::array<double, 3> recompose(const MixerParams& p, const std::array<double, 3>& thrust) {
  const double ca = std::cos(p.alpha);
  const double fx = ca * (thrust[0] + thrust[1]);
  const double fy = thrust[2];
  const double mz = p.y_st * ca * (thrust[0] - thrust[1]) + p.x_bt * thrust[2];
  return {fx, fy, mz};
}

std::array<double, 3> recompose_exact(std::span<const ThrusterAxis> axes,
                                      std::span<const double> thrust) {
  std::array<double, 3> w{};
  const size_t n = std::min(axes.size(), thrust.size());
  for (size_t i = 0; i < n; ++i) {
    const ThrusterAxis& a = axes[i];
    const double fx = thrust[i] * a.dx;
    const double fy = thrust[i] * a.dy;
    w[0] += fx;
    w[1] += fy;
    w[2] += a.x * fy - a.y * fx;
  }
  return w;
}

namespace {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;  // row-major

// Weighted effectiveness matrix W B: column i is the weighted generalized force of 1 N of
// thruster i.
Mat3 weighted_effectiveness(const ExactMixerParams& p) {
  Mat3 bw{};
  for (size_t i = 0; i < 3; ++i) {
    const ThrusterAxis& a = p.thrusters[i];
    bw[0][i] = p.weights[0] * a.dx;
    bw[1][i] = p.weights[1] * a.dy;
    bw[2][i] = p.weights[2] * (a.x * a.dy - a.y * a.dx);
  }
  return bw;
}

double cost(const Mat3& bw, const Vec3& tw, const Vec3& t) {
  double j = 0.0;
  for (size_t r = 0; r < 3; ++r) {
    const double e = bw[r][0] * t[0] + bw[r][1] * t[1] + bw[r][2] * t[2] - tw[r];
    j += e * e;
  }
  return j;
}

// Solves the n x n system (n <= 3) a x = b in place by Gaussian elimination with partial
// pivoting. Returns false when a pivot is below `tiny` (singular for our purpose).
bool solve_small(Mat3& a, Vec3& b, size_t n, double tiny) {
  for (size_t c = 0; c < n; ++c) {
    size_t piv = c;
    for (size_t r = c + 1; r < n; ++r) {
      if (std::abs(a[r][c]) > std::abs(a[piv][c])) piv = r;
    }
    if (!(std::abs(a[piv][c]) > tiny)) return false;
    std::swap(a[c], a[piv]);
    std::swap(b[c], b[piv]);
    for (size_t r = c + 1; r < n; ++r) {
      const double f = a[r][c] / a[c][c];
      for (size_t k = c; k < n; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (size_t c = n; c-- > 0;) {
    double s = b[c];
    for (size_t k = c + 1; k < n; ++k) s -= a[c][k] * b[k];
    b[c] = s / a[c][c];
  }
  return true;
}

}  // namespace

double allocation_cost(const ExactMixerParams& p, const std::array<double, 3>& thrust, double fx,
                       double fy, double mz) {
  const Vec3 tw = {p.weights[0] * fx, p.weights[1] * fy, p.weights[2] * mz};
  return cost(weighted_effectiveness(p), tw, thrust);
}

std::array<double, 3> allocate_exact(const ExactMixerParams& p, double fx, double fy, double mz) {
  const Mat3 bw = weighted_effectiveness(p);
  const Vec3 tw = {p.weights[0] * fx, p.weights[1] * fy, p.weights[2] * mz};
  // Normal equations H T = g with H = (W B)^T (W B), g = (W B)^T W tau.
  Mat3 h{};
  Vec3 g{};
  double h_scale = 0.0;
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = 0; j < 3; ++j) {
      h[i][j] = bw[0][i] * bw[0][j] + bw[1][i] * bw[1][j] + bw[2][i] * bw[2][j];
      h_scale = std::max(h_scale, std::abs(h[i][j]));
    }
    g[i] = bw[0][i] * tw[0] + bw[1][i] * tw[1] + bw[2][i] * tw[2];
  }
  // A pivot below 1e-12 of the largest entry: the reduced problem is singular to working
  // precision (its minimiser is not unique); skipped, see allocation.hpp.
  const double tiny = 1e-12 * h_scale;

  Vec3 best{};
  double best_cost = std::numeric_limits<double>::infinity();
  // Active sets in a fixed order: state s_i = 0 free, 1 at min, 2 at max; code = sum s_i 3^i.
  // Code 0 (all free) comes first: when feasible it is the unconstrained optimum.
  for (int code = 0; code < 27; ++code) {
    int st[3] = {code % 3, (code / 3) % 3, code / 9};
    Vec3 t{};
    std::array<size_t, 3> free_idx{};
    size_t nf = 0;
    for (size_t i = 0; i < 3; ++i) {
      if (st[i] == 0) {
        free_idx[nf++] = i;
      } else {
        t[i] = st[i] == 1 ? p.thrusters[i].min : p.thrusters[i].max;
      }
    }
    if (nf > 0) {
      Mat3 a{};
      Vec3 b{};
      for (size_t r = 0; r < nf; ++r) {
        const size_t i = free_idx[r];
        b[r] = g[i];
        for (size_t k = 0; k < 3; ++k) {
          if (st[k] != 0) b[r] -= h[i][k] * t[k];
        }
        for (size_t c = 0; c < nf; ++c) a[r][c] = h[i][free_idx[c]];
      }
      if (!solve_small(a, b, nf, tiny)) continue;
      bool feasible = true;
      for (size_t r = 0; r < nf; ++r) {
        const ThrusterAxis& ax = p.thrusters[free_idx[r]];
        // Rounding margin of 1e-9 of the thruster's range (1e-7 N for the V2500).
        const double eps = 1e-9 * (ax.max - ax.min);
        if (b[r] < ax.min - eps || b[r] > ax.max + eps) {
          feasible = false;
          break;
        }
        t[free_idx[r]] = std::clamp(b[r], ax.min, ax.max);
      }
      if (!feasible) continue;
      if (nf == 3) return t;  // unconstrained optimum inside the box
    }
    const double j = cost(bw, tw, t);
    if (j < best_cost) {
      best_cost = j;
      best = t;
    }
  }
  return best;
}

DelayCompensator::DelayCompensator(const DelayCompensatorParams& params, double controller_period)
    : params_(params) {
  if (!(controller_period > 0.0) || !std::isfinite(controller_period)) {
    throw std::invalid_argument("delay compensator: controller period must be > 0 s");
  }
  for (size_t i = 0; i < 3; ++i) {
    if (!(params.tau_d[i] >= 0.0) || !std::isfinite(params.tau_d[i])) {
      throw std::invalid_argument("delay compensator: tau_d[" + std::to_string(i) +
                                  "] must be >= 0 s");
    }
  }
  if (!(params.lead_ratio >= 1.0) || !std::isfinite(params.lead_ratio)) {
    throw std::invalid_argument("delay compensator: lead_ratio must be >= 1");
  }
  for (size_t i = 0; i < 3; ++i) {
    const double tau_f = params.tau_d[i] / params.lead_ratio;
    a_[i] = tau_f > 0.0 ? std::exp(-controller_period / tau_f) : 0.0;
  }
}

void DelayCompensator::reset() {
  started_ = false;
  x_ = {};
}

std::array<double, 3> DelayCompensator::compensate(const std::array<double, 3>& gamma) {
  if (!params_.enabled) return gamma;
  if (!started_) {
    x_ = gamma;
    started_ = true;
  }
  const double n = params_.lead_ratio;
  std::array<double, 3> out{};
  for (size_t i = 0; i < 3; ++i) {
    if (params_.tau_d[i] == 0.0) {
      out[i] = gamma[i];
      continue;
    }
    // C(s) = N - (N - 1) / (1 + tau_f s): the low-pass part with the newest input.
    x_[i] = a_[i] * x_[i] + (1.0 - a_[i]) * gamma[i];
    out[i] = n * gamma[i] - (n - 1.0) * x_[i];
  }
  return out;
}

namespace {
MixerParams checked(MixerParams m) {
  if (!(m.y_st > 0.0) || !std::isfinite(m.y_st)) {
    throw std::invalid_argument("mixer: y_st must be > 0 m");
  }
  if (!(std::abs(m.alpha) < 0.5 * std::numbers::pi) || !std::isfinite(m.alpha)) {
    throw std::invalid_argument("mixer: |alpha| must be < pi/2 rad");
  }
  if (!std::isfinite(m.x_bt)) throw std::invalid_argument("mixer: x_bt must be finite");
  return m;
}

ExactMixerParams checked(ExactMixerParams e, MixerKind kind) {
  if (kind != MixerKind::Exact) return e;
  for (size_t i = 0; i < 3; ++i) {
    const ThrusterAxis& a = e.thrusters[i];
    if (!(a.min <= 0.0) || !(a.max > 0.0) || !std::isfinite(a.min) || !std::isfinite(a.max) ||
        !std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.dx) ||
        !std::isfinite(a.dy)) {
      throw std::invalid_argument("exact mixer: thruster " + std::to_string(i) +
                                  " needs finite geometry and min <= 0 < max");
    }
    if (!(e.weights[i] > 0.0) || !std::isfinite(e.weights[i])) {
      throw std::invalid_argument("exact mixer: weights must be > 0");
    }
  }
  return e;
}
}  // namespace

Allocator::Allocator(MixerKind kind, MixerParams mixer, ExactMixerParams exact,
                     DelayCompensatorParams delay, double controller_period)
    : kind_(kind),
      mixer_(kind == MixerKind::Paper ? checked(mixer) : mixer),
      exact_(checked(exact, kind)),
      delay_(delay, controller_period) {}

}  // namespace usvsim
