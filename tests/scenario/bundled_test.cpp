// Every bundled scenario runs to its end with the default controller, from the command line.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/common/test_util.h"

namespace ft::test {
namespace {

class BundledScenario : public ::testing::TestWithParam<std::string> {};

// With the kinematic plant, MPC's own model: what is checked is the scenario and the co-simulation (on the
// dynamic plant MPC's model misses the understeer and the offsets grow; eval measures that).
TEST_P(BundledScenario, RunsToTheRouteEndWithoutIncident) {
  TempDir dir;
  const auto json = dir.path() / "m.json";
  const CommandResult r = RunFrenettrack("run " + (SourceDir() / "scenarios" / (GetParam() + ".yaml")).string() +
                                         " --controller mpc --plant kinematic --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(json);
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_TRUE(m["completed"].get<bool>()) << r.out;
  EXPECT_EQ(m["collisions"].get<long>(), 0) << r.out;
  EXPECT_EQ(m["off_lane_steps"].get<long>(), 0) << r.out;
  EXPECT_LT(m["lateral_max_m"].get<double>(), 0.3) << r.out;
  EXPECT_EQ(m["controller"].get<std::string>(), "mpc");
  // Light traffic at most: the ego holds the speed its profile allows, no faster (a wrong formula) and
  // not much slower (a profile that brakes where it need not, a wait at a clear junction).
  EXPECT_GT(m["speed_ratio"].get<double>(), 0.9) << r.out;
  EXPECT_LT(m["speed_ratio"].get<double>(), 1.02) << r.out;
  for (const char* key : {"scenario", "controller", "seed", "steps", "sim_time_s", "completed", "collisions",
                          "off_lane_steps", "lateral_rmse_m", "lateral_p95_m", "lateral_max_m", "heading_rmse_rad",
                          "steer_rate_rms", "lat_jerk_rms", "mean_speed_mps", "speed_ratio", "wall_time_s", "sumo_step_us",
                          "control_step_us"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
}

INSTANTIATE_TEST_SUITE_P(All, BundledScenario,
                         ::testing::Values("default", "hairpin", "ring", "highway", "urban", "geo_road"));

class BundledLearned : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledLearned, PolicyLoadsAndDrivesTheHeldOutUrbanLoop) {
  const CommandResult r =
      RunFrenettrack("run " + (SourceDir() / "scenarios/urban.yaml").string() + " --controller " + GetParam());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("controller " + GetParam()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ended      "), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Models, BundledLearned,
                         ::testing::Values("ddpg", "td3", "ppo", "ddpg_cartesian", "ppo_cartesian"));

TEST(BundledPolicy, DefaultRunDrivesWithTheTrainedDdpgPolicy) {
  TempDir dir;
  const auto json = dir.path() / "m.json";
  const CommandResult r = RunFrenettrack("run --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(json);
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m["controller"].get<std::string>(), "ddpg");
  EXPECT_TRUE(m["completed"].get<bool>());
  EXPECT_EQ(m["collisions"].get<long>(), 0);
  EXPECT_EQ(m["off_lane_steps"].get<long>(), 0);
  EXPECT_LT(m["lateral_rmse_m"].get<double>(), 0.1);
}

}  // namespace
}  // namespace ft::test
