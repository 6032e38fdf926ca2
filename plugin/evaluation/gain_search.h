#pragma once
// The gain search `bench track --tune` and `tune` share: coordinate descent in log space, each gain
// multiplied and divided by a factor that shrinks from round to round, a trial kept when it lowers the
// objective by more than 0.1%. Deterministic: the same objective gives the same gains.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ft {

using Gains = std::map<std::string, double>;

/// Searches from `gains` (changed in place) and returns the best objective. `accepted(gains, objective,
/// trial)` is called for every trial kept; `trials`, when given, counts the objective's evaluations.
inline double CoordinateSearch(Gains* gains, const std::vector<double>& factors, int rounds_per_factor,
                               const std::function<double(const Gains&)>& objective,
                               const std::function<void(const Gains&, double, int)>& accepted = {},
                               int* trials = nullptr) {
  double best = objective(*gains);
  int n = 1;
  for (const double factor : factors) {
    for (int round = 0; round < rounds_per_factor; ++round) {
      bool improved = false;
      for (auto& [key, value] : *gains) {
        for (const double f : {factor, 1.0 / factor}) {
          Gains trial = *gains;
          trial[key] = value * f;
          // The MPC's horizon sets its cost (N^3): keep it within what runs in real time.
          if (key == "horizon" && (trial[key] > 3.0 || trial[key] < 0.5)) continue;
          const double obj = objective(trial);
          ++n;
          if (obj < best * (1.0 - 1e-3)) {
            best = obj;
            *gains = trial;
            improved = true;
            if (accepted) accepted(*gains, best, n);
          }
        }
      }
      if (!improved) break;
    }
  }
  if (trials) *trials = n;
  return best;
}

}  // namespace ft
