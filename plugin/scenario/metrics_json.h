#pragma once
// The metrics JSON of the interface (`run --json`, one entry of `eval --json`).

#include <nlohmann/json.hpp>

#include "plugin/tracking/metrics.h"

namespace ft {

nlohmann::json MetricsToJson(const Metrics& m);

}  // namespace ft
