#pragma once
// A training's output folder besides its checkpoints: state.json (what --resume must agree with and the
// SUMO aborts it must skip) and log.csv.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace ft {

// What state.json says: the best evaluation so far, the plant trained on and the validation's conditions
// ("" when it does not say).
struct SavedState {
  double best_rmse = INFINITY;
  std::string plant, selection;
  std::set<std::uint64_t> sumo_aborts;  ///< seeds of the episodes SUMO died in
  long long rank_aborts = 0;             ///< under mpirun, the SUMO aborts of the ranks > 0
};

/// state.json's `sumo_aborts`: the seeds of the episodes SUMO died in.
std::set<std::uint64_t> AbortedSeeds(const nlohmann::json& state);
/// A missing file is an empty state. @throws InputError when it is not a state file.
SavedState ReadState(const std::filesystem::path& state);
/// Adds `seed` to the aborted seeds in state.json, so a --resume from the last checkpoint skips it too.
void RecordAbortInState(const std::filesystem::path& state, std::uint64_t seed);
/// The log's header and its rows up to `steps` (the checkpoint's), or `fresh` when there is no log.
std::string LogUpTo(const std::filesystem::path& log, long long steps, const std::string& fresh);

}  // namespace ft
