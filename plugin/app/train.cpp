#include "plugin/app/train.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <optional>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>
#include <sys/prctl.h>
#include <unistd.h>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/parse.h"
#include "common/temp_files.h"
#include "plugin/app/commands.h"
#include "plugin/app/isolated.h"
#include "plugin/app/sumo_aborts.h"
#include "plugin/app/worker_child.h"
#include "plugin/parallel/mpi_world.h"
#include "plugin/scenario/sumo_env.h"
#include "plugin/scenario/yaml_reader.h"
#include "policy/controller_factory.h"
#include "policy/controller_registry.h"
#include "policy/learned/learned_controller.h"
#include "policy/learning/train_loop.h"

namespace ft {
namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

SumoAbortLedger g_aborts;  // the seeds SUMO died in (this process's copy; see sumo_aborts.h)
std::uint64_t AdmitSeed(std::uint64_t seed) { return g_aborts.Admit(seed); }

struct TrainConfig {
  std::string algorithm = "ddpg";
  std::vector<Scenario> scenarios, eval_scenarios;  ///< training and validation
  std::vector<Scenario> test_scenarios;             ///< held out: loaded only to check they share no net
  long long steps = 100000;
  long long checkpoint_every = 10000;
  long long eval_every = 20000;
  std::uint64_t seed = 1;
  Randomisation randomisation;
  DdpgConfig ddpg;
  PpoConfig ppo;
  RewardWeights reward;
  std::optional<VehicleModel::Kind> plant;  ///< `plant` (or --plant): else each scenario's ego.plant
  int egos = 1;  ///< egos exploring at once in one SUMO (off-policy algorithms)
  bool overlap = false;  ///< learn on a second thread while the next step is collected (off-policy, one process)
  /// The selection's conditions (`eval:`): each validation scenario once per speed (empty = its own) and
  /// actuator (its own, and with `slowest_actuator` also the maxima of randomize's lag and delay).
  std::vector<double> eval_speeds;
  bool eval_slowest_actuator = false;
};

std::pair<double, double> Range(YamlMap& m, const std::string& key, double lo, double hi) {
  auto v = m.StringList(key);
  if (!v) return {-1.0, -1.0};
  if (v->size() != 2) throw InputError(m.Where(key) + ": expected [min, max]");
  double a = 0, b = 0;
  if (!ParseFinite((*v)[0], &a) || !ParseFinite((*v)[1], &b)) throw InputError(m.Where(key) + ": expected two numbers");
  if (!(a >= lo && b <= hi && a <= b)) {
    throw InputError(m.Where(key) + ": expected lo <= hi within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return {a, b};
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

TrainConfig LoadConfig(const std::string& path) {
  TrainConfig c;
  YamlMap top = YamlMap::LoadFile(path);
  const auto base = std::filesystem::path(path).parent_path();
  c.algorithm = top.String("algorithm").value_or("ddpg");
  // The learned controllers of the registry are what train can make.
  const ControllerInfo* info = ControllerRegistry::Global().Find(c.algorithm);
  if (!info || !info->learned()) {
    std::string learned;
    for (const std::string& name : LearnedControllerNames()) learned += (learned.empty() ? "" : ", ") + name;
    throw InputError(top.Where("algorithm") + ": expected one of " + learned + ", got '" + c.algorithm + "'");
  }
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
  if (auto r = top.Map("randomize")) {
    c.randomisation.speed = Range(*r, "speed", 0.5, 70.0);
    c.randomisation.lag = Range(*r, "lag", 0.0, 5.0);
    c.randomisation.delay = Range(*r, "delay", 0.0, 5.0);
    Set(*r, "slow_share", 0.0, 1.0, &c.randomisation.slow_share);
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
    if (c.eval_slowest_actuator && (c.randomisation.lag.second <= 0 || c.randomisation.delay.second <= 0)) {
      throw InputError(e->Where("slowest_actuator") +
                       ": expected randomize: {lag: [min, max], delay: [min, max]} to say which actuator is the slowest");
    }
    e->Finish();
  }
  // A section for the other family would be read and silently never used.
  const bool ppo = IsPpo(c.algorithm);
  if (top.Has(ppo ? "ddpg" : "ppo")) {
    throw InputError(top.Where(ppo ? "ddpg" : "ppo") + ": not used by " + c.algorithm + "; expected a " +
                     (ppo ? "ppo" : "ddpg") + ": section (or none)");
  }
  if (info->algorithm == "td3") c.ddpg = DdpgConfig::Td3();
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
    d->Finish();
  }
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

// What state.json says: the best evaluation so far, the plant trained on and the validation's conditions
// ("" when it does not say).
struct SavedState {
  double best_rmse = INFINITY;
  std::string plant, selection;
  std::set<std::uint64_t> sumo_aborts;  ///< seeds of the episodes SUMO died in
  long long rank_aborts = 0;             ///< under mpirun, the SUMO aborts of the ranks > 0
};

// state.json's `sumo_aborts`: the seeds of the episodes SUMO died in.
std::set<std::uint64_t> AbortedSeeds(const nlohmann::json& state) {
  std::set<std::uint64_t> seeds;
  const auto a = state.find("sumo_aborts");
  if (a != state.end() && a->is_array()) {
    for (const auto& seed : *a) {
      if (seed.is_number_unsigned()) seeds.insert(seed.get<std::uint64_t>());
    }
  }
  return seeds;
}

SavedState ReadState(const std::filesystem::path& state) {
  std::ifstream in(state);
  if (!in) return {};
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    SavedState out;
    const auto it = j.find("best_eval_lateral_rmse_m");
    if (it != j.end() && it->is_number()) out.best_rmse = it->get<double>();
    const auto p = j.find("plant");
    if (p != j.end() && p->is_string()) out.plant = p->get<std::string>();
    const auto e = j.find("selection");
    if (e != j.end() && e->is_string()) out.selection = e->get<std::string>();
    out.sumo_aborts = AbortedSeeds(j);
    const auto r = j.find("rank_sumo_aborts");
    if (r != j.end() && r->is_number_integer()) out.rank_aborts = r->get<long long>();
    return out;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(state.string() + ": not a training state file (" + e.what() + ")");
  }
}

// The plant a training drives, as state.json records it: "scenario" = each scenario's ego.plant.
std::string PlantKey(const std::optional<VehicleModel::Kind>& plant) { return plant ? PlantName(*plant) : "scenario"; }

// The validation's conditions (`eval:`), as state.json records them: what the best RMSE was measured on.
std::string SelectionKey(const TrainConfig& c) {
  std::string speeds;
  char buf[64];
  for (double v : c.eval_speeds) {
    std::snprintf(buf, sizeof buf, "%s%g", speeds.empty() ? "" : ",", v);
    speeds += buf;
  }
  std::string key = "speeds " + (speeds.empty() ? std::string("own") : speeds + " m/s") + ", actuator own";
  if (c.eval_slowest_actuator) {
    std::snprintf(buf, sizeof buf, " and lag %g s / delay %g s", c.randomisation.lag.second, c.randomisation.delay.second);
    key += buf;
  }
  return key;
}

// The log's header and its rows up to `steps` (the checkpoint's), or `fresh` when there is no log.
std::string LogUpTo(const std::filesystem::path& log, long long steps, const std::string& fresh) {
  std::ifstream in(log);
  if (!in) return fresh;
  std::string out, line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      out = line + "\n";
      header = false;
      continue;
    }
    long long row_steps = 0;
    if (std::sscanf(line.c_str(), "%lld,", &row_steps) == 1 && row_steps <= steps) out += line + "\n";
  }
  return out.empty() ? fresh : out;
}

std::string Duration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, (static_cast<int>(s) / 60) % 60);
  return buf;
}

// Parallel rollouts, one round at a time: rank 0 broadcasts the round's size and the behaviour policy,
// every rank explores its share with its own libsumo, rank 0 learns from its own share as it goes and then
// from each other rank's transitions in rank order. A fixed schedule: the same seed and number of ranks
// give the same training, and rounds end on checkpoint boundaries so --resume continues exactly.
constexpr long long kStepsPerRankRound = 1000;

// The validation RMSE a run that failed counts (m): more than any completed run of a usable policy.
constexpr double kFailedRunRmse = 1.0;

std::uint64_t RankSeed(std::uint64_t seed, int rank, long long steps_done) {
  // Kept below 2^31 (SUMO's --seed is an int); rank 0 keeps the single-process sequence.
  if (rank == 0) return seed;
  return (seed + static_cast<std::uint64_t>(steps_done) + 0x5bd1e995ULL * static_cast<std::uint64_t>(rank)) % 0x7fffffffULL;
}

// A rank's exploration noise, drawn apart from the episode seeds it is mixed from.
constexpr std::uint64_t kNoiseSeedMix = 0x9e3779b97f4a7c15ULL;

// An agent that only acts (a rollout rank's, or the overlapped loop's behaviour): no replay worth the memory.
DdpgConfig ActingConfig(DdpgConfig c) {
  c.buffer = c.learning_starts = c.batch;
  return c;
}

// More SUMO aborts than this in one training mean something other than SUMO's bad luck on a few episodes.
constexpr int kMaxAborts = 100;

// Where SUMO is a TraCI server (rank 0 under mpirun, or `--backend traci`), SUMO dying (an assertion, a
// crash) fails a call instead of ending the process. When `failure` is that: records the episode SUMO died in (the ledger
// replaces it from now on), says so, leaves `session` ready to start a new SUMO and returns true.
bool AbsorbSumoAbort(Session& session, const MpiWorld& world, const RuntimeFailure& failure) {
  if (!RecoverFromDeadSumo(session)) return false;
  const std::uint64_t seed = g_aborts.current();
  if (g_aborts.aborted().size() + 1 >= kMaxAborts) {
    throw RuntimeFailure(std::string(failure.what()) + "; stopped after " + std::to_string(kMaxAborts) + " SUMO aborts");
  }
  g_aborts.Add(seed);
  std::fprintf(stderr, "\ntrain      SUMO abort on rank %d in the episode seeded %llu: counted as failed; SUMO started again (%s)\n",
               world.rank(), static_cast<unsigned long long>(seed), failure.what());
  return true;
}

// `work()` again until no SUMO dies in it, `retry()` before each new try: the same inputs and the same
// replaced episodes give the same result, so the training stays deterministic.
template <class Work, class Retry>
auto SurvivingSumo(Session& session, const MpiWorld& world, Work work, Retry retry) {
  for (;;) {
    try {
      return work();
    } catch (const RuntimeFailure& e) {
      if (!AbsorbSumoAbort(session, world, e)) throw;
      retry();
    }
  }
}

// A rank > 0's rounds: rank 0 broadcasts {steps in the round, steps done, cut} (0 steps = stop) and the
// behaviour state; `collect(seed, round steps, cut, behaviour)` explores this rank's part from the
// episode in progress (a fresh one when cut) and returns it packed for rank 0, which gets the SUMO aborts
// the rank survived in it (the seeds its ledger gained) appended last.
using RoundCollect = std::function<std::vector<double>(std::uint64_t seed, long long total, bool cut,
                                                       const std::vector<double>& behaviour)>;
void ServeRounds(const MpiWorld& world, std::uint64_t base_seed, const RoundCollect& collect) {
  std::vector<long long> control;
  std::vector<double> behaviour;
  for (;;) {
    world.Broadcast(&control);
    if (control.at(0) == 0) break;
    world.Broadcast(&behaviour);
    const size_t aborted = g_aborts.aborted().size();
    std::vector<double> reply = collect(RankSeed(base_seed, world.rank(), control[1]), control[0], control.at(2) != 0, behaviour);
    reply.push_back(static_cast<double>(g_aborts.aborted().size() - aborted));
    world.Send(reply, 0);
  }
}

// Rank 0's side of the above: takes the abort count off a rank's reply.
long long TakeAborts(std::vector<double>* reply, int rank) {
  if (reply->empty()) throw RuntimeFailure("rank " + std::to_string(rank) + " sent no round");
  const auto aborts = static_cast<long long>(reply->back());
  reply->pop_back();
  return aborts;
}

// A rank's packed transitions with, last, its episodes ended and the last one's return (for the log).
std::vector<double> WithReturn(const LoopStats& stats, std::vector<double> packed) {
  packed.push_back(static_cast<double>(stats.episodes));
  packed.push_back(stats.last_return);
  return packed;
}

// Off-policy rounds on several ranks are collected by the ranks > 0 alone, rank `rank`'s part of `total`
// this: rank 0 only learns, from the previous round's transitions while the others collect the next.
long long CollectorShare(long long total, int rank, int ranks) {
  const long long collectors = ranks - 1;
  return total / collectors + (rank <= total % collectors ? 1 : 0);
}

// Rank 0 opens a round: its size, where training stands, whether the episodes in progress end, and the
// behaviour state to act with.
void StartRound(const MpiWorld& world, long long steps, long long steps_done, bool cut, const Eigen::VectorXd& behaviour) {
  std::vector<long long> control{steps, steps_done, cut ? 1 : 0};
  world.Broadcast(&control);
  std::vector<double> state(behaviour.data(), behaviour.data() + behaviour.size());
  world.Broadcast(&state);
}

// The backend rank 0 (or the only process) drives its SUMO with: under mpirun always TraCI, so that rank 0,
// which holds the training, survives its SUMO dying (it drives only the validation, and PPO's share).
Backend LearnerBackend(const TrainOptions& o, const MpiWorld& world) {
  if (world.parallel()) return Backend::kTraci;
  return o.backend.empty() ? Backend::kLibsumo : ParseBackend(o.backend);
}

// A rank > 0's collection: its SUMO, environment and acting agent, and the episode in progress from one
// round to the next. Built where that SUMO runs: in the rank (TraCI) or in the rank's worker child.
class RankCollector {
 public:
  RankCollector(const TrainConfig& cfg, Backend backend, int rank, int ranks)
      : rank_(rank), ranks_(ranks), session_(CreateSession(backend)) {
    const ObservationKind kind = ObservationFor(cfg.algorithm);
    // The one-ego environment only where it drives (with several egos the fleet does: no net loaded twice).
    if (IsPpo(cfg.algorithm) || cfg.egos == 1) {
      env_ = std::make_unique<SumoEnvironment>(*session_, cfg.scenarios, kind, cfg.randomisation, cfg.reward, cfg.plant);
      env_->set_seed_filter(AdmitSeed);
    }
    if (IsPpo(cfg.algorithm)) {
      ppo_ = std::make_unique<Ppo>(ObservationSize(kind), 1, cfg.ppo);
      return;
    }
    ddpg_ = std::make_unique<Ddpg>(ObservationSize(kind), 1, ActingConfig(cfg.ddpg));
    if (cfg.egos > 1) {
      fleet_ = std::make_unique<SumoFleetEnvironment>(*session_, cfg.scenarios, kind, cfg.randomisation, cfg.reward,
                                                      cfg.plant, cfg.egos);
      fleet_->set_seed_filter(AdmitSeed);
    }
  }
  ~RankCollector() {
    try {
      session_->Close();
    } catch (const RuntimeFailure&) {  // a SUMO that died has nothing to close
    }
  }

  /// This rank's part of a round of `total` steps (one PPO iteration's share, or the off-policy collectors'
  /// share), acting with `behaviour` from the episode in progress (a fresh one when `cut`).
  std::vector<double> Collect(std::uint64_t seed, long long total, bool cut, const std::vector<double>& behaviour) {
    const Eigen::Map<const Eigen::VectorXd> b(behaviour.data(), static_cast<Eigen::Index>(behaviour.size()));
    if (cut) {
      cursor_.Cut();
      vec_cursor_.Cut();
    }
    if (ppo_) {
      // On-policy: each round is one PPO iteration, collected with the policy the learner just broadcast.
      ppo_->SetBehaviourState(b);
      ppo_->Reseed(seed ^ kNoiseSeedMix);
      std::uint64_t episodes = 0;
      return PackRollout(ppo_->Collect(*env_, seed, static_cast<int>(total / ranks_), &episodes, &cursor_));
    }
    ddpg_->SetBehaviourState(b);
    ddpg_->ReseedNoise(seed ^ kNoiseSeedMix);
    const long long steps = CollectorShare(total, rank_, ranks_);
    std::vector<double> packed;
    const LoopStats stats = fleet_ ? CollectOffPolicyVec(*ddpg_, *fleet_, steps, seed, &packed, &vec_cursor_)
                                   : CollectOffPolicy(*ddpg_, *env_, steps, seed, &packed, &cursor_);
    return WithReturn(stats, std::move(packed));
  }
  Session& session() { return *session_; }

 private:
  const int rank_, ranks_;
  std::unique_ptr<Session> session_;
  std::unique_ptr<SumoEnvironment> env_;
  std::unique_ptr<SumoFleetEnvironment> fleet_;
  std::unique_ptr<Ppo> ppo_;
  std::unique_ptr<Ddpg> ddpg_;
  EpisodeCursor cursor_;
  VecCursor vec_cursor_;
};

// A round's request to a rank's worker child, and its reply: doubles as bytes (both ends are this binary).
std::string Bytes(const std::vector<double>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}
std::vector<double> Doubles(const std::string& bytes) {
  std::vector<double> v(bytes.size() / sizeof(double));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
  return v;
}

// A rank > 0 over libsumo: its SUMO runs in a worker child of the rank, which SUMO dying ends instead of
// the rank; the rank records the episode it died in (posted on a shared page, as in SuperviseLearner),
// starts a new child, which replaces that episode, and asks for the round's share again.
void ServeRoundsInWorker(const MpiWorld& world, const TrainConfig& cfg) {
  AbortBoard* board = NewSharedAbortBoard();
  WorkerChild worker([&] {
    g_aborts.set_board(board);
    auto collector = std::make_shared<RankCollector>(cfg, Backend::kLibsumo, world.rank(), world.size());
    return [collector](const std::string& request) {
      const std::vector<double> r = Doubles(request);  // seed, total, cut, behaviour...
      return Bytes(collector->Collect(static_cast<std::uint64_t>(r.at(0)), static_cast<long long>(r.at(1)), r.at(2) != 0,
                                      std::vector<double>(r.begin() + 3, r.end())));
    };
  });
  ServeRounds(world, cfg.seed, [&](std::uint64_t seed, long long total, bool cut, const std::vector<double>& behaviour) {
    for (bool fresh = cut;; fresh = true) {
      std::vector<double> request{static_cast<double>(seed), static_cast<double>(total), fresh ? 1.0 : 0.0};
      request.insert(request.end(), behaviour.begin(), behaviour.end());
      if (const std::optional<std::string> reply = worker.Call(Bytes(request))) return Doubles(*reply);
      const IsolatedOutcome& how = worker.ended();
      const std::string rank = "rank " + std::to_string(world.rank());
      if (!how.crashed()) throw RuntimeFailure(rank + ": its SUMO process ended (" + how.Describe() + ")");
      if (board->driving == 0) throw RuntimeFailure(rank + ": its SUMO process crashed (" + how.Describe() + ") before it drove an episode");
      const std::uint64_t died_in = board->seed;
      if (g_aborts.aborted().count(died_in) > 0 || g_aborts.aborted().size() + 1 >= kMaxAborts) {
        throw RuntimeFailure(rank + ": its SUMO process crashed (" + how.Describe() + ") again in the episode seeded " +
                             std::to_string(died_in) + " after " + std::to_string(g_aborts.aborted().size()) + " SUMO aborts");
      }
      g_aborts.Add(died_in);  // the next child, forked from here, replaces it
      board->driving = 0;     // until that child admits its first episode
      std::fprintf(stderr, "\ntrain      SUMO abort on %s in the episode seeded %llu: counted as failed; SUMO started again (%s)\n",
                   rank.c_str(), static_cast<unsigned long long>(died_in), how.Describe().c_str());
    }
  });
}

// A rank > 0: acts with the broadcast policy and sends what it drove until rank 0 says stop.
void RunRolloutRank(const MpiWorld& world, const TrainConfig& cfg, const TrainOptions& o) {
  // mpirun passes SIGINT/SIGTERM to every rank; the learner decides when to stop and says so.
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  if (o.backend.empty() || ParseBackend(o.backend) == Backend::kLibsumo) return ServeRoundsInWorker(world, cfg);
  // Over TraCI SUMO is a process already: its death is a failed call, survived in the rank.
  RankCollector collector(cfg, Backend::kTraci, world.rank(), world.size());
  ServeRounds(world, cfg.seed, [&](std::uint64_t seed, long long total, bool cut, const std::vector<double>& behaviour) {
    bool fresh = cut;
    return SurvivingSumo(
        collector.session(), world, [&] { return collector.Collect(seed, total, fresh, behaviour); },
        [&] { fresh = true; });
  });
}

// Rank 0 (or the only process): the agent, its environment and its output folder (checkpoint, best policy,
// state, log), one round of collection and learning at a time.
class Learner {
 public:
  Learner(const TrainOptions& o, const TrainConfig& cfg, const MpiWorld& world)
      : cfg_(cfg), world_(world), out_(o.out), session_(CreateSession(LearnerBackend(o, world))),
        kind_(ObservationFor(cfg.algorithm)), env_(*session_, cfg.scenarios, kind_, cfg.randomisation, cfg.reward, cfg.plant) {
    if (IsPpo(cfg.algorithm)) {
      ppo_ = std::make_unique<Ppo>(env_.obs_dim(), 1, cfg.ppo);
    } else {
      ddpg_ = std::make_unique<Ddpg>(env_.obs_dim(), 1, cfg.ddpg);
      if (cfg.overlap && !world.parallel()) behaviour_ = std::make_unique<Ddpg>(env_.obs_dim(), 1, ActingConfig(cfg.ddpg));
      if (cfg.egos > 1 && !world.parallel()) {  // under mpirun rank 0 only learns
        fleet_ = std::make_unique<SumoFleetEnvironment>(*session_, cfg.scenarios, kind_, cfg.randomisation, cfg.reward,
                                                        cfg.plant, cfg.egos);
        fleet_->set_seed_filter(AdmitSeed);
      }
    }
    env_.set_seed_filter(AdmitSeed);
  }

  long long steps() const { return ppo_ ? ppo_->steps() : ddpg_->steps(); }
  double best_rmse() const { return best_rmse_; }
  Session& session() { return *session_; }

  void Resume() {
    // Another plant would continue a different training under the same name.
    const SavedState saved = ReadState(State());
    if (!saved.plant.empty() && saved.plant != PlantKey(cfg_.plant)) {
      throw InputError(out_.string() + ": trained on the " + saved.plant + " plant, and this run asks for " +
                       PlantKey(cfg_.plant) + " (the config's plant or --plant); resume with the same one");
    }
    // Another selection would compare its figures with a best measured on other runs.
    if (!saved.selection.empty() && saved.selection != SelectionKey(cfg_)) {
      throw InputError(out_.string() + ": best.ckpt was chosen at " + saved.selection + ", and this run asks for " +
                       SelectionKey(cfg_) + " (the config's eval:); resume with the same one");
    }
    // The checkpoint is the commit point (written last): the log may hold rows past it, which the
    // resumed run will write again, and a killed write may have left a temporary file.
    for (const auto& f : {Ckpt(), Best(), State(), Log()}) RemoveAtomicLeftovers(f);
    for (const std::uint64_t seed : saved.sumo_aborts) g_aborts.Add(seed);
    rank_aborts_ = saved.rank_aborts;
    if (ppo_) ppo_->Load(Ckpt());
    else ddpg_->Load(Ckpt());
    best_rmse_ = saved.best_rmse;
    csv_ = LogUpTo(Log(), steps(), csv_);
    std::fprintf(stderr, "train      resuming %s at step %lld\n", out_.c_str(), steps());
  }

  void Save() {
    Drain();
    // The episodes in progress are not in the checkpoint: they end here, so a resume from it repeats
    // exactly what the uninterrupted run does next.
    CutEpisodes();
    WriteFileAtomic(Log(), csv_);
    SaveState();
    if (ppo_) ppo_->Save(Ckpt());
    else ddpg_->Save(Ckpt());
  }

  /// One round: `chunk` steps of experience (this rank's and the others') learnt from. With several ranks
  /// off-policy, the round in flight is learnt from instead (the others collected it while rank 0 learnt
  /// the one before), and `next(steps after it)` sizes the round they collect meanwhile (0: none, the
  /// training cuts or stops there).
  template <class Next>
  void Round(long long chunk, Next next) {
    const long long ranks = world_.size();
    if (ppo_ && ranks == 1) {
      last_return_ = ppo_->Iterate(env_, cfg_.seed, &cursor_);
    } else if (ppo_) {
      // One PPO iteration split across the ranks: the same rollout length as one process.
      const long long rollout = cfg_.ppo.rollout;
      StartRound(world_, rollout, steps(), cut_, ppo_->BehaviourState());
      cut_ = false;
      std::vector<PpoRollout> parts;
      const int own = static_cast<int>(rollout - (ranks - 1) * (rollout / ranks));
      parts.push_back(SurvivingSumo(
          *session_, world_, [&] { return ppo_->Collect(env_, cfg_.seed, own, nullptr, &cursor_); },
          [&] { cursor_.Cut(); }));
      for (int r = 1; r < ranks; ++r) {
        world_.Receive(&packed_, r);
        rank_aborts_ += TakeAborts(&packed_, r);
        parts.push_back(UnpackRollout(packed_, env_.obs_dim(), env_.act_dim()));
      }
      last_return_ = ppo_->Learn(parts);
    } else if (ranks == 1) {
      const LoopStats own = OwnShare(chunk);
      if (own.episodes > 0) last_return_ = own.last_return;
    } else {
      if (inflight_ == 0) Start(chunk);
      std::vector<std::vector<double>> parts(static_cast<size_t>(ranks));
      long long arrived = 0;
      for (int r = 1; r < ranks; ++r) {
        std::vector<double>& part = parts[static_cast<size_t>(r)];
        world_.Receive(&part, r);
        rank_aborts_ += TakeAborts(&part, r);
        if (part.size() < 2) throw RuntimeFailure("rank " + std::to_string(r) + " sent no round");
        if (part[part.size() - 2] > 0) last_return_ = part.back();
        part.resize(part.size() - 2);
        arrived += static_cast<long long>(part.size()) / PackedTransitionSize(env_.obs_dim(), env_.act_dim());
      }
      inflight_ = 0;
      // The next round is collected with the policy as it is now, while this one is learnt.
      if (const long long n = next(steps() + arrived); n > 0) Start(n);
      for (int r = 1; r < ranks; ++r) ObservePacked(*ddpg_, parts[static_cast<size_t>(r)], env_.obs_dim(), env_.act_dim());
    }
  }

  /// Learns the round in flight, if any (before a save, or when stopping early).
  void Drain() {
    if (inflight_ == 0) return;
    Round(0, [](long long) { return 0LL; });
  }

  /// The validation; keeps the best policy so far. Returns {return, lateral RMSE}: means over every
  /// scenario and condition of `eval:`, a run that ended off the road or in a collision counting
  /// kFailedRunRmse, as a truncated run's RMSE says nothing of the road it did not drive.
  std::pair<double, double> Evaluate() {
    CutEpisodes();  // the evaluation drives in the same SUMO
    const std::vector<Scenario>& list = cfg_.eval_scenarios.empty() ? cfg_.scenarios : cfg_.eval_scenarios;
    if (validation_.empty()) {
      // Built once: each holds its scenarios' nets and references, the same for every evaluation.
      const std::vector<double> own_speed{0.0};
      for (double v : cfg_.eval_speeds.empty() ? own_speed : cfg_.eval_speeds) {
        Randomisation c;
        c.speed = {v, v};
        validation_.push_back(std::make_unique<SumoEnvironment>(*session_, list, kind_, c, cfg_.reward, cfg_.plant));
        validation_.back()->set_seed_filter(AdmitSeed);
        if (cfg_.eval_slowest_actuator) {
          c.lag = {cfg_.randomisation.lag.second, cfg_.randomisation.lag.second};
          c.delay = {cfg_.randomisation.delay.second, cfg_.randomisation.delay.second};
          validation_.push_back(std::make_unique<SumoEnvironment>(*session_, list, kind_, c, cfg_.reward, cfg_.plant));
          validation_.back()->set_seed_filter(AdmitSeed);
        }
      }
    }
    double rmse = 0.0, total = 0.0;
    for (size_t k = 0; k < validation_.size(); ++k) {
      SumoEnvironment& eval = *validation_[k];
      for (size_t i = 0; i < list.size(); ++i) {
        bool failed = false;
        try {
          Eigen::VectorXd obs = eval.ResetScenario(i, 1000000 + i + 1000 * k);  // each scenario once per condition
          for (;;) {
            const EnvStep st = eval.Step(ppo_ ? ppo_->Act(obs) : ddpg_->Act(obs, false));
            total += st.reward;
            obs = st.obs;
            failed = st.terminated;
            if (st.terminated || st.truncated) break;
          }
        } catch (const RuntimeFailure& e) {
          if (!AbsorbSumoAbort(*session_, world_, e)) throw;
          failed = true;  // the run SUMO died in counts as failed; the next one starts a new SUMO
        }
        rmse += failed ? kFailedRunRmse : eval.current().CurrentMetrics().lateral_rmse_m;
      }
    }
    const auto runs = static_cast<double>(list.size() * validation_.size());
    rmse /= runs;
    if (rmse < best_rmse_) {
      best_rmse_ = rmse;
      if (ppo_) ppo_->Save(Best());
      else ddpg_->SavePolicy(Best());
      SaveState();  // so a resume after a crash knows what best.ckpt holds
    }
    return {total / runs, rmse};
  }

  void LogRow(double wall, double rate, double eval_return, double eval_rmse, bool progress) {
    char row[256];
    std::snprintf(row, sizeof row, "%lld,%.1f,%.0f,%.3f,%.3f,%.5f,%lld\n", steps(), wall, rate, last_return_, eval_return,
                  eval_rmse, Aborts());
    csv_ += row;
    if (!progress) return;
    // PPO learns whole rollouts, so its last one may end past cfg.steps: the bar stays full.
    const int filled = std::clamp(static_cast<int>(30.0 * static_cast<double>(steps()) / static_cast<double>(cfg_.steps)), 0, 30);
    const double left = static_cast<double>(std::max(0LL, cfg_.steps - steps()));
    const long long aborts = Aborts();
    std::fprintf(stderr, "\r[%s%s] %lld/%lld steps  %.0f steps/s  ETA %s  return %.1f  best eval rmse %.3f m%s ",
                 std::string(static_cast<size_t>(filled), '#').c_str(), std::string(static_cast<size_t>(30 - filled), ' ').c_str(),
                 steps(), cfg_.steps, rate, Duration(left / std::max(rate, 1e-9)).c_str(),
                 last_return_, best_rmse_, aborts > 0 ? ("  SUMO aborts " + std::to_string(aborts)).c_str() : "");
  }

 private:
  std::filesystem::path Ckpt() const { return out_ / "checkpoint.ckpt"; }
  std::filesystem::path Best() const { return out_ / "best.ckpt"; }
  std::filesystem::path State() const { return out_ / "state.json"; }
  std::filesystem::path Log() const { return out_ / "log.csv"; }

  // SUMO aborts so far: this process's (the seeds it replaces) and, under mpirun, the other ranks'.
  long long Aborts() const { return static_cast<long long>(g_aborts.aborted().size()) + rank_aborts_; }

  void CutEpisodes() {
    cursor_.Cut();
    vec_cursor_.Cut();
    cut_ = true;
  }

  void Start(long long steps) {
    StartRound(world_, steps, this->steps(), cut_, ddpg_->BehaviourState());
    cut_ = false;
    inflight_ = steps;
  }

  // Rank 0's off-policy share of a round, with one ego or several. Where SUMO's death is a failed call
  // (TraCI), what was learnt before it stays and the rest of the share is collected from a fresh episode.
  LoopStats OwnShare(long long steps) {
    const long long target = this->steps() + steps;
    return SurvivingSumo(
        *session_, world_, [&] { return OwnShareOnce(target - this->steps()); }, [&] { CutEpisodes(); });
  }
  LoopStats OwnShareOnce(long long steps) {
    if (behaviour_ && fleet_) return TrainOffPolicyVecOverlapped(*ddpg_, *behaviour_, *fleet_, steps, cfg_.seed, &vec_cursor_);
    if (behaviour_) return TrainOffPolicyOverlapped(*ddpg_, *behaviour_, env_, steps, cfg_.seed, &cursor_);
    if (fleet_) return TrainOffPolicyVec(*ddpg_, *fleet_, steps, cfg_.seed, &vec_cursor_);
    return TrainOffPolicy(*ddpg_, env_, steps, cfg_.seed, &cursor_);
  }

  void SaveState() {
    WriteFileAtomic(State(), nlohmann::json{{"steps", steps()},
                                            {"best_eval_lateral_rmse_m",
                                             std::isfinite(best_rmse_) ? nlohmann::json(best_rmse_) : nlohmann::json()},
                                            {"plant", PlantKey(cfg_.plant)},
                                            {"selection", SelectionKey(cfg_)},
                                            {"sumo_aborts", g_aborts.aborted()},
                                            {"rank_sumo_aborts", rank_aborts_}}
                                 .dump(2) + "\n");
  }

  const TrainConfig& cfg_;
  const MpiWorld& world_;
  const std::filesystem::path out_;
  std::unique_ptr<Session> session_;
  const ObservationKind kind_;
  SumoEnvironment env_;
  std::vector<std::unique_ptr<SumoEnvironment>> validation_;  ///< one per condition of `eval:`, made at the first evaluation
  std::unique_ptr<Ddpg> ddpg_;
  std::unique_ptr<Ddpg> behaviour_;  // overlap: acts while ddpg_ learns
  std::unique_ptr<Ppo> ppo_;
  std::unique_ptr<SumoFleetEnvironment> fleet_;  // egos > 1
  EpisodeCursor cursor_;  // rank 0's episode in progress
  VecCursor vec_cursor_;  // or its simulation of several egos
  bool cut_ = true;       // the other ranks end theirs at the next round
  long long inflight_ = 0;  // steps of the round the other ranks are collecting (off-policy, several ranks)
  double best_rmse_ = INFINITY;
  double last_return_ = NAN;
  std::string csv_ = "steps,wall_s,steps_per_s,train_return,eval_return,eval_lateral_rmse_m,sumo_aborts\n";
  std::vector<double> packed_;
  long long rank_aborts_ = 0;  // the other ranks' (they keep no state.json of their own)
};

int RunLearner(const TrainOptions& o, const TrainConfig& cfg, const MpiWorld& world) {
  Learner learner(o, cfg, world);
  if (o.resume) learner.Resume();
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const auto t0 = std::chrono::steady_clock::now();
  const long long start = learner.steps();
  const long long ranks = world.size();
  long long next_ckpt = (learner.steps() / cfg.checkpoint_every + 1) * cfg.checkpoint_every;
  long long next_eval = (learner.steps() / cfg.eval_every + 1) * cfg.eval_every;
  try {
    // The round's size: up to the next checkpoint, evaluation or the end, where the training cuts.
    const auto chunk = [&](long long at) {
      return std::min<long long>({kStepsPerRankRound * ranks, cfg.steps - at, next_ckpt - at, next_eval - at});
    };
    while (learner.steps() < cfg.steps && !g_stop) {
      learner.Round(chunk(learner.steps()), [&](long long at) {
        return g_stop || at >= cfg.steps || at >= next_ckpt || at >= next_eval ? 0 : chunk(at);
      });
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = static_cast<double>(learner.steps() - start) / std::max(wall, 1e-9);
      double eval_return = NAN, eval_rmse = NAN;
      if (learner.steps() >= next_eval || learner.steps() >= cfg.steps) {
        std::tie(eval_return, eval_rmse) = learner.Evaluate();
        next_eval += cfg.eval_every;
      }
      learner.LogRow(wall, rate, eval_return, eval_rmse, !o.quiet);
      if (learner.steps() >= next_ckpt) {
        learner.Save();
        next_ckpt += cfg.checkpoint_every;
      }
    }
  } catch (const RuntimeFailure& e) {
    // SUMO failed mid-training: the learner holds whole transitions only, so keep what it has learnt.
    std::fprintf(stderr, "\n");
    try {
      learner.Save();
    } catch (const std::exception& f) {
      throw RuntimeFailure(std::string(e.what()) + "; the checkpoint could not be saved either: " + f.what());
    }
    throw RuntimeFailure(std::string(e.what()) + "; checkpoint and log saved at step " + std::to_string(learner.steps()) +
                         " in " + o.out + " (--resume continues)");
  }
  learner.Drain();
  if (world.parallel()) {
    std::vector<long long> stop{0, learner.steps()};
    world.Broadcast(&stop);
  }
  learner.Save();
  learner.session().Close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.stats) {
    *o.stats = {learner.steps(), wall, static_cast<double>(learner.steps() - start) / std::max(wall, 1e-9),
                learner.best_rmse(), g_stop.load()};
  }
  if (o.quiet) return kExitOk;
  std::fprintf(stderr, "\n");
  std::printf("train      %s: %lld steps of %s on %lld rank%s%s (%.0f steps/s); best eval lateral RMSE %.4f m\n",
              o.out.c_str(), learner.steps(), cfg.algorithm.c_str(), ranks, ranks == 1 ? "" : "s",
              g_stop ? ", stopped by a signal, checkpoint saved" : "",
              static_cast<double>(learner.steps() - start) / std::max(wall, 1e-9), learner.best_rmse());
  return kExitOk;
}

// Checks the output folder before anything runs (rank 0 only: the others write nothing).
void Prepare(const TrainOptions& o) {
  const std::filesystem::path out = o.out;
  const auto ckpt = out / "checkpoint.ckpt";
  if (!o.resume && std::filesystem::exists(ckpt)) {
    throw InputError(o.out + ": holds a training already (checkpoint.ckpt); use --resume or another --out");
  }
  if (o.resume && !std::filesystem::exists(ckpt)) throw InputError(o.out + ": nothing to resume (no checkpoint.ckpt)");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw RuntimeFailure(o.out + ": cannot create the output folder: " + ec.message());
}

}  // namespace

void CheckTrainConfig(const std::string& path) { (void)LoadConfig(path); }

TrainConfig LoadConfig(const TrainOptions& o) {
  TrainConfig c = LoadConfig(o.config);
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

namespace {

// The supervising parent passes SIGINT, SIGTERM and SIGHUP on to the training child, which saves and stops.
volatile pid_t g_child = 0;
void PassOn(int sig) {
  if (g_child > 0) ::kill(g_child, sig);
}

// Adds `seed` to the aborted seeds in state.json, so a --resume from the last checkpoint skips it too.
void RecordAbortInState(const std::filesystem::path& state, std::uint64_t seed) {
  if (!std::filesystem::exists(state)) return;
  std::ifstream in(state);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return;  // the child's next save writes it whole
  std::set<std::uint64_t> seeds = AbortedSeeds(j);
  seeds.insert(seed);
  j["sumo_aborts"] = seeds;
  WriteFileAtomic(state, j.dump(2) + "\n");
}

// One process's training (no mpirun), its learner in a forked child so that SUMO dying costs an episode
// (sumo_aborts.h): after a crash the child starts again from the last checkpoint.
int SuperviseLearner(const TrainOptions& o, const TrainConfig& cfg, const MpiWorld& world) {
  AbortBoard* board = NewSharedAbortBoard();
  const pid_t parent = ::getpid();
  const std::filesystem::path out = o.out;
  for (int aborts = 0;; ++aborts) {
    TrainOptions run = o;
    if (aborts > 0) run.resume = std::filesystem::exists(out / "checkpoint.ckpt");
    board->driving = 0;
    const IsolatedOutcome r = RunIsolated(
        [&] {
          ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed parent takes its training along
          if (::getppid() != parent) ::_exit(137);
          g_aborts.set_board(board);
          TrainStats stats;
          run.stats = &stats;
          const int code = RunLearner(run, cfg, world);
          char line[256];
          std::snprintf(line, sizeof line, "%d %lld %.17g %.17g %.17g %d", code, stats.steps, stats.wall_s,
                        stats.steps_per_s, stats.best_rmse, stats.stopped ? 1 : 0);
          return std::string(line);
        },
        [](pid_t pid) {
          g_child = pid;
          for (const int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, PassOn);
        });
    g_child = 0;
    RemoveTempFilesOnSignal();  // this process's own handlers again
    if (r.ok) {
      int code = 0, stopped = 0;
      TrainStats stats;
      std::sscanf(r.payload.c_str(), "%d %lld %lf %lf %lf %d", &code, &stats.steps, &stats.wall_s, &stats.steps_per_s,
                  &stats.best_rmse, &stopped);
      stats.stopped = stopped != 0;
      if (o.stats) *o.stats = stats;
      return code;
    }
    if (!r.crashed()) throw RuntimeFailure("train: the training process ended (" + r.Describe() + ")");
    if (board->driving == 0) {
      throw RuntimeFailure("train: the training process crashed (" + r.Describe() + ") before it drove an episode");
    }
    const std::uint64_t seed = board->seed;
    if (g_aborts.aborted().count(seed) > 0 || aborts + 1 >= kMaxAborts) {
      throw RuntimeFailure("train: the training process crashed (" + r.Describe() + ") again in the episode seeded " +
                           std::to_string(seed) + " after " + std::to_string(aborts) + " SUMO aborts; stopped (" +
                           o.out + " holds the last checkpoint)");
    }
    g_aborts.Add(seed);
    RecordAbortInState(out / "state.json", seed);
    std::fprintf(stderr, "\ntrain      SUMO abort (%s) in the episode seeded %llu: counted as failed; SUMO started again %s\n",
                 r.Describe().c_str(), static_cast<unsigned long long>(seed),
                 std::filesystem::exists(out / "checkpoint.ckpt") ? "from the last checkpoint" : "from the start");
  }
}

}  // namespace

int RunTrain(const TrainOptions& o) {
  MpiWorld world;
  if (!world.parallel()) {
    const TrainConfig cfg = LoadConfig(o);
    Prepare(o);
    return SuperviseLearner(o, cfg, world);
  }
  // Under mpirun: set-up errors are agreed on first, so no rank waits for one that has given up; rank 0
  // reports a shared error once. After that a failing rank ends the whole job.
  TrainConfig cfg;
  std::exception_ptr setup_error;
  try {
    cfg = LoadConfig(o);
    if (world.rank() == 0) Prepare(o);
  } catch (...) {
    setup_error = std::current_exception();
  }
  std::vector<long long> learner_ok{world.rank() == 0 && !setup_error ? 1 : 0};
  world.Broadcast(&learner_ok);
  if (!world.AllOk(!setup_error)) {
    if (setup_error && (world.rank() == 0 || learner_ok[0] == 1)) std::rethrow_exception(setup_error);
    return 2;
  }
  try {
    if (world.rank() == 0) return RunLearner(o, cfg, world);
    RunRolloutRank(world, cfg, o);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frenettrack: failure on rank %d of %d: %s\n", world.rank(), world.size(), e.what());
    world.Abort(dynamic_cast<const InputError*>(&e) ? 2 : 3);
  }
}

void AddTrainCommand(CLI::App& app, CommandAction& action) {
  auto train = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand("train", "Train a learned controller over road networks");
  cmd->add_option("config", train->config, "Training config (.yaml)")->required();
  cmd->add_option("--out", train->out, "Output folder")->required();
  cmd->add_flag("--resume", train->resume, "Continue from the last checkpoint in --out");
  cmd->add_option("--plant", train->plant, "What moves the ego: kinematic or dynamic (default: the config's plant, else "
                                           "each scenario's ego.plant)")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  cmd->add_option("--steps", train->steps, "Step budget (default: the config's steps)")->check(CLI::Range(1LL, 100000000LL));
  cmd->add_option("--egos", train->egos, "Egos exploring at once in one SUMO (default: the config's egos, else 1)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--backend", train->backend,
                  "How the rollouts drive SUMO: libsumo (default; under mpirun in a worker child per rank) or traci "
                  "(a SUMO server); under mpirun rank 0 always uses traci, so every rank survives its SUMO dying")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd->add_flag("--overlap", train->overlap,
                "Learn on a second thread while the next step is collected (default: the config's overlap)");
  cmd->callback([train, &action] { action = [train] { return RunTrain(*train); }; });
}

}  // namespace ft
