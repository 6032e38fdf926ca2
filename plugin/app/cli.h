#pragma once
// The `frenettrack` command line. Exit codes: 0 success, 1 a completed run that failed its criteria,
// 2 bad input or usage (one line on stderr), 3 a runtime failure (SUMO died, I/O error).

#include <filesystem>
#include <string>

namespace ft {

int RunCli(int argc, char** argv);

/// The folder of the running program (the build folder for build/frenettrack).
std::filesystem::path ExecutableDir();

/// A file shipped in the repository (e.g. "scenarios/default.yaml"), found next to the binary's build folder
/// first, then in the source tree the binary was built from.
std::filesystem::path BundledFile(const std::string& relative);

/// The bundled trained policy of a learned controller (policy/models/<name>[_frenet].policy), or "" when
/// none ships for it.
std::string BundledPolicy(const std::string& controller);

}  // namespace ft
