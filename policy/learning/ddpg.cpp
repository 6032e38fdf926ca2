#include "policy/learning/ddpg.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "policy/learning/checkpoint_io.h"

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

// The checkpoint's header, field by field in one place: Save writes it, LoadFrom and FromCheckpoint
// read it, so the layout is never restated by position.
constexpr double DdpgConfig::*kSavedReals[] = {
    &DdpgConfig::actor_lr,    &DdpgConfig::critic_lr,    &DdpgConfig::momentum,     &DdpgConfig::critic_l2,
    &DdpgConfig::clip_norm,   &DdpgConfig::gamma,        &DdpgConfig::tau,          &DdpgConfig::noise_sigma,
    &DdpgConfig::ou_theta,    &DdpgConfig::reward_scale, &DdpgConfig::target_noise, &DdpgConfig::target_noise_clip};

struct CheckpointHeader {
  std::string algorithm, actor, critic;  ///< "ddpg"/"td3", the networks' Describe()
  std::uint64_t obs_dim = 0, act_dim = 0;
  DdpgConfig config;  ///< the saved hyper-parameters, sizes, optimizer and noise (not the architecture)
};

void WriteHeader(ByteWriter& w, const CheckpointHeader& h) {
  w.Str(h.algorithm);
  w.Str(h.actor);
  w.Str(h.critic);
  w.U64(h.obs_dim);
  w.U64(h.act_dim);
  for (double DdpgConfig::*field : kSavedReals) w.F64(h.config.*field);
  for (int v : {h.config.batch, h.config.buffer, h.config.learning_starts, h.config.policy_delay}) {
    w.U64(static_cast<std::uint64_t>(static_cast<long long>(v)));
  }
  w.U64(h.config.seed);
  w.Str(h.config.optimizer);
  w.Str(h.config.noise);
}

/// `algorithm` already read (it tells a full checkpoint from a policy file); `base` gives the fields
/// the header does not hold.
CheckpointHeader ReadHeader(ByteReader& r, const std::string& algorithm, const DdpgConfig& base) {
  CheckpointHeader h;
  h.algorithm = algorithm;
  h.actor = r.Str("actor architecture");
  h.critic = r.Str("critic architecture");
  h.obs_dim = r.U64("obs_dim");
  h.act_dim = r.U64("act_dim");
  h.config = base;
  for (double DdpgConfig::*field : kSavedReals) h.config.*field = r.F64("hyper-parameters");
  h.config.batch = static_cast<int>(r.U64("batch"));
  h.config.buffer = static_cast<int>(r.U64("buffer"));
  h.config.learning_starts = static_cast<int>(r.U64("learning_starts"));
  h.config.policy_delay = static_cast<int>(r.U64("policy_delay"));
  h.config.seed = r.U64("seed");
  h.config.optimizer = r.Str("optimizer");
  h.config.noise = r.Str("noise");
  return h;
}

// The mirror's signs, after everything else (files without them are not mirrored).
void WriteMirror(ByteWriter& w, const DdpgConfig& c) {
  if (c.mirror_obs.empty()) return;
  w.Str("mirror");
  const auto vec = [](const std::vector<float>& v) {
    return Eigen::Map<const Eigen::VectorXf>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  w.Floats(vec(c.mirror_obs));
  w.Floats(vec(c.mirror_act));
}

void ReadMirror(ByteReader& r, int obs_dim, int act_dim, std::vector<float>* obs, std::vector<float>* act) {
  obs->clear();
  act->clear();
  if (r.remaining() == 0) return;
  if (r.Str("mirror section") != "mirror") r.Fail("unexpected data after the end, expected the mirror's signs");
  const Eigen::VectorXf o = r.Floats("mirror observation signs", obs_dim), a = r.Floats("mirror action signs", act_dim);
  obs->assign(o.data(), o.data() + o.size());
  act->assign(a.data(), a.data() + a.size());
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

void Ddpg::Save(const std::filesystem::path& path) const {
  // The replay buffer is nearly all of it.
  const auto bytes = [](const auto& m) { return static_cast<size_t>(m.size()) * sizeof(*m.data()) + 16; };
  ByteWriter w(bytes(replay_.obs) + bytes(replay_.next_obs) + bytes(replay_.action) + bytes(replay_.reward) +
               bytes(replay_.done) +
               12 * sizeof(float) * static_cast<size_t>(actor_.params().size() + critic1_.params().size()) + 65536);
  WriteHeader(w, {config_.twin_critics ? "td3" : "ddpg", actor_.Describe(), critic1_.Describe(),
                  static_cast<std::uint64_t>(obs_dim_), static_cast<std::uint64_t>(act_dim_), config_});
  const auto net = [&](const Mlp<float>& m) { w.Floats(m.params()); };
  net(actor_);
  net(actor_target_);
  net(critic1_);
  net(critic1_target_);
  if (config_.twin_critics) {
    net(critic2_);
    net(critic2_target_);
  }
  WriteOptimizer(w, actor_opt_);
  WriteOptimizer(w, critic1_opt_);
  if (config_.twin_critics) WriteOptimizer(w, critic2_opt_);
  WriteNormalizer(w, norm_);
  ActionNoise& noise = const_cast<ActionNoise&>(noise_);
  w.Floats(noise.state());
  w.U64(static_cast<std::uint64_t>(updates_));
  w.U64(static_cast<std::uint64_t>(steps_));
  w.Str(rng_.State());
  // The replay buffer, so a resumed run samples what the uninterrupted one would.
  w.U64(static_cast<std::uint64_t>(replay_.size()));
  w.U64(static_cast<std::uint64_t>(replay_.head()));
  w.U64(static_cast<std::uint64_t>(replay_.added()));
  w.DoublesM(replay_.obs);
  w.DoublesM(replay_.next_obs);
  w.FloatsM(replay_.action);
  w.Floats(replay_.reward);
  w.Floats(replay_.done);
  WriteMirror(w, config_);
  w.Save(path);
}

void Ddpg::SavePolicy(const std::filesystem::path& path) const {
  ByteWriter w;
  w.Str(config_.twin_critics ? "td3-policy" : "ddpg-policy");
  w.Str(actor_.Describe());
  w.Floats(actor_.params());
  WriteNormalizer(w, norm_);
  WriteMirror(w, config_);
  w.Save(path);
}

std::unique_ptr<Ddpg> Ddpg::FromCheckpoint(const std::filesystem::path& path, int obs_dim, int act_dim,
                                           const std::string& algorithm) {
  ByteReader r(path);
  const std::string kind = r.Str("algorithm");
  const bool policy_only = kind == "ddpg-policy" || kind == "td3-policy";
  const std::string held = policy_only ? kind.substr(0, kind.find('-')) : kind;
  if (held != "ddpg" && held != "td3") r.Fail("algorithm " + kind + ", expected ddpg or td3");
  const bool legacy_td3 = kind == "ddpg-policy" && algorithm == "td3";
  if (!algorithm.empty() && held != algorithm && !legacy_td3) {
    r.Fail("a " + held + " policy, expected a " + algorithm + " one (pick the controller it was trained as)");
  }
  if (policy_only) {
    DdpgConfig c;
    const std::string arch = r.Str("actor architecture");
    ReadArchitectureThatFits(r, arch, obs_dim, act_dim, &c.hidden, &c.activation);
    c.buffer = c.batch;
    c.learning_starts = c.batch;
    auto agent = std::make_unique<Ddpg>(obs_dim, act_dim, c);
    if (arch != agent->actor_.Describe()) r.Fail("actor architecture " + arch + ", expected " + agent->actor_.Describe());
    agent->actor_.params() = r.Floats("actor", agent->actor_.params().size());
    ReadNormalizer(r, obs_dim, &agent->norm_);
    ReadMirror(r, obs_dim, act_dim, &agent->config_.mirror_obs, &agent->config_.mirror_act);
    r.ExpectEnd();
    return agent;
  }
  const CheckpointHeader h = ReadHeader(r, kind, kind == "td3" ? DdpgConfig::Td3() : DdpgConfig());
  DdpgConfig c = h.config;
  ReadArchitectureThatFits(r, h.actor, obs_dim, act_dim, &c.hidden, &c.activation);
  // The replay is stored at full capacity (two observation matrices of doubles at least).
  const std::uint64_t buffer_bytes = static_cast<std::uint64_t>(std::max(c.buffer, 0)) * 16u * static_cast<unsigned>(obs_dim);
  if (buffer_bytes > r.remaining()) r.Fail("replay buffer of " + std::to_string(c.buffer) + " transitions is larger than the file");
  std::unique_ptr<Ddpg> agent;
  try {
    agent = std::make_unique<Ddpg>(obs_dim, act_dim, c);
  } catch (const InputError& e) {
    r.Fail(e.what());
  }
  Ddpg next(*agent);
  next.LoadFrom(path, true);
  *agent = next;
  return agent;
}

void Ddpg::Load(const std::filesystem::path& path) {
  // Into a copy first: a file that fails half-way leaves this agent as it was.
  Ddpg next(*this);
  next.LoadFrom(path);
  *this = next;
}

void Ddpg::LoadFrom(const std::filesystem::path& path, bool adopt) {
  ByteReader r(path);
  const std::string kind = r.Str("algorithm");
  const std::string want = config_.twin_critics ? "td3" : "ddpg";
  if (kind != want) r.Fail("algorithm " + kind + ", expected " + want);
  const CheckpointHeader h = ReadHeader(r, kind, config_);
  if (h.actor != actor_.Describe()) r.Fail("actor architecture " + h.actor + ", expected " + actor_.Describe());
  if (h.critic != critic1_.Describe()) r.Fail("critic architecture " + h.critic + ", expected " + critic1_.Describe());
  if (h.obs_dim != static_cast<std::uint64_t>(obs_dim_) || h.act_dim != static_cast<std::uint64_t>(act_dim_)) {
    r.Fail("observation/action sizes " + std::to_string(h.obs_dim) + "/" + std::to_string(h.act_dim) + ", expected " +
           std::to_string(obs_dim_) + "/" + std::to_string(act_dim_));
  }
  DdpgConfig c = h.config;
  if (c.buffer != config_.buffer || c.batch != config_.batch) {
    r.Fail("buffer/batch " + std::to_string(c.buffer) + "/" + std::to_string(c.batch) + " differ from the config's " +
           std::to_string(config_.buffer) + "/" + std::to_string(config_.batch));
  }
  c.Validate();
  const auto net = [&](Mlp<float>& m, const char* what) { m.params() = r.Floats(what, m.params().size()); };
  net(actor_, "actor");
  net(actor_target_, "actor target");
  net(critic1_, "critic");
  net(critic1_target_, "critic target");
  if (config_.twin_critics) {
    net(critic2_, "critic 2");
    net(critic2_target_, "critic 2 target");
  }
  ReadOptimizer(r, "actor optimizer", &actor_opt_);
  ReadOptimizer(r, "critic optimizer", &critic1_opt_);
  if (config_.twin_critics) ReadOptimizer(r, "critic 2 optimizer", &critic2_opt_);
  ReadNormalizer(r, obs_dim_, &norm_);
  noise_.state() = r.Floats("noise state", act_dim_);
  updates_ = static_cast<long long>(r.U64("updates"));
  steps_ = static_cast<long long>(r.U64("steps"));
  rng_.SetState(r.Str("random state"));
  const std::uint64_t size = r.U64("replay size"), head = r.U64("replay head"), added = r.U64("replay added");
  if (size > static_cast<std::uint64_t>(config_.buffer) || head >= static_cast<std::uint64_t>(config_.buffer)) {
    r.Fail("replay size/head out of range");
  }
  replay_.obs = r.DoublesM("replay observations", obs_dim_, config_.buffer);
  replay_.next_obs = r.DoublesM("replay next observations", obs_dim_, config_.buffer);
  replay_.action = r.FloatsM("replay actions", act_dim_, config_.buffer);
  replay_.reward = r.Floats("replay rewards", config_.buffer);
  replay_.done = r.Floats("replay done flags", config_.buffer);
  replay_.size_ = static_cast<int>(size);
  replay_.head_ = static_cast<int>(head);
  replay_.added_ = static_cast<long long>(added);
  ReadMirror(r, obs_dim_, act_dim_, &c.mirror_obs, &c.mirror_act);
  r.ExpectEnd();
  if (!adopt && (c.mirror_obs != config_.mirror_obs || c.mirror_act != config_.mirror_act)) {
    r.Fail(std::string("a ") + (c.mirror_obs.empty() ? "plain" : "mirror-symmetric") + " actor, expected a " +
           (mirrored() ? "mirror-symmetric" : "plain") + " one (ddpg.mirror)");
  }
  config_ = c;
}

}  // namespace ft
