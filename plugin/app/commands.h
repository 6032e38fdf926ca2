#pragma once
// The subcommands of `frenettrack`, one file each (run.cpp, eval.cpp, train.cpp, replay.cpp,
// test_runner.cpp, make_scenario.cpp, frenet_csv.cpp, bench.cpp, tune.cpp). Each adds its options to the parser;
// when the user picks it, its callback sets `action`, which RunCli runs after parsing.

#include <functional>

namespace CLI {
class App;
}

namespace ft {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailedCriteria = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitRuntime = 3;

using CommandAction = std::function<int()>;

void AddRunCommand(CLI::App& app, CommandAction& action);
void AddEvalCommand(CLI::App& app, CommandAction& action);
void AddTrainCommand(CLI::App& app, CommandAction& action);
void AddReplayCommand(CLI::App& app, CommandAction& action);
void AddTestCommand(CLI::App& app, CommandAction& action);
void AddScenarioCommand(CLI::App& app, CommandAction& action);
void AddFrenetCommand(CLI::App& app, CommandAction& action);
void AddBenchCommand(CLI::App& app, CommandAction& action);
void AddTuneCommand(CLI::App& app, CommandAction& action);
void AddReferenceCommand(CLI::App& app, CommandAction& action);
void AddIdentifyCommand(CLI::App& app, CommandAction& action);

}  // namespace ft
