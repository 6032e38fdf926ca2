// `frenettrack train` over real SUMO: a short run, exact resume, SIGTERM, and config errors.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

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

std::string Bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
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
  // A second train into the same folder without --resume is refused.
  EXPECT_EQ(RunFrenettrack("train " + cfg.string() + " --out " + out.string()).exit_code, 2);
}

TEST(Train, ResumeContinuesExactlyAsTheUninterruptedRun) {
  TempDir dir;
  const auto whole = dir.path() / "whole", parts = dir.path() / "parts";
  ASSERT_EQ(RunFrenettrack("train " + dir.Write("a.yaml", Config(3000)).string() + " --out " + whole.string()).exit_code, 0);
  ASSERT_EQ(RunFrenettrack("train " + dir.Write("b.yaml", Config(2000)).string() + " --out " + parts.string()).exit_code, 0);
  const CommandResult r = RunFrenettrack("train " + dir.Write("c.yaml", Config(3000)).string() + " --out " +
                                         parts.string() + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = Bytes(whole / "checkpoint.ckpt"), b = Bytes(parts / "checkpoint.ckpt");
  ASSERT_EQ(a.size(), b.size());
  size_t first = 0;
  while (first < a.size() && a[first] == b[first]) ++first;
  EXPECT_EQ(first, a.size()) << "checkpoints differ from byte " << first;
}

TEST(Train, SigtermSavesAndExitsZero) {
  TempDir dir;
  const auto cfg = dir.Write("long.yaml", Config(10000000));
  const auto out = dir.path() / "out";
  const pid_t pid = fork();
  if (pid == 0) {
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    execl(FT_BINARY, FT_BINARY, "train", cfg.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for the first checkpoint, then stop it.
  for (int i = 0; i < 300 && !std::filesystem::exists(out / "checkpoint.ckpt"); ++i) usleep(50000);
  ASSERT_TRUE(std::filesystem::exists(out / "checkpoint.ckpt"));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  // The saved state loads: resuming with a budget already spent saves it again and stops.
  const auto done = dir.Write("done.yaml", Config(1));
  const CommandResult r = RunFrenettrack("train " + done.string() + " --out " + out.string() + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Two ranks under mpirun: rank 1 explores with its own libsumo, rank 0 learns from both.
CommandResult Mpirun(int ranks, const std::string& args) {
  return RunCommand(std::string(FT_MPIEXEC) + " --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " +
                    FrenetTrackBinary() + " " + args);
}

TEST(TrainMpi, TwoRanksAreDeterministicResumeExactlyAndDifferFromOne) {
  TempDir dir;
  const auto full = dir.Write("full.yaml", Config(3000)), part = dir.Write("part.yaml", Config(2000));
  const auto a = dir.path() / "a", b = dir.path() / "b", c = dir.path() / "c", one = dir.path() / "one";
  const CommandResult ra = Mpirun(2, "train " + full.string() + " --out " + a.string());
  ASSERT_EQ(ra.exit_code, 0) << ra.out << ra.err;
  EXPECT_NE(ra.out.find("3000 steps of ddpg on 2 ranks"), std::string::npos) << ra.out;
  ASSERT_EQ(Mpirun(2, "train " + full.string() + " --out " + b.string()).exit_code, 0);
  EXPECT_EQ(Bytes(a / "checkpoint.ckpt"), Bytes(b / "checkpoint.ckpt"));
  ASSERT_EQ(Mpirun(2, "train " + part.string() + " --out " + c.string()).exit_code, 0);
  ASSERT_EQ(Mpirun(2, "train " + full.string() + " --out " + c.string() + " --resume").exit_code, 0);
  EXPECT_EQ(Bytes(a / "checkpoint.ckpt"), Bytes(c / "checkpoint.ckpt"));
  // Rank 1's transitions really are in it: one process with the same seed learns something else.
  ASSERT_EQ(RunFrenettrack("train " + full.string() + " --out " + one.string()).exit_code, 0);
  EXPECT_NE(Bytes(a / "checkpoint.ckpt"), Bytes(one / "checkpoint.ckpt"));
}

TEST(TrainMpi, BadConfigIsOneErrorAndExitTwo) {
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
  const CommandResult ppo = Mpirun(2, "train " + dir.Write("ppo.yaml", "algorithm: ppo\n" + Config(100).substr(16)).string() +
                                          " --out " + (dir.path() / "p").string());
  EXPECT_EQ(ppo.exit_code, 2) << ppo.err;
  EXPECT_NE(ppo.err.find("on-policy"), std::string::npos) << ppo.err;
}

TEST(Train, BadConfigsAreClearErrors) {
  TempDir dir;
  const auto out = (dir.path() / "o").string();
  const struct {
    std::string yaml, expected;
  } cases[] = {
      {Config(100, "learning_rate: 3\n"), "learning_rate: unknown key"},
      {"algorithm: sarsa\nscenarios: [x.yaml]\n", "algorithm: expected ddpg, td3, ppo"},
      {"algorithm: ddpg\n", "scenarios: expected at least one training scenario"},
      {"algorithm: ddpg\nscenarios: [nowhere.yaml]\n", "nowhere.yaml: file not found"},
      {Config(100, "").replace(Config(100, "").find("speed: [8, 16]"), 14, "speed: [16, 8]"), "randomize.speed: expected lo <= hi"},
  };
  for (const auto& c : cases) {
    const CommandResult r = RunFrenettrack("train " + dir.Write("bad.yaml", c.yaml).string() + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << c.yaml << r.err;
    EXPECT_EQ(LineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
  EXPECT_EQ(RunFrenettrack("train " + dir.Write("ok.yaml", Config(100)).string() + " --out " + out + " --resume").exit_code, 2);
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
  EXPECT_NE(r.out.find("| geo_road | 14.0 | 0.20/0.10 |"), std::string::npos) << r.out;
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
  for (const char* f : {"path_geo_road.png", "lateral_error_geo_road.png", "training_curves.png"}) {
    const std::string bytes = Bytes(figs / f);
    ASSERT_GT(bytes.size(), 5000u) << f;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << f;
  }
}

}  // namespace
}  // namespace ft::test
