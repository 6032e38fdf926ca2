// The training library at its entry points, without the command line: the config as the learner gets
// it, and a whole (short) training through RunTrain.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/errors.h"
#include "plugin/training/config.h"
#include "plugin/training/state.h"
#include "plugin/training/train.h"
#include "tests/common/test_util.h"

namespace ft {
namespace {

std::string Bundled(const std::string& relative) { return (test::SourceDir() / relative).string(); }

TEST(TrainingConfig, TheBundledDdpgConfigAsTheLearnerGetsIt) {
  const TrainConfig c = LoadTrainConfig(Bundled("policy/models/train_ddpg.yaml"));
  EXPECT_EQ(c.algorithm, "ddpg");
  EXPECT_EQ(c.scenarios.size(), 6u);
  EXPECT_EQ(c.eval_scenarios.size(), 3u);
  EXPECT_EQ(c.test_scenarios.size(), 6u);
  EXPECT_EQ(c.steps, 600000);
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.ddpg.seed, 3u);  // the algorithm's seed is the training's
  EXPECT_EQ(c.ddpg.gamma, 0.98);
  EXPECT_FALSE(c.ddpg.mirror_obs.empty());
  ASSERT_TRUE(c.randomize.lag.has_value());
  EXPECT_EQ(*c.randomize.lag, std::make_pair(0.1, 0.3));
  EXPECT_EQ(c.reward.l, 6.0);
  EXPECT_EQ(SelectionKey(c), "speeds 10,20 m/s, actuator own and lag 0.3 s / delay 0.2 s");
  EXPECT_EQ(PlantKey(c.plant), "dynamic");
}

TEST(TrainingConfig, OptionsOverrideTheConfigAndAreCheckedAgainstTheAlgorithm) {
  TrainOptions o;
  o.config = Bundled("policy/models/train_ddpg.yaml");
  o.steps = 1234;
  o.egos = 4;
  o.plant = "kinematic";
  const TrainConfig c = LoadTrainConfig(o);
  EXPECT_EQ(c.steps, 1234);
  EXPECT_EQ(c.egos, 4);
  EXPECT_EQ(PlantKey(c.plant), "kinematic");
  o.config = Bundled("policy/models/train_ppo.yaml");
  try {
    (void)LoadTrainConfig(o);
    FAIL() << "PPO with 4 egos was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--egos 4: expected 1 for ppo"), std::string::npos) << e.what();
  }
}

TEST(TrainingConfig, SplitsThatShareANetAreRefusedNamingBoth) {
  test::TempDir dir;
  const std::string root = test::SourceDir().string();
  const auto cfg = dir.Write("t.yaml", "algorithm: ddpg\nscenarios: [" + root + "/scenarios/default.yaml]\n"
                                       "eval_scenarios: [" + root + "/scenarios/default.yaml]\n");
  try {
    (void)LoadTrainConfig(cfg.string());
    FAIL() << "a validation scenario on a training net was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("eval_scenarios"), std::string::npos) << m;
    EXPECT_NE(m.find("expected the splits to share no net"), std::string::npos) << m;
  }
}

TEST(TrainingState, AbortsRecordedInTheStateAreReadBack) {
  test::TempDir dir;
  const auto state = dir.Write("state.json", R"({"steps": 10, "best_eval_lateral_rmse_m": 0.25, "plant": "dynamic",
                                                 "selection": "speeds own, actuator own", "sumo_aborts": [7]})");
  RecordAbortInState(state, 42);
  const SavedState s = ReadState(state);
  EXPECT_EQ(s.best_rmse, 0.25);
  EXPECT_EQ(s.plant, "dynamic");
  EXPECT_EQ(s.sumo_aborts, (std::set<std::uint64_t>{7, 42}));
  EXPECT_TRUE(std::isinf(ReadState(dir.path() / "none.json").best_rmse));  // no state yet
  const auto bad = dir.Write("bad.json", "{not json");
  EXPECT_THROW(ReadState(bad), InputError);
}

TEST(TrainingRun, RunTrainTrainsTheSameBytesTwiceAndSaysWhatItMeasured) {
  test::TempDir dir;
  TrainStats stats[2];
  for (int k = 0; k < 2; ++k) {
    TrainOptions o;
    o.config = Bundled("policy/models/train_ddpg.yaml");
    o.out = (dir.path() / ("out" + std::to_string(k))).string();
    o.steps = 2500;
    o.quiet = true;
    o.stats = &stats[k];
    ASSERT_EQ(RunTrain(o), 0);
  }
  EXPECT_EQ(stats[0].steps, 2500);
  EXPECT_GT(stats[0].steps_per_s, 0.0);
  EXPECT_FALSE(stats[0].stopped);
  EXPECT_EQ(stats[0].best_rmse, stats[1].best_rmse);
  const std::string a = test::ReadFile(dir.path() / "out0" / "checkpoint.ckpt");
  const std::string b = test::ReadFile(dir.path() / "out1" / "checkpoint.ckpt");
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "two trainings with one seed differ";
  EXPECT_EQ(ReadState(dir.path() / "out0" / "state.json").plant, "dynamic");
}

}  // namespace
}  // namespace ft
