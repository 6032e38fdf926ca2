#pragma once
// Rank 0 of a training (or its only process): the agent, its environment and its output folder
// (checkpoint.ckpt, best.ckpt, state.json, log.csv), one round of collection and learning at a time.

#include "plugin/parallel/mpi_world.h"
#include "plugin/training/config.h"
#include "plugin/training/train.h"

namespace ft {

/// Trains until the budget or a stop signal; saves the checkpoint on the way and at the end.
/// @throws RuntimeFailure (after saving what was learnt) when SUMO fails in a way it cannot survive.
int RunLearner(const TrainOptions& o, const TrainConfig& cfg, const MpiWorld& world);

}  // namespace ft
