// `frenettrack bench KIND`: the benchmarks (frenet, track, cosim, ddpg, soak), each with its own options.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <map>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "plugin/app/bench.h"
#include "plugin/app/commands.h"
#include "plugin/scenario/bundled.h"

namespace ft {
namespace {

struct BenchArgs {
  std::string kind, json;
  std::vector<std::string> args;  ///< positional: the scenario of cosim and soak
  BenchFrenetOptions frenet;
  BenchTrackOptions track;  ///< also cosim's --controllers
  BenchDdpgOptions ddpg;
  BenchSoakOptions soak;
  BenchTrainOptions train;
  std::string python;
  bool sb3 = false;
  std::vector<long> traffic;
  std::vector<int> egos;
};

// One option set is shared by all benchmarks; each takes only its own.
void CheckOwnOptions(const CLI::App& cmd, const std::string& kind) {
  static const std::map<std::string, std::vector<std::string>> own{
      {"frenet", {"--length", "--queries"}},
      {"track", {"--controllers", "--speed", "--lag", "--delay", "--model-lag", "--model-delay", "--path",
                 "--vehicle-model", "--dt", "--gains", "--tune"}},
      {"cosim", {"--controllers", "--python", "--traffic", "--egos"}},
      {"ddpg", {"--hidden", "--batch", "--obs", "--act", "--torch"}},
      {"soak", {"--episodes", "--backend", "--egos", "--max-growth-mb"}},
      {"train", {"--egos", "--steps", "--speed", "--train-every", "--overlap", "--torch", "--sb3", "--python", "--seeds"}}};
  const auto& mine = own.at(kind);
  for (const CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name();
    if (opt->count() == 0 || name.rfind("--", 0) != 0 || name == "--json" || name == "--help") continue;
    if (std::find(mine.begin(), mine.end(), name) == mine.end()) {
      std::string owners;
      for (const auto& [other, names] : own) {
        if (std::find(names.begin(), names.end(), name) != names.end()) owners += (owners.empty() ? "" : ", ") + other;
      }
      throw InputError("bench " + kind + ": " + name + " is not an option of bench " + kind +
                       " (it is one of bench " + owners + ")");
    }
  }
}

int RunBench(BenchArgs* a) {
  nlohmann::json result;
  if (a->kind == "frenet") {
    if (!a->args.empty()) throw InputError("bench frenet: takes no positional arguments");
    result = BenchFrenet(a->frenet);
  } else if (a->kind == "cosim") {
    BenchCosimOptions co;
    if (a->args.size() > 1) throw InputError("bench cosim: expected one scenario file");
    co.scenario = a->args.empty() ? BundledFile("scenarios/default.yaml").string() : a->args[0];
    if (a->track.controllers.size() == 1) co.controller = a->track.controllers[0];
    co.python = a->python;
    co.traffic = a->traffic;
    co.egos = a->egos;
    if (!co.traffic.empty() && !co.egos.empty()) throw InputError("bench cosim: --traffic and --egos do not go together");
    if (!co.traffic.empty() && !co.python.empty()) throw InputError("bench cosim: --traffic and --python do not go together");
    result = BenchCosim(co);
  } else if (a->kind == "ddpg") {
    if (!a->args.empty()) throw InputError("bench ddpg: takes no positional arguments");
    result = BenchDdpg(a->ddpg);
  } else if (a->kind == "soak") {
    if (a->args.size() > 1) throw InputError("bench soak: expected one scenario file");
    a->soak.scenario = a->args.empty() ? BundledFile("scenarios/default.yaml").string() : a->args[0];
    if (a->egos.size() > 1) throw InputError("bench soak: --egos: expected one number of egos");
    a->soak.egos = a->egos.empty() ? 0 : a->egos.front();
    bool within = true;
    result = BenchSoak(a->soak, &within);
    if (!a->json.empty()) WriteFileAtomic(a->json, result.dump(2) + "\n");
    return within ? kExitOk : kExitFailedCriteria;
  } else if (a->kind == "train") {
    if (a->args.size() > 1) throw InputError("bench train: expected one scenario file");
    BenchTrainOptions& t = a->train;
    t.scenario = a->args.empty() ? BundledFile("scenarios/mountain.yaml").string() : a->args[0];
    if (!a->egos.empty()) t.egos = a->egos;
    if (a->track.speeds.size() > 1) throw InputError("bench train: --speed: expected one speed");
    if (!a->track.speeds.empty()) t.speed = a->track.speeds[0];
    t.torch = a->ddpg.torch;
    if (a->sb3) {
      t.sb3 = a->python.empty() ? DefaultSb3Python() : a->python;
      if (t.sb3.empty() || !std::filesystem::exists(t.sb3)) {
        throw InputError("bench train --sb3: no Python with stable-baselines3" +
                         (t.sb3.empty() ? std::string() : " at " + t.sb3) +
                         ": pass --python PATH (bash scripts/setup.sh test makes .venv/bin/python with it)");
      }
    } else if (!a->python.empty()) {
      throw InputError("bench train: --python names the interpreter of --sb3; add --sb3");
    }
    result = BenchTrain(t);
  } else if (a->kind == "track") {
    if (!a->args.empty()) throw InputError("bench track: takes no positional arguments");
    result = BenchTrack(a->track);
  } else {
    throw InputError("bench: unknown kind '" + a->kind + "'");
  }
  if (!a->json.empty()) WriteFileAtomic(a->json, result.dump(2) + "\n");
  return kExitOk;
}

}  // namespace

void AddBenchCommand(CLI::App& app, CommandAction& action) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Benchmarks: frenet, track, cosim, ddpg, soak, train");
  cmd->add_option("kind", a->kind, "frenet, track, cosim, ddpg, soak or train")->required()
      ->check(CLI::IsMember({"frenet", "track", "cosim", "ddpg", "soak", "train"}));
  cmd->add_option("args", a->args, "Arguments of the benchmark (e.g. the scenario for cosim)");
  cmd->add_option("--json", a->json, "Write the results to this JSON file");
  cmd->add_option("--length", a->frenet.length, "frenet: reference length, m")
      ->check(CLI::Range(100.0, 1e6));
  cmd->add_option("--queries", a->frenet.queries, "frenet: warm queries per repetition")
      ->check(CLI::Range(1000L, 1000000000L));
  cmd->add_option("--controllers", a->track.controllers, "track: controllers (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--speed", a->track.speeds, "track: target speeds, m/s (comma-separated)")
      ->delimiter(',')->check(CLI::Range(0.5, 60.0));
  cmd->add_option("--lag", a->track.lags, "track: plant steering lags, s")->delimiter(',')
      ->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--delay", a->track.delays, "track: plant steering delays, s")->delimiter(',')
      ->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--model-lag", a->track.model_lag, "track: lag the controllers assume (default: plant)")
      ->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--model-delay", a->track.model_delay, "track: delay the controllers assume")
      ->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--path", a->track.path, "track: clothoid_road, tight_course or hairpin")
      ->check(CLI::IsMember({"clothoid_road", "tight_course", "hairpin"}));
  cmd->add_option("--vehicle-model", a->track.vehicle_model, "track: kinematic or dynamic")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  cmd->add_option("--dt", a->track.dt, "track: control period, s")->check(CLI::Range(0.005, 0.5));
  cmd->add_option("--gains", a->track.gains, "track: gain overrides, controller.gain=value,...")
      ->delimiter(',');
  cmd->add_flag("--tune", a->track.tune, "track: search the classic controllers' gains and print them");
  cmd->add_option("--hidden", a->ddpg.hidden, "ddpg: hidden layer widths (comma-separated)")
      ->delimiter(',')->check(CLI::Range(1, 4096));
  cmd->add_option("--batch", a->ddpg.batch, "ddpg: batch size")->check(CLI::Range(1, 65536));
  cmd->add_option("--obs", a->ddpg.obs, "ddpg: observation size")->check(CLI::Range(1, 4096));
  cmd->add_option("--act", a->ddpg.act, "ddpg: action size")->check(CLI::Range(1, 64));
  cmd->add_option("--torch", a->ddpg.torch, "ddpg: also time the PyTorch script with this python3; train: also train "
                                            "with scripts/bench/train_ddpg_torch.py");
  cmd->add_option("--steps", a->train.steps, "train: step budget of each training (default 20000)")
      ->check(CLI::Range(2500LL, 100000000LL));
  cmd->add_option("--train-every", a->train.train_every, "train: one update per this many transitions (default 1)")
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--sb3", a->sb3, "train: also train Stable-Baselines3's DDPG on the same task (with --python, "
                                 "default the source tree's .venv/bin/python)");
  cmd->add_option("--seeds", a->train.seeds, "train: each learner trained with seeds 1..N (default 1)")
      ->check(CLI::Range(1, 100));
  cmd->add_flag("--overlap", a->train.overlap,
                "train: each number of egos also with the learning on a second thread (train --overlap)");
  cmd->add_option("--python", a->python,
                        "cosim: also time the peers' Python loop with this interpreter (e.g. /usr/bin/python3); train: the "
                        "interpreter of --sb3");
  cmd->add_option("--traffic", a->traffic,
                        "cosim: background vehicles per row, comma-separated (e.g. 0,100,1000,5000), replacing the scenario's")
      ->delimiter(',')->check(CLI::Range(0L, 100000L));
  cmd->add_option("--egos", a->egos, "cosim: egos sharing one SUMO per row, comma-separated (e.g. 1,16); soak: egos in one SUMO, each re-inserted --episodes times; train: one training per entry (default 1,16)")
      ->delimiter(',')->check(CLI::Range(1, 256));
  cmd->add_option("--episodes", a->soak.episodes, "soak: episode resets (default 1000)")
      ->check(CLI::Range(200, 1000000));
  cmd->add_option("--backend", a->soak.backend, "soak: libsumo or traci")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd->add_option("--max-growth-mb", a->soak.max_growth_mb,
                        "soak: exit 1 when RSS grows more than this after the first 100 episodes")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a, cmd, &action] {
    CheckOwnOptions(*cmd, a->kind);
    action = [a] { return RunBench(a.get()); };
  });
}

}  // namespace ft
