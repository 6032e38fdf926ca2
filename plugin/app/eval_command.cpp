// `frenettrack eval`: its options; what it does is plugin/evaluation/eval.h.

#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>
#include <string>

#include "plugin/app/commands.h"
#include "plugin/evaluation/eval.h"

namespace ft {

void AddEvalCommand(CLI::App& app, CommandAction& action) {
  auto ev = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate controllers over scenarios and seeds");
  cmd->add_option("--scenarios", ev->scenarios, "Scenario files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--controllers", ev->controllers, "Comma-separated controller names")->required()->delimiter(',');
  cmd->add_option("--policy", ev->policies, "Policy file for the learned controllers, or name=FILE,...")
      ->delimiter(',');
  cmd->add_option("--seeds", ev->seeds, "Seeds 1..N per condition (default 10)")->check(CLI::Range(1, 1000));
  cmd->add_option("--speed", ev->speeds, "Ego target speeds, m/s (comma-separated)")->delimiter(',')
      ->check(CLI::Range(0.5, 70.0));
  cmd->add_option("--lag", ev->lags, "Steering lags, s")->delimiter(',')->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--delay", ev->delays, "Steering delays, s")->delimiter(',')->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--plant", ev->plant, "What moves the ego: dynamic (default), kinematic, or scenario (each one's ego.plant)")
      ->check(CLI::IsMember({"kinematic", "dynamic", "scenario"}));
  cmd->add_option("--gains", ev->gains, "Gains file from `tune` for the classic controllers")->check(CLI::ExistingFile);
  cmd->add_flag("--shield", ev->shield, "The safety shield on in every run (see run --shield)");
  cmd->add_option("--car", ev->car, "Car file from `identify` for lqr_dynamic/mpc_dynamic (default: the plant's car)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--json", ev->json, "Write every run's metrics to this JSON file");
  cmd->add_option("--csv", ev->csv, "Write the table (one row per scenario, condition and controller) to this CSV file");
  cmd->add_option("--jobs", ev->jobs, "Runs at once, each in its own process (default: the cores); the results are the same")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--plots", ev->plots, "Write PNG figures to this folder (gnuplot)");
  cmd->callback([ev, &action] { action = [ev] { return RunEval(*ev); }; });
}

}  // namespace ft
