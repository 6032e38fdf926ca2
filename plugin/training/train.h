#pragma once
// `frenettrack train CONFIG.yaml --out DIR [--resume] [--plant kinematic|dynamic] [--steps N] [--egos N] [--overlap] [--backend libsumo|traci]`: trains a learned steering controller over SUMO
// scenarios, in one process or, under mpirun, with rollouts on every rank. DIR gets checkpoint.ckpt
// (every checkpoint_every steps, atomically, written last: the commit point),
// best.ckpt (the best evaluation so far: a policy file for `run --policy`; for DDPG/TD3 the actor and
// normaliser only), log.csv and state.json.
// SIGINT/SIGTERM save and exit 0; --resume continues from a scheduled checkpoint.ckpt exactly.

#include <string>

namespace ft {

/// What a finished training measured (for `bench train`).
struct TrainStats {
  long long steps = 0;
  double wall_s = 0.0, steps_per_s = 0.0;
  double best_rmse = 0.0;  ///< best validation lateral RMSE, m
  bool stopped = false;    ///< by a signal, before the budget
};

struct TrainOptions {
  std::string config, out;
  bool resume = false;
  std::string plant;  ///< "" = the config's `plant`, else each scenario's ego.plant
  long long steps = 0;  ///< > 0: overrides the config's `steps`
  int egos = 0;         ///< > 0: overrides the config's `egos`
  bool overlap = false; ///< true: overrides the config's `overlap`
  /// How the rollouts drive SUMO: "" or "libsumo" (alone: in-process, under a supervisor that restarts the
  /// process SUMO died in; under mpirun: a rank > 0's in a worker child of the rank) or "traci" (SUMO as a
  /// server process, whose death is a failed call the process survives). Under mpirun rank 0's own SUMO
  /// is always TraCI's.
  std::string backend;
  bool quiet = false;   ///< no progress bar and no summary line
  TrainStats* stats = nullptr;  ///< filled when the training ends (rank 0)
};

int RunTrain(const TrainOptions& options);

/// Loads and validates a training config and the scenarios it names, without training.
/// @throws InputError naming the file and key.
void CheckTrainConfig(const std::string& path);

}  // namespace ft
