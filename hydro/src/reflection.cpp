// The short-wave reflection drift force (reflection.hpp): the equilibrium waterline, its
// direction table and the per-step sum over the wave components.
#include "usvsim/hydro/reflection.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hull_internal.hpp"

namespace usvsim::hydro {

using detail::kPi;

namespace {

// ln(1.5 k T) range of the draft-factor table: below it alpha_T < 3e-8 (its small-x form
// pi^2 x^4 / 4 is used), above it alpha_T = 1 to 1e-25. (The logarithm per look-up costs
// nothing in a run: ReflectionSea looks each component up once.)
constexpr double kLnXMin = -4.605170185988091;  // ln 0.01
constexpr double kLnXMax = 3.401197381662155;   // ln 30

double alpha_of_x(double x) {
  if (!(x > 0.0)) return 0.0;
  if (x > 30.0) return 1.0;
  const double i1 = std::cyl_bessel_i(1.0, x);
  const double k1 = std::cyl_bessel_k(1.0, x);
  const double p = kPi * kPi * i1 * i1;
  return p / (p + k1 * k1);
}

// The quasi-static following factor (reflection.hpp) at u = k l / 2, before its cap: the mean
// square, over a wave period, of the incident elevation at the upwave end of the waterline less
// the plane (heave and tilt) fitted to it by least squares over the extent l along d. Series
// below u = 0.05 (u^4 / 9, relative error < 1e-3), where the closed form cancels.
double following_residual(double u) {
  if (u < 0.05) return u * u * u * u / 9.0;
  const double s = std::sin(u), c = std::cos(u);
  const double re = c - s / u;                         // Re(e^{-iu}) - sinc u
  const double im = -s + 3.0 * (s - u * c) / (u * u);  // Im(e^{-iu}) + slope term
  return re * re + im * im;
}

// The waterline crossings of one section polygon at the equilibrium pose: the y of every edge
// that crosses the water plane, sorted (pairs bound the wet intervals), and the sum of their z.
void section_crossings(const detail::Packed& k, std::size_t i, const Eigen::Matrix3d& R0,
                       double z_ref, std::vector<double>& ys, double& z_sum, int& n_z) {
  ys.clear();
  const std::size_t o = k.off[i], n = k.off[i + 1] - o;
  auto depth = [&](std::size_t j) {
    return z_ref + R0(2, 0) * k.x[i] + R0(2, 1) * k.ys[o + j] + R0(2, 2) * k.zs[o + j];
  };
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t jn = (j + 1) % n;
    const double da = depth(j), db = depth(jn);
    if ((da > 0.0) == (db > 0.0)) continue;
    const double t = da / (da - db);
    ys.push_back(k.ys[o + j] + t * (k.ys[o + jn] - k.ys[o + j]));
    z_sum += k.zs[o + j] + t * (k.zs[o + jn] - k.zs[o + j]);
    ++n_z;
  }
  std::sort(ys.begin(), ys.end());
  if (ys.size() % 2 != 0) ys.pop_back();  // a vertex exactly on the plane: keep whole pairs
}

// One end of a run: the interval [lo, hi] at the strip's outer edge, extended from the end
// section e by the slope towards its neighbour nb over the distance s, no wider than at e.
std::pair<double, double> end_interval(double lo_e, double hi_e, double lo_nb, double hi_nb,
                                       double x_e, double x_nb, double s) {
  const double dxn = x_nb - x_e;
  double lo = lo_e, hi = hi_e;
  if (std::abs(dxn) > 0.0) {
    lo = lo_e - (lo_nb - lo_e) * s / std::abs(dxn);
    hi = hi_e - (hi_nb - hi_e) * s / std::abs(dxn);
  }
  const double c = 0.5 * (lo + hi);
  const double w = std::clamp(hi - lo, 0.0, hi_e - lo_e);
  return {c - 0.5 * w, c + 0.5 * w};
}

// The ray from p towards -d (upwave) meets the segment (a, b) at a positive distance.
bool ray_hits(const Eigen::Vector2d& p, const Eigen::Vector2d& d, const Eigen::Vector2d& a,
              const Eigen::Vector2d& b) {
  const Eigen::Vector2d r = -d, e = b - a, w = a - p;
  const double den = r.x() * e.y() - r.y() * e.x();
  if (std::abs(den) < 1e-15) return false;                 // parallel
  const double t = (w.x() * e.y() - w.y() * e.x()) / den;  // along the ray
  const double u = (w.x() * r.y() - w.y() * r.x()) / den;  // along the segment
  return t > 1e-9 && u >= 0.0 && u <= 1.0;
}

}  // namespace

double reflection_draft_factor(double k, double draft) { return alpha_of_x(1.5 * k * draft); }

std::vector<WaterlineContour> equilibrium_waterline(const VesselParams& p,
                                                    const HydrostaticSummary& hs, double* z_wl_B) {
  const detail::Packed k = detail::pack(p);
  const Eigen::Matrix3d R0 = detail::from_euler(hs.roll, hs.pitch, 0.0).toRotationMatrix();
  const std::size_t n = k.x.size();
  std::vector<std::vector<double>> cross(n);
  double z_sum = 0.0;
  int n_z = 0;
  std::vector<double> ys;
  for (std::size_t i = 0; i < n; ++i) {
    section_crossings(k, i, R0, hs.z_ref, ys, z_sum, n_z);
    cross[i] = ys;
  }
  if (z_wl_B != nullptr) *z_wl_B = n_z > 0 ? z_sum / n_z : 0.0;

  std::vector<WaterlineContour> out;
  std::size_t s = 0;
  while (s < n) {
    const std::size_t m = cross[s].size() / 2;
    std::size_t e = s;
    while (e + 1 < n && cross[e + 1].size() / 2 == m) ++e;
    for (std::size_t j = 0; j < m; ++j) {
      auto lo = [&](std::size_t i) { return cross[i][2 * j]; };
      auto hi = [&](std::size_t i) { return cross[i][2 * j + 1]; };
      const std::size_t sa = e > s ? s + 1 : s, eb = e > s ? e - 1 : e;
      const auto aft = end_interval(lo(s), hi(s), lo(sa), hi(sa), k.x[s], k.x[sa], 0.5 * k.dx[s]);
      const auto fore = end_interval(lo(e), hi(e), lo(eb), hi(eb), k.x[e], k.x[eb], 0.5 * k.dx[e]);
      const double x_aft = k.x[s] - 0.5 * k.dx[s], x_fore = k.x[e] + 0.5 * k.dx[e];
      WaterlineContour c;
      c.emplace_back(x_aft, aft.first);
      for (std::size_t i = s; i <= e; ++i) c.emplace_back(k.x[i], lo(i));
      c.emplace_back(x_fore, fore.first);
      c.emplace_back(x_fore, fore.second);
      for (std::size_t i = e + 1; i-- > s;) c.emplace_back(k.x[i], hi(i));
      c.emplace_back(x_aft, aft.second);
      out.push_back(std::move(c));
    }
    s = e + 1;
  }
  return out;
}

WaveReflection::WaveReflection(const std::vector<WaterlineContour>& contours,
                               const Eigen::Vector2d& cg_xy, double z_arm, double draft)
    : cg_(cg_xy), z_arm_(z_arm), draft_(draft) {
  for (const WaterlineContour& c : contours) {
    const std::size_t m = c.size();
    if (m < 3) continue;
    double area2 = 0.0;  // twice the signed area in (x, y)
    for (std::size_t j = 0; j < m; ++j) {
      const Eigen::Vector2d& a = c[j];
      const Eigen::Vector2d& b = c[(j + 1) % m];
      area2 += a.x() * b.y() - b.x() * a.y();
    }
    const double orient = area2 > 0.0 ? 1.0 : -1.0;
    for (std::size_t j = 0; j < m; ++j) {
      Segment sg;
      sg.a = c[j];
      sg.b = c[(j + 1) % m];
      const Eigen::Vector2d t = sg.b - sg.a;
      sg.len = t.norm();
      if (!(sg.len > 1e-9)) continue;
      // Counter-clockwise (area > 0): the outside is to the right of the edge, (t_y, -t_x).
      sg.n = orient * Eigen::Vector2d(t.y(), -t.x()) / sg.len;
      sg.mid = 0.5 * (sg.a + sg.b);
      seg_.push_back(sg);
    }
  }
  built_ = !seg_.empty();
  for (int i = 0; i <= kDirections; ++i) {
    const double beta = 2.0 * kPi * i / kDirections;
    table_[static_cast<std::size_t>(i)] = coefficients_exact(beta);
    extent_[static_cast<std::size_t>(i)] = extent(beta);
  }
  // The following factor rises monotonically from 0 to 1 at u1 = 2.05 and then swings about 1
  // (the plane fit's edge error): held at 1 from its first crossing on.
  bool reached = false;
  for (int i = 0; i < kFollowSamples; ++i) {
    const double f = following_residual(kFollowUMax * i / (kFollowSamples - 1));
    reached = reached || f >= 1.0;
    follow_[static_cast<std::size_t>(i)] = reached ? 1.0 : f;
  }
  for (int i = 0; i < kDraftSamples; ++i) {
    const double lx = kLnXMin + (kLnXMax - kLnXMin) * i / (kDraftSamples - 1);
    alpha_[static_cast<std::size_t>(i)] = alpha_of_x(std::exp(lx));
  }
}

Eigen::Vector3d WaveReflection::coefficients_exact(double beta) const {
  const Eigen::Vector2d d(std::cos(beta), std::sin(beta));
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (const Segment& s : seg_) {
    const double nd = s.n.dot(d);
    if (!(nd < 0.0)) continue;  // faces away from the incoming waves
    bool shadowed = false;
    for (const Segment& o : seg_) {
      if (&o == &s) continue;
      if (ray_hits(s.mid, d, o.a, o.b)) {
        shadowed = true;
        break;
      }
    }
    if (shadowed) continue;
    const Eigen::Vector2d f = -(nd * nd * s.len) * s.n;
    const Eigen::Vector2d r = s.mid - cg_;
    g += Eigen::Vector3d(f.x(), f.y(), r.x() * f.y() - r.y() * f.x());
  }
  return g;
}

double WaveReflection::extent(double beta) const {
  const Eigen::Vector2d d(std::cos(beta), std::sin(beta));
  double lo = 0.0, hi = 0.0;
  bool first = true;
  for (const Segment& s : seg_) {
    for (const Eigen::Vector2d* p : {&s.a, &s.b}) {
      const double q = p->dot(d);
      lo = first ? q : std::min(lo, q);
      hi = first ? q : std::max(hi, q);
      first = false;
    }
  }
  return hi - lo;
}

double WaveReflection::following_factor(double u) const {
  if (!(u > 0.0)) return 0.0;
  const double p = u / kFollowUMax * (kFollowSamples - 1);
  if (p >= kFollowSamples - 1) return 1.0;
  const int i = static_cast<int>(p);
  const double f = p - i;
  const auto ui = static_cast<std::size_t>(i);
  return (1.0 - f) * follow_[ui] + f * follow_[ui + 1];
}

namespace {

// The direction table's cell of beta (any angle, rad): index i in [0, n) and weight f of i + 1.
std::pair<std::size_t, double> direction_cell(double beta, int n) {
  double u = beta / (2.0 * kPi);
  u -= std::floor(u);
  const double x = u * n;
  const int i = std::min(static_cast<int>(x), n - 1);
  return {static_cast<std::size_t>(i), x - i};
}

}  // namespace

double WaveReflection::extent_at(double beta) const {
  const auto [i, f] = direction_cell(beta, kDirections);
  return (1.0 - f) * extent_[i] + f * extent_[i + 1];
}

Eigen::Vector3d WaveReflection::coefficients(double beta) const {
  const auto [i, f] = direction_cell(beta, kDirections);
  return (1.0 - f) * table_[i] + f * table_[i + 1];
}

double WaveReflection::draft_factor(double k) const {
  const double x = 1.5 * k * draft_;
  if (!(x > 0.0)) return 0.0;
  const double lx = std::log(x);
  if (lx <= kLnXMin) return kPi * kPi * x * x * x * x / 4.0;
  if (lx >= kLnXMax) return 1.0;
  const double p = (lx - kLnXMin) / (kLnXMax - kLnXMin) * (kDraftSamples - 1);
  const int i = std::min(static_cast<int>(p), kDraftSamples - 2);
  const double f = p - i;
  const auto ui = static_cast<std::size_t>(i);
  return (1.0 - f) * alpha_[ui] + f * alpha_[ui + 1];
}

template <class Weight>
void WaveReflection::sum_components(std::size_t n, Weight weight, double psi, double rho, double g,
                                    Eigen::Vector3d& F_H, Eigen::Vector3d& M_H) const {
  F_H.setZero();
  M_H.setZero();
  if (!built_ || n == 0) return;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  // Components of one direction share one table look-up (all of a long-crested sea).
  double group = 0.0, group_dir = 0.0, half_extent = 0.0;
  bool open = false;
  for (std::size_t j = 0; j < n; ++j) {
    double w = 0.0, k = 0.0, dir = 0.0;
    weight(j, w, k, dir);
    if (!open || dir != group_dir) {
      if (open) sum += group * coefficients(group_dir - psi);
      group = 0.0;
      group_dir = dir;
      half_extent = 0.5 * extent_at(group_dir - psi);
      open = true;
    }
    group += w * following_factor(k * half_extent);
  }
  if (open) sum += group * coefficients(group_dir - psi);
  to_wrench(sum, rho, g, F_H, M_H);
}

void WaveReflection::to_wrench(const Eigen::Vector3d& sum, double rho, double g,
                               Eigen::Vector3d& F_H, Eigen::Vector3d& M_H) const {
  const double q = 0.5 * rho * g;
  F_H = Eigen::Vector3d(q * sum.x(), q * sum.y(), 0.0);
  // The force acts at the waterline, z_arm below the CG along z: r x F with r = (., ., z_arm).
  M_H = Eigen::Vector3d(-z_arm_ * F_H.y(), z_arm_ * F_H.x(), q * sum.z());
}

void WaveReflection::wrench_H(const WaveField& waves, double psi, double rho, double g,
                              Eigen::Vector3d& F_H, Eigen::Vector3d& M_H) const {
  auto weight = [&](std::size_t j, double& w, double& k, double& dir) {
    const WaveComponent c = waves.component(j);
    w = c.amplitude * c.amplitude * draft_factor(c.k);
    k = c.k;
    dir = c.direction;
  };
  sum_components(waves.size(), weight, psi, rho, g, F_H, M_H);
}

void WaveReflection::wrench_H(const ReflectionSea& sea, double psi, double rho, double g,
                              Eigen::Vector3d& F_H, Eigen::Vector3d& M_H) const {
  if (sea.long_crested_ && built_) {
    // One direction: the same sum as sum_components' single group, in the same order, without
    // its per-component direction test.
    const double dir = sea.dir_[0];
    const double half_extent = 0.5 * extent_at(dir - psi);
    double group = 0.0;
    for (std::size_t j = 0; j < sea.w_.size(); ++j) {
      group += sea.w_[j] * following_factor(sea.k_[j] * half_extent);
    }
    to_wrench(group * coefficients(dir - psi), rho, g, F_H, M_H);
    return;
  }
  auto weight = [&](std::size_t j, double& w, double& k, double& dir) {
    w = sea.w_[j];
    k = sea.k_[j];
    dir = sea.dir_[j];
  };
  sum_components(sea.w_.size(), weight, psi, rho, g, F_H, M_H);
}

ReflectionSea::ReflectionSea(const WaveReflection& hull, const WaveField& waves) {
  if (hull.empty()) return;
  for (std::size_t j = 0; j < waves.size(); ++j) {
    const WaveComponent c = waves.component(j);
    w_.push_back(c.amplitude * c.amplitude * hull.draft_factor(c.k));
    k_.push_back(c.k);
    dir_.push_back(c.direction);
  }
  long_crested_ = !dir_.empty();
  for (double d : dir_) long_crested_ = long_crested_ && d == dir_[0];
}

}  // namespace usvsim::hydro
