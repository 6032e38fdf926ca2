// The bundled default scenario in real SUMO (libsumo, headless), with the ego as a plain SUMO car.
#include "plugin/scenario/plain_run.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"

#include "tests/common/test_util.h"

namespace ft::test {
namespace {

TEST(PlainRun, DefaultScenarioEgoDrivesItsRouteAmongTraffic) {
  const Scenario s = Scenario::Load(SourceDir() / "scenarios/default.yaml");
  auto session = CreateSession(Backend::kLibsumo);
  const PlainRunSummary r = RunPlain(*session, s, s.seed);
  EXPECT_TRUE(r.ego_arrived);
  // 700 m at a desired 15 m/s with traffic ahead: between the free-flow time and the scenario's duration.
  EXPECT_GT(r.sim_time_s, 700.0 / 15.0 * 0.9);
  EXPECT_LT(r.sim_time_s, *s.duration);
  EXPECT_EQ(r.steps, std::lround(r.sim_time_s / s.step_length));
  EXPECT_GT(r.vehicles_departed, 5);
  EXPECT_GT(r.max_running, 2);
  EXPECT_EQ(r.sumo_version, "SUMO " FT_BUILT_SUMO_VERSION);
}

TEST(PlainRun, SameSeedSameRunAfterReload) {
  const Scenario s = Scenario::Load(SourceDir() / "scenarios/default.yaml");
  auto session = CreateSession(Backend::kLibsumo);
  const PlainRunSummary a = RunPlain(*session, s, 7);
  const PlainRunSummary b = RunPlain(*session, s, 7);  // second Load() goes through Simulation::load
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.vehicles_departed, b.vehicles_departed);
  EXPECT_EQ(a.max_running, b.max_running);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
}

TEST(PlainRun, SumoErrorsComeBackWithContext) {
  const Scenario s = Scenario::Load(SourceDir() / "scenarios/default.yaml");
  auto session = CreateSession(Backend::kLibsumo);
  session->Load(BuildSumoArgs(s, 1));
  try {
    session->SetMaxSpeed("no_such_vehicle", 3.0);
    FAIL() << "SUMO accepted an unknown vehicle";
  } catch (const RuntimeFailure& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Vehicle::setMaxSpeed for vehicle no_such_vehicle at t=0 s"), std::string::npos) << msg;
  }
}

TEST(PlainRun, CliDefaultRunDrivesTheEgoAndPrintsSummary) {
  const CommandResult r = RunFrenettrack("run");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("scenarios/default.yaml (seed 42, libsumo)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("controller ddpg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("route end after"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("route completed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 collisions"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ft::test
