// DDPG's and TD3's checkpoint format (the container is checkpoint_io.h): a header of the configuration,
// the networks, optimisers, normaliser and replay; a policy file holds the header, actor and normaliser.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "common/errors.h"
#include "common/format.h"
#include "policy/learning/checkpoint_io.h"
#include "policy/learning/ddpg.h"

namespace ft {
namespace {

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

// Optional sections after everything else: the mirror's signs (files without them are not mirrored), then
// the residual's base (files without it are on the feed-forward).
void WriteTail(ByteWriter& w, const DdpgConfig& c) {
  if (!c.base.empty()) {
    w.Str("base");
    w.Str(c.base);
    w.F64(c.residual_range);
  }
  if (c.mirror_obs.empty()) return;
  w.Str("mirror");
  const auto vec = [](const std::vector<float>& v) {
    return Eigen::Map<const Eigen::VectorXf>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  w.Floats(vec(c.mirror_obs));
  w.Floats(vec(c.mirror_act));
}

void ReadTail(ByteReader& r, int obs_dim, int act_dim, DdpgConfig* c) {
  c->mirror_obs.clear();
  c->mirror_act.clear();
  c->base.clear();
  c->residual_range = 0.0;
  if (r.remaining() == 0) return;
  std::string section = r.Str("section after the end");
  if (section == "base") {
    c->base = r.Str("residual base");
    c->residual_range = r.F64("residual range");
    if (!(c->residual_range >= 0.0 && c->residual_range <= 1.0)) r.Fail("residual range out of [0, 1] rad");
    if (r.remaining() == 0) return;
    section = r.Str("section after the base");
  }
  if (section != "mirror") r.Fail("unexpected data after the end, expected the mirror's signs");
  const Eigen::VectorXf o = r.Floats("mirror observation signs", obs_dim), a = r.Floats("mirror action signs", act_dim);
  c->mirror_obs.assign(o.data(), o.data() + o.size());
  c->mirror_act.assign(a.data(), a.data() + a.size());
}

}  // namespace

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
  WriteTail(w, config_);
  w.Save(path);
}

void Ddpg::SavePolicy(const std::filesystem::path& path) const {
  ByteWriter w;
  w.Str(config_.twin_critics ? "td3-policy" : "ddpg-policy");
  w.Str(actor_.Describe());
  w.Floats(actor_.params());
  WriteNormalizer(w, norm_);
  WriteTail(w, config_);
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
    ReadTail(r, obs_dim, act_dim, &agent->config_);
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
  ReadTail(r, obs_dim_, act_dim_, &c);
  r.ExpectEnd();
  if (!adopt && (c.base != config_.base || c.residual_range != config_.residual_range)) {
    const auto what = [](const DdpgConfig& x) {
      return (x.base.empty() ? std::string("feedforward") : x.base) +
             (x.residual_range > 0 ? " (+-" + Num(x.residual_range) + " rad)" : "");
    };
    r.Fail("a residual on " + what(c) + ", expected one on " + what(config_));
  }
  if (!adopt && (c.mirror_obs != config_.mirror_obs || c.mirror_act != config_.mirror_act)) {
    r.Fail(std::string("a ") + (c.mirror_obs.empty() ? "plain" : "mirror-symmetric") + " actor, expected a " +
           (mirrored() ? "mirror-symmetric" : "plain") + " one (ddpg.mirror)");
  }
  config_ = c;
}

}  // namespace ft
