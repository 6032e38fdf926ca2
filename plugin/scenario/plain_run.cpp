#include "plugin/scenario/plain_run.h"
#include "common/temp_files.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

namespace ft {

std::vector<std::string> BuildSumoArgs(const Scenario& scenario, std::uint64_t seed,
                                       const std::filesystem::path& generated_routes,
                                       const std::filesystem::path& sumo_net) {
  std::vector<std::string> args{"--net-file", sumo_net.empty() ? scenario.net.string() : sumo_net.string()};
  std::string files;
  for (const auto& r : scenario.routes) files += (files.empty() ? "" : ",") + r.string();
  if (!generated_routes.empty()) files += (files.empty() ? "" : ",") + generated_routes.string();
  if (!files.empty()) args.insert(args.end(), {"--route-files", files});
  args.insert(args.end(), {"--step-length", std::to_string(scenario.step_length), "--seed", std::to_string(seed),
                           "--begin", "0", "--no-step-log", "true", "--duration-log.disable", "true",
                           // A remote-controlled ego is only reported with warn/remove (SUMO #6327).
                           "--collision.action", "warn", "--collision.check-junctions", "true",
                           "--collision.mingap-factor", "0"});
  if (scenario.lateral_resolution > 0) {
    args.insert(args.end(), {"--lateral-resolution", std::to_string(scenario.lateral_resolution)});
  }
  args.insert(args.end(), scenario.sumo_args.begin(), scenario.sumo_args.end());
  return args;
}

GeneratedTraffic::~GeneratedTraffic() {
  if (!path_.empty()) RemoveTempFile(path_);
}

void GeneratedTraffic::Write(const Scenario& scenario, const NetFile& net, std::uint64_t seed, double horizon) {
  if (!scenario.traffic) return;
  OwnTempPath("traffic", ".rou.xml", &path_, &maker_);
  TrafficSpec spec = *scenario.traffic;
  // Dense traffic would otherwise fill the ego's departure edge before it is inserted (it waits for room).
  if (!scenario.ego.route.empty()) spec.keep_clear = scenario.ego.route.front();
  vehicles_ = WriteTraffic(net, spec, seed, horizon, path_);
}

double TrafficHorizon(const Scenario& scenario, double route_length, double speed) {
  if (scenario.duration) return *scenario.duration;
  return std::min(Scenario::kMaxDuration, 3.0 * route_length / std::max(speed, 1.0) + 120.0);
}

namespace {

double SpeedFactorFor(double max_speed, double slowest_limit) {
  if (!std::isfinite(slowest_limit)) return 1.2;
  return std::max(1.2, 1.2 * max_speed / slowest_limit);
}

}  // namespace

double EgoSpeedFactor(const RouteReference& reference, const NetFile& net, double max_speed) {
  double slowest = std::numeric_limits<double>::infinity();
  for (const LaneSpan& span : reference.spans) {
    if (span.internal) continue;  // junction lanes are short and the ego slows for their curves anyway
    const NetEdge* edge = net.FindEdge(span.edge_id);
    if (edge == nullptr || span.lane_index >= static_cast<int>(edge->lanes.size())) continue;
    const double limit = edge->lanes[static_cast<size_t>(span.lane_index)].speed;
    if (limit > 0) slowest = std::min(slowest, limit);
  }
  return SpeedFactorFor(max_speed, slowest);
}

double EgoSpeedFactor(const NetFile& net, double max_speed) {
  double slowest = std::numeric_limits<double>::infinity();
  for (const NetEdge* e : net.NormalEdges()) {
    for (const NetLane& lane : e->lanes) {
      if (lane.Allows("passenger") && lane.speed > 0) slowest = std::min(slowest, lane.speed);
    }
  }
  return SpeedFactorFor(max_speed, slowest);
}

PlainRunSummary RunPlain(Session& session, const Scenario& scenario_in, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  Scenario scenario = scenario_in;
  GeneratedTraffic traffic;
  if (scenario.ego.random_route || scenario.traffic) {
    const NetFile net = NetFile::Load(scenario.net);
    scenario.ResolveRoute(net, seed);
    double length = 0.0;
    for (const auto& id : scenario.ego.route) length += net.FindEdge(id)->lanes.front().length;
    traffic.Write(scenario, net, seed,
                  scenario.ego.route.empty() ? scenario.EffectiveDuration()
                                             : TrafficHorizon(scenario, length, scenario.ego.speed));
  }
  session.SetWarningLimit(scenario.max_sumo_warnings);
  session.Load(BuildSumoArgs(scenario, seed, traffic.path()));
  PlainRunSummary summary;
  summary.sumo_version = session.SumoVersion();

  const EgoSpec& ego = scenario.ego;
  const std::vector<std::string> edges = ego.route.empty() ? session.FindRoute(ego.from, ego.to) : ego.route;
  session.AddRoute("ego_route", edges);
  VehicleTypeSpec type;
  type.id = "ego_type";
  type.length = ego.vehicle.length;
  type.width = ego.vehicle.width;
  type.speed_factor = 1.0;
  session.AddVehicleType(type);
  session.AddVehicle("ego", "ego_route", "ego_type", ego.lane, ego.depart_pos, 0.0);
  session.SetMaxSpeed("ego", std::max(ego.speed, 0.1));

  const double t0 = session.Time();
  const auto loop_start = std::chrono::steady_clock::now();
  const long max_steps = std::lround(scenario.EffectiveDuration() / scenario.step_length);
  while (summary.steps < max_steps) {
    session.Step();
    ++summary.steps;
    summary.vehicles_departed += session.DepartedThisStep();
    const int running = session.RunningVehicles();
    summary.max_running = std::max(summary.max_running, running);
    summary.mean_running += running;
    const auto arrived = session.ArrivedThisStep();
    if (std::find(arrived.begin(), arrived.end(), "ego") != arrived.end()) {
      summary.ego_arrived = true;
      summary.ego_arrival_s = session.Time() - t0;
      break;
    }
  }
  summary.loop_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  if (summary.steps > 0) summary.mean_running /= static_cast<double>(summary.steps);
  summary.sim_time_s = session.Time() - t0;
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ft
