#pragma once
// A training config (`frenettrack train CONFIG.yaml`): algorithm, the scenario splits, schedule,
// randomisation, the selection's conditions and the algorithm's hyper-parameters, read and validated.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plugin/scenario/scenario.h"
#include "plugin/scenario/sumo_env.h"
#include "plugin/tracking/reward.h"
#include "plugin/training/train.h"
#include "plugin/vehicle/vehicle_model.h"
#include "policy/learning/ddpg.h"
#include "policy/learning/ppo.h"

namespace ft {

struct TrainConfig {
  std::string algorithm = "ddpg";
  std::vector<Scenario> scenarios, eval_scenarios;  ///< training and validation
  std::vector<Scenario> test_scenarios;             ///< held out: loaded only to check they share no net
  long long steps = 100000;
  long long checkpoint_every = 10000;
  long long eval_every = 20000;
  std::uint64_t seed = 1;
  EgoConditionRanges randomize;  ///< `randomize:`, each episode's conditions drawn from it
  DdpgConfig ddpg;
  PpoConfig ppo;
  RewardWeights reward;
  std::optional<VehicleModel::Kind> plant;  ///< `plant` (or --plant): else each scenario's ego.plant
  int egos = 1;  ///< egos exploring at once in one SUMO (off-policy algorithms)
  bool overlap = false;  ///< learn on a second thread while the next step is collected (off-policy, one process)
  /// The selection's conditions (`eval:`): each validation scenario once per speed (empty = its own) and
  /// actuator (its own, and with `slowest_actuator` also the maxima of randomize's lag and delay).
  std::vector<double> eval_speeds;
  bool eval_slowest_actuator = false;
};

/// Reads `path` and the scenarios it names. @throws InputError naming the file and key.
TrainConfig LoadTrainConfig(const std::string& path);
/// The same with the command line's overrides (--plant, --steps, --egos, --overlap) applied.
TrainConfig LoadTrainConfig(const TrainOptions& o);

/// The plant a training drives, as state.json records it: "scenario" = each scenario's ego.plant.
std::string PlantKey(const std::optional<VehicleModel::Kind>& plant);
/// The validation's conditions (`eval:`), as state.json records them: what the best RMSE was measured on.
std::string SelectionKey(const TrainConfig& c);

}  // namespace ft
