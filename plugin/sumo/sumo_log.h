#pragma once
// SUMO's --error-log file, read as the simulation runs: how many warnings it has printed since the last
// load, and its last error (the reason a load failed, for the one-line message). SUMO still prints to
// stderr only when asked (SessionOptions::warnings_to_terminal); the file is what the session counts
// and quotes.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace ft {

/// A warning's kind: its text without the ids in quotes, the numbers and the where-and-when details
/// ("Vehicle 'ego' performs emergency braking on lane 'e_0' with decel=9, ..." -> "performs emergency
/// braking").
std::string WarningKind(const std::string& warning);

class SumoLog {
 public:
  SumoLog() = default;
  /// `path` empty: a file of our own in the temporary folder, removed by the destructor.
  explicit SumoLog(std::filesystem::path path);
  ~SumoLog();
  SumoLog(const SumoLog&) = delete;
  SumoLog& operator=(const SumoLog&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// SUMO truncates the file at each load: counting starts again. A file of our own made by another
  /// process (this one is a fork of it, driving its own SUMO beside others) is replaced by a new one.
  void Restart();
  /// Reads what SUMO appended; returns the warnings since the last Restart.
  long Poll();
  long warnings() const { return warnings_; }
  const std::string& last_warning() const { return last_warning_; }
  /// The warnings since the last Restart by kind (WarningKind), as of the last Poll.
  const std::map<std::string, long>& kinds() const { return kinds_; }
  /// The last "Error: ..." line (without the prefix), "" if none.
  const std::string& last_error() const { return last_error_; }

 private:
  std::filesystem::path path_;
  bool owned_ = false;
  pid_t maker_ = 0;  ///< the pid that made our own file
  std::uintmax_t offset_ = 0;
  std::string partial_;
  long warnings_ = 0;
  std::map<std::string, long> kinds_;
  std::string last_warning_, last_error_;
};

}  // namespace ft
