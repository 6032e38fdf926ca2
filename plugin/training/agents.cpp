#include "plugin/training/agents.h"

#include <string>
#include <utility>

#include "common/errors.h"
#include "plugin/training/rollouts.h"
#include "policy/learned/learned_controller.h"
#include "policy/learning/ddpg.h"
#include "policy/learning/ppo.h"
#include "policy/learning/train_loop.h"

namespace ft {
namespace {

// A rank's exploration noise, drawn apart from the episode seeds it is mixed from.
constexpr std::uint64_t kNoiseSeedMix = 0x9e3779b97f4a7c15ULL;

// Off-policy rounds on several ranks are collected by the ranks > 0 alone, rank `rank`'s part of `total`
// this: rank 0 only learns, from the previous round's transitions while the others collect the next.
long long CollectorShare(long long total, int rank, int ranks) {
  const long long collectors = ranks - 1;
  return total / collectors + (rank <= total % collectors ? 1 : 0);
}

// A rank's packed transitions with, last, its episodes ended and the last one's return (for the log).
std::vector<double> WithReturn(const LoopStats& stats, std::vector<double> packed) {
  packed.push_back(static_cast<double>(stats.episodes));
  packed.push_back(stats.last_return);
  return packed;
}

// PPO: each round is one iteration (one rollout), split across the ranks under mpirun.
class PpoTraining final : public TrainingAgent {
 public:
  PpoTraining(const TrainConfig& cfg, int obs_dim) : cfg_(cfg), ppo_(obs_dim, 1, cfg.ppo) {}

  long long steps() const override { return ppo_.steps(); }
  Eigen::VectorXf Act(const Eigen::VectorXd& obs) override { return ppo_.Act(obs); }

  void Round(const RoundContext& rc, long long /*chunk*/, const NextRound& /*next*/) override {
    const long long ranks = rc.world.size();
    if (ranks == 1) {
      *rc.last_return = ppo_.Iterate(rc.env, rc.seed, &cursor_);
      return;
    }
    // One PPO iteration split across the ranks: the same rollout length as one process.
    const long long rollout = cfg_.ppo.rollout;
    StartRound(rc.world, rollout, steps(), cut_, ppo_.BehaviourState());
    cut_ = false;
    std::vector<PpoRollout> parts;
    const int own = static_cast<int>(rollout - (ranks - 1) * (rollout / ranks));
    parts.push_back(SurvivingSumo(
        rc.session, rc.world, [&] { return ppo_.Collect(rc.env, rc.seed, own, nullptr, &cursor_); },
        [&] { cursor_.Cut(); }));
    for (int r = 1; r < ranks; ++r) {
      rc.world.Receive(&packed_, r);
      *rc.rank_aborts += TakeAborts(&packed_, r);
      parts.push_back(UnpackRollout(packed_, rc.env.obs_dim(), rc.env.act_dim()));
    }
    *rc.last_return = ppo_.Learn(parts);
  }
  void Drain(const RoundContext& /*rc*/) override {}  // a round is learnt as it ends
  void CutEpisodes() override {
    cursor_.Cut();
    cut_ = true;
  }
  void Save(const std::filesystem::path& checkpoint) const override { ppo_.Save(checkpoint); }
  void SavePolicy(const std::filesystem::path& file) const override { ppo_.Save(file); }
  void Load(const std::filesystem::path& checkpoint) override { ppo_.Load(checkpoint); }

 private:
  const TrainConfig& cfg_;
  Ppo ppo_;
  EpisodeCursor cursor_;  // rank 0's episode in progress
  bool cut_ = true;       // the other ranks end theirs at the next round
  std::vector<double> packed_;
};

// DDPG and TD3: one process learns as it collects (one ego or several, optionally on a second thread);
// under mpirun the ranks > 0 collect and rank 0 learns the round before while they collect the next.
class OffPolicyTraining final : public TrainingAgent {
 public:
  OffPolicyTraining(const TrainConfig& cfg, Session& session, int obs_dim, ObservationKind kind, const MpiWorld& world)
      : ddpg_(std::make_unique<Ddpg>(obs_dim, 1, cfg.ddpg)) {
    if (cfg.overlap && !world.parallel()) behaviour_ = std::make_unique<Ddpg>(obs_dim, 1, ActingConfig(cfg.ddpg));
    if (cfg.egos > 1 && !world.parallel()) {  // under mpirun rank 0 only learns
      fleet_ = std::make_unique<SumoFleetEnvironment>(session, cfg.scenarios, kind, cfg.randomize, cfg.reward,
                                                      cfg.plant, cfg.egos, ResidualActionFor(cfg.algorithm, cfg.ddpg));
      fleet_->set_seed_filter(AdmitSeed);
    }
  }

  long long steps() const override { return ddpg_->steps(); }
  Eigen::VectorXf Act(const Eigen::VectorXd& obs) override { return ddpg_->Act(obs, false); }

  void Round(const RoundContext& rc, long long chunk, const NextRound& next) override {
    const long long ranks = rc.world.size();
    if (ranks == 1) {
      const LoopStats own = OwnShare(rc, chunk);
      if (own.episodes > 0) *rc.last_return = own.last_return;
      return;
    }
    if (inflight_ == 0) Start(rc, chunk);
    std::vector<std::vector<double>> parts(static_cast<size_t>(ranks));
    long long arrived = 0;
    for (int r = 1; r < ranks; ++r) {
      std::vector<double>& part = parts[static_cast<size_t>(r)];
      rc.world.Receive(&part, r);
      *rc.rank_aborts += TakeAborts(&part, r);
      if (part.size() < 2) throw RuntimeFailure("rank " + std::to_string(r) + " sent no round");
      if (part[part.size() - 2] > 0) *rc.last_return = part.back();
      part.resize(part.size() - 2);
      arrived += static_cast<long long>(part.size()) / PackedTransitionSize(rc.env.obs_dim(), rc.env.act_dim());
    }
    inflight_ = 0;
    // The next round is collected with the policy as it is now, while this one is learnt.
    if (const long long n = next(steps() + arrived); n > 0) Start(rc, n);
    for (int r = 1; r < ranks; ++r) ObservePacked(*ddpg_, parts[static_cast<size_t>(r)], rc.env.obs_dim(), rc.env.act_dim());
  }
  void Drain(const RoundContext& rc) override {
    if (inflight_ == 0) return;
    Round(rc, 0, [](long long) { return 0LL; });
  }
  void CutEpisodes() override {
    cursor_.Cut();
    vec_cursor_.Cut();
    cut_ = true;
  }
  void Save(const std::filesystem::path& checkpoint) const override { ddpg_->Save(checkpoint); }
  void SavePolicy(const std::filesystem::path& file) const override { ddpg_->SavePolicy(file); }
  void Load(const std::filesystem::path& checkpoint) override { ddpg_->Load(checkpoint); }

 private:
  void Start(const RoundContext& rc, long long steps) {
    StartRound(rc.world, steps, this->steps(), cut_, ddpg_->BehaviourState());
    cut_ = false;
    inflight_ = steps;
  }

  // Rank 0's share of a round, with one ego or several. Where SUMO's death is a failed call (TraCI),
  // what was learnt before it stays and the rest of the share is collected from a fresh episode.
  LoopStats OwnShare(const RoundContext& rc, long long steps) {
    const long long target = this->steps() + steps;
    return SurvivingSumo(
        rc.session, rc.world, [&] { return OwnShareOnce(rc, target - this->steps()); }, [&] { CutEpisodes(); });
  }
  LoopStats OwnShareOnce(const RoundContext& rc, long long steps) {
    if (behaviour_ && fleet_) return TrainOffPolicyVecOverlapped(*ddpg_, *behaviour_, *fleet_, steps, rc.seed, &vec_cursor_);
    if (behaviour_) return TrainOffPolicyOverlapped(*ddpg_, *behaviour_, rc.env, steps, rc.seed, &cursor_);
    if (fleet_) return TrainOffPolicyVec(*ddpg_, *fleet_, steps, rc.seed, &vec_cursor_);
    return TrainOffPolicy(*ddpg_, rc.env, steps, rc.seed, &cursor_);
  }

  std::unique_ptr<Ddpg> ddpg_;
  std::unique_ptr<Ddpg> behaviour_;              // overlap: acts while ddpg_ learns
  std::unique_ptr<SumoFleetEnvironment> fleet_;  // egos > 1
  EpisodeCursor cursor_;    // rank 0's episode in progress
  VecCursor vec_cursor_;    // or its simulation of several egos
  bool cut_ = true;         // the other ranks end theirs at the next round
  long long inflight_ = 0;  // steps of the round the other ranks are collecting
};

// A rank > 0 under PPO: its part of each iteration's rollout, with the policy the learner just broadcast.
class PpoCollecting final : public CollectingAgent {
 public:
  PpoCollecting(const TrainConfig& cfg, Session& session, ObservationKind kind, int ranks)
      : env_(session, cfg.scenarios, kind, cfg.randomize, cfg.reward, cfg.plant),
        ppo_(ObservationSize(kind), 1, cfg.ppo), ranks_(ranks) {
    env_.set_seed_filter(AdmitSeed);
  }
  std::vector<double> Collect(std::uint64_t seed, long long total, bool cut, const std::vector<double>& behaviour) override {
    if (cut) cursor_.Cut();
    ppo_.SetBehaviourState(Eigen::Map<const Eigen::VectorXd>(behaviour.data(), static_cast<Eigen::Index>(behaviour.size())));
    ppo_.Reseed(seed ^ kNoiseSeedMix);
    std::uint64_t episodes = 0;
    return PackRollout(ppo_.Collect(env_, seed, static_cast<int>(total / ranks_), &episodes, &cursor_));
  }

 private:
  SumoEnvironment env_;
  Ppo ppo_;
  const int ranks_;
  EpisodeCursor cursor_;
};

// A rank > 0 under DDPG/TD3: its share of the round, acted with the broadcast policy and its own noise.
class OffPolicyCollecting final : public CollectingAgent {
 public:
  OffPolicyCollecting(const TrainConfig& cfg, Session& session, ObservationKind kind, int rank, int ranks)
      : rank_(rank), ranks_(ranks) {
    // The one-ego environment only where it drives (with several egos the fleet does: no net loaded twice).
    if (cfg.egos == 1) {
      env_ = std::make_unique<SumoEnvironment>(session, cfg.scenarios, kind, cfg.randomize, cfg.reward, cfg.plant,
                                               ResidualActionFor(cfg.algorithm, cfg.ddpg));
      env_->set_seed_filter(AdmitSeed);
    }
    ddpg_ = std::make_unique<Ddpg>(ObservationSize(kind), 1, ActingConfig(cfg.ddpg));
    if (cfg.egos > 1) {
      fleet_ = std::make_unique<SumoFleetEnvironment>(session, cfg.scenarios, kind, cfg.randomize, cfg.reward,
                                                      cfg.plant, cfg.egos, ResidualActionFor(cfg.algorithm, cfg.ddpg));
      fleet_->set_seed_filter(AdmitSeed);
    }
  }
  std::vector<double> Collect(std::uint64_t seed, long long total, bool cut, const std::vector<double>& behaviour) override {
    if (cut) {
      cursor_.Cut();
      vec_cursor_.Cut();
    }
    ddpg_->SetBehaviourState(Eigen::Map<const Eigen::VectorXd>(behaviour.data(), static_cast<Eigen::Index>(behaviour.size())));
    ddpg_->ReseedNoise(seed ^ kNoiseSeedMix);
    const long long steps = CollectorShare(total, rank_, ranks_);
    std::vector<double> packed;
    const LoopStats stats = fleet_ ? CollectOffPolicyVec(*ddpg_, *fleet_, steps, seed, &packed, &vec_cursor_)
                                   : CollectOffPolicy(*ddpg_, *env_, steps, seed, &packed, &cursor_);
    return WithReturn(stats, std::move(packed));
  }

 private:
  const int rank_, ranks_;
  std::unique_ptr<SumoEnvironment> env_;
  std::unique_ptr<SumoFleetEnvironment> fleet_;
  std::unique_ptr<Ddpg> ddpg_;
  EpisodeCursor cursor_;
  VecCursor vec_cursor_;
};

}  // namespace

std::unique_ptr<TrainingAgent> MakeTrainingAgent(const TrainConfig& cfg, Session& session, const SumoEnvironment& env,
                                                 ObservationKind kind, const MpiWorld& world) {
  if (IsPpo(cfg.algorithm)) return std::make_unique<PpoTraining>(cfg, env.obs_dim());
  return std::make_unique<OffPolicyTraining>(cfg, session, env.obs_dim(), kind, world);
}

std::unique_ptr<CollectingAgent> MakeCollectingAgent(const TrainConfig& cfg, Session& session, ObservationKind kind,
                                                     int rank, int ranks) {
  if (IsPpo(cfg.algorithm)) return std::make_unique<PpoCollecting>(cfg, session, kind, ranks);
  return std::make_unique<OffPolicyCollecting>(cfg, session, kind, rank, ranks);
}

}  // namespace ft
