// `frenettrack identify`: its options; what it does is plugin/evaluation/identify.h.

#include <CLI/CLI.hpp>

#include <memory>

#include "plugin/app/commands.h"
#include "plugin/evaluation/identify.h"

namespace ft {

void AddIdentifyCommand(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = app.add_subcommand("identify", "Fit the car the dynamic-model controllers assume (tyres, inertia) "
                                                 "to recordings from run --record; --car reads what it writes");
  cmd->add_option("recordings", o->recordings, "Recording folders (run --record DIR), on the dynamic plant or a real car")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "Car file to write (JSON)")->required();
  cmd->add_option("--mass", o->mass, "The car's mass, kg (default 1500): the motion shows only ratios to it")
      ->check(CLI::Range(1.0, 1.0e5));
  cmd->callback([o, &action] { action = [o] { return RunIdentify(*o); }; });
}

}  // namespace ft
