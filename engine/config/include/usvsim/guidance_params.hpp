// The guidance parameters (scenario section `guidance`, laws in engine/planning guidance.hpp)
// and their field table. Header-only in the config layer, so that the scenario spec holds
// the parameters the planning layer runs with, without depending on it.
#pragma once

#include <span>
#include <string_view>

#include "usvsim/enum_names.hpp"
#include "usvsim/hydro/fields.hpp"

namespace usvsim {

enum class GuidanceLawKind { l1, pursuit };

inline constexpr hydro::EnumName<GuidanceLawKind> kGuidanceLawNames[] = {
    {GuidanceLawKind::l1, "l1"}, {GuidanceLawKind::pursuit, "pursuit"}};
constexpr std::span<const hydro::EnumName<GuidanceLawKind>> enum_names(GuidanceLawKind) {
  return kGuidanceLawNames;
}

// The closest-point tracker of a path (path.hpp, PathTracker).
struct TrackerParams {
  // m: at most this much path (arc length) is searched ahead of the current position in one
  // update. The tracker moves from segment to segment only across segment end normals, so
  // it never jumps to another leg that passes close by or crosses; the window bounds the
  // work and how far progress can advance per update (at 1.4 m/s and 20 Hz a vessel moves
  // 0.07 m per update, so 30 m is never binding in normal running).
  double window = 30.0;
  // m: the path counts as finished when s >= length - end_tolerance, or the vessel passes
  // the normal through the final point.
  double end_tolerance = 0.1;
};

struct GuidanceParams {
  GuidanceLawKind law = GuidanceLawKind::l1;
  double period = 20.0;                // s, L1 period T: the time scale of the path convergence
  double damping = 0.75;               // -, L1 damping ratio zeta
  double min_l1 = 3.0;                 // m, floor of the L1 distance, binding at low ground speed
  double max_intercept_deg = 45.0;     // deg, in (0, 90]: largest intercept angle when far off
  double corner_lateral_accel = 0.15;  // m/s^2, lateral acceleration allowed in corners
  double min_speed_fraction = 0.4;     // -, corner speed floor, fraction of U
  double lookahead_time = 5.0;     // s (>= 0), curvature look-ahead for the slow-down, at speed U
  bool crab_compensation = true;   // true: psi_ref = course setpoint - beta (the vessel crabs)
  double crab_filter_time = 2.0;   // s, low-pass time constant of the drift estimate
  double heading_lead_time = 1.0;  // s, l1: lead for the heading loop's lag
  double max_course_lead_deg = 45.0;  // deg, in (0, 180]: l1: |chi_d - (psi + beta)| bound
  double min_course_speed = 0.3;      // m/s, below this ground speed the course is taken = psi
  TrackerParams tracker;              // closest-point search; end_tolerance from the mission
};

// The scenario keys of `guidance` (the other members are fixed by the laws' design).
inline constexpr auto kGuidanceFields = hydro::make_fields<GuidanceParams>(
    "guidance",
    hydro::Field<GuidanceParams, GuidanceLawKind>{
        "law",
        &GuidanceParams::law,
        "-",
        {},
        "l1: Park, Deyst & How lateral acceleration from the course over ground, integrated "
        "into a desired course, with crab handling; pursuit: heading setpoint = bearing to the "
        "L1 point (kept for comparison)"},
    hydro::Field<GuidanceParams, double>{
        "l1_period", &GuidanceParams::period, "s", hydro::Bounds::closed(1.0, 200.0),
        "L1 distance = damping · period · speed / π (PX4 rule); l1: natural period of the path "
        "convergence"},
    hydro::Field<GuidanceParams, double>{
        "l1_damping", &GuidanceParams::damping, "-", hydro::Bounds::closed(0.1, 2.0),
        "l1: damping ratio of the path convergence (gain K = 4 · damping²)"},
    hydro::Field<GuidanceParams, double>{"min_l1_distance", &GuidanceParams::min_l1, "m",
                                         hydro::Bounds::positive(),
                                         "floor of the L1 distance at low speed"},
    hydro::Field<GuidanceParams, double>{
        "corner_lateral_accel", &GuidanceParams::corner_lateral_accel, "m/s^2",
        hydro::Bounds::positive(), "lateral acceleration allowed in corners: u = √(a / |κ|)"},
    hydro::Field<GuidanceParams, double>{"min_speed_fraction", &GuidanceParams::min_speed_fraction,
                                         "-", hydro::Bounds::closed(0.05, 1.0),
                                         "corner speed floor as a fraction of the mission speed"},
    hydro::Field<GuidanceParams, bool>{
        "crab",
        &GuidanceParams::crab_compensation,
        "",
        {},
        "heading setpoint = course setpoint − drift angle β (course over ground − heading, "
        "low-pass filtered): in a cross current the bow turns into it"},
    hydro::Field<GuidanceParams, double>{
        "crab_filter_time", &GuidanceParams::crab_filter_time, "s",
        hydro::Bounds::closed(0.0, 60.0),
        "time constant of the drift-angle low-pass (0: unfiltered)"},
    hydro::Field<GuidanceParams, double>{
        "heading_lead_time", &GuidanceParams::heading_lead_time, "s",
        hydro::Bounds::closed(0.0, 10.0),
        "l1 only: adds this × the commanded course rate to the heading setpoint, cancelling a "
        "first-order heading response of that time constant (0: off)"});

}  // namespace usvsim
