#include "usvsim/render/adapters.hpp"

#include <algorithm>
#include <cmath>

namespace usvsim::render {

VesselVisual vessel_visual(const hydro::VesselParams& vessel) {
  VesselVisual v;
  v.hull = vessel.hull;
  for (const auto& t : vessel.thrusters) {
    ThrusterVisual tv;
    tv.p_B = t.position_B;
    tv.dir_B = t.direction_B;
    tv.max_forward = t.max_thrust > 0.0 ? t.max_thrust : 1.0;
    tv.max_reverse = t.min_thrust < 0.0 ? -t.min_thrust : tv.max_forward;
    v.thrusters.push_back(tv);
  }
  v.fittings = schematic_fittings(vessel);
  return v;
}

std::vector<Fitting> schematic_fittings(const hydro::VesselParams& vessel) {
  std::vector<Fitting> out;
  if (vessel.hull.empty()) return out;
  // Hull extents: stations, the widest half-breadth and the deck (the highest point, z down).
  double x_min = vessel.hull.front().x_B, x_max = x_min, half_beam = 0.0, deck_z = 0.0;
  for (const auto& s : vessel.hull) {
    x_min = std::min(x_min, s.x_B - 0.5 * s.dx);
    x_max = std::max(x_max, s.x_B + 0.5 * s.dx);
    for (const auto& q : s.yz) {
      half_beam = std::max(half_beam, std::abs(q.x()));
      deck_z = std::min(deck_z, q.y());
    }
  }
  const double L = x_max - x_min;
  if (!(L > 0.0) || !(half_beam > 0.0)) return out;
  using K = Fitting::Kind;
  auto add = [&](K kind, Eigen::Vector3d c, Eigen::Vector3d h) { out.push_back({kind, c, h}); };
  // Proportions of a small survey USV's console, mast and antenna bar (assumed; the V2500's
  // windage, 0.45 m^2 frontal, is of this order: hull topsides plus 0.5 m x 0.3 m of console).
  const double cx = x_min + 0.45 * L, ch = 0.12 * L;
  const Eigen::Vector3d console_h(0.125 * L, 0.5 * half_beam, 0.5 * ch);
  add(K::superstructure, {cx, 0.0, deck_z - 0.5 * ch}, console_h);
  const double mast_h = 0.2 * L, top = deck_z - ch;
  add(K::mast, {cx - 0.05 * L, 0.0, top - 0.5 * mast_h}, {0.012 * L, 0.012 * L, 0.5 * mast_h});
  const double bar_z = top - mast_h;
  add(K::mast, {cx - 0.05 * L, 0.0, bar_z}, {0.008 * L, 0.55 * half_beam, 0.008 * L});
  for (double side : {-1.0, 1.0})  // two GNSS antennas (heading from their baseline)
    add(K::antenna, {cx - 0.05 * L, side * 0.55 * half_beam, bar_z - 0.012 * L},
        {0.025 * L, 0.025 * L, 0.006 * L});
  for (const auto& t : vessel.thrusters) {  // a pod along the thrust axis
    const Eigen::Vector3d d = t.direction_B.cwiseAbs();
    Eigen::Vector3d h = Eigen::Vector3d::Constant(0.018 * L);
    if (d.x() >= d.y() && d.x() >= d.z())
      h.x() = 0.04 * L;
    else if (d.y() >= d.z())
      h.y() = 0.04 * L;
    else
      h.z() = 0.04 * L;
    add(K::pod, t.position_B, h);
  }
  return out;
}

std::vector<QuayVisual> quay_visuals(const HarbourMap& map, double top_z_N, double bottom_z_N) {
  std::vector<QuayVisual> out;
  for (const auto& q : map.quays) {
    QuayVisual v;
    for (const auto& p : q.vertices_N) v.outline_N.emplace_back(p);
    v.top_z_N = top_z_N;
    v.bottom_z_N = bottom_z_N;
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Eigen::Vector2d> path_polyline(const Path& path, double max_step) {
  std::vector<Eigen::Vector2d> out;
  if (path.empty()) return out;
  const double step = max_step > 1e-3 ? max_step : 1e-3;
  out.emplace_back(path.start().x, path.start().y);
  for (const Segment& seg : path.segments()) {
    const int n = seg.type == SegmentType::Line
                      ? 1
                      : std::max(1, static_cast<int>(std::ceil(seg.length / step)));
    for (int k = 1; k <= n; ++k) {
      const Pose2N p = seg.pose_at(seg.length * k / n);
      out.emplace_back(p.x, p.y);
    }
  }
  return out;
}

}  // namespace usvsim::render
