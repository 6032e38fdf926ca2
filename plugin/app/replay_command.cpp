// `frenettrack replay`: its options; what it does is plugin/evaluation/replay.h.

#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>
#include <string>

#include "plugin/app/commands.h"
#include "plugin/evaluation/replay.h"

namespace ft {

void AddReplayCommand(CLI::App& app, CommandAction& action) {
  auto replay = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand("replay", "Replay a recording, optionally in sumo-gui");
  cmd->add_option("dir", replay->dir, "Recording folder (from run --record)")->required();
  cmd->add_flag("--gui", replay->gui, "Show in sumo-gui");
  cmd->add_option("--screenshots", replay->screenshots, "Write screenshots to this folder (with --gui)");
  cmd->add_option("--screenshot-every", replay->screenshot_every, "Steps between screenshots")
      ->check(CLI::Range(1, 1000000));
  cmd->callback([replay, &action] { action = [replay] { return RunReplay(*replay); }; });
}

}  // namespace ft
