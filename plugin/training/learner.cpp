#include "plugin/training/learner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/format.h"
#include "plugin/scenario/sumo_env.h"
#include "plugin/training/agents.h"
#include "plugin/training/rollouts.h"
#include "plugin/training/state.h"
#include "policy/learned/learned_controller.h"

namespace ft {
namespace {

// The validation RMSE a run that failed counts (m): more than any completed run of a usable policy.
constexpr double kFailedRunRmse = 1.0;

// Rank 0 (or the only process): the agent, its environment and its output folder (checkpoint, best policy,
// state, log), one round of collection and learning at a time.
class Learner {
 public:
  Learner(const TrainOptions& o, const TrainConfig& cfg, const MpiWorld& world)
      : cfg_(cfg), world_(world), out_(o.out), session_(CreateSession(LearnerBackend(o, world))),
        kind_(ObservationFor(cfg.algorithm)), env_(*session_, cfg.scenarios, kind_, cfg.randomize, cfg.reward, cfg.plant,
             ResidualActionFor(cfg.algorithm, cfg.ddpg)) {
    agent_ = MakeTrainingAgent(cfg, *session_, env_, kind_, world);
    env_.set_seed_filter(AdmitSeed);
  }

  long long steps() const { return agent_->steps(); }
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
    for (const std::uint64_t seed : saved.sumo_aborts) TrainingAborts().Add(seed);
    rank_aborts_ = saved.rank_aborts;
    agent_->Load(Ckpt());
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
    agent_->Save(Ckpt());
  }

  /// One round of `chunk` steps; `next` sizes the round the other ranks collect meanwhile (TrainingAgent).
  void Round(long long chunk, const NextRound& next) { agent_->Round(Context(), chunk, next); }

  /// Learns the round in flight, if any (before a save, or when stopping early).
  void Drain() { agent_->Drain(Context()); }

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
        EgoConditionRanges c;
        if (v > 0) c.speed = EgoConditionRanges::Range{v, v};  // 0: each scenario's own
        validation_.push_back(std::make_unique<SumoEnvironment>(*session_, list, kind_, c, cfg_.reward, cfg_.plant,
                                                                  ResidualActionFor(cfg_.algorithm, cfg_.ddpg)));
        validation_.back()->set_seed_filter(AdmitSeed);
        if (cfg_.eval_slowest_actuator) {
          c.lag = EgoConditionRanges::Range{cfg_.randomize.lag->second, cfg_.randomize.lag->second};
          c.delay = EgoConditionRanges::Range{cfg_.randomize.delay->second, cfg_.randomize.delay->second};
          validation_.push_back(std::make_unique<SumoEnvironment>(*session_, list, kind_, c, cfg_.reward, cfg_.plant,
                                                                  ResidualActionFor(cfg_.algorithm, cfg_.ddpg)));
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
            const EnvStep st = eval.Step(agent_->Act(obs));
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
      agent_->SavePolicy(Best());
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
  long long Aborts() const { return static_cast<long long>(TrainingAborts().aborted().size()) + rank_aborts_; }

  RoundContext Context() { return {world_, *session_, env_, cfg_.seed, &rank_aborts_, &last_return_}; }

  void CutEpisodes() { agent_->CutEpisodes(); }

  void SaveState() {
    WriteFileAtomic(State(), nlohmann::json{{"steps", steps()},
                                            {"best_eval_lateral_rmse_m",
                                             std::isfinite(best_rmse_) ? nlohmann::json(best_rmse_) : nlohmann::json()},
                                            {"plant", PlantKey(cfg_.plant)},
                                            {"selection", SelectionKey(cfg_)},
                                            {"sumo_aborts", TrainingAborts().aborted()},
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
  std::unique_ptr<TrainingAgent> agent_;
  double best_rmse_ = INFINITY;
  double last_return_ = NAN;
  std::string csv_ = "steps,wall_s,steps_per_s,train_return,eval_return,eval_lateral_rmse_m,sumo_aborts\n";
  long long rank_aborts_ = 0;  // the other ranks' (they keep no state.json of their own)
};

}  // namespace

int RunLearner(const TrainOptions& o, const TrainConfig& cfg, const MpiWorld& world) {
  Learner learner(o, cfg, world);
  if (o.resume) learner.Resume();
  StopOnSignals();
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
    while (learner.steps() < cfg.steps && !StopRequested()) {
      learner.Round(chunk(learner.steps()), [&](long long at) {
        return StopRequested() || at >= cfg.steps || at >= next_ckpt || at >= next_eval ? 0 : chunk(at);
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
                learner.best_rmse(), StopRequested()};
  }
  if (o.quiet) return 0;
  std::fprintf(stderr, "\n");
  std::string plant = cfg.plant ? PlantName(*cfg.plant) : "";
  for (const Scenario& s : cfg.scenarios) {
    if (cfg.plant) break;
    const std::string p = PlantName(s.ego.plant);
    if (plant.find(p) == std::string::npos) plant += (plant.empty() ? "" : " and ") + p;
  }
  std::printf("train      %s: %lld steps of %s on %lld rank%s%s (%.0f steps/s), %s plant; best eval lateral RMSE %.4f m\n",
              o.out.c_str(), learner.steps(), cfg.algorithm.c_str(), ranks, ranks == 1 ? "" : "s",
              StopRequested() ? ", stopped by a signal, checkpoint saved" : "",
              static_cast<double>(learner.steps() - start) / std::max(wall, 1e-9), plant.c_str(), learner.best_rmse());
  return 0;
}

}  // namespace ft
