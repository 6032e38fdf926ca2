// `frenettrack tune`: its options; what it does is plugin/evaluation/tune.h.

#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>
#include <string>

#include "plugin/app/commands.h"
#include "plugin/evaluation/tune.h"

namespace ft {

void AddTuneCommand(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand("tune", "Tune the classic controllers' gains in SUMO (training scenarios), "
                                             "chosen on validation ones");
  cmd->add_option("--scenarios", o->scenarios, "Training scenarios (the search)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--validation", o->validation, "Validation scenarios (the choice)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--controllers", o->controllers, "Comma-separated (default: every classic controller)")
      ->delimiter(',');
  cmd->add_option("--plant", o->plant, "dynamic (default) or kinematic")->check(CLI::IsMember({"kinematic", "dynamic"}));
  cmd->add_option("--speed", o->speeds, "Ego target speeds, m/s (default 10,20)")->delimiter(',')
      ->check(CLI::Range(0.5, 70.0));
  cmd->add_option("--out", o->out, "Gains file to write (JSON)")->required();
  cmd->add_option("--car", o->car, "Car file from `identify` for lqr_dynamic/mpc_dynamic (default: the plant's car)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--jobs", o->jobs, "Runs at once, each in its own process (default: the cores); the gains are the same")
      ->check(CLI::Range(1, 256));
  cmd->callback([o, &action] {
    // Recorded in the file, so a gains file says how it was made.
    const auto join = [](const auto& items, const char* sep) {
      std::string s;
      for (const auto& x : items) {
        std::ostringstream v;
        v << x;
        s += (s.empty() ? "" : sep) + v.str();
      }
      return s;
    };
    std::string line = "frenettrack tune --scenarios " + join(o->scenarios, " ") + " --validation " + join(o->validation, " ");
    if (!o->controllers.empty()) line += " --controllers " + join(o->controllers, ",");
    line += " --plant " + o->plant + " --speed " + join(o->speeds, ",") + " --out " + o->out;
    if (!o->car.empty()) line += " --car " + o->car;
    action = [o, line] { return RunTune(*o, line); };
  });
}

}  // namespace ft
