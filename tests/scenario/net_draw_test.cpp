// Routes and traffic drawn from a seed on a bare net: the same seed gives the same route and the same
// traffic file; another seed another; every route drawn is connected, long enough and drivable.
#include "plugin/scenario/net_draw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <pugixml.hpp>

#include <filesystem>
#include <set>
#include <string>

#include "common/errors.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/scenario/scenario.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

const std::filesystem::path kAcosta =
    "/usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml";

double RouteLength(const NetFile& net, const std::vector<std::string>& route) {
  double total = 0.0;
  for (const std::string& id : route) {
    const NetEdge* e = net.FindEdge(id);
    total += e->lanes[static_cast<size_t>(RightmostAllowedLane(*e))].length;
  }
  return total;
}

TEST(NetDraw, RandomRoutesFollowTheSeedAndAreDrivable) {
  TempDir dir;
  const auto file = dir.Write("s.yaml", "net: " + kAcosta.string() +
                                            "\nego: {route: {random: {min_length: 600}}, speed: 10}\nseed: 4\n");
  const Scenario s = Scenario::Load(file);
  const NetFile net = NetFile::Load(s.net);
  ASSERT_FALSE(s.ego.route.empty());
  EXPECT_EQ(s.route_seed, 4u);
  EXPECT_TRUE(s.ego.lane_auto);
  std::set<std::vector<std::string>> distinct;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Scenario a = s, b = s;
    a.ResolveRoute(net, seed);
    b.ResolveRoute(net, seed);
    EXPECT_EQ(a.ego.route, b.ego.route) << seed;
    distinct.insert(a.ego.route);
    EXPECT_GE(RouteLength(net, a.ego.route), 600.0) << seed;
    for (size_t i = 1; i < a.ego.route.size(); ++i) EXPECT_TRUE(net.Connected(a.ego.route[i - 1], a.ego.route[i]));
    const NetEdge* first = net.FindEdge(a.ego.route.front());
    EXPECT_TRUE(first->lanes[static_cast<size_t>(a.ego.lane)].Allows("passenger")) << seed;
    EXPECT_NO_THROW(BuildRouteReference(net, a.ego.route, a.ego.lane, a.ego.depart_pos, "test")) << seed;
  }
  EXPECT_GE(distinct.size(), 7u);  // eight seeds, (nearly) eight routes
}

TEST(NetDraw, PreferCurvedDrawsRoutesThatTurnMore) {
  const NetFile net = NetFile::Load(kAcosta);
  const auto turning = [&](const std::vector<std::string>& route) {
    double turn = 0.0, length = 0.0;
    for (const std::string& id : route) {
      const auto& sh = net.FindEdge(id)->lanes.front().shape;
      for (size_t i = 2; i < sh.size(); ++i) {
        const double ax = sh[i - 1].first - sh[i - 2].first, ay = sh[i - 1].second - sh[i - 2].second;
        const double bx = sh[i].first - sh[i - 1].first, by = sh[i].second - sh[i - 1].second;
        turn += std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
      }
      length += net.FindEdge(id)->lanes.front().length;
    }
    return turn / length;
  };
  const auto any = [](const std::vector<std::string>&) { return std::string(); };
  double plain = 0.0, curved = 0.0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    plain += turning(DrawRoute(net, RandomRouteSpec{500.0, false}, seed, "test", any));
    curved += turning(DrawRoute(net, RandomRouteSpec{500.0, true}, seed, "test", any));
  }
  EXPECT_GT(curved, 1.2 * plain);
}

TEST(NetDraw, NoRouteLongEnoughIsAClearError) {
  const NetFile net = NetFile::Load(kAcosta);
  try {
    DrawRoute(net, RandomRouteSpec{1e6, false}, 1, "s.yaml: ego.route.random",
              [](const std::vector<std::string>&) { return std::string(); });
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml: ego.route.random: expected a net with a drivable route of at least"),
              std::string::npos)
        << e.what();
  }
}

// The error says what was tried and why each candidate was refused, counted by reason.
TEST(NetDraw, ARefusedDrawSaysWhatWasTriedAndWhy) {
  const NetFile net = NetFile::Load(kAcosta);
  int calls = 0;
  try {
    DrawRoute(net, RandomRouteSpec{500.0, false}, 1, "s.yaml: ego.route.random",
              [&](const std::vector<std::string>&) { return std::string(++calls % 3 == 0 ? "with a gap" : "making a U-turn"); });
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(calls, 60);
    EXPECT_NE(what.find("60 candidate routes: 40 making a U-turn, 20 with a gap)"), std::string::npos) << what;
    EXPECT_NE(what.find(" random walks"), std::string::npos) << what;
  }
  // A net whose lanes allow only another class (sumo-tools' race track: vip) says so.
  const NetFile race = NetFile::Load("/usr/share/sumo/tools/game/racing/spreewaldring.net.xml");
  try {
    DrawRoute(race, RandomRouteSpec{500.0, false}, 1, "r.yaml: ego.route.random",
              [](const std::vector<std::string>&) { return std::string(); });
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.yaml: ego.route.random: expected a net with a lane a passenger car may use"),
              std::string::npos) << e.what();
  }
}

TEST(NetDraw, TrafficFileIsValidDenseAsAskedAndFollowsTheSeed) {
  const NetFile net = NetFile::Load(kAcosta);
  TempDir dir;
  const long n1 = WriteTraffic(net, TrafficSpec{4.0}, 1, 300.0, dir.path() / "a.rou.xml");
  WriteTraffic(net, TrafficSpec{4.0}, 1, 300.0, dir.path() / "b.rou.xml");
  WriteTraffic(net, TrafficSpec{4.0}, 2, 300.0, dir.path() / "c.rou.xml");
  const long n_dense = WriteTraffic(net, TrafficSpec{8.0}, 1, 300.0, dir.path() / "d.rou.xml");
  EXPECT_EQ(ReadFile(dir.path() / "a.rou.xml"), ReadFile(dir.path() / "b.rou.xml"));
  EXPECT_NE(ReadFile(dir.path() / "a.rou.xml"), ReadFile(dir.path() / "c.rou.xml"));
  EXPECT_GT(n_dense, n1 * 3 / 2);

  double lane_km = 0.0;
  for (const NetEdge* e : net.NormalEdges()) {
    for (const NetLane& l : e->lanes) lane_km += l.Allows("passenger") ? l.length / 1000.0 : 0.0;
  }
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir.path() / "a.rou.xml").c_str()));
  long at_start = 0, total = 0;
  double last_depart = 0.0;
  for (const pugi::xml_node v : doc.child("routes").children("vehicle")) {
    ++total;
    const double depart = v.attribute("depart").as_double();
    EXPECT_GE(depart, last_depart);  // SUMO wants departures sorted
    last_depart = depart;
    at_start += depart == 0.0;
    std::vector<std::string> edges;
    std::string list = v.child("route").attribute("edges").value();
    for (size_t p = 0; p < list.size();) {
      const size_t q = std::min(list.find(' ', p), list.size());
      edges.push_back(list.substr(p, q - p));
      p = q + 1;
    }
    ASSERT_FALSE(edges.empty());
    for (size_t i = 1; i < edges.size(); ++i) ASSERT_TRUE(net.Connected(edges[i - 1], edges[i])) << list;
  }
  EXPECT_EQ(total, n1);
  EXPECT_NEAR(PassengerLaneKm(net), lane_km, 1e-9);  // what bench cosim --traffic divides by
  EXPECT_NEAR(static_cast<double>(at_start), 4.0 * lane_km, 0.05 * 4.0 * lane_km + 2);
  EXPECT_GT(total, at_start);      // arrivals keep coming
  EXPECT_LT(last_depart, 300.0);   // up to the horizon only
}

// The ego's first edge gets no generated departures, so dense traffic cannot keep it from being inserted.
TEST(NetDraw, TrafficKeepsTheEgosFirstEdgeClear) {
  const NetFile net = NetFile::Load(kAcosta);
  TempDir dir;
  const auto first_edges = [&](const std::string& keep_clear) {
    TrafficSpec spec{30.0};
    spec.keep_clear = keep_clear;
    WriteTraffic(net, spec, 5, 100.0, dir.path() / "t.rou.xml");
    pugi::xml_document doc;
    EXPECT_TRUE(doc.load_file((dir.path() / "t.rou.xml").c_str()));
    std::map<std::string, int> count;
    for (const pugi::xml_node v : doc.child("routes").children("vehicle")) {
      const std::string list = v.child("route").attribute("edges").value();
      ++count[list.substr(0, list.find(' '))];
    }
    return count;
  };
  const auto without = first_edges("");
  ASSERT_FALSE(without.empty());
  // The busiest start edge of a free draw, kept clear.
  const auto busiest = std::max_element(without.begin(), without.end(),
                                        [](const auto& a, const auto& b) { return a.second < b.second; });
  ASSERT_GT(busiest->second, 3);
  const auto with = first_edges(busiest->first);
  EXPECT_EQ(with.count(busiest->first), 0u);
  EXPECT_GT(with.size(), without.size() / 2);
}

TEST(NetDraw, BadRandomRouteAndTrafficKeysAreClearErrors) {
  TempDir dir;
  const auto expect_error = [&](const std::string& body, const std::string& message) {
    const auto file = dir.Write("bad.yaml", "net: " + kAcosta.string() + "\n" + body);
    try {
      Scenario::Load(file);
      ADD_FAILURE() << "expected an error for: " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  expect_error("ego: {route: {random: {min_length: -5}}}\n", "ego.route.random.min_length");
  expect_error("ego: {route: {random: {length: 5}}}\n", "ego.route.random.length");
  expect_error("ego: {route: {randm: {min_length: 5}}}\n", "ego.route");
  expect_error("ego: {route: [\"91\"]}\ntraffic: {density: -1}\n", "traffic.density");
  expect_error("ego: {route: [\"91\"]}\ntraffic: {vehicles: 3}\n", "traffic.vehicles");
}

// ego.route: {random: {min_length: 1000}} on every net that ships with sumo-tools: where a route that long
// exists (found by `frenettrack scenario`, which draws with this same loader), each seed draws one; where
// none does (the game's small nets and the RiLSA junctions), the error says what the walks met.
TEST(NetDraw, AKilometreRouteOnEveryNetOfSumoTools) {
  const std::filesystem::path tools = "/usr/share/sumo/tools";
  const std::vector<std::string> with = {
      "game/A10KW/osm.net.xml", "game/DRT/osm.net.xml", "game/bs3d/bs.net.xml", "game/highway/highway.net.xml",
      "game/ramp/ramp.net.xml", "sumolib/scenario/scenarios/BasicCorridor/net.net.xml",
      "sumolib/scenario/scenarios/BasicRiLSACorridor3/network.net.xml",
      "sumolib/scenario/scenarios/BasicRiLSANet2x2/network.net.xml",
      "sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml",
      "sumolib/scenario/scenarios/RealWorld/joined/joined_buslanes.net.xml",
      "sumolib/scenario/scenarios/RealWorld/pasubio/pasubio_buslanes.net.xml"};
  const std::vector<std::string> without = {"game/grid6/grid6.net.xml", "game/kuehne/kuehne.net.xml",
                                            "sumolib/scenario/scenarios/BasicCross/net.net.xml"};
  TempDir dir;
  for (const std::string& rel : with) {
    const NetFile net = NetFile::Load(tools / rel);
    for (int seed = 1; seed <= 3; ++seed) {
      const auto file = dir.Write("km.yaml", "net: " + (tools / rel).string() +
                                                 "\nego: {route: {random: {min_length: 1000}}}\nseed: " +
                                                 std::to_string(seed) + "\n");
      try {
        const Scenario s = Scenario::Load(file);
        EXPECT_GE(RouteLength(net, s.ego.route), 1000.0) << rel << " seed " << seed;
      } catch (const InputError& e) {
        ADD_FAILURE() << rel << " seed " << seed << ": " << e.what();
      }
    }
  }
  for (const std::string& rel : without) {
    const auto file = dir.Write("km.yaml", "net: " + (tools / rel).string() + "\nego: {route: {random: {min_length: 1000}}}\n");
    try {
      Scenario::Load(file);
      ADD_FAILURE() << rel << ": a 1 km route was drawn where none was expected";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("random walks, "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("reaching a dead end before 1000 m"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ft::test
