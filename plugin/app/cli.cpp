#include "plugin/app/cli.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdlib>
#include <iostream>

#include "common/errors.h"
#include "common/temp_files.h"
#include "common/version.h"
#include "plugin/app/commands.h"
#include "plugin/parallel/mpi_world.h"
#include "plugin/sumo/sumo_process.h"

namespace ft {
namespace {

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace

int RunCli(int argc, char** argv) {
  // libtraci writes to a socket whose peer may die: report that as an error, do not die of SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  RemoveTempFilesOnSignal();
  // SUMO's data (schemas, emission tables) must be the linked release's, whatever SUMO_HOME says.
  setenv("SUMO_HOME", SumoHome().c_str(), /*overwrite=*/1);

  CLI::App app{"FrenetTrack: learned and classic path-tracking controllers for an ego vehicle in SUMO,\n"
               "on Frenet references built from the lanes along its route.",
               "frenettrack"};
  app.set_version_flag("--version", VersionText() + "\nparallel train (MPI): " +
                                        (MpiWorld::Built() ? "yes" : "no, this build has no Open MPI"));
  app.require_subcommand(1);
  app.fallthrough(false);

  CommandAction action;  // set by the chosen subcommand, run after parsing
  for (const auto add : {AddRunCommand, AddEvalCommand, AddTrainCommand, AddReplayCommand, AddTestCommand,
                         AddScenarioCommand, AddFrenetCommand, AddBenchCommand, AddTuneCommand,
                         AddReferenceCommand, AddIdentifyCommand}) {
    add(app, action);
  }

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
