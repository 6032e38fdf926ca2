#include "policy/learning/components.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "common/math.h"

namespace ft {

double Rng::Normal() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  double u1 = Uniform();
  while (u1 <= 0.0) u1 = Uniform();
  const double u2 = Uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * kPi * u2);
  have_spare_ = true;
  return r * std::cos(2.0 * kPi * u2);
}

std::string Rng::State() const {
  std::ostringstream out;
  out << engine_ << ' ' << (have_spare_ ? 1 : 0) << ' ';
  out.precision(17);
  out << spare_;
  return out.str();
}

void Rng::SetState(const std::string& state) {
  std::istringstream in(state);
  int spare = 0;
  in >> engine_ >> spare >> spare_;
  if (in.fail()) throw InputError("random generator state is malformed");
  have_spare_ = spare != 0;
}

// Zeroed, not just allocated: unfilled slots go into checkpoints, which must be the same bytes every time.
ReplayBuffer::ReplayBuffer(int capacity, int obs_dim, int act_dim)
    : obs(Eigen::MatrixXd::Zero(obs_dim, capacity)), next_obs(Eigen::MatrixXd::Zero(obs_dim, capacity)),
      action(Eigen::MatrixXf::Zero(act_dim, capacity)), reward(Eigen::VectorXf::Zero(capacity)),
      done(Eigen::VectorXf::Zero(capacity)), capacity_(capacity) {}

void ReplayBuffer::Add(const Eigen::VectorXd& o, const Eigen::VectorXf& a, double r, const Eigen::VectorXd& next,
                       bool terminated) {
  obs.col(head_) = o;
  action.col(head_) = a;
  reward(head_) = static_cast<float>(r);
  next_obs.col(head_) = next;
  done(head_) = terminated ? 1.0f : 0.0f;
  head_ = (head_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++added_;
}

ActionNoise::ActionNoise(Kind kind, int dim, double sigma, double theta)
    : kind_(kind), sigma_(sigma), theta_(theta), x_(Eigen::VectorXf::Zero(dim)) {}

Eigen::VectorXf ActionNoise::Sample(Rng& rng) {
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    const double n = rng.Normal();
    switch (kind_) {
      case Kind::kGaussian: x_(i) = static_cast<float>(sigma_ * n); break;
      case Kind::kOu: x_(i) += static_cast<float>(-theta_ * x_(i) + sigma_ * n); break;
      case Kind::kNone: x_(i) = 0.0f; break;
    }
  }
  return x_;
}

void Normalizer::Update(const Eigen::VectorXd& x) {
  ++count_;
  const Eigen::VectorXd delta = x - mean_;
  mean_ += delta / static_cast<double>(count_);
  m2_ += delta.cwiseProduct(x - mean_);
}

double Normalizer::Sd(Eigen::Index i) const {
  return count_ > 1 ? std::max(1e-2, std::sqrt(m2_(i) / static_cast<double>(count_ - 1))) : 1.0;
}

void Normalizer::Scales(Eigen::VectorXd* sd) const {
  sd->resize(mean_.size());
  for (Eigen::Index i = 0; i < mean_.size(); ++i) (*sd)(i) = Sd(i);
}

void Normalizer::Apply(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& sd, float* out) const {
  for (Eigen::Index i = 0; i < x.size(); ++i) out[i] = static_cast<float>(std::clamp((x(i) - mean_(i)) / sd(i), -5.0, 5.0));
}

void Normalizer::Apply(const Eigen::VectorXd& x, float* out) const {
  for (Eigen::Index i = 0; i < x.size(); ++i) out[i] = static_cast<float>(std::clamp((x(i) - mean_(i)) / Sd(i), -5.0, 5.0));
}

}  // namespace ft
