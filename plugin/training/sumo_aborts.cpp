#include "plugin/training/sumo_aborts.h"

#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <new>

#include "common/errors.h"

namespace ft {

std::uint64_t SumoAbortLedger::Admit(std::uint64_t seed) {
  // SplitMix64's step, into [1e9, 2e9): far from the seeds a training draws (its seed plus a step count,
  // validation's 1e6 + ...) and still a seed SUMO takes (an int).
  while (aborted_.count(seed) > 0) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    seed = 1000000000ULL + (z ^ (z >> 31)) % 1000000000ULL;
  }
  current_ = seed;
  if (board_ != nullptr) {
    board_->seed = seed;
    board_->driving = 1;
  }
  return seed;
}

AbortBoard* NewSharedAbortBoard() {
  void* page = ::mmap(nullptr, sizeof(AbortBoard), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (page == MAP_FAILED) throw RuntimeFailure(std::string("mmap of a shared page failed: ") + std::strerror(errno));
  return new (page) AbortBoard();
}

}  // namespace ft
