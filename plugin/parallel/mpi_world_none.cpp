// MpiWorld for a build without MPI: always a world of one. Started by mpirun with several ranks, each
// would train alone and write the same output folder, so that start is refused with the reason.
#include "common/errors.h"
#include "plugin/parallel/launcher.h"
#include "plugin/parallel/mpi_world.h"

namespace ft {

bool MpiWorld::Built() { return false; }

MpiWorld::MpiWorld() {
  const int size = LauncherWorldSize();
  if (size == kNotLaunched || size == 1) return;
  throw InputError("mpirun: this frenettrack was built without MPI (libopenmpi-dev was not found when it was "
                   "configured), so its ranks cannot share a training run; install libopenmpi-dev openmpi-bin "
                   "(bash scripts/setup.sh test does) and build again, or run frenettrack train without mpirun");
}

MpiWorld::~MpiWorld() = default;

// A world of one never exchanges anything: these are not reached (callers check parallel()).
void MpiWorld::Broadcast(std::vector<double>*) const {}
void MpiWorld::Broadcast(std::vector<long long>*) const {}
void MpiWorld::Send(const std::vector<double>&, int) const {
  throw RuntimeFailure("MPI send in a build without MPI");
}
void MpiWorld::Receive(std::vector<double>*, int) const {
  throw RuntimeFailure("MPI receive in a build without MPI");
}
bool MpiWorld::AllOk(bool ok) const { return ok; }
void MpiWorld::Abort(int exit_code) const { std::exit(exit_code); }

}  // namespace ft
