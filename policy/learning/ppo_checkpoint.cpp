// PPO's checkpoint format (the container is checkpoint_io.h): the configuration, policy, value and
// log-std networks, their optimisers and the normaliser. A policy file is the same checkpoint.

#include <memory>
#include <string>

#include "common/errors.h"
#include "policy/learning/checkpoint_io.h"
#include "policy/learning/ppo.h"

namespace ft {

void Ppo::Save(const std::filesystem::path& path) const {
  ByteWriter w;
  w.Str("ppo");
  w.Str(pi_.Describe());
  w.Str(vf_.Describe());
  for (double v : {config_.gamma, config_.lambda, config_.clip, config_.lr, config_.vf_coef, config_.ent_coef,
                   config_.max_grad_norm, config_.init_log_std}) {
    w.F64(v);
  }
  for (long long v : {static_cast<long long>(config_.rollout), static_cast<long long>(config_.epochs),
                      static_cast<long long>(config_.minibatch), static_cast<long long>(config_.seed)}) {
    w.U64(static_cast<std::uint64_t>(v));
  }
  w.Floats(pi_.params());
  w.Floats(vf_.params());
  w.Floats(log_std_);
  for (const Optimizer* o : {&pi_opt_, &vf_opt_, &std_opt_}) WriteOptimizer(w, *o);
  WriteNormalizer(w, norm_);
  w.U64(static_cast<std::uint64_t>(steps_));
  w.U64(static_cast<std::uint64_t>(iterations_));
  w.U64(episodes_);
  w.Str(rng_.State());
  w.Save(path);
}

std::unique_ptr<Ppo> Ppo::FromCheckpoint(const std::filesystem::path& path, int obs_dim, int act_dim) {
  ByteReader r(path);
  const std::string kind = r.Str("algorithm");
  if (kind != "ppo") r.Fail("algorithm " + kind + ", expected ppo");
  PpoConfig c;
  ReadArchitectureThatFits(r, r.Str("policy architecture"), obs_dim, act_dim, &c.hidden, &c.activation);
  auto agent = std::make_unique<Ppo>(obs_dim, act_dim, c);
  agent->Load(path);
  return agent;
}

void Ppo::Load(const std::filesystem::path& path) {
  Ppo next(*this);
  next.LoadFrom(path);
  *this = next;
}

void Ppo::LoadFrom(const std::filesystem::path& path) {
  ByteReader r(path);
  const std::string kind = r.Str("algorithm");
  if (kind != "ppo") r.Fail("algorithm " + kind + ", expected ppo");
  const std::string pi = r.Str("policy architecture"), vf = r.Str("value architecture");
  if (pi != pi_.Describe()) r.Fail("policy architecture " + pi + ", expected " + pi_.Describe());
  if (vf != vf_.Describe()) r.Fail("value architecture " + vf + ", expected " + vf_.Describe());
  for (int i = 0; i < 8; ++i) r.F64("hyper-parameters");
  for (int i = 0; i < 4; ++i) r.U64("hyper-parameters");
  pi_.params() = r.Floats("policy", pi_.params().size());
  vf_.params() = r.Floats("value", vf_.params().size());
  log_std_ = r.Floats("log std", act_dim_);
  for (Optimizer* o : {&pi_opt_, &vf_opt_, &std_opt_}) ReadOptimizer(r, "optimizer", o);
  ReadNormalizer(r, obs_dim_, &norm_);
  steps_ = static_cast<long long>(r.U64("steps"));
  iterations_ = static_cast<long long>(r.U64("iterations"));
  episodes_ = r.U64("episodes");
  rng_.SetState(r.Str("random state"));
  r.ExpectEnd();
}

}  // namespace ft
