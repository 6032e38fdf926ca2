// `frenettrack bench cosim`: the co-simulation step against SUMO's own, in real SUMO (headless).
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/common/test_util.h"

namespace ft::test {
namespace {

nlohmann::json ReadJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(BenchCosim, TrafficRowsReplaceTheScenariosTrafficWithAsManyVehicles) {
  TempDir dir;
  const auto json = dir.path() / "traffic.json";
  const std::string scenario = (SourceDir() / "scenarios/mountain.yaml").string();
  const CommandResult r =
      RunFrenettrack("bench cosim " + scenario + " --traffic 0,30 --controllers pure_pursuit --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = ReadJson(json);
  ASSERT_EQ(j["rows"].size(), 2u);
  const nlohmann::json& empty = j["rows"][0];
  const nlohmann::json& busy = j["rows"][1];
  EXPECT_EQ(empty["traffic"].get<long>(), 0);
  EXPECT_EQ(busy["traffic"].get<long>(), 30);
  // Empty: the ego alone (the scenario's own flows are gone). Busy: about the 30 asked for, plus the ego.
  EXPECT_NEAR(empty["vehicles"].get<double>(), 1.0, 0.05);
  EXPECT_GT(busy["vehicles"].get<double>(), 15.0);
  EXPECT_LT(busy["vehicles"].get<double>(), 45.0);
  for (const nlohmann::json& row : j["rows"]) {
    EXPECT_GT(row["bare_step_us"].get<double>(), 0.0);
    EXPECT_GT(row["cosim_step_us"].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(row["overhead_ratio"].get<double>(),
                     row["cosim_step_us"].get<double>() / row["bare_step_us"].get<double>());
    EXPECT_GT(row["steps"].get<long>(), 100);
  }
  EXPECT_NE(r.out.find("bare_step_us"), std::string::npos) << r.out;
}

TEST(BenchCosim, OneRowWritesTheInterfaceFields) {
  TempDir dir;
  const auto json = dir.path() / "cosim.json";
  const CommandResult r = RunFrenettrack("bench cosim " + (SourceDir() / "scenarios/mountain.yaml").string() +
                                         " --controllers pure_pursuit --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = ReadJson(json);
  for (const char* key : {"bare_step_us", "cosim_step_us", "traci_cosim_step_us", "overhead_ratio"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j[key].get<double>(), 0.0) << key;
  }
}

TEST(BenchCosim, EgosRowsShareOneSumo) {
  TempDir dir;
  const auto json = dir.path() / "egos.json";
  const CommandResult r = RunFrenettrack("bench cosim " + (SourceDir() / "scenarios/corpus/osm_town.yaml").string() +
                                         " --egos 1,4 --controllers pure_pursuit --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = ReadJson(json);
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][0]["egos"].get<int>(), 1);
  EXPECT_EQ(j["rows"][1]["egos"].get<int>(), 4);
  const long steps = j["rows"][0]["sumo_steps"].get<long>();
  // Each ego drives nearly every SUMO step (an insertion or a re-insertion costs it one or two).
  EXPECT_GT(j["rows"][0]["ego_steps"].get<long>(), steps * 9 / 10);
  EXPECT_GT(j["rows"][1]["ego_steps"].get<long>(), 4 * steps * 9 / 10);
  for (const nlohmann::json& row : j["rows"]) EXPECT_EQ(row["collisions"].get<long>(), 0);
}

// 4 egos re-inserted 200 times each in one simulation: memory flat after the first 100 lives.
TEST(BenchCosim, SoakWithEgosStaysFlat) {
  TempDir dir;
  const auto json = dir.path() / "soak.json";
  const CommandResult r = RunFrenettrack("bench soak " + (SourceDir() / "scenarios/corpus/osm_town.yaml").string() +
                                         " --egos 4 --episodes 200 --max-growth-mb 10 --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = ReadJson(json);
  EXPECT_EQ(j["egos"].get<int>(), 4);
  EXPECT_EQ(j["samples"].size(), 2u);
  EXPECT_LE(j["rss_growth_mib"].get<double>(), 10.0);
  EXPECT_GT(j["sumo_steps"].get<long>(), 200 * 20);  // 200 lives of 20 steps, one SUMO for all four
}

TEST(BenchCosim, TrafficWithThePythonLoopIsAUsageError) {
  const CommandResult r = RunFrenettrack("bench cosim --traffic 0 --python /usr/bin/python3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--traffic and --python"), std::string::npos) << r.err;
}

// bench train: a training per number of egos on the same task (with --overlap two: in turn and overlapped), each meeting its budget, with the RMSE its
// final policy drove; options of other benchmarks are refused.
TEST(BenchTrain, OneTrainingPerEgoCountOnTheSameTask) {
  TempDir dir;
  const auto json = dir.path() / "train.json";
  const CommandResult r = RunFrenettrack("bench train " + (SourceDir() / "scenarios/default.yaml").string() +
                                         " --steps 2500 --egos 1,3 --speed 12 --overlap --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = ReadJson(json)["rows"];
  ASSERT_EQ(j.size(), 4u);  // each count in turn, then overlapped
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(j[i]["learner"], "frenettrack");
    EXPECT_EQ(j[i]["egos"].get<int>(), i < 2 ? 1 : 3);
    EXPECT_EQ(j[i]["overlap"].get<bool>(), i % 2 == 1);
    EXPECT_GE(j[i]["steps"].get<long>(), 2500);
    EXPECT_LE(j[i]["steps"].get<long>(), 2502);
    EXPECT_GT(j[i]["steps_per_s"].get<double>(), 0.0);
    EXPECT_GT(j[i]["lateral_rmse_m"].get<double>(), 0.0);
    EXPECT_LT(j[i]["lateral_rmse_m"].get<double>(), 5.0);
  }
  EXPECT_NE(r.out.find("| frenettrack | 3 | overlapped |"), std::string::npos) << r.out;
  const CommandResult bad = RunFrenettrack("bench train --traffic 10");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--traffic is not an option of bench train"), std::string::npos) << bad.err;
}

// bench train --sb3: Stable-Baselines3's DDPG on the same task beside ours, each seed's own figures kept
// and the row the means of them; our rows get vs_sb3. Needs the test set-up's .venv (it has SB3).
TEST(BenchTrain, Sb3OnTheSameTaskWithEachSeed) {
  if (!std::filesystem::exists(SourceDir() / ".venv" / "bin" / "python")) GTEST_SKIP() << "no .venv (bash scripts/setup.sh test)";
  TempDir dir;
  const auto json = dir.path() / "train.json";
  const CommandResult r = RunFrenettrack("bench train " + (SourceDir() / "scenarios/default.yaml").string() +
                                         " --steps 2500 --egos 1 --speed 12 --seeds 2 --sb3 --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = ReadJson(json);
  EXPECT_EQ(j["seeds"].get<int>(), 2);
  const nlohmann::json& rows = j["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["learner"], "frenettrack");
  EXPECT_EQ(rows[1]["learner"], "stable-baselines3");
  for (const auto& row : rows) {
    ASSERT_EQ(row["seeds"].size(), 2u) << row.dump();
    double rmse = 0.0, rate = 0.0;
    for (int k = 0; k < 2; ++k) {
      const auto& run = row["seeds"][k];
      EXPECT_EQ(run["seed"].get<int>(), k + 1);
      EXPECT_GE(run["steps"].get<long>(), 2500);
      EXPECT_GT(run["steps_per_s"].get<double>(), 0.0);
      EXPECT_GT(run["lateral_rmse_m"].get<double>(), 0.0);
      EXPECT_LE(run["lateral_rmse_m"].get<double>(), 1.0);  // a failed run counts 1 m on both sides
      rmse += run["lateral_rmse_m"].get<double>() / 2;
      rate += run["steps_per_s"].get<double>() / 2;
    }
    EXPECT_NEAR(row["lateral_rmse_m"].get<double>(), rmse, 1e-12);
    EXPECT_NEAR(row["steps_per_s"].get<double>(), rate, 1e-9);
  }
  EXPECT_NEAR(rows[0]["vs_sb3"].get<double>(), rows[0]["steps_per_s"].get<double>() / rows[1]["steps_per_s"].get<double>(), 1e-9);
  EXPECT_NE(r.out.find("| stable-baselines3 (Python, frenettrack.Env) | 1 | in turn |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the steps/s of Stable-Baselines3"), std::string::npos) << r.out;
  const CommandResult lone = RunFrenettrack("bench train --python /usr/bin/python3");
  EXPECT_EQ(lone.exit_code, 2);
  EXPECT_NE(lone.err.find("--python names the interpreter of --sb3"), std::string::npos) << lone.err;
  const CommandResult missing = RunFrenettrack("bench train --sb3 --python " + (dir.path() / "none").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no Python with stable-baselines3 at"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace ft::test
