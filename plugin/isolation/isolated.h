#pragma once
// One piece of work in a forked child, so that a crash inside SUMO (libsumo aborts on its own assertions,
// e.g. MSVehicle::getBackPositionOnLane in 1.15) costs that piece and not the whole command.

#include <sys/types.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ft {

struct IsolatedOutcome {
  bool ok = false;       ///< the child returned normally; `payload` is what it returned
  std::string payload;
  int signal = 0;        ///< the signal that ended the child, 0 if none
  int exit_code = 0;     ///< the child's exit code when it did not return normally
  std::string Describe() const;  ///< "signal 6 (Aborted)", "exit code 127"
  bool crashed() const;          ///< ended by SIGABRT, SIGSEGV, SIGBUS or SIGFPE (SUMO's assertions abort)
  char thrown = 0;  ///< 'I' or 'F': the child threw an InputError or RuntimeFailure, its message in `payload`
  /// Throws again what the child threw (same type and message); nothing when it threw nothing.
  void Rethrow() const;
};

/// Runs `work` in a fork of this process (its state as it is now, copy on write) and returns what it
/// returned. An InputError or RuntimeFailure thrown in the child is thrown again here, same type and
/// message; a crash comes back as `signal`. The child never returns to the caller; it runs with a TMPDIR of
/// its own, removed with all it holds when the child has ended.
/// Use only where no other thread runs (libsumo in-process has none).
/// `started(pid)` is called in this process once the child runs (to pass signals on to it, say).
IsolatedOutcome RunIsolated(const std::function<std::string()>& work,
                            const std::function<void(pid_t)>& started = nullptr);

/// The machine's cores (at least 1): how many children eval and tune run at once by default.
int MachineCores();

/// Up to `jobs` pieces of work in forked children at once, each as RunIsolated runs it. A piece is forked
/// when submitted, so it sees this process as it is then: the caller may change its state between
/// submissions (each child keeps its own copy). Outcomes are kept in submission order, so what is made of
/// them does not depend on which child ended first.
class IsolatedPool {
 public:
  /// `ended(index, outcome)` is called in this process as each child ends (in the order they end).
  explicit IsolatedPool(int jobs, std::function<void(size_t, const IsolatedOutcome&)> ended = nullptr);
  IsolatedPool(const IsolatedPool&) = delete;
  IsolatedPool& operator=(const IsolatedPool&) = delete;
  ~IsolatedPool();  ///< kills and reaps the children still running

  /// Forks `work` once fewer than `jobs` children run; returns its index (0, 1, ...).
  /// @throws what an ended child threw (the first by index), once the running ones have ended.
  size_t Submit(const std::function<std::string()>& work);
  /// Waits for every child; their outcomes by index. @throws as Submit.
  std::vector<IsolatedOutcome> Wait();

 private:
  struct Child;
  void ReapOne();  // waits until one child ends
  void ThrowIfAnyThrew();
  int jobs_;
  std::function<void(size_t, const IsolatedOutcome&)> ended_;
  std::vector<std::unique_ptr<Child>> running_;
  std::vector<IsolatedOutcome> outcomes_;
};

}  // namespace ft
