// The evaluation library at its entry points, without the command line: eval's grid into its CSV and
// JSON, and the gains files tune writes.

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "plugin/evaluation/eval.h"
#include "plugin/evaluation/identify.h"
#include "plugin/evaluation/recording.h"
#include "plugin/evaluation/run_scenario.h"
#include "plugin/evaluation/tune.h"
#include "policy/control/steering_actuator.h"
#include "tests/common/test_util.h"

namespace ft {
namespace {

TEST(Evaluation, RunEvalWritesOneRowPerControllerAndConditionAndTheSameRunsTwice) {
  test::TempDir dir;
  std::string runs[2];
  for (int k = 0; k < 2; ++k) {
    EvalOptions o;
    o.scenarios = {(test::SourceDir() / "scenarios/default.yaml").string()};
    o.controllers = {"pure_pursuit", "ddpg"};
    o.seeds = 2;
    o.speeds = {10.0};
    o.csv = (dir.path() / ("eval" + std::to_string(k) + ".csv")).string();
    o.json = (dir.path() / ("eval" + std::to_string(k) + ".json")).string();
    ASSERT_EQ(RunEval(o), 0);
    runs[k] = test::ReadFile(o.json);
  }
  const std::string csv = test::ReadFile(dir.path() / "eval0.csv");
  EXPECT_EQ(test::LineCount(csv), 3) << csv;  // header + one row per controller
  EXPECT_NE(csv.find("pure_pursuit"), std::string::npos) << csv;
  const nlohmann::json j = nlohmann::json::parse(runs[0]);
  ASSERT_EQ(j.size(), 4u);  // 2 controllers x 2 seeds
  for (const auto& r : j) {
    EXPECT_TRUE(r.at("completed").get<bool>()) << r.dump();
    EXPECT_LT(r.at("lateral_rmse_m").get<double>(), 0.5) << r.dump();
  }
  // The runs themselves, not their timings, repeat.
  nlohmann::json a = j, b = nlohmann::json::parse(runs[1]);
  for (auto* x : {&a, &b}) {
    for (auto& r : *x) {
      for (const char* timing : {"control_step_us", "sumo_step_us", "wall_time_s"}) r.erase(timing);
    }
  }
  EXPECT_EQ(a, b);
}

// Runs at once (each child its own SUMO, log and traffic file) give the runs of one at a time, bit for
// bit: generated traffic (acosta) and a route file (default), a classic and a learned controller.
TEST(Evaluation, RunsInParallelGiveTheRunsOfOneJob) {
  test::TempDir dir;
  nlohmann::json runs[2];
  std::string csv[2];
  for (const int jobs : {1, 3}) {
    EvalOptions o;
    o.scenarios = {(test::SourceDir() / "scenarios/corpus/acosta.yaml").string(),
                   (test::SourceDir() / "scenarios/default.yaml").string()};
    o.controllers = {"mpc", "ddpg"};
    o.seeds = 2;
    o.jobs = jobs;
    const int k = jobs == 1 ? 0 : 1;
    o.csv = (dir.path() / ("eval" + std::to_string(k) + ".csv")).string();
    o.json = (dir.path() / ("eval" + std::to_string(k) + ".json")).string();
    ASSERT_EQ(RunEval(o), 0);
    csv[k] = test::ReadFile(o.csv);
    runs[k] = nlohmann::json::parse(test::ReadFile(o.json));
    for (auto& r : runs[k]) {
      for (const char* timing : {"control_step_us", "sumo_step_us", "wall_time_s"}) r.erase(timing);
    }
  }
  ASSERT_EQ(runs[0].size(), 8u);  // 2 scenarios x 2 controllers x 2 seeds
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(csv[0], csv[1]);
  EXPECT_GT(runs[0][0].at("steps").get<long>(), 100) << runs[0][0].dump();
}

// identify on a recording in SUMO (dynamic plant) finds the plant's car, and --car drives mpc_dynamic with
// it: as close as with the plant's own car. A bad car file is one line naming it, exit 2.
TEST(Evaluation, IdentifyFindsThePlantsCarAndRunCarDrivesWithIt) {
  test::TempDir dir;
  const std::string scenario = (test::SourceDir() / "scenarios/mountain.yaml").string();
  const auto rec = dir.path() / "rec", car = dir.path() / "car.json";
  ASSERT_EQ(test::RunFrenettrack("run " + scenario + " --controller mpc --record " + rec.string()).exit_code, 0);
  const test::CommandResult id = test::RunFrenettrack("identify " + rec.string() + " --out " + car.string());
  ASSERT_EQ(id.exit_code, 0) << id.err;
  const TyreParams fit = LoadCarFile(car.string()), plant;
  EXPECT_NEAR(fit.cornering_front, plant.cornering_front, 0.03 * plant.cornering_front);
  EXPECT_NEAR(fit.cornering_rear, plant.cornering_rear, 0.03 * plant.cornering_rear);
  EXPECT_NEAR(fit.cg_to_front, plant.cg_to_front, 0.03);
  EXPECT_NEAR(fit.yaw_inertia, plant.yaw_inertia, 0.03 * plant.yaw_inertia);
  const auto with = dir.path() / "with.json", without = dir.path() / "without.json";
  const std::string run = "run " + scenario + " --controller mpc_dynamic --json ";
  ASSERT_EQ(test::RunFrenettrack(run + with.string() + " --car " + car.string()).exit_code, 0);
  ASSERT_EQ(test::RunFrenettrack(run + without.string()).exit_code, 0);
  const double a = nlohmann::json::parse(test::ReadFile(with)).at("lateral_rmse_m").get<double>();
  const double b = nlohmann::json::parse(test::ReadFile(without)).at("lateral_rmse_m").get<double>();
  EXPECT_NE(a, b) << "--car changed nothing";
  EXPECT_LT(a, 1.5 * b + 0.002) << a << " with the identified car, " << b << " with the plant's";
  const auto bad = dir.Write("bad.json", R"({"car": {"mass": "heavy"}})");
  const test::CommandResult r = test::RunFrenettrack(run + with.string() + " --car " + bad.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad.string() + ": car.mass: expected a positive number"), std::string::npos) << r.err;
}

// On the kinematic plant the plant's car is one whose tyres do not slip: the dynamic-model controllers
// (and ddpg_mpc's base) then plan on the kinematic model, the dynamic one's limit (mountain, 20 m/s,
// measured: mpc and mpc_dynamic 0.0017 m, ddpg_mpc 0.0038; told the dynamic plant's slipping car, 0.46 and
// 0.43). And --car reaches ddpg_mpc's base: a stiff car on the dynamic plant misleads it (0.32 m against 0.008).
TEST(Evaluation, OnTheKinematicPlantTheDynamicModelsKnowTheTyresDoNotSlip) {
  test::TempDir dir;
  const std::string scenario = (test::SourceDir() / "scenarios/mountain.yaml").string();
  const auto rmse = [&](const std::string& controller, const std::string& args) {
    const auto json = dir.path() / "m.json";
    const test::CommandResult r =
        test::RunFrenettrack("run " + scenario + " --controller " + controller + " --speed 20 " + args + " --json " + json.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json m = nlohmann::json::parse(test::ReadFile(json));
    EXPECT_TRUE(m.at("completed").get<bool>()) << controller << " " << args;
    return m.at("lateral_rmse_m").get<double>();
  };
  const double mpc = rmse("mpc", "--plant kinematic");
  EXPECT_EQ(rmse("mpc_dynamic", "--plant kinematic"), mpc);  // the same gains on the same model
  EXPECT_LT(rmse("ddpg_mpc", "--plant kinematic"), 3.0 * mpc);
  const auto no_slip = dir.Write("car.json", R"({"car": {"mass": 1500, "yaw_inertia": 2600, "cg_to_front": 1.25,
                                                 "cornering_front": 1e9, "cornering_rear": 1e9}})");
  EXPECT_GT(rmse("ddpg_mpc", "--car " + no_slip.string()), 5.0 * rmse("ddpg_mpc", ""));
}

// The bundled DDPG with a wheel twice as slow as it was trained for leaves the road on a validation net at
// 20 m/s; with --shield it finishes, the shield having driven part of the way. On another validation road at
// 10 m/s with its own actuator it drives alone.
TEST(Evaluation, ShieldKeepsTheLearnedPolicyOnTheRoadWithASlowWheel) {
  test::TempDir dir;
  const std::string scenario = (test::SourceDir() / "scenarios/city_c.yaml").string();
  const std::string run = "run " + scenario + " --controller ddpg --seed 1 --json ";
  const auto off = dir.path() / "off.json", on = dir.path() / "on.json", nominal = dir.path() / "nominal.json";
  const std::string slow = " --speed 20 --lag 0.4 --delay 0.3";
  ASSERT_EQ(test::RunFrenettrack(run + off.string() + slow).exit_code, 0);
  const test::CommandResult shielded = test::RunFrenettrack(run + on.string() + slow + " --shield");
  ASSERT_EQ(shielded.exit_code, 0) << shielded.err;
  const nlohmann::json a = nlohmann::json::parse(test::ReadFile(off)), b = nlohmann::json::parse(test::ReadFile(on));
  EXPECT_FALSE(a.at("completed").get<bool>()) << "without the shield it finished: the test shows nothing";
  EXPECT_FALSE(a.at("shield").get<bool>());
  EXPECT_EQ(a.at("shield_interventions").get<long>(), 0);
  EXPECT_TRUE(b.at("shield").get<bool>());
  EXPECT_TRUE(b.at("completed").get<bool>());
  EXPECT_EQ(b.at("collisions").get<long>(), 0);
  EXPECT_GE(b.at("shield_interventions").get<long>(), 1);
  const double share = b.at("shield_time_share").get<double>();
  EXPECT_GT(share, 0.0);
  EXPECT_LT(share, 1.0);
  EXPECT_NE(shielded.out.find("shield"), std::string::npos) << shielded.out;
  // The recording holds what the car was sent: replayed through its actuator, those commands give the
  // recorded wheel angles, also where the fallback drove.
  const auto rec = dir.path() / "rec";
  ASSERT_EQ(test::RunFrenettrack(run + (dir.path() / "rec.json").string() + slow + " --shield --record " +
                                 rec.string()).exit_code, 0);
  const Recording r = LoadRecording(rec);
  ASSERT_GT(r.steps.size(), 100u);
  SteeringActuator wheel(ActuatorParams{0.4, 0.3}, VehicleParams{});
  wheel.Reset(r.steps[0].state.steer);  // the wheel has not moved yet: the delay is 3 steps
  // Each step's command was sent at its start, the first at t = 0.
  wheel.Command(2 * r.steps[0].state.t - r.steps[1].state.t, r.steps[0].action_steer);
  double worst = 0.0;
  for (size_t k = 1; k < r.steps.size(); ++k) {
    const double t0 = r.steps[k - 1].state.t, h = (r.steps[k].state.t - t0) / 20;
    wheel.Command(t0, r.steps[k].action_steer);
    for (int i = 0; i < 20; ++i) wheel.Advance(t0 + i * h, h);
    worst = std::max(worst, std::abs(wheel.angle() - r.steps[k].state.steer));
  }
  EXPECT_LT(worst, 1e-6) << "the recorded commands are not the ones the car got";

  const std::string road = (test::SourceDir() / "scenarios/geo_road.yaml").string();
  ASSERT_EQ(test::RunFrenettrack("run " + road + " --controller ddpg --seed 1 --speed 10 --shield --json " +
                                 nominal.string()).exit_code, 0);
  const nlohmann::json c = nlohmann::json::parse(test::ReadFile(nominal));
  EXPECT_TRUE(c.at("completed").get<bool>());
  EXPECT_EQ(c.at("shield_interventions").get<long>(), 0);
}

TEST(Evaluation, RunScenarioDrivesTheRequestAndReportsWhatItMeasured) {
  RunRequest q;
  q.scenario = (test::SourceDir() / "scenarios/default.yaml").string();
  q.controller = "pure_pursuit";
  q.seed = 7;
  q.ego.speed = 12.0;
  q.ego.lag = 0.3;
  const RunReport r = RunScenario(q);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.controller, "pure_pursuit");
  EXPECT_EQ(r.target_speed, 12.0);
  EXPECT_EQ(r.actuator.lag, 0.3);
  EXPECT_EQ(r.actuator.delay, r.scenario.ego.actuator.delay);  // unset: the scenario's
  EXPECT_TRUE(r.outcome.metrics.completed) << r.outcome.reason;
  EXPECT_EQ(r.metrics.at("seed").get<unsigned long long>(), 7u);
  EXPECT_TRUE(r.metrics.contains("sumo_warnings"));
  EXPECT_EQ(RunBackend(q), Backend::kLibsumo);
  q.gui = true;
  EXPECT_EQ(RunBackend(q), Backend::kTraci);  // sumo-gui is reached over TraCI
  RunRequest bad = q;
  bad.gui = false;
  bad.sumo_log = "/nonexistent-folder/sumo.log";
  EXPECT_THROW(RunScenario(bad), InputError);
}

TEST(Evaluation, AGainsFileIsReadAndABadGainIsOneErrorNamingFileAndKey) {
  test::TempDir dir;
  const auto f = dir.Write("gains.json", R"({"controllers": {"lqr": {"gains": {"q_l": 2.0}}}})");
  const GainTable t = LoadGainFile(f.string());
  EXPECT_EQ(t.at("lqr").at("q_l"), 2.0);
  const auto bad = dir.Write("bad.json", R"({"controllers": {"lqr": {"gains": {"q_l": "two"}}}})");
  try {
    (void)LoadGainFile(bad.string());
    FAIL() << "a gain that is not a number was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string() + ": controllers.lqr.gains.q_l: expected a positive number"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ft
