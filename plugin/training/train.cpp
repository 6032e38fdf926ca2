#include "plugin/training/train.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "common/errors.h"
#include "common/temp_files.h"
#include "plugin/isolation/isolated.h"
#include "plugin/parallel/mpi_world.h"
#include "plugin/training/config.h"
#include "plugin/training/learner.h"
#include "plugin/training/rollouts.h"
#include "plugin/training/state.h"

namespace ft {
namespace {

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

// The supervising parent passes SIGINT, SIGTERM and SIGHUP on to the training child, which saves and stops.
volatile pid_t g_child = 0;
void PassOn(int sig) {
  if (g_child > 0) ::kill(g_child, sig);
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
          TrainingAborts().set_board(board);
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
    if (TrainingAborts().aborted().count(seed) > 0 || aborts + 1 >= kMaxAborts) {
      throw RuntimeFailure("train: the training process crashed (" + r.Describe() + ") again in the episode seeded " +
                           std::to_string(seed) + " after " + std::to_string(aborts) + " SUMO aborts; stopped (" +
                           o.out + " holds the last checkpoint)");
    }
    TrainingAborts().Add(seed);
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
    const TrainConfig cfg = LoadTrainConfig(o);
    Prepare(o);
    return SuperviseLearner(o, cfg, world);
  }
  // Under mpirun: set-up errors are agreed on first, so no rank waits for one that has given up; rank 0
  // reports a shared error once. After that a failing rank ends the whole job.
  TrainConfig cfg;
  std::exception_ptr setup_error;
  try {
    cfg = LoadTrainConfig(o);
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

}  // namespace ft
