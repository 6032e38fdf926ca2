#pragma once
// A `sumo` / `sumo-gui` server process for the libtraci backend: started on a free loopback port, its
// output kept in a log file (forwarded to stderr when it ends), and always waited for, so no zombie or
// orphan is left behind.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace ft {

class SumoProcess {
 public:
  SumoProcess() = default;
  SumoProcess(const SumoProcess&) = delete;
  SumoProcess& operator=(const SumoProcess&) = delete;
  ~SumoProcess() { Stop(); }

  /// Spawns `binary args... --remote-port P` and waits until it listens on P. Returns P.
  /// @throws RuntimeFailure when the binary cannot run or exits before listening (with its last message).
  int Start(const std::string& binary, const std::vector<std::string>& args);
  /// Waits up to 5 s for the process to end on its own, then kills it. Safe to call when none runs.
  void Stop();
  /// True when no process was started or it still runs.
  bool Alive();
  /// Waits up to `limit` for a started process to end (returns at once when none runs).
  void WaitForExit(std::chrono::milliseconds limit);
  /// "sumo exited with status N: <last line>" once the process has ended abnormally; "" otherwise.
  std::string ExitNote();
  pid_t pid() const { return pid_; }

 private:
  std::string LastLogLine() const;
  void ForwardLog();

  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  std::string binary_, log_path_;
};

/// Why SUMO refuses `args`: runs the `sumo` binary on them (outputs dropped, ending at once) and returns
/// its first "Error:" message, "" if it has none. For libsumo, whose own messages stay buffered in the
/// process after a failed load.
std::string SumoLoadError(const std::vector<std::string>& args);

/// The path of `name` (sumo, sumo-gui, ...) of the SUMO this build links, so a libtraci run starts the
/// same SUMO release as libsumo runs in-process, whatever else is on PATH.
std::string SumoBinary(const std::string& name);
/// SUMO_HOME of the SUMO this build links (its data: XML schemas, emission tables, tools).
std::string SumoHome();

/// A TCP port on 127.0.0.1 that is free now.
int FreeLoopbackPort();

}  // namespace ft
