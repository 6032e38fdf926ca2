#pragma once
// A SUMO abort costs a training one episode. `train` runs its learner in a forked child; the child posts
// on a page it shares with the parent the seed of the episode (or fleet simulation) it is driving. When
// the child dies of a crash signal (SUMO's assertions abort; a SUMO bug segfaults), the parent records
// that seed as aborted and starts the child again from the last checkpoint; the learner then drives
// another episode wherever it would have driven that one (SumoAbortLedger::Admit). The same seed gives
// the same bytes (the crash repeats at the same place, and so does its replacement), and the aborted
// seeds are kept in state.json, so a --resume skips them as the uninterrupted run did. Under mpirun each
// rank's SUMO is a TraCI server of its own instead: a rank whose SUMO died starts another and collects its
// round's share again, the episode SUMO died in replaced the same way (plugin/training/rollouts.cpp).

#include <cstdint>
#include <set>
#include <string>

namespace ft {

/// What parent and child share (a MAP_SHARED page).
struct AbortBoard {
  volatile std::uint64_t seed = 0;  ///< the episode being driven
  volatile int driving = 0;         ///< 1 once the child has admitted an episode
};

class SumoAbortLedger {
 public:
  /// The seed to drive in place of `seed`: itself, unless SUMO died in its episode before; then a
  /// replacement derived from it (the same one every time). Posts it on the board, if there is one.
  std::uint64_t Admit(std::uint64_t seed);
  void set_board(AbortBoard* board) { board_ = board; }
  const std::set<std::uint64_t>& aborted() const { return aborted_; }
  /// The seed last admitted: the episode being driven (0 before the first).
  std::uint64_t current() const { return current_; }
  void Add(std::uint64_t seed) { aborted_.insert(seed); }

 private:
  AbortBoard* board_ = nullptr;
  std::uint64_t current_ = 0;
  std::set<std::uint64_t> aborted_;
};

/// A page shared with the children forked after this call (never unmapped: one per process).
AbortBoard* NewSharedAbortBoard();

}  // namespace ft
