#pragma once
// A function served by a long-lived child process over pipes: an MPI rank's SUMO runs there (libsumo,
// in-process in the child), so SUMO dying ends the child and not the rank, which starts another.

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>

#include "common/temp_files.h"
#include "plugin/isolation/isolated.h"

namespace ft {

class WorkerChild {
 public:
  /// What the child answers a request with.
  using Serve = std::function<std::string(const std::string& request)>;
  /// `make()` runs in each new child, once, and returns the function that serves its requests.
  explicit WorkerChild(std::function<Serve()> make) : make_(std::move(make)) {}
  WorkerChild(const WorkerChild&) = delete;
  WorkerChild& operator=(const WorkerChild&) = delete;
  /// Ends the child (it exits when its request pipe closes) and waits for it.
  ~WorkerChild() { Stop(); }

  /// The child's reply to `request` (a child is started first if none runs). nullopt when the child
  /// died before replying: `ended()` then says how, and the next Call starts a new child.
  /// @throws InputError or RuntimeFailure as the child's Serve threw them (same message).
  std::optional<std::string> Call(const std::string& request);
  const IsolatedOutcome& ended() const { return ended_; }

 private:
  void Start();
  void Stop();

  std::function<Serve()> make_;
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  std::optional<TempDir> tmp_;  // the child's TMPDIR, removed when it has ended
  IsolatedOutcome ended_;
};

}  // namespace ft
