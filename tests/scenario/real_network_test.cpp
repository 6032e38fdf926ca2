// Real road networks in real SUMO (headless): OpenStreetMap imports that ship with sumo-tools (Bologna),
// a road that passes over itself, and an ego departing into traffic.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <tuple>
#include <cmath>

#include "common/errors.h"
#include "plugin/geometry/lane_pose.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/route_reference.h"
#include "policy/controller_factory.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

const std::filesystem::path kRealWorld = "/usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld";

std::string Quoted(const std::vector<std::string>& edges) {
  std::string out;
  for (const std::string& e : edges) out += (out.empty() ? "\"" : ", \"") + e + "\"";
  return out;
}

Metrics RunMpc(const std::filesystem::path& file, std::uint64_t seed) {
  const Scenario s = Scenario::Load(file);
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  auto controller = MakeController("mpc", ControllerConfig{s.ego.vehicle, s.ego.actuator});
  const RunOutcome r = RunEpisode(episode, *controller, seed);
  session->Close();
  return r.metrics;
}

// Routes that were refused before the reference builder repaired real geometry ("turns back on itself"):
// duarouter routes over randomTrips.py trips on the two Bologna nets.
TEST(RealNetwork, BolognaRoutesBuildRepairedReferencesAndDriveClean) {
  struct Case {
    std::string net;
    std::vector<std::string> route;
  };
  const std::vector<Case> cases = {
      {"acosta/acosta_buslanes.net.xml", {"91", "173", "62", "159", "42", "39", "35", "38", "33", "211"}},
      {"pasubio/pasubio_buslanes.net.xml",
       {"43", "81", "38[0]", "38[0]a", "38[1][0]", "38[1][1]", "38[1][1]a", "56[1][0]", "56[1][1]", "5[1][0]+66",
        "5[1][1][1]"}}};
  TempDir dir;
  for (const Case& c : cases) {
    const auto file = dir.Write("s.yaml", "net: " + (kRealWorld / c.net).string() + "\nego: {route: [" +
                                              Quoted(c.route) + "], speed: 10, plant: kinematic}\n");
    const Scenario s = Scenario::Load(file);
    const RouteReference ref =
        BuildRouteReference(NetFile::Load(s.net), s.ego.route, s.ego.lane, s.ego.depart_pos, "test");
    EXPECT_FALSE(ref.repairs.empty()) << c.net;
    for (const ReferenceRepair& r : ref.repairs) EXPECT_LE(r.distance, 5.0) << c.net << " " << r.kind << " " << r.edge_id;
    const Metrics m = RunMpc(file, 1);
    EXPECT_TRUE(m.completed) << c.net;
    EXPECT_EQ(m.collisions, 0) << c.net;
    EXPECT_EQ(m.off_lane_steps, 0) << c.net;
    EXPECT_LT(m.lateral_max_m, 0.1) << c.net;
    // No jump along the route; where a corner was eased SUMO projects the ego onto the lane's own line, so
    // its lane position differs from our s by up to 1.3 m there (the 1 m goal is not met on these nets).
    EXPECT_LT(m.sumo_s_max_error_m, 1.5) << c.net;
    EXPECT_GT(m.reference_repairs, 0) << c.net;
  }
}

// The error the reference builder gives for `route` on acosta ("" when it accepts it).
std::string AcostaRefusal(const std::string& route) {
  TempDir dir;
  const auto file = dir.Write("s.yaml", "net: " + (kRealWorld / "acosta/acosta_buslanes.net.xml").string() +
                                            "\nego: {route: [" + route + "]}\n");
  const Scenario s = Scenario::Load(file);
  try {
    BuildRouteReference(NetFile::Load(s.net), s.ego.route, s.ego.lane, s.ego.depart_pos, file.string() + ": ego.route");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// SUMO teleports a vehicle that stands for its time-to-teleport; the ego ends its run as stuck first.
// Bologna (pasubio), seed 1: the ego's route meets a light red for 80 s about 55 s in (measured: it
// stands 67 s there, 66.5 s of it for the light, and completes). With a time-to-teleport of 30 s the same run ends stuck after
// standing 28 s, before SUMO's count reaches 30.
TEST(RealNetwork, AnEgoStandingForTheTeleportTimeEndsStuckNotTeleported) {
  TempDir dir;
  const std::string base = "net: " + (kRealWorld / "pasubio/pasubio_buslanes.net.xml").string() +
                           "\nego: {plant: dynamic, route: {random: {min_length: 500}}, speed: 10}\ntraffic: {density: 2}\n";
  const Metrics waits = RunMpc(dir.Write("wait.yaml", base), 1);
  EXPECT_TRUE(waits.completed);
  EXPECT_GT(waits.ego_wait_s, 40.0);
  // The standing is told by what held it: here the light (measured: 66.5 of 69.8 s).
  EXPECT_GT(waits.ego_wait_signal_s, 0.9 * waits.ego_wait_s);
  EXPECT_LE(waits.ego_wait_signal_s + waits.ego_wait_right_of_way_s + waits.ego_wait_traffic_s, waits.ego_wait_s + 1e-9);
  const auto file = dir.Write("stuck.yaml", base + "sumo_args: [--time-to-teleport, \"30\"]\n");
  const Scenario s = Scenario::Load(file);
  EXPECT_EQ(s.TimeToTeleport(), 30.0);
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  auto controller = MakeController("mpc", ControllerConfig{s.ego.vehicle, s.ego.actuator});
  const RunOutcome r = RunEpisode(episode, *controller, 1);
  session->Close();
  EXPECT_EQ(r.reason, "stuck");
  EXPECT_FALSE(r.metrics.completed);
  EXPECT_NEAR(r.metrics.ego_wait_s, 28.0, 0.15);
  EXPECT_LT(r.metrics.sim_time_s, waits.sim_time_s);
}

TEST(RealNetwork, UTurnRouteIsRefusedNamingTheEdges) {
  const std::string what = AcostaRefusal("\"43[1]\", \"134\", \"134b\", \"133\", \"31\"");
  EXPECT_NE(what.find("ego.route: edge '134b' -> '133' is a U-turn"), std::string::npos) << what;
}

// duarouter's route from 43[0] into 118 needs the ego to cross lanes on a few metres of 43[0]: refused,
// naming the edge, rather than driven diagonally across lanes (SUMO then had the ego on another lane).
TEST(RealNetwork, SqueezedLaneChangeIsRefusedNamingTheEdge) {
  const std::string what = AcostaRefusal("\"43[0]\", \"118\", \"65\"");
  EXPECT_NE(what.find("ego.route: edge '43[0]'"), std::string::npos) << what;
  EXPECT_NE(what.find("too short for the lane change the route needs to reach edge '118'"), std::string::npos) << what;
}

// The ring route runs 1.25 laps, so its start lies on the line twice; the ego must start on the first lap
// and drive the whole route (a first match without a hint once took the second lap and "completed" in 8 s).
TEST(RealNetwork, RingStartsOnTheFirstLapAndDrivesItAll) {
  const Scenario s = Scenario::Load(SourceDir() / "scenarios" / "ring.yaml");
  auto session = CreateSession(Backend::kLibsumo);
  Episode episode(*session, s, EpisodeOptions{});
  auto c = MakeController("mpc", ControllerConfig{s.ego.vehicle, s.ego.actuator});
  const RunOutcome r = RunEpisode(episode, *c, 1);
  session->Close();
  ASSERT_TRUE(r.metrics.completed) << r.reason;
  const double driven = r.metrics.mean_speed_mps * r.metrics.sim_time_s;
  EXPECT_GT(driven, 0.95 * (episode.reference().line.length() - episode.reference().start_s)) << driven;
}

// The road passes over itself; SUMO's moveToXY, mapping onto the route's edges, must never put the ego on
// the other level: no ego jumps, and SUMO's lane position within 1 m of the ego's true one at every step.
// On the dynamic plant pure pursuit runs up to 0.46 m off the line, nearer the road below at the crossing,
// which SUMO (searching the passed edges too) took for the ego's for 3 steps of every run until the ego was
// handed to SUMO on its lane's centre line near self-crossings.
TEST(RealNetwork, OverpassKeepsTheEgoOnItsLevel) {
  for (const auto plant : {VehicleModel::Kind::kKinematic, VehicleModel::Kind::kDynamic})
  for (const char* controller : {"mpc", "pure_pursuit"}) {
    const Scenario s = Scenario::Load(SourceDir() / "scenarios" / "overpass.yaml");
    for (std::uint64_t seed : {1, 2, 3}) {
      auto session = CreateSession(Backend::kLibsumo);
      EpisodeOptions kinematic;
      kinematic.conditions.plant = plant;
      Episode episode(*session, s, kinematic);
      auto c = MakeController(controller, ControllerConfig{s.ego.vehicle, s.ego.actuator});
      const RunOutcome r = RunEpisode(episode, *c, seed);
      session->Close();
      EXPECT_TRUE(r.metrics.completed) << controller << " seed " << seed << ": " << r.reason;
      EXPECT_EQ(r.metrics.ego_jumps, 0) << controller << " seed " << seed;
      EXPECT_LT(r.metrics.sumo_s_max_error_m, 1.0) << controller << " seed " << seed;
      EXPECT_EQ(r.metrics.collisions, 0) << controller << " seed " << seed;
    }
  }
}

// A route through one junction twice (city_b: out of junction 19 on 1021, round the block, back in on -1030
// and straight across the first pass's junction lane :19_7). SUMO's moveToXY searches the passed edges and
// their junction lanes too, and put the ego on :19_7, leaving SUMO's route index at the route's first edge;
// SUMO 1.15 then read a freed best-lanes entry at the route's end and segfaulted (mpc at 8 and 14 m/s,
// stanley at 8 and 14, pure pursuit at 14, and a training run at 509,000 steps). The first pass's junction
// lanes count as a self-crossing now, where the ego is handed to SUMO on its own lane's centre line.
TEST(RealNetwork, RouteThroughAJunctionTwiceKeepsTheEgoOnItsOwnJunctionLane) {
  TempDir dir;
  for (const char* controller : {"mpc", "stanley", "pure_pursuit"}) {
    for (const int speed : {8, 14}) {
      const auto file = dir.Write("loop.yaml", "net: " + (SourceDir() / "networks/city_b/city_b.net.xml").string() +
                                                   "\nego: {plant: dynamic, route: [1021, 1029, 1035, -1030, -1028], "
                                                   "speed: " + std::to_string(speed) +
                                                   "}\ntraffic: {density: 2}\nseed: 1\nlateral_resolution: 0\n");
      const Scenario s = Scenario::Load(file);
      auto session = CreateSession(Backend::kLibsumo);
      Episode episode(*session, s, EpisodeOptions{});
      auto c = MakeController(controller, ControllerConfig{s.ego.vehicle, s.ego.actuator});
      const RunOutcome r = RunEpisode(episode, *c, 1);
      session->Close();
      const std::string at = std::string(controller) + " at " + std::to_string(speed) + " m/s";
      EXPECT_TRUE(r.metrics.completed) << at << ": " << r.reason;
      EXPECT_EQ(r.metrics.ego_jumps, 0) << at;
      EXPECT_LT(r.metrics.sumo_s_max_error_m, 1.0) << at;
    }
  }
}

// joined's a109[0] forks into a bus lane (index 0) and a general lane (1) of a109[1][0]+20003, both by
// connections from its one lane. The ego's line took the bus lane, where SUMO will not put a passenger car:
// moveToXY found no lane, and SUMO 1.15 aborted on `myFurtherLanes.size() > 0` (PPO, seed 5, at 10 m/s).
TEST(RealNetwork, ReferenceKeepsOffLanesThePassengerCarMayNotUse) {
  const NetFile net = NetFile::Load(kRealWorld / "joined/joined_buslanes.net.xml");
  const RouteReference ref = BuildRouteReference(net, {"a109[0]", "a109[1][0]+20003"}, 0, 0.0, "test");
  bool reached = false;
  for (const LaneSpan& span : ref.spans) {
    const NetEdge* e = net.FindEdge(span.edge_id);
    ASSERT_NE(e, nullptr) << span.edge_id;
    const auto lane = std::find_if(e->lanes.begin(), e->lanes.end(), [&](const NetLane& l) { return l.id == span.lane_id; });
    ASSERT_NE(lane, e->lanes.end()) << span.lane_id;
    EXPECT_TRUE(lane->Allows("passenger")) << span.lane_id;
    reached = reached || span.edge_id == "a109[1][0]+20003";
  }
  EXPECT_TRUE(reached);
  // The start lane a scenario names is kept, a bus lane too.
  const RouteReference bus = BuildRouteReference(net, {"a109[1][0]+20003"}, 0, 0.0, "test");
  EXPECT_EQ(bus.spans.front().lane_index, 0);
}

// A flow departing at t = 0 on the ego's first edge: SUMO inserts the ego when there is room, so the run
// never begins inside or right in front of a car.
TEST(RealNetwork, EgoWaitsForRoomInsteadOfSpawningIntoTraffic) {
  TempDir dir;
  dir.Write("busy.rou.xml",
            "<routes>\n  <vType id=\"car\" vClass=\"passenger\"/>\n"
            "  <route id=\"loop\" edges=\"e1 e2 e3 e4 e5\"/>\n"
            "  <flow id=\"f\" type=\"car\" route=\"loop\" begin=\"0\" end=\"600\" vehsPerHour=\"500\" "
            "departPos=\"8\" departSpeed=\"max\"/>\n</routes>\n");
  const auto file = dir.Write("s.yaml", "net: " + (SourceDir() / "networks/overpass/overpass.net.xml").string() +
                                            "\nroutes: [busy.rou.xml]\nego: {route: [e1, e2, e3, e4, e5], "
                                            "depart_pos: 5, speed: 12}\n");
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Metrics m = RunMpc(file, seed);
    EXPECT_EQ(m.insertion_collisions, 0) << "seed " << seed;
    EXPECT_EQ(m.collisions, 0) << "seed " << seed;
    EXPECT_TRUE(m.completed) << "seed " << seed;
  }
}

// A bare net is enough: `frenettrack scenario` writes a scenario (random route, generated traffic) that
// `run` drives with no other file; the same seed writes the same file, and a bad net writes none.
TEST(RealNetwork, ScenarioCommandMakesARunnableScenarioForABareNet) {
  TempDir dir;
  const std::string net = (kRealWorld / "pasubio/pasubio_buslanes.net.xml").string();
  const auto make = [&](const std::string& name, int seed) {
    return RunFrenettrack("scenario " + net + " --out " + (dir.path() / name).string() + " --seed " +
                          std::to_string(seed) + " --min-length 300");
  };
  const CommandResult a = make("a.yaml", 5);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.out.find("scenario: wrote"), std::string::npos) << a.out;
  ASSERT_EQ(make("b.yaml", 5).exit_code, 0);
  ASSERT_EQ(make("c.yaml", 6).exit_code, 0);
  const auto body = [&](const std::string& name) {  // past the comment, which names the output file
    const std::string text = ReadFile(dir.path() / name);
    return text.substr(text.find("\nnet:"));
  };
  EXPECT_EQ(body("a.yaml"), body("b.yaml"));
  EXPECT_NE(body("a.yaml"), body("c.yaml"));
  const CommandResult run = RunFrenettrack("run " + (dir.path() / "a.yaml").string() +
                                           " --controller pure_pursuit --json " + (dir.path() / "m.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("route completed"), std::string::npos) << run.out;

  const auto bad = dir.Write("bad.net.xml", "<net><edge id=\"e\"/></net>\n");
  const CommandResult refused = RunFrenettrack("scenario " + bad.string() + " --out " + (dir.path() / "x.yaml").string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("bad.net.xml"), std::string::npos) << refused.err;
  EXPECT_EQ(LineCount(refused.err), 1) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.yaml"));

  const CommandResult too_long = RunFrenettrack("scenario " + net + " --out " + (dir.path() / "y.yaml").string() +
                                                " --min-length 100000");
  EXPECT_EQ(too_long.exit_code, 2);
  EXPECT_NE(too_long.err.find(net + ": --min-length: expected a net with a drivable route of at least 100000 m"),
            std::string::npos) << too_long.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "y.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / ".y.yaml.draft"));
}

// The jump check itself, with SUMO's answers made up: at the overpass's crossing the other branch is under
// the very same point, and only the route position tells the two apart.
TEST(RealNetwork, PlacementErrorSeesTheOtherLevelAndAWrongLanePosition) {
  const NetFile net = NetFile::Load(SourceDir() / "networks/overpass/overpass.net.xml");
  const RouteReference ref = BuildRouteReference(net, {"e1", "e2", "e3", "e4", "e5"}, 0, 0.0, "test");
  double best = 1e9, s_low = 0.0, s_high = 0.0;  // where the line passes over itself
  for (double a = 0.0; a < 250.0; a += 0.5) {
    for (double b = 400.0; b < ref.line.length(); b += 0.5) {
      const ReferencePoint pa = ref.line.At(a), pb = ref.line.At(b);
      const double d = std::hypot(pa.x - pb.x, pa.y - pb.y);
      if (d < best) std::tie(best, s_low, s_high) = std::make_tuple(d, a, b);
    }
  }
  ASSERT_LT(best, 0.5);
  const ReferencePoint at = ref.line.At(s_low);
  const Eigen::Vector2d front(at.x, at.y);
  const LaneSpan& low = ref.SpanAt(s_low);
  const LaneSpan& high = ref.SpanAt(s_high);
  ASSERT_NE(low.edge_id, high.edge_id);
  const auto lane_pos = [&](const LaneSpan& sp, double s) { return (s - sp.s0) * sp.lane_length / (sp.s1 - sp.s0); };
  EXPECT_LT(PlacementError(ref, net, low.edge_id, low.lane_id, lane_pos(low, s_low), s_low, front), 0.3);
  EXPECT_NEAR(PlacementError(ref, net, low.edge_id, low.lane_id, lane_pos(low, s_low) + 2.0, s_low, front), 2.0, 0.3);
  EXPECT_TRUE(std::isinf(PlacementError(ref, net, high.edge_id, high.lane_id, lane_pos(high, s_high), s_low, front)));
  EXPECT_TRUE(std::isinf(PlacementError(ref, net, "not_an_edge", "not_an_edge_0", 3.0, s_low, front)));
}

}  // namespace
}  // namespace ft::test

namespace ft::test {
namespace {

// SUMO's front bumper of the ego is the model's to 1 cm at every step, on the curves and through the
// self-crossing of the overpass road (where, from SUMO 1.17 on, the ego is placed by lane), and through the
// junction lanes of a city grid and of a real city (acosta) with traffic around it. SUMO 1.15 gets the ego
// on its lane's centre line near a self-crossing (moveToXY would search the other level too): those
// steps are exempt there.
TEST(RealNetwork, SumoHasTheEgoWithinACentimetreOfTheModel) {
  const bool by_lane = CreateSession(Backend::kLibsumo)->PlacesByLane();
  const std::filesystem::path acosta = SourceDir() / "scenarios" / "corpus" / "acosta.yaml";
  for (const auto& file : {SourceDir() / "scenarios" / "overpass.yaml", SourceDir() / "scenarios" / "city_b.yaml", acosta}) {
    const Scenario s = Scenario::Load(file);
    auto session = CreateSession(Backend::kLibsumo);
    Episode episode(*session, s, EpisodeOptions{});
    auto c = MakeController("pure_pursuit", ControllerConfig{s.ego.vehicle, s.ego.actuator});
    EpisodeStep step = episode.Reset(3);
    long on_junction = 0, checked = 0;
    double worst = 0.0, max_offset = 0.0, formula = 0.0;
    long seen = 0, cars_checked = 0;
    const double front = s.ego.vehicle.rear_axle_to_front();
    while (!step.terminated && !step.truncated) {
      const long by_lane_before = episode.CurrentMetrics().lane_placements;
      step = episode.Step(c->Act(step.state));
      if (step.terminated || step.truncated) break;  // the ego may be gone from SUMO now
      const bool placed_by_lane = episode.CurrentMetrics().lane_placements > by_lane_before;
      const NearbyVehicle v = session->GetVehicle(episode.sumo_id());
      on_junction += !v.road.empty() && v.road[0] == ':';
      max_offset = std::max(max_offset, std::abs(step.state.front_l));
      // Right after a placement by lane SUMO's cached x, y still predate it (setLateralLanePosition does
      // not refresh them; its next step does): there its state (lane, position, lateral offset) is the
      // truth, drawn by the formula LanePointAt copies. SUMO's own cars check that copy: their x, y come
      // from their state by that formula.
      const LaneGeometry lane = session->GetLaneGeometry(v.lane);
      const Eigen::Vector2d drawn = LanePointAt(lane.shape, lane.length, v.lane_pos, v.lane_pos_lat);
      if (++seen % 10 == 0) {
        for (const NearbyVehicle& o : session->Nearby(episode.sumo_id())) {
          const NearbyVehicle b = session->GetVehicle(o.id);
          const LaneGeometry bl = session->GetLaneGeometry(b.lane);
          formula = std::max(formula, (LanePointAt(bl.shape, bl.length, b.lane_pos, b.lane_pos_lat) - Eigen::Vector2d(b.x, b.y)).norm());
          ++cars_checked;
        }
      }
      if (!by_lane && placed_by_lane) continue;
      const VehicleState& m = episode.vehicle();
      const Eigen::Vector2d model(m.x + front * std::cos(m.theta), m.y + front * std::sin(m.theta));
      worst = std::max(worst, ((placed_by_lane ? drawn : Eigen::Vector2d(v.x, v.y)) - model).norm());
      ++checked;
    }
    const Metrics m = episode.CurrentMetrics();
    session->Close();
    EXPECT_TRUE(m.completed) << file;
    EXPECT_GT(checked, 100) << file;
    if (by_lane || file.filename() != "overpass.yaml") {
      EXPECT_LT(worst, 0.01) << file;
    }
    EXPECT_LT(formula, 0.01) << file;
    if (file.filename() != "overpass.yaml") {
      EXPECT_GT(cars_checked, 10) << file;
    }
    if (file.filename() != "overpass.yaml") {
      EXPECT_GT(on_junction, 0) << file << ": the route should cross junction lanes";
    }
    EXPECT_GT(max_offset, 0.01) << file << ": the ego should be off its line somewhere (a real offset to place)";
    EXPECT_EQ(m.ego_jumps, 0) << file;
    // Where SUMO has setLateralLanePosition, SUMO's own step drives the ego by lane to the model's pose at
    // (nearly) every step: moveToXY only where no lane within reach holds the pose within 1 cm (a point
    // past one lane's end and short of the next one's start), moveTo where SUMO's step went elsewhere.
    const long placements = m.lane_drives + m.lane_placements + m.xy_placements;
    if (by_lane) {
      EXPECT_GE(static_cast<double>(m.lane_drives), 0.98 * static_cast<double>(placements)) << file << ": " << m.lane_drives
          << " drives, " << m.lane_placements << " moveTo, " << m.xy_placements << " moveToXY";
    } else {
      EXPECT_EQ(m.lane_drives + m.lane_placements, 0) << file;
    }
  }
}

}  // namespace
}  // namespace ft::test
