// `frenettrack run`: one episode of a scenario (or one simulation with several egos), a summary, and
// optionally its metrics JSON, a recording and SUMO's full log. The run is plugin/evaluation/run_scenario.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "plugin/app/commands.h"
#include "plugin/evaluation/recording.h"
#include "plugin/evaluation/run_scenario.h"
#include "plugin/isolation/isolated.h"
#include "policy/controller_factory.h"

namespace ft {
namespace {

struct RunOptions {
  RunRequest run;
  std::string json;  ///< --json: the metrics to this file
};

// "12 warnings: 9 performs emergency braking, 3 junction collision with vehicle" (the most frequent
// kinds first, at most four).
std::string WarningSummary(const std::map<std::string, long>& kinds, const std::string& where) {
  const long total = WarningTotal(kinds);
  if (total == 0) return "no warnings";
  std::vector<std::pair<long, std::string>> order;
  for (const auto& [kind, n] : kinds) order.emplace_back(-n, kind);
  std::sort(order.begin(), order.end());
  std::string text = std::to_string(total) + (total == 1 ? " warning: " : " warnings: ");
  for (size_t i = 0; i < order.size() && i < 4; ++i) {
    text += (i ? ", " : "") + std::to_string(-order[i].first) + " " + order[i].second;
  }
  if (order.size() > 4) text += ", " + std::to_string(order.size() - 4) + " other kinds";
  return text + "; " + (where.empty() ? "the full text with --sumo-log FILE or --verbose" : "the full text in " + where);
}

void PrintEgos(const RunReport& r) {
  std::printf("scenario   %s (seed %llu, %s), %zu egos in one simulation\n", r.scenario.file.c_str(),
              static_cast<unsigned long long>(r.seed), BackendName(r.session.backend), r.scenario.egos.size());
  long completed = 0, collisions = 0;
  for (const auto& [i, m] : r.egos) {
    std::printf("ego%-3d     %s, %ld steps, lateral rmse %.3f m, max %.3f m, %ld collisions, mean speed %.2f m/s (ratio %.2f)\n", i,
                m.completed ? "route completed" : "route not completed", m.steps, m.lateral_rmse_m, m.lateral_max_m,
                m.collisions + m.insertion_collisions, m.mean_speed_mps, m.speed_ratio);
    completed += m.completed;
    collisions += m.collisions + m.insertion_collisions;
  }
  const long never = r.never_finished;
  std::printf("egos       %ld of %zu completed, %ld collisions%s; %.3f s wall\n", completed, r.scenario.egos.size(),
              collisions, never > 0 ? (", " + std::to_string(never) + " still driving or never inserted at the time limit").c_str() : "",
              r.wall_s);
  std::printf("sumo       %s; %s\n", r.sumo_version.c_str(), WarningSummary(r.warnings, r.session.log_file).c_str());
}

void PrintSummary(const RunReport& r) {
  const Metrics& m = r.outcome.metrics;
  std::printf("scenario   %s (seed %llu, %s)\n", r.scenario.file.c_str(), static_cast<unsigned long long>(r.seed),
              BackendName(r.session.backend));
  std::printf("controller %s; ego target %.1f m/s, actuator lag %.2f s, delay %.2f s, %s plant\n", m.controller.c_str(),
              r.target_speed, r.actuator.lag, r.actuator.delay, m.plant.c_str());
  std::printf("ended      %s after %ld steps (%.1f s simulated), %s\n", r.outcome.reason.c_str(), m.steps, m.sim_time_s,
              m.completed ? "route completed" : "route not completed");
  std::printf("lateral    rmse %.3f m, p95 %.3f m, max %.3f m (rear axle); heading rmse %.4f rad\n",
              m.lateral_rmse_m, m.lateral_p95_m, m.lateral_max_m, m.heading_rmse_rad);
  std::printf("safety     %ld collisions, %ld off-lane steps, min time-to-collision %s\n", m.collisions,
              m.off_lane_steps, m.min_ttc_s < 1e299 ? (std::to_string(m.min_ttc_s).substr(0, 5) + " s").c_str() : "none");
  if (m.shield) {
    std::printf("shield     %ld interventions, the fallback drove %.1f%% of the steps\n", m.shield_interventions,
                100.0 * m.shield_time_share);
  }
  std::printf("comfort    steer rate rms %.3f rad/s, lateral jerk rms %.2f m/s^3\n", m.steer_rate_rms, m.lat_jerk_rms);
  std::printf("speed      mean %.2f m/s, %.0f%% of the free-flow speed (speed_ratio %.3f)\n", m.mean_speed_mps,
              100.0 * m.speed_ratio, m.speed_ratio);
  if (m.ego_wait_s > 0) {
    std::printf("waiting    stood %.1f s: %.1f s at lights, %.1f s yielding at junctions, %.1f s behind cars\n",
                m.ego_wait_s, m.ego_wait_signal_s, m.ego_wait_right_of_way_s, m.ego_wait_traffic_s);
  }
  std::printf("sumo       %s; %s\n", r.sumo_version.c_str(), WarningSummary(r.warnings, r.session.log_file).c_str());
  std::printf("time       %.3f s wall; SUMO step %.1f us, control step %.1f us\n", m.wall_time_s, m.sumo_step_us,
              m.control_step_us);
}

int CmdRun(const RunOptions& o) {
  const RunReport r = RunScenario(o.run);
  if (r.scenario.egos.size() > 1) {
    PrintEgos(r);
  } else {
    PrintSummary(r);
  }
  if (!o.json.empty()) WriteFileAtomic(o.json, r.metrics.dump(2) + "\n");
  if (!o.run.record.empty() && r.scenario.egos.size() <= 1) std::printf("recorded   %s\n", o.run.record.c_str());
  return kExitOk;
}

// libsumo ends the whole process on one of its own assertions (SUMO 1.15's MSVehicle::getBackPositionOnLane
// on some OSM imports), so the run goes in a child: such an end is then an error naming it, and what the
// child left (SUMO's copy of the net, a recording begun) is removed. Over TraCI SUMO is its own process
// already and its death an error of the run.
int CmdRunIsolated(const RunOptions& o) {
  if (RunBackend(o.run) != Backend::kLibsumo) return CmdRun(o);
  const std::string& record = o.run.record;
  std::error_code ec;
  const bool record_existed = !record.empty() && std::filesystem::exists(record, ec);
  const IsolatedOutcome iso = RunIsolated([&] { return std::to_string(CmdRun(o)); });
  if (iso.ok) return std::stoi(iso.payload);
  if (!record.empty()) RecordingWriter::DiscardIn(record, !record_existed);
  throw RuntimeFailure("run: SUMO ended the process (" + iso.Describe() + (iso.crashed() ? ", an assertion or crash inside libsumo: its message is above" : "") +
                       "); no metrics or recording written");
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one episode of a scenario (default: the bundled scenario)");
  cmd->add_option("scenario", o->run.scenario, "Scenario file (.yaml)")->check(CLI::ExistingFile);
  std::string names;
  for (const std::string& n : ControllerNames()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("--controller", o->run.controller, names + ", or one a program registered");
  cmd->add_option("--policy", o->run.policy, "Trained policy file for a learned controller");
  cmd->add_option("--backend", o->run.backend, "libsumo (in-process, the default) or traci (the default with --gui)")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd->add_option_function<long long>(
         "--seed", [o](long long v) { o->run.seed = static_cast<std::uint64_t>(v); }, "SUMO seed (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option_function<double>("--speed", [o](double v) { o->run.ego.speed = v; }, "Ego target speed, m/s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option_function<double>("--lag", [o](double v) { o->run.ego.lag = v; }, "Steering actuator lag, s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option_function<double>("--delay", [o](double v) { o->run.ego.delay = v; }, "Steering actuator delay, s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--gains", o->run.gains, "Gains file from `tune` for a classic controller")->check(CLI::ExistingFile);
  cmd->add_option("--car", o->run.car, "Car file from `identify` for lqr_dynamic/mpc_dynamic (default: the plant's car)")
      ->check(CLI::ExistingFile);
  cmd->add_option_function<std::string>(
         "--plant", [o](const std::string& v) { o->run.ego.plant = ParsePlant(v); },
         "What moves the ego: kinematic or dynamic (default: the scenario's ego.plant)")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  cmd->add_flag("--gui", o->run.gui, "Drive live in sumo-gui (over libtraci)");
  cmd->add_flag("--shield", o->run.shield,
                "The safety shield: a fallback controller drives when a command would leave the lane or close on the leader");
  cmd->add_option("--traci-server", o->run.traci_server, "Connect to a running SUMO server at HOST:PORT (traci)");
  cmd->add_option("--record", o->run.record, "Write a recording to this folder");
  cmd->add_option("--json", o->json, "Write the metrics JSON to this file");
  cmd->add_option("--sumo-log", o->run.sumo_log, "Write SUMO's warnings and errors, in full, to this file");
  cmd->add_flag("--verbose", o->run.verbose, "Also print SUMO's warnings as they come (the summary counts them by kind)");
  cmd->callback([o, &action] { action = [o] { return CmdRunIsolated(*o); }; });
}

}  // namespace ft
