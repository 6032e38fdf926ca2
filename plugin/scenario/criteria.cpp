#include "plugin/scenario/criteria.h"

#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "plugin/scenario/yaml_reader.h"

namespace ft {

const std::map<std::string, bool>& CriterionMetrics() {
  static const std::map<std::string, bool> metrics = {
      {"steps", false},          {"sim_time_s", false},        {"completed", true},
      {"collisions", false},     {"off_lane_steps", false},    {"lateral_rmse_m", false},
      {"lateral_p95_m", false},  {"lateral_max_m", false},     {"heading_rmse_rad", false},
      {"steer_rate_rms", false}, {"lat_jerk_rms", false},      {"mean_speed_mps", false},
      {"speed_ratio", false},
      {"wall_time_s", false},    {"sumo_step_us", false},      {"control_step_us", false},
      {"front_lateral_rmse_m", false}, {"front_lateral_max_m", false}, {"min_ttc_s", false},
      {"shield", true}, {"shield_interventions", false}, {"shield_time_share", false}};
  return metrics;
}

std::string Criterion::Describe() const {
  std::ostringstream out;
  out << (op == Op::kMax ? "max " : op == Op::kMin ? "min " : "eq ");
  if (boolean) {
    out << (bound != 0.0 ? "true" : "false");
  } else {
    out << bound;
  }
  return out.str();
}

bool Criterion::Holds(double value) const {
  if (std::isnan(value)) return false;
  switch (op) {
    case Op::kMax: return value <= bound;
    case Op::kMin: return value >= bound;
    case Op::kEq: return value == bound;
  }
  return false;
}

std::vector<Criterion> ReadCriteria(YamlMap& m) {
  std::vector<Criterion> out;
  std::string known;
  for (const auto& [name, is_bool] : CriterionMetrics()) known += (known.empty() ? "" : ", ") + name;
  for (const std::string& metric : m.Keys()) {
    const auto it = CriterionMetrics().find(metric);
    if (it == CriterionMetrics().end()) {
      throw InputError(m.Where(metric) + ": unknown metric (known: " + known + ")");
    }
    auto bounds = m.Map(metric);
    if (!bounds) continue;
    bool any = false;
    for (const auto& [key, op] : std::map<std::string, Criterion::Op>{
             {"max", Criterion::Op::kMax}, {"min", Criterion::Op::kMin}, {"eq", Criterion::Op::kEq}}) {
      if (!bounds->Has(key)) {
        (void)bounds->Number(key, 0, 0);  // marks the key as known for Finish()
        continue;
      }
      Criterion c;
      c.metric = metric;
      c.op = op;
      c.boolean = it->second;
      if (c.boolean) {
        if (op != Criterion::Op::kEq) {
          throw InputError(bounds->Where(key) + ": " + metric + " is true or false: use eq");
        }
        c.bound = bounds->Bool(key).value() ? 1.0 : 0.0;
      } else {
        c.bound = bounds->Number(key, -1e300, 1e300).value();
      }
      out.push_back(c);
      any = true;
    }
    bounds->Finish();
    if (!any) throw InputError(m.Where(metric) + ": expected at least one of max, min, eq");
  }
  m.Finish();
  return out;
}

}  // namespace ft
