#pragma once
// Pass/fail criteria of a scenario file (`criteria:`), for `frenettrack test`:
//   criteria:
//     lateral_rmse_m: {max: 0.10}
//     collisions: {eq: 0}
//     completed: {eq: true}
//     min_ttc_s: {min: 2.0}
// A metric may carry several bounds ({min: 5, max: 15}). Metrics are those of the metrics JSON plus
// min_ttc_s (the smallest time to collision with the leader; none counts as infinite).

#include <map>
#include <string>
#include <vector>

namespace ft {

class YamlMap;

struct Criterion {
  enum class Op { kMax, kMin, kEq };
  std::string metric;
  Op op = Op::kMax;
  double bound = 0.0;    ///< booleans as 0/1
  bool boolean = false;  ///< the metric is true/false
  /// "max 0.1", "eq true"
  std::string Describe() const;
  /// True when `value` satisfies the bound (infinite values allowed).
  bool Holds(double value) const;
};

/// The metric names criteria may use, and whether each is a boolean.
const std::map<std::string, bool>& CriterionMetrics();

/// Reads `criteria:` (the map `m`). @throws InputError naming the file and key for unknown metrics,
/// unknown operators and values of the wrong type.
std::vector<Criterion> ReadCriteria(YamlMap& m);

}  // namespace ft
