#pragma once
// The small parts the learners are built from: a seeded random source with compiler-independent
// distributions, a preallocated ring replay buffer, exploration noise, and a running observation normaliser.

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <string>

namespace ft {

/// mt19937_64 with our own uniform and normal: std's distributions differ between standard libraries,
/// which would break bit-for-bit reproducibility across compilers.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}
  double Uniform() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double Normal();  ///< Box-Muller
  std::uint64_t Below(std::uint64_t n) { return engine_() % n; }
  std::mt19937_64& engine() { return engine_; }
  std::string State() const;          ///< for checkpoints
  void SetState(const std::string& state);  ///< @throws InputError on a malformed state

 private:
  std::mt19937_64 engine_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

/// Transitions in preallocated column-major storage; the oldest is overwritten once full.
class ReplayBuffer {
 public:
  ReplayBuffer() = default;
  ReplayBuffer(int capacity, int obs_dim, int act_dim);
  void Add(const Eigen::VectorXd& obs, const Eigen::VectorXf& action, double reward, const Eigen::VectorXd& next_obs,
           bool terminated);
  int size() const { return size_; }
  int capacity() const { return capacity_; }
  long long added() const { return added_; }
  int head() const { return head_; }

  Eigen::MatrixXd obs, next_obs;  ///< obs_dim x capacity (raw: normalised when sampled)
  Eigen::MatrixXf action;         ///< act_dim x capacity
  Eigen::VectorXf reward, done;   ///< capacity; done = 1 at termination (not truncation)

 private:
  friend class Ddpg;  // restores the ring's position from a checkpoint
  int capacity_ = 0, size_ = 0, head_ = 0;
  long long added_ = 0;
};

/// Gaussian or Ornstein-Uhlenbeck noise on actions in [-1, 1].
class ActionNoise {
 public:
  enum class Kind { kGaussian, kOu, kNone };
  ActionNoise() = default;
  ActionNoise(Kind kind, int dim, double sigma, double theta);
  void Reset() { x_.setZero(); }
  Eigen::VectorXf Sample(Rng& rng);
  Eigen::VectorXf& state() { return x_; }

 private:
  Kind kind_ = Kind::kNone;
  double sigma_ = 0.0, theta_ = 0.0;
  Eigen::VectorXf x_;
};

/// Running mean and variance (Welford, in double), applied when sampling so stored transitions stay raw.
class Normalizer {
 public:
  Normalizer() = default;
  explicit Normalizer(int dim) : mean_(Eigen::VectorXd::Zero(dim)), m2_(Eigen::VectorXd::Zero(dim)) {}
  void Update(const Eigen::VectorXd& x);
  /// (x - mean) / std, clipped to +-5; std is at least 1e-2 (and 1 before two samples).
  void Apply(const Eigen::VectorXd& x, float* out) const;
  /// The standard deviations Apply divides by, once for many Apply(x, sd, out) calls (a batch).
  void Scales(Eigen::VectorXd* sd) const;
  void Apply(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& sd, float* out) const;
  Eigen::VectorXd& mean() { return mean_; }
  Eigen::VectorXd& m2() { return m2_; }
  long long& count() { return count_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& m2() const { return m2_; }
  long long count() const { return count_; }

 private:
  double Sd(Eigen::Index i) const;
  Eigen::VectorXd mean_, m2_;
  long long count_ = 0;
};

}  // namespace ft
