#include "usvsim/hydro/waves.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "spectrum_internal.hpp"
#include "usvsim/hydro/rng.hpp"
#include "usvsim/hydro/units.hpp"

namespace usvsim::hydro {

namespace {

using detail::bad;
using detail::integrate;
using detail::require_finite;

using usvsim::hydro::kPi;
constexpr double kTwoPi = 2.0 * kPi;

// Discretisation (see WaveField::build in the header).
constexpr double kEnergyCutLow = 1e-5;   // fraction of m0 left out below w_lo
constexpr double kEnergyCutHigh = 3e-3;  // fraction of m0 left out above w_hi

// Evaluation kernel layout.
constexpr size_t kLanes = 4;   // SoA arrays padded to a multiple of this (partial-sum lanes)
constexpr size_t kBlock = 64;  // components per block: the recurrence state lives on the stack

// ---- Evaluation kernels -------------------------------------------------------------------

// sin and cos of one double argument, written so that GCC vectorises loops over it (no
// branches, no table, no integer quadrant logic): Cody–Waite reduction to r in [-pi, pi]
// (Cody & Waite 1980, "Software manual for the elementary functions"; 2 pi split in three
// parts of which the first two have 26 significant bits, so n * C1 and n * C2 are exact for
// |n| < 2^27, i.e. |psi| < 8e8 rad), then Taylor series of sin and cos at h = r/2 (|h| <= pi/2;
// truncation errors < 2e-18 and < 2e-17), then the double-angle formulas
// sin r = 2 sin h cos h, cos r = 1 - 2 sin^2 h. Accurate to a few 1e-16 absolute.
constexpr double kInvTwoPi = 0.15915494309189535;
constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 * 2^52: (x + M) - M rounds x to int
constexpr double kTwoPi1 = 6.283185362815857;
constexpr double kTwoPi2 = -5.563627070159782e-08;
constexpr double kTwoPi3 = 2.4492935982947064e-16;

inline void sincos_fast(double psi, double& sin_out, double& cos_out) {
  const double n = (psi * kInvTwoPi + kRoundMagic) - kRoundMagic;
  const double r = ((psi - n * kTwoPi1) - n * kTwoPi2) - n * kTwoPi3;
  const double h = 0.5 * r;
  const double z = h * h;
  // sin h: 1/(2m+1)! with alternating signs, to h^21.
  const double sp = 1.0 / 51090942171709440000.0 * z - 1.0 / 121645100408832000.0;
  const double sh =
      h * (1.0 + z * (-1.0 / 6.0 +
                      z * (1.0 / 120.0 +
                           z * (-1.0 / 5040.0 +
                                z * (1.0 / 362880.0 +
                                     z * (-1.0 / 39916800.0 +
                                          z * (1.0 / 6227020800.0 +
                                               z * (-1.0 / 1307674368000.0 +
                                                    z * (1.0 / 355687428096000.0 + z * sp)))))))));
  // cos h: 1/(2m)! with alternating signs, to h^20.
  const double ch =
      1.0 + z * (-0.5 +
                 z * (1.0 / 24.0 +
                      z * (-1.0 / 720.0 +
                           z * (1.0 / 40320.0 +
                                z * (-1.0 / 3628800.0 +
                                     z * (1.0 / 479001600.0 +
                                          z * (-1.0 / 87178291200.0 +
                                               z * (1.0 / 20922789888000.0 +
                                                    z * (-1.0 / 6402373705728000.0 +
                                                         z * (1.0 / 2432902008176640000.0))))))))));
  sin_out = 2.0 * sh * ch;
  cos_out = 1.0 - 2.0 * sh * sh;
}

// Sum of kLanes partial sums in a fixed order (deterministic for a given build).
inline double lane_sum(const double* v) { return (v[0] + v[1]) + (v[2] + v[3]); }

// Raw pointers to the per-component constants (the kernel's view of a WaveField).
struct Coefs {
  const double *kx, *ky, *omega, *phase;
  const double *a, *akx, *aky, *vx, *vy, *vz, *ax, *ay, *az, *kvx, *kvy;
};

// (cos, sin) of each component's phase at (x, y, t).
inline void phase_block(const Coefs& q, size_t j0, size_t nb, double x, double y, double t,
                        double* c, double* s) {
  for (size_t b = 0; b < nb; ++b) {
    const size_t g = j0 + b;
    sincos_fast(q.kx[g] * x + q.ky[g] * y - q.omega[g] * t + q.phase[g], s[b], c[b]);
  }
}

// ---- Float kernels for the line / grid hot paths ------------------------------------------
// The phase is formed and reduced to [-pi, pi] in double (it reaches 1e4-1e5 rad); sin/cos of
// the reduced angle, the recurrence and the sums run in float on SoA arrays (4 lanes per SSE
// register instead of 2). Errors: ~1e-7 relative per sin/cos, growing by ~3e-7 per recurrence
// step, re-seeded every kChunkF points.
constexpr size_t kChunkF = 64;

inline void sincos_float(double psi, float& sin_out, float& cos_out) {
  const double n = (psi * kInvTwoPi + kRoundMagic) - kRoundMagic;
  const double r = ((psi - n * kTwoPi1) - n * kTwoPi2) - n * kTwoPi3;
  const float h = static_cast<float>(0.5 * r);  // |h| <= pi/2
  const float z = h * h;
  // Taylor series to h^11 and h^12: truncation errors < 6e-8 and < 7e-9 at |h| = pi/2.
  const float sh =
      h * (1.0f +
           z * (-1.0f / 6.0f +
                z * (1.0f / 120.0f +
                     z * (-1.0f / 5040.0f + z * (1.0f / 362880.0f + z * (-1.0f / 39916800.0f))))));
  const float ch =
      1.0f + z * (-0.5f + z * (1.0f / 24.0f +
                               z * (-1.0f / 720.0f +
                                    z * (1.0f / 40320.0f +
                                         z * (-1.0f / 3628800.0f + z * (1.0f / 479001600.0f))))));
  sin_out = 2.0f * sh * ch;
  cos_out = 1.0f - 2.0f * sh * sh;
}

struct FloatCoefs {
  const float *a, *akx, *aky, *vx, *vy, *vz, *ax, *ay, *az, *kvx, *kvy;
};

inline float lane_sum_f(const float* v) { return (v[0] + v[1]) + (v[2] + v[3]); }

inline void phase_block_f(const Coefs& q, size_t j0, size_t nb, double x, double y, double t,
                          float* c, float* s) {
  for (size_t b = 0; b < nb; ++b) {
    const size_t g = j0 + b;
    sincos_float(q.kx[g] * x + q.ky[g] * y - q.omega[g] * t + q.phase[g], s[b], c[b]);
  }
}

inline void step_block_f(const Coefs& q, size_t j0, size_t nb, double dx, double dy, float* cd,
                         float* sd) {
  for (size_t b = 0; b < nb; ++b) {
    const size_t g = j0 + b;
    sincos_float(q.kx[g] * dx + q.ky[g] * dy, sd[b], cd[b]);
  }
}

// Adds the contribution of components [j0, j0 + nb) to `o`, given (c, s) = (cos, sin) of their
// phases at this point; T is double (Coefs) or float (FloatCoefs), same member names. nb is a
// multiple of kLanes. Partial sums per lane keep the loop free of one serial chain so that the
// compiler vectorises it without reassociating (no -ffast-math). With kAdvance, (c, s) then
// move on to the next point along the line by the rotation (cd, sd) = (cos, sin) of the phase
// step: cos(p + d) = cos p cos d - sin p sin d, sin(p + d) = sin p cos d + cos p sin d (exact
// angle addition; only rounding accumulates).
template <class T, class Q, bool kAdvance>
inline void point_block_t(const Q& q, size_t j0, size_t nb, T* c, T* s, const T* cd, const T* sd,
                          WaveSample& o) {
  T e[kLanes] = {}, sx[kLanes] = {}, sy[kLanes] = {};
  T ux[kLanes] = {}, uy[kLanes] = {}, uz[kLanes] = {};
  T wx[kLanes] = {}, wy[kLanes] = {}, wz[kLanes] = {};
  T gux[kLanes] = {}, guy[kLanes] = {};
  for (size_t j = 0; j < nb; j += kLanes) {
    for (size_t l = 0; l < kLanes; ++l) {
      const size_t b = j + l;
      const size_t g = j0 + b;
      const T cc = c[b];
      const T ss = s[b];
      gux[l] += q.kvx[g] * cc;
      guy[l] += q.kvy[g] * cc;
      e[l] += q.a[g] * cc;
      sx[l] += q.akx[g] * ss;
      sy[l] += q.aky[g] * ss;
      ux[l] += q.vx[g] * cc;
      uy[l] += q.vy[g] * cc;
      uz[l] += q.vz[g] * ss;
      wx[l] += q.ax[g] * ss;
      wy[l] += q.ay[g] * ss;
      wz[l] += q.az[g] * cc;
      if constexpr (kAdvance) {
        c[b] = cc * cd[b] - ss * sd[b];
        s[b] = ss * cd[b] + cc * sd[b];
      }
    }
  }
  const auto sum = [](const T* v) { return static_cast<double>((v[0] + v[1]) + (v[2] + v[3])); };
  o.eta += sum(e);
  o.deta_dx -= sum(sx);
  o.deta_dy -= sum(sy);
  o.vel_N.x() += sum(ux);
  o.vel_N.y() += sum(uy);
  o.vel_N.z() -= sum(uz);
  o.acc_N.x() += sum(wx);
  o.acc_N.y() += sum(wy);
  o.acc_N.z() += sum(wz);
  o.dvel_dd_N.x() -= sum(gux);
  o.dvel_dd_N.y() -= sum(guy);
}

inline float point_block_eta_f(const float* a, size_t nb, float* c, float* s, const float* cd,
                               const float* sd) {
  float e[kLanes] = {};
  for (size_t j = 0; j < nb; j += kLanes) {
    for (size_t l = 0; l < kLanes; ++l) {
      const size_t b = j + l;
      const float cc = c[b];
      const float ss = s[b];
      e[l] += a[b] * cc;
      c[b] = cc * cd[b] - ss * sd[b];
      s[b] = ss * cd[b] + cc * sd[b];
    }
  }
  return lane_sum_f(e);
}

}  // namespace

// The kernels' view of a WaveField's arrays (a friend of WaveField).
struct WaveFieldAccess {
  static Coefs coefs(const WaveField& f) {
    return Coefs{f.kx_.data(),  f.ky_.data(),  f.omega_.data(), f.phase_.data(), f.amp_.data(),
                 f.akx_.data(), f.aky_.data(), f.vx_.data(),    f.vy_.data(),    f.vz_.data(),
                 f.ax_.data(),  f.ay_.data(),  f.az_.data(),    f.kvx_.data(),   f.kvy_.data()};
  }
  static FloatCoefs float_coefs(const WaveField& f) {
    const size_t m = f.kx_.size();
    const float* p = f.f32_.data();
    return FloatCoefs{p,         p + m,     p + 2 * m, p + 3 * m, p + 4 * m, p + 5 * m,
                      p + 6 * m, p + 7 * m, p + 8 * m, p + 9 * m, p + 10 * m};
  }
  // The double kernels' loop over blocks of kBlock components: the phases' cos and sin at
  // (x, y, t) in c, s, then body(q, j0, nb, c, s).
  template <class Body>
  static void phase_blocks(const WaveField& f, double x, double y, double t, Body&& body) {
    const Coefs q = coefs(f);
    const size_t padded = f.kx_.size();
    alignas(64) double c[kBlock], s[kBlock];
    for (size_t j0 = 0; j0 < padded; j0 += kBlock) {
      const size_t nb = std::min(kBlock, padded - j0);
      phase_block(q, j0, nb, x, y, t, c, s);  // one sin/cos per component for every output
      body(q, j0, nb, c, s);
    }
  }
  // The float kernels' loop over blocks of kBlock components: the rotation of the phases over
  // one point step (dx, dy) in cd, sd, then body(q, fq, j0, nb, cd, sd).
  template <class Body>
  static void step_blocks(const WaveField& f, double dx, double dy, Body&& body) {
    const Coefs q = coefs(f);
    const FloatCoefs fq = float_coefs(f);
    const size_t padded = f.kx_.size();
    alignas(64) float cd[kBlock], sd[kBlock];
    for (size_t j0 = 0; j0 < padded; j0 += kBlock) {
      const size_t nb = std::min(kBlock, padded - j0);
      step_block_f(q, j0, nb, dx, dy, cd, sd);
      body(q, fq, j0, nb, cd, sd);
    }
  }
};

WaveField WaveField::build(const WaveSpec& spec, uint64_t wave_stream_seed) {
  const ResolvedSea sea = resolve(spec);
  WaveField f;
  f.depth_ref_ = spec.depth_ref;
  f.g_ = spec.g;
  if (sea.kind == SpectrumKind::None) return f;  // calm sea
  f.hs_target_ = sea.hs;
  f.tp_target_ = kTwoPi / sea.omega_peak;
  const double wp = sea.omega_peak;

  // Continuous CDF of S on a geometric grid 0.2 wp .. 50 wp (both spectra carry < 1e-8 of m0
  // below 0.2 wp and < 1e-5 above 50 wp), to place the energy cut-offs.
  constexpr size_t kGrid = 2000;
  const double g_lo = 0.2 * wp;
  const double ratio = std::pow(250.0, 1.0 / static_cast<double>(kGrid));
  std::vector<double> grid(kGrid + 1), cdf(kGrid + 1, 0.0);
  grid[0] = g_lo;
  for (size_t i = 1; i <= kGrid; ++i) {
    grid[i] = grid[i - 1] * ratio;
    cdf[i] = cdf[i - 1] + integrate(sea, spec, grid[i - 1], grid[i], 1);
  }
  const double total = cdf.back();
  auto invert = [&](double target) {
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), target);
    const size_t i = std::clamp<size_t>(static_cast<size_t>(it - cdf.begin()), 1, kGrid);
    const double frac = (target - cdf[i - 1]) / (cdf[i] - cdf[i - 1]);
    return grid[i - 1] + std::clamp(frac, 0.0, 1.0) * (grid[i] - grid[i - 1]);
  };
  const double w_lo = invert(kEnergyCutLow * total);
  const double w_hi = invert((1.0 - kEnergyCutHigh) * total);

  Rng freq_rng(stream_seed(wave_stream_seed, "frequency"));
  Rng phase_rng(stream_seed(wave_stream_seed, "phase"));
  Rng dir_rng(stream_seed(wave_stream_seed, "direction"));
  const double theta0 = (spec.from_deg + 180.0) * kPi / 180.0;  // mean direction TO
  const size_t n = static_cast<size_t>(spec.n_components);
  const double log_step = std::log(w_hi / w_lo) / static_cast<double>(n);
  for (size_t i = 0; i < n; ++i) {
    const double lo = w_lo * std::exp(log_step * static_cast<double>(i));
    const double hi = (i + 1 == n) ? w_hi : w_lo * std::exp(log_step * static_cast<double>(i + 1));
    WaveComponent c;
    c.omega = freq_rng.uniform(lo, hi);
    c.amplitude = std::sqrt(2.0 * integrate(sea, spec, lo, hi, 4));
    c.phase = phase_rng.uniform(0.0, kTwoPi);
    double dtheta = 0.0;
    if (spec.spreading_s > 0.0) {
      // Rejection sampling of D(u) ∝ cos^{2s}(u/2), u in [-pi, pi) (its maximum is 1 at u = 0).
      for (;;) {
        dtheta = dir_rng.uniform(-kPi, kPi);
        if (dir_rng.uniform() < std::pow(std::cos(0.5 * dtheta), 2.0 * spec.spreading_s)) break;
      }
    }
    double theta = std::fmod(theta0 + dtheta, kTwoPi);
    if (theta < 0.0) theta += kTwoPi;
    c.direction = theta;
    f.push(c);
  }
  f.finish();
  return f;
}

WaveField WaveField::from_components(std::span<const WaveComponent> components, double depth_ref,
                                     double g) {
  if (!std::isfinite(depth_ref) || depth_ref < 0.0) {
    bad("depth_ref", depth_ref, "kinematics depth must be a finite number >= 0 m");
  }
  if (!std::isfinite(g) || !(g > 0.0)) bad("g", g, "gravity must be a finite number > 0");
  WaveField f;
  f.depth_ref_ = depth_ref;
  f.g_ = g;
  double a_max = -1.0;
  for (const WaveComponent& c : components) {
    if (!std::isfinite(c.amplitude) || c.amplitude < 0.0) {
      bad("WaveComponent.amplitude", c.amplitude, "must be a finite number >= 0 m");
    }
    if (!std::isfinite(c.omega) || !(c.omega > 0.0)) {
      bad("WaveComponent.omega", c.omega, "must be a finite number > 0 rad/s");
    }
    require_finite("WaveComponent.direction", c.direction);
    require_finite("WaveComponent.phase", c.phase);
    f.push(c);
    if (c.amplitude > a_max) {
      a_max = c.amplitude;
      f.tp_target_ = kTwoPi / c.omega;
    }
  }
  f.finish();
  f.hs_target_ = 4.0 * std::sqrt(f.m0());
  return f;
}

void WaveField::push(const WaveComponent& c) {
  const double k = c.omega * c.omega / g_;  // deep-water dispersion
  const double decay = std::exp(-k * depth_ref_);
  const double aw = c.amplitude * c.omega * decay;
  const double aw2 = aw * c.omega;
  const double ct = std::cos(c.direction);
  const double st = std::sin(c.direction);
  amp_.push_back(c.amplitude);
  omega_.push_back(c.omega);
  k_.push_back(k);
  dir_.push_back(c.direction);
  phase_.push_back(c.phase);
  kx_.push_back(k * ct);
  ky_.push_back(k * st);
  akx_.push_back(c.amplitude * k * ct);
  aky_.push_back(c.amplitude * k * st);
  vx_.push_back(aw * ct);
  vy_.push_back(aw * st);
  vz_.push_back(aw);
  ax_.push_back(aw2 * ct);
  ay_.push_back(aw2 * st);
  az_.push_back(aw2);
  kvx_.push_back(k * aw * ct);
  kvy_.push_back(k * aw * st);
  ++n_;
}

void WaveField::finish() {
  // Zero-amplitude padding: contributes exactly 0 to every sum.
  const size_t padded = (n_ + kLanes - 1) / kLanes * kLanes;
  for (auto* v : {&amp_, &omega_, &k_, &dir_, &phase_, &kx_, &ky_, &akx_, &aky_, &vx_, &vy_, &vz_,
                  &ax_, &ay_, &az_, &kvx_, &kvy_}) {
    v->resize(padded, 0.0);
    v->shrink_to_fit();
  }
  // Float copies of the 11 sum coefficients, one array [a | akx | aky | vx | vy | vz | ax |
  // ay | az | kvx | kvy], each `padded` long.
  f32_.assign(11 * padded, 0.0f);
  size_t off = 0;
  for (const auto* v : {&amp_, &akx_, &aky_, &vx_, &vy_, &vz_, &ax_, &ay_, &az_, &kvx_, &kvy_}) {
    for (size_t i = 0; i < padded; ++i) f32_[off + i] = static_cast<float>((*v)[i]);
    off += padded;
  }
}

double WaveField::m0() const {
  double sum = 0.0;
  for (size_t i = 0; i < n_; ++i) sum += 0.5 * amp_[i] * amp_[i];
  return sum;
}

WaveComponent WaveField::component(size_t i) const {
  if (i >= n_) {
    throw std::out_of_range("WaveField::component(" + std::to_string(i) + "): only " +
                            std::to_string(n_) + " components");
  }
  return WaveComponent{amp_[i], omega_[i], k_[i], dir_[i], phase_[i]};
}

WaveSample WaveField::sample(double x_N, double y_N, double t) const {
  WaveSample o;
  if (n_ == 0) return o;
  WaveFieldAccess::phase_blocks(
      *this, x_N, y_N, t, [&](const Coefs& q, size_t j0, size_t nb, double* c, double* s) {
        point_block_t<double, Coefs, false>(q, j0, nb, c, s, nullptr, nullptr, o);
      });
  return o;
}

double WaveField::elevation(double x_N, double y_N, double t) const {
  if (n_ == 0) return 0.0;
  double e[kLanes] = {};
  WaveFieldAccess::phase_blocks(
      *this, x_N, y_N, t, [&](const Coefs& q, size_t j0, size_t nb, const double* c, double*) {
        for (size_t j = 0; j < nb; j += kLanes) {
          for (size_t l = 0; l < kLanes; ++l) e[l] += q.a[j0 + j + l] * c[j + l];
        }
      });
  return lane_sum(e);
}

void WaveField::sample_line(double x0, double y0, double dx, double dy, size_t n, double t,
                            WaveSample* out) const {
  for (size_t i = 0; i < n; ++i) out[i] = WaveSample{};
  if (n_ == 0 || n == 0) return;
  // One block of components over all the points, from the block's step rotation (cd, sd).
  const auto block = [&](const Coefs& q, const FloatCoefs& fq, size_t j0, size_t nb,
                         const float* cd, const float* sd) {
    alignas(64) float c[kBlock], s[kBlock];
    for (size_t i0 = 0; i0 < n; i0 += kChunkF) {
      // Exact phase at the first point of each chunk bounds the recurrence's rounding drift.
      const size_t i1 = std::min(n, i0 + kChunkF);
      const double xs = x0 + static_cast<double>(i0) * dx;
      const double ys = y0 + static_cast<double>(i0) * dy;
      phase_block_f(q, j0, nb, xs, ys, t, c, s);
      for (size_t i = i0; i < i1; ++i)
        point_block_t<float, FloatCoefs, true>(fq, j0, nb, c, s, cd, sd, out[i]);
    }
  };
  WaveFieldAccess::step_blocks(*this, dx, dy, block);
}

void WaveField::elevation_grid(double x0, double y0, double dx, double dy, size_t nx, size_t ny,
                               double t, float* out) const {
  std::fill(out, out + nx * ny, 0.0f);
  if (n_ == 0 || nx == 0) return;
  // One block of components over all the rows, from the block's step rotation (cd, sd).
  const auto block = [&](const Coefs& q, const FloatCoefs& fq, size_t j0, size_t nb,
                         const float* cd, const float* sd) {
    alignas(64) float c[kBlock], s[kBlock];
    const float* a = fq.a + j0;
    for (size_t row = 0; row < ny; ++row) {
      const double y = y0 + static_cast<double>(row) * dy;
      float* dst = out + row * nx;
      for (size_t i0 = 0; i0 < nx; i0 += kChunkF) {
        phase_block_f(q, j0, nb, x0 + static_cast<double>(i0) * dx, y, t, c, s);
        const size_t i1 = std::min(nx, i0 + kChunkF);
        for (size_t i = i0; i < i1; ++i) dst[i] += point_block_eta_f(a, nb, c, s, cd, sd);
      }
    }
  };
  WaveFieldAccess::step_blocks(*this, dx, 0.0, block);
}

}  // namespace usvsim::hydro
