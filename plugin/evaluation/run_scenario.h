#pragma once
// One run of a scenario, as `frenettrack run` makes it: one ego's episode (optionally recorded) or one
// simulation with several egos, each with a controller by name. It comes back with what it measured; the
// caller prints it. libsumo ends the process on one of its own assertions: callers that must survive that
// run this in a child (plugin/isolation).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugin/scenario/ego_conditions.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/scenario.h"
#include "plugin/sumo/session.h"
#include "plugin/tracking/metrics.h"

namespace ft {

struct RunRequest {
  std::string scenario;  ///< "" = the bundled default scenario
  std::string controller, policy;  ///< "" = the scenario's controller, else ddpg; its policy file
  std::string record;  ///< a recording folder ("" = none)
  std::string backend;  ///< "" = libsumo, or traci with gui or a server
  std::string traci_server;
  std::optional<std::uint64_t> seed;  ///< SUMO's seed; unset = the scenario's
  std::string sumo_log;  ///< SUMO's warnings and errors, in full, to this file
  EgoConditions ego;     ///< unset = the scenario's
  std::string gains;     ///< a gains file from `tune`
  std::string car;       ///< a car file from `identify` for the dynamic-model controllers
  bool gui = false;
  bool verbose = false;  ///< SUMO's warnings also stream to stderr
  bool shield = false;   ///< the safety shield on (a scenario's `shield:` turns it on too)
};

struct RunReport {
  Scenario scenario;
  std::uint64_t seed = 0;
  std::string controller;
  SessionOptions session;
  // One ego: its outcome and the conditions it had.
  RunOutcome outcome;
  double target_speed = 0.0;
  ActuatorParams actuator;
  // Several egos: each one's metrics in the order they finished, and how many did not.
  std::vector<std::pair<int, Metrics>> egos;
  long never_finished = 0;
  double wall_s = 0.0;
  nlohmann::json metrics;  ///< what `run --json` writes: one object, or one per ego
  std::map<std::string, long> warnings;  ///< SUMO's, by kind
  std::string sumo_version;
};

/// The backend a request drives SUMO with: its own, else TraCI for sumo-gui or a server, else libsumo.
Backend RunBackend(const RunRequest& request);
/// @throws InputError for bad input (naming it), RuntimeFailure when SUMO fails (a recording begun is kept
/// up to there, marked incomplete).
RunReport RunScenario(const RunRequest& request);
long WarningTotal(const std::map<std::string, long>& kinds);

}  // namespace ft
