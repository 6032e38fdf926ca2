// The co-simulation in real SUMO (headless): the ego among traffic, as SUMO and its neighbours see it.
#include "plugin/scenario/episode.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/errors.h"
#include "plugin/scenario/sumo_env.h"
#include "policy/controller_factory.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

Scenario Bundled(const std::string& name) { return Scenario::Load(SourceDir() / "scenarios" / name); }

std::unique_ptr<Controller> Classic(const std::string& name, const Scenario& s) {
  return MakeController(name, ControllerConfig{s.ego.vehicle, s.ego.actuator});
}

// A controller that steers like pure pursuit but ignores everyone: for rigged tests.
class Reckless : public Controller {
 public:
  Reckless(const Scenario& s, double steer_bias) : inner_(Classic("pure_pursuit", s)), bias_(steer_bias) {}
  std::string name() const override { return "reckless"; }
  ControlAction Act(const TrackingState& st) override {
    ControlAction a = inner_->Act(st);
    a.accel = 0.0;  // hold speed whatever is ahead
    a.steer += bias_;
    return a;
  }

 private:
  std::unique_ptr<Controller> inner_;
  double bias_;
};

TEST(Episode, EgoFollowsItsRouteThroughJunctions) {
  const Scenario s = Bundled("urban.yaml");
  auto session = CreateSession(Backend::kLibsumo);
  EpisodeOptions kinematic;  // pure pursuit's own model: the route and the junctions are what is tested
  kinematic.conditions.plant = VehicleModel::Kind::kKinematic;
  Episode episode(*session, s, kinematic);
  auto controller = Classic("pure_pursuit", s);
  EpisodeStep step = episode.Reset(s.seed);
  std::vector<std::string> edges_seen;
  while (!step.terminated && !step.truncated) {
    step = episode.Step(controller->Act(step.state));
    // Where SUMO itself has the ego: its lane's edge.
    const std::string lane = session->GetVehicle("ego").lane;
    const std::string edge = lane.substr(0, lane.rfind('_'));
    if (edge[0] != ':' && (edges_seen.empty() || edges_seen.back() != edge)) edges_seen.push_back(edge);
  }
  EXPECT_EQ(step.reason, "route end");
  // Not terminal: the observation cannot see the road end, so the learners bootstrap past it.
  EXPECT_TRUE(step.truncated);
  EXPECT_FALSE(step.terminated);
  EXPECT_EQ(edges_seen, s.ego.route);
  const Metrics m = episode.CurrentMetrics();
  EXPECT_TRUE(m.completed);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.off_lane_steps, 0);
  EXPECT_LT(m.lateral_max_m, 0.2);
}

std::string WriteScenario(const TempDir& dir, const std::string& routes_xml, const std::string& ego_yaml,
                          const std::string& net = "s_curve") {
  dir.Write("r.rou.xml", routes_xml);
  const auto file = dir.Write("s.yaml", "net: " + (SourceDir() / "networks" / net / (net + ".net.xml")).string() +
                                            "\nroutes: [r.rou.xml]\nego: " + ego_yaml + "\nduration: 60\nseed: 1\n");
  return file.string();
}

// A left turn on a minor green: the link into the crossing is open, but at the internal junction inside it
// the turn yields to the oncoming straight traffic (a car every 2.5 s). The ego must wait there, not force
// an oncoming car to brake hard or drive into it (before it waited there, 18 m/s from 40 m collided, and
// three more of these eight drives made an oncoming car brake hard).
TEST(Episode, LeftTurnYieldsToOncomingTrafficAtTheInternalJunction) {
  TempDir dir;
  dir.Write("r.rou.xml",
            "<routes><vType id=\"car\" maxSpeed=\"16.67\" sigma=\"0\"/>"
            "<flow id=\"oncoming\" type=\"car\" from=\"NC\" to=\"CS\" begin=\"0\" end=\"200\" period=\"2.5\" "
            "departSpeed=\"max\"/></routes>");
  for (const double speed : {10.0, 15.0, 18.0, 20.0}) {
    for (const double depart : {10.0, 40.0}) {
      const std::string at = "speed " + std::to_string(speed) + ", depart_pos " + std::to_string(depart);
      const auto file = dir.Write("s.yaml", "net: " + (SourceDir() / "networks/crossing/crossing.net.xml").string() +
                                                "\nroutes: [r.rou.xml]\nego: {route: [SC, CW], depart_pos: " +
                                                std::to_string(depart) + ", speed: " + std::to_string(speed) +
                                                "}\nlateral_resolution: 0\nduration: 150\n");
      const Scenario s = Scenario::Load(file);
      SessionOptions options;
      options.log_file = (dir.path() / "sumo.log").string();
      auto session = CreateSession(options);
      Episode episode(*session, s, EpisodeOptions{});
      auto controller = Classic("mpc", s);
      bool waited_inside = false;  // stood still on the turn's first junction lane, before the internal junction
      const RunOutcome r = RunEpisode(episode, *controller, 1, [&](const EpisodeStep& st, const ControlAction&) {
        if (st.state.v < 0.5 && session->HasVehicle("ego") && session->GetVehicle("ego").lane == ":C_8_0") waited_inside = true;
      });
      session->Close();
      EXPECT_TRUE(r.metrics.completed) << at << ": " << r.reason;
      EXPECT_EQ(r.metrics.collisions, 0) << at;
      const std::map<std::string, long> warnings = session->WarningCounts();
      // No oncoming car brakes hard. (SUMO 1.28 also reports the ego's own stop at the internal junction,
      // from the speeds FrenetTrack gives it, as emergency braking; 1.15 does not judge a moved ego.)
      std::ifstream log(options.log_file);
      long others_braking = 0;
      for (std::string line; std::getline(log, line);) {
        others_braking += line.find("performs emergency braking") != std::string::npos && line.find("Vehicle 'ego'") == std::string::npos;
      }
      EXPECT_EQ(others_braking, 0) << at;
      EXPECT_EQ(warnings.count("junction collision with vehicle"), 0u) << at;
      EXPECT_TRUE(waited_inside) << at;
    }
  }
}

TEST(Episode, FollowerBrakesForTheEgo) {
  TempDir dir;
  // A fast car 60 m behind a slow ego, on a road with one lane each way: it cannot overtake.
  const std::string file = WriteScenario(
      dir,
      "<routes><vType id=\"fast\" speedFactor=\"1\" sigma=\"0\"/>"
      "<vehicle id=\"follower\" type=\"fast\" depart=\"0\" departPos=\"20\" departSpeed=\"15\" departLane=\"0\">"
      "<route edges=\"e1 e2 e3 e4 e5\"/></vehicle></routes>",
      "{route: [e1, e2, e3, e4, e5], depart_pos: 90, speed: 6}", "hairpin");
  const Scenario s = Scenario::Load(file);
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  auto controller = Classic("pure_pursuit", s);
  EpisodeStep step = episode.Reset(s.seed);
  double follower_min_speed = 1e9, min_gap = 1e9;
  while (!step.terminated && !step.truncated && step.state.t < 30.0) {
    step = episode.Step(controller->Act(step.state));
    if (session->HasVehicle("follower")) {
      follower_min_speed = std::min(follower_min_speed, session->GetVehicle("follower").speed);
      min_gap = std::min(min_gap, step.traffic.follower_gap);
    }
  }
  EXPECT_EQ(episode.CurrentMetrics().collisions, 0);
  EXPECT_LT(follower_min_speed, 7.0);  // it slowed from 18 m/s to the ego's 6
  EXPECT_GT(min_gap, 0.5);
  EXPECT_LT(min_gap, 30.0);  // and closed up behind it: it did see the ego
}

// A car stopped in the ego's lane 110 m ahead of it.
Scenario BlockerScenario(const TempDir& dir) {
  return Scenario::Load(WriteScenario(
      dir,
      "<routes><vehicle id=\"blocker\" depart=\"0\" departPos=\"150\" departSpeed=\"0\" departLane=\"0\">"
      "<route edges=\"e1 e2\"/><stop lane=\"e1_0\" endPos=\"150\" duration=\"1000\"/></vehicle></routes>",
      "{route: [e1, e2, e3, e4], depart_pos: 40, speed: 12}"));
}

TEST(Episode, RiggedCollisionIsDetected) {
  TempDir dir;
  const Scenario s = BlockerScenario(dir);
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  Reckless controller(s, 0.0);
  const RunOutcome r = RunEpisode(episode, controller, s.seed);
  EXPECT_EQ(r.reason, "collision");
  EXPECT_EQ(r.metrics.collisions, 1);
  EXPECT_FALSE(r.metrics.completed);
  // It happened where the blocker stands: the ego's front at about 150 m - blocker length along e1.
  EXPECT_NEAR(episode.frenet().s, 150.0 - 5.0 - s.ego.vehicle.wheelbase - s.ego.vehicle.front_overhang(), 3.0);
}

TEST(Episode, TheSameControllerBrakesForTheBlocker) {
  TempDir dir;
  const Scenario s = BlockerScenario(dir);
  auto session = CreateSession(Backend::kLibsumo);
  Scenario shorter = s;
  shorter.duration = 25.0;
  Episode episode(*session, shorter, EpisodeOptions{});
  auto controller = Classic("pure_pursuit", s);
  const RunOutcome r = RunEpisode(episode, *controller, s.seed);
  EXPECT_EQ(r.reason, "time limit");  // waits behind the blocker: truncated, not terminated
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_LT(episode.vehicle().v, 0.5);
}

// Holds a fixed steering angle: drives a circle off the road.
class FixedSteer : public Controller {
 public:
  explicit FixedSteer(double steer) : steer_(steer) {}
  std::string name() const override { return "fixed_steer"; }
  ControlAction Act(const TrackingState&) override { return {steer_, 0.0}; }

 private:
  double steer_;
};

TEST(Episode, OffRoadTerminates) {
  const Scenario s = Bundled("default.yaml");
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  FixedSteer controller(0.1);  // turning left on the first straight
  const RunOutcome r = RunEpisode(episode, controller, s.seed);
  EXPECT_EQ(r.reason, "off road");
  EXPECT_FALSE(r.metrics.completed);
  EXPECT_GT(r.metrics.off_lane_steps, 0);
  EXPECT_GT(episode.frenet().l, 0.0);  // it left on the left
}

struct Trace {
  std::vector<double> x, y, theta, v, steer;
  Metrics metrics;
};

Trace Drive(Backend backend) {
  const Scenario s = Bundled("default.yaml");
  auto session = CreateSession(backend);
  Episode episode(*session, s, EpisodeOptions{});
  auto controller = Classic("mpc", s);
  EpisodeStep step = episode.Reset(s.seed);
  Trace t;
  while (!step.terminated && !step.truncated) {
    step = episode.Step(controller->Act(step.state));
    t.x.push_back(step.state.x);
    t.y.push_back(step.state.y);
    t.theta.push_back(step.state.theta);
    t.v.push_back(step.state.v);
    t.steer.push_back(step.state.steer);
  }
  t.metrics = episode.CurrentMetrics();
  session->Close();
  return t;
}

TEST(Episode, LibsumoAndLibtraciGiveIdenticalTrajectories) {
  const Trace a = Drive(Backend::kLibsumo), b = Drive(Backend::kTraci);
  ASSERT_EQ(a.x.size(), b.x.size());
  for (size_t i = 0; i < a.x.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.y[i], b.y[i]) << i;
    ASSERT_EQ(a.theta[i], b.theta[i]) << i;
    ASSERT_EQ(a.v[i], b.v[i]) << i;
    ASSERT_EQ(a.steer[i], b.steer[i]) << i;
  }
  EXPECT_EQ(a.metrics.lateral_rmse_m, b.metrics.lateral_rmse_m);
  EXPECT_EQ(a.metrics.lateral_max_m, b.metrics.lateral_max_m);
  EXPECT_EQ(a.metrics.steps, b.metrics.steps);
  EXPECT_EQ(a.metrics.collisions, b.metrics.collisions);
  EXPECT_EQ(a.metrics.mean_speed_mps, b.metrics.mean_speed_mps);
}

TEST(Episode, ResetReproducesTheEpisode) {
  const Scenario s = Bundled("ring.yaml");
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  auto controller = Classic("pure_pursuit", s);
  const RunOutcome a = RunEpisode(episode, *controller, 9);
  const RunOutcome b = RunEpisode(episode, *controller, 9);  // Simulation::load with the same seed
  EXPECT_EQ(a.metrics.steps, b.metrics.steps);
  EXPECT_EQ(a.metrics.lateral_rmse_m, b.metrics.lateral_rmse_m);
  EXPECT_EQ(a.metrics.mean_speed_mps, b.metrics.mean_speed_mps);
}

// SUMO loads the mountain road with its lane shapes thinned (a point every metre -> a few per curve); it
// must still see the ego where it is, and the run must be the one on the net as written.
TEST(Episode, ThinnedNetKeepsTheEgoWhereItIs) {
  Scenario thin = Bundled("mountain.yaml");
  Scenario as_is = thin;
  as_is.sumo_shape_tolerance = 0.0;
  ASSERT_GT(thin.sumo_shape_tolerance, 0.0);
  auto session = CreateSession(Backend::kLibsumo);
  auto controller = Classic("pure_pursuit", thin);
  Episode a(*session, thin, EpisodeOptions{});
  const RunOutcome ra = RunEpisode(a, *controller, 3);
  Episode b(*session, as_is, EpisodeOptions{});
  const RunOutcome rb = RunEpisode(b, *controller, 3);
  for (const RunOutcome* r : {&ra, &rb}) {
    EXPECT_TRUE(r->metrics.completed);
    EXPECT_EQ(r->metrics.collisions, 0);
    EXPECT_EQ(r->metrics.ego_jumps, 0);
  }
  // SUMO's lane position of the ego against the truth: the thinned lanes are within 2 cm of the real ones.
  EXPECT_LT(ra.metrics.sumo_s_max_error_m, rb.metrics.sumo_s_max_error_m + 0.05);
  EXPECT_NEAR(ra.metrics.lateral_rmse_m, rb.metrics.lateral_rmse_m, 0.005);
  EXPECT_EQ(ra.metrics.steps, rb.metrics.steps);
}

// Children of this process named `name`, zombies included.
int ChildrenNamed(const std::string& name) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const auto open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    std::string state;
    int ppid = 0;
    rest >> state >> ppid;
    if (ppid == getpid() && line.substr(open + 1, close - open - 1) == name) ++n;
  }
  return n;
}

TEST(Episode, TraciLeavesNoSumoProcess) {
  const Scenario s = Bundled("default.yaml");
  {
    auto session = CreateSession(Backend::kTraci);
    Episode episode(*session, s, EpisodeOptions{});
    episode.Reset(s.seed);
    EXPECT_EQ(ChildrenNamed("sumo"), 1);  // the server runs as our child
    episode.Step({0.0, 0.0});
  }
  EXPECT_EQ(ChildrenNamed("sumo"), 0);  // gone and waited for: not even a zombie
}

TEST(Episode, SumoFailuresComeBackAsRuntimeFailures) {
  const Scenario s = Bundled("default.yaml");
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  episode.Reset(s.seed);
  try {
    session->SetSpeed("nobody", 3.0);
    FAIL();
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("Vehicle::setSpeed for vehicle nobody at t="), std::string::npos) << e.what();
  }
}

// The training's evaluation runs each validation scenario once: ResetScenario(i) is scenario i, with the
// same conditions drawn as Reset would draw for that seed (Reset picks the scenario from the seed).
TEST(SumoEnvironment, ResetScenarioRunsThatScenarioWithTheSeedsDraws) {
  std::vector<Scenario> scenarios;
  for (const char* f : {"scenarios/default.yaml", "scenarios/ring.yaml", "scenarios/hairpin.yaml"}) {
    scenarios.push_back(Scenario::Load(SourceDir() / f));
  }
  EgoConditionRanges rand;
  rand.speed = EgoConditionRanges::Range{8.0, 16.0};
  auto session = CreateSession(Backend::kLibsumo);
  SumoEnvironment env(*session, scenarios, ObservationKind::kFrenet, rand, RewardWeights{});
  std::set<std::string> seen;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    env.ResetScenario(i, 1000000 + i);
    EXPECT_EQ(env.current().scenario().file, scenarios[i].file);
    seen.insert(env.current().scenario().file.string());
  }
  EXPECT_EQ(seen.size(), scenarios.size());
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Eigen::VectorXd drawn = env.Reset(seed);
    const std::filesystem::path file = env.current().scenario().file;
    const double speed = env.current().target_speed();
    size_t index = 0;
    while (scenarios[index].file != file) ++index;
    const Eigen::VectorXd same = env.ResetScenario(index, seed);
    EXPECT_EQ(env.current().target_speed(), speed) << seed;
    EXPECT_EQ(same, drawn) << seed;
  }
  EXPECT_THROW(env.ResetScenario(3, 1), InputError);
  session->Close();
}

// randomize.slow_share: that share of episodes drives the slowest actuator of the ranges, the rest draw
// lag and delay inside them.
TEST(SumoEnvironment, SlowShareDrivesThatShareAtTheSlowCornerOfTheRanges) {
  const std::vector<Scenario> scenarios{Scenario::Load(SourceDir() / "scenarios/default.yaml")};
  EgoConditionRanges rand;
  rand.speed = EgoConditionRanges::Range{8.0, 16.0};
  rand.lag = EgoConditionRanges::Range{0.1, 0.3};
  rand.delay = EgoConditionRanges::Range{0.05, 0.2};
  auto session = CreateSession(Backend::kLibsumo);
  const auto draws = [&](double share) {
    EgoConditionRanges r = rand;
    r.slow_share = share;
    SumoEnvironment env(*session, scenarios, ObservationKind::kFrenet, r, RewardWeights{});
    std::vector<ActuatorParams> out;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      env.Reset(seed);
      out.push_back(env.current().plant_actuator());
      EXPECT_GE(env.current().target_speed(), 8.0);
      EXPECT_LE(env.current().target_speed(), 16.0);
    }
    return out;
  };
  const auto corner = [](const ActuatorParams& a) { return a.lag == 0.3 && a.delay == 0.2; };
  const auto none = draws(0.0), half = draws(0.5), all = draws(1.0);
  int at_corner = 0;
  for (size_t i = 0; i < none.size(); ++i) {
    EXPECT_FALSE(corner(none[i])) << i;
    EXPECT_GE(none[i].lag, 0.1);
    EXPECT_LE(none[i].lag, 0.3);
    EXPECT_TRUE(corner(all[i])) << i;
    at_corner += corner(half[i]);
  }
  EXPECT_GT(at_corner, 10);
  EXPECT_LT(at_corner, 30);
  session->Close();
}

}  // namespace
}  // namespace ft::test
