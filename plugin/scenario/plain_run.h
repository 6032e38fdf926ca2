#pragma once
// A scenario run with the ego as an ordinary SUMO car (SUMO drives it). This is the reference the
// co-simulation is compared with, and what `frenettrack run` does until the controlled ego lands.

#include <cstdint>
#include <string>
#include <vector>

#include "plugin/scenario/scenario.h"
#include "plugin/sumo/session.h"

namespace ft {

/// SUMO options for `scenario` with `seed`: net, routes, step length, seed, collision settings, then the
/// scenario's own sumo_args.
std::vector<std::string> BuildSumoArgs(const Scenario& scenario, std::uint64_t seed);

struct PlainRunSummary {
  long steps = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;  ///< load included
  double loop_time_s = 0.0;  ///< the stepping loop alone
  long vehicles_departed = 0;  ///< including the ego
  int max_running = 0;
  bool ego_arrived = false;
  double ego_arrival_s = 0.0;
  std::string sumo_version;
};

/// Runs until the ego reaches the end of its route or the scenario's duration passes.
PlainRunSummary RunPlain(Session& session, const Scenario& scenario, std::uint64_t seed);

}  // namespace ft
