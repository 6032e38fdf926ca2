#include "plugin/parallel/mpi_world.h"

#include <mpi.h>

#include <cstdlib>

#include "common/errors.h"
#include "plugin/parallel/launcher.h"

namespace ft {
namespace {

void Check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw RuntimeFailure(std::string("MPI ") + what + " failed");
}

// Rank 0's vector to every rank: the length first, so the receivers can size theirs.
template <class T>
void BroadcastVector(std::vector<T>* values, MPI_Datatype type) {
  long long n = static_cast<long long>(values->size());
  Check(MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "broadcast");
  values->resize(static_cast<size_t>(n));
  Check(MPI_Bcast(values->data(), static_cast<int>(n), type, 0, MPI_COMM_WORLD), "broadcast");
}

}  // namespace

bool MpiWorld::Built() { return true; }

MpiWorld::MpiWorld() {
  if (LauncherWorldSize() == kNotLaunched) return;
  Check(MPI_Init(nullptr, nullptr), "init");
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  if (initialised_) MPI_Finalize();
}

void MpiWorld::Broadcast(std::vector<double>* values) const {
  if (parallel()) BroadcastVector(values, MPI_DOUBLE);
}

void MpiWorld::Broadcast(std::vector<long long>* values) const {
  if (parallel()) BroadcastVector(values, MPI_LONG_LONG);
}

void MpiWorld::Send(const std::vector<double>& values, int to) const {
  Check(MPI_Send(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, to, 0, MPI_COMM_WORLD), "send");
}

void MpiWorld::Receive(std::vector<double>* values, int from) const {
  MPI_Status status;
  Check(MPI_Probe(from, 0, MPI_COMM_WORLD, &status), "probe");
  int n = 0;
  MPI_Get_count(&status, MPI_DOUBLE, &n);
  values->resize(static_cast<size_t>(n));
  Check(MPI_Recv(values->data(), n, MPI_DOUBLE, from, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receive");
}

bool MpiWorld::AllOk(bool ok) const {
  if (!parallel()) return ok;
  int mine = ok ? 1 : 0, all = 0;
  Check(MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "allreduce");
  return all == 1;
}

void MpiWorld::Abort(int exit_code) const {
  if (initialised_) MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::exit(exit_code);
}

}  // namespace ft
