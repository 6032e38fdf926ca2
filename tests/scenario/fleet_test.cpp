// Several controlled egos in one SUMO (real SUMO, headless): each drives its own route, an ego whose
// episode ends is re-inserted on a new one while the simulation goes on, and the same seed repeats.
#include "plugin/scenario/fleet.h"
#include "plugin/scenario/sumo_env.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "policy/controller_factory.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

// A short random route on the mountain road's acosta cousin: the corpus net, 200 m routes, light traffic.
Scenario ShortRoutes(const TempDir& dir) {
  const auto file = dir.Write("fleet.yaml",
                              "net: /usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml\n"
                              "ego:\n  route: {random: {min_length: 200}}\n  speed: 10\n  plant: kinematic\n"
                              "traffic: {density: 2}\nseed: 1\n");
  return Scenario::Load(file);
}

struct FleetRun {
  std::vector<Metrics> finished;
  std::vector<Metrics> running;  ///< the episodes still under way at the end
  long ego_steps = 0;
  std::set<std::string> ids;
  std::vector<double> last_s;
  std::map<std::string, std::pair<std::uint64_t, std::vector<std::string>>> lives;  ///< SUMO id: seed, route
};

FleetRun Drive(const Scenario& s, int egos, long steps, std::uint64_t seed) {
  auto session = CreateSession(Backend::kLibsumo);
  Fleet fleet(*session, s, egos, EpisodeOptions{});
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int i = 0; i < egos; ++i) controllers.push_back(MakeController("mpc", ControllerConfig{s.ego.vehicle, s.ego.actuator}));
  std::vector<FleetObservation> obs = fleet.Reset(seed);
  FleetRun run;
  for (long k = 0; k < steps; ++k) {
    obs = fleet.StepWith(controllers);
    for (int i = 0; i < egos; ++i) {
      run.ids.insert(fleet.ego(i).sumo_id());
      run.lives[fleet.ego(i).sumo_id()] = {fleet.ego(i).CurrentMetrics().seed, fleet.ego(i).scenario().ego.route};
    }
  }
  for (const FleetObservation& o : obs) run.last_s.push_back(o.driving ? o.step.state.s : -1.0);
  for (int i = 0; i < egos; ++i) run.running.push_back(fleet.ego(i).CurrentMetrics());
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
  // Each life's route, drawn ahead on the fleet's worker thread, is the route its seed draws.
  const NetFile net = NetFile::Load(s.net);
  for (const auto& [id, life] : run.lives) {
    Scenario c = s;
    c.ResolveRoute(net, life.first, nullptr);
    EXPECT_EQ(c.ego.route, life.second) << id;
  }
}

// Sixteen egos on osm_town, several starting where the reference moves over to the on-ramp's added lane
// while the ego is still on the first: SUMO must hold each ego on the lane it is on, or it inserts the next
// ego into it (on SUMO 1.28, with a lane placement outside the lane: 2 insertion collisions in 60 s).
TEST(Fleet, NoEgoIsInsertedIntoAnother) {
  const Scenario s = Scenario::Load(SourceDir() / "scenarios" / "corpus" / "osm_town.yaml");
  const FleetRun run = Drive(s, 16, 600, 1);
  std::vector<Metrics> lives = run.finished;
  lives.insert(lives.end(), run.running.begin(), run.running.end());
  ASSERT_GE(run.finished.size(), 1u);  // some egos came back on a new route: later insertions are checked too
  ASSERT_EQ(lives.size(), run.finished.size() + 16u);
  for (const Metrics& m : lives) {
    EXPECT_EQ(m.insertion_collisions, 0) << "seed " << m.seed;
    EXPECT_EQ(m.collisions, 0) << "seed " << m.seed;
  }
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
  EXPECT_THROW(Fleet(*session, s, -1, EpisodeOptions{}), InputError);
}

TEST(Fleet, EgosKeyTakesACountOrAList) {
  TempDir dir;
  const std::string net = "net: " + (SourceDir() / "networks/mountain/mountain.net.xml").string() + "\n";
  const Scenario count = Scenario::Load(dir.Write("c.yaml", net + "ego: {route: [e1, e2], speed: 12}\negos: 3\n"));
  ASSERT_EQ(count.egos.size(), 3u);
  for (const EgoSpec& e : count.egos) EXPECT_EQ(e.route, (std::vector<std::string>{"e1", "e2"}));
  const Scenario list = Scenario::Load(dir.Write(
      "l.yaml", net + "egos:\n  - {route: [e1, e2], speed: 12}\n  - {route: [-e2, -e1], depart_pos: 5}\n"));
  ASSERT_EQ(list.egos.size(), 2u);
  EXPECT_EQ(list.egos[1].route.front(), "-e2");
  EXPECT_EQ(list.egos[1].depart_pos, 5.0);
  EXPECT_EQ(list.ego.route, list.egos[0].route);  // `ego` is the list's first entry
  const auto error = [&](const std::string& body) {
    try {
      Scenario::Load(dir.Write("bad.yaml", net + body));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("ego: {route: [e1]}\negos: 0\n").find("egos: expected a whole number in [1, 256]"), std::string::npos)
      << error("ego: {route: [e1]}\negos: 0\n");
  EXPECT_NE(error("egos: [3]\n").find("egos[0]: expected a mapping"), std::string::npos) << error("egos: [3]\n");
  EXPECT_NE(error("egos:\n  - {route: [e1], sped: 3}\n").find("sped"), std::string::npos);
  EXPECT_NE(error("egos:\n  - {route: [e1]}\n  - {route: [nope]}\n").find("nope"), std::string::npos);
}

// `run` on a scenario with two egos: one SUMO, both drive their routes (one each way), a metrics list.
TEST(Fleet, RunDrivesEveryEgoOfTheScenario) {
  TempDir dir;
  const auto file = dir.Write("two.yaml", "net: " + (SourceDir() / "networks/mountain/mountain.net.xml").string() +
                                              "\negos:\n  - {route: [e1, e2, e3, e4], depart_pos: 10, speed: 15, plant: kinematic}\n"
                                              "  - {route: [-e4, -e3, -e2, -e1], depart_pos: 10, speed: 12, plant: kinematic}\n");
  const auto json = dir.path() / "m.json";
  const CommandResult r = RunFrenettrack("run " + file.string() + " --controller mpc --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 egos in one simulation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 of 2 completed, 0 collisions"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(ReadFile(json));
  ASSERT_EQ(j.size(), 2u);
  std::set<int> egos;
  for (const nlohmann::json& m : j) {
    egos.insert(m["ego"].get<int>());
    EXPECT_TRUE(m["completed"].get<bool>());
    EXPECT_LT(m["lateral_rmse_m"].get<double>(), 0.05);
  }
  EXPECT_EQ(egos, (std::set<int>{0, 1}));
  const CommandResult rec = RunFrenettrack("run " + file.string() + " --record " + (dir.path() / "rec").string());
  EXPECT_EQ(rec.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "rec"));
  // Commands that drive one ego say so instead of silently taking the first.
  const CommandResult ev = RunFrenettrack("eval --scenarios " + file.string() + " --controllers mpc --seeds 1");
  EXPECT_EQ(ev.exit_code, 2);
  EXPECT_NE(ev.err.find("egos: 2 egos run with `run`"), std::string::npos) << ev.err;
}

// The learning environment over a Fleet: a transition for exactly the egos that acted, each life's own
// conditions drawn from the randomisation, a slot between lives never acting, the same seed repeating.
struct VecRun {
  long transitions = 0, episodes = 0, ego_steps = 0;
  std::vector<double> rewards;
  std::set<double> speeds;
  bool expired = false;
};

VecRun DriveVec(const Scenario& s, int egos, long steps, std::uint64_t seed) {
  auto session = CreateSession(Backend::kLibsumo);
  EgoConditionRanges rand;
  rand.speed = EgoConditionRanges::Range{8.0, 16.0};
  rand.lag = EgoConditionRanges::Range{0.1, 0.3};
  SumoFleetEnvironment env(*session, {s}, ObservationKind::kFrenet, rand, RewardWeights{}, std::nullopt, egos);
  EXPECT_EQ(env.size(), egos);
  std::vector<VecSlot> last = env.Reset(seed);
  VecRun run;
  std::vector<Eigen::VectorXf> actions(static_cast<size_t>(egos), Eigen::VectorXf::Constant(1, 0.1f));
  for (long k = 0; k < steps && !env.expired(); ++k) {
    const std::vector<VecSlot>& now = env.Step(actions);
    for (int i = 0; i < egos; ++i) {
      const VecSlot& slot = now[static_cast<size_t>(i)];
      EXPECT_EQ(slot.stepped, last[static_cast<size_t>(i)].acts) << "ego " << i << " step " << k;
      if (slot.stepped) {
        ++run.transitions;
        EXPECT_EQ(slot.step.obs.size(), env.obs_dim());
        EXPECT_TRUE(std::isfinite(slot.step.reward));
        run.rewards.push_back(slot.step.reward);
        if (slot.step.terminated || slot.step.truncated) {
          ++run.episodes;
          EXPECT_FALSE(slot.acts) << "an ego acts in the step its episode ended";
        }
      }
      if (slot.acts) run.speeds.insert(env.current().ego(i).target_speed());
    }
    last = now;
  }
  run.ego_steps = env.current().ego_steps();
  run.expired = env.expired();
  session->Close();
  return run;
}

TEST(SumoFleetEnvironment, OneTransitionPerEgoThatActedAndEachLifeItsOwnConditions) {
  TempDir dir;
  const Scenario s = Scenario::Load(dir.Write("vec.yaml",
                                              "net: /usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml\n"
                                              "ego:\n  route: {random: {min_length: 200}}\n  speed: 10\n  plant: kinematic\n"
                                              "traffic: {density: 2}\nseed: 1\nduration: 100\n"));
  const VecRun run = DriveVec(s, 4, 1300, 3);
  EXPECT_EQ(run.transitions, run.ego_steps);
  EXPECT_GE(run.episodes, 4);  // lives end (200 m routes) and come back
  EXPECT_GE(run.speeds.size(), 5u) << "one desired speed per life, drawn in [8, 16]";
  for (double v : run.speeds) {
    EXPECT_GE(v, 8.0);
    EXPECT_LE(v, 16.0);
  }
  EXPECT_TRUE(run.expired) << "the simulation expires with its traffic (the scenario's 100 s)";
  EXPECT_EQ(DriveVec(s, 4, 1300, 3).rewards, run.rewards);
  EXPECT_NE(DriveVec(s, 4, 1300, 4).rewards, run.rewards);
}

}  // namespace
}  // namespace ft::test
