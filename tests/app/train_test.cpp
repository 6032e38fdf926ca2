// `frenettrack train` over real SUMO: a short run, exact resume, SIGTERM, and config errors.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <map>

#include <nlohmann/json.hpp>

#include "tests/common/test_util.h"

namespace ft::test {
namespace {

std::string Config(long steps, const std::string& extra = "") {
  return "algorithm: ddpg\nscenarios: [" + (SourceDir() / "scenarios/default.yaml").string() + "]\n" +
         "eval_scenarios: [" + (SourceDir() / "scenarios/geo_road.yaml").string() + "]\n" +
         "steps: " + std::to_string(steps) + "\nseed: 4\ncheckpoint_every: 1000\neval_every: 2000\n" +
         "randomize: {speed: [8, 16], lag: [0.1, 0.3], delay: [0.05, 0.2]}\n" +
         "ddpg: {hidden: [32, 32], batch: 64, buffer: 5000, learning_starts: 500}\n" + extra;
}

// The test config for PPO: no ddpg map (train refuses one there).
std::string PpoConfig(long steps, const std::string& extra) {
  std::string c = Config(steps, extra);
  const std::string ddpg = "ddpg: {hidden: [32, 32], batch: 64, buffer: 5000, learning_starts: 500}\n";
  c.erase(c.find(ddpg), ddpg.size());
  return "algorithm: ppo\n" + c.substr(16);
}

// The test config with more keys in its ddpg map.
std::string DdpgKeys(const std::string& keys) {
  std::string c = Config(100);
  const std::string end = "learning_starts: 500}";
  return c.replace(c.find(end), end.size(), "learning_starts: 500" + keys + "}");
}

// PPO learns whole rollouts: a budget that is not a multiple of one ends past it, and says so, instead of
// failing on the progress bar (it once threw std::length_error there).
TEST(Train, PpoBudgetNotAMultipleOfTheRolloutEndsPastIt) {
  TempDir dir;
  const std::string cfg_text = PpoConfig(700, "ppo: {rollout: 500}\n");
  const auto cfg = dir.Write("train.yaml", cfg_text);
  const auto out = dir.path() / "out";
  const CommandResult r = RunFrenettrack("train " + cfg.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(": 1000 steps of ppo"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("1000/700 steps"), std::string::npos) << r.err;
}

// ddpg_mpc learns a residual on mpc_dynamic: its policy file says so and holds the range, so it drives as
// ddpg_mpc and `--controller ddpg` (a residual on the feed-forward) refuses it in one line.
TEST(Train, AResidualOnTheMpcDrivesOnlyAsItsOwnController) {
  TempDir dir;
  const auto cfg = dir.Write("train.yaml", "algorithm: ddpg_mpc\n" + DdpgKeys(", residual_range: 0.02").substr(16));
  const auto out = dir.path() / "out";
  const CommandResult r = RunFrenettrack("train " + cfg.string() + " --out " + out.string() + " --steps 2000");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string policy = (out / "best.ckpt").string();
  const CommandResult run = RunFrenettrack("run --controller ddpg_mpc --policy " + policy);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("route completed"), std::string::npos) << run.out;
  const CommandResult wrong = RunFrenettrack("run --controller ddpg --policy " + policy);
  EXPECT_EQ(wrong.exit_code, 2) << wrong.out;
  EXPECT_EQ(LineCount(wrong.err), 1) << wrong.err;
  EXPECT_NE(wrong.err.find("a policy trained as a residual on mpc_dynamic, expected one on feedforward for ddpg"),
            std::string::npos) << wrong.err;
}

TEST(Train, ShortRunWritesItsFilesAndAPolicyThatDrives) {
  TempDir dir;
  const auto cfg = dir.Write("train.yaml", Config(3000));
  const auto out = dir.path() / "out";
  const CommandResult r = RunFrenettrack("train " + cfg.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* f : {"checkpoint.ckpt", "best.ckpt", "log.csv", "state.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  EXPECT_NE(r.err.find("steps/s"), std::string::npos);  // the progress bar
  std::ifstream log(out / "log.csv");
  int rows = 0;
  for (std::string line; std::getline(log, line);) ++rows;
  EXPECT_EQ(rows, 1 + 3);  // header + one row per 1000 steps
  const CommandResult run = RunFrenettrack("run --controller ddpg --policy " + (out / "best.ckpt").string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("controller ddpg"), std::string::npos) << run.out;
  // --steps overrides the config's budget.
  const CommandResult shorter = RunFrenettrack("train " + cfg.string() + " --out " + (dir.path() / "short").string() + " --steps 1200");
  EXPECT_EQ(shorter.exit_code, 0) << shorter.err;
  EXPECT_NE(shorter.out.find(": 1200 steps of ddpg"), std::string::npos) << shorter.out;
  // A second train into the same folder without --resume is refused.
  EXPECT_EQ(RunFrenettrack("train " + cfg.string() + " --out " + out.string()).exit_code, 2);
}

// A run stopped at 2000 steps and resumed to 3000 ends with the uninterrupted run's checkpoint, byte for
// byte. Returns the uninterrupted run's stdout.
std::string ExpectResumeExact(const std::string& extra) {
  TempDir dir;
  const auto whole = dir.path() / "whole", parts = dir.path() / "parts";
  const CommandResult w = RunFrenettrack("train " + dir.Write("a.yaml", Config(3000, extra)).string() + " --out " + whole.string());
  EXPECT_EQ(w.exit_code, 0) << w.err;
  EXPECT_EQ(RunFrenettrack("train " + dir.Write("b.yaml", Config(2000, extra)).string() + " --out " + parts.string()).exit_code, 0);
  const CommandResult r = RunFrenettrack("train " + dir.Write("c.yaml", Config(3000, extra)).string() + " --out " +
                                         parts.string() + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string a = ReadFile(whole / "checkpoint.ckpt"), b = ReadFile(parts / "checkpoint.ckpt");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a.size(), b.size());
  size_t first = 0;
  while (first < a.size() && first < b.size() && a[first] == b[first]) ++first;
  EXPECT_EQ(first, a.size()) << "checkpoints differ from byte " << first;
  return w.out;
}

TEST(Train, ResumeContinuesExactlyAsTheUninterruptedRun) { ExpectResumeExact(""); }

// Four egos explore in one SUMO (with `extra`): the budget is met (a step's transitions are all taken, so
// it may end a few past it), and a resume is as exact as with one.
void ExpectFourEgosMeetTheBudgetAndResumeExactly(const std::string& extra) {
  const std::string out = ExpectResumeExact(extra + "egos: 4\n");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(": (\\d+) steps of ddpg on 1 rank .*, (kinematic|dynamic) plant;"))) << out;
  EXPECT_GE(std::stol(m[1]), 3000);
  EXPECT_LE(std::stol(m[1]), 3000 + 3);  // at most egos - 1 past the last round's end
}

TEST(Train, SeveralEgosInOneSumoTrainAndResumeExactly) { ExpectFourEgosMeetTheBudgetAndResumeExactly(""); }

// Learning on a second thread while the next step is collected: as deterministic and as exactly
// resumable as learning in turn, with one ego and with several.
TEST(Train, OverlappedLearningResumesExactly) { ExpectResumeExact("overlap: true\n"); }
TEST(Train, OverlappedLearningWithSeveralEgosResumesExactly) {
  ExpectFourEgosMeetTheBudgetAndResumeExactly("overlap: true\n");
}

// SUMO dies mid-training (SIGABRT at SUMO's 1,500th step, once: FRENETTRACK_TEST_SUMO_ABORT, as SUMO's
// assertions do): the training goes on and says so, the aborted episode is replaced by another, the same
// seed gives the same bytes, a resume equals the uninterrupted run, and the result is not the training
// without the abort (the replacement really is another episode).
// With `--backend traci` SUMO is a process of its own: the training survives its death in place, and
// collects the rest of the round from a fresh episode instead of starting again from the checkpoint.
void ExpectAnAbortCostsOneEpisode(const std::string& extra, bool ppo, int abort_at = 1500, const std::string& backend = "") {
  TempDir dir;
  const auto config = [&](long steps) { return ppo ? PpoConfig(steps, extra) : Config(steps, extra); };
  const auto train = [&](const std::string& name, long steps, const std::filesystem::path& out, const std::string& more) {
    return RunCommand("FRENETTRACK_TEST_SUMO_ABORT=" + std::to_string(abort_at) + ":" + (dir.path() / (name + ".aborted")).string() + " " +
                      FrenetTrackBinary() + " train " + dir.Write(name + ".yaml", config(steps)).string() + " --out " +
                      out.string() + (backend.empty() ? "" : " --backend " + backend) + more);
  };
  const auto a = dir.path() / "a", again = dir.path() / "again", parts = dir.path() / "parts", clean = dir.path() / "clean";
  const CommandResult r = train("a", 3000, a, "");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("Assertion injected"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(backend == "traci" ? "SUMO abort on rank 0 in the episode seeded" : "SUMO abort (signal 6 (Aborted)) in the episode seeded"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SUMO aborts 1"), std::string::npos) << "the progress line counts it\n" << r.err;
  const auto state = nlohmann::json::parse(ReadFile(a / "state.json"));
  EXPECT_EQ(state.at("sumo_aborts").size(), 1u) << state.dump();
  std::string last;
  std::ifstream log(a / "log.csv");
  for (std::string line; std::getline(log, line);) last = line;
  EXPECT_EQ(last.substr(last.rfind(',') + 1), "1") << "the log's sumo_aborts column: " << last;
  EXPECT_EQ(train("again", 3000, again, "").exit_code, 0);
  const std::string ckpt = ReadFile(a / "checkpoint.ckpt");
  ASSERT_FALSE(ckpt.empty());
  EXPECT_TRUE(ckpt == ReadFile(again / "checkpoint.ckpt")) << "same seed, other bytes";
  EXPECT_EQ(train("parts", 2000, parts, "").exit_code, 0);
  const CommandResult resumed = train("parts", 3000, parts, " --resume");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.err.find("SUMO abort "), std::string::npos) << "one abort only\n" << resumed.err;
  EXPECT_TRUE(ckpt == ReadFile(parts / "checkpoint.ckpt")) << "the resume is another training";
  EXPECT_EQ(RunFrenettrack("train " + dir.Write("clean.yaml", config(3000)).string() + " --out " + clean.string()).exit_code, 0);
  EXPECT_FALSE(ckpt == ReadFile(clean / "checkpoint.ckpt")) << "the abort changed nothing: it was not in a training episode";
}

TEST(TrainAbort, ASumoAbortCostsOneEpisode) { ExpectAnAbortCostsOneEpisode("", false); }
TEST(TrainAbort, ASumoAbortCostsOneEpisodeWithSeveralEgosAndOverlap) {
  // Three egos take three transitions a SUMO step: the abort comes earlier, after the first checkpoint.
  ExpectAnAbortCostsOneEpisode("egos: 3\noverlap: true\n", false, 600);
}
TEST(TrainAbort, ASumoAbortCostsOneEpisodeOfPpo) { ExpectAnAbortCostsOneEpisode("ppo: {rollout: 500}\n", true); }
TEST(TrainAbort, OverTraciASumoAbortCostsOneEpisodeInPlace) { ExpectAnAbortCostsOneEpisode("", false, 1500, "traci"); }
TEST(TrainAbort, OverTraciASumoAbortCostsOneSimulationOfSeveralOverlappedEgos) {
  ExpectAnAbortCostsOneEpisode("egos: 3\noverlap: true\n", false, 600, "traci");
}

// The MPI tests need a build with MPI (it is optional; mpi_world_none_test covers the build without).
class TrainMpi : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!FT_WITH_MPI) GTEST_SKIP() << "this build has no MPI (libopenmpi-dev was not found)";
  }
};

// Two ranks under mpirun: rank 1 explores with its own libsumo, rank 0 learns from both.
CommandResult Mpirun(int ranks, const std::string& args) {
  // Shared memory between the ranks: they open no TCP ports (see docs/reliability.md, network exposure).
  // Open MPI keeps its runtime's memory until exit, in components LeakSanitizer cannot name (a
  // sanitized build would report it as ours): leak checks are off for these runs only.
  return RunCommand("ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" " + std::string(FT_MPIEXEC) + " --allow-run-as-root --oversubscribe --mca btl self,vader -np " +
                    std::to_string(ranks) + " " + FrenetTrackBinary() + " " + args);
}

// Two 2-rank runs give the same checkpoint, a run resumed half-way the same again, and one process with
// the same seed another (the other rank's steps really are in it).
// `slack`: steps a run may end past its budget (several egos take a step's transitions together).
void ExpectTwoRanksDeterministicAndResumable(const std::string& algorithm, const std::string& extra, int slack = 0) {
  TempDir dir;
  const auto config = [&](long steps) {
    return algorithm == "ppo" ? PpoConfig(steps, extra) : "algorithm: " + algorithm + "\n" + Config(steps, extra).substr(16);
  };
  const auto full = dir.Write("full.yaml", config(3000)), part = dir.Write("part.yaml", config(2000));
  const auto a = dir.path() / "a", b = dir.path() / "b", c = dir.path() / "c", one = dir.path() / "one";
  const CommandResult ra = Mpirun(2, "train " + full.string() + " --out " + a.string());
  ASSERT_EQ(ra.exit_code, 0) << ra.out << ra.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(ra.out, m, std::regex(": (\\d+) steps of " + algorithm + " on 2 ranks"))) << ra.out;
  EXPECT_GE(std::stol(m[1]), 3000);
  EXPECT_LE(std::stol(m[1]), 3000 + slack);
  ASSERT_EQ(Mpirun(2, "train " + full.string() + " --out " + b.string()).exit_code, 0);
  EXPECT_EQ(ReadFile(a / "checkpoint.ckpt"), ReadFile(b / "checkpoint.ckpt"));
  ASSERT_EQ(Mpirun(2, "train " + part.string() + " --out " + c.string()).exit_code, 0);
  ASSERT_EQ(Mpirun(2, "train " + full.string() + " --out " + c.string() + " --resume").exit_code, 0);
  EXPECT_EQ(ReadFile(a / "checkpoint.ckpt"), ReadFile(c / "checkpoint.ckpt"));
  ASSERT_EQ(RunFrenettrack("train " + full.string() + " --out " + one.string()).exit_code, 0);
  EXPECT_NE(ReadFile(a / "checkpoint.ckpt"), ReadFile(one / "checkpoint.ckpt"));
}

TEST_F(TrainMpi, TwoRanksAreDeterministicResumeExactlyAndDifferFromOne) { ExpectTwoRanksDeterministicAndResumable("ddpg", ""); }
// Each rank explores with several egos in its own SUMO.
TEST_F(TrainMpi, TwoRanksWithSeveralEgosEachAreDeterministicAndResumeExactly) {
  ExpectTwoRanksDeterministicAndResumable("ddpg", "egos: 3\n", 4);
}

// Under mpirun each rank drives its SUMO over TraCI, so SUMO dying on one rank (SIGABRT into the server at
// that rank's `abort_at`-th step, once: FRENETTRACK_TEST_SUMO_ABORT given to that rank only) costs that
// rank its round's share, collected again from another episode: the job goes on and says so, the same seed
// gives the same bytes, a resume equals the uninterrupted run, and the abort did change the training.
// By default a rank > 0 runs its SUMO (libsumo) in a worker child, which SUMO's abort ends instead of the rank;
// with `--backend traci` it is a server, whose death a rank survives in place; rank 0 always uses TraCI.
void ExpectAnAbortOnARankCostsOneEpisode(const std::string& algorithm, const std::string& extra, int rank, int abort_at,
                                         const std::string& backend = "") {
  TempDir dir;
  const auto config = [&](long steps) {
    return algorithm == "ppo" ? PpoConfig(steps, extra) : "algorithm: " + algorithm + "\n" + Config(steps, extra).substr(16);
  };
  const auto full = dir.Write("full.yaml", config(3000)), part = dir.Write("part.yaml", config(2000));
  const auto train = [&](const std::string& name, const std::filesystem::path& cfg, const std::string& more) {
    const std::string args = " train " + cfg.string() + " --out " + (dir.path() / name).string() + more +
                             (backend.empty() ? "" : " --backend " + backend);
    const std::string aborting = "-x FRENETTRACK_TEST_SUMO_ABORT=" + std::to_string(abort_at) + ":" +
                                 (dir.path() / (name + ".aborted")).string() + " " + FrenetTrackBinary() + args;
    const std::string plain = FrenetTrackBinary() + args;
    return RunCommand("ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" " + std::string(FT_MPIEXEC) +
                      " --allow-run-as-root --oversubscribe --mca btl self,vader -np 1 " + (rank == 0 ? aborting : plain) +
                      " : -np 1 " + (rank == 0 ? plain : aborting));
  };
  const CommandResult r = train("a", full, "");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("Assertion injected"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SUMO abort on rank " + std::to_string(rank) + " in the episode seeded"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SUMO aborts 1"), std::string::npos) << "the progress line counts it\n" << r.err;
  const auto state = nlohmann::json::parse(ReadFile(dir.path() / "a" / "state.json"));
  EXPECT_EQ(state.at("sumo_aborts").size(), rank == 0 ? 1u : 0u) << state.dump();
  EXPECT_EQ(state.at("rank_sumo_aborts").get<int>(), rank == 0 ? 0 : 1) << state.dump();
  std::string last;
  std::ifstream log(dir.path() / "a" / "log.csv");
  for (std::string line; std::getline(log, line);) last = line;
  EXPECT_EQ(last.substr(last.rfind(',') + 1), "1") << "the log's sumo_aborts column: " << last;
  const std::string ckpt = ReadFile(dir.path() / "a" / "checkpoint.ckpt");
  ASSERT_FALSE(ckpt.empty());
  const CommandResult again = train("again", full, "");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(ckpt == ReadFile(dir.path() / "again" / "checkpoint.ckpt")) << "same seed, other bytes";
  const CommandResult first = train("parts", part, "");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const CommandResult resumed = train("parts", full, " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.err.find("SUMO abort on rank"), std::string::npos) << "one abort only\n" << resumed.err;
  EXPECT_NE(resumed.err.find("SUMO aborts 1"), std::string::npos) << "the resume keeps the count\n" << resumed.err;
  EXPECT_TRUE(ckpt == ReadFile(dir.path() / "parts" / "checkpoint.ckpt")) << "the resume is another training";
  const CommandResult clean = Mpirun(2, "train " + full.string() + " --out " + (dir.path() / "clean").string());
  ASSERT_EQ(clean.exit_code, 0) << "the run without an abort\n" << clean.out << clean.err;
  EXPECT_FALSE(ckpt == ReadFile(dir.path() / "clean" / "checkpoint.ckpt")) << "the abort changed nothing";
}

TEST_F(TrainMpi, ASumoAbortOnARolloutRankCostsOneEpisode) { ExpectAnAbortOnARankCostsOneEpisode("ddpg", "", 1, 1500); }
TEST_F(TrainMpi, ASumoAbortOnARolloutRankOverTraciCostsOneEpisode) {
  ExpectAnAbortOnARankCostsOneEpisode("ddpg", "", 1, 1500, "traci");
}
TEST_F(TrainMpi, ASumoAbortOnARankWithSeveralEgosCostsOneSimulation) {
  ExpectAnAbortOnARankCostsOneEpisode("ddpg", "egos: 3\n", 1, 600);
}
// PPO: rank 0 collects a share of each rollout too, and its SUMO dies there.
TEST_F(TrainMpi, ASumoAbortOnTheLearnersRankCostsOneEpisodeOfPpo) {
  ExpectAnAbortOnARankCostsOneEpisode("ppo", "ppo: {rollout: 500}\n", 0, 600);
}

TEST_F(TrainMpi, BadConfigIsOneErrorAndExitTwo) {
  TempDir dir;
  const CommandResult r = Mpirun(2, "train " + dir.Write("bad.yaml", "algorithm: ddpg\nscenarios: [nowhere.yaml]\n").string() +
                                        " --out " + (dir.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  size_t count = 0;
  for (size_t at = r.err.find("nowhere.yaml: file not found"); at != std::string::npos;
       at = r.err.find("nowhere.yaml: file not found", at + 1)) {
    ++count;
  }
  EXPECT_EQ(count, 1u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o"));
}

pid_t StartTrain(const std::filesystem::path& cfg, const std::filesystem::path& out, bool resume,
                 const std::filesystem::path& err) {
  std::vector<std::string> args{"train", cfg.string(), "--out", out.string()};
  if (resume) args.push_back("--resume");
  return SpawnFrenettrack(args, "/dev/null", err);
}

// The last step count the progress bar showed, and the step a resume started from (-1 if absent).
long long LastProgress(const std::string& err) {
  static const std::regex bar("\\] ([0-9]+)/[0-9]+ steps");
  long long last = -1;
  for (auto it = std::sregex_iterator(err.begin(), err.end(), bar); it != std::sregex_iterator(); ++it) {
    last = std::stoll((*it)[1]);
  }
  return last;
}

long long ResumedAt(const std::string& err) {
  std::smatch m;
  static const std::regex line("resuming .* at step ([0-9]+)");
  return std::regex_search(err, m, line) ? std::stoll(m[1]) : -1;
}

TEST(TrainCrash, KillNineAtRandomMomentsLosesAtMostOneCheckpointInterval) {
  TempDir dir;
  // SIGKILL leaves a run's temporary files (SUMO's log, its copy of a net) where they are: in the test's folder.
  const auto tmp = dir.path() / "tmp";
  std::filesystem::create_directories(tmp);
  setenv("TMPDIR", tmp.c_str(), 1);
  const long long interval = 500;
  std::string text = Config(10000000);
  text.replace(text.find("checkpoint_every: 1000"), 22, "checkpoint_every: " + std::to_string(interval));
  const auto cfg = dir.Write("long.yaml", text);
  const auto out = dir.path() / "out";
  std::mt19937 rng(20261213);  // fixed, so a failure repeats with the same kill times
  std::uniform_int_distribution<int> wait_ms(200, 1500);
  long long progress_at_kill = -1;
  for (int kill_no = 0; kill_no <= 5; ++kill_no) {
    const auto err = dir.path() / ("err" + std::to_string(kill_no) + ".txt");  // each run its own
    const pid_t pid = StartTrain(cfg, out, kill_no > 0, err);
    if (kill_no > 0) {
      // The previous run's checkpoint loaded: the resume says where it starts, within one interval.
      for (int i = 0; i < 200 && ResumedAt(ReadFile(err)) < 0; ++i) usleep(20000);
      const long long resumed = ResumedAt(ReadFile(err));
      ASSERT_GE(resumed, 0) << "kill " << kill_no << ": no resume line\n" << ReadFile(err);
      EXPECT_GE(resumed, progress_at_kill - interval) << "kill " << kill_no;
      EXPECT_EQ(resumed % interval, 0) << "kill " << kill_no;
      if (kill_no == 5) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        break;
      }
      // Kill it while it trains, not while it starts (a sanitized build starts slowly).
      for (int i = 0; i < 1500 && LastProgress(ReadFile(err)) <= resumed; ++i) usleep(20000);
    } else {
      for (int i = 0; i < 1500 && !std::filesystem::exists(out / "checkpoint.ckpt"); ++i) usleep(20000);
    }
    usleep(static_cast<useconds_t>(wait_ms(rng)) * 1000);
    progress_at_kill = LastProgress(ReadFile(err));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "kill " << kill_no << " came after the run ended";
  }
  // A last resume with a budget just past the checkpoint runs to the end and leaves a clean folder.
  const CommandResult r = RunFrenettrack("train " + dir.Write("end.yaml", Config(interval)).string() + " --out " +
                                         out.string() + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  // One log row per interval, none twice, none missing: rows past the checkpoint at a kill were dropped
  // and written again by the resumed run.
  const long long final_steps = nlohmann::json::parse(ReadFile(out / "state.json")).at("steps").get<long long>();
  std::ifstream log(out / "log.csv");
  std::string line;
  std::getline(log, line);
  long long expected = 0;
  while (std::getline(log, line)) {
    expected += interval;
    EXPECT_EQ(std::stoll(line.substr(0, line.find(','))), expected) << line;
  }
  EXPECT_EQ(expected, final_steps);
  EXPECT_GE(final_steps, interval);
}

// Ctrl-C and SIGTERM save the current state (nothing lost, not even part of an interval) and exit 0.
TEST(Train, SigintAndSigtermSaveAndExitZero) {
  for (const int sig : {SIGINT, SIGTERM}) {
    TempDir dir;
    const auto cfg = dir.Write("long.yaml", Config(10000000));
    const auto out = dir.path() / "out", err = dir.path() / "err.txt";
    const pid_t pid = StartTrain(cfg, out, false, err);
    for (int i = 0; i < 300 && !std::filesystem::exists(out / "checkpoint.ckpt"); ++i) usleep(50000);
    ASSERT_TRUE(std::filesystem::exists(out / "checkpoint.ckpt"));
    usleep(300000);
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << sig;
    EXPECT_EQ(WEXITSTATUS(status), 0) << sig;
    const long long shown = LastProgress(ReadFile(err));
    const CommandResult r = RunFrenettrack("train " + dir.Write("done.yaml", Config(1)).string() + " --out " +
                                           out.string() + " --resume");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(ResumedAt(r.err), shown) << sig << ": the signal's save is the last step shown\n" << r.err;
  }
}

// PPO under mpirun: one iteration's rollout split between the ranks, the same length as one process.
TEST_F(TrainMpi, PpoTwoRanksAreDeterministicAndResumeExactly) {
  ExpectTwoRanksDeterministicAndResumable("ppo", "ppo: {rollout: 500}\n");
}

// The reward weights and the hyper-parameters in the config are the ones trained with: changing one
// changes the training, and the same config gives the same bytes.
TEST(Train, RewardWeightsAndHyperParametersFromTheConfigAreUsed) {
  TempDir dir;
  const auto train = [&](const std::string& name, const std::string& yaml) {
    const auto out = dir.path() / name;
    const CommandResult r = RunFrenettrack("train " + dir.Write(name + ".yaml", yaml).string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << name << r.err;
    return ReadFile(out / "checkpoint.ckpt");
  };
  const std::string base = train("base", Config(1000)), again = train("again", Config(1000));
  ASSERT_FALSE(base.empty());
  EXPECT_EQ(base, again);
  EXPECT_NE(train("reward", Config(1000, "reward: {lateral: 5, progress: 0}\n")), base);
  EXPECT_NE(train("kinematic", Config(1000, "plant: kinematic\n")), base);  // default.yaml's plant is dynamic
  EXPECT_NE(train("sgd", DdpgKeys(", optimizer: sgd, momentum: 0.5")), base);
  EXPECT_NE(train("ou", DdpgKeys(", noise: ou, ou_theta: 0.3")), base);
  EXPECT_NE(train("twin", DdpgKeys(", twin_critics: true, policy_delay: 2, target_noise: 0.2")), base);
  EXPECT_NE(train("every", DdpgKeys(", train_every: 4")), base);
  EXPECT_NE(train("mirror", DdpgKeys(", mirror: true")), base);
  EXPECT_NE(train("egos", Config(1000, "egos: 4\n")), base);
  // The behaviour policy one step behind: another training (the flag and the key are the same switch).
  const std::string overlap = train("overlap", Config(1000, "overlap: true\n"));
  EXPECT_NE(overlap, base);
  const auto flag = dir.path() / "flag";
  EXPECT_EQ(RunFrenettrack("train " + dir.Write("flag.yaml", Config(1000)).string() + " --out " + flag.string() + " --overlap").exit_code, 0);
  EXPECT_EQ(ReadFile(flag / "checkpoint.ckpt"), overlap);
  const std::string ppo = PpoConfig(1000, "ppo: {rollout: 500}\n");
  const std::string ppo_base = train("ppo", ppo);
  EXPECT_NE(train("ppo_epochs", PpoConfig(1000, "ppo: {rollout: 500, epochs: 3, clip: 0.1, lambda: 0.9}\n")),
            ppo_base);
}

// The selection drives each validation scenario once per condition of `eval:` (speeds, and the slowest
// actuator of the ranges), counting a failed run as 1 m: the log's figure is the mean of the same runs
// driven one by one with `run` (seed 1000000 + 1000 per condition).
TEST(Train, SelectionDrivesEveryConditionOfEvalAndCountsAFailedRunAsOneMetre) {
  TempDir dir;
  // Two validation scenarios: the default road, which a policy trained this briefly leaves, and its first
  // edge's last 7 m, which any policy completes before it could leave the lane (so both kinds of run are
  // in the mean, whatever this machine's rounding makes of the training).
  const auto short_route = dir.Write("short.yaml", "net: " + (SourceDir() / "networks/s_curve/s_curve.net.xml").string() +
                                                       "\nego: {plant: dynamic, route: [e1], depart_pos: 170, speed: 8}\nduration: 20\n");
  const std::string base = "algorithm: ddpg\nscenarios: [" + (SourceDir() / "scenarios/ring.yaml").string() +
                           "]\neval_scenarios: [" + (SourceDir() / "scenarios/default.yaml").string() + ", " +
                           short_route.string() +
                           "]\nsteps: 10000\nseed: 4\ncheckpoint_every: 1000\neval_every: 10000\n"
                           "randomize: {speed: [8, 16], lag: [0.1, 0.3], delay: [0.05, 0.2]}\n"
                           "ddpg: {hidden: [32, 32], batch: 64, buffer: 5000, learning_starts: 500}\n";
  const auto selected = [&](const std::string& name, const std::string& extra) {
    const auto out = dir.path() / name;
    const CommandResult r = RunFrenettrack("train " + dir.Write(name + ".yaml", base + extra).string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream log(out / "log.csv");
    std::string header, line, last;
    std::getline(log, header);
    while (std::getline(log, line)) last = line;
    // The column named eval_lateral_rmse_m, wherever it is.
    const auto column = std::count(header.begin(), header.begin() + static_cast<long>(header.find("eval_lateral_rmse_m")), ',');
    std::stringstream cells(last);
    std::string cell;
    for (long i = 0; i <= column; ++i) std::getline(cells, cell, ',');
    return std::pair{std::stod(cell), out / "best.ckpt"};
  };
  int completed = 0, failed = 0;
  const auto driven = [&](const std::filesystem::path& policy, const std::filesystem::path& scenario, const std::string& args) {
    const auto json = dir.path() / "m.json";
    const CommandResult r = RunFrenettrack("run " + scenario.string() + " --controller ddpg --policy " + policy.string() +
                                           " " + args + " --json " + json.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json m = nlohmann::json::parse(ReadFile(json));
    (m.at("completed").get<bool>() ? completed : failed)++;
    return m.at("completed").get<bool>() ? m.at("lateral_rmse_m").get<double>() : 1.0;
  };
  // Validation runs scenario i of condition k with seed 1000000 + i + 1000 k.
  const std::vector<std::filesystem::path> scenarios{SourceDir() / "scenarios/default.yaml", short_route};
  const auto mean_over = [&](const std::filesystem::path& policy, const std::vector<std::string>& conditions) {
    double sum = 0.0;
    for (size_t k = 0; k < conditions.size(); ++k) {
      for (size_t i = 0; i < scenarios.size(); ++i) {
        sum += driven(policy, scenarios[i], "--seed " + std::to_string(1000000 + i + 1000 * k) + " " + conditions[k]);
      }
    }
    return sum / static_cast<double>(conditions.size() * scenarios.size());
  };
  const auto [four, policy] = selected("four", "eval: {speeds: [8, 12], slowest_actuator: true}\n");
  EXPECT_NEAR(four, mean_over(policy, {"--speed 8", "--speed 8 --lag 0.3 --delay 0.2", "--speed 12", "--speed 12 --lag 0.3 --delay 0.2"}), 1e-5);
  // Without the key: each scenario once, at its own speed and actuator.
  const auto [one, own] = selected("one", "");
  EXPECT_NEAR(one, mean_over(own, {""}), 1e-5);
  EXPECT_GT(completed, 0) << "the test needs a completed run";
  EXPECT_GT(failed, 0) << "the test needs a failed run";
}

TEST(Train, BadConfigsAreClearErrors) {
  TempDir dir;
  const auto out = (dir.path() / "o").string();
  const struct {
    std::string yaml, expected;
  } cases[] = {
      {Config(100, "learning_rate: 3\n"), "learning_rate: unknown key"},
      {"algorithm: sarsa\nscenarios: [x.yaml]\n", "algorithm: expected one of ddpg, td3, ppo, ddpg_cartesian, ppo_cartesian, ddpg_mpc, got 'sarsa'"},
      {"algorithm: ddpg\n", "scenarios: expected at least one training scenario"},
      {"algorithm: ddpg\nscenarios: [nowhere.yaml]\n", "nowhere.yaml: file not found"},
      {Config(100, "").replace(Config(100, "").find("speed: [8, 16]"), 14, "speed: [16, 8]"), "randomize.speed: expected lo <= hi"},
      {Config(100, "").replace(Config(100, "").find("delay: [0.05, 0.2]"), 18, "delay: [0.05, 0.2], slow_share: 1.5"),
       "randomize.slow_share"},
      // Every hyper-parameter and reward weight is a key, checked like the others.
      {Config(100, "reward: {lateral: 2, curvature: 1}\n"), "reward.curvature: unknown key"},
      {Config(100, "reward: {off_road: -5}\n"), "reward.off_road"},
      {DdpgKeys(", optimizer: rmsprop"), "ddpg.optimizer: expected adam or sgd, got 'rmsprop'"},
      {DdpgKeys(", noise: pink"), "ddpg.noise: expected gaussian, ou or none, got 'pink'"},
      {DdpgKeys(", twin_critics: maybe"), "ddpg.twin_critics"},
      {PpoConfig(100, "ppo: {rollout: 100, minibatch: 200}\n"), "ppo.minibatch: expected in [1, rollout]"},
      {PpoConfig(100, "ppo: {lambda: 1.5}\n"), "ppo.lambda"},
      // The splits share no net: a test net trained or selected on is refused, naming both.
      {Config(100, "test_scenarios: [" + (SourceDir() / "scenarios/geo_road.yaml").string() + "]\n"),
       "test_scenarios: " + (SourceDir() / "scenarios/geo_road.yaml").string() + " drives on"},
      {Config(100, "test_scenarios: [" + (SourceDir() / "scenarios/default.yaml").string() + "]\n"),
       "a net of scenarios too"},
      {Config(100, "plant: rigid\n"), "plant: expected kinematic or dynamic, got 'rigid'"},
      {Config(100, "eval: {speeds: [10, fast]}\n"), "eval.speeds: expected speeds in [0.5, 70] m/s, got 'fast'"},
      {Config(100, "eval: {slowest: true}\n"), "eval.slowest: unknown key"},
      {std::regex_replace(Config(100, "eval: {slowest_actuator: true}\n"), std::regex(", lag: .*0\\.2\\]"), ""),
       "eval.slowest_actuator: expected randomize: {lag: [min, max], delay: [min, max]}"},
      {Config(100, "egos: 0\n"), "egos: expected"},
      {PpoConfig(100, "egos: 4\n"), "egos: expected 1 for ppo"},
      {PpoConfig(100, "overlap: true\n"), "overlap: expected false for ppo"},
      {Config(100, "overlap: maybe\n"), "overlap: expected"},
      {DdpgKeys(", train_every: 0"), "ddpg.train_every"},
      {"algorithm: ddpg_cartesian\n" + DdpgKeys(", mirror: true").substr(16), "ddpg.mirror: expected false for ddpg_cartesian"},
      // The range of the residual is a choice only on the MPC; the feed-forward's is fixed.
      {DdpgKeys(", residual_range: 0.02"), "ddpg.residual_range: only for a residual on an MPC (ddpg_mpc)"},
      {"algorithm: ddpg_mpc\n" + DdpgKeys(", residual_range: 2").substr(16), "ddpg.residual_range"},
      // A section of the other family would otherwise be read and never used.
      {"algorithm: ppo\n" + DdpgKeys(", mirror: true").substr(16), "ddpg: not used by ppo; expected a ppo: section"},
      {Config(100, "ppo: {lr: 0.001}\n"), "ppo: not used by ddpg; expected a ddpg: section"},
  };
  for (const auto& c : cases) {
    const CommandResult r = RunFrenettrack("train " + dir.Write("bad.yaml", c.yaml).string() + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << c.yaml << r.err;
    EXPECT_EQ(LineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
  EXPECT_EQ(RunFrenettrack("train " + dir.Write("ok.yaml", Config(100)).string() + " --out " + out + " --resume").exit_code, 2);
}

// A resume drives the plant the training started on: another one is refused, naming both, and the
// folder is left as it was.
TEST(Train, ResumeWithAnotherPlantIsRefused) {
  TempDir dir;
  const auto cfg = dir.Write("t.yaml", Config(1000, "plant: dynamic\n"));
  const auto out = dir.path() / "out";
  ASSERT_EQ(RunFrenettrack("train " + cfg.string() + " --out " + out.string()).exit_code, 0);
  const std::string before = ReadFile(out / "checkpoint.ckpt");
  const auto more = dir.Write("more.yaml", Config(2000, "plant: dynamic\n"));
  const CommandResult r = RunFrenettrack("train " + more.string() + " --out " + out.string() + " --resume --plant kinematic");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(LineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("trained on the dynamic plant, and this run asks for kinematic"), std::string::npos) << r.err;
  EXPECT_EQ(ReadFile(out / "checkpoint.ckpt"), before);
  // The same plant resumes.
  EXPECT_EQ(RunFrenettrack("train " + more.string() + " --out " + out.string() + " --resume").exit_code, 0);
  EXPECT_NE(ReadFile(out / "checkpoint.ckpt"), before);
}

// best.ckpt is the best of the validation runs `eval:` names: a resume with other ones would compare its
// figures with a best measured elsewhere, so it is refused, naming both, and the folder is left as it was.
TEST(Train, ResumeWithAnotherSelectionIsRefused) {
  TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_EQ(RunFrenettrack("train " + dir.Write("t.yaml", Config(1000)).string() + " --out " + out.string()).exit_code, 0);
  const std::string before = ReadFile(out / "checkpoint.ckpt"), state = ReadFile(out / "state.json");
  const auto other = dir.Write("other.yaml", Config(2000, "eval: {speeds: [10, 20], slowest_actuator: true}\n"));
  const CommandResult r = RunFrenettrack("train " + other.string() + " --out " + out.string() + " --resume");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(LineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("best.ckpt was chosen at speeds own, actuator own, and this run asks for speeds 10,20 m/s, "
                       "actuator own and lag 0.3 s / delay 0.2 s (the config's eval:)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(ReadFile(out / "checkpoint.ckpt"), before);
  EXPECT_EQ(ReadFile(out / "state.json"), state);
  EXPECT_EQ(RunFrenettrack("train " + dir.Write("same.yaml", Config(2000)).string() + " --out " + out.string() + " --resume").exit_code, 0);
  EXPECT_NE(ReadFile(out / "checkpoint.ckpt"), before);
}

}  // namespace
}  // namespace ft::test

namespace ft::test {
namespace {

TEST(Eval, EveryControllerSeedAndConditionIsOneJsonEntry) {
  TempDir dir;
  const auto json = dir.path() / "e.json";
  const CommandResult r = RunFrenettrack("eval --scenarios " + (SourceDir() / "scenarios/geo_road.yaml").string() +
                                         " --controllers ddpg,lqr --seeds 2 --speed 10,14 --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.size(), 2u * 2u * 2u);
  for (const auto& m : j) {
    EXPECT_TRUE(m["completed"].get<bool>());
    EXPECT_TRUE(m.contains("speed") && m.contains("lag") && m.contains("delay"));
  }
  EXPECT_NE(r.out.find("| geo_road | dynamic | 14.0 | 0.20/0.10 |"), std::string::npos) << r.out;  // eval's default plant
  EXPECT_EQ(j[0]["plant"], "dynamic");
}

std::vector<std::map<std::string, std::string>> ReadCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (line.back() == ',') cells.emplace_back();
    if (header.empty()) {
      header = cells;
      continue;
    }
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// The table's RMSE is over the completed runs only, with a 95% interval, and the failed runs are counted
// by cause; the comfort columns are the completed runs' means too: feedforward (no feedback) leaves the road of the default scenario on the dynamic plant in every
// run, LQR completes every run.
TEST(Eval, RmseOverCompletedRunsAndFailuresByCauseInTheCsv) {
  TempDir dir;
  const auto json = dir.path() / "e.json", csv = dir.path() / "e.csv";
  const CommandResult r = RunFrenettrack("eval --scenarios " + (SourceDir() / "scenarios/default.yaml").string() +
                                         " --controllers lqr,feedforward --seeds 3 --plant dynamic --speed 12 --json " +
                                         json.string() + " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(json);
  const nlohmann::json runs = nlohmann::json::parse(in);
  ASSERT_EQ(runs.size(), 6u);
  const auto rows = ReadCsv(csv);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    const std::string name = row.at("controller");
    std::vector<double> completed;
    double steer_rate = 0.0, jerk = 0.0, ratio = 0.0;  // sums over the completed runs
    std::map<std::string, int> causes;
    for (const auto& m : runs) {
      if (m["controller"] != name) continue;
      EXPECT_EQ(m["plant"], "dynamic");
      if (m["completed"].get<bool>()) {
        EXPECT_TRUE(m["failure"].is_null());
        completed.push_back(m["lateral_rmse_m"].get<double>());
        steer_rate += m["steer_rate_rms"].get<double>();
        jerk += m["lat_jerk_rms"].get<double>();
        ratio += m["speed_ratio"].get<double>();
      } else {
        std::string cause = m["failure"].get<std::string>();
        std::replace(cause.begin(), cause.end(), ' ', '_');
        ++causes["failed_" + cause];
      }
    }
    EXPECT_EQ(row.at("runs"), "3");
    EXPECT_EQ(std::stoi(row.at("completed")), static_cast<int>(completed.size())) << name;
    for (const char* col : {"failed_off_road", "failed_collision", "failed_insertion", "failed_time_limit"}) {
      EXPECT_EQ(std::stoi(row.at(col)), causes[col]) << name << " " << col;
    }
    EXPECT_EQ(row.at("plant"), "dynamic");
    if (completed.empty()) {
      EXPECT_EQ(row.at("lateral_rmse_mean_m"), "") << name;  // no number made of failed runs
      EXPECT_EQ(row.at("steer_rate_rms_mean_rad_s"), "") << name;
      EXPECT_EQ(row.at("lat_jerk_rms_mean_m_s3"), "") << name;
      EXPECT_EQ(row.at("speed_ratio_mean"), "") << name;
    } else {
      double mean = 0;
      for (double x : completed) mean += x / static_cast<double>(completed.size());
      EXPECT_NEAR(std::stod(row.at("lateral_rmse_mean_m")), mean, 1e-5) << name;
      EXPECT_FALSE(row.at("lateral_rmse_ci95_m").empty());
      const double n = static_cast<double>(completed.size());
      EXPECT_NEAR(std::stod(row.at("steer_rate_rms_mean_rad_s")), steer_rate / n, 1e-5 * (1.0 + steer_rate / n)) << name;
      EXPECT_NEAR(std::stod(row.at("lat_jerk_rms_mean_m_s3")), jerk / n, 1e-5 * (1.0 + jerk / n)) << name;
      EXPECT_NEAR(std::stod(row.at("speed_ratio_mean")), ratio / n, 1e-5) << name;
      EXPECT_GT(steer_rate, 0.0) << name;
    }
  }
  EXPECT_EQ(rows[0].at("controller"), "lqr");
  EXPECT_EQ(rows[0].at("completed"), "3");
  EXPECT_EQ(rows[1].at("controller"), "feedforward");
  EXPECT_EQ(rows[1].at("completed"), "0");
  EXPECT_NE(r.out.find("| - [3/3 failed: "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ft::test

namespace ft::test {
namespace {

TEST(Eval, PlotsArePngFigures) {
  TempDir dir;
  const auto figs = dir.path() / "figs";
  const CommandResult r = RunFrenettrack("eval --scenarios " + (SourceDir() / "scenarios/geo_road.yaml").string() +
                                         " --controllers ddpg,mpc --seeds 1 --plots " + figs.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"path_geo_road.png", "lateral_error_geo_road.png", "training_curves.png",
                        "rmse_geo_road_dynamic_v14_lag0.2_delay0.1.png"}) {
    const std::string bytes = ReadFile(figs / f);
    ASSERT_GT(bytes.size(), 5000u) << f;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << f;
  }
}

}  // namespace
}  // namespace ft::test

namespace ft::test {
namespace {

// `tune` searches on the training scenario and chooses on the validation one; the file it writes is what
// `eval --gains` drives with. The defaults are the search's first candidate, so the choice is never worse
// than them on validation; with the slow actuator in the objective, pure pursuit's defaults are far off.
TEST(Tune, GainsChosenOnValidationAndUsedByEval) {
  TempDir dir;
  const auto gains = dir.path() / "gains.json";
  const std::string train = (SourceDir() / "scenarios/default.yaml").string();
  const std::string val = (SourceDir() / "scenarios/geo_road.yaml").string();
  const CommandResult r = RunFrenettrack("tune --scenarios " + train + " --validation " + val +
                                         " --controllers pure_pursuit --speed 10 --jobs 3 --out " + gains.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // One run at a time chooses the same gains and objectives, to the bit.
  const auto one_job = dir.path() / "one_job.json";
  ASSERT_EQ(RunFrenettrack("tune --scenarios " + train + " --validation " + val +
                           " --controllers pure_pursuit --speed 10 --jobs 1 --out " + one_job.string()).exit_code, 0);
  nlohmann::json parallel = nlohmann::json::parse(ReadFile(gains)), serial = nlohmann::json::parse(ReadFile(one_job));
  parallel.erase("command");  // it names the --out file
  serial.erase("command");
  EXPECT_EQ(parallel, serial);
  std::ifstream in(gains);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& pp = j["controllers"]["pure_pursuit"];
  EXPECT_LT(pp["validation_objective_m"].get<double>(), pp["default_validation_objective_m"].get<double>());
  EXPECT_GT(pp["trials"].get<int>(), 10);
  EXPECT_NE(pp["gains"], pp["default_gains"]);
  EXPECT_NE(j["command"].get<std::string>().find("--validation " + val), std::string::npos);
  // eval with the file drives with those gains: another result than the defaults give.
  const auto with = dir.path() / "with.csv", without = dir.path() / "without.csv";
  const std::string eval = "eval --scenarios " + val + " --controllers pure_pursuit --seeds 1 --speed 10 --csv ";
  ASSERT_EQ(RunFrenettrack(eval + with.string() + " --gains " + gains.string()).exit_code, 0);
  ASSERT_EQ(RunFrenettrack(eval + without.string()).exit_code, 0);
  EXPECT_NE(ReadCsv(with).at(0).at("lateral_rmse_mean_m"), ReadCsv(without).at(0).at("lateral_rmse_mean_m"));
  // A file that is not a gains file, or names a gain the controller lacks, is refused in one line.
  for (const auto& [text, needle] : std::vector<std::pair<std::string, std::string>>{
           {"{}", "controllers: expected an object"},
           {R"({"controllers": {"pure_pursuit": {"gains": {"k_lookahaed": 1}}}})", "controllers.pure_pursuit"},
           {R"({"controllers": {"ddpg": {"gains": {}}}})", "controllers.ddpg: expected a controller with tunable gains"},
           {R"({"controllers": {"lqr": {"gains": {"r": -1}}}})", "controllers.lqr.gains.r: expected a positive number"}}) {
    const auto bad = dir.Write("bad.json", text);
    const CommandResult e = RunFrenettrack(eval + (dir.path() / "x.csv").string() + " --gains " + bad.string());
    EXPECT_EQ(e.exit_code, 2) << text;
    EXPECT_EQ(LineCount(e.err), 1) << e.err;
    EXPECT_NE(e.err.find(needle), std::string::npos) << e.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.csv"));
  }
}

}  // namespace
}  // namespace ft::test
