#pragma once
// Parallel rollouts, one round at a time: rank 0 broadcasts the round's size and the behaviour policy,
// every rank explores its share with its own SUMO, rank 0 learns from its own share as it goes and then
// from each other rank's transitions in rank order. A fixed schedule: the same seed and number of ranks
// give the same training, and rounds end on checkpoint boundaries so --resume continues exactly.
// Also what every part of a training shares: its SUMO abort ledger and its stop flag.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "common/errors.h"
#include "plugin/parallel/mpi_world.h"
#include "plugin/sumo/session.h"
#include "plugin/training/config.h"
#include "plugin/training/sumo_aborts.h"
#include "plugin/training/train.h"
#include "policy/learning/ddpg.h"

namespace ft {

constexpr long long kStepsPerRankRound = 1000;
// More SUMO aborts than this in one training mean something other than SUMO's bad luck on a few episodes.
constexpr int kMaxAborts = 100;

/// The seeds SUMO died in (this process's copy; see sumo_aborts.h).
SumoAbortLedger& TrainingAborts();
/// The seed filter of every environment of a training: TrainingAborts().Admit.
std::uint64_t AdmitSeed(std::uint64_t seed);
/// SIGINT/SIGTERM set the stop flag instead of ending the process: the learner saves and stops.
void StopOnSignals();
bool StopRequested();

// An agent that only acts (a rollout rank's, or the overlapped loop's behaviour): no replay worth the memory.
DdpgConfig ActingConfig(DdpgConfig c);

// Where SUMO is a TraCI server (rank 0 under mpirun, or `--backend traci`), SUMO dying (an assertion, a
// crash) fails a call instead of ending the process. When `failure` is that: records the episode SUMO died in (the ledger
// replaces it from now on), says so, leaves `session` ready to start a new SUMO and returns true.
bool AbsorbSumoAbort(Session& session, const MpiWorld& world, const RuntimeFailure& failure);

// `work()` again until no SUMO dies in it, `retry()` before each new try: the same inputs and the same
// replaced episodes give the same result, so the training stays deterministic.
template <class Work, class Retry>
auto SurvivingSumo(Session& session, const MpiWorld& world, Work work, Retry retry) {
  for (;;) {
    try {
      return work();
    } catch (const RuntimeFailure& e) {
      if (!AbsorbSumoAbort(session, world, e)) throw;
      retry();
    }
  }
}

/// Rank 0's side of a round: takes the abort count off a rank's reply.
long long TakeAborts(std::vector<double>* reply, int rank);
/// Rank 0 opens a round: its size, where training stands, whether the episodes in progress end, and the
/// behaviour state to act with.
void StartRound(const MpiWorld& world, long long steps, long long steps_done, bool cut, const Eigen::VectorXd& behaviour);
// The backend rank 0 (or the only process) drives its SUMO with: under mpirun always TraCI, so that rank 0,
// which holds the training, survives its SUMO dying (it drives only the validation, and PPO's share).
Backend LearnerBackend(const TrainOptions& o, const MpiWorld& world);
/// A rank > 0: acts with the broadcast policy and sends what it drove until rank 0 says stop.
void RunRolloutRank(const MpiWorld& world, const TrainConfig& cfg, const TrainOptions& o);

}  // namespace ft
