#include "policy/learning/ppo.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/errors.h"

namespace ft {
namespace {

constexpr double kLog2Pi = 1.8378770664093453;

}  // namespace

void PpoConfig::Validate() const {
  if (hidden.empty()) throw InputError("hidden: expected at least one hidden layer");
  for (int h : hidden) CheckKey(h >= 1 && h <= 4096, "hidden", "layer widths in [1, 4096]", h);
  CheckKey(rollout >= 1, "rollout", "at least 1", rollout);
  CheckKey(epochs >= 1, "epochs", "at least 1", epochs);
  CheckKey(minibatch >= 1 && minibatch <= rollout, "minibatch", "in [1, rollout]", minibatch);
  CheckKey(gamma >= 0 && gamma < 1, "gamma", "a number in [0, 1)", gamma);
  CheckKey(lambda >= 0 && lambda <= 1, "lambda", "a number in [0, 1]", lambda);
  CheckKey(clip > 0 && clip < 1, "clip", "a number in (0, 1)", clip);
  CheckKey(lr > 0 && lr < 1, "lr", "a number in (0, 1)", lr);
  CheckKey(vf_coef > 0, "vf_coef", "a number > 0", vf_coef);
  CheckKey(ent_coef >= 0, "ent_coef", "a number >= 0", ent_coef);
  CheckKey(max_grad_norm >= 0, "max_grad_norm", "a number >= 0", max_grad_norm);
  CheckKey(init_log_std > -10 && init_log_std < 2, "init_log_std", "a number in (-10, 2)", init_log_std);
}

template <class Scalar>
Scalar PpoPolicyLoss(const Eigen::Matrix<Scalar, -1, -1>& mean, const Eigen::Matrix<Scalar, -1, 1>& log_std,
                     const Eigen::Matrix<Scalar, -1, -1>& action, const Eigen::Matrix<Scalar, -1, 1>& logp_old,
                     const Eigen::Matrix<Scalar, -1, 1>& adv, Scalar clip, Scalar ent_coef,
                     Eigen::Matrix<Scalar, -1, -1>* d_mean, Eigen::Matrix<Scalar, -1, 1>* d_log_std) {
  const Eigen::Index n = mean.cols(), d = mean.rows();
  const Eigen::Matrix<Scalar, -1, 1> inv_var = (Scalar(-2) * log_std).array().exp();
  d_mean->setZero(d, n);
  d_log_std->setZero(d);
  Scalar loss = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Matrix<Scalar, -1, 1> diff = action.col(j) - mean.col(j);
    const Scalar logp = -Scalar(0.5) * (diff.array().square() * inv_var.array()).sum() - log_std.sum() -
                        Scalar(0.5) * Scalar(kLog2Pi) * static_cast<Scalar>(d);
    const Scalar ratio = std::exp(logp - logp_old(j));
    const Scalar clipped = std::clamp(ratio, Scalar(1) - clip, Scalar(1) + clip);
    const Scalar a = adv(j);
    loss -= std::min(ratio * a, clipped * a) / static_cast<Scalar>(n);
    // The gradient flows only where the unclipped term is the minimum.
    const bool flat = (a > 0 && ratio > Scalar(1) + clip) || (a < 0 && ratio < Scalar(1) - clip);
    if (flat) continue;
    const Scalar g = -a * ratio / static_cast<Scalar>(n);  // dL/dlogp
    d_mean->col(j) += g * (diff.array() * inv_var.array()).matrix();
    *d_log_std += g * ((diff.array().square() * inv_var.array()) - Scalar(1)).matrix();
  }
  // Entropy bonus: H = sum(log_std) + const per sample.
  loss -= ent_coef * log_std.sum();
  d_log_std->array() -= ent_coef;
  return loss;
}

template float PpoPolicyLoss<float>(const Eigen::MatrixXf&, const Eigen::VectorXf&, const Eigen::MatrixXf&,
                                    const Eigen::VectorXf&, const Eigen::VectorXf&, float, float, Eigen::MatrixXf*,
                                    Eigen::VectorXf*);
template double PpoPolicyLoss<double>(const Eigen::MatrixXd&, const Eigen::VectorXd&, const Eigen::MatrixXd&,
                                      const Eigen::VectorXd&, const Eigen::VectorXd&, double, double, Eigen::MatrixXd*,
                                      Eigen::VectorXd*);

void Gae(const std::vector<double>& rewards, const std::vector<double>& values, const std::vector<double>& next_values,
         const std::vector<bool>& terminated, const std::vector<bool>& ended, double gamma, double lambda,
         std::vector<double>* advantages) {
  const size_t T = rewards.size();
  advantages->assign(T, 0.0);
  double next = 0.0;
  for (size_t t = T; t-- > 0;) {
    const double bootstrap = terminated[t] ? 0.0 : next_values[t];
    const double delta = rewards[t] + gamma * bootstrap - values[t];
    next = delta + (ended[t] ? 0.0 : gamma * lambda * next);
    (*advantages)[t] = next;
  }
}

Ppo::Ppo(int obs_dim, int act_dim, const PpoConfig& config)
    : obs_dim_(obs_dim), act_dim_(act_dim), config_(config), rng_(config.seed) {
  config_.Validate();
  std::vector<int> ps{obs_dim}, vs{obs_dim};
  ps.insert(ps.end(), config.hidden.begin(), config.hidden.end());
  vs.insert(vs.end(), config.hidden.begin(), config.hidden.end());
  ps.push_back(act_dim);
  vs.push_back(1);
  std::vector<Activation> acts(config.hidden.size(), ParseActivation(config.activation));
  acts.push_back(Activation::kLinear);
  pi_ = Mlp<float>(ps, acts);
  vf_ = Mlp<float>(vs, acts);
  pi_.Init(rng_.engine(), 0.01f);
  vf_.Init(rng_.engine(), 1.0f);
  log_std_ = Eigen::VectorXf::Constant(act_dim, static_cast<float>(config.init_log_std));
  OptimizerConfig o;
  o.lr = config.lr;
  o.clip_norm = config.max_grad_norm;
  pi_opt_ = Optimizer(o, pi_.params().size());
  vf_opt_ = Optimizer(o, vf_.params().size());
  std_opt_ = Optimizer(o, act_dim);
  norm_ = Normalizer(obs_dim);
}

float Ppo::Value(const Eigen::VectorXd& obs) {
  Eigen::MatrixXf x(obs_dim_, 1);
  norm_.Apply(obs, x.data());
  return vf_.Forward(x)(0, 0);
}

Eigen::VectorXf Ppo::Act(const Eigen::VectorXd& obs) {
  Eigen::MatrixXf x(obs_dim_, 1);
  norm_.Apply(obs, x.data());
  return pi_.Forward(x).col(0).cwiseMax(-1.0f).cwiseMin(1.0f);
}

double Ppo::Iterate(Environment& env, std::uint64_t seed, EpisodeCursor* cursor) {
  std::vector<PpoRollout> parts(1);
  parts[0] = Collect(env, seed, config_.rollout, nullptr, cursor);
  return Learn(parts);
}

PpoRollout Ppo::Collect(Environment& env, std::uint64_t seed, int T, std::uint64_t* episodes, EpisodeCursor* cursor) {
  if (episodes == nullptr) episodes = &episodes_;
  PpoRollout r;
  r.own = true;
  EpisodeCursor local;
  EpisodeCursor& c = cursor ? *cursor : local;
  r.obs.resize(static_cast<size_t>(T));
  r.act.resize(act_dim_, T);
  r.logp.resize(T);
  r.rewards.resize(static_cast<size_t>(T));
  r.values.resize(static_cast<size_t>(T));
  r.terminated.resize(static_cast<size_t>(T));
  r.ended.resize(static_cast<size_t>(T));
  r.next_values.resize(static_cast<size_t>(T));
  const Eigen::VectorXf std_dev = log_std_.array().exp();
  for (int t = 0; t < T; ++t) {
    c.Begin(env, seed + *episodes);
    r.obs[static_cast<size_t>(t)] = c.obs;
    Eigen::MatrixXf x(obs_dim_, 1);
    norm_.Apply(c.obs, x.data());
    const Eigen::VectorXf mean = pi_.Forward(x).col(0);
    r.values[static_cast<size_t>(t)] = vf_.Forward(x)(0, 0);
    Eigen::VectorXf a(act_dim_);
    double lp = 0.0;
    for (int i = 0; i < act_dim_; ++i) {
      const double eps = rng_.Normal();
      a(i) = mean(i) + std_dev(i) * static_cast<float>(eps);
      lp += -0.5 * eps * eps - log_std_(i) - 0.5 * kLog2Pi;
    }
    r.act.col(t) = a;
    r.logp(t) = static_cast<float>(lp);
    const EnvStep s = env.Step(a.cwiseMax(-1.0f).cwiseMin(1.0f));
    r.rewards[static_cast<size_t>(t)] = s.reward;
    r.terminated[static_cast<size_t>(t)] = s.terminated;
    r.ended[static_cast<size_t>(t)] = s.terminated || s.truncated || t + 1 == T;
    ++steps_;
    // The value after this step: of the real next observation (also when truncated).
    r.next_values[static_cast<size_t>(t)] = s.terminated ? 0.0 : Value(s.obs);
    double episode_return = 0.0;
    if (c.Advance(s, &episode_return)) {
      r.returns += episode_return;
      ++r.finished;
      ++*episodes;
    }
  }
  return r;
}

double Ppo::Learn(const std::vector<PpoRollout>& parts) {
  // The parts one after the other; each ends its own last episode (ended), so GAE never crosses them.
  int T = 0;
  double returns = 0.0;
  int finished = 0;
  for (const PpoRollout& p : parts) {
    T += static_cast<int>(p.obs.size());
    returns += p.returns;
    finished += p.finished;
  }
  std::vector<Eigen::VectorXd> obs;
  Eigen::MatrixXf act(act_dim_, T);
  Eigen::VectorXf logp(T);
  std::vector<double> rewards, values, next_values;
  std::vector<bool> terminated, ended;
  int at = 0;
  for (const PpoRollout& p : parts) {
    const int n = static_cast<int>(p.obs.size());
    if (!p.own) steps_ += n;  // another rank's steps
    obs.insert(obs.end(), p.obs.begin(), p.obs.end());
    act.middleCols(at, n) = p.act;
    logp.segment(at, n) = p.logp;
    rewards.insert(rewards.end(), p.rewards.begin(), p.rewards.end());
    values.insert(values.end(), p.values.begin(), p.values.end());
    next_values.insert(next_values.end(), p.next_values.begin(), p.next_values.end());
    terminated.insert(terminated.end(), p.terminated.begin(), p.terminated.end());
    ended.insert(ended.end(), p.ended.begin(), p.ended.end());
    at += n;
  }
  std::vector<double> adv;
  Gae(rewards, values, next_values, terminated, ended, config_.gamma, config_.lambda, &adv);
  Eigen::VectorXf advantage(T), ret(T);
  for (int t = 0; t < T; ++t) {
    advantage(t) = static_cast<float>(adv[static_cast<size_t>(t)]);
    ret(t) = static_cast<float>(adv[static_cast<size_t>(t)] + values[static_cast<size_t>(t)]);
  }
  Eigen::MatrixXf x(obs_dim_, T);
  for (int t = 0; t < T; ++t) norm_.Apply(obs[static_cast<size_t>(t)], x.col(t).data());

  // Minibatch epochs over a shuffled order.
  std::vector<int> order(static_cast<size_t>(T));
  std::iota(order.begin(), order.end(), 0);
  const int M = config_.minibatch;
  Eigen::MatrixXf xb(obs_dim_, M), ab(act_dim_, M), d_mean, dv(1, M);
  Eigen::VectorXf lb(M), advb(M), rb(M), d_log_std, g_pi, g_vf;
  for (int e = 0; e < config_.epochs; ++e) {
    for (int i = T - 1; i > 0; --i) std::swap(order[static_cast<size_t>(i)], order[rng_.Below(static_cast<std::uint64_t>(i) + 1)]);
    for (int start = 0; start + M <= T; start += M) {
      for (int k = 0; k < M; ++k) {
        const int j = order[static_cast<size_t>(start + k)];
        xb.col(k) = x.col(j);
        ab.col(k) = act.col(j);
        lb(k) = logp(j);
        advb(k) = advantage(j);
        rb(k) = ret(j);
      }
      const float mu = advb.mean();
      const float sd = std::sqrt((advb.array() - mu).square().mean()) + 1e-8f;
      advb = (advb.array() - mu) / sd;
      const Eigen::MatrixXf mean = pi_.Forward(xb);
      PpoPolicyLoss<float>(mean, log_std_, ab, lb, advb, static_cast<float>(config_.clip),
                           static_cast<float>(config_.ent_coef), &d_mean, &d_log_std);
      g_pi.setZero(pi_.params().size());
      pi_.Backward(d_mean, &g_pi);
      pi_opt_.Step(pi_.params(), g_pi);
      std_opt_.Step(log_std_, d_log_std);
      const Eigen::MatrixXf v = vf_.Forward(xb);
      dv = static_cast<float>(config_.vf_coef) * (v - rb.transpose()) / static_cast<float>(M);
      g_vf.setZero(vf_.params().size());
      vf_.Backward(dv, &g_vf);
      vf_opt_.Step(vf_.params(), g_vf);
    }
  }
  // Only now: the rollout was collected, and the update ran, on the statistics from before it.
  for (const auto& o : obs) norm_.Update(o);
  ++iterations_;
  return finished > 0 ? returns / finished : NAN;
}

std::vector<double> PackRollout(const PpoRollout& r) {
  std::vector<double> out;
  for (size_t t = 0; t < r.obs.size(); ++t) {
    out.insert(out.end(), r.obs[t].data(), r.obs[t].data() + r.obs[t].size());
    for (Eigen::Index i = 0; i < r.act.rows(); ++i) out.push_back(static_cast<double>(r.act(i, static_cast<Eigen::Index>(t))));
    out.insert(out.end(), {static_cast<double>(r.logp(static_cast<Eigen::Index>(t))), r.rewards[t], r.values[t],
                           r.next_values[t], r.terminated[t] ? 1.0 : 0.0, r.ended[t] ? 1.0 : 0.0});
  }
  out.insert(out.end(), {r.returns, static_cast<double>(r.finished)});
  return out;
}

PpoRollout UnpackRollout(const std::vector<double>& packed, int obs_dim, int act_dim) {
  const size_t step = static_cast<size_t>(obs_dim + act_dim + 6);
  if (packed.size() < 2 || (packed.size() - 2) % step != 0) {
    throw RuntimeFailure("PPO rollout of " + std::to_string(packed.size()) + " numbers is not whole steps of " +
                         std::to_string(step));
  }
  const size_t T = (packed.size() - 2) / step;
  PpoRollout r;
  r.act.resize(act_dim, static_cast<Eigen::Index>(T));
  r.logp.resize(static_cast<Eigen::Index>(T));
  for (size_t t = 0; t < T; ++t) {
    const double* p = packed.data() + t * step;
    r.obs.emplace_back(Eigen::Map<const Eigen::VectorXd>(p, obs_dim));
    for (int i = 0; i < act_dim; ++i) r.act(i, static_cast<Eigen::Index>(t)) = static_cast<float>(p[obs_dim + i]);
    const double* q = p + obs_dim + act_dim;
    r.logp(static_cast<Eigen::Index>(t)) = static_cast<float>(q[0]);
    r.rewards.push_back(q[1]);
    r.values.push_back(q[2]);
    r.next_values.push_back(q[3]);
    r.terminated.push_back(q[4] != 0.0);
    r.ended.push_back(q[5] != 0.0);
  }
  r.returns = packed[packed.size() - 2];
  r.finished = static_cast<int>(packed.back());
  return r;
}

Eigen::VectorXd Ppo::BehaviourState() const {
  const Eigen::Index np = pi_.params().size(), nv = vf_.params().size(), ns = log_std_.size();
  Eigen::VectorXd out(np + nv + ns + 2 * obs_dim_ + 1);
  out.head(np) = pi_.params().cast<double>();
  out.segment(np, nv) = vf_.params().cast<double>();
  out.segment(np + nv, ns) = log_std_.cast<double>();
  out.segment(np + nv + ns, obs_dim_) = norm_.mean();
  out.segment(np + nv + ns + obs_dim_, obs_dim_) = norm_.m2();
  out(out.size() - 1) = static_cast<double>(norm_.count());
  return out;
}

void Ppo::SetBehaviourState(const Eigen::VectorXd& state) {
  const Eigen::Index np = pi_.params().size(), nv = vf_.params().size(), ns = log_std_.size();
  if (state.size() != np + nv + ns + 2 * obs_dim_ + 1) {
    throw RuntimeFailure("PPO behaviour state of " + std::to_string(state.size()) + " numbers, expected " +
                         std::to_string(np + nv + ns + 2 * obs_dim_ + 1));
  }
  pi_.params() = state.head(np).cast<float>();
  vf_.params() = state.segment(np, nv).cast<float>();
  log_std_ = state.segment(np + nv, ns).cast<float>();
  norm_.mean() = state.segment(np + nv + ns, obs_dim_);
  norm_.m2() = state.segment(np + nv + ns + obs_dim_, obs_dim_);
  norm_.count() = static_cast<long long>(state(state.size() - 1));
}

void Ppo::Reseed(std::uint64_t seed) { rng_ = Rng(seed); }

}  // namespace ft
