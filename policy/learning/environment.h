#pragma once
// The one interface the learners train against. Actions are in [-1, 1]^act_dim; the environment scales
// them. `terminated` stops the Bellman target; `truncated` (a time limit) does not, and `obs` is then the
// real last observation, from which the target bootstraps.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace ft {

struct EnvStep {
  Eigen::VectorXd obs;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
};

class Environment {
 public:
  virtual ~Environment() = default;
  virtual int obs_dim() const = 0;
  virtual int act_dim() const = 0;
  virtual Eigen::VectorXd Reset(std::uint64_t seed) = 0;
  virtual EnvStep Step(const Eigen::VectorXf& action) = 0;
};

/// One slot of a VectorEnvironment after a reset or step.
struct VecSlot {
  bool acts = false;  ///< `obs` is what its next action acts on (false: between episodes, its action is ignored)
  Eigen::VectorXd obs;
  bool stepped = false;  ///< it acted in the last step: `step` is the outcome (step.obs the next observation)
  EnvStep step;
};

/// Several episodes stepped together: egos sharing one simulation. A slot whose episode ended
/// (terminated or truncated) waits before its next episode starts (`acts` false meanwhile), as a car
/// waits for room to enter. `expired()` says the simulation has run its course: Reset before stepping on.
class VectorEnvironment {
 public:
  virtual ~VectorEnvironment() = default;
  virtual int size() const = 0;
  virtual int obs_dim() const = 0;
  virtual int act_dim() const = 0;
  virtual const std::vector<VecSlot>& Reset(std::uint64_t seed) = 0;
  /// `actions[i]` is read for the slots that act.
  virtual const std::vector<VecSlot>& Step(const std::vector<Eigen::VectorXf>& actions) = 0;
  virtual bool expired() const = 0;
};

/// The episode a training loop is in the middle of, carried from one call to the next so that episodes
/// are not cut at every round. Cut() makes the next call start a fresh one; the training cuts only where
/// its schedule says (checkpoints, evaluations), so a resume from a checkpoint repeats the same episodes.
struct EpisodeCursor {
  bool running = false;
  Eigen::VectorXd obs;  ///< the observation the next step acts on
  double ret = 0.0;     ///< the episode's return so far

  /// Starts a fresh episode seeded `seed` unless one is running; true when it started one.
  bool Begin(Environment& env, std::uint64_t seed) {
    if (running) return false;
    obs = env.Reset(seed);
    ret = 0.0;
    running = true;
    return true;
  }
  /// Takes a step's outcome; when it ended the episode, sets *episode_return, cuts, and returns true.
  bool Advance(const EnvStep& step, double* episode_return) {
    ret += step.reward;
    obs = step.obs;
    if (!step.terminated && !step.truncated) return false;
    *episode_return = ret;
    Cut();
    return true;
  }
  void Cut() {
    running = false;
    ret = 0.0;
  }
};

/// A synthetic lane-keeping task without SUMO: a point mass at lateral offset y with lateral speed v,
/// steered by a lateral acceleration a = 2 u (u in [-1, 1]), dt = 0.1 s, started at |y| <= 1 m. Reward
/// -|y| - 0.1 |v| - 0.05 u^2 per step; leaving |y| > 3 m terminates with -10; 100 steps truncate.
class PointMassLane : public Environment {
 public:
  int obs_dim() const override { return 2; }
  int act_dim() const override { return 1; }
  Eigen::VectorXd Reset(std::uint64_t seed) override;
  EnvStep Step(const Eigen::VectorXf& action) override;

 private:
  double y_ = 0.0, v_ = 0.0;
  int t_ = 0;
};

}  // namespace ft
