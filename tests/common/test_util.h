#pragma once
// Helpers shared by the tests: a temporary folder, file writing, and running the CLI as a user would.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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

/// Runs `build/frenettrack` with `args` (a shell-quoted string), no standard input.
CommandResult RunFrenettrack(const std::string& args);
/// Runs a shell command line, no standard input; `build/frenettrack` is FrenetTrackBinary().
CommandResult RunCommand(const std::string& command);
std::string FrenetTrackBinary();

/// Number of lines in `text` (a final newline does not start a new one).
int LineCount(const std::string& text);

}  // namespace ft::test
