// SUMO's copy of a net: lane shapes thinned within a tolerance, everything else as written.
#include "plugin/scenario/sumo_net.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "common/errors.h"
#include "common/math.h"
#include "plugin/scenario/net_file.h"
#include "plugin/scenario/plain_run.h"
#include "plugin/scenario/route_reference.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

using Points = std::vector<std::pair<double, double>>;

Points Parse(const std::string& shape) {
  Points out;
  std::istringstream in(shape);
  std::string t;
  while (in >> t) out.emplace_back(std::stod(t), std::stod(t.substr(t.find(',') + 1)));
  return out;
}

double DistanceToLine(const std::pair<double, double>& p, const Points& line) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const double ax = line[i].first, ay = line[i].second;
    const double dx = line[i + 1].first - ax, dy = line[i + 1].second - ay;
    const double t = std::clamp(((p.first - ax) * dx + (p.second - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(ax + t * dx - p.first, ay + t * dy - p.second));
  }
  return best;
}

// A 90 degree arc of R = 26 m with a point every metre, plus a straight, written as SUMO writes shapes.
std::string DenseArc() {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed;
  const double r = 26.0;
  const int n = static_cast<int>(r * kPi / 2);
  for (int i = 0; i <= n; ++i) {
    const double a = static_cast<double>(i) / r;
    s << (i ? " " : "") << r * std::sin(a) << "," << r - r * std::cos(a);
  }
  for (int i = 1; i <= 40; ++i) s << " " << r * std::sin(n / r) + 0.0 << "," << r - r * std::cos(n / r) + i;
  return s.str();
}

TEST(SumoNet, ThinShapeKeepsEveryPointWithinTheTolerance) {
  const std::string dense = DenseArc();
  const Points before = Parse(dense);
  for (double tol : {0.005, 0.02, 0.1}) {
    size_t kept = 0, total = 0;
    const std::string thin = ThinShape(dense, tol, &kept, &total);
    const Points after = Parse(thin);
    EXPECT_EQ(total, before.size());
    EXPECT_EQ(kept, after.size());
    if (tol >= 0.02) {  // below, the shape's 1 cm digits are most of the deviation
      EXPECT_LT(after.size(), before.size() / 2) << "tolerance " << tol;
    }
    EXPECT_EQ(after.front(), before.front());
    EXPECT_EQ(after.back(), before.back());
    for (const auto& p : before) EXPECT_LE(DistanceToLine(p, after), tol + 1e-9) << "tolerance " << tol;
  }
  // The straight's 40 points go: only its end is needed.
  size_t kept_coarse = 0;
  ThinShape(dense, 0.1, &kept_coarse);
  size_t kept_fine = 0;
  ThinShape(dense, 0.005, &kept_fine);
  EXPECT_LT(kept_coarse, kept_fine);
}

TEST(SumoNet, ThinShapeKeepsTheTextOfKeptPointsAndLeavesOddShapesAlone) {
  EXPECT_EQ(ThinShape("0.00,0.00,5.00 1.00,0.00,5.50 2.00,0.00,6.00", 0.02), "0.00,0.00,5.00 2.00,0.00,6.00");
  EXPECT_EQ(ThinShape("0.00,0.00 1.00,0.50 2.00,0.00", 0.02), "0.00,0.00 1.00,0.50 2.00,0.00");  // a real corner
  EXPECT_EQ(ThinShape("0.00,0.00 1.00,0.00 2.00,0.00", 0.0), "0.00,0.00 1.00,0.00 2.00,0.00");   // 0 = as is
  size_t kept = 7, total = 7;
  EXPECT_EQ(ThinShape("0,0 x,1 2,0", 0.02, &kept, &total), "0,0 x,1 2,0");
  EXPECT_EQ(kept, 0u);
  EXPECT_EQ(total, 0u);
}

TEST(SumoNet, TheCopyHasTheSameLanesWithFewerPointsAndGoesAway) {
  const std::filesystem::path net = SourceDir() / "networks/mountain/mountain.net.xml";
  std::filesystem::path copy;
  {
    SumoNet sumo_net;
    copy = sumo_net.For(net, 0.02);
    ASSERT_NE(copy, net);
    ASSERT_TRUE(std::filesystem::exists(copy));
    EXPECT_EQ(sumo_net.For(net, 0.02), copy);  // written once
    EXPECT_LT(sumo_net.points_after() * 2, sumo_net.points_before());
    const NetFile a = NetFile::Load(net), b = NetFile::Load(copy);
    ASSERT_EQ(a.NormalEdges().size(), b.NormalEdges().size());
    EXPECT_EQ(a.connections().size(), b.connections().size());
    for (const NetEdge* ea : a.NormalEdges()) {
      const NetEdge* eb = b.FindEdge(ea->id);
      ASSERT_NE(eb, nullptr) << ea->id;
      ASSERT_EQ(ea->lanes.size(), eb->lanes.size());
      for (size_t i = 0; i < ea->lanes.size(); ++i) {
        EXPECT_EQ(ea->lanes[i].length, eb->lanes[i].length);  // lane positions keep their units
        EXPECT_LT(eb->lanes[i].shape.size(), ea->lanes[i].shape.size());
        for (const auto& p : ea->lanes[i].shape) EXPECT_LE(DistanceToLine(p, eb->lanes[i].shape), 0.02 + 1e-9);
      }
    }
    EXPECT_EQ(sumo_net.For(net, 0.0), net);  // 0: SUMO loads the net itself
  }
  EXPECT_FALSE(std::filesystem::exists(copy));
}

TEST(SumoNet, AnUnreadableNetIsAnInputErrorNamingIt) {
  SumoNet sumo_net;
  const TempDir dir;
  const std::filesystem::path bad = dir.Write("broken.net.xml", "<net><edge id='a'");
  try {
    sumo_net.For(bad, 0.02);
    FAIL() << "accepted a broken net";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
}

TEST(SumoNet, EgoSpeedFactorCoversTheEgoOnTheSlowestLaneAndNoMore) {
  const NetFile net = NetFile::Load(SourceDir() / "networks/mountain/mountain.net.xml");  // 22.22 m/s lanes
  const RouteReference ref = BuildRouteReference(net, {"e1", "e2"}, 0, 10.0, "test");
  EXPECT_DOUBLE_EQ(EgoSpeedFactor(ref, net, 10.0), 1.2);            // below the limit: SUMO's own margin
  EXPECT_NEAR(EgoSpeedFactor(ref, net, 40.0), 1.2 * 40.0 / 22.22, 1e-9);  // faster than the limit
  EXPECT_NEAR(EgoSpeedFactor(net, 40.0), 1.2 * 40.0 / 22.22, 1e-9);       // any route of the net (a fleet's)
}

}  // namespace
}  // namespace ft::test
