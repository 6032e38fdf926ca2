#pragma once
// `frenettrack scenario NET.net.xml --out S.yaml`: a ready scenario for a bare net (a random drivable route
// for the ego, generated background traffic), so `frenettrack run S.yaml` works with no other file.

#include <cstdint>
#include <string>

namespace ft {

struct MakeScenarioOptions {
  std::string net, out;
  std::uint64_t seed = 1;
  double min_length = 1000.0;  ///< m, the ego's route
  bool prefer_curved = false;
  double density = 3.0;  ///< background vehicles per lane-km
  double speed = 10.0;   ///< ego target, m/s
};

/// Writes the scenario (atomically, checked by loading it back) and returns a one-line summary.
/// @throws InputError for a bad net or when it has no drivable route that long.
std::string MakeScenario(const MakeScenarioOptions& options);

}  // namespace ft
