// Several controlled egos in one SUMO (real SUMO, headless): each drives its own route, an ego whose
// episode ends is re-inserted on a new one while the simulation goes on, and the same seed repeats.
#include "plugin/scenario/fleet.h"

#include <gtest/gtest.h>

#include <set>

#include "policy/common/errors.h"
#include "policy/controller_factory.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

// A short random route on the mountain road's acosta cousin: the corpus net, 200 m routes, light traffic.
Scenario ShortRoutes(const TempDir& dir) {
  const auto file = dir.Write("fleet.yaml",
                              "net: /usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml\n"
                              "ego:\n  route: {random: {min_length: 200}}\n  speed: 10\n"
                              "traffic: {density: 2}\nseed: 1\n");
  return Scenario::Load(file);
}

struct FleetRun {
  std::vector<Metrics> finished;
  long ego_steps = 0;
  std::set<std::string> ids;
  std::vector<double> last_s;
};

FleetRun Drive(const Scenario& s, int egos, long steps, std::uint64_t seed) {
  auto session = CreateSession(Backend::kLibsumo);
  Fleet fleet(*session, s, egos, EpisodeOptions{});
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int i = 0; i < egos; ++i) controllers.push_back(MakeController("mpc", ControllerConfig{s.ego.vehicle, s.ego.actuator}));
  std::vector<FleetObservation> obs = fleet.Reset(seed);
  std::vector<ControlAction> actions(static_cast<size_t>(egos));
  FleetRun run;
  for (long k = 0; k < steps; ++k) {
    for (size_t i = 0; i < obs.size(); ++i) {
      if (obs[i].ended) controllers[i]->Reset();
      if (obs[i].driving) actions[i] = controllers[i]->Act(obs[i].step.state);
    }
    obs = fleet.Step(actions);
    for (int i = 0; i < egos; ++i) run.ids.insert(fleet.ego(i).sumo_id());
  }
  for (const FleetObservation& o : obs) run.last_s.push_back(o.driving ? o.step.state.s : -1.0);
  run.finished = fleet.finished();
  run.ego_steps = fleet.ego_steps();
  session->Close();
  return run;
}

TEST(Fleet, EgosDriveTheirOwnRoutesAndComeBackOnNewOnes) {
  TempDir dir;
  const Scenario s = ShortRoutes(dir);
  const FleetRun run = Drive(s, 4, 1200, 5);
  // 120 s at up to 10 m/s on routes of 200 m or more: every ego ends an episode or two, each followed by a new life.
  ASSERT_GE(run.finished.size(), 8u);
  std::set<std::uint64_t> seeds;
  long completed = 0;
  for (const Metrics& m : run.finished) {
    EXPECT_EQ(m.collisions, 0) << "seed " << m.seed;
    EXPECT_EQ(m.insertion_collisions, 0) << "seed " << m.seed;
    EXPECT_EQ(m.ego_jumps, 0) << "seed " << m.seed;
    EXPECT_LT(m.lateral_rmse_m, 0.05) << "seed " << m.seed;
    completed += m.completed;
    seeds.insert(m.seed);
  }
  EXPECT_EQ(completed, static_cast<long>(run.finished.size()));  // MPC on free 200 m routes: all to the end
  EXPECT_EQ(seeds.size(), run.finished.size());                 // a fresh route seed per life
  EXPECT_GE(run.ids.size(), run.finished.size());               // a fresh SUMO id per life
  EXPECT_GT(run.ego_steps, 4 * 1200 * 3 / 4);                    // most of the time all four drive
}

TEST(Fleet, TheSameSeedRepeatsTheRun) {
  TempDir dir;
  const Scenario s = ShortRoutes(dir);
  const FleetRun a = Drive(s, 3, 300, 8), b = Drive(s, 3, 300, 8);
  ASSERT_EQ(a.finished.size(), b.finished.size());
  EXPECT_EQ(a.ego_steps, b.ego_steps);
  EXPECT_EQ(a.last_s, b.last_s);
  for (size_t i = 0; i < a.finished.size(); ++i) EXPECT_EQ(a.finished[i].lateral_rmse_m, b.finished[i].lateral_rmse_m);
}

TEST(Fleet, StepWantsOneActionPerEgo) {
  TempDir dir;
  const Scenario s = ShortRoutes(dir);
  auto session = CreateSession(Backend::kLibsumo);
  Fleet fleet(*session, s, 2, EpisodeOptions{});
  fleet.Reset(1);
  EXPECT_THROW(fleet.Step(std::vector<ControlAction>(3)), RuntimeFailure);
  EXPECT_THROW(Fleet(*session, s, 0, EpisodeOptions{}), InputError);
}

}  // namespace
}  // namespace ft::test
