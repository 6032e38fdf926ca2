#include "plugin/app/cli.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <chrono>
#include <fstream>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "plugin/app/bench.h"
#include "plugin/app/controller_choice.h"
#include "plugin/app/frenet_csv.h"
#include "plugin/app/make_scenario.h"
#include "plugin/app/recording.h"
#include "plugin/app/replay.h"
#include "plugin/app/train.h"
#include "plugin/app/eval.h"
#include "plugin/app/test_runner.h"
#include "plugin/app/version.h"
#include "plugin/app/metrics_json.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/fleet.h"
#include "plugin/scenario/scenario.h"
#include "plugin/sumo/session.h"
#include "policy/common/atomic_file.h"
#include "policy/common/errors.h"
#include "policy/controller_factory.h"
#include "policy/controller_registry.h"
#include "policy/learning/learned_controller.h"

namespace ft {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitRuntime = 3;
// `run` with no controller drives with the bundled trained policy (DDPG on the Frenet observation).
constexpr const char* kDefaultController = "ddpg";

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

struct RunOptions {
  std::string scenario;
  std::string controller, policy, record, json;
  std::string backend;  ///< "" = libsumo, or traci with --gui (sumo-gui is reached over TraCI)
  std::string traci_server;
  long long seed = -1;
  std::string sumo_log;  ///< SUMO's warnings and errors, in full, to this file
  double speed = -1, lag = -1, delay = -1;
  bool gui = false;
  bool verbose = false;  ///< SUMO's warnings also stream to stderr
};

// "12 warnings: 9 performs emergency braking, 3 junction collision with vehicle" (the most frequent
// kinds first, at most four).
std::string WarningSummary(const std::map<std::string, long>& kinds, const std::string& where) {
  long total = 0;
  for (const auto& [kind, n] : kinds) total += n;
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
    return o.sumo_log;
  }
  return o.record.empty() ? "" : (std::filesystem::path(o.record) / "sumo.log").string();
}

// A scenario with several egos: one SUMO, each ego drives its route once with its own controller.
int RunEgos(const Scenario& scenario, std::uint64_t seed, const EpisodeOptions& eo, const SessionOptions& so,
            const std::string& controller_name,
            const std::function<std::unique_ptr<Controller>(const EgoSpec&)>& make_controller, const std::string& json) {
  std::vector<std::unique_ptr<Controller>> controllers;
  for (const EgoSpec& ego : scenario.egos) controllers.push_back(make_controller(ego));
  auto session = CreateSession(so);
  Fleet fleet(*session, scenario, 0, eo);
  fleet.set_reinsert(false);
  const auto wall0 = std::chrono::steady_clock::now();
  fleet.Reset(seed);
  std::vector<int> ego_of_result;  // finished() order -> ego index
  const double limit = scenario.EffectiveDuration();
  while (fleet.any_active() && fleet.time() < limit + scenario.step_length) {
    const std::vector<FleetObservation> obs = fleet.StepWith(controllers);
    for (size_t i = 0; i < obs.size(); ++i) {
      if (obs[i].ended) ego_of_result.push_back(static_cast<int>(i));
    }
  }
  session->Close();
  const std::map<std::string, long> warnings = session->WarningCounts();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("scenario   %s (seed %llu, %s), %zu egos in one simulation\n", scenario.file.c_str(),
              static_cast<unsigned long long>(seed), BackendName(so.backend), scenario.egos.size());
  nlohmann::json out = nlohmann::json::array();
  long completed = 0, collisions = 0;
  for (size_t k = 0; k < fleet.finished().size(); ++k) {
    Metrics m = fleet.finished()[k];
    m.controller = controller_name;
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
  const long never = static_cast<long>(scenario.egos.size() - fleet.finished().size());
  std::printf("egos       %ld of %zu completed, %ld collisions%s; %.3f s wall\n", completed, scenario.egos.size(),
              collisions, never > 0 ? (", " + std::to_string(never) + " still driving or never inserted at the time limit").c_str() : "",
              wall);
  std::printf("sumo       %s\n", WarningSummary(warnings, so.log_file).c_str());
  if (!json.empty()) WriteFileAtomic(json, out.dump(2) + "\n");
  return kExitOk;
}

int CmdRun(const RunOptions& o) {

  const std::filesystem::path path = o.scenario.empty() ? BundledFile("scenarios/default.yaml") : std::filesystem::path(o.scenario);
  const Scenario scenario = Scenario::Load(path);
  const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : scenario.seed;
  EpisodeOptions eo;
  if (o.speed >= 0) eo.speed = o.speed;
  if (o.lag >= 0) eo.lag = o.lag;
  if (o.delay >= 0) eo.delay = o.delay;
  // --controller, else the scenario's `controller`, else the default.
  const std::string controller_name = !o.controller.empty()         ? o.controller
                                      : !scenario.controller.empty() ? scenario.controller
                                                                     : kDefaultController;
  SessionOptions so;
  const std::string backend = !o.backend.empty() ? o.backend : (o.gui || !o.traci_server.empty()) ? "traci" : "libsumo";
  so.backend = ParseBackend(backend);
  so.gui = o.gui;
  so.server = o.traci_server;
  so.log_file = SumoLogFile(o);
  so.warnings_to_terminal = o.verbose;
  // The controller assumes the scenario's actuator; --lag/--delay change only the plant (a mismatch).
  const auto make_controller = [&](const EgoSpec& ego) {
    return MakeNamedController(controller_name, o.policy, scenario.policy.string(), ego.vehicle, ego.actuator);
  };
  if (scenario.egos.size() > 1) {
    if (!o.record.empty() || o.gui) {
      throw InputError(scenario.file.string() + ": egos: a run with several egos is headless and not recorded yet "
                       "(no --record, no --gui)");
    }
    return RunEgos(scenario, seed, eo, so, controller_name, make_controller, o.json);
  }
  std::unique_ptr<Controller> controller = make_controller(scenario.ego);
  eo.gui = o.gui;
  std::unique_ptr<RecordingWriter> recorder;
  if (!o.record.empty()) {
    recorder = std::make_unique<RecordingWriter>(o.record);
    eo.extra_sumo_args = {"--fcd-output", recorder->fcd_partial().string(), "--precision", "6"};
  }
  // Building the route reference can still refuse the route (a U-turn, a corner that cannot be eased):
  // then the recording folder made for this run goes again.
  std::unique_ptr<Session> session;
  std::unique_ptr<Episode> episode_owner;
  try {
    session = CreateSession(so);
    episode_owner = std::make_unique<Episode>(*session, scenario, eo);
  } catch (...) {
    if (recorder) recorder->Discard();
    throw;
  }
  Episode& episode = *episode_owner;
  const auto info = [&](const std::string& failure) {
    return RecordingInfo{scenario.file, seed, controller_name, episode.target_speed(), episode.plant_actuator().lag,
                         episode.plant_actuator().delay, failure};
  };
  RunOutcome r;
  try {
    r = RunEpisode(episode, *controller, seed, [&](const EpisodeStep& step, const ControlAction& a) {
      if (recorder) recorder->AddStep(step, episode.vehicle(), a);
    });
  } catch (const RuntimeFailure& e) {
    // SUMO failed mid-run: keep what was recorded up to there (marked incomplete), then report.
    try {
      session->Close();
    } catch (const std::exception&) {
    }
    if (!recorder) throw;
    if (recorder->steps() == 0) {
      recorder->Discard();
      throw;
    }
    try {
      recorder->Finish(info(e.what()), MetricsToJson(episode.CurrentMetrics()), episode);
    } catch (const std::exception& f) {
      throw RuntimeFailure(std::string(e.what()) + "; the recording could not be saved either: " + f.what());
    }
    throw RuntimeFailure(std::string(e.what()) + "; recording up to the failure in " + o.record);
  }
  session->Close();
  // SUMO's warnings are complete once it is closed: counted by kind in the summary and the JSON.
  const std::map<std::string, long> warnings = session->WarningCounts();
  nlohmann::json metrics_json = MetricsToJson(r.metrics);
  long warning_total = 0;
  for (const auto& [kind, n] : warnings) warning_total += n;
  metrics_json["sumo_warnings"] = warning_total;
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

  const Metrics& m = r.metrics;
  std::printf("scenario   %s (seed %llu, %s)\n", scenario.file.c_str(), static_cast<unsigned long long>(seed),
              backend.c_str());
  std::printf("controller %s; ego target %.1f m/s, actuator lag %.2f s, delay %.2f s\n", m.controller.c_str(),
              episode.target_speed(), episode.plant_actuator().lag, episode.plant_actuator().delay);
  std::printf("ended      %s after %ld steps (%.1f s simulated), %s\n", r.reason.c_str(), m.steps, m.sim_time_s,
              m.completed ? "route completed" : "route not completed");
  std::printf("lateral    rmse %.3f m, p95 %.3f m, max %.3f m (rear axle); heading rmse %.4f rad\n",
              m.lateral_rmse_m, m.lateral_p95_m, m.lateral_max_m, m.heading_rmse_rad);
  std::printf("safety     %ld collisions, %ld off-lane steps, min time-to-collision %s\n", m.collisions,
              m.off_lane_steps, m.min_ttc_s < 1e299 ? (std::to_string(m.min_ttc_s).substr(0, 5) + " s").c_str() : "none");
  std::printf("comfort    steer rate rms %.3f rad/s, lateral jerk rms %.2f m/s^3, mean speed %.2f m/s\n",
              m.steer_rate_rms, m.lat_jerk_rms, m.mean_speed_mps);
  std::printf("sumo       %s\n", WarningSummary(warnings, so.log_file).c_str());
  std::printf("time       %.3f s wall; SUMO step %.1f us, control step %.1f us\n", m.wall_time_s, m.sumo_step_us,
              m.control_step_us);
  if (!o.json.empty()) WriteFileAtomic(o.json, metrics_json.dump(2) + "\n");
  if (recorder) std::printf("recorded   %s\n", o.record.c_str());
  return kExitOk;
}

}  // namespace

std::filesystem::path ExecutableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

namespace {

// Where bundled data is looked for: an installed binary's share/frenettrack, then the source tree the
// binary sits in (build/ inside the repository), then the one it was built from.
std::optional<std::filesystem::path> FindBundled(const std::string& relative) {
  std::error_code ec;
  const std::filesystem::path exe = ExecutableDir();
  for (const std::filesystem::path& root : {exe / ".." / "share" / "frenettrack", exe / "..", std::filesystem::path(kSourceDir)}) {
    const auto candidate = (root / relative).lexically_normal();
    if (std::filesystem::exists(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

// Shown relative to the working directory when it is below it, as a user would type it.
std::filesystem::path Shown(const std::filesystem::path& found) {
  std::error_code ec;
  const auto rel = std::filesystem::relative(found, ec);
  return (!ec && !rel.empty() && rel.native().rfind("..", 0) != 0) ? rel : found;
}

}  // namespace

std::filesystem::path BundledFile(const std::string& relative) {
  const auto found = FindBundled(relative);
  if (!found) {
    throw RuntimeFailure("bundled file " + relative + " not found in share/frenettrack or next to the binary, or in " +
                         kSourceDir);
  }
  return Shown(*found);
}

std::string BundledPolicy(const std::string& controller) {
  const ControllerInfo* info = ControllerRegistry::Global().Find(controller);
  const auto found = info && !info->bundled_policy.empty() ? FindBundled(info->bundled_policy) : std::nullopt;
  return found ? Shown(*found).string() : "";
}

int RunCli(int argc, char** argv) {
  // libtraci writes to a socket whose peer may die: report that as an error, do not die of SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  setenv("SUMO_HOME", kSumoHome, /*overwrite=*/0);

  CLI::App app{"FrenetTrack: learned and classic path-tracking controllers for an ego vehicle in SUMO,\n"
               "on Frenet references built from the lanes along its route.",
               "frenettrack"};
  app.set_version_flag("--version", VersionText());
  app.require_subcommand(1);
  app.fallthrough(false);

  std::function<int()> action;  // set by the chosen subcommand, run after parsing
  RunOptions run;
  CLI::App* cmd_run = app.add_subcommand("run", "Run one episode of a scenario (default: the bundled scenario)");
  cmd_run->add_option("scenario", run.scenario, "Scenario file (.yaml)")->check(CLI::ExistingFile);
  cmd_run->add_option("--controller", run.controller,
                      "ddpg, td3, ppo, ddpg_cartesian, ppo_cartesian, pure_pursuit, stanley, lqr, mpc, or one a program registered");
  cmd_run->add_option("--policy", run.policy, "Trained policy file for a learned controller");
  cmd_run->add_option("--backend", run.backend, "libsumo (in-process, the default) or traci (the default with --gui)")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd_run->add_option("--seed", run.seed, "SUMO seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
  cmd_run->add_option("--speed", run.speed, "Ego target speed, m/s")->check(CLI::NonNegativeNumber);
  cmd_run->add_option("--lag", run.lag, "Steering actuator lag, s")->check(CLI::NonNegativeNumber);
  cmd_run->add_option("--delay", run.delay, "Steering actuator delay, s")->check(CLI::NonNegativeNumber);
  cmd_run->add_flag("--gui", run.gui, "Drive live in sumo-gui (with --backend traci)");
  cmd_run->add_option("--traci-server", run.traci_server, "Connect to a running SUMO server at HOST:PORT (traci)");
  cmd_run->add_option("--record", run.record, "Write a recording to this folder");
  cmd_run->add_option("--json", run.json, "Write the metrics JSON to this file");
  cmd_run->add_option("--sumo-log", run.sumo_log, "Write SUMO's warnings and errors, in full, to this file");
  cmd_run->add_flag("--verbose", run.verbose, "Also print SUMO's warnings as they come (the summary counts them by kind)");
  cmd_run->callback([&] { action = [&] { return CmdRun(run); }; });

  EvalOptions ev;
  CLI::App* cmd_eval = app.add_subcommand("eval", "Evaluate controllers over scenarios and seeds");
  cmd_eval->add_option("--scenarios", ev.scenarios, "Scenario files")->required()->check(CLI::ExistingFile);
  cmd_eval->add_option("--controllers", ev.controllers, "Comma-separated controller names")->required()->delimiter(',');
  cmd_eval->add_option("--policy", ev.policies, "Policy file for the learned controllers, or name=FILE,...")
      ->delimiter(',');
  cmd_eval->add_option("--seeds", ev.seeds, "Seeds 1..N per condition (default 5)")->check(CLI::Range(1, 1000));
  cmd_eval->add_option("--speed", ev.speeds, "Ego target speeds, m/s (comma-separated)")->delimiter(',')
      ->check(CLI::Range(0.5, 70.0));
  cmd_eval->add_option("--lag", ev.lags, "Steering lags, s")->delimiter(',')->check(CLI::Range(0.0, 5.0));
  cmd_eval->add_option("--delay", ev.delays, "Steering delays, s")->delimiter(',')->check(CLI::Range(0.0, 5.0));
  cmd_eval->add_option("--json", ev.json, "Write all metrics to this JSON file");
  cmd_eval->add_option("--plots", ev.plots, "Write PNG figures to this folder (gnuplot)");
  cmd_eval->callback([&] { action = [&] { return RunEval(ev); }; });

  TrainOptions train;
  CLI::App* cmd_train = app.add_subcommand("train", "Train a learned controller over road networks");
  cmd_train->add_option("config", train.config, "Training config (.yaml)")->required();
  cmd_train->add_option("--out", train.out, "Output folder")->required();
  cmd_train->add_flag("--resume", train.resume, "Continue from the last checkpoint in --out");
  cmd_train->callback([&] { action = [&] { return RunTrain(train); }; });

  ReplayOptions replay;
  CLI::App* cmd_replay = app.add_subcommand("replay", "Replay a recording, optionally in sumo-gui");
  cmd_replay->add_option("dir", replay.dir, "Recording folder (from run --record)")->required();
  cmd_replay->add_flag("--gui", replay.gui, "Show in sumo-gui");
  cmd_replay->add_option("--screenshots", replay.screenshots, "Write screenshots to this folder (with --gui)");
  cmd_replay->add_option("--screenshot-every", replay.screenshot_every, "Steps between screenshots")
      ->check(CLI::Range(1, 1000000));
  cmd_replay->callback([&] { action = [&] { return RunReplay(replay); }; });

  TestOptions test_options;
  CLI::App* cmd_test = app.add_subcommand("test", "Run scenario files with pass/fail criteria");
  cmd_test->add_option("paths", test_options.paths, "Scenario files or folders")->required();
  cmd_test->add_option("--junit", test_options.junit, "Write JUnit XML to this file");
  cmd_test->add_option("--jobs", test_options.jobs, "Scenarios run in parallel")->check(CLI::Range(1, 256));
  cmd_test->callback([&] { action = [&] { return RunScenarioTests(test_options); }; });

  MakeScenarioOptions make;
  CLI::App* cmd_scenario = app.add_subcommand("scenario", "Write a ready scenario for a bare net (random route, generated traffic)");
  cmd_scenario->add_option("net", make.net, "The net (.net.xml)")->required()->check(CLI::ExistingFile);
  cmd_scenario->add_option("--out", make.out, "Scenario file to write (.yaml)")->required();
  cmd_scenario->add_option("--seed", make.seed, "Seed for the route (and the scenario's seed)")->check(CLI::NonNegativeNumber);
  cmd_scenario->add_option("--min-length", make.min_length, "Shortest ego route, m (default 1000)")
      ->check(CLI::Range(1.0, 1e6));
  cmd_scenario->add_flag("--prefer-curved", make.prefer_curved, "Prefer roads that turn");
  cmd_scenario->add_option("--density", make.density, "Background vehicles per lane-km (default 3)")
      ->check(CLI::Range(0.0, 200.0));
  cmd_scenario->add_option("--speed", make.speed, "Ego target speed, m/s (default 10)")->check(CLI::Range(0.0, 70.0));
  cmd_scenario->callback([&] {
    action = [&] {
      std::printf("%s\n", MakeScenario(make).c_str());
      return kExitOk;
    };
  });

  std::string frenet_scenario, frenet_in, frenet_out;
  bool frenet_inverse = false;
  CLI::App* cmd_frenet = app.add_subcommand("frenet", "Convert CSV points between Cartesian and Frenet frames");
  cmd_frenet->add_option("--scenario", frenet_scenario, "Scenario whose ego route gives the reference")->required();
  cmd_frenet->add_option("--input", frenet_in, "Input CSV: x,y[,heading,v,a] (or s,l[,l_prime] with --inverse)")
      ->required();
  cmd_frenet->add_option("--output", frenet_out, "Output CSV: s,l,s_dot,l_dot,l_prime,dtheta,kappa_r (or x,y,heading)")
      ->required();
  cmd_frenet->add_flag("--inverse", frenet_inverse, "Frenet to Cartesian");
  cmd_frenet->callback([&] {
    action = [&] {
      const long rows = ConvertFrenetCsv(frenet_scenario, frenet_in, frenet_out, frenet_inverse);
      std::printf("frenet: %ld rows written to %s\n", rows, frenet_out.c_str());
      return kExitOk;
    };
  });

  std::string bench_kind, bench_json;
  std::vector<std::string> bench_args;
  BenchFrenetOptions bench_frenet;
  CLI::App* cmd_bench = app.add_subcommand("bench", "Benchmarks: frenet, track, cosim, ddpg, soak");
  cmd_bench->add_option("kind", bench_kind, "frenet, track, cosim, ddpg or soak")->required()
      ->check(CLI::IsMember({"frenet", "track", "cosim", "ddpg", "soak"}));
  cmd_bench->add_option("args", bench_args, "Arguments of the benchmark (e.g. the scenario for cosim)");
  cmd_bench->add_option("--json", bench_json, "Write the results to this JSON file");
  cmd_bench->add_option("--length", bench_frenet.length, "frenet: reference length, m")
      ->check(CLI::Range(100.0, 1e6));
  cmd_bench->add_option("--queries", bench_frenet.queries, "frenet: warm queries per repetition")
      ->check(CLI::Range(1000L, 1000000000L));
  BenchTrackOptions bench_track;
  cmd_bench->add_option("--controllers", bench_track.controllers, "track: controllers (comma-separated)")
      ->delimiter(',');
  cmd_bench->add_option("--speed", bench_track.speeds, "track: target speeds, m/s (comma-separated)")
      ->delimiter(',')->check(CLI::Range(0.5, 60.0));
  cmd_bench->add_option("--lag", bench_track.lags, "track: plant steering lags, s")->delimiter(',')
      ->check(CLI::Range(0.0, 5.0));
  cmd_bench->add_option("--delay", bench_track.delays, "track: plant steering delays, s")->delimiter(',')
      ->check(CLI::Range(0.0, 5.0));
  cmd_bench->add_option("--model-lag", bench_track.model_lag, "track: lag the controllers assume (default: plant)")
      ->check(CLI::Range(0.0, 5.0));
  cmd_bench->add_option("--model-delay", bench_track.model_delay, "track: delay the controllers assume")
      ->check(CLI::Range(0.0, 5.0));
  cmd_bench->add_option("--path", bench_track.path, "track: clothoid_road, tight_course or hairpin")
      ->check(CLI::IsMember({"clothoid_road", "tight_course", "hairpin"}));
  cmd_bench->add_option("--vehicle-model", bench_track.vehicle_model, "track: kinematic or dynamic")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  cmd_bench->add_option("--dt", bench_track.dt, "track: control period, s")->check(CLI::Range(0.005, 0.5));
  cmd_bench->add_option("--gains", bench_track.gains, "track: gain overrides, controller.gain=value,...")
      ->delimiter(',');
  cmd_bench->add_flag("--tune", bench_track.tune, "track: search the classic controllers' gains and print them");
  std::string bench_python;
  BenchDdpgOptions bench_ddpg;
  cmd_bench->add_option("--hidden", bench_ddpg.hidden, "ddpg: hidden layer widths (comma-separated)")
      ->delimiter(',')->check(CLI::Range(1, 4096));
  cmd_bench->add_option("--batch", bench_ddpg.batch, "ddpg: batch size")->check(CLI::Range(1, 65536));
  cmd_bench->add_option("--obs", bench_ddpg.obs, "ddpg: observation size")->check(CLI::Range(1, 4096));
  cmd_bench->add_option("--act", bench_ddpg.act, "ddpg: action size")->check(CLI::Range(1, 64));
  cmd_bench->add_option("--torch", bench_ddpg.torch, "ddpg: also time the PyTorch script with this python3");
  cmd_bench->add_option("--python", bench_python,
                        "cosim: also time the peers' Python loop with this interpreter (e.g. /usr/bin/python3)");
  std::vector<long> bench_traffic;
  cmd_bench->add_option("--traffic", bench_traffic,
                        "cosim: background vehicles per row, comma-separated (e.g. 0,100,1000,5000), replacing the scenario's")
      ->delimiter(',')->check(CLI::Range(0L, 100000L));
  std::vector<int> bench_egos;
  cmd_bench->add_option("--egos", bench_egos, "cosim: egos sharing one SUMO per row, comma-separated (e.g. 1,16); soak: egos in one SUMO, each re-inserted --episodes times")
      ->delimiter(',')->check(CLI::Range(1, 256));
  BenchSoakOptions bench_soak;
  cmd_bench->add_option("--episodes", bench_soak.episodes, "soak: episode resets (default 1000)")
      ->check(CLI::Range(200, 1000000));
  cmd_bench->add_option("--backend", bench_soak.backend, "soak: libsumo or traci")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd_bench->add_option("--max-growth-mb", bench_soak.max_growth_mb,
                        "soak: exit 1 when RSS grows more than this after the first 100 episodes")
      ->check(CLI::NonNegativeNumber);
  cmd_bench->callback([&] {
    // Each benchmark takes only its own options (one option set is shared by all of them).
    static const std::map<std::string, std::vector<std::string>> own{
        {"frenet", {"--length", "--queries"}},
        {"track", {"--controllers", "--speed", "--lag", "--delay", "--model-lag", "--model-delay", "--path",
                   "--vehicle-model", "--dt", "--gains", "--tune"}},
        {"cosim", {"--controllers", "--python", "--traffic", "--egos"}},
        {"ddpg", {"--hidden", "--batch", "--obs", "--act", "--torch"}},
        {"soak", {"--episodes", "--backend", "--egos", "--max-growth-mb"}}};
    const auto& mine = own.at(bench_kind);
    for (const CLI::Option* opt : cmd_bench->get_options()) {
      const std::string name = opt->get_name();
      if (opt->count() == 0 || name.rfind("--", 0) != 0 || name == "--json" || name == "--help") continue;
      if (std::find(mine.begin(), mine.end(), name) == mine.end()) {
        std::string owners;
        for (const auto& [kind, names] : own) {
          if (std::find(names.begin(), names.end(), name) != names.end()) owners += (owners.empty() ? "" : ", ") + kind;
        }
        throw InputError("bench " + bench_kind + ": " + name + " is not an option of bench " + bench_kind +
                         " (it is one of bench " + owners + ")");
      }
    }
    action = [&] {
      nlohmann::json result;
      if (bench_kind == "frenet") {
        if (!bench_args.empty()) throw InputError("bench frenet: takes no positional arguments");
        result = BenchFrenet(bench_frenet);
      } else if (bench_kind == "cosim") {
        BenchCosimOptions co;
        if (bench_args.size() > 1) throw InputError("bench cosim: expected one scenario file");
        co.scenario = bench_args.empty() ? BundledFile("scenarios/default.yaml").string() : bench_args[0];
        if (bench_track.controllers.size() == 1) co.controller = bench_track.controllers[0];
        co.python = bench_python;
        co.traffic = bench_traffic;
        co.egos = bench_egos;
        if (!co.traffic.empty() && !co.egos.empty()) throw InputError("bench cosim: --traffic and --egos do not go together");
        if (!co.traffic.empty() && !co.python.empty()) throw InputError("bench cosim: --traffic and --python do not go together");
        result = BenchCosim(co);
      } else if (bench_kind == "ddpg") {
        if (!bench_args.empty()) throw InputError("bench ddpg: takes no positional arguments");
        result = BenchDdpg(bench_ddpg);
      } else if (bench_kind == "soak") {
        if (bench_args.size() > 1) throw InputError("bench soak: expected one scenario file");
        bench_soak.scenario = bench_args.empty() ? BundledFile("scenarios/default.yaml").string() : bench_args[0];
        if (bench_egos.size() > 1) throw InputError("bench soak: --egos: expected one number of egos");
        bench_soak.egos = bench_egos.empty() ? 0 : bench_egos.front();
        bool within = true;
        result = BenchSoak(bench_soak, &within);
        if (!bench_json.empty()) WriteFileAtomic(bench_json, result.dump(2) + "\n");
        return within ? kExitOk : 1;  // like a failed criterion
      } else if (bench_kind == "track") {
        if (!bench_args.empty()) throw InputError("bench track: takes no positional arguments");
        result = BenchTrack(bench_track);
      } else {
        throw InputError("bench: unknown kind '" + bench_kind + "'");
      }
      if (!bench_json.empty()) WriteFileAtomic(bench_json, result.dump(2) + "\n");
      return kExitOk;
    };
  });

  try {
    // CLI11 reports a missing subcommand before an unknown leading flag; name the flag instead.
    if (argc > 1 && argv[1][0] == '-' && app.get_option_no_throw(argv[1]) == nullptr) {
      throw CLI::ExtrasError({argv[1]});
    }
    app.parse(argc, argv);
    return action ? action() : kExitOk;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string where = "frenettrack";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    std::cerr << where << ": error: " << OneLine(e.what()) << " (see `" << where << " --help`)" << std::endl;
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "frenettrack: error: " << OneLine(e.what()) << std::endl;
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "frenettrack: failure: " << OneLine(e.what()) << std::endl;
    return kExitRuntime;
  }
}

}  // namespace ft
