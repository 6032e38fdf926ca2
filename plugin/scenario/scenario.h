#pragma once
// A scenario file (YAML, see README "Scenario format"): which net, which background traffic, the ego's
// route, vehicle and actuator, and the simulation settings. Load() validates everything it can before
// SUMO starts; paths inside the file are relative to the file.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ft {

/// Ego vehicle geometry and limits. SI units: m, rad, rad/s, m/s^2.
struct VehicleParams {
  double wheelbase = 2.9;
  double length = 4.5;
  double width = 1.8;
  double max_steer = 0.5235987755982988;       ///< 30 deg
  double max_steer_rate = 0.5235987755982988;  ///< 30 deg/s
  double max_accel = 3.0;
  double max_decel = 6.0;
  double max_lat_accel = 4.0;  ///< caps the commanded speed along the previewed curvature
};

/// Steering actuator: first-order lag (time constant, s) after a transport delay (s).
struct ActuatorParams {
  double lag = 0.2;
  double delay = 0.1;
};

struct EgoSpec {
  std::vector<std::string> route;  ///< edge ids; empty when from/to are given
  std::string from, to;            ///< routed by SUMO when route is empty
  int lane = 0;
  double depart_pos = 0.0;  ///< m along the first edge
  double speed = 10.0;      ///< desired speed, m/s
  VehicleParams vehicle;
  ActuatorParams actuator;
};

struct Scenario {
  std::filesystem::path file;  ///< the scenario file itself
  std::filesystem::path net;
  std::vector<std::filesystem::path> routes;
  EgoSpec ego;
  double step_length = 0.1;         ///< s
  std::optional<double> duration;   ///< s; none = until the ego ends its route (capped at kMaxDuration)
  std::uint64_t seed = 1;
  std::vector<std::string> sumo_args;

  static constexpr double kMaxDuration = 3600.0;
  double EffectiveDuration() const { return duration.value_or(kMaxDuration); }

  /// Reads and validates `path`, including the net (edges exist, route connected, lane and position fit).
  /// @throws InputError "<file>: <key>: <what was expected>" on the first problem found.
  static Scenario Load(const std::filesystem::path& path);
};

/// SUMO options a scenario's `sumo_args` may not set, because FrenetTrack sets them itself.
bool IsReservedSumoOption(const std::string& arg);

}  // namespace ft
