#pragma once
// Helpers shared by the tests: a temporary folder, file writing, and running the CLI as a user would.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ft::test {

/// The repository root (for the bundled networks and scenarios).
std::filesystem::path SourceDir();

/// A fresh folder, removed with everything in it when the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to `name` inside the folder and returns its path.
  std::filesystem::path Write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

/// The whole file, bytes as they are ("" when it cannot be read).
std::string ReadFile(const std::filesystem::path& path);

/// Runs `build/frenettrack` with `args` (a shell-quoted string), no standard input.
CommandResult RunFrenettrack(const std::string& args);
/// Runs a shell command line, no standard input; `build/frenettrack` is FrenetTrackBinary().
CommandResult RunCommand(const std::string& command);
std::string FrenetTrackBinary();

/// Starts `build/frenettrack` with `args` in the background, stdout and stderr to the given files.
int SpawnFrenettrack(const std::vector<std::string>& args, const std::filesystem::path& out,
                     const std::filesystem::path& err);
/// Waits for a spawned process; returns its exit code (128 + signal when killed).
int WaitExit(int pid);

struct ProcessInfo {
  int pid = 0, ppid = 0;
  char state = '?';  ///< 'Z' = zombie
  std::string name, cmdline;
};
/// Every process on the machine, from /proc.
std::vector<ProcessInfo> Processes();
/// The processes whose command line contains `text` (e.g. a test's own temporary folder).
std::vector<ProcessInfo> ProcessesMentioning(const std::string& text);

/// Number of lines in `text` (a final newline does not start a new one).
int LineCount(const std::string& text);

}  // namespace ft::test
