#pragma once
// The data shipped with FrenetTrack (scenarios, networks, policies), found wherever the binary is: an
// installed binary's share/frenettrack, the source tree its build folder is in, or the one it was built from.

#include <filesystem>
#include <string>

namespace ft {

/// The folder of the running program (the build folder for build/frenettrack).
std::filesystem::path ExecutableDir();

/// Where bundled data is looked for first (the Python package sets its installation's share/frenettrack,
/// as the interpreter is not beside it); "" = none.
void SetBundledRoot(const std::filesystem::path& root);

/// A bundled file (e.g. "scenarios/default.yaml"), shown relative to the working directory when below it.
/// @throws RuntimeFailure when it is nowhere.
std::filesystem::path BundledFile(const std::string& relative);

/// The bundled trained policy of a learned controller (policy/models/<name>[_frenet].policy), or "" when
/// none ships for it.
std::string BundledPolicy(const std::string& controller);

}  // namespace ft
