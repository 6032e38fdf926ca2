#pragma once
// `frenettrack bench ...`: benchmarks whose figures the README quotes. Each prints a human summary and,
// with --json, writes the fields named in the interface.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ft {

struct BenchFrenetOptions {
  double length = 5000.0;  ///< m of reference line
  long queries = 1000000;  ///< warm queries per repetition (cold: a tenth)
  int repeats = 5;         ///< the median repetition is reported
};

/// Matching + conversion cost per query, warm-started and cold, on a winding reference.
nlohmann::json BenchFrenet(const BenchFrenetOptions& options);

}  // namespace ft
