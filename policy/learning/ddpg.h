#pragma once
// DDPG (Lillicrap et al. 2015) with the TD3 switches (Fujimoto et al. 2018): twin critics with the
// clipped double-Q target, delayed actor updates, target policy smoothing. Actions are tanh-bounded in
// [-1, 1]; exploration noise is added there and clipped. Observations are normalised with running
// statistics when sampled, so stored transitions stay raw. The Bellman target stops at termination and
// bootstraps through truncation. The actor's step uses only dQ/da from the critic.

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "policy/learning/components.h"
#include "policy/learning/mlp.h"
#include "policy/learning/optim.h"

namespace ft {

/// Every hyper-parameter, with the defaults documented in docs/training.md. Validate() names a bad one.
struct DdpgConfig {
  std::vector<int> hidden = {64, 64};
  std::string activation = "relu";  ///< hidden layers: relu, tanh or linear
  double actor_lr = 1e-3, critic_lr = 1e-3;
  std::string optimizer = "adam";  ///< "adam" or "sgd" (the paper's; with momentum)
  double momentum = 0.9;
  double critic_l2 = 0.0;
  double clip_norm = 0.0;          ///< gradient-norm clipping, 0 = off
  double gamma = 0.99, tau = 0.005;
  int batch = 128;
  int buffer = 200000;
  int learning_starts = 1000;
  int train_every = 1;  ///< one gradient update per this many transitions (Stable-Baselines3's train_freq)
  std::string noise = "gaussian";  ///< "gaussian", "ou" or "none"
  double noise_sigma = 0.1, ou_theta = 0.15;
  double reward_scale = 1.0;
  bool twin_critics = false;  ///< TD3
  int policy_delay = 1;       ///< TD3: 2
  double target_noise = 0.0, target_noise_clip = 0.5;  ///< TD3: 0.2, 0.5
  /// A mirror-symmetric actor: signs per observation value and per action (+-1; empty = off). The actor
  /// then acts (f(x) + m_a f(m_o x)) / 2, so the mirror image of a state gets the mirror image of the
  /// action, exactly (on a straight, centred, a zero residual: no learnt bias to drive offset).
  std::vector<float> mirror_obs, mirror_act;
  /// What the actions are a residual on (action_map.h; "" the feed-forward): only stored, with the policy,
  /// so that a policy is not driven on another base than it learnt on.
  std::string base;
  double residual_range = 0.0;  ///< rad for an action of 1 on that base (0: its default); stored with it
  std::uint64_t seed = 1;

  static DdpgConfig Td3();
  /// @throws InputError "<key>: expected ..., got ..." for the first bad value.
  void Validate() const;
};

class Ddpg {
 public:
  Ddpg(int obs_dim, int act_dim, const DdpgConfig& config);

  /// The action for one observation; with exploration noise when `explore`.
  Eigen::VectorXf Act(const Eigen::VectorXd& obs, bool explore);
  /// The action with exploration from `noise` (one per ego when several explore at once; MakeNoise()).
  Eigen::VectorXf Act(const Eigen::VectorXd& obs, ActionNoise& noise);
  ActionNoise MakeNoise() const;
  /// Stores a transition, updates the normaliser, and once learning has started runs an update every
  /// `train_every` transitions.
  void Observe(const Eigen::VectorXd& obs, const Eigen::VectorXf& action, double reward,
               const Eigen::VectorXd& next_obs, bool terminated);
  /// One gradient update on a sampled batch (critic, then actor and targets when due).
  void Update();
  void ResetNoise() { noise_.Reset(); }

  /// Parallel rollouts: what acting needs (actor weights, then the normaliser's mean, m2 and count) as
  /// one vector for the learner to broadcast, and its inverse for the ranks that only act.
  Eigen::VectorXd BehaviourState() const;
  /// @throws RuntimeFailure when the vector does not fit this agent's architecture.
  void SetBehaviourState(const Eigen::VectorXd& state);
  /// Restarts the exploration noise's random stream (each rollout rank draws its own).
  void ReseedNoise(std::uint64_t seed);

  /// Loads a checkpoint into an agent built to its own architecture (for driving with a trained policy).
  /// `algorithm` "ddpg" or "td3": the file must hold that one ("" takes either). A "ddpg-policy" file may
  /// also be a TD3 one: TD3 policies were tagged so before "td3-policy" existed.
  static std::unique_ptr<Ddpg> FromCheckpoint(const std::filesystem::path& path, int obs_dim, int act_dim,
                                              const std::string& algorithm = "");

  void Save(const std::filesystem::path& path) const;
  /// The deployable part only: algorithm "ddpg-policy" or "td3-policy", the actor and the normaliser (no replay).
  void SavePolicy(const std::filesystem::path& path) const;
  /// @throws InputError for a file that is not a matching checkpoint.
  void Load(const std::filesystem::path& path);

  long long updates() const { return updates_; }
  long long steps() const { return steps_; }
  const std::string& base() const { return config_.base; }
  const DdpgConfig& config() const { return config_; }
  const Mlp<float>& actor() const { return actor_; }
  const Mlp<float>& critic() const { return critic1_; }
  const ReplayBuffer& replay() const { return replay_; }
  /// θ' = τ θ + (1 - τ) θ' (exposed for its arithmetic test).
  static void SoftUpdate(const Eigen::VectorXf& source, Eigen::VectorXf& target, double tau);

 private:
  void CriticStep(Mlp<float>& critic, Optimizer& opt, const Eigen::MatrixXf& target_q);
  /// `adopt`: take the file's mirror signs (a policy being loaded) instead of checking them against ours.
  void LoadFrom(const std::filesystem::path& path, bool adopt = false);
  bool mirrored() const { return !config_.mirror_obs.empty(); }
  /// The actor's action for normalised observations `x` (their mirror images `xm` when mirrored).
  const Eigen::MatrixXf& ActorForward(Mlp<float>& net, const Eigen::MatrixXf& x, const Eigen::MatrixXf& xm);
  /// dL/d(net's output) for the last ActorForward, from dL/d(action).
  const Eigen::MatrixXf& ActorOutputGrad(const Eigen::MatrixXf& da);
  /// Normalised observation of `obs` into out, and of its mirror image into out_m when mirrored.
  void Normalise(const Eigen::Ref<const Eigen::VectorXd>& obs, const Eigen::VectorXd& sd, float* out, float* out_m);

  int obs_dim_, act_dim_;
  DdpgConfig config_;
  Rng rng_;
  Mlp<float> actor_, actor_target_, critic1_, critic1_target_, critic2_, critic2_target_;
  Optimizer actor_opt_, critic1_opt_, critic2_opt_;
  ReplayBuffer replay_;
  ActionNoise noise_;
  Normalizer norm_;
  long long updates_ = 0, steps_ = 0;
  // Preallocated batch workspaces.
  Eigen::MatrixXf obs_b_, next_b_, act_b_, sa_, target_q_, dq_, grad_scratch_;
  Eigen::VectorXf reward_b_, done_b_, grad_actor_, grad_critic_;
  Eigen::MatrixXf act_in_;
  Eigen::MatrixXf obs_m_, next_m_, stacked_, mirrored_a_, da_out_;  ///< the mirror's workspaces
  Eigen::VectorXd mirror_raw_;
  Eigen::VectorXd sd_;  ///< the normaliser's scales for the batch being drawn
  std::vector<int> batch_idx_;  ///< the replay columns of the batch being drawn
};

}  // namespace ft
