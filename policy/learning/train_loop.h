#pragma once
// Driving a learner through an Environment: the off-policy loop (act, step, observe) and evaluation.

#include <cstdint>

#include "policy/learning/ddpg.h"
#include "policy/learning/environment.h"

namespace ft {

struct LoopStats {
  long long steps = 0;
  int episodes = 0;
  double last_return = 0.0;
};

/// Runs `steps` environment steps with exploration, episode k seeded by `seed + k`. Continues from
/// the agent's own step count, so a resumed agent picks up the same episode sequence.
LoopStats TrainOffPolicy(Ddpg& agent, Environment& env, long long steps, std::uint64_t seed);

/// Mean return of `episodes` deterministic episodes seeded seed, seed + 1, ...
double Evaluate(Ddpg& agent, Environment& env, int episodes, std::uint64_t seed);

}  // namespace ft
