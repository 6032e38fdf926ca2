#include "policy/learning/train_loop.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "common/errors.h"

namespace ft {
namespace {

// The exploring loop both callers share. The episode in progress is not part of the agent's state: it
// lives in the cursor (or only in this call), and a fresh one is seeded through `episode_seed(k)`, k the
// steps taken in this call so far.
template <class EpisodeSeed, class OnStep>
LoopStats Explore(Ddpg& agent, Environment& env, long long steps, EpisodeCursor* cursor, EpisodeSeed episode_seed,
                  OnStep on_step) {
  LoopStats stats;
  EpisodeCursor local;
  EpisodeCursor& c = cursor ? *cursor : local;
  for (long long k = 0; k < steps; ++k) {
    if (c.Begin(env, episode_seed(k))) agent.ResetNoise();
    const Eigen::VectorXf a = agent.Act(c.obs, true);
    const EnvStep s = env.Step(a);
    on_step(c.obs, a, s);
    ++stats.steps;
    if (c.Advance(s, &stats.last_return)) ++stats.episodes;
  }
  return stats;
}

// Explore over a VectorEnvironment; a fresh simulation is seeded through `sim_seed(k)`.
template <class SimSeed, class OnStep, class OnTick>
LoopStats ExploreVec(Ddpg& agent, VectorEnvironment& env, long long steps, VecCursor& c, SimSeed sim_seed,
                     OnStep on_step, OnTick on_tick) {
  LoopStats stats;
  const auto n = static_cast<size_t>(env.size());
  std::vector<Eigen::VectorXf> actions(n, Eigen::VectorXf::Zero(env.act_dim()));
  const auto take = [&](const std::vector<VecSlot>& slots) {
    for (size_t i = 0; i < n; ++i) {
      if (slots[i].acts && !c.acting[i]) {  // a new episode
        c.ret[i] = 0.0;
        c.noise[i].Reset();
      }
      c.acting[i] = slots[i].acts;
      if (slots[i].acts) c.obs[i] = slots[i].obs;
    }
  };
  while (stats.steps < steps) {
    if (!c.running || env.expired()) {
      c.acting.assign(n, false);
      c.obs.assign(n, Eigen::VectorXd());
      c.ret.assign(n, 0.0);
      c.noise.assign(n, agent.MakeNoise());
      take(env.Reset(sim_seed(stats.steps)));
      c.running = true;
    }
    for (size_t i = 0; i < n; ++i) {
      if (c.acting[i]) actions[i] = agent.Act(c.obs[i], c.noise[i]);
    }
    const std::vector<VecSlot>& slots = env.Step(actions);
    for (size_t i = 0; i < n; ++i) {
      if (!slots[i].stepped) continue;
      const EnvStep& s = slots[i].step;
      on_step(c.obs[i], actions[i], s);
      ++stats.steps;
      c.ret[i] += s.reward;
      if (s.terminated || s.truncated) {
        ++stats.episodes;
        stats.last_return = c.ret[i];
      }
    }
    on_tick();
    take(slots);
  }
  return stats;
}

void Pack(const Eigen::VectorXd& obs, const Eigen::VectorXf& a, const EnvStep& s, std::vector<double>* packed) {
  packed->insert(packed->end(), obs.data(), obs.data() + obs.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) packed->push_back(static_cast<double>(a(i)));
  packed->push_back(s.reward);
  packed->insert(packed->end(), s.obs.data(), s.obs.data() + s.obs.size());
  packed->push_back(s.terminated ? 1.0 : 0.0);
}

// Observes packed transitions into an agent on its own thread, one hand-over at a time.
class LearnerThread {
 public:
  LearnerThread(Ddpg& agent, int obs_dim, int act_dim)
      : agent_(agent), obs_dim_(obs_dim), act_dim_(act_dim), thread_([this] { Run(); }) {}
  LearnerThread(const LearnerThread&) = delete;
  LearnerThread& operator=(const LearnerThread&) = delete;
  ~LearnerThread() {
    {
      const std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

  /// Waits until what was handed over last is learnt; rethrows what learning it threw.
  void Wait() {
    std::unique_lock<std::mutex> lock(m_);
    idle_.wait(lock, [&] { return !busy_; });
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

  /// Hands `packed` over (after Wait); it comes back holding an earlier hand-over's buffer, to reuse.
  void Submit(std::vector<double>* packed) {
    {
      const std::lock_guard<std::mutex> lock(m_);
      work_.swap(*packed);
      busy_ = true;
    }
    wake_.notify_one();
  }

 private:
  void Run() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      wake_.wait(lock, [&] { return busy_ || stop_; });
      if (!busy_) return;
      lock.unlock();
      std::exception_ptr error;
      try {
        ObservePacked(agent_, work_, obs_dim_, act_dim_);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      error_ = error;
      busy_ = false;
      idle_.notify_one();
    }
  }

  Ddpg& agent_;
  const int obs_dim_, act_dim_;
  std::mutex m_;
  std::condition_variable wake_, idle_;
  std::vector<double> work_;
  bool busy_ = false, stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once everything it reads is built
};

// The exploration noise's stream of an overlapped call, apart from the episode seeds.
constexpr std::uint64_t kBehaviourNoiseMix = 0xd1b54a32d192ed03ULL;

// Transitions handed to the learner at a time: a hand-over costs two thread wake-ups, which one transition's
// update (about 150 us) would not hide; the behaviour policy is then up to two hand-overs behind.
constexpr size_t kOverlapTransitions = 32;

// What the overlapped loops share: `behaviour` takes `agent`'s policy and a noise stream numbered by the
// agent's steps; once a step of the environment has made the transitions collected reach
// kOverlapTransitions, the learner finishes the ones handed over before, `behaviour` takes the policy that
// left, and these go to the learner.
class Overlap {
 public:
  Overlap(Ddpg& agent, Ddpg& behaviour, int obs_dim, int act_dim, std::uint64_t seed)
      : agent_(agent), behaviour_(behaviour), base_(agent.steps()),
        size_(static_cast<size_t>(PackedTransitionSize(obs_dim, act_dim))), learner_(agent, obs_dim, act_dim) {
    behaviour_.SetBehaviourState(agent_.BehaviourState());
    behaviour_.ReseedNoise((seed + static_cast<std::uint64_t>(base_)) ^ kBehaviourNoiseMix);
  }
  /// The agent's step count once everything collected so far is learnt (what the in-turn loop numbers by).
  std::uint64_t steps(long long collected) const { return static_cast<std::uint64_t>(base_ + collected); }
  void Collect(const Eigen::VectorXd& obs, const Eigen::VectorXf& a, const EnvStep& s) { Pack(obs, a, s, &packed_); }
  /// After each step of the environment.
  void Tick() {
    if (packed_.size() < kOverlapTransitions * size_) return;
    learner_.Wait();
    behaviour_.SetBehaviourState(agent_.BehaviourState());
    learner_.Submit(&packed_);
    packed_.clear();
  }
  /// Learns the rest: the agent then holds every transition collected.
  void Finish() {
    learner_.Wait();
    if (packed_.empty()) return;
    learner_.Submit(&packed_);
    learner_.Wait();
  }

 private:
  Ddpg& agent_;
  Ddpg& behaviour_;
  const long long base_;
  const size_t size_;
  std::vector<double> packed_;
  LearnerThread learner_;
};

}  // namespace

LoopStats TrainOffPolicyVec(Ddpg& agent, VectorEnvironment& env, long long steps, std::uint64_t seed, VecCursor* cursor) {
  return ExploreVec(
      agent, env, steps, *cursor, [&](long long) { return seed + static_cast<std::uint64_t>(agent.steps()); },
      [&](const Eigen::VectorXd& obs, const Eigen::VectorXf& a, const EnvStep& s) {
        agent.Observe(obs, a, s.reward, s.obs, s.terminated);
      },
      [] {});
}

LoopStats TrainOffPolicy(Ddpg& agent, Environment& env, long long steps, std::uint64_t seed, EpisodeCursor* cursor) {
  // Numbered by the agent's step count, so a resume from a checkpoint taken here repeats the sequence.
  return Explore(
      agent, env, steps, cursor, [&](long long) { return seed + static_cast<std::uint64_t>(agent.steps()); },
      [&](const Eigen::VectorXd& obs, const Eigen::VectorXf& a, const EnvStep& s) {
        agent.Observe(obs, a, s.reward, s.obs, s.terminated);
      });
}

LoopStats TrainOffPolicyOverlapped(Ddpg& agent, Ddpg& behaviour, Environment& env, long long steps, std::uint64_t seed,
                                   EpisodeCursor* cursor) {
  Overlap overlap(agent, behaviour, env.obs_dim(), env.act_dim(), seed);
  const LoopStats stats = Explore(
      behaviour, env, steps, cursor, [&](long long k) { return seed + overlap.steps(k); },
      [&](const Eigen::VectorXd& obs, const Eigen::VectorXf& a, const EnvStep& s) {
        overlap.Collect(obs, a, s);
        overlap.Tick();
      });
  overlap.Finish();
  return stats;
}

LoopStats TrainOffPolicyVecOverlapped(Ddpg& agent, Ddpg& behaviour, VectorEnvironment& env, long long steps,
                                      std::uint64_t seed, VecCursor* cursor) {
  Overlap overlap(agent, behaviour, env.obs_dim(), env.act_dim(), seed);
  const LoopStats stats = ExploreVec(
      behaviour, env, steps, *cursor, [&](long long k) { return seed + overlap.steps(k); },
      [&](const Eigen::VectorXd& obs, const Eigen::VectorXf& a, const EnvStep& s) { overlap.Collect(obs, a, s); },
      [&] { overlap.Tick(); });
  overlap.Finish();
  return stats;
}

int PackedTransitionSize(int obs_dim, int act_dim) { return 2 * obs_dim + act_dim + 2; }

LoopStats CollectOffPolicy(Ddpg& agent, Environment& env, long long steps, std::uint64_t seed,
                           std::vector<double>* packed, EpisodeCursor* cursor) {
  packed->clear();
  packed->reserve(static_cast<size_t>(steps) *
                  static_cast<size_t>(PackedTransitionSize(env.obs_dim(), env.act_dim())));
  return Explore(
      agent, env, steps, cursor, [&](long long k) { return seed + static_cast<std::uint64_t>(k); },
      [&](const Eigen::VectorXd& obs, const Eigen::VectorXf& a, const EnvStep& s) { Pack(obs, a, s, packed); });
}

LoopStats CollectOffPolicyVec(Ddpg& agent, VectorEnvironment& env, long long steps, std::uint64_t seed,
                              std::vector<double>* packed, VecCursor* cursor) {
  packed->clear();
  return ExploreVec(
      agent, env, steps, *cursor, [&](long long k) { return seed + static_cast<std::uint64_t>(k); },
      [&](const Eigen::VectorXd& obs, const Eigen::VectorXf& a, const EnvStep& s) { Pack(obs, a, s, packed); },
      [] {});
}

void ObservePacked(Ddpg& agent, const std::vector<double>& packed, int obs_dim, int act_dim) {
  const size_t n = static_cast<size_t>(PackedTransitionSize(obs_dim, act_dim));
  if (packed.size() % n != 0) {
    throw RuntimeFailure("packed transitions: " + std::to_string(packed.size()) + " numbers is not a multiple of " +
                         std::to_string(n));
  }
  Eigen::VectorXd obs(obs_dim), next(obs_dim);
  Eigen::VectorXf a(act_dim);
  for (size_t off = 0; off < packed.size(); off += n) {
    const double* p = packed.data() + off;
    obs = Eigen::Map<const Eigen::VectorXd>(p, obs_dim);
    a = Eigen::Map<const Eigen::VectorXd>(p + obs_dim, act_dim).cast<float>();
    const double reward = p[obs_dim + act_dim];
    next = Eigen::Map<const Eigen::VectorXd>(p + obs_dim + act_dim + 1, obs_dim);
    agent.Observe(obs, a, reward, next, p[n - 1] != 0.0);
  }
}

double Evaluate(Ddpg& agent, Environment& env, int episodes, std::uint64_t seed) {
  double total = 0.0;
  for (int e = 0; e < episodes; ++e) {
    Eigen::VectorXd obs = env.Reset(seed + static_cast<std::uint64_t>(e));
    for (;;) {
      const EnvStep s = env.Step(agent.Act(obs, false));
      total += s.reward;
      obs = s.obs;
      if (s.terminated || s.truncated) break;
    }
  }
  return total / episodes;
}

}  // namespace ft
