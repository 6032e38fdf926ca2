#include "plugin/training/config.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "common/errors.h"
#include "common/format.h"
#include "common/parse.h"
#include "plugin/scenario/yaml_reader.h"
#include "policy/controller_factory.h"
#include "policy/controller_registry.h"
#include "policy/learned/learned_controller.h"

namespace ft {
namespace {

std::optional<EgoConditionRanges::Range> Range(YamlMap& m, const std::string& key, double lo, double hi) {
  auto v = m.StringList(key);
  if (!v) return std::nullopt;
  if (v->size() != 2) throw InputError(m.Where(key) + ": expected [min, max]");
  double a = 0, b = 0;
  if (!ParseFinite((*v)[0], &a) || !ParseFinite((*v)[1], &b)) throw InputError(m.Where(key) + ": expected two numbers");
  if (!(a >= lo && b <= hi && a <= b)) {
    throw InputError(m.Where(key) + ": expected lo <= hi within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return EgoConditionRanges::Range{a, b};
}

void Set(YamlMap& m, const char* key, double lo, double hi, double* out) { *out = m.Number(key, lo, hi).value_or(*out); }
void Set(YamlMap& m, const char* key, long long lo, long long hi, int* out) {
  *out = static_cast<int>(m.Integer(key, lo, hi).value_or(*out));
}

void Set(YamlMap& m, const char* key, std::string* out) { *out = m.String(key).value_or(*out); }

void ReadLayers(YamlMap& m, std::vector<int>* hidden) {
  auto h = m.StringList("hidden");
  if (!h) return;
  hidden->clear();
  for (const auto& x : *h) {
    double width = 0;
    if (!ParseFinite(x, &width) || width != std::floor(width) || width < 1 || width > 4096) {
      throw InputError(m.Where("hidden") + ": expected layer widths, whole numbers in [1, 4096], got '" + x + "'");
    }
    hidden->push_back(static_cast<int>(width));
  }
  if (hidden->empty()) throw InputError(m.Where("hidden") + ": expected at least one layer width");
}

// `algorithm`: one of the registry's learned controllers (what train can make).
const ControllerInfo& ReadAlgorithm(YamlMap& top, TrainConfig& c) {
  c.algorithm = top.String("algorithm").value_or("ddpg");
  // The learned controllers of the registry are what train can make.
  const ControllerInfo* info = ControllerRegistry::Global().Find(c.algorithm);
  if (!info || !info->learned()) {
    std::string learned;
    for (const std::string& name : LearnedControllerNames()) learned += (learned.empty() ? "" : ", ") + name;
    throw InputError(top.Where("algorithm") + ": expected one of " + learned + ", got '" + c.algorithm + "'");
  }
  return *info;
}


// The three splits, which must share no net.
void ReadSplits(YamlMap& top, const std::filesystem::path& base, TrainConfig& c) {
  const auto scenarios = [&](const char* key) {
    std::vector<Scenario> out;
    for (const std::string& f : top.StringList(key).value_or(std::vector<std::string>{})) {
      const auto p = std::filesystem::path(f).is_absolute() ? std::filesystem::path(f) : base / f;
      out.push_back(Scenario::Load(p.lexically_normal()));
    }
    return out;
  };
  c.scenarios = scenarios("scenarios");
  if (c.scenarios.empty()) throw InputError(top.Where("scenarios") + ": expected at least one training scenario");
  c.eval_scenarios = scenarios("eval_scenarios");
  c.test_scenarios = scenarios("test_scenarios");
  // The protocol: no net in two of the splits, so selection never sees a test net and training never
  // sees what it is selected or tested on.
  const char* const keys[] = {"scenarios", "eval_scenarios", "test_scenarios"};
  std::map<std::string, std::string> nets[3];  // per split: net -> the scenario naming it
  for (const auto& [i, list] : {std::pair{0, &c.scenarios}, std::pair{1, &c.eval_scenarios}, std::pair{2, &c.test_scenarios}}) {
    for (const Scenario& s : *list) nets[i].emplace(std::filesystem::weakly_canonical(s.net).string(), s.file.string());
  }
  for (int a = 0; a < 3; ++a) {
    for (int b = a + 1; b < 3; ++b) {
      for (const auto& [net, file] : nets[b]) {
        if (const auto it = nets[a].find(net); it != nets[a].end()) {
          throw InputError(top.Where(keys[b]) + ": " + file + " drives on " + net + ", a net of " + keys[a] + " too (" +
                           it->second + "); expected the splits to share no net");
        }
      }
    }
  }
}


void ReadSchedule(YamlMap& top, TrainConfig& c) {
  c.steps = top.Integer("steps", 1, 100000000).value_or(c.steps);
  c.checkpoint_every = top.Integer("checkpoint_every", 100, 100000000).value_or(c.checkpoint_every);
  c.eval_every = top.Integer("eval_every", 100, 100000000).value_or(c.eval_every);
  c.seed = static_cast<std::uint64_t>(top.Integer("seed", 0, 2147483647).value_or(1));
  c.plant = ReadPlant(top);
  c.egos = static_cast<int>(top.Integer("egos", 1, 256).value_or(1));
  if (c.egos > 1 && IsPpo(c.algorithm)) {
    throw InputError(top.Where("egos") + ": expected 1 for " + c.algorithm +
                     " (several egos in one SUMO train the off-policy algorithms: ddpg, td3, ddpg_cartesian)");
  }
  if (auto v = top.Bool("overlap")) c.overlap = *v;
  if (c.overlap && IsPpo(c.algorithm)) {
    throw InputError(top.Where("overlap") + ": expected false for " + c.algorithm +
                     " (learning beside collection is for the off-policy algorithms: ddpg, td3, ddpg_cartesian)");
  }
}


// `randomize:` and `eval:` (the selection's conditions, which may name randomize's slowest actuator).
void ReadConditions(YamlMap& top, TrainConfig& c) {
  if (auto r = top.Map("randomize")) {
    c.randomize.speed = Range(*r, "speed", 0.5, 70.0);
    c.randomize.lag = Range(*r, "lag", 0.0, 5.0);
    c.randomize.delay = Range(*r, "delay", 0.0, 5.0);
    Set(*r, "slow_share", 0.0, 1.0, &c.randomize.slow_share);
    r->Finish();
  }
  if (auto e = top.Map("eval")) {
    for (const std::string& x : e->StringList("speeds").value_or(std::vector<std::string>{})) {
      double v = 0;
      if (!ParseFinite(x, &v) || !(v >= 0.5 && v <= 70.0)) {
        throw InputError(e->Where("speeds") + ": expected speeds in [0.5, 70] m/s, got '" + x + "'");
      }
      c.eval_speeds.push_back(v);
    }
    if (auto v = e->Bool("slowest_actuator")) c.eval_slowest_actuator = *v;
    if (c.eval_slowest_actuator && (!c.randomize.lag || c.randomize.lag->second <= 0 || !c.randomize.delay ||
                                     c.randomize.delay->second <= 0)) {
      throw InputError(e->Where("slowest_actuator") +
                       ": expected randomize: {lag: [min, max], delay: [min, max]} to say which actuator is the slowest");
    }
    e->Finish();
  }
}


void ReadDdpg(YamlMap& top, TrainConfig& c) {
  if (auto d = top.Map("ddpg")) {
    ReadLayers(*d, &c.ddpg.hidden);
    Set(*d, "activation", &c.ddpg.activation);
    Set(*d, "actor_lr", 1e-7, 1.0, &c.ddpg.actor_lr);
    Set(*d, "critic_lr", 1e-7, 1.0, &c.ddpg.critic_lr);
    Set(*d, "optimizer", &c.ddpg.optimizer);
    Set(*d, "momentum", 0.0, 0.9999, &c.ddpg.momentum);
    Set(*d, "critic_l2", 0.0, 1.0, &c.ddpg.critic_l2);
    Set(*d, "clip_norm", 0.0, 1e6, &c.ddpg.clip_norm);
    Set(*d, "gamma", 0.0, 0.9999, &c.ddpg.gamma);
    Set(*d, "tau", 1e-6, 1.0, &c.ddpg.tau);
    Set(*d, "batch", 1, 65536, &c.ddpg.batch);
    Set(*d, "buffer", 1, 100000000, &c.ddpg.buffer);
    Set(*d, "learning_starts", 1, 100000000, &c.ddpg.learning_starts);
    Set(*d, "train_every", 1, 1000, &c.ddpg.train_every);
    Set(*d, "noise", &c.ddpg.noise);
    Set(*d, "noise_sigma", 0.0, 2.0, &c.ddpg.noise_sigma);
    Set(*d, "ou_theta", 0.0, 1.0, &c.ddpg.ou_theta);
    Set(*d, "reward_scale", 1e-6, 1e6, &c.ddpg.reward_scale);
    if (auto v = d->Bool("twin_critics")) c.ddpg.twin_critics = *v;
    Set(*d, "policy_delay", 1, 1000, &c.ddpg.policy_delay);
    Set(*d, "target_noise", 0.0, 2.0, &c.ddpg.target_noise);
    Set(*d, "target_noise_clip", 0.0, 2.0, &c.ddpg.target_noise_clip);
    if (auto v = d->Bool("mirror"); v && *v) {
      Eigen::VectorXf signs;
      if (!ObservationMirror(ObservationFor(c.algorithm), &signs)) {
        throw InputError(d->Where("mirror") + ": expected false for " + c.algorithm +
                         " (its observation is in the global frame and has no mirror image)");
      }
      c.ddpg.mirror_obs.assign(signs.data(), signs.data() + signs.size());
      c.ddpg.mirror_act = {-1.0f};  // the steering residual
    }
    if (d->Has("residual_range")) {
      if (ResidualBaseFor(c.algorithm) == ResidualBase::kFeedForward) {
        throw InputError(d->Where("residual_range") + ": only for a residual on an MPC (ddpg_mpc); " + c.algorithm +
                         "'s residual on the feed-forward has its fixed range");
      }
      Set(*d, "residual_range", 0.001, 0.5, &c.ddpg.residual_range);
    }
    d->Finish();
  }
}


void ReadPpo(YamlMap& top, TrainConfig& c) {
  if (auto p = top.Map("ppo")) {
    ReadLayers(*p, &c.ppo.hidden);
    Set(*p, "activation", &c.ppo.activation);
    Set(*p, "rollout", 1, 10000000, &c.ppo.rollout);
    Set(*p, "epochs", 1, 1000, &c.ppo.epochs);
    Set(*p, "minibatch", 1, 10000000, &c.ppo.minibatch);
    Set(*p, "lr", 1e-7, 1.0, &c.ppo.lr);
    Set(*p, "gamma", 0.0, 0.9999, &c.ppo.gamma);
    Set(*p, "lambda", 0.0, 1.0, &c.ppo.lambda);
    Set(*p, "clip", 1e-6, 0.9999, &c.ppo.clip);
    Set(*p, "vf_coef", 1e-6, 1e6, &c.ppo.vf_coef);
    Set(*p, "ent_coef", 0.0, 1e6, &c.ppo.ent_coef);
    Set(*p, "max_grad_norm", 0.0, 1e6, &c.ppo.max_grad_norm);
    Set(*p, "init_log_std", -9.99, 1.99, &c.ppo.init_log_std);
    p->Finish();
  }
}

void ReadReward(YamlMap& top, TrainConfig& c) {
  if (auto r = top.Map("reward")) {
    // Weights of plugin/tracking/reward.h; unknown keys are errors, as everywhere.
    for (auto [key, weight] : std::initializer_list<std::pair<const char*, double*>>{
             {"lateral", &c.reward.l}, {"lateral_rate", &c.reward.l_dot}, {"lateral_accel", &c.reward.l_ddot},
             {"heading", &c.reward.heading}, {"progress", &c.reward.progress}, {"steer_rate", &c.reward.steer_rate},
             {"jerk", &c.reward.jerk}, {"collision", &c.reward.collision}, {"off_road", &c.reward.off_road}}) {
      Set(*r, key, 0.0, 1e6, weight);
    }
    r->Finish();
  }
}

}  // namespace

TrainConfig LoadTrainConfig(const std::string& path) {
  TrainConfig c;
  YamlMap top = YamlMap::LoadFile(path);
  const auto base = std::filesystem::path(path).parent_path();
  const ControllerInfo& info = ReadAlgorithm(top, c);
  ReadSplits(top, base, c);
  ReadSchedule(top, c);
  ReadConditions(top, c);
  // A section for the other family would be read and silently never used.
  const bool ppo = IsPpo(c.algorithm);
  if (top.Has(ppo ? "ddpg" : "ppo")) {
    throw InputError(top.Where(ppo ? "ddpg" : "ppo") + ": not used by " + c.algorithm + "; expected a " +
                     (ppo ? "ppo" : "ddpg") + ": section (or none)");
  }
  if (info.algorithm == "td3") c.ddpg = DdpgConfig::Td3();
  ReadDdpg(top, c);
  if (info.residual_base != ResidualBase::kFeedForward) c.ddpg.base = ResidualBaseName(info.residual_base);
  ReadPpo(top, c);
  ReadReward(top, c);
  c.ddpg.seed = c.ppo.seed = c.seed;
  try {
    c.ddpg.Validate();
  } catch (const InputError& e) {
    throw InputError(path + ": ddpg." + e.what());
  }
  try {
    c.ppo.Validate();
  } catch (const InputError& e) {
    throw InputError(path + ": ppo." + e.what());
  }
  top.Finish();
  return c;
}

TrainConfig LoadTrainConfig(const TrainOptions& o) {
  TrainConfig c = LoadTrainConfig(o.config);
  if (!o.plant.empty()) c.plant = ParsePlant(o.plant);
  if (o.steps > 0) c.steps = o.steps;
  if (o.egos > 0) c.egos = o.egos;
  if (o.overlap) c.overlap = true;
  if (c.egos > 1 && IsPpo(c.algorithm)) {
    throw InputError("--egos " + std::to_string(c.egos) + ": expected 1 for " + c.algorithm +
                     " (several egos in one SUMO train the off-policy algorithms: ddpg, td3, ddpg_cartesian)");
  }
  if (c.overlap && IsPpo(c.algorithm)) {
    throw InputError("--overlap: not for " + c.algorithm +
                     " (learning beside collection is for the off-policy algorithms: ddpg, td3, ddpg_cartesian)");
  }
  return c;
}

void CheckTrainConfig(const std::string& path) { (void)LoadTrainConfig(path); }

std::string PlantKey(const std::optional<VehicleModel::Kind>& plant) { return plant ? PlantName(*plant) : "scenario"; }

std::string SelectionKey(const TrainConfig& c) {
  std::string speeds;
  for (double v : c.eval_speeds) speeds += (speeds.empty() ? "" : ",") + Num(v);
  std::string key = "speeds " + (speeds.empty() ? std::string("own") : speeds + " m/s") + ", actuator own";
  if (c.eval_slowest_actuator) {
    key += " and lag " + Num(c.randomize.lag->second) + " s / delay " + Num(c.randomize.delay->second) + " s";
  }
  return key;
}

}  // namespace ft
