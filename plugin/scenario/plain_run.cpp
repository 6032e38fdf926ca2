#include "plugin/scenario/plain_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ft {

std::vector<std::string> BuildSumoArgs(const Scenario& scenario, std::uint64_t seed) {
  std::vector<std::string> args{"--net-file", scenario.net.string()};
  if (!scenario.routes.empty()) {
    std::string files;
    for (const auto& r : scenario.routes) files += (files.empty() ? "" : ",") + r.string();
    args.insert(args.end(), {"--route-files", files});
  }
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

PlainRunSummary RunPlain(Session& session, const Scenario& scenario, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  session.SetWarningLimit(scenario.max_sumo_warnings);
  session.Load(BuildSumoArgs(scenario, seed));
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
    summary.max_running = std::max(summary.max_running, session.RunningVehicles());
    const auto arrived = session.ArrivedThisStep();
    if (std::find(arrived.begin(), arrived.end(), "ego") != arrived.end()) {
      summary.ego_arrived = true;
      summary.ego_arrival_s = session.Time() - t0;
      break;
    }
  }
  summary.loop_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  summary.sim_time_s = session.Time() - t0;
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ft
