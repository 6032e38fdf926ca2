#include "policy/learning/ddpg.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace ft {
namespace {

std::vector<int> Sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> s{in};
  s.insert(s.end(), hidden.begin(), hidden.end());
  s.push_back(out);
  return s;
}

std::vector<Activation> Acts(size_t hidden, const std::string& name, Activation last) {
  std::vector<Activation> a(hidden, ParseActivation(name));
  a.push_back(last);
  return a;
}

ActionNoise::Kind NoiseKind(const std::string& n) {
  return n == "ou" ? ActionNoise::Kind::kOu : n == "none" ? ActionNoise::Kind::kNone : ActionNoise::Kind::kGaussian;
}

}  // namespace

DdpgConfig DdpgConfig::Td3() {
  DdpgConfig c;
  c.twin_critics = true;
  c.policy_delay = 2;
  c.target_noise = 0.2;
  c.target_noise_clip = 0.5;
  return c;
}

void DdpgConfig::Validate() const {
  if (hidden.empty()) throw InputError("hidden: expected at least one hidden layer");
  for (int h : hidden) CheckKey(h >= 1 && h <= 4096, "hidden", "layer widths in [1, 4096]", h);
  CheckKey(actor_lr > 0 && actor_lr < 1, "actor_lr", "a number in (0, 1)", actor_lr);
  CheckKey(critic_lr > 0 && critic_lr < 1, "critic_lr", "a number in (0, 1)", critic_lr);
  ParseActivation(activation);
  if (optimizer != "adam" && optimizer != "sgd") throw InputError("optimizer: expected adam or sgd, got '" + optimizer + "'");
  CheckKey(momentum >= 0 && momentum < 1, "momentum", "a number in [0, 1)", momentum);
  CheckKey(critic_l2 >= 0, "critic_l2", "a number >= 0", critic_l2);
  CheckKey(clip_norm >= 0, "clip_norm", "a number >= 0", clip_norm);
  CheckKey(gamma >= 0 && gamma < 1, "gamma", "a number in [0, 1)", gamma);
  CheckKey(tau > 0 && tau <= 1, "tau", "a number in (0, 1]", tau);
  CheckKey(batch >= 1, "batch", "at least 1", batch);
  CheckKey(buffer >= batch, "buffer", "at least batch", buffer);
  CheckKey(learning_starts >= batch, "learning_starts", "at least batch", learning_starts);
  CheckKey(train_every >= 1, "train_every", "a whole number >= 1", train_every);
  if (noise != "gaussian" && noise != "ou" && noise != "none") {
    throw InputError("noise: expected gaussian, ou or none, got '" + noise + "'");
  }
  CheckKey(noise_sigma >= 0, "noise_sigma", "a number >= 0", noise_sigma);
  CheckKey(ou_theta >= 0 && ou_theta <= 1, "ou_theta", "a number in [0, 1]", ou_theta);
  CheckKey(reward_scale > 0, "reward_scale", "a number > 0", reward_scale);
  CheckKey(policy_delay >= 1, "policy_delay", "at least 1", policy_delay);
  CheckKey(target_noise >= 0, "target_noise", "a number >= 0", target_noise);
  CheckKey(target_noise_clip >= 0, "target_noise_clip", "a number >= 0", target_noise_clip);
  if (mirror_obs.empty() != mirror_act.empty()) throw InputError("mirror: expected signs for both observation and action");
  for (const auto* signs : {&mirror_obs, &mirror_act}) {
    for (float v : *signs) {
      if (v != 1.0f && v != -1.0f) throw InputError("mirror: expected signs of +1 or -1, got " + std::to_string(v));
    }
  }
}

Ddpg::Ddpg(int obs_dim, int act_dim, const DdpgConfig& config)
    : obs_dim_(obs_dim), act_dim_(act_dim), config_(config), rng_(config.seed) {
  config_.Validate();
  actor_ = Mlp<float>(Sizes(obs_dim, config.hidden, act_dim),
                      Acts(config.hidden.size(), config.activation, Activation::kTanh));
  critic1_ = Mlp<float>(Sizes(obs_dim + act_dim, config.hidden, 1),
                        Acts(config.hidden.size(), config.activation, Activation::kLinear));
  actor_.Init(rng_.engine());
  critic1_.Init(rng_.engine());
  actor_target_ = actor_;
  critic1_target_ = critic1_;
  if (config.twin_critics) {
    critic2_ = critic1_;
    critic2_.Init(rng_.engine());
    critic2_target_ = critic2_;
  }
  const auto opt = [&](double lr, double l2) {
    OptimizerConfig o;
    o.kind = config.optimizer;
    o.lr = lr;
    o.momentum = config.momentum;
    o.clip_norm = config.clip_norm;
    o.weight_decay = l2;
    return o;
  };
  actor_opt_ = Optimizer(opt(config.actor_lr, 0.0), actor_.params().size());
  critic1_opt_ = Optimizer(opt(config.critic_lr, config.critic_l2), critic1_.params().size());
  if (config.twin_critics) critic2_opt_ = Optimizer(opt(config.critic_lr, config.critic_l2), critic2_.params().size());
  replay_ = ReplayBuffer(config.buffer, obs_dim, act_dim);
  noise_ = MakeNoise();
  norm_ = Normalizer(obs_dim);
  const int B = config.batch;
  obs_b_.resize(obs_dim, B);
  next_b_.resize(obs_dim, B);
  act_b_.resize(act_dim, B);
  sa_.resize(obs_dim + act_dim, B);
  reward_b_.resize(B);
  done_b_.resize(B);
  target_q_.resize(1, B);
  dq_.resize(1, B);
  if (mirrored()) {
    if (static_cast<int>(config_.mirror_obs.size()) != obs_dim || static_cast<int>(config_.mirror_act.size()) != act_dim) {
      throw InputError("mirror: expected " + std::to_string(obs_dim) + " observation and " + std::to_string(act_dim) +
                       " action signs");
    }
  }
}

void Ddpg::Normalise(const Eigen::Ref<const Eigen::VectorXd>& obs, const Eigen::VectorXd& sd, float* out, float* out_m) {
  norm_.Apply(obs, sd, out);
  if (!mirrored()) return;
  mirror_raw_.resize(obs_dim_);
  for (int i = 0; i < obs_dim_; ++i) mirror_raw_(i) = obs(i) * static_cast<double>(config_.mirror_obs[static_cast<size_t>(i)]);
  norm_.Apply(mirror_raw_, sd, out_m);
}

const Eigen::MatrixXf& Ddpg::ActorForward(Mlp<float>& net, const Eigen::MatrixXf& x, const Eigen::MatrixXf& xm) {
  if (!mirrored()) return net.Forward(x);
  const Eigen::Index n = x.cols();
  stacked_.resize(obs_dim_, 2 * n);
  stacked_.leftCols(n) = x;
  stacked_.rightCols(n) = xm;
  const Eigen::MatrixXf& y = net.Forward(stacked_);
  mirrored_a_.resize(act_dim_, n);
  for (int i = 0; i < act_dim_; ++i) {
    mirrored_a_.row(i) = 0.5f * (y.row(i).head(n) + config_.mirror_act[static_cast<size_t>(i)] * y.row(i).tail(n));
  }
  return mirrored_a_;
}

const Eigen::MatrixXf& Ddpg::ActorOutputGrad(const Eigen::MatrixXf& da) {
  if (!mirrored()) return da;
  const Eigen::Index n = da.cols();
  da_out_.resize(act_dim_, 2 * n);
  for (int i = 0; i < act_dim_; ++i) {
    da_out_.row(i).head(n) = 0.5f * da.row(i);
    da_out_.row(i).tail(n) = (0.5f * config_.mirror_act[static_cast<size_t>(i)]) * da.row(i);
  }
  return da_out_;
}

void Ddpg::SoftUpdate(const Eigen::VectorXf& source, Eigen::VectorXf& target, double tau) {
  const float t = static_cast<float>(tau);
  target = t * source + (1.0f - t) * target;
}

Eigen::VectorXf Ddpg::Act(const Eigen::VectorXd& obs, bool explore) {
  if (explore) return Act(obs, noise_);
  Eigen::MatrixXf x(obs_dim_, 1), xm(obs_dim_, 1);
  norm_.Scales(&sd_);
  Normalise(obs, sd_, x.data(), xm.data());
  return ActorForward(actor_, x, xm).col(0).cwiseMax(-1.0f).cwiseMin(1.0f);
}

Eigen::VectorXf Ddpg::Act(const Eigen::VectorXd& obs, ActionNoise& noise) {
  Eigen::MatrixXf x(obs_dim_, 1), xm(obs_dim_, 1);
  norm_.Scales(&sd_);
  Normalise(obs, sd_, x.data(), xm.data());
  Eigen::VectorXf a = ActorForward(actor_, x, xm).col(0);
  a += noise.Sample(rng_);
  return a.cwiseMax(-1.0f).cwiseMin(1.0f);
}

ActionNoise Ddpg::MakeNoise() const {
  return ActionNoise(NoiseKind(config_.noise), act_dim_, config_.noise_sigma, config_.ou_theta);
}

Eigen::VectorXd Ddpg::BehaviourState() const {
  const Eigen::VectorXf& w = actor_.params();
  Eigen::VectorXd out(w.size() + 2 * obs_dim_ + 1);
  out.head(w.size()) = w.cast<double>();
  out.segment(w.size(), obs_dim_) = norm_.mean();
  out.segment(w.size() + obs_dim_, obs_dim_) = norm_.m2();
  out(out.size() - 1) = static_cast<double>(norm_.count());
  return out;
}

void Ddpg::SetBehaviourState(const Eigen::VectorXd& state) {
  const Eigen::Index nw = actor_.params().size();
  if (state.size() != nw + 2 * obs_dim_ + 1) {
    throw RuntimeFailure("behaviour state of " + std::to_string(state.size()) + " numbers, expected " +
                         std::to_string(nw + 2 * obs_dim_ + 1));
  }
  actor_.params() = state.head(nw).cast<float>();
  norm_.mean() = state.segment(nw, obs_dim_);
  norm_.m2() = state.segment(nw + obs_dim_, obs_dim_);
  norm_.count() = static_cast<long long>(state(state.size() - 1));
}

void Ddpg::ReseedNoise(std::uint64_t seed) {
  rng_ = Rng(seed);
  noise_.Reset();
}

void Ddpg::Observe(const Eigen::VectorXd& obs, const Eigen::VectorXf& action, double reward,
                   const Eigen::VectorXd& next_obs, bool terminated) {
  norm_.Update(obs);
  replay_.Add(obs, action, reward, next_obs, terminated);
  ++steps_;
  if (replay_.size() >= config_.learning_starts && steps_ % config_.train_every == 0) Update();
}

void Ddpg::CriticStep(Mlp<float>& critic, Optimizer& opt, const Eigen::MatrixXf& target_q) {
  const Eigen::MatrixXf& q = critic.Forward(sa_);
  const float inv_b = 1.0f / static_cast<float>(config_.batch);
  dq_ = 2.0f * inv_b * (q - target_q);
  grad_critic_.setZero(critic.params().size());
  critic.Backward(dq_, &grad_critic_);
  opt.Step(critic.params(), grad_critic_);
}

void Ddpg::Update() {
  const int B = config_.batch;
  norm_.Scales(&sd_);  // once per batch, not per sample
  if (mirrored()) {  // no-ops after the first batch; a loaded policy may have become mirrored
    obs_m_.resize(obs_dim_, B);
    next_m_.resize(obs_dim_, B);
  }
  // The draws first, then their columns fetched together: a training-sized replay is far out of cache,
  // and one sample's misses would otherwise wait on the previous one's.
  batch_idx_.resize(static_cast<size_t>(B));
  for (int k = 0; k < B; ++k) {
    const int i = static_cast<int>(rng_.Below(static_cast<std::uint64_t>(replay_.size())));
    batch_idx_[static_cast<size_t>(k)] = i;
    __builtin_prefetch(replay_.obs.col(i).data());
    __builtin_prefetch(replay_.obs.col(i).data() + obs_dim_ - 1);
    __builtin_prefetch(replay_.next_obs.col(i).data());
    __builtin_prefetch(replay_.next_obs.col(i).data() + obs_dim_ - 1);
    __builtin_prefetch(replay_.action.col(i).data());
    __builtin_prefetch(replay_.reward.data() + i);
    __builtin_prefetch(replay_.done.data() + i);
  }
  for (int k = 0; k < B; ++k) {
    const int i = batch_idx_[static_cast<size_t>(k)];
    Normalise(replay_.obs.col(i), sd_, obs_b_.col(k).data(), mirrored() ? obs_m_.col(k).data() : nullptr);
    Normalise(replay_.next_obs.col(i), sd_, next_b_.col(k).data(), mirrored() ? next_m_.col(k).data() : nullptr);
    act_b_.col(k) = replay_.action.col(i);
    reward_b_(k) = replay_.reward(i) * static_cast<float>(config_.reward_scale);
    done_b_(k) = replay_.done(i);
  }
  // Target: y = r + gamma (1 - done) Q'(s', a'), a' from the target actor (smoothed for TD3).
  Eigen::MatrixXf next_a = ActorForward(actor_target_, next_b_, next_m_);
  if (config_.target_noise > 0) {
    const float clip = static_cast<float>(config_.target_noise_clip);
    for (Eigen::Index j = 0; j < next_a.cols(); ++j) {
      for (Eigen::Index i = 0; i < next_a.rows(); ++i) {
        const float n = std::clamp(static_cast<float>(config_.target_noise * rng_.Normal()), -clip, clip);
        next_a(i, j) = std::clamp(next_a(i, j) + n, -1.0f, 1.0f);
      }
    }
  }
  sa_.topRows(obs_dim_) = next_b_;
  sa_.bottomRows(act_dim_) = next_a;
  target_q_ = critic1_target_.Forward(sa_);
  if (config_.twin_critics) target_q_ = target_q_.cwiseMin(critic2_target_.Forward(sa_));
  const float gamma = static_cast<float>(config_.gamma);
  target_q_ = (reward_b_.transpose().array() + gamma * (1.0f - done_b_.transpose().array()) * target_q_.array()).matrix();

  sa_.topRows(obs_dim_) = obs_b_;
  sa_.bottomRows(act_dim_) = act_b_;
  CriticStep(critic1_, critic1_opt_, target_q_);
  if (config_.twin_critics) CriticStep(critic2_, critic2_opt_, target_q_);
  ++updates_;

  if (updates_ % config_.policy_delay == 0) {
    // Actor: maximise Q(s, mu(s)); only dQ/da flows back from the critic, not its weight gradients.
    sa_.bottomRows(act_dim_) = ActorForward(actor_, obs_b_, obs_m_);
    critic1_.Forward(sa_);
    dq_.setConstant(-1.0f / static_cast<float>(B));
    const Eigen::MatrixXf& dsa = critic1_.Backward(dq_, nullptr);
    grad_actor_.setZero(actor_.params().size());
    act_in_ = dsa.bottomRows(act_dim_);
    actor_.Backward(ActorOutputGrad(act_in_), &grad_actor_);
    actor_opt_.Step(actor_.params(), grad_actor_);
    SoftUpdate(actor_.params(), actor_target_.params(), config_.tau);
    SoftUpdate(critic1_.params(), critic1_target_.params(), config_.tau);
    if (config_.twin_critics) SoftUpdate(critic2_.params(), critic2_target_.params(), config_.tau);
  }
}

}  // namespace ft
