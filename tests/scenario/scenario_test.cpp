// Scenario files are validated strictly before SUMO starts; every problem is one message naming the
// file, the key and what was expected.
#include "plugin/scenario/scenario.h"

#include <gtest/gtest.h>

#include "common/errors.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

std::string NetPath() { return (SourceDir() / "networks/s_curve/s_curve.net.xml").string(); }

TEST(Scenario, BundledDefaultLoads) {
  const Scenario s = Scenario::Load(SourceDir() / "scenarios/default.yaml");
  EXPECT_EQ(s.net, (SourceDir() / "networks/s_curve/s_curve.net.xml").lexically_normal());
  ASSERT_EQ(s.routes.size(), 1u);
  EXPECT_EQ(s.ego.route, (std::vector<std::string>{"e1", "e2", "e3", "e4"}));
  EXPECT_DOUBLE_EQ(s.ego.speed, 15.0);
  EXPECT_DOUBLE_EQ(s.ego.actuator.lag, 0.2);
  EXPECT_DOUBLE_EQ(s.ego.actuator.delay, 0.1);
  EXPECT_DOUBLE_EQ(s.step_length, 0.1);
  EXPECT_EQ(s.seed, 42u);
  ASSERT_TRUE(s.duration.has_value());
  EXPECT_DOUBLE_EQ(*s.duration, 120.0);
}

TEST(Scenario, DefaultsApplyAndFromToIsAccepted) {
  TempDir dir;
  const auto file = dir.Write("s.yaml", "net: " + NetPath() + "\nego: {from: e1, to: e4}\n");
  const Scenario s = Scenario::Load(file);
  EXPECT_TRUE(s.ego.route.empty());
  EXPECT_EQ(s.ego.from, "e1");
  EXPECT_EQ(s.ego.to, "e4");
  EXPECT_EQ(s.ego.lane, 0);
  EXPECT_DOUBLE_EQ(s.ego.vehicle.wheelbase, 2.9);
  EXPECT_FALSE(s.duration.has_value());
  EXPECT_DOUBLE_EQ(s.EffectiveDuration(), Scenario::kMaxDuration);
}

TEST(Scenario, PathsAreRelativeToTheFile) {
  TempDir dir;
  const auto file = dir.Write("sub/s.yaml", "net: ../net.xml\nego: {route: [e1]}\n");
  std::filesystem::copy_file(NetPath(), dir.path() / "net.xml");
  EXPECT_EQ(Scenario::Load(file).net, (dir.path() / "net.xml").lexically_normal());
}

struct BadCase {
  const char* name;
  std::string yaml;
  std::string expected;  // substring of the message after "<file>: "
};
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsOneClearError) {
  TempDir dir;
  dir.Write("not_xml.net.xml", "this is not xml <");
  dir.Write("not_net.net.xml", "<routes/>");
  const auto file = dir.Write("bad.yaml", GetParam().yaml);
  try {
    Scenario::Load(file);
    FAIL() << "no error for " << GetParam().name;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(GetParam().expected), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(dir.path().string()), std::string::npos) << "names no file: " << msg;
  }
}

const std::string kNet = "net: " + NetPath() + "\n";

INSTANTIATE_TEST_SUITE_P(
    Catalogue, BadScenario,
    ::testing::Values(
        BadCase{"no_net", "ego: {route: [e1]}\n", "net: required key missing"},
        BadCase{"no_ego", kNet, "ego: required key missing"},
        BadCase{"net_missing", "net: nowhere.net.xml\nego: {route: [e1]}\n", "net: file not found"},
        BadCase{"net_not_xml", "net: not_xml.net.xml\nego: {route: [e1]}\n", "not a readable XML file"},
        BadCase{"net_not_a_net", "net: not_net.net.xml\nego: {route: [e1]}\n", "not a SUMO net"},
        BadCase{"unknown_top_key", kNet + "ego: {route: [e1]}\nspeed: 3\n", "speed: unknown key"},
        BadCase{"unknown_ego_key", kNet + "ego: {route: [e1], colour: red}\n", "ego.colour: unknown key"},
        BadCase{"unknown_vehicle_key", kNet + "ego: {route: [e1], vehicle: {wheels: 4}}\n",
                "ego.vehicle.wheels: unknown key"},
        BadCase{"speed_not_number", kNet + "ego: {route: [e1], speed: fast}\n",
                "ego.speed: expected a number in [0, 70], got 'fast'"},
        BadCase{"speed_nan", kNet + "ego: {route: [e1], speed: .nan}\n", "ego.speed: expected a number"},
        BadCase{"negative_lag", kNet + "ego: {route: [e1], actuator: {lag: -0.1}}\n",
                "ego.actuator.lag: expected a number in [0, 5]"},
        BadCase{"zero_step", kNet + "ego: {route: [e1]}\nstep_length: 0\n", "step_length: expected a number"},
        BadCase{"seed_fraction", kNet + "ego: {route: [e1]}\nseed: 1.5\n", "seed: expected a whole number"},
        BadCase{"route_not_list", kNet + "ego: {route: e1}\n", "ego.route: expected a list of strings"},
        BadCase{"route_empty", kNet + "ego: {route: []}\n", "ego.route: expected at least one edge id"},
        BadCase{"route_and_from", kNet + "ego: {route: [e1], from: e1, to: e2}\n", "expected one of ego.route"},
        BadCase{"from_without_to", kNet + "ego: {from: e1}\n", "ego.to: expected both"},
        BadCase{"edge_not_in_net", kNet + "ego: {route: [e1, zz]}\n", "ego.route[1]: edge 'zz' is not in the net"},
        BadCase{"internal_edge", kNet + "ego: {route: [':n1_2']}\n", "junction-internal"},
        BadCase{"disconnected_route", kNet + "ego: {route: [e1, e3]}\n", "'e1' and 'e3' are not connected"},
        BadCase{"unreachable_to", kNet + "ego: {from: e2, to: e1}\n", "cannot be reached from ego.from 'e2'"},
        BadCase{"lane_too_high", kNet + "ego: {route: [e1], lane: 2}\n", "ego.lane: expected a lane index below 2"},
        BadCase{"depart_pos_too_far", kNet + "ego: {route: [e1], depart_pos: 5000}\n",
                "ego.depart_pos: expected at most the length of edge 'e1'"},
        BadCase{"wheelbase_too_long", kNet + "ego: {route: [e1], vehicle: {wheelbase: 5, length: 4}}\n",
                "ego.vehicle.wheelbase: expected less than"},
        BadCase{"reserved_sumo_arg", kNet + "ego: {route: [e1]}\nsumo_args: ['--seed', '3']\n",
                "sumo_args: '--seed' is set by FrenetTrack itself"},
        BadCase{"routes_missing", kNet + "ego: {route: [e1]}\nroutes: [nowhere.rou.xml]\n",
                "routes[0]: file not found"},
        BadCase{"routes_not_routes", kNet + "ego: {route: [e1]}\nroutes: [" + NetPath() + "]\n",
                "not a SUMO route file"},
        BadCase{"yaml_syntax", "net: [unclosed\n", "not valid YAML"},
        BadCase{"top_is_list", "- net\n- ego\n", "expected a mapping of keys, got a list"},
        BadCase{"ego_is_scalar", kNet + "ego: car\n", "ego: expected a mapping of keys"},
        BadCase{"shield_not_bool", kNet + "ego: {route: [e1]}\nshield: yes please\n", "shield: expected true, false or a map of settings (horizon, hold, margin, return_after, ttc, min_gap, fallback), got 'yes please'"},
        BadCase{"shield_unknown_key", kNet + "ego: {route: [e1]}\nshield: {horizont: 2}\n", "shield.horizont: unknown key"},
        BadCase{"shield_bad_horizon", kNet + "ego: {route: [e1]}\nshield: {horizon: 0}\n",
                "shield.horizon: expected a number in [0.1, 10]"},
        BadCase{"shield_learned_fallback", kNet + "ego: {route: [e1]}\nshield: {fallback: ddpg}\n",
                "shield.fallback: expected a classic controller (pure_pursuit, "},
        BadCase{"shield_unknown_fallback", kNet + "ego: {route: [e1]}\nshield: {fallback: pid}\n",
                "got 'pid'"}),
    [](const ::testing::TestParamInfo<BadCase>& param) { return std::string(param.param.name); });

TEST(Scenario, ShieldKeyTurnsTheShieldOnWithItsSettings) {
  TempDir dir;
  const std::string base = "net: " + NetPath() + "\nego: {route: [e1]}\n";
  EXPECT_FALSE(Scenario::Load(dir.Write("none.yaml", base)).shield);
  EXPECT_FALSE(Scenario::Load(dir.Write("off.yaml", base + "shield: false\n")).shield);
  const Scenario on = Scenario::Load(dir.Write("on.yaml", base + "shield: true\n"));
  ASSERT_TRUE(on.shield);
  EXPECT_EQ(on.shield->horizon, ShieldParams{}.horizon);
  const Scenario set = Scenario::Load(
      dir.Write("set.yaml", base + "shield: {horizon: 1.2, hold: 0.2, margin: 0.1, return_after: 2, ttc: 3, min_gap: 4, "
                                   "fallback: lqr_dynamic}\n"));
  ASSERT_TRUE(set.shield);
  EXPECT_EQ(set.shield->horizon, 1.2);
  EXPECT_EQ(set.shield->hold, 0.2);
  EXPECT_EQ(set.shield->margin, 0.1);
  EXPECT_EQ(set.shield->return_after, 2.0);
  EXPECT_EQ(set.shield->ttc, 3.0);
  EXPECT_EQ(set.shield->min_gap, 4.0);
  EXPECT_EQ(set.shield->fallback, "lqr_dynamic");
}

TEST(Scenario, RouteFileMayNotUseTheEgoId) {
  TempDir dir;
  const auto routes = dir.Write("r.rou.xml", "<routes><vehicle id=\"ego\" depart=\"0\"/></routes>");
  const auto file = dir.Write("s.yaml", kNet + "routes: [r.rou.xml]\nego: {route: [e1]}\n");
  try {
    Scenario::Load(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(routes.string() + ": the id 'ego' is reserved"), std::string::npos)
        << e.what();
  }
}

TEST(Scenario, ReservedSumoOptions) {
  EXPECT_TRUE(IsReservedSumoOption("--net-file"));
  EXPECT_TRUE(IsReservedSumoOption("-n"));
  EXPECT_TRUE(IsReservedSumoOption("--step-length=0.2"));
  EXPECT_FALSE(IsReservedSumoOption("--lateral-resolution-x"));
  EXPECT_FALSE(IsReservedSumoOption("0.8"));
  EXPECT_FALSE(IsReservedSumoOption("--time-to-teleport"));
}

}  // namespace
}  // namespace ft::test
