#include "usvsim/render/mesh.hpp"
#include "usvsim/hydro/polygon.hpp"
#include "usvsim/planar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace usvsim::render {

namespace {

using hydro::signed_area;

using usvsim::cross2;  // planar.hpp

// A section prepared for joining: the polygon as given (first point not repeated), oriented
// with positive area in (y, z); and for resampling, the same polygon starting at its lowest
// crossing of the vertical line through the centroid (the keel, for any sensible hull
// section), with cumulative normalised arc length.
struct PreparedSection {
  double x = 0.0;
  std::vector<Eigen::Vector2d> given;  // as given, oriented, from the given first vertex
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> s;  // s[i] in [0, 1) for pts[i]
  bool degenerate = false;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};

PreparedSection prepare(const hydro::HullSection& sec, std::size_t index) {
  PreparedSection p;
  p.x = sec.x_B;
  p.pts = sec.yz;
  if (p.pts.empty())
    throw std::invalid_argument("hull section " + std::to_string(index) +
                                " (x_B = " + std::to_string(sec.x_B) + " m) has no points");
  for (const auto& q : p.pts) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()))
      throw std::invalid_argument("hull section " + std::to_string(index) +
                                  " has a non-finite point");
  }
  if (p.pts.size() > 1 && (p.pts.front() - p.pts.back()).norm() < 1e-12) p.pts.pop_back();
  for (const auto& q : p.pts) p.centroid += q;
  p.centroid /= static_cast<double>(p.pts.size());
  double perimeter = 0.0;
  for (std::size_t i = 0; i < p.pts.size(); ++i)
    perimeter += (p.pts[(i + 1) % p.pts.size()] - p.pts[i]).norm();
  if (p.pts.size() < 3 || perimeter < 1e-9 || std::abs(signed_area(p.pts)) < 1e-12) {
    p.degenerate = true;  // a point (stem, transom edge): collapses to its centroid
    return p;
  }
  if (signed_area(p.pts) < 0.0) std::reverse(p.pts.begin() + 1, p.pts.end());  // keeps pts[0]
  p.given = p.pts;
  // Start point: the crossing of y = y_c with the largest z.
  const double yc = p.centroid.x();
  double best_z = -1e300;
  std::size_t best_i = 0;
  double best_f = 0.0;
  const std::size_t n = p.pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = p.pts[i];
    const auto& b = p.pts[(i + 1) % n];
    if ((a.x() - yc) * (b.x() - yc) > 0.0 || a.x() == b.x()) continue;
    const double f = (yc - a.x()) / (b.x() - a.x());
    const double z = a.y() + f * (b.y() - a.y());
    if (z > best_z) {
      best_z = z;
      best_i = i;
      best_f = f;
    }
  }
  std::vector<Eigen::Vector2d> rot;
  rot.reserve(n + 1);
  const Eigen::Vector2d start = p.pts[best_i] + best_f * (p.pts[(best_i + 1) % n] - p.pts[best_i]);
  rot.push_back(start);
  for (std::size_t k = 1; k <= n; ++k) {
    const Eigen::Vector2d& q = p.pts[(best_i + k) % n];
    if ((q - rot.back()).norm() > 1e-12 && (k < n || (q - start).norm() > 1e-12)) rot.push_back(q);
  }
  p.pts = std::move(rot);
  p.s.reserve(p.pts.size());
  double acc = 0.0;
  for (std::size_t i = 0; i < p.pts.size(); ++i) {
    p.s.push_back(acc / perimeter);
    acc += (p.pts[(i + 1) % p.pts.size()] - p.pts[i]).norm();
  }
  return p;
}

Eigen::Vector2d sample(const PreparedSection& p, double s) {
  if (p.degenerate) return p.centroid;
  const std::size_t n = p.pts.size();
  // Segment i runs from s[i] to s[i+1] (or 1 for the closing one).
  auto it = std::upper_bound(p.s.begin(), p.s.end(), s);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - p.s.begin() - 1));
  const double s0 = p.s[i];
  const double s1 = i + 1 < n ? p.s[i + 1] : 1.0;
  const double f = s1 > s0 ? (s - s0) / (s1 - s0) : 0.0;
  return p.pts[i] + f * (p.pts[(i + 1) % n] - p.pts[i]);
}

// The normalised girth parameters every section is resampled at when their vertex counts
// differ: the union of all sections' own vertex parameters (so each keeps its corners) and
// 64 even steps (which cap the spacing along the girth).
std::vector<double> girth_params(const std::vector<PreparedSection>& secs) {
  std::vector<double> params;
  for (const auto& p : secs) params.insert(params.end(), p.s.begin(), p.s.end());
  constexpr int kUniform = 64;
  for (int k = 0; k < kUniform; ++k) params.push_back(static_cast<double>(k) / kUniform);
  std::sort(params.begin(), params.end());
  std::vector<double> u;
  for (double s : params) {
    if (u.empty() || s - u.back() > 1e-6) u.push_back(s);
  }
  if (u.size() > 512) {  // many sections with many distinct vertices: uniform only
    u.clear();
    for (int k = 0; k < 256; ++k) u.push_back(static_cast<double>(k) / 256.0);
  }
  return u;
}

}  // namespace

Mesh build_hull_mesh(std::span<const hydro::HullSection> sections) {
  if (sections.size() < 2)
    throw std::invalid_argument("hull needs at least two sections, got " +
                                std::to_string(sections.size()));
  std::vector<PreparedSection> secs;
  secs.reserve(sections.size());
  for (std::size_t i = 0; i < sections.size(); ++i) secs.push_back(prepare(sections[i], i));
  std::sort(secs.begin(), secs.end(),
            [](const PreparedSection& a, const PreparedSection& b) { return a.x < b.x; });

  // Sections with the same number of vertices (as an asset usually has them) are joined vertex
  // to vertex in their given order: between two stations the hull is then exactly the linear
  // blend of their polygons. Otherwise every section is resampled along its girth.
  std::size_t common = 0;
  bool same_count = true;
  for (const auto& p : secs) {
    if (p.degenerate) continue;
    if (common == 0) common = p.given.size();
    same_count = same_count && p.given.size() == common;
  }
  const std::vector<double> u = girth_params(secs);
  const std::size_t m = same_count && common > 0 ? common : u.size();

  // Vertices: m per section, or one for a degenerate section (a stem or a transom edge that
  // is a point), so that the surface is closed topologically as well as geometrically.
  Mesh mesh;
  mesh.positions.reserve(secs.size() * m + 2);
  std::vector<std::uint32_t> first(secs.size());
  for (std::size_t a = 0; a < secs.size(); ++a) {
    const auto& p = secs[a];
    first[a] = static_cast<std::uint32_t>(mesh.positions.size());
    for (std::size_t k = 0; k < (p.degenerate ? 1 : m); ++k) {
      const Eigen::Vector2d q =
          p.degenerate ? p.centroid : (same_count ? p.given[k] : sample(p, u[k]));
      mesh.positions.emplace_back(static_cast<float>(p.x), static_cast<float>(q.x()),
                                  static_cast<float>(q.y()));
    }
  }
  auto idx = [&](std::size_t sec, std::size_t k) {
    return secs[sec].degenerate ? first[sec] : first[sec] + static_cast<std::uint32_t>(k % m);
  };
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a != b && b != c && c != a) mesh.indices.insert(mesh.indices.end(), {a, b, c});
  };
  for (std::size_t a = 0; a + 1 < secs.size(); ++a) {
    for (std::size_t k = 0; k < m; ++k) {
      tri(idx(a, k), idx(a + 1, k), idx(a + 1, k + 1));
      tri(idx(a, k), idx(a + 1, k + 1), idx(a, k + 1));
    }
  }
  // End caps: the end sections' own polygons, triangulated by ear clipping (a fan from the
  // centroid would close the tunnel between a catamaran's hulls, the Otter's section being one
  // polygon round both pontoons and the bridge deck), oriented opposite to each other
  // (outwards).
  for (std::size_t end : {std::size_t{0}, secs.size() - 1}) {
    if (secs[end].degenerate) continue;
    std::vector<Eigen::Vector2d> ring(m);
    for (std::size_t k = 0; k < m; ++k) {
      const Eigen::Vector3f& q = mesh.positions[idx(end, k)];
      ring[k] = {q.y(), q.z()};
    }
    const std::vector<std::uint32_t> cap = triangulate_polygon(ring);
    for (std::size_t t = 0; t + 2 < cap.size(); t += 3) {
      const std::uint32_t a = idx(end, cap[t]), b = idx(end, cap[t + 1]), c = idx(end, cap[t + 2]);
      if (end == 0)
        tri(a, b, c);
      else
        tri(a, c, b);
    }
  }
  return mesh;
}

std::vector<std::uint32_t> triangulate_polygon(std::span<const Eigen::Vector2d> poly) {
  const std::size_t n = poly.size();
  std::vector<std::uint32_t> out;
  if (n < 3) return out;
  const double orient = signed_area(poly) >= 0.0 ? 1.0 : -1.0;
  std::vector<std::uint32_t> ring(n);
  for (std::size_t i = 0; i < n; ++i) ring[i] = static_cast<std::uint32_t>(i);
  std::size_t guard = 0;
  while (ring.size() > 3 && guard < 4 * n * n) {
    bool clipped = false;
    const std::size_t r = ring.size();
    for (std::size_t i = 0; i < r; ++i) {
      const std::uint32_t ia = ring[(i + r - 1) % r], ib = ring[i], ic = ring[(i + 1) % r];
      const auto &a = poly[ia], &b = poly[ib], &c = poly[ic];
      if (orient * cross2(a, b, c) <= 1e-14) continue;  // reflex or flat
      bool empty = true;
      for (std::size_t j = 0; j < r && empty; ++j) {
        const std::uint32_t k = ring[j];
        if (k == ia || k == ib || k == ic) continue;
        const auto& p = poly[k];
        if (orient * cross2(a, b, p) >= 0.0 && orient * cross2(b, c, p) >= 0.0 &&
            orient * cross2(c, a, p) >= 0.0)
          empty = false;
      }
      if (!empty) continue;
      out.insert(out.end(), {ia, ib, ic});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    ++guard;
    if (!clipped) break;
  }
  if (ring.size() == 3) {
    out.insert(out.end(), {ring[0], ring[1], ring[2]});
  } else if (ring.size() > 3) {  // not simple: fan the rest
    for (std::size_t i = 1; i + 1 < ring.size(); ++i)
      out.insert(out.end(), {ring[0], ring[i], ring[i + 1]});
  }
  return out;
}

void append_box(Mesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extent) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (int k = 0; k < 8; ++k) {  // corner k: bit 0 -> +x, bit 1 -> +y, bit 2 -> +z
    const Eigen::Vector3d sgn((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    mesh.positions.push_back((centre + sgn.cwiseProduct(half_extent)).cast<float>());
  }
  // Two triangles per face (the lit shader is two-sided: winding does not matter).
  constexpr std::uint32_t kFaces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                          {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : kFaces)
    mesh.indices.insert(mesh.indices.end(), {base + f[0], base + f[1], base + f[2], base + f[0],
                                             base + f[2], base + f[3]});
}

Mesh build_quay_mesh(const QuayVisual& quay) {
  std::vector<Eigen::Vector2d> o = quay.outline_N;
  if (o.size() > 1 && (o.front() - o.back()).norm() < 1e-9) o.pop_back();
  if (o.size() < 3)
    throw std::invalid_argument("quay outline needs at least three points, got " +
                                std::to_string(o.size()));
  if (!(quay.top_z_N < quay.bottom_z_N))
    throw std::invalid_argument("quay top_z_N must be above (less than) bottom_z_N");
  Mesh mesh;
  const auto n = static_cast<std::uint32_t>(o.size());
  const auto top = static_cast<float>(quay.top_z_N), bot = static_cast<float>(quay.bottom_z_N);
  for (const auto& p : o)
    mesh.positions.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), top);
  for (const auto& p : o)
    mesh.positions.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), bot);
  // Walls run against the ring direction, so that they are oriented like the top face
  // (which ear clipping orients like the outline).
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    mesh.indices.insert(mesh.indices.end(), {j, i, n + i, j, n + i, n + j});
  }
  const auto cap = triangulate_polygon(o);
  mesh.indices.insert(mesh.indices.end(), cap.begin(), cap.end());
  return mesh;
}

}  // namespace usvsim::render
