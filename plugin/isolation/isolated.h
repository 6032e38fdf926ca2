#pragma once
// One piece of work in a forked child, so that a crash inside SUMO (libsumo aborts on its own assertions,
// e.g. MSVehicle::getBackPositionOnLane in 1.15) costs that piece and not the whole command.

#include <sys/types.h>

#include <functional>
#include <string>

namespace ft {

struct IsolatedOutcome {
  bool ok = false;       ///< the child returned normally; `payload` is what it returned
  std::string payload;
  int signal = 0;        ///< the signal that ended the child, 0 if none
  int exit_code = 0;     ///< the child's exit code when it did not return normally
  std::string Describe() const;  ///< "signal 6 (Aborted)", "exit code 127"
  bool crashed() const;          ///< ended by SIGABRT, SIGSEGV, SIGBUS or SIGFPE (SUMO's assertions abort)
};

/// Runs `work` in a fork of this process (its state as it is now, copy on write) and returns what it
/// returned. An InputError or RuntimeFailure thrown in the child is thrown again here, same type and
/// message; a crash comes back as `signal`. The child never returns to the caller; it runs with a TMPDIR of
/// its own, removed with all it holds when the child has ended.
/// Use only where no other thread runs (libsumo in-process has none).
/// `started(pid)` is called in this process once the child runs (to pass signals on to it, say).
IsolatedOutcome RunIsolated(const std::function<std::string()>& work,
                            const std::function<void(pid_t)>& started = nullptr);

}  // namespace ft
