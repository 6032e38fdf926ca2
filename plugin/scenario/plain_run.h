#pragma once
// A scenario run with the ego as an ordinary SUMO car (SUMO drives it). This is the reference the
// co-simulation is compared with, and what `frenettrack run` does until the controlled ego lands.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "plugin/scenario/net_file.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/scenario/scenario.h"
#include "plugin/sumo/session.h"

namespace ft {

/// SUMO options for `scenario` with `seed`: net, routes (and `generated_routes` when not empty), step
/// length, seed, collision settings, then the scenario's own sumo_args. `sumo_net` (when not empty) is the
/// net file SUMO loads instead of the scenario's (its thinned copy, SumoNet).
std::vector<std::string> BuildSumoArgs(const Scenario& scenario, std::uint64_t seed,
                                       const std::filesystem::path& generated_routes = {},
                                       const std::filesystem::path& sumo_net = {});

/// A scenario's generated background traffic (`traffic:`): a temporary route file, rewritten for each
/// seed and removed with this object (SUMO reads route files lazily, so it must outlive the run).
class GeneratedTraffic {
 public:
  GeneratedTraffic() = default;
  GeneratedTraffic(const GeneratedTraffic&) = delete;
  GeneratedTraffic& operator=(const GeneratedTraffic&) = delete;
  ~GeneratedTraffic();
  /// Writes the traffic for `seed` up to `horizon` s; does nothing for a scenario without `traffic:`.
  void Write(const Scenario& scenario, const NetFile& net, std::uint64_t seed, double horizon);
  /// The file; empty when the scenario generates none.
  const std::filesystem::path& path() const { return path_; }
  long vehicles() const { return vehicles_; }

 private:
  std::filesystem::path path_;
  long vehicles_ = 0;
  pid_t maker_ = 0;  ///< the pid that made path_
};

/// How long generated traffic must last: the scenario's duration, or (none given) three times the time
/// to drive `route_length` m at `speed`, plus two minutes.
double TrafficHorizon(const Scenario& scenario, double route_length, double speed);

/// The speed factor for the remote-controlled ego's vType: SUMO clamps the speed it implies for the ego to
/// the lane limit times this, so it must cover `max_speed` on the slowest normal lane of the route (20%
/// margin, at least 1.2). No larger: SUMO sizes every lane-change follower search by the fastest
/// vehicle's factor (MSLane::getMaximumBrakeDist), and a factor of 10 made that search 1 km long on
/// every lane, 10x the bare step on real nets.
double EgoSpeedFactor(const RouteReference& reference, const NetFile& net, double max_speed);
/// The same for an ego that may drive any route of the net (its slowest passenger lane).
double EgoSpeedFactor(const NetFile& net, double max_speed);

struct PlainRunSummary {
  long steps = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;  ///< load included
  double loop_time_s = 0.0;  ///< the stepping loop alone
  long vehicles_departed = 0;  ///< including the ego
  int max_running = 0;
  double mean_running = 0.0;  ///< vehicles in the net, mean over the steps
  bool ego_arrived = false;
  double ego_arrival_s = 0.0;
  std::string sumo_version;
};

/// Runs until the ego reaches the end of its route or the scenario's duration passes.
PlainRunSummary RunPlain(Session& session, const Scenario& scenario, std::uint64_t seed);

}  // namespace ft
