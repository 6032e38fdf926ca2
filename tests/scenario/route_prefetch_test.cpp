// Routes drawn ahead on the worker thread are the routes a draw at insertion gives, and a draw's error
// reaches whoever takes it.
#include "plugin/scenario/route_prefetch.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <vector>

#include "common/errors.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

constexpr const char* kAcosta = "/usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml";

Scenario RandomRoutes(const TempDir& dir, double min_length) {
  return Scenario::Load(dir.Write("r.yaml", std::string("net: ") + kAcosta + "\nego:\n  route: {random: {min_length: " +
                                                std::to_string(min_length) + "}}\n"));
}

TEST(RouteDraw, TheWorkersDrawsAreTheDrawsOfTheSameSeeds) {
  TempDir dir;
  const Scenario s = RandomRoutes(dir, 300);
  const auto net = std::make_shared<const NetFile>(NetFile::Load(s.net));
  std::vector<std::shared_ptr<RouteDraw>> draws;
  {
    RouteWorker worker;
    for (std::uint64_t seed = 11; seed <= 16; ++seed) {  // not the scenario's own seed, drawn at load
      draws.push_back(std::make_shared<RouteDraw>(s, net, seed));
      worker.Post(draws.back());
    }
    // Taken at once: some are drawn here (not started yet), some by the worker, some waited for.
    for (const auto& d : draws) {
      RouteReference ahead, direct;
      const Scenario& got = d->Take(&ahead);
      Scenario c = s;
      c.ResolveRoute(*net, d->seed(), &direct);
      EXPECT_EQ(got.ego.route, c.ego.route) << d->seed();
      EXPECT_EQ(got.ego.lane, c.ego.lane) << d->seed();
      EXPECT_EQ(got.route_seed, d->seed());
      ASSERT_FALSE(direct.spans.empty()) << d->seed();
      ASSERT_EQ(ahead.line.length(), direct.line.length()) << d->seed();
      EXPECT_EQ(ahead.line.At(0.5 * direct.line.length()).x, direct.line.At(0.5 * direct.line.length()).x);
    }
  }
  std::set<std::vector<std::string>> routes;
  for (std::uint64_t seed = 11; seed <= 16; ++seed) {
    Scenario c = s;
    c.ResolveRoute(*net, seed, nullptr);
    routes.insert(c.ego.route);
  }
  EXPECT_GE(routes.size(), 5u);  // the seeds draw different routes, so equal ones above mean something
}

TEST(RouteDraw, ADrawThatFailsThrowsAtTake) {
  TempDir dir;
  Scenario s = RandomRoutes(dir, 300);
  s.ego.random_route->min_length = 1e6;  // no walk on acosta is 1000 km long
  const auto net = std::make_shared<const NetFile>(NetFile::Load(s.net));
  RouteWorker worker;
  auto d = std::make_shared<RouteDraw>(s, net, 3);
  worker.Post(d);
  RouteReference r;
  EXPECT_THROW(d->Take(&r), InputError);
}

}  // namespace
}  // namespace ft::test
