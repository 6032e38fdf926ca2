#include "plugin/app/cli.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "plugin/app/bench.h"
#include "plugin/app/version.h"
#include "plugin/scenario/plain_run.h"
#include "plugin/scenario/scenario.h"
#include "plugin/sumo/session.h"
#include "policy/common/atomic_file.h"
#include "policy/common/errors.h"

namespace ft {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitRuntime = 3;

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

[[noreturn]] void NotBuiltYet(const std::string& what) {
  throw InputError(what + " is not built yet in this version of frenettrack");
}

struct RunOptions {
  std::string scenario;
  std::string controller, policy, record, json;
  std::string backend = "libsumo";
  long long seed = -1;
  double speed = -1, lag = -1, delay = -1;
  bool gui = false;
};

int CmdRun(const RunOptions& o) {
  // Flags whose machinery has not landed are refused rather than silently ignored.
  if (!o.controller.empty()) NotBuiltYet("run --controller (the controlled ego)");
  if (!o.policy.empty()) NotBuiltYet("run --policy");
  if (o.speed >= 0 || o.lag >= 0 || o.delay >= 0) NotBuiltYet("run --speed/--lag/--delay");
  if (o.gui) NotBuiltYet("run --gui");
  if (!o.record.empty()) NotBuiltYet("run --record");
  if (!o.json.empty()) NotBuiltYet("run --json");

  const std::filesystem::path path = o.scenario.empty() ? BundledFile("scenarios/default.yaml") : std::filesystem::path(o.scenario);
  const Scenario scenario = Scenario::Load(path);
  const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : scenario.seed;
  auto session = CreateSession(ParseBackend(o.backend));
  const PlainRunSummary r = RunPlain(*session, scenario, seed);
  session->Close();

  std::printf("scenario   %s (seed %llu, %s, %s)\n", scenario.file.c_str(),
              static_cast<unsigned long long>(seed), r.sumo_version.c_str(), o.backend.c_str());
  std::printf("net        %s\n", scenario.net.c_str());
  std::printf("steps      %ld of %.3g s = %.1f s simulated\n", r.steps, scenario.step_length, r.sim_time_s);
  std::printf("vehicles   %ld departed (ego included), at most %d at once\n", r.vehicles_departed, r.max_running);
  if (r.ego_arrived) {
    std::printf("ego        driven by SUMO, reached the end of its route after %.1f s\n", r.ego_arrival_s);
  } else {
    std::printf("ego        driven by SUMO, still on its route when the duration ran out\n");
  }
  std::printf("wall time  %.3f s (%.1f us per step, %.0fx real time)\n", r.wall_time_s,
              r.steps > 0 ? 1e6 * r.wall_time_s / static_cast<double>(r.steps) : 0.0,
              r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0);
  return kExitOk;
}

std::filesystem::path ExecutableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

std::filesystem::path BundledFile(const std::string& relative) {
  std::error_code ec;
  for (const std::filesystem::path& root : {ExecutableDir() / "..", std::filesystem::path(kSourceDir)}) {
    const auto candidate = (root / relative).lexically_normal();
    if (std::filesystem::exists(candidate, ec)) {
      // Shown relative to the working directory when it is below it, as a user would type it.
      const auto rel = std::filesystem::relative(candidate, ec);
      return (!ec && !rel.empty() && rel.native().rfind("..", 0) != 0) ? rel : candidate;
    }
  }
  throw RuntimeFailure("bundled file " + relative + " not found next to the binary or in " + kSourceDir);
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
                      "ddpg, td3, ppo, ddpg_cartesian, ppo_cartesian, pure_pursuit, stanley, lqr, mpc");
  cmd_run->add_option("--policy", run.policy, "Trained policy file for a learned controller");
  cmd_run->add_option("--backend", run.backend, "libsumo (in-process, default) or traci")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd_run->add_option("--seed", run.seed, "SUMO seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
  cmd_run->add_option("--speed", run.speed, "Ego target speed, m/s")->check(CLI::NonNegativeNumber);
  cmd_run->add_option("--lag", run.lag, "Steering actuator lag, s")->check(CLI::NonNegativeNumber);
  cmd_run->add_option("--delay", run.delay, "Steering actuator delay, s")->check(CLI::NonNegativeNumber);
  cmd_run->add_flag("--gui", run.gui, "Drive live in sumo-gui");
  cmd_run->add_option("--record", run.record, "Write a recording to this folder");
  cmd_run->add_option("--json", run.json, "Write the metrics JSON to this file");
  cmd_run->callback([&] { action = [&] { return CmdRun(run); }; });

  // Registered so that --help shows the whole interface; each says so when it is not built yet.
  std::vector<std::string> files;
  std::string text, out_dir;
  long long number = 0;
  double value = 0.0;
  bool flag = false;

  CLI::App* cmd_eval = app.add_subcommand("eval", "Evaluate controllers over scenarios and seeds");
  cmd_eval->add_option("--scenarios", files, "Scenario files")->required();
  cmd_eval->add_option("--controllers", text, "Comma-separated controller names")->required();
  cmd_eval->add_option("--policy", out_dir, "Trained policy file");
  cmd_eval->add_option("--seeds", number, "Number of seeds");
  cmd_eval->add_option("--speed", value, "Ego target speed(s), m/s");
  cmd_eval->add_option("--lag", value, "Steering lag(s), s");
  cmd_eval->add_option("--delay", value, "Steering delay(s), s");
  cmd_eval->add_option("--json", out_dir, "Write all metrics to this JSON file");
  cmd_eval->add_option("--plots", out_dir, "Write PNG figures to this folder");
  cmd_eval->callback([] { NotBuiltYet("`frenettrack eval`"); });

  CLI::App* cmd_train = app.add_subcommand("train", "Train a learned controller over road networks");
  cmd_train->add_option("config", text, "Training config (.yaml)")->required();
  cmd_train->add_option("--out", out_dir, "Output folder")->required();
  cmd_train->add_flag("--resume", flag, "Continue from the last checkpoint in --out");
  cmd_train->callback([] { NotBuiltYet("`frenettrack train`"); });

  CLI::App* cmd_replay = app.add_subcommand("replay", "Replay a recording, optionally in sumo-gui");
  cmd_replay->add_option("dir", text, "Recording folder")->required();
  cmd_replay->add_flag("--gui", flag, "Show in sumo-gui");
  cmd_replay->add_option("--screenshots", out_dir, "Write screenshots to this folder");
  cmd_replay->add_option("--screenshot-every", number, "Steps between screenshots");
  cmd_replay->callback([] { NotBuiltYet("`frenettrack replay`"); });

  CLI::App* cmd_test = app.add_subcommand("test", "Run scenario files with pass/fail criteria");
  cmd_test->add_option("paths", files, "Scenario files or folders")->required();
  cmd_test->add_option("--junit", out_dir, "Write JUnit XML to this file");
  cmd_test->add_option("--jobs", number, "Scenarios run in parallel");
  cmd_test->callback([] { NotBuiltYet("`frenettrack test`"); });

  CLI::App* cmd_frenet = app.add_subcommand("frenet", "Convert CSV points between Cartesian and Frenet frames");
  cmd_frenet->add_option("--scenario", text, "Scenario whose ego route gives the reference")->required();
  cmd_frenet->add_option("--input", out_dir, "Input CSV: x,y[,heading,v,a] (or s,l[,...] with --inverse)")
      ->required();
  cmd_frenet->add_option("--output", out_dir, "Output CSV")->required();
  cmd_frenet->add_flag("--inverse", flag, "Frenet to Cartesian");
  cmd_frenet->callback([] { NotBuiltYet("`frenettrack frenet`"); });

  std::string bench_kind, bench_json;
  std::vector<std::string> bench_args;
  BenchFrenetOptions bench_frenet;
  CLI::App* cmd_bench = app.add_subcommand("bench", "Benchmarks: frenet, track, cosim, ddpg");
  cmd_bench->add_option("kind", bench_kind, "frenet, track, cosim or ddpg")->required()
      ->check(CLI::IsMember({"frenet", "track", "cosim", "ddpg"}));
  cmd_bench->add_option("args", bench_args, "Arguments of the benchmark (e.g. the scenario for cosim)");
  cmd_bench->add_option("--json", bench_json, "Write the results to this JSON file");
  cmd_bench->add_option("--length", bench_frenet.length, "frenet: reference length, m")
      ->check(CLI::Range(100.0, 1e6));
  cmd_bench->add_option("--queries", bench_frenet.queries, "frenet: warm queries per repetition")
      ->check(CLI::Range(1000L, 1000000000L));
  cmd_bench->callback([&] {
    action = [&] {
      nlohmann::json result;
      if (bench_kind == "frenet") {
        if (!bench_args.empty()) throw InputError("bench frenet: takes no positional arguments");
        result = BenchFrenet(bench_frenet);
      } else {
        NotBuiltYet("`frenettrack bench " + bench_kind + "`");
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
