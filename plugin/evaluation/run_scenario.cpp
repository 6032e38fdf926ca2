#include "plugin/evaluation/run_scenario.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "plugin/evaluation/identify.h"
#include "plugin/evaluation/recording.h"
#include "plugin/evaluation/tune.h"
#include "plugin/scenario/bundled.h"
#include "plugin/scenario/fleet.h"
#include "plugin/scenario/metrics_json.h"

namespace ft {
namespace {

// A run with no controller drives with the bundled trained policy (DDPG on the Frenet observation).
constexpr const char* kDefaultController = "ddpg";

// What a run is made of, from the request and the scenario.
struct RunSetup {
  Scenario scenario;
  std::uint64_t seed = 0;
  std::string controller;
  EpisodeOptions episode;
  SessionOptions session;
  GainTable gains;  ///< read once for every ego
  TyreParams car;   ///< what the dynamic-model controllers assume
};

// Where SUMO's log goes: --sumo-log, else the recording's sumo.log, else a temporary file.
std::string SumoLogFile(const RunRequest& o) {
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

RunSetup Setup(const RunRequest& o) {
  const std::filesystem::path path = o.scenario.empty() ? BundledFile("scenarios/default.yaml") : std::filesystem::path(o.scenario);
  RunSetup r{Scenario::Load(path), 0, "", {}, {}, o.gains.empty() ? GainTable{} : LoadGainFile(o.gains), {}};
  r.car = o.car.empty() ? PlantCar(o.ego.PlantOr(r.scenario.ego.plant)) : LoadCarFile(o.car);
  r.seed = o.seed.value_or(r.scenario.seed);
  r.episode.conditions = o.ego;
  r.episode.shield = o.shield;
  r.episode.car = r.car;
  // The request's controller, else the scenario's `controller`, else the default.
  r.controller = !o.controller.empty() ? o.controller : !r.scenario.controller.empty() ? r.scenario.controller : kDefaultController;
  r.session.backend = RunBackend(o);
  r.session.gui = o.gui;
  r.session.server = o.traci_server;
  r.session.log_file = SumoLogFile(o);
  r.session.warnings_to_terminal = o.verbose;
  return r;
}

// The controller assumes the scenario's actuator; a requested lag/delay changes only the plant (a mismatch).
std::unique_ptr<Controller> MakeController(const RunRequest& o, const RunSetup& r, const EgoSpec& ego) {
  return MakeControllerWithGains(r.controller, o.policy, r.scenario.policy.string(), ego.vehicle, ego.actuator, r.gains,
                                 r.car);
}

RunReport ReportOf(const RunSetup& r) {
  RunReport rep;
  rep.scenario = r.scenario;
  rep.seed = r.seed;
  rep.controller = r.controller;
  rep.session = r.session;
  return rep;
}

// A scenario with several egos: one SUMO, each ego drives its route once with its own controller.
RunReport RunEgos(const RunRequest& o, const RunSetup& r) {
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
  RunReport rep = ReportOf(r);
  rep.warnings = session->WarningCounts();
  rep.sumo_version = session->SumoVersion();
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  rep.metrics = nlohmann::json::array();
  for (size_t k = 0; k < fleet.finished().size(); ++k) {
    Metrics m = fleet.finished()[k];
    m.controller = r.controller;
    rep.egos.emplace_back(ego_of_result[k], m);
    nlohmann::json j = MetricsToJson(m);
    j["ego"] = ego_of_result[k];
    rep.metrics.push_back(j);
  }
  rep.never_finished = static_cast<long>(r.scenario.egos.size() - fleet.finished().size());
  return rep;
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

// The recording's header: what the run had.
RecordingInfo InfoOf(const RunSetup& r, const Episode& episode, const std::string& failure) {
  EgoConditions used;
  used.speed = episode.target_speed();
  used.lag = episode.plant_actuator().lag;
  used.delay = episode.plant_actuator().delay;
  return RecordingInfo{r.scenario.file, r.seed, r.controller, used, failure};
}

// With --sumo-log, SUMO wrote there: the recording gets a copy.
void CopySumoLog(const RunRequest& o) {
  if (o.sumo_log.empty()) return;
  std::ifstream in(o.sumo_log, std::ios::binary);
  WriteFileAtomic(std::filesystem::path(o.record) / "sumo.log",
                  std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

}  // namespace

Backend RunBackend(const RunRequest& o) {
  return ParseBackend(!o.backend.empty() ? o.backend : (o.gui || !o.traci_server.empty()) ? "traci" : "libsumo");
}

long WarningTotal(const std::map<std::string, long>& kinds) {
  long total = 0;
  for (const auto& [kind, n] : kinds) total += n;
  return total;
}

RunReport RunScenario(const RunRequest& o) {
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
  RunReport rep = ReportOf(r);
  try {
    rep.outcome = RunEpisode(episode, *controller, r.seed, [&](const EpisodeStep& step, const ControlAction& a) {
      if (recorder) recorder->AddStep(step, episode.vehicle(), a);
    });
  } catch (const RuntimeFailure& e) {
    KeepPartialRecording(e, *session, recorder.get(), InfoOf(r, episode, e.what()), episode, o.record);
  }
  session->Close();
  // SUMO's warnings are complete once it is closed: counted by kind in the summary and the JSON.
  rep.warnings = session->WarningCounts();
  rep.sumo_version = session->SumoVersion();
  rep.metrics = MetricsToJson(rep.outcome.metrics);
  rep.metrics["sumo_warnings"] = WarningTotal(rep.warnings);
  rep.metrics["sumo_warning_kinds"] = rep.warnings;
  // How the background traffic fared: SUMO's own teleports (jams, yields) and junction collisions.
  long teleports = 0, junction_collisions = 0;
  for (const auto& [kind, n] : rep.warnings) {
    if (kind.rfind("Teleporting vehicle", 0) == 0) teleports += n;
    if (kind == "junction collision with vehicle") junction_collisions += n;
  }
  rep.metrics["sumo_teleports"] = teleports;
  rep.metrics["sumo_junction_collisions"] = junction_collisions;
  rep.metrics["background_vehicles"] = episode.generated_vehicles();
  if (recorder) {
    recorder->Finish(InfoOf(r, episode, ""), rep.metrics, episode);
    CopySumoLog(o);
  }
  rep.target_speed = episode.target_speed();
  rep.actuator = episode.plant_actuator();
  return rep;
}

}  // namespace ft
