// resolve_mission: a scenario's `mission` section turned into the path a run follows, in one
// place for compile() (run, bench, validate) and `usvsim path`: the map loaded, the route
// looked up (or the explicit waypoints taken), the turning radius chosen (the scenario's, an
// override, or the auto rule of path.hpp), the route filleted into a Path, and the path's
// clearance from the map's quays checked. Problems come back as positioned diagnostics
// (file:line:col of the key), never as exceptions, so a caller can collect every problem.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "usvsim/clearance.hpp"
#include "usvsim/map.hpp"
#include "usvsim/path.hpp"
#include "usvsim/scenario.hpp"

namespace usvsim {

struct MissionOverrides {
  std::optional<double> speed;           // m/s, instead of mission.speed
  std::optional<double> turning_radius;  // m, instead of mission.turning_radius / auto
};

struct ResolvedMission {
  std::optional<HarbourMap> map;             // the mission's map, if it names one (and it loaded)
  std::string route_name;                    // the map route ("" for explicit waypoints)
  std::vector<Eigen::Vector2d> waypoints_N;  // m
  double speed = 0.0;                        // m/s, the mission speed used
  double turning_radius = 0.0;               // m, the radius the route was filleted with
  std::string radius_rule;                   // "scenario turning_radius" | "given" | "auto: ..."
  std::optional<RoutePath> route;            // nullopt with fewer than 2 waypoints or on an error
  // The quay-clearance problem, if any (also appended to the diagnostics when
  // clearance_is_error): the first waypoint on land or the first point of the path too close.
  std::optional<Diagnostic> clearance_problem;
};

// `default_clearance`: the clearance when mission.quay_clearance is not given (compile():
// the vessel's length_oa). With clearance_is_error false a clearance problem is only
// reported in ResolvedMission::clearance_problem (`usvsim path` shows such a path, with a
// warning, so that the user can see where it fails).
[[nodiscard]] ResolvedMission resolve_mission(const MissionSpec& mission, double default_clearance,
                                              std::vector<Diagnostic>& diags,
                                              const MissionOverrides& overrides = {},
                                              bool clearance_is_error = true);

// A start position on land: the scenario's `initial` x, y (where given; the path's start
// fills in the other) inside a quay polygon of the mission's map. The diagnostic is at the
// `initial` key. nullopt when the start is in the water or no `initial` position is given (a
// path start on land is its first waypoint's problem, which resolve_mission reports).
[[nodiscard]] std::optional<Diagnostic> check_start_position(const HarbourMap& map,
                                                             const InitialSpec& initial,
                                                             const Pose2N& start);

}  // namespace usvsim
