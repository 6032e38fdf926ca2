// The real-world corpus: three OpenStreetMap imports (Bologna's acosta and pasubio from sumo-tools, and
// osm_town imported from a hand-written extract with ramps, a roundabout and an overpass). MPC and pure
// pursuit at 10 m/s on 20 random routes per net (seeds 1..20) among generated traffic: every route loads,
// every run completes, no insertion collision, SUMO never has the ego elsewhere than it is, and MPC never
// leaves its lane. One test per net and controller, so ctest runs them side by side.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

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

}  // namespace
}  // namespace ft::test
