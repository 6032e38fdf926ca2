#pragma once
// A scenario file (YAML, see docs/scenarios.md): which net, which background traffic, the ego's
// route, vehicle and actuator, and the simulation settings. Load() validates everything it can before
// SUMO starts; paths inside the file are relative to the file.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "plugin/scenario/criteria.h"
#include "plugin/scenario/net_draw.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/vehicle/vehicle_model.h"
#include "policy/control/tracking_state.h"
#include "policy/safety/shield.h"

namespace ft {

struct EgoSpec {
  std::vector<std::string> route;  ///< edge ids; empty when from/to are given
  /// `ego.route: {random: ...}`: `route` holds the route drawn for the scenario's seed; another seed
  /// draws another (ResolveRoute).
  std::optional<RandomRouteSpec> random_route;
  bool lane_auto = false;          ///< no ego.lane given: the rightmost lane a passenger car may use
  std::string from, to;            ///< routed by SUMO when route is empty
  std::filesystem::path track;     ///< a GPS track (CSV lon,lat or GeoJSON) matched to route, lane and position
  int lane = 0;
  double depart_pos = 0.0;  ///< m along the first edge
  double speed = 10.0;      ///< desired speed, m/s
  VehicleParams vehicle;
  ActuatorParams actuator;
  /// What moves the ego between SUMO's steps: the dynamic bicycle with saturating tyres (the default, as in
  /// eval and the benchmark) or the kinematic one (the classic controllers' own model). `ego.plant`;
  /// run/eval/train --plant override it.
  VehicleModel::Kind plant = VehicleModel::Kind::kDynamic;
};

struct Scenario {
  std::filesystem::path file;  ///< the scenario file itself
  std::filesystem::path net;
  std::vector<std::filesystem::path> routes;
  std::optional<TrafficSpec> traffic;  ///< generated background traffic (besides `routes`)
  EgoSpec ego;
  /// Several controlled egos in one simulation (`egos:` a count of copies of `ego:`, or a list of entries
  /// like it); empty = the one `ego`. With a list, `ego` is its first entry.
  std::vector<EgoSpec> egos;
  double step_length = 0.1;         ///< s
  std::optional<double> duration;   ///< s; none = until the ego ends its route (capped at kMaxDuration)
  std::uint64_t seed = 1;
  long max_sumo_warnings = 1000;  ///< a run stops (exit 3) when SUMO prints more; 0 = no limit
  double lateral_resolution = 0.8;  ///< m, SUMO's sublane model (neighbours see a straddling ego); 0 = off
  double sumo_shape_tolerance = 0.02;  ///< m: SUMO loads the net with lane shapes thinned to this (SumoNet); 0 = as is
  std::vector<std::string> sumo_args;
  /// `reference: {max_deviation, margin}`: the corridor the route's reference keeps to (its vehicle width
  /// is each ego's).
  ReferenceShape reference_shape;
  std::vector<Criterion> criteria;  ///< for `frenettrack test`
  std::string controller;           ///< the controller under test ("" = the command's default)
  /// `shield: true` or `shield: {horizon, hold, margin, return_after, ttc, min_gap, fallback}`: the safety shield
  /// on (policy/safety/shield.h); unset: off unless run/eval/test --shield.
  std::optional<ShieldParams> shield;
  std::filesystem::path policy;     ///< its trained policy, for learned controllers

  static constexpr double kMaxDuration = 3600.0;
  double EffectiveDuration() const { return duration.value_or(kMaxDuration); }
  /// s a vehicle stands before SUMO teleports it: `--time-to-teleport` in sumo_args, else SUMO's 300;
  /// <= 0 when teleporting is off.
  double TimeToTeleport() const;

  /// Reads and validates `path`, including the net (edges exist, route connected, lane and position fit).
  /// @throws InputError "<file>: <key>: <what was expected>" on the first problem found.
  static Scenario Load(const std::filesystem::path& path);

  /// How `ego`'s reference is shaped: the scenario's corridor for that ego's width.
  ReferenceShape ReferenceFor(const EgoSpec& which) const {
    ReferenceShape shape = reference_shape;
    shape.vehicle_width = which.vehicle.width;
    return shape;
  }

  /// For a random route: draws the ego's route (and its automatic lane) for seed `route_for`; otherwise
  /// nothing.
  /// @throws InputError when the net has no drivable route of the asked length.
  /// `reference` (if given) receives the drawn route's reference, which the draw builds to check it.
  void ResolveRoute(const NetFile& net_file, std::uint64_t route_for, RouteReference* reference = nullptr);
  std::uint64_t route_seed = 0;  ///< the seed `ego.route` was drawn for (random routes)
};

/// The short reason a reference builder's error gives for refusing a drawn route (DrawRoute counts them).
std::string RefusalReason(const std::string& error);

/// SUMO options a scenario's `sumo_args` may not set, because FrenetTrack sets them itself.
bool IsReservedSumoOption(const std::string& arg);

class YamlMap;
/// The `plant` key of a scenario's ego or a training config: nullopt when absent.
/// @throws InputError naming the key unless it is kinematic or dynamic.
std::optional<VehicleModel::Kind> ReadPlant(YamlMap& m);

}  // namespace ft
