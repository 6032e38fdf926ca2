#pragma once
// The Open MPI job this process belongs to, if any. A process started by mpirun (its environment says
// so) initialises MPI; one started alone stays a plain single process and never touches MPI, so
// `frenettrack train` alone opens no sockets and needs no MPI runtime set-up.

#include <string>
#include <vector>

namespace ft {

class MpiWorld {
 public:
  /// Whether this build has MPI (Open MPI is optional: without it `train` runs as one process, and a
  /// start by mpirun with more than one rank is refused with the reason).
  static bool Built();
  /// Initialises MPI when launched by mpirun (or another MPI launcher), else a world of one.
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool parallel() const { return size_ > 1; }

  /// Rank 0's values to everyone; the others' vectors are resized to match.
  void Broadcast(std::vector<double>* values) const;
  void Broadcast(std::vector<long long>* values) const;
  void Send(const std::vector<double>& values, int to) const;
  void Receive(std::vector<double>* values, int from) const;
  /// True on every rank when every rank passes true (a collective check after set-up).
  bool AllOk(bool ok) const;
  /// Ends the whole job from one rank (others would wait for it forever).
  [[noreturn]] void Abort(int exit_code) const;

 private:
  [[maybe_unused]] bool initialised_ = false;  // only the MPI build (mpi_world.cpp) reads it
  int rank_ = 0, size_ = 1;
};

}  // namespace ft
