// Strict vessel asset loader: see vessel_asset.hpp and assets/vessels/README.md.
#include "usvsim/vessel_asset.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/polygon.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/planar.hpp"  // segments_intersect (of the (y, z) plane here)
#include "usvsim/vessel_fields.hpp"
#include "usvsim/yaml_reader.hpp"

namespace usvsim {

namespace {

using usvsim::hydro::kPi;

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string fmt3(const Eigen::Vector3d& v) {
  return "(" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + ")";
}

Eigen::Vector3d vec3(const std::vector<double>& v, const Eigen::Vector3d& fallback) {
  return v.size() == 3 ? Eigen::Vector3d(v[0], v[1], v[2]) : fallback;
}

// The polygon of a section: closed, at least 3 distinct vertices, simple, non-zero area. Drops
// the closing vertex and orders the rest counter-clockwise in (y, z); false (with the
// diagnostic recorded) when unusable.
bool check_section_polygon(YamlFile& file, const YAML::Mark& mark, const std::string& yz_path,
                           std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() < 4) {
    file.error(mark, yz_path +
                         ": a section polygon needs at least 3 vertices (and must be "
                         "closed: the last vertex repeats the first), got " +
                         std::to_string(pts.size()) + " points");
    return false;
  }
  if ((pts.front() - pts.back()).norm() > 1e-9) {
    file.error(mark, yz_path + ": the section polygon does not close: the last vertex [" +
                         fmt(pts.back().x()) + ", " + fmt(pts.back().y()) +
                         "] must repeat the first [" + fmt(pts.front().x()) + ", " +
                         fmt(pts.front().y()) + "]");
    return false;
  }
  pts.pop_back();
  const size_t n = pts.size();
  if (n < 3) {
    file.error(mark, yz_path + ": a section polygon needs at least 3 distinct vertices");
    return false;
  }
  for (size_t j = 0; j < n; ++j) {
    if ((pts[j] - pts[(j + 1) % n]).norm() < 1e-9) {
      file.error(mark, yz_path + ": vertices " + std::to_string(j) + " and " +
                           std::to_string((j + 1) % n) + " coincide");
      return false;
    }
  }
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = a + 1; b < n; ++b) {
      if (b == a + 1 || (a == 0 && b == n - 1)) continue;  // adjacent edges share a vertex
      if (segments_intersect(pts[a], pts[(a + 1) % n], pts[b], pts[(b + 1) % n])) {
        file.error(mark, yz_path + ": the section polygon intersects itself (edges " +
                             std::to_string(a) + " and " + std::to_string(b) + ")");
        return false;
      }
    }
  }
  const double a2 = 2.0 * hydro::signed_area(pts);
  if (std::abs(a2) < 1e-12) {
    file.error(mark, yz_path + ": the section polygon has zero area");
    return false;
  }
  if (a2 < 0.0) std::reverse(pts.begin(), pts.end());  // store counter-clockwise in (y, z)
  return true;
}

// Reads one section; returns false (with diagnostics recorded) when unusable.
bool read_section(YamlFile& file, const YAML::Node& node, const std::string& path,
                  hydro::HullSection& out) {
  MapReader s(file, node, path, false);
  if (!s.valid()) return false;
  const size_t before = file.diagnostics().size();
  out.x_B = s.required_number("x", Range::any("m"));
  out.dx = s.required_number("dx", Range::positive("m"));
  const std::string yz_path = s.key_path("yz");
  YAML::Node yz = s.raw("yz");
  s.finish();
  if (!yz.IsDefined()) {
    s.error("", "missing required key 'yz' (a closed polygon [[y, z], ...], m)");
    return false;
  }
  if (!yz.IsSequence()) {
    s.error("yz", "expected a list of [y, z] pairs (m), got a " +
                      std::string(yz.IsMap() ? "map" : "scalar"));
    return false;
  }
  std::vector<Eigen::Vector2d> pts;
  for (size_t j = 0; j < yz.size(); ++j) {
    const YAML::Node p = yz[j];
    const std::string pp = yz_path + "[" + std::to_string(j) + "]";
    if (!p.IsSequence() || p.size() != 2) {
      file.error(p.Mark(), pp + ": expected a pair [y, z] of numbers (m)");
      return false;
    }
    auto y = scalar_number(file, p[0], pp + "[0]", Range::any("m"));
    auto z = scalar_number(file, p[1], pp + "[1]", Range::any("m"));
    if (!y || !z) return false;
    pts.emplace_back(*y, *z);
  }
  if (file.diagnostics().size() != before) return false;
  const YAML::Mark mark = s.mark_of("yz");
  if (!check_section_polygon(file, mark, yz_path, pts)) return false;
  out.yz = std::move(pts);
  return true;
}

// The principal moments of inertia: a rigid body's obey the triangle inequality.
void read_inertia(MapReader& root, hydro::VesselParams& v) {
  const auto I = root.number_list("inertia", 3, Range::positive("kg m^2"), true);
  if (I.size() == 3) {
    v.inertia_cg_B = Eigen::Vector3d(I[0], I[1], I[2]).asDiagonal();
    // A rigid body's principal moments obey the triangle inequality (I_a <= I_b + I_c).
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      const auto ui = static_cast<size_t>(i), uj = static_cast<size_t>(j),
                 uk = static_cast<size_t>(k);
      if (I[ui] > I[uj] + I[uk]) {
        root.error("inertia",
                   "not a physical inertia (not positive definite as a mass "
                   "distribution): I[" +
                       std::to_string(i) + "] = " + fmt(I[ui]) + " exceeds I[" + std::to_string(j) +
                       "] + I[" + std::to_string(k) + "] = " + fmt(I[uj] + I[uk]));
      }
    }
  }
}

// ---- hull: coefficients (the fins and sections follow)
void read_hull_coefficients(MapReader& hull, hydro::HullCoefficients& hc) {
  read_fields(hull, kHullCoefficientFields, hc);
  {
    MapReader z = hull.map("damping_ratio");
    read_fields(z, kDampingRatioFields, hc);
    z.finish();
  }
  if (hull.has("added_mass")) {
    const auto a = hull.number_list("added_mass", 6, Range::non_negative("kg, kg m^2"), false);
    if (a.size() == 6) hc.added_mass = std::array<double, 6>{a[0], a[1], a[2], a[3], a[4], a[5]};
  } else {
    hull.raw("added_mass");
  }
  {
    MapReader d = hull.map("extra_damping");
    hc.extra_linear_damping =
        vec3(d.number_list("linear", 3, Range::non_negative(), false), Eigen::Vector3d::Zero());
    hc.extra_quadratic_damping =
        vec3(d.number_list("quadratic", 3, Range::non_negative(), false), Eigen::Vector3d::Zero());
    d.finish();
  }
}

// hull.fins; returns each fin's mark (for the bounding-box check).
std::vector<YAML::Mark> read_fins(YamlFile& file, MapReader& hull, hydro::HullCoefficients& hc) {
  std::vector<YAML::Mark> fin_marks;
  YAML::Node fins = hull.raw("fins");
  if (fins.IsDefined() && !fins.IsSequence()) {
    hull.error("fins", "expected a list of fins");
  } else if (fins.IsDefined()) {
    for (size_t i = 0; i < fins.size(); ++i) {
      MapReader f(file, fins[i], hull.key_path("fins") + "[" + std::to_string(i) + "]", false);
      hydro::FinParams fp;
      fp.name = f.string("name", "fin" + std::to_string(i));
      fp.x_B = f.required_number("x", Range::any("m"));
      fp.z_B = f.required_number("z", Range::any("m"));
      fp.area = f.required_number("area", Range::positive("m^2"));
      fp.lift_slope = f.required_number("lift_slope", Range::closed(0.0, 10.0, "1/rad"));
      fin_marks.push_back(f.mark_of("x"));
      f.finish();
      hc.fins.push_back(fp);
    }
  }
  return fin_marks;
}

// hull.sections, aft to fore without overlap.
void read_sections(YamlFile& file, MapReader& hull, hydro::VesselParams& v) {
  YAML::Node secs = hull.raw("sections");
  if (!secs.IsDefined()) {
    hull.error("", "missing required key 'sections' (list of hull sections)");
  } else if (!secs.IsSequence() || secs.size() < 2) {
    hull.error("sections", "expected a list of at least 2 sections");
  } else if (secs.size() > hydro::HullModel::kMaxSections) {
    hull.error("sections", "at most " + std::to_string(hydro::HullModel::kMaxSections) +
                               " sections, got " + std::to_string(secs.size()));
  } else {
    for (size_t i = 0; i < secs.size(); ++i) {
      hydro::HullSection s;
      if (read_section(file, secs[i], hull.key_path("sections") + "[" + std::to_string(i) + "]",
                       s)) {
        v.hull.push_back(std::move(s));
      }
    }
    if (v.hull.size() == secs.size()) {
      for (size_t i = 1; i < v.hull.size(); ++i) {
        const auto& a = v.hull[i - 1];
        const auto& b = v.hull[i];
        if (b.x_B - a.x_B < 0.5 * (a.dx + b.dx) - 1e-6) {  // 1 um: rounding of the listing
          file.error(secs[i].Mark(), hull.key_path("sections") + "[" + std::to_string(i) +
                                         "]: sections must go from aft to fore without "
                                         "overlapping (x = " +
                                         fmt(b.x_B) + " after x = " + fmt(a.x_B) + ")");
          break;
        }
      }
    }
  }
}

// ---- thrusters; returns each thruster's mark (for the bounding-box check).
std::vector<YAML::Mark> read_thrusters(YamlFile& file, MapReader& root, hydro::VesselParams& v) {
  std::vector<YAML::Mark> thruster_marks;
  YAML::Node th = root.raw("thrusters");
  if (!th.IsDefined()) {
    root.error("", "missing required key 'thrusters' (list)");
  } else if (!th.IsSequence()) {
    root.error("thrusters", "expected a list of thrusters");
  } else {
    for (size_t i = 0; i < th.size(); ++i) {
      const std::string tp = "thrusters[" + std::to_string(i) + "]";
      MapReader t(file, th[i], tp, false);
      hydro::ThrusterParams p;
      p.name = t.required_string("name");
      p.position_B =
          vec3(t.number_list("position", 3, Range::any("m"), true), Eigen::Vector3d::Zero());
      const auto d = t.number_list("direction", 3, Range::closed(-1.0, 1.0), true);
      if (d.size() == 3) {
        const Eigen::Vector3d dv(d[0], d[1], d[2]);
        if (std::abs(dv.norm() - 1.0) > 1e-3) {
          t.error("direction", "must be a unit vector (norm " + fmt(dv.norm()) + ")");
        } else {
          p.direction_B = dv.normalized();
        }
      }
      read_fields(t, kThrusterFields, p);
      if (p.lag == hydro::ThrusterParams::Lag::shaft_speed) {
        p.k_forward = t.required_number("k_forward", Range::positive("N s^2/rad^2"));
        p.k_reverse = t.required_number("k_reverse", Range::positive("N s^2/rad^2"));
      }
      thruster_marks.push_back(t.mark_of("position"));
      t.finish();
      v.thrusters.push_back(p);
    }
  }
  return thruster_marks;
}

// ---- electrical, windage
void read_electrical_windage(MapReader& root, hydro::VesselParams& v) {
  {
    MapReader e = root.map("electrical", true);
    read_fields(e, kElectricalFields, v.electrical);
    e.finish();
  }
  {
    MapReader w = root.map("windage");
    v.windage.length_oa = v.length_oa;
    read_fields(w, hydro::kWindageFields, v.windage);
    w.finish();
  }
}

// ---- 3-DOF reference model
void read_reference_model(MapReader& root, hydro::VesselParams& v) {
  MapReader r = root.map("reference_model", true);
  hydro::ManeuveringParams& m = v.maneuvering;
  read_fields(r, kReferenceModelFields, m);
  if (r.has("cross_flow")) {
    MapReader c = r.map("cross_flow");
    m.cf_cd = c.required_number("cd", Range::closed(0.0, 5.0));
    m.cf_from_hull = c.boolean("from_hull", false);
    if (!m.cf_from_hull) {
      m.cf_x_aft = c.required_number("x_aft", Range::any("m"));
      m.cf_x_fore = c.required_number("x_fore", Range::any("m"));
      m.cf_draft_aft = c.required_number("draft_aft", Range::non_negative("m"));
      m.cf_draft_fore = c.required_number("draft_fore", Range::non_negative("m"));
      m.cf_strips = static_cast<int>(c.integer("strips", 20, 1, 1000));
      if (!(m.cf_x_fore > m.cf_x_aft)) c.error("x_fore", "must be greater than x_aft");
    }
    c.finish();
  } else {
    r.raw("cross_flow");
  }
  if (m.m11 > 0 && m.m22 > 0 && m.m33 > 0 && m.m22 * m.m33 - m.m23 * m.m23 <= 0.0) {
    r.error("m23", "the mass matrix is not positive definite (m22 m33 <= m23^2)");
  }
  if (m.m11 < v.mass) r.error("m11", "must be at least the mass (" + fmt(v.mass) + " kg)");
  if (m.m22 < v.mass) r.error("m22", "must be at least the mass (" + fmt(v.mass) + " kg)");
  r.finish();
}

// ---- mixer geometry (given, or derived from the thruster layout)
void read_mixer(MapReader& root, hydro::VesselParams& v) {
  const bool given = root.has("mixer");
  MapReader x = root.map("mixer");
  if (given) {
    v.mixer.alpha = x.required_number("alpha_deg", Range::closed(-45.0, 45.0, "deg")) * kPi / 180.0;
    v.mixer.x_bt = x.required_number("x_bt", Range::any("m"));
    v.mixer.y_st = x.required_number("y_st", Range::positive("m"));
  } else if (v.thrusters.size() >= 2) {
    // Stern pair = thrusters 0 and 1, bow = thruster 2 (DESIGN.md order).
    const auto& s0 = v.thrusters[0];
    v.mixer.alpha = std::atan2(std::abs(s0.direction_B.y()), s0.direction_B.x());
    v.mixer.y_st = std::abs(s0.position_B.y() - v.r_cg_B.y());
    v.mixer.x_bt = v.thrusters.size() >= 3 ? v.thrusters[2].position_B.x() - v.r_cg_B.x() : 0.0;
  }
  x.finish();
}

// ---- capsize limits (optional; defaults in hydro::CapsizeLimits)
void read_capsize(MapReader& root, hydro::VesselParams& v) {
  MapReader c = root.map("capsize");
  v.capsize.roll_limit =
      c.number("roll_deg", v.capsize.roll_limit * 180.0 / kPi,
               Range{.lo = 0.0, .hi = 180.0, .lo_inclusive = false, .unit = "deg"}) *
      kPi / 180.0;
  v.capsize.pitch_limit =
      c.number("pitch_deg", v.capsize.pitch_limit * 180.0 / kPi,
               Range{.lo = 0.0, .hi = 90.0, .lo_inclusive = false, .unit = "deg"}) *
      kPi / 180.0;
  v.capsize.time = c.number("time", v.capsize.time, Range::closed(0.0, 600.0, "s"));
  c.finish();
}

// ---- geometry checks that need the whole file: thrusters, fins and CG inside the hull's box.
void check_inside_hull(YamlFile& file, MapReader& root, const hydro::VesselParams& v,
                       const std::vector<YAML::Mark>& thruster_marks,
                       const std::vector<YAML::Mark>& fin_marks) {
  const hydro::HullCoefficients& hc = v.hull_coefficients;
  if (v.hull.empty()) return;
  Eigen::Vector3d lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
  for (const auto& s : v.hull) {
    lo.x() = std::min(lo.x(), s.x_B - 0.5 * s.dx);
    hi.x() = std::max(hi.x(), s.x_B + 0.5 * s.dx);
    for (const auto& p : s.yz) {
      lo.y() = std::min(lo.y(), p.x());
      hi.y() = std::max(hi.y(), p.x());
      lo.z() = std::min(lo.z(), p.y());
      hi.z() = std::max(hi.z(), p.y());
    }
  }
  const Eigen::Vector3d m3 = Eigen::Vector3d::Constant(kThrusterBoxMargin);
  const std::string box = "[" + fmt3(lo) + ", " + fmt3(hi) + "]";
  auto inside = [&](const Eigen::Vector3d& p) {
    return (p.array() >= (lo - m3).array()).all() && (p.array() <= (hi + m3).array()).all();
  };
  for (size_t i = 0; i < v.thrusters.size(); ++i) {
    if (!inside(v.thrusters[i].position_B)) {
      file.error(thruster_marks[i], "thrusters[" + std::to_string(i) +
                                        "].position: " + fmt3(v.thrusters[i].position_B) +
                                        " is outside the hull's bounding box " + box + " (+" +
                                        fmt(kThrusterBoxMargin) + " m margin)");
    }
  }
  for (size_t i = 0; i < hc.fins.size(); ++i) {
    const Eigen::Vector3d fp(hc.fins[i].x_B, 0.0, hc.fins[i].z_B);
    if (!inside(fp)) {
      file.error(fin_marks[i], "hull.fins[" + std::to_string(i) + "]: " + fmt3(fp) +
                                   " is outside the hull's bounding box " + box);
    }
  }
  if (!inside(v.r_cg_B)) {
    root.error("cg", fmt3(v.r_cg_B) + " is outside the hull's bounding box " + box);
  }
}

// The hull sections against the overall length: length_oa is the vessel's greatest length, so
// the sections (the hull, a part of it) may not be longer, up to the 1 um rounding of a listing;
// and they must span at least half of it. What lies beyond the hull on a real craft (a transom
// motor, a bow fitting, fenders) is a small part of it, so a listing shorter than half the
// overall length has lost sections or is at the wrong scale (length_oa also sets the default
// quay clearance, the windage length and the render's hull).
void check_sections_extent(MapReader& root, const hydro::VesselParams& v,
                           const YAML::Mark& sections_mark) {
  if (v.hull.empty()) return;
  double aft = v.hull.front().x_B - 0.5 * v.hull.front().dx;
  double fore = aft;
  for (const auto& s : v.hull) {
    aft = std::min(aft, s.x_B - 0.5 * s.dx);
    fore = std::max(fore, s.x_B + 0.5 * s.dx);
  }
  const double extent = fore - aft;
  const std::string where = " (hull.sections at line " + std::to_string(sections_mark.line + 1) +
                            " run from x = " + fmt(aft) + " to " + fmt(fore) + " m)";
  if (extent > v.length_oa + 1e-6) {
    root.error("length_oa", "the hull sections are " + fmt(extent) +
                                " m long, more than length_oa = " + fmt(v.length_oa) + " m" +
                                where);
  } else if (extent < 0.5 * v.length_oa) {
    root.error("length_oa", "the hull sections span " + fmt(extent) +
                                " m, less than half of length_oa = " + fmt(v.length_oa) + " m" +
                                where);
  }
}

// The submerged volume (m^3) of the hull upright and level with its deepest point `draft` below
// the water: each section clipped to z_B >= z_keel - draft (z down), shoelace area times dx.
double volume_at_draft(const hydro::VesselParams& v, double draft) {
  double z_keel = -1e300;
  for (const auto& s : v.hull)
    for (const auto& p : s.yz) z_keel = std::max(z_keel, p.y());
  const double z_wl = z_keel - draft;
  double volume = 0.0;
  std::vector<Eigen::Vector2d> wet;
  for (const auto& s : v.hull) {
    wet.clear();
    const size_t n = s.yz.size();
    for (size_t i = 0; i < n; ++i) {  // Sutherland-Hodgman against the one edge z = z_wl
      const Eigen::Vector2d& a = s.yz[i];
      const Eigen::Vector2d& b = s.yz[(i + 1) % n];
      const bool a_in = a.y() >= z_wl, b_in = b.y() >= z_wl;
      if (a_in) wet.push_back(a);
      if (a_in != b_in) wet.push_back(a + (z_wl - a.y()) / (b.y() - a.y()) * (b - a));
    }
    if (wet.size() >= 3) volume += std::abs(hydro::signed_area(wet)) * s.dx;
  }
  return volume;
}

// The given draft against the mass: upright with its deepest point at `draft`, the hull must
// displace the mass within 10 %. The draft is nominal: quoted to two figures it is within
// 2.5 %, which moves the displacement by up to 4 % (dV / V = dT / (C_vp T), vertical prismatic
// coefficient C_vp about 0.6 for these hulls); 10 % is over twice that, and a tenth of the error
// of a mass or a hull listing in the wrong unit or scale. (Heel and trim at equilibrium do not
// enter: the displacement at a level draft is the asset's own statement.)
void check_draft(MapReader& root, const hydro::VesselParams& v,
                 const hydro::FluidProperties& fluid) {
  const double displaced = fluid.rho * volume_at_draft(v, v.draft);
  if (std::abs(displaced - v.mass) <= 0.1 * v.mass) return;
  root.error("draft", "at draft = " + fmt(v.draft) + " m the hull displaces " + fmt(displaced) +
                          " kg (rho = " + fmt(fluid.rho) + " kg/m^3), not its mass of " +
                          fmt(v.mass) + " kg (within 10 %); it floats at a draft of " +
                          fmt(v.hydrostatics.draft) +
                          " m: the mass, the draft or the hull sections are wrong");
}

// Hydrostatics (hydro::compute_hydrostatics), refused when the vessel sinks or is not stable.
bool compute_hydrostatics_checked(MapReader& root, hydro::VesselParams& v,
                                  const hydro::FluidProperties& fluid,
                                  const YAML::Mark& sections_mark) {
  try {
    v.hydrostatics = hydro::compute_hydrostatics(v, fluid);
    const auto& hs = v.hydrostatics;
    if (!(hs.gm_t > 0.0) || !(hs.gm_l > 0.0)) {
      root.error("cg", "the vessel is not stable upright: GM_T = " + fmt(hs.gm_t) +
                           " m, GM_L = " + fmt(hs.gm_l) + " m (lower the centre of gravity)");
    }
    return true;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    if (msg.rfind("sinks", 0) == 0) {
      root.error("mass", msg + " (mass " + fmt(v.mass) + " kg at rho = " + fmt(fluid.rho) +
                             " kg/m^3; hull.sections at line " +
                             std::to_string(sections_mark.line + 1) + ")");
    } else {
      root.error("cg", msg);
    }
  }
  return false;
}

}  // namespace

hydro::VesselParams load_vessel(const std::filesystem::path& path,
                                const hydro::FluidProperties& fluid) {
  YamlFile file(path);
  file.throw_if_errors();
  hydro::VesselParams v;
  MapReader root(file, file.root(), "", false);

  v.name = root.required_string("name");
  v.description = root.string("description", "");
  v.length_oa = root.required_number("length_oa", Range::positive("m"));
  v.beam = root.required_number("beam", Range::positive("m"));
  v.draft = root.required_number("draft", Range::positive("m"));
  v.mass = root.required_number("mass", Range::positive("kg"));
  v.r_cg_B = vec3(root.number_list("cg", 3, Range::any("m"), true), Eigen::Vector3d::Zero());
  read_inertia(root, v);

  MapReader hull = root.map("hull", true);
  read_hull_coefficients(hull, v.hull_coefficients);
  const std::vector<YAML::Mark> fin_marks = read_fins(file, hull, v.hull_coefficients);
  const YAML::Mark sections_mark = hull.mark_of("sections");
  read_sections(file, hull, v);
  hull.finish();
  // Hydrostatics need a sound hull, mass, CG and inertia; later sections do not matter.
  const bool geometry_ok = !file.has_errors();

  const std::vector<YAML::Mark> thruster_marks = read_thrusters(file, root, v);
  read_electrical_windage(root, v);
  read_reference_model(root, v);
  read_mixer(root, v);
  read_capsize(root, v);
  root.finish();

  if (geometry_ok) {
    check_inside_hull(file, root, v, thruster_marks, fin_marks);
    check_sections_extent(root, v, sections_mark);
    if (compute_hydrostatics_checked(root, v, fluid, sections_mark)) check_draft(root, v, fluid);
  }
  file.throw_if_errors();
  return v;
}

}  // namespace usvsim
