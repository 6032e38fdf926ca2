// The route reference as a driver feels it (no SUMO): a motorway's imported kinks become curves whose
// curvature changes as on a road built with clothoids, within the corridor the lane leaves.
#include "plugin/scenario/reference_stats.h"

#include <gtest/gtest.h>

#include <string>

#include "common/errors.h"
#include "plugin/scenario/net_file.h"
#include "plugin/scenario/scenario.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

const char kA10[] = "/usr/share/sumo/tools/game/A10KW/osm.net.xml";

ReferenceStats Measure(const Scenario& s) {
  const NetFile net = NetFile::Load(s.net);
  const RouteReference ref =
      BuildRouteReference(net, s.ego.route, s.ego.lane, s.ego.depart_pos, "test", s.ReferenceFor(s.ego));
  return MeasureReference(ref, s.ReferenceFor(s.ego));
}

// Seeds 1 and 4 draw routes on the A10 motorway itself (the others leave it for the town's junctions).
TEST(ReferenceShape, AMotorwayRouteChangesCurvatureLikeAClothoidRoad) {
  TempDir dir;
  for (const int seed : {1, 4}) {
    const std::string base = std::string("net: ") + kA10 + "\nego:\n  route: {random: {min_length: 1000}}\nseed: " +
                             std::to_string(seed) + "\n";
    const ReferenceStats st = Measure(Scenario::Load(dir.Write("a10.yaml", base)));
    EXPECT_LT(st.dkappa_p99, 0.01) << "seed " << seed;
    EXPECT_LT(st.kappa_max, 0.02) << "seed " << seed;  // no ringing across a vertex
    EXPECT_EQ(st.eased_corners, 0) << "seed " << seed;
    EXPECT_LE(st.corridor_excess_max, 0.005) << "seed " << seed;
    EXPECT_LE(st.lane_deviation_max, 0.3 + 0.005) << "seed " << seed;
    // Followed within 5 cm instead, the same lanes' kinks make the curvature swing far faster.
    const ReferenceStats tight =
        Measure(Scenario::Load(dir.Write("a10_tight.yaml", base + "reference: {max_deviation: 0.05}\n")));
    EXPECT_GT(tight.dkappa_p99, 5.0 * st.dkappa_p99) << "seed " << seed;
  }
}

TEST(ReferenceShape, TheCorridorIsWhatTheLaneLeavesBesideTheCar) {
  ReferenceShape shape;  // 0.3 m at most, 0.2 m margin, a 1.8 m car
  EXPECT_DOUBLE_EQ(shape.Corridor(3.5), 0.3);
  EXPECT_DOUBLE_EQ(shape.Corridor(2.6), 0.2);
  EXPECT_DOUBLE_EQ(shape.Corridor(2.0), kMinCorridor);
  shape.max_deviation = 1.0;
  EXPECT_DOUBLE_EQ(shape.Corridor(9.6), 1.0);
}

TEST(ReferenceShape, BadReferenceKeysAreRefusedNamingThem) {
  TempDir dir;
  const std::string base = std::string("net: ") + kA10 + "\nego:\n  route: {random: {min_length: 500}}\n";
  try {
    Scenario::Load(dir.Write("bad.yaml", base + "reference: {max_deviation: -1}\n"));
    FAIL() << "a negative corridor was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reference.max_deviation"), std::string::npos) << e.what();
  }
  try {
    Scenario::Load(dir.Write("bad2.yaml", base + "reference: {corridor: 1}\n"));
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("corridor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ft::test
