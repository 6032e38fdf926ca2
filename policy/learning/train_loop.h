#pragma once
// Driving a learner through an Environment: the off-policy loop (act, step, observe) and evaluation.

#include <cstdint>
#include <vector>

#include "policy/learning/ddpg.h"
#include "policy/learning/environment.h"

namespace ft {

struct LoopStats {
  long long steps = 0;
  int episodes = 0;
  double last_return = 0.0;
};

/// Runs `steps` environment steps with exploration; an episode that starts after k steps of the agent's
/// is seeded by `seed + k`, so a resumed agent picks up the same episode sequence. With a cursor the
/// episode in progress goes on from the last call (nullptr: every call starts a fresh one).
LoopStats TrainOffPolicy(Ddpg& agent, Environment& env, long long steps, std::uint64_t seed,
                         EpisodeCursor* cursor = nullptr);

/// The VectorEnvironment counterpart of EpisodeCursor: the simulation in progress, what each slot acts on
/// next, its episode's return and its own exploration noise.
struct VecCursor {
  bool running = false;
  std::vector<bool> acting;
  std::vector<Eigen::VectorXd> obs;
  std::vector<double> ret;
  std::vector<ActionNoise> noise;
  void Cut() { running = false; }
};

/// TrainOffPolicy over several egos at once: every slot that acts explores with its own noise, and each
/// step's transitions are observed (and learnt from) in slot order. A fresh simulation, seeded `seed` +
/// the agent's step count, starts when the cursor is not running or the environment expired (which
/// truncates the episodes in progress). At least `steps` transitions: a step's are all taken, so up to
/// size() - 1 more.
LoopStats TrainOffPolicyVec(Ddpg& agent, VectorEnvironment& env, long long steps, std::uint64_t seed, VecCursor* cursor);

/// TrainOffPolicy and TrainOffPolicyVec with the learning on a second thread: `behaviour` (an agent of the
/// same architecture; its replay is not used) collects the next 32 transitions with `agent`'s policy as it
/// was before the 32 (or so: whole steps) collected last, which `agent` learns meanwhile. Steps and episodes
/// are seeded as in the in-turn loops, the exploration noise from a stream numbered by the agent's steps,
/// and the call returns with every transition learnt: the same seed gives the same training, and a resume
/// at a call's end continues it exactly, but it is not the in-turn loop's training.
LoopStats TrainOffPolicyOverlapped(Ddpg& agent, Ddpg& behaviour, Environment& env, long long steps, std::uint64_t seed,
                                   EpisodeCursor* cursor);
LoopStats TrainOffPolicyVecOverlapped(Ddpg& agent, Ddpg& behaviour, VectorEnvironment& env, long long steps,
                                      std::uint64_t seed, VecCursor* cursor);

/// Parallel rollouts: like TrainOffPolicy, but the agent only acts (with noise) and each transition is
/// appended to `packed` as obs | action | reward | next_obs | terminated. Episode k of the call (k counted
/// in steps from its start, as TrainOffPolicy counts) is seeded by `seed + k`.
LoopStats CollectOffPolicy(Ddpg& agent, Environment& env, long long steps, std::uint64_t seed,
                           std::vector<double>* packed, EpisodeCursor* cursor = nullptr);
/// CollectOffPolicy over several egos (a rollout rank's TrainOffPolicyVec); a fresh simulation is seeded
/// `seed` + the transitions collected in this call so far.
LoopStats CollectOffPolicyVec(Ddpg& agent, VectorEnvironment& env, long long steps, std::uint64_t seed,
                              std::vector<double>* packed, VecCursor* cursor);
/// Numbers per packed transition.
int PackedTransitionSize(int obs_dim, int act_dim);
/// Feeds packed transitions to the learner in order (each Observe may run an update).
/// @throws RuntimeFailure when the size is not a whole number of transitions.
void ObservePacked(Ddpg& agent, const std::vector<double>& packed, int obs_dim, int act_dim);

/// Mean return of `episodes` deterministic episodes seeded seed, seed + 1, ...
double Evaluate(Ddpg& agent, Environment& env, int episodes, std::uint64_t seed);

}  // namespace ft
