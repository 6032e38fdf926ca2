// The real-world corpus: three OpenStreetMap imports (Bologna's acosta and pasubio from sumo-tools, and
// osm_town imported from a hand-written extract with ramps, a roundabout and an overpass). MPC and pure
// pursuit at 10 m/s on 20 random routes per net (seeds 1..20) among generated traffic: every route loads,
// every run completes, no insertion collision, SUMO never has the ego elsewhere than it is, and MPC never
// leaves its lane. One test per net and controller, so ctest runs them side by side.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "plugin/scenario/episode.h"
#include "plugin/scenario/sumo_env.h"
#include "policy/controller_factory.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

struct CorpusCase {
  std::string name, net, controller;
};

std::filesystem::path NetPath(const std::string& net) {
  const std::filesystem::path real_world = "/usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld";
  return net == "osm_town" ? SourceDir() / "networks/osm_town/osm_town.net.xml" : real_world / net / (net + "_buslanes.net.xml");
}

void PrintTo(const CorpusCase& c, std::ostream* os) { *os << c.name; }

class Corpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(Corpus, TwentyRandomRoutesAllCompleteCleanly) {
  const CorpusCase& c = GetParam();
  TempDir dir;
  const auto file = dir.Write("corpus.yaml", "net: " + NetPath(c.net).string() +
                                                 "\nego:\n  route: {random: {min_length: 500}}\n  speed: 10\n  plant: kinematic\n"
                                                 "traffic: {density: 2}\n");
  const Scenario s = Scenario::Load(file);
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  auto controller = MakeController(c.controller, ControllerConfig{s.ego.vehicle, s.ego.actuator});
  std::set<std::vector<std::string>> routes;
  long repairs = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const RunOutcome r = RunEpisode(episode, *controller, seed);
    routes.insert(episode.scenario().ego.route);
    repairs += r.metrics.reference_repairs;
    const std::string at = c.net + " " + c.controller + " seed " + std::to_string(seed);
    EXPECT_TRUE(r.metrics.completed) << at << ": " << r.reason;
    EXPECT_EQ(r.metrics.insertion_collisions, 0) << at;
    EXPECT_EQ(r.metrics.collisions, 0) << at;
    EXPECT_EQ(r.metrics.ego_jumps, 0) << at << " (max " << r.metrics.sumo_s_max_error_m << " m)";
    if (c.controller == "mpc") {
      EXPECT_EQ(r.metrics.off_lane_steps, 0) << at;
    }
  }
  session->Close();
  EXPECT_GE(routes.size(), 12u) << c.net << ": the seeds should drive different routes";
  if (c.net != "osm_town") {
    EXPECT_GT(repairs, 0) << c.net << ": real OSM geometry needs repairs";
  }
}

INSTANTIATE_TEST_SUITE_P(RealWorld, Corpus,
                         ::testing::Values(CorpusCase{"acosta_mpc", "acosta", "mpc"},
                                           CorpusCase{"acosta_pure_pursuit", "acosta", "pure_pursuit"},
                                           CorpusCase{"pasubio_mpc", "pasubio", "mpc"},
                                           CorpusCase{"pasubio_pure_pursuit", "pasubio", "pure_pursuit"},
                                           CorpusCase{"osm_town_mpc", "osm_town", "mpc"},
                                           CorpusCase{"osm_town_pure_pursuit", "osm_town", "pure_pursuit"}),
                         [](const ::testing::TestParamInfo<CorpusCase>& p) { return p.param.name; });

// Training over a list of nets: each episode picks a net and, with a random route, drives a fresh route.
TEST(Corpus, TrainingEpisodesDrawFreshRoutesOnEveryNet) {
  TempDir dir;
  std::vector<Scenario> scenarios;
  for (const std::string net : {"acosta", "osm_town"}) {
    scenarios.push_back(Scenario::Load(dir.Write(net + ".yaml", "net: " + NetPath(net).string() +
                                                                    "\nego: {route: {random: {min_length: 300}}, speed: 8}\n")));
  }
  auto session = CreateSession(Backend::kLibsumo);
  SumoEnvironment env(*session, scenarios, ObservationKind::kFrenet, EgoConditionRanges{}, RewardWeights{});
  std::set<std::string> nets;
  std::set<std::vector<std::string>> routes;
  for (std::uint64_t episode = 1; episode <= 12; ++episode) {
    env.Reset(episode);
    for (int k = 0; k < 5; ++k) env.Step(Eigen::VectorXf::Zero(1));
    nets.insert(env.current().scenario().net.string());
    routes.insert(env.current().scenario().ego.route);
  }
  session->Close();
  EXPECT_EQ(nets.size(), 2u);
  EXPECT_GE(routes.size(), 8u);
}

// Bologna's junction a31 puts the internal junction where an oncoming left-turner waits (:a31_4_0's end)
// on the centre line of the straight lane the ego drives (:a31_1_0), and SUMO's foe lists miss it: in
// this run SUMO's own cars drive into the cars waiting there. The ego sees a car in the junction whose
// body is, or soon will be, in its path and waits at the line; before, it drove into one at 84.5 s. And
// it stands still in SUMO's plan too, so the left-turner does not wait for it in turn.
TEST(Corpus, EgoWaitsForACarWaitingInItsPathInsideAJunction) {
  TempDir dir;
  for (const std::string speed : {"10", "20"}) {
    const std::string at = "joined seed 2 at " + speed + " m/s";
    const auto rec = dir.path() / ("rec" + speed);
    const CommandResult r = RunFrenettrack(
        "run " + (SourceDir() / "scenarios/corpus/joined.yaml").string() + " --controller mpc_dynamic --gains " +
        (SourceDir() / "policy/models/classic_gains.json").string() + " --seed 2 --speed " + speed + " --record " + rec.string());
    ASSERT_EQ(r.exit_code, 0) << at << ": " << r.err;
    const nlohmann::json m = nlohmann::json::parse(ReadFile(rec / "metrics.json"));
    EXPECT_TRUE(m.at("completed").get<bool>()) << at << ": " << r.out;
    EXPECT_EQ(m.at("collisions").get<int>(), 0) << at;
    EXPECT_LT(m.at("ego_wait_s").get<double>(), 90.0) << at << ": a wait this long is a deadlock";
    if (r.out.find("SUMO 1.15") == std::string::npos) continue;  // another SUMO draws other traffic
    // The ego's standing is told as yielding (measured: 28.6 and 31.6 s of 45-48 s; the rest is behind cars).
    EXPECT_GT(m.at("ego_wait_right_of_way_s").get<double>(), 15.0) << at;
    // SUMO's own cars collide at a31, and the ego stood before it while a car waited on :a31_4_0.
    std::ifstream log(rec / "sumo.log");
    int others = 0;
    for (std::string line; std::getline(log, line);) {
      others += line.find("junction collision") != std::string::npos && line.find("lane=':a31_") != std::string::npos &&
                line.find("'ego'") == std::string::npos;
    }
    EXPECT_GT(others, 0) << at << ": the net's flaw did not show";
    std::ifstream fcd(rec / "fcd.xml");
    const std::regex vehicle("id=\"([^\"]+)\".* speed=\"([^\"]+)\".* lane=\"([^\"]+)\"");
    bool ego_stood = false, turner_waited = false, both = false;
    for (std::string line; std::getline(fcd, line);) {
      std::smatch v;
      if (line.find("<timestep") != std::string::npos) {
        both = both || (ego_stood && turner_waited);
        ego_stood = turner_waited = false;
      } else if (std::regex_search(line, v, vehicle)) {
        const double speed_now = std::stod(v[2]);
        if (v[1] == "ego" && v[3] == "a42_0" && speed_now < 0.1) ego_stood = true;
        if (v[1] != "ego" && v[3] == ":a31_4_0" && speed_now < 1.0) turner_waited = true;
      }
    }
    EXPECT_TRUE(both) << at << ": the ego never stood before a31 while a left-turner waited in its path";
  }
}

}  // namespace
}  // namespace ft::test
