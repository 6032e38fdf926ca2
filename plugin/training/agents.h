#pragma once
// The one interface a training drives DDPG, TD3 and PPO through, so the learner and the rollout ranks
// have no per-algorithm branches: act, learn a round of experience (the algorithm's own way of
// collecting it: PPO one rollout per round, the off-policy algorithms a share per rank, pipelined under
// mpirun), save and load. What differs between the algorithms lives in agents.cpp.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "plugin/parallel/mpi_world.h"
#include "plugin/scenario/sumo_env.h"
#include "plugin/sumo/session.h"
#include "plugin/training/config.h"
#include "policy/learned/observation.h"

namespace ft {

/// What a round works with: the learner's rank, SUMO and environment, and where it reports.
struct RoundContext {
  const MpiWorld& world;
  Session& session;
  SumoEnvironment& env;       ///< the learner's own one-ego environment
  std::uint64_t seed;         ///< the training's
  long long* rank_aborts;     ///< the other ranks' SUMO aborts, added as their replies arrive
  double* last_return;        ///< the return of the last episode that ended (for the log)
};

/// Sizes the round the other ranks collect while this one is learnt (0: none; the training cuts or
/// stops there), given the steps there will be after it.
using NextRound = std::function<long long(long long steps_after)>;

class TrainingAgent {
 public:
  virtual ~TrainingAgent() = default;
  virtual long long steps() const = 0;
  /// The policy's action without exploration (the validation).
  virtual Eigen::VectorXf Act(const Eigen::VectorXd& obs) = 0;
  /// One round: `chunk` steps of experience (this rank's and the others') learnt from.
  virtual void Round(const RoundContext& rc, long long chunk, const NextRound& next) = 0;
  /// Learns the round in flight, if any (before a save, or when stopping early).
  virtual void Drain(const RoundContext& rc) = 0;
  /// Ends the episodes in progress: here now, on the other ranks at the next round.
  virtual void CutEpisodes() = 0;
  /// The whole training state (checkpoint.ckpt).
  virtual void Save(const std::filesystem::path& checkpoint) const = 0;
  /// What `run --policy` loads (best.ckpt): PPO's checkpoint, DDPG's actor and normaliser.
  virtual void SavePolicy(const std::filesystem::path& file) const = 0;
  virtual void Load(const std::filesystem::path& checkpoint) = 0;
};

/// A rank > 0's side: its share of a round of `total` steps, acted with the broadcast `behaviour` from
/// the episode in progress (a fresh one when `cut`), packed for rank 0.
class CollectingAgent {
 public:
  virtual ~CollectingAgent() = default;
  virtual std::vector<double> Collect(std::uint64_t seed, long long total, bool cut,
                                      const std::vector<double>& behaviour) = 0;
};

/// Rank 0's (or the only process's) agent for cfg.algorithm; `env` is the learner's environment.
std::unique_ptr<TrainingAgent> MakeTrainingAgent(const TrainConfig& cfg, Session& session, const SumoEnvironment& env,
                                                 ObservationKind kind, const MpiWorld& world);
/// A rank > 0's agent, with its environment in `session`.
std::unique_ptr<CollectingAgent> MakeCollectingAgent(const TrainConfig& cfg, Session& session, ObservationKind kind,
                                                     int rank, int ranks);

}  // namespace ft
