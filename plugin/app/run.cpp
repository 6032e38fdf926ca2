// `frenettrack run`: one episode of a scenario (or one simulation with several egos), a summary, and
// optionally its metrics JSON, a recording and SUMO's full log.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "plugin/app/commands.h"
#include "plugin/evaluation/recording.h"
#include "plugin/evaluation/tune.h"
#include "plugin/isolation/isolated.h"
#include "plugin/scenario/bundled.h"
#include "plugin/scenario/controller_choice.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/fleet.h"
#include "plugin/scenario/metrics_json.h"
#include "plugin/scenario/scenario.h"
#include "plugin/sumo/session.h"

namespace ft {
namespace {

// `run` with no controller drives with the bundled trained policy (DDPG on the Frenet observation).
constexpr const char* kDefaultController = "ddpg";

struct RunOptions {
  std::string scenario;
  std::string controller, policy, record, json;
  std::string backend;  ///< "" = libsumo, or traci with --gui (sumo-gui is reached over TraCI)
  std::string traci_server;
  long long seed = -1;
  std::string sumo_log;  ///< SUMO's warnings and errors, in full, to this file
  EgoConditions ego;  ///< --speed, --lag, --delay, --plant: unset = the scenario's
  std::string gains;  ///< a gains file from `tune`
  bool gui = false;
  bool verbose = false;  ///< SUMO's warnings also stream to stderr
};

// What a run is made of, from the options and the scenario.
struct RunSetup {
  Scenario scenario;
  std::uint64_t seed = 0;
  std::string controller;
  EpisodeOptions episode;
  SessionOptions session;
  GainTable gains;  ///< --gains, read once for every ego
};

// --backend, else traci where a sumo-gui or a server is reached over TraCI, else libsumo.
std::string BackendOf(const RunOptions& o) {
  return !o.backend.empty() ? o.backend : (o.gui || !o.traci_server.empty()) ? "traci" : "libsumo";
}

long WarningTotal(const std::map<std::string, long>& kinds) {
  long total = 0;
  for (const auto& [kind, n] : kinds) total += n;
  return total;
}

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

// Where SUMO's log goes: --sumo-log, else the recording's sumo.log, else a temporary file.
std::string SumoLogFile(const RunOptions& o) {
  if (!o.sumo_log.empty()) {
    const auto dir = std::filesystem::path(o.sumo_log).parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
      throw InputError("--sumo-log " + o.sumo_log + ": expected a file in an existing folder, but " + dir.string() +
                       " is not one");
    }
    // SUMO would only fail once started (exit 3): a folder or an unwritable place is bad input.
    if (std::filesystem::is_directory(o.sumo_log, ec) || !std::ofstream(o.sumo_log, std::ios::app)) {
      throw InputError("--sumo-log " + o.sumo_log + ": expected a file that can be written");
    }
    return o.sumo_log;
  }
  return o.record.empty() ? "" : (std::filesystem::path(o.record) / "sumo.log").string();
}

RunSetup Setup(const RunOptions& o) {
  const std::filesystem::path path = o.scenario.empty() ? BundledFile("scenarios/default.yaml") : std::filesystem::path(o.scenario);
  RunSetup r{Scenario::Load(path), 0, "", {}, {}, o.gains.empty() ? GainTable{} : LoadGainFile(o.gains)};
  r.seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : r.scenario.seed;
  r.episode.conditions = o.ego;
  // --controller, else the scenario's `controller`, else the default.
  r.controller = !o.controller.empty() ? o.controller : !r.scenario.controller.empty() ? r.scenario.controller : kDefaultController;
  r.session.backend = ParseBackend(BackendOf(o));
  r.session.gui = o.gui;
  r.session.server = o.traci_server;
  r.session.log_file = SumoLogFile(o);
  r.session.warnings_to_terminal = o.verbose;
  return r;
}

// The controller assumes the scenario's actuator; --lag/--delay change only the plant (a mismatch).
std::unique_ptr<Controller> MakeController(const RunOptions& o, const RunSetup& r, const EgoSpec& ego) {
  return MakeControllerWithGains(r.controller, o.policy, r.scenario.policy.string(), ego.vehicle, ego.actuator, r.gains);
}

// A scenario with several egos: one SUMO, each ego drives its route once with its own controller.
int RunEgos(const RunOptions& o, const RunSetup& r) {
  if (!o.record.empty() || o.gui) {
    throw InputError(r.scenario.file.string() + ": egos: a run with several egos is headless and not recorded yet "
                     "(no --record, no --gui)");
  }
  std::vector<std::unique_ptr<Controller>> controllers;
  for (const EgoSpec& ego : r.scenario.egos) controllers.push_back(MakeController(o, r, ego));
  auto session = CreateSession(r.session);
  Fleet fleet(*session, r.scenario, 0, r.episode);
  fleet.set_reinsert(false);
  const auto wall0 = std::chrono::steady_clock::now();
  fleet.Reset(r.seed);
  std::vector<int> ego_of_result;  // finished() order -> ego index
  const double limit = r.scenario.EffectiveDuration();
  while (fleet.any_active() && fleet.time() < limit + r.scenario.step_length) {
    const std::vector<FleetObservation> obs = fleet.StepWith(controllers);
    for (size_t i = 0; i < obs.size(); ++i) {
      if (obs[i].ended) ego_of_result.push_back(static_cast<int>(i));
    }
  }
  session->Close();
  const std::map<std::string, long> warnings = session->WarningCounts();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("scenario   %s (seed %llu, %s), %zu egos in one simulation\n", r.scenario.file.c_str(),
              static_cast<unsigned long long>(r.seed), BackendName(r.session.backend), r.scenario.egos.size());
  nlohmann::json out = nlohmann::json::array();
  long completed = 0, collisions = 0;
  for (size_t k = 0; k < fleet.finished().size(); ++k) {
    Metrics m = fleet.finished()[k];
    m.controller = r.controller;
    const int i = ego_of_result[k];
    std::printf("ego%-3d     %s, %ld steps, lateral rmse %.3f m, max %.3f m, %ld collisions, mean speed %.2f m/s\n", i,
                m.completed ? "route completed" : "route not completed", m.steps, m.lateral_rmse_m, m.lateral_max_m,
                m.collisions + m.insertion_collisions, m.mean_speed_mps);
    completed += m.completed;
    collisions += m.collisions + m.insertion_collisions;
    nlohmann::json j = MetricsToJson(m);
    j["ego"] = i;
    out.push_back(j);
  }
  const long never = static_cast<long>(r.scenario.egos.size() - fleet.finished().size());
  std::printf("egos       %ld of %zu completed, %ld collisions%s; %.3f s wall\n", completed, r.scenario.egos.size(),
              collisions, never > 0 ? (", " + std::to_string(never) + " still driving or never inserted at the time limit").c_str() : "",
              wall);
  std::printf("sumo       %s; %s\n", session->SumoVersion().c_str(), WarningSummary(warnings, r.session.log_file).c_str());
  if (!o.json.empty()) WriteFileAtomic(o.json, out.dump(2) + "\n");
  return kExitOk;
}

void PrintSummary(const RunSetup& r, const RunOutcome& outcome, const Episode& episode,
                  const std::map<std::string, long>& warnings, const std::string& sumo_version) {
  const Metrics& m = outcome.metrics;
  std::printf("scenario   %s (seed %llu, %s)\n", r.scenario.file.c_str(), static_cast<unsigned long long>(r.seed),
              BackendName(r.session.backend));
  std::printf("controller %s; ego target %.1f m/s, actuator lag %.2f s, delay %.2f s, %s plant\n", m.controller.c_str(),
              episode.target_speed(), episode.plant_actuator().lag, episode.plant_actuator().delay, m.plant.c_str());
  std::printf("ended      %s after %ld steps (%.1f s simulated), %s\n", outcome.reason.c_str(), m.steps, m.sim_time_s,
              m.completed ? "route completed" : "route not completed");
  std::printf("lateral    rmse %.3f m, p95 %.3f m, max %.3f m (rear axle); heading rmse %.4f rad\n",
              m.lateral_rmse_m, m.lateral_p95_m, m.lateral_max_m, m.heading_rmse_rad);
  std::printf("safety     %ld collisions, %ld off-lane steps, min time-to-collision %s\n", m.collisions,
              m.off_lane_steps, m.min_ttc_s < 1e299 ? (std::to_string(m.min_ttc_s).substr(0, 5) + " s").c_str() : "none");
  std::printf("comfort    steer rate rms %.3f rad/s, lateral jerk rms %.2f m/s^3, mean speed %.2f m/s\n",
              m.steer_rate_rms, m.lat_jerk_rms, m.mean_speed_mps);
  std::printf("sumo       %s; %s\n", sumo_version.c_str(), WarningSummary(warnings, r.session.log_file).c_str());
  std::printf("time       %.3f s wall; SUMO step %.1f us, control step %.1f us\n", m.wall_time_s, m.sumo_step_us,
              m.control_step_us);
}

// SUMO failed mid-run: keep what was recorded up to there (marked incomplete), then report.
[[noreturn]] void KeepPartialRecording(const RuntimeFailure& e, Session& session, RecordingWriter* recorder,
                                       const RecordingInfo& info, const Episode& episode, const std::string& dir) {
  try {
    session.Close();
  } catch (const std::exception&) {
  }
  if (!recorder) throw e;
  if (recorder->steps() == 0) {
    recorder->Discard();
    throw e;
  }
  try {
    recorder->Finish(info, MetricsToJson(episode.CurrentMetrics()), episode);
  } catch (const std::exception& f) {
    throw RuntimeFailure(std::string(e.what()) + "; the recording could not be saved either: " + f.what());
  }
  throw RuntimeFailure(std::string(e.what()) + "; recording up to the failure in " + dir);
}

int CmdRun(const RunOptions& o) {
  RunSetup r = Setup(o);
  if (r.scenario.egos.size() > 1) return RunEgos(o, r);
  std::unique_ptr<Controller> controller = MakeController(o, r, r.scenario.ego);
  r.episode.gui = o.gui;
  std::unique_ptr<RecordingWriter> recorder;
  if (!o.record.empty()) {
    recorder = std::make_unique<RecordingWriter>(o.record);
    r.episode.extra_sumo_args = {"--fcd-output", recorder->fcd_partial().string(), "--precision", "6"};
  }
  // Building the route reference can still refuse the route (a U-turn, a corner that cannot be eased):
  // then the recording folder made for this run goes again.
  std::unique_ptr<Session> session;
  std::unique_ptr<Episode> episode_owner;
  try {
    session = CreateSession(r.session);
    episode_owner = std::make_unique<Episode>(*session, r.scenario, r.episode);
  } catch (...) {
    if (recorder) recorder->Discard();
    throw;
  }
  Episode& episode = *episode_owner;
  const auto info = [&](const std::string& failure) {
    EgoConditions used;
    used.speed = episode.target_speed();
    used.lag = episode.plant_actuator().lag;
    used.delay = episode.plant_actuator().delay;
    return RecordingInfo{r.scenario.file, r.seed, r.controller, used, failure};
  };
  RunOutcome outcome;
  try {
    outcome = RunEpisode(episode, *controller, r.seed, [&](const EpisodeStep& step, const ControlAction& a) {
      if (recorder) recorder->AddStep(step, episode.vehicle(), a);
    });
  } catch (const RuntimeFailure& e) {
    KeepPartialRecording(e, *session, recorder.get(), info(e.what()), episode, o.record);
  }
  session->Close();
  // SUMO's warnings are complete once it is closed: counted by kind in the summary and the JSON.
  const std::map<std::string, long> warnings = session->WarningCounts();
  nlohmann::json metrics_json = MetricsToJson(outcome.metrics);
  metrics_json["sumo_warnings"] = WarningTotal(warnings);
  metrics_json["sumo_warning_kinds"] = warnings;
  if (recorder) {
    recorder->Finish(info(""), metrics_json, episode);
    // With --sumo-log too, SUMO wrote there: the recording gets a copy.
    if (!o.sumo_log.empty()) {
      std::ifstream in(o.sumo_log, std::ios::binary);
      WriteFileAtomic(std::filesystem::path(o.record) / "sumo.log",
                      std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
    }
  }
  PrintSummary(r, outcome, episode, warnings, session->SumoVersion());
  if (!o.json.empty()) WriteFileAtomic(o.json, metrics_json.dump(2) + "\n");
  if (recorder) std::printf("recorded   %s\n", o.record.c_str());
  return kExitOk;
}

// libsumo ends the whole process on one of its own assertions (SUMO 1.15's MSVehicle::getBackPositionOnLane
// on some OSM imports), so the run goes in a child: such an end is then an error naming it, and what the
// child left (SUMO's copy of the net, a recording begun) is removed. Over TraCI SUMO is its own process
// already and its death an error of the run.
int CmdRunIsolated(const RunOptions& o) {
  if (BackendOf(o) != "libsumo") return CmdRun(o);
  std::error_code ec;
  const bool record_existed = !o.record.empty() && std::filesystem::exists(o.record, ec);
  const IsolatedOutcome iso = RunIsolated([&] { return std::to_string(CmdRun(o)); });
  if (iso.ok) return std::stoi(iso.payload);
  if (!o.record.empty()) RecordingWriter::DiscardIn(o.record, !record_existed);
  throw RuntimeFailure("run: SUMO ended the process (" + iso.Describe() + (iso.crashed() ? ", an assertion or crash inside libsumo: its message is above" : "") +
                       "); no metrics or recording written");
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one episode of a scenario (default: the bundled scenario)");
  cmd->add_option("scenario", o->scenario, "Scenario file (.yaml)")->check(CLI::ExistingFile);
  cmd->add_option("--controller", o->controller,
                  "ddpg, td3, ppo, ddpg_cartesian, ppo_cartesian, pure_pursuit, stanley, lqr, mpc, or one a program registered");
  cmd->add_option("--policy", o->policy, "Trained policy file for a learned controller");
  cmd->add_option("--backend", o->backend, "libsumo (in-process, the default) or traci (the default with --gui)")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd->add_option("--seed", o->seed, "SUMO seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
  cmd->add_option_function<double>("--speed", [o](double v) { o->ego.speed = v; }, "Ego target speed, m/s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option_function<double>("--lag", [o](double v) { o->ego.lag = v; }, "Steering actuator lag, s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option_function<double>("--delay", [o](double v) { o->ego.delay = v; }, "Steering actuator delay, s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--gains", o->gains, "Gains file from `tune` for a classic controller")->check(CLI::ExistingFile);
  cmd->add_option_function<std::string>(
         "--plant", [o](const std::string& v) { o->ego.plant = ParsePlant(v); },
         "What moves the ego: kinematic or dynamic (default: the scenario's ego.plant)")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  cmd->add_flag("--gui", o->gui, "Drive live in sumo-gui (over libtraci)");
  cmd->add_option("--traci-server", o->traci_server, "Connect to a running SUMO server at HOST:PORT (traci)");
  cmd->add_option("--record", o->record, "Write a recording to this folder");
  cmd->add_option("--json", o->json, "Write the metrics JSON to this file");
  cmd->add_option("--sumo-log", o->sumo_log, "Write SUMO's warnings and errors, in full, to this file");
  cmd->add_flag("--verbose", o->verbose, "Also print SUMO's warnings as they come (the summary counts them by kind)");
  cmd->callback([o, &action] { action = [o] { return CmdRunIsolated(*o); }; });
}

}  // namespace ft
