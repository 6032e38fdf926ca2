#pragma once
// PPO (Schulman et al. 2017): clipped surrogate objective, GAE(lambda), a Gaussian policy whose mean is
// an MLP and whose log standard deviation is a learned vector, a separate value network, minibatch
// epochs over each rollout. Truncated episodes bootstrap from the value of their real last observation;
// terminated ones do not. Observations are normalised with running statistics.

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "policy/learning/components.h"
#include "policy/learning/environment.h"
#include "policy/learning/mlp.h"
#include "policy/learning/optim.h"

namespace ft {

struct PpoConfig {
  std::vector<int> hidden = {64, 64};
  std::string activation = "tanh";  ///< hidden layers: relu, tanh or linear
  int rollout = 2048;   ///< environment steps per update
  int epochs = 10;
  int minibatch = 64;
  double gamma = 0.99, lambda = 0.95;
  double clip = 0.2;
  double lr = 3e-4;
  double vf_coef = 0.5, ent_coef = 0.0;
  double max_grad_norm = 0.5;
  double init_log_std = -0.5;
  std::uint64_t seed = 1;
  /// @throws InputError "<key>: expected ..., got ..." for the first bad value.
  void Validate() const;
};

/// The clipped surrogate loss of one minibatch (mean over columns) and its gradients with respect to the
/// policy mean and log standard deviation. Exposed for its finite-difference test.
template <class Scalar>
Scalar PpoPolicyLoss(const Eigen::Matrix<Scalar, -1, -1>& mean, const Eigen::Matrix<Scalar, -1, 1>& log_std,
                     const Eigen::Matrix<Scalar, -1, -1>& action, const Eigen::Matrix<Scalar, -1, 1>& logp_old,
                     const Eigen::Matrix<Scalar, -1, 1>& advantage, Scalar clip, Scalar ent_coef,
                     Eigen::Matrix<Scalar, -1, -1>* d_mean, Eigen::Matrix<Scalar, -1, 1>* d_log_std);

/// Generalised advantage estimates. values[t] is the value of the observation at step t, next_values[t]
/// that of the observation after it (the real last one when truncated; ignored when terminated).
/// `terminated[t]` stops the bootstrap; `ended[t]` (terminated, truncated or the rollout's last step)
/// stops the accumulation across episodes.
void Gae(const std::vector<double>& rewards, const std::vector<double>& values, const std::vector<double>& next_values,
         const std::vector<bool>& terminated, const std::vector<bool>& ended, double gamma, double lambda,
         std::vector<double>* advantages);

/// One rank's share of a PPO iteration: its steps with what the update needs of each.
struct PpoRollout {
  bool own = false;  ///< collected by the learner itself (its step count saw it already)
  std::vector<Eigen::VectorXd> obs;
  Eigen::MatrixXf act;
  Eigen::VectorXf logp;
  std::vector<double> rewards, values, next_values;
  std::vector<bool> terminated, ended;  ///< ended is true at the share's last step
  double returns = 0.0;  ///< sum of the returns of the episodes that ended in it
  int finished = 0;
};

/// A share as numbers for sending between ranks, and back.
std::vector<double> PackRollout(const PpoRollout& rollout);
/// @throws RuntimeFailure when the numbers do not make whole steps of these sizes.
PpoRollout UnpackRollout(const std::vector<double>& packed, int obs_dim, int act_dim);

class Ppo {
 public:
  Ppo(int obs_dim, int act_dim, const PpoConfig& config);

  /// Collects one rollout from `env` and updates; returns the mean return of the episodes that ended in
  /// it (NaN if none). Fresh episodes are seeded by the episode count; the one in progress at the
  /// rollout's end is bootstrapped from its value there and, with a cursor, goes on in the next rollout
  /// (without, each rollout starts a fresh one).
  double Iterate(Environment& env, std::uint64_t seed, EpisodeCursor* cursor = nullptr);
  /// Parallel rollouts: `T` steps with the current policy, episodes seeded seed + *episodes (counted
  /// up; nullptr = the learner's own count, as Iterate uses). The observation normaliser stays as it is
  /// (Learn updates it after the update), so the log-probabilities and values collected here and the
  /// minibatches Learn builds see the same normalised inputs.
  PpoRollout Collect(Environment& env, std::uint64_t seed, int T, std::uint64_t* episodes = nullptr,
                     EpisodeCursor* cursor = nullptr);
  /// The update on the shares in order (the learner's own first), then the normaliser learns of their
  /// observations; returns their mean episode return.
  double Learn(const std::vector<PpoRollout>& parts);
  /// What a rank that only collects needs (policy, value, log-std, normaliser) as one vector.
  Eigen::VectorXd BehaviourState() const;
  /// @throws RuntimeFailure when the vector does not fit this agent's architecture.
  void SetBehaviourState(const Eigen::VectorXd& state);
  void Reseed(std::uint64_t seed);
  std::uint64_t episodes() const { return episodes_; }
  /// The mean action (deterministic policy), clipped to [-1, 1].
  Eigen::VectorXf Act(const Eigen::VectorXd& obs);

  static std::unique_ptr<Ppo> FromCheckpoint(const std::filesystem::path& path, int obs_dim, int act_dim);
  void Save(const std::filesystem::path& path) const;
  void Load(const std::filesystem::path& path);

  long long steps() const { return steps_; }
  const Mlp<float>& policy() const { return pi_; }
  const Eigen::VectorXf& log_std() const { return log_std_; }

 private:
  void LoadFrom(const std::filesystem::path& path);
  float Value(const Eigen::VectorXd& obs);

  int obs_dim_, act_dim_;
  PpoConfig config_;
  Rng rng_;
  Mlp<float> pi_, vf_;
  Eigen::VectorXf log_std_;
  Optimizer pi_opt_, vf_opt_, std_opt_;
  Normalizer norm_;
  long long steps_ = 0, iterations_ = 0;
  std::uint64_t episodes_ = 0;
};

}  // namespace ft
