// Hydrostatics of the strip hull: section clipping, Lewis-form added mass, the floating
// equilibrium and its derived numbers (hull.hpp), and the strips' radiation damping curves.
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hull_internal.hpp"
#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/polygon.hpp"
#include "usvsim/hydro/radiation.hpp"

namespace usvsim::hydro {

namespace detail {

Packed pack(const VesselParams& p) {
  Packed k;
  k.off.push_back(0);
  for (const auto& s : p.hull) {
    k.x.push_back(s.x_B);
    k.dx.push_back(s.dx);
    const std::size_t n = s.yz.size();
    for (std::size_t j = 0; j < n; ++j) {
      const Eigen::Vector2d& a = s.yz[j];
      const Eigen::Vector2d& b = s.yz[(j + 1) % n];
      k.ys.push_back(a.x());
      k.zs.push_back(a.y());
      k.len.push_back((b - a).norm());
    }
    k.off.push_back(k.ys.size());
  }
  return k;
}

double polygon_area(const std::vector<Eigen::Vector2d>& yz) { return signed_area(yz); }

Eigen::Quaterniond from_euler(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

PoseResult evaluate_pose(const Packed& k, const Eigen::Vector3d& p_NR_N, const Eigen::Matrix3d& R,
                         bool keep_clips) {
  PoseResult r;
  if (keep_clips) r.clips.resize(k.x.size());
  for (std::size_t i = 0; i < k.x.size(); ++i) {
    const double c0 = p_NR_N.z() + k.x[i] * R(2, 0);
    const std::size_t o = k.off[i];
    const SectionClip c =
        clip_section(&k.ys[o], &k.zs[o], k.off[i + 1] - o, c0, R(2, 1), R(2, 2), &k.len[o]);
    if (keep_clips) r.clips[i] = c;
    if (c.area <= 0.0) continue;
    const double dv = c.area * k.dx[i];
    r.volume += dv;
    r.moment_B += dv * Eigen::Vector3d(k.x[i], c.centroid.x(), c.centroid.y());
    r.wetted += c.girth * k.dx[i];
  }
  return r;
}

// Radiation damping curves of the strips at the floating equilibrium (radiation.hpp), summed
// over the hull: heave B33 = sum b33 dx, pitch B55 = sum b33 (x - x_G)^2 dx, roll
// B44 = sum b44 dx about y = y_G, on radiation_frequency_grid().
StripDamping strip_damping(const Packed& k, const std::vector<SectionClip>& clips, double z_ref,
                           const Eigen::Matrix3d& R0, const Eigen::Vector3d& rg,
                           const FluidProperties& fluid) {
  StripDamping r;
  r.omega = radiation_frequency_grid();
  const std::size_t nw = r.omega.size();
  r.b33.assign(nw, 0.0);
  r.b44.assign(nw, 0.0);
  r.b55.assign(nw, 0.0);
  for (std::size_t i = 0; i < k.x.size(); ++i) {
    const SectionClip& c = clips[i];
    if (!(c.area > 0.0) || !(c.chord > 0.0)) continue;
    const std::size_t o = k.off[i];
    const std::vector<WaterlineInterval> wl = waterline_intervals(
        &k.ys[o], &k.zs[o], k.off[i + 1] - o, z_ref + k.x[i] * R0(2, 0), R0(2, 1), R0(2, 2));
    const double depth = c.area / c.chord, d = k.x[i] - rg.x();
    for (std::size_t q = 0; q < nw; ++q) {
      const double b = k.dx[i] * section_heave_damping(r.omega[q], wl, depth, fluid);
      r.b33[q] += b;
      r.b55[q] += b * d * d;
      r.b44[q] += k.dx[i] * section_roll_damping(r.omega[q], wl, depth, rg.y(), fluid);
    }
  }
  return r;
}

// The second-order radiation model of one degree of freedom (radiation.hpp): pole pair at the
// natural frequency wn with damping ratio kRadiationZeta, gain so that the damping at wn is
// `level` (the strips', or the asset's for roll). 0 (no model) without a level.
constexpr double kRadiationZeta = 3.0;  // the damping ratio (radiation.hpp)
RadiationFit dof_radiation(double wn, double level) {
  if (!(wn > 0.0) || !(level > 0.0)) return RadiationFit{};
  const double q1 = 2.0 * kRadiationZeta * wn;
  return RadiationFit{level * q1, wn * wn, q1};
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  for (std::size_t q = 1; q < x.size(); ++q) {
    if (at <= x[q]) {
      const double t = (at - x[q - 1]) / (x[q] - x[q - 1]);
      return y[q - 1] + t * (y[q] - y[q - 1]);
    }
  }
  return y.back();
}

}  // namespace detail

using namespace detail;

namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

}  // namespace

// ------------------------------------------------------------------------------ clipping

SectionClip clip_section(const double* ys, const double* zs, std::size_t n, double c0, double cy,
                         double cz, const double* edge_len) {
  SectionClip r;
  if (n < 3) return r;
  const double nrm = std::hypot(cy, cz);
  const double ty = nrm > 0.0 ? cz / nrm : 1.0;  // chord direction (cz, -cy) / |.|
  const double tz = nrm > 0.0 ? -cy / nrm : 0.0;
  double a2 = 0.0, sy = 0.0, sz = 0.0;
  bool have_first = false;
  double fy = 0.0, fz = 0.0, py = 0.0, pz = 0.0;
  double ymin = 0.0, ymax = 0.0, zmin = 0.0, zmax = 0.0;
  auto emit = [&](double y, double z) {
    if (!have_first) {
      have_first = true;
      fy = y;
      fz = z;
      ymin = ymax = y;
      zmin = zmax = z;
    } else {
      const double cr = py * z - y * pz;
      a2 += cr;
      sy += (py + y) * cr;
      sz += (pz + z) * cr;
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
    }
    py = y;
    pz = z;
  };
  auto cross = [&](double y, double z, double sign) {
    const double s = ty * y + tz * z;
    r.chord += sign * s;
    r.chord_m1 += sign * s * s * 0.5;
    r.chord_m2 += sign * s * s * s * (1.0 / 3.0);
  };
  double yp = ys[n - 1], zp = zs[n - 1];
  double dp = c0 + cy * yp + cz * zp;
  for (std::size_t j = 0; j < n; ++j) {
    const double yq = ys[j], zq = zs[j];
    const double dq = c0 + cy * yq + cz * zq;
    // Edge (n-1 -> 0) first, then j-1 -> j: its length is edge_len[j - 1] (edge_len[n - 1]).
    const std::size_t e = (j == 0) ? n - 1 : j - 1;
    if (dp > 0.0 && dq > 0.0) {
      emit(yq, zq);
      r.girth += edge_len ? edge_len[e] : std::hypot(yq - yp, zq - zp);
    } else if (dp > 0.0) {  // leaves the water
      const double t = dp / (dp - dq);
      const double yi = yp + t * (yq - yp), zi = zp + t * (zq - zp);
      emit(yi, zi);
      r.girth += t * (edge_len ? edge_len[e] : std::hypot(yq - yp, zq - zp));
      cross(yi, zi, -1.0);
    } else if (dq > 0.0) {  // enters the water
      const double t = dp / (dp - dq);
      const double yi = yp + t * (yq - yp), zi = zp + t * (zq - zp);
      emit(yi, zi);
      emit(yq, zq);
      r.girth += (1.0 - t) * (edge_len ? edge_len[e] : std::hypot(yq - yp, zq - zp));
      cross(yi, zi, +1.0);
    }
    yp = yq;
    zp = zq;
    dp = dq;
  }
  if (!have_first) return SectionClip{};
  {
    const double cr = py * fz - fy * pz;
    a2 += cr;
    sy += (py + fy) * cr;
    sz += (pz + fz) * cr;
  }
  if (!(a2 > 1e-300)) return SectionClip{};
  r.area = 0.5 * a2;
  r.centroid = Eigen::Vector2d(sy / (3.0 * a2), sz / (3.0 * a2));
  r.y_min = ymin;
  r.y_max = ymax;
  r.z_min = zmin;
  r.z_max = zmax;
  return r;
}

double ittc57_cf(double reynolds, double re_min) {
  const double re = std::max(std::abs(reynolds), std::max(re_min, 1e3));
  const double l = std::log10(re) - 2.0;
  return 0.075 / (l * l);
}

// ------------------------------------------------------------------------------ Lewis forms

namespace {

// Non-re-entrant Lewis mapping: dz/dzeta = M (1 - a1 zeta^-2 - 3 a3 zeta^-4) must not vanish
// outside the unit circle, i.e. the roots w = zeta^2 of w^2 - a1 w - 3 a3 lie in |w| <= 1.
bool lewis_valid(double a1, double a3) {
  const double disc = a1 * a1 + 12.0 * a3;
  if (disc >= 0.0) {
    const double r = std::sqrt(disc);
    return std::abs(0.5 * (a1 + r)) <= 1.0 && std::abs(0.5 * (a1 - r)) <= 1.0;
  }
  return std::abs(3.0 * a3) <= 1.0;  // complex pair, |w|^2 = -3 a3
}

bool lewis_coeffs(double c, double sigma, double& a1, double& a3) {
  const double s = 4.0 * sigma / kPi;
  const double K = s * (1.0 - c * c) + c * c;
  if (3.0 - 2.0 * K < 0.0) return false;
  a3 = (-K + std::sqrt(3.0 - 2.0 * K)) / (K + 3.0);
  a1 = (1.0 + a3) * c;
  return lewis_valid(a1, a3);
}

}  // namespace

LewisAddedMass lewis_added_mass(double half_beam, double draft, double area, double rho) {
  LewisAddedMass r;
  if (!(half_beam > 0.0) || !(draft > 0.0) || !(area > 0.0)) return r;
  const double H = half_beam / draft;
  const double c = (H - 1.0) / (H + 1.0);
  double sigma = area / (2.0 * half_beam * draft);
  double a1 = 0.0, a3 = 0.0;
  if (!lewis_coeffs(c, sigma, a1, a3)) {
    // Bisect towards sigma = pi/4 (an ellipse, always valid) for the nearest valid sigma.
    const double target = kPi / 4.0;
    double bad = sigma, good = target;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (bad + good);
      double b1 = 0.0, b3 = 0.0;
      if (lewis_coeffs(c, mid, b1, b3)) {
        good = mid;
      } else {
        bad = mid;
      }
    }
    sigma = good;
    lewis_coeffs(c, sigma, a1, a3);
  }
  const double M = half_beam / (1.0 + a1 + a3);
  r.a33 = rho * kPi * M * M * 0.5 * ((1.0 + a1) * (1.0 + a1) + 3.0 * a3 * a3);
  r.a22 = rho * kPi * M * M * 0.5 * ((1.0 - a1) * (1.0 - a1) + 3.0 * a3 * a3);
  r.a44 = rho * kPi * M * M * M * M * (a1 * a1 * (1.0 + a3) * (1.0 + a3) + 2.0 * a3 * a3);
  r.a1 = a1;
  r.a3 = a3;
  r.sigma_used = sigma;
  return r;
}

// ------------------------------------------------------------------------------ hydrostatics

StaticBuoyancy static_buoyancy(const VesselParams& p, const Eigen::Vector3d& p_NR_N,
                               const Eigen::Quaterniond& q_NB) {
  const Packed k = pack(p);
  const Eigen::Matrix3d R = q_NB.normalized().toRotationMatrix();
  const PoseResult r = evaluate_pose(k, p_NR_N, R, true);
  StaticBuoyancy b;
  b.volume = r.volume;
  b.centre_B = r.volume > 0.0 ? Eigen::Vector3d(r.moment_B / r.volume) : Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < r.clips.size(); ++i) b.waterplane_area += r.clips[i].chord * k.dx[i];
  b.wetted_surface = r.wetted;
  return b;
}

// ---- compute_hydrostatics, in the order it runs ---------------------------------------------

namespace {

// The floating equilibrium (z_ref, roll, pitch) of a displacement v0: a level bisection for the
// starting heave (the reference point at depth z puts the water line at body z = -z; section
// plane: submerged where z + z_body > 0), then Newton on (volume, horizontal offset of B from G).
Eigen::Vector3d solve_equilibrium(const Packed& k, const VesselParams& p, double v0, double zmin,
                                  double zmax) {
  const Eigen::Vector3d& rg = p.r_cg_B;
  double lo = -zmax, hi = -zmin;  // lo: dry, hi: fully submerged
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double v =
        evaluate_pose(k, Eigen::Vector3d(0, 0, mid), Eigen::Matrix3d::Identity(), false).volume;
    (v < v0 ? lo : hi) = mid;
  }
  Eigen::Vector3d x(0.5 * (lo + hi), 0.0, 0.0);  // z_ref, roll, pitch
  const double L = std::max(p.length_oa, 1e-3);
  auto residual = [&](const Eigen::Vector3d& s) {
    const Eigen::Matrix3d R = from_euler(s.y(), s.z(), 0.0).toRotationMatrix();
    const Eigen::Vector3d pr(0, 0, s.x());
    const PoseResult r = evaluate_pose(k, pr, R, false);
    const Eigen::Vector3d cb =
        r.volume > 0.0 ? Eigen::Vector3d(r.moment_B / r.volume) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d d_N = R * (cb - rg);  // horizontal offset of B from G in N
    // Scale the volume error to a length so that the three residuals are comparable.
    return Eigen::Vector3d((r.volume - v0) / (v0 / std::max(zmax - zmin, 1e-3)), d_N.x(), d_N.y());
  };
  bool converged = false;
  Eigen::Vector3d res = residual(x);
  for (int it = 0; it < 100 && !converged; ++it) {
    Eigen::Matrix3d J;
    const double h[3] = {1e-6 * L, 1e-6, 1e-6};
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d a = x, b = x;
      a[j] += h[j];
      b[j] -= h[j];
      J.col(j) = (residual(a) - residual(b)) / (2.0 * h[j]);
    }
    Eigen::Vector3d dx = -J.fullPivLu().solve(res);
    if (!dx.allFinite()) break;
    const double lim[3] = {0.05 * L, 0.1, 0.1};
    double scale = 1.0;
    for (int j = 0; j < 3; ++j) scale = std::min(scale, lim[j] / std::max(std::abs(dx[j]), 1e-300));
    x += scale * dx;
    res = residual(x);
    converged = res.cwiseAbs().maxCoeff() < 1e-10 * L;
  }
  if (!converged || std::abs(x.y()) > 1.0 || std::abs(x.z()) > 1.0) {
    throw std::invalid_argument(
        "no floating equilibrium found (the hull capsizes or the centre "
        "of gravity lies outside the hull's reach)");
  }
  return x;
}

// Waterplane from the chords (strip width dx / cos(pitch) in the horizontal plane): area, LCF,
// waterline length, transverse and longitudinal second moments.
void waterplane(const Packed& k, const PoseResult& r, HydrostaticSummary& hs) {
  const double cth = std::cos(hs.pitch);
  double awp = 0.0, mx = 0.0, my = 0.0, m2 = 0.0;
  double x_first = 1e300, x_last = -1e300;
  for (std::size_t i = 0; i < k.x.size(); ++i) {
    const SectionClip& c = r.clips[i];
    if (c.area > 0.0) {
      x_first = std::min(x_first, k.x[i] - 0.5 * k.dx[i]);
      x_last = std::max(x_last, k.x[i] + 0.5 * k.dx[i]);
    }
    const double w = k.dx[i] / cth;
    awp += c.chord * w;
    mx += c.chord * w * k.x[i];
    my += c.chord_m1 * w;
    m2 += c.chord_m2 * w;
  }
  hs.waterline_length = x_last > x_first ? x_last - x_first : 0.0;
  hs.waterplane_area = awp;
  hs.lcf = awp > 0.0 ? mx / awp : 0.0;
  const double yf = awp > 0.0 ? my / awp : 0.0;
  hs.i_t = m2 - awp * yf * yf;
  double il = 0.0;
  for (std::size_t i = 0; i < k.x.size(); ++i) {
    const double d = (k.x[i] - hs.lcf) * cth;
    il += r.clips[i].chord * (k.dx[i] / cth) * d * d;
  }
  hs.i_l = il;
}

// Draft: deepest submerged vertex below the water line.
double max_draft(const Packed& k, const Eigen::Vector3d& pr, const Eigen::Matrix3d& R) {
  double draft = 0.0;
  for (std::size_t i = 0; i < k.x.size(); ++i) {
    for (std::size_t j = k.off[i]; j < k.off[i + 1]; ++j) {
      const double d = pr.z() + R(2, 0) * k.x[i] + R(2, 1) * k.ys[j] + R(2, 2) * k.zs[j];
      draft = std::max(draft, d);
    }
  }
  return draft;
}

// Strip added mass (Lewis forms; surge: Söding's formula) about the CG.
std::array<double, 6> strip_added_mass(const Packed& k, const PoseResult& r, const VesselParams& p,
                                       const FluidProperties& fluid, double volume) {
  std::array<double, 6> A{};
  for (std::size_t i = 0; i < k.x.size(); ++i) {
    const SectionClip& c = r.clips[i];
    if (c.area <= 0.0) continue;
    const LewisAddedMass a = lewis_added_mass(0.5 * c.chord, c.z_max - c.z_min, c.area, fluid.rho);
    const double d = k.x[i] - p.r_cg_B.x();
    A[1] += a.a22 * k.dx[i];
    A[2] += a.a33 * k.dx[i];
    A[3] += a.a44 * k.dx[i];
    A[4] += a.a33 * d * d * k.dx[i];
    A[5] += a.a22 * d * d * k.dx[i];
  }
  const double L = std::max(p.length_oa, 1e-3);
  A[0] = 2.7 * fluid.rho * std::pow(volume, 5.0 / 3.0) / (L * L);
  return A;
}

// Trailing-edge strips for the hull lift: the first and last wetted sections.
void trailing_edges(const Packed& k, const PoseResult& r, const FluidProperties& fluid,
                    HydrostaticSummary& hs) {
  std::size_t ia = k.x.size(), ifo = k.x.size();
  for (std::size_t i = 0; i < k.x.size(); ++i) {
    if (r.clips[i].area > 0.0) {
      if (ia == k.x.size()) ia = i;
      ifo = i;
    }
  }
  if (ia < k.x.size()) {
    auto a22 = [&](std::size_t i) {
      const SectionClip& c = r.clips[i];
      return lewis_added_mass(0.5 * c.chord, c.z_max - c.z_min, c.area, fluid.rho).a22;
    };
    hs.a22_aft = a22(ia);
    hs.a22_fore = a22(ifo);
    hs.x_aft_edge = k.x[ia] - 0.5 * k.dx[ia];
    hs.x_fore_edge = k.x[ifo] + 0.5 * k.dx[ifo];
    hs.z_aft = r.clips[ia].centroid.y();
    hs.z_fore = r.clips[ifo].centroid.y();
  }
}

// Quadratic roll damping of the hull surface in cross-flow: the eddy-making component that
// dominates the roll damping of a hard-chine hull at zero speed (Ikeda, Himeno & Tanaka 1978,
// "A prediction method for ship roll damping", Univ. Osaka Pref. report 405; Himeno 1981,
// "Prediction of ship roll damping: state of the art", Univ. Michigan NAME report 239, §3).
// Rolling at p about the CG's x axis, a contour point r = (y, z) - r_G with outward normal n
// moves normal to the hull at p h, h = (r x n)_x = y_r n_z - z_r n_y; a cross-flow drag
// pressure -1/2 rho C_D |p h| p h on it gives the moment -1/2 rho C_D |p| p int |h|^3 ds.
// Integrated over the submerged contour at equilibrium (16-point midpoint rule per edge).
double quadratic_roll_damping(const Packed& k, const HydrostaticSummary& hs,
                              const Eigen::Vector3d& rg, const FluidProperties& fluid,
                              double drag_coefficient) {
  const Eigen::Matrix3d R0 = from_euler(hs.roll, hs.pitch, 0.0).toRotationMatrix();
  double sum = 0.0;
  for (std::size_t i = 0; i < k.x.size(); ++i) {
    const std::size_t o = k.off[i], n = k.off[i + 1] - o;
    double si = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t jn = (j + 1) % n;
      const double ya = k.ys[o + j], za = k.zs[o + j], yb = k.ys[o + jn], zb = k.zs[o + jn];
      const double len = std::hypot(yb - ya, zb - za);
      if (!(len > 0.0)) continue;
      // Outward normal of a counter-clockwise polygon in (y, z): (dz, -dy) / len.
      const double ny = (zb - za) / len, nz = -(yb - ya) / len;
      constexpr int kPts = 16;
      for (int q = 0; q < kPts; ++q) {
        const double t = (q + 0.5) / kPts;
        const double y = ya + t * (yb - ya), z = za + t * (zb - za);
        const double depth = hs.z_ref + R0(2, 0) * k.x[i] + R0(2, 1) * y + R0(2, 2) * z;
        if (depth <= 0.0) continue;
        const double h = (y - rg.y()) * nz - (z - rg.z()) * ny;
        si += std::abs(h * h * h) * len / kPts;
      }
    }
    sum += si * k.dx[i];
  }
  return 0.5 * fluid.rho * drag_coefficient * sum;
}

// Natural periods and linear damping of heave, roll and pitch, with the strips' radiation
// damping at the natural frequencies (the models themselves: HullModel).
void periods_and_damping(const VesselParams& p, const StripDamping& rad, HydrostaticSummary& hs) {
  const HullCoefficients& hc = p.hull_coefficients;
  const double m33 = p.mass + hs.added_mass[2];
  const double m44 = p.inertia_cg_B(0, 0) + hs.added_mass[3];
  const double m55 = p.inertia_cg_B(1, 1) + hs.added_mass[4];
  if (hs.c33 > 0.0) {
    hs.t_heave = 2.0 * kPi * std::sqrt(m33 / hs.c33);
    hs.d33 = 2.0 * hc.zeta_heave * std::sqrt(hs.c33 * m33);
    hs.d33_radiation = interpolate(rad.omega, rad.b33, 2.0 * kPi / hs.t_heave);
  }
  if (hs.c44 > 0.0) {
    hs.t_roll = 2.0 * kPi * std::sqrt(m44 / hs.c44);
    hs.d44 = 2.0 * hc.zeta_roll * std::sqrt(hs.c44 * m44);
    hs.d44_radiation = interpolate(rad.omega, rad.b44, 2.0 * kPi / hs.t_roll);
  }
  if (hs.c55 > 0.0) {
    hs.t_pitch = 2.0 * kPi * std::sqrt(m55 / hs.c55);
    hs.d55 = 2.0 * hc.zeta_pitch * std::sqrt(hs.c55 * m55);
    hs.d55_radiation = interpolate(rad.omega, rad.b55, 2.0 * kPi / hs.t_pitch);
  }
}

}  // namespace

namespace {
std::atomic<std::size_t> g_hydrostatics_computations{0};
}  // namespace

std::size_t hydrostatics_computations() noexcept {
  return g_hydrostatics_computations.load(std::memory_order_relaxed);
}

HydrostaticSummary compute_hydrostatics(const VesselParams& p, const FluidProperties& fluid) {
  g_hydrostatics_computations.fetch_add(1, std::memory_order_relaxed);
  if (p.hull.empty()) throw std::invalid_argument("vessel has no hull sections");
  if (!(p.mass > 0.0)) throw std::invalid_argument("vessel mass must be > 0");
  const Packed k = pack(p);
  HydrostaticSummary hs;
  const double v0 = p.mass / fluid.rho;
  double zmin = 1e300, zmax = -1e300;
  for (const auto& s : p.hull) {
    hs.full_volume += std::abs(polygon_area(s.yz)) * s.dx;
    for (const auto& v : s.yz) {
      zmin = std::min(zmin, v.y());
      zmax = std::max(zmax, v.y());
    }
  }
  if (hs.full_volume < v0) {
    throw std::invalid_argument("sinks: needs " + num(v0) + " m^3, hull holds " +
                                num(hs.full_volume) + " m^3");
  }
  const Eigen::Vector3d& rg = p.r_cg_B;
  const Eigen::Vector3d x = solve_equilibrium(k, p, v0, zmin, zmax);
  hs.z_ref = x.x();
  hs.roll = x.y();
  hs.pitch = x.z();
  const Eigen::Matrix3d R = from_euler(hs.roll, hs.pitch, 0.0).toRotationMatrix();
  const Eigen::Vector3d pr(0, 0, hs.z_ref);
  const PoseResult r = evaluate_pose(k, pr, R, true);
  hs.volume = r.volume;
  hs.centre_of_buoyancy_B = r.moment_B / r.volume;
  hs.wetted_surface = r.wetted;
  waterplane(k, r, hs);
  hs.draft = max_draft(k, pr, R);
  // Metacentric heights: BG = vertical (N) distance of G above B.
  const Eigen::Vector3d b_N = R * hs.centre_of_buoyancy_B;
  const Eigen::Vector3d g_N = R * rg;
  const double bg = b_N.z() - g_N.z();
  hs.gm_t = hs.i_t / hs.volume - bg;
  hs.gm_l = hs.i_l / hs.volume - bg;
  hs.c33 = fluid.rho * fluid.g * hs.waterplane_area;
  hs.c44 = fluid.rho * fluid.g * hs.volume * hs.gm_t;
  hs.c55 = fluid.rho * fluid.g * hs.volume * hs.gm_l;
  const std::array<double, 6> A = strip_added_mass(k, r, p, fluid, hs.volume);
  trailing_edges(k, r, fluid, hs);
  hs.strip_added_mass = A;
  hs.added_mass = p.hull_coefficients.added_mass ? *p.hull_coefficients.added_mass : A;
  periods_and_damping(p, strip_damping(k, r.clips, hs.z_ref, R, rg, fluid), hs);
  if (p.hull_coefficients.roll_drag_coefficient > 0.0) {
    hs.d44_quadratic =
        quadratic_roll_damping(k, hs, rg, fluid, p.hull_coefficients.roll_drag_coefficient);
  }
  return hs;
}

}  // namespace usvsim::hydro
