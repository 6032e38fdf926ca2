#include "policy/learning/train_loop.h"

namespace ft {

LoopStats TrainOffPolicy(Ddpg& agent, Environment& env, long long steps, std::uint64_t seed) {
  LoopStats stats;
  // The episode in progress is not part of the agent's state: every call starts a fresh one, numbered
  // by the agent's step count so a resume from a checkpoint taken here repeats the same sequence.
  std::uint64_t episode = static_cast<std::uint64_t>(agent.steps());
  Eigen::VectorXd obs = env.Reset(seed + episode);
  agent.ResetNoise();
  double ret = 0.0;
  for (long long k = 0; k < steps; ++k) {
    const Eigen::VectorXf a = agent.Act(obs, true);
    const EnvStep s = env.Step(a);
    agent.Observe(obs, a, s.reward, s.obs, s.terminated);
    ret += s.reward;
    ++stats.steps;
    obs = s.obs;
    if (s.terminated || s.truncated) {
      ++stats.episodes;
      stats.last_return = ret;
      ret = 0.0;
      episode = static_cast<std::uint64_t>(agent.steps());
      obs = env.Reset(seed + episode);
      agent.ResetNoise();
    }
  }
  return stats;
}

double Evaluate(Ddpg& agent, Environment& env, int episodes, std::uint64_t seed) {
  double total = 0.0;
  for (int e = 0; e < episodes; ++e) {
    Eigen::VectorXd obs = env.Reset(seed + static_cast<std::uint64_t>(e));
    for (;;) {
      const EnvStep s = env.Step(agent.Act(obs, false));
      total += s.reward;
      obs = s.obs;
      if (s.terminated || s.truncated) break;
    }
  }
  return total / episodes;
}

}  // namespace ft
