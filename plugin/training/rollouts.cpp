#include "plugin/training/rollouts.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "plugin/isolation/worker_child.h"
#include "plugin/scenario/sumo_env.h"
#include "plugin/training/agents.h"
#include "policy/learned/learned_controller.h"

namespace ft {
namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

SumoAbortLedger g_aborts;

std::uint64_t RankSeed(std::uint64_t seed, int rank, long long steps_done) {
  // Kept below 2^31 (SUMO's --seed is an int); rank 0 keeps the single-process sequence.
  if (rank == 0) return seed;
  return (seed + static_cast<std::uint64_t>(steps_done) + 0x5bd1e995ULL * static_cast<std::uint64_t>(rank)) % 0x7fffffffULL;
}


}  // namespace

SumoAbortLedger& TrainingAborts() { return g_aborts; }
std::uint64_t AdmitSeed(std::uint64_t seed) { return g_aborts.Admit(seed); }

void StopOnSignals() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}
bool StopRequested() { return g_stop; }

DdpgConfig ActingConfig(DdpgConfig c) {
  c.buffer = c.learning_starts = c.batch;
  return c;
}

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

namespace {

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

}  // namespace

long long TakeAborts(std::vector<double>* reply, int rank) {
  if (reply->empty()) throw RuntimeFailure("rank " + std::to_string(rank) + " sent no round");
  const auto aborts = static_cast<long long>(reply->back());
  reply->pop_back();
  return aborts;
}

void StartRound(const MpiWorld& world, long long steps, long long steps_done, bool cut, const Eigen::VectorXd& behaviour) {
  std::vector<long long> control{steps, steps_done, cut ? 1 : 0};
  world.Broadcast(&control);
  std::vector<double> state(behaviour.data(), behaviour.data() + behaviour.size());
  world.Broadcast(&state);
}

Backend LearnerBackend(const TrainOptions& o, const MpiWorld& world) {
  if (world.parallel()) return Backend::kTraci;
  return o.backend.empty() ? Backend::kLibsumo : ParseBackend(o.backend);
}

namespace {

// A rank > 0's collection: its SUMO, environment and acting agent, and the episode in progress from one
// round to the next. Built where that SUMO runs: in the rank (TraCI) or in the rank's worker child.
class RankCollector {
 public:
  RankCollector(const TrainConfig& cfg, Backend backend, int rank, int ranks)
      : session_(CreateSession(backend)),
        agent_(MakeCollectingAgent(cfg, *session_, ObservationFor(cfg.algorithm), rank, ranks)) {}
  ~RankCollector() {
    try {
      session_->Close();
    } catch (const RuntimeFailure&) {  // a SUMO that died has nothing to close
    }
  }

  /// This rank's part of a round of `total` steps (one PPO iteration's share, or the off-policy collectors'
  /// share), acting with `behaviour` from the episode in progress (a fresh one when `cut`).
  std::vector<double> Collect(std::uint64_t seed, long long total, bool cut, const std::vector<double>& behaviour) {
    return agent_->Collect(seed, total, cut, behaviour);
  }
  Session& session() { return *session_; }

 private:
  std::unique_ptr<Session> session_;
  std::unique_ptr<CollectingAgent> agent_;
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

}  // namespace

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

}  // namespace ft
