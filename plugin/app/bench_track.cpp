#include <algorithm>
#include <cstdio>
#include <map>

#include "common/errors.h"
#include "plugin/app/bench.h"
#include "plugin/evaluation/gain_search.h"
#include "plugin/geometry/curves.h"
#include "plugin/tracking/offline_run.h"
#include "policy/controller_factory.h"

namespace ft {
namespace {

struct ActuatorCase {
  ActuatorParams actuator, assumed;  ///< the vehicle's, and the one the controller assumes
  const char* label;
};

// "pure_pursuit.k_lookahead=0.5" -> gains[pure_pursuit][k_lookahead] = 0.5
std::map<std::string, std::map<std::string, double>> ParseGains(const std::vector<std::string>& items) {
  std::map<std::string, std::map<std::string, double>> out;
  for (const std::string& item : items) {
    const auto dot = item.find('.'), eq = item.find('=');
    double value = 0.0;
    bool ok = dot != std::string::npos && eq != std::string::npos && dot < eq;
    if (ok) {
      try {
        size_t used = 0;
        value = std::stod(item.substr(eq + 1), &used);
        ok = used == item.size() - eq - 1;
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok) throw InputError("--gains: expected controller.gain=value, got '" + item + "'");
    out[item.substr(0, dot)][item.substr(dot + 1, eq - dot - 1)] = value;
  }
  return out;
}

// The tuning objective: accuracy at the design point subject to robustness. Accuracy: mean RMSE at the law's
// own axle (front for Stanley) plus 0.01 m per rad/s of steering-rate RMS, over an ideal actuator and the
// nominal one (lag 0.2 s, delay 0.1 s) known exactly, at 10 and 20 m/s. Robustness: with the nominal model
// facing a slower plant (0.3 s, 0.2 s) or a faster one (0.1 s, 0.05 s), the error must stay under 1 m (the
// usual "failed trajectory" bound); a case that does not adds 10 (max error - 1 m), a diverged one (past 5 m)
// 40 + 10 (1 - progress), graded so the search can climb out. Without that constraint the search exploits
// the exact prediction and the result diverges at the first model error.
double Objective(const ReferenceLine& line, const std::string& name, const std::map<std::string, double>& gains,
                 VehicleModel::Kind kind, double dt) {
  struct Case {
    ActuatorParams actuator, assumed;
    bool robustness;
  };
  const Case cases[] = {{{0.0, 0.0}, {0.0, 0.0}, false},
                        {{0.2, 0.1}, {0.2, 0.1}, false},
                        {{0.3, 0.2}, {0.2, 0.1}, true},
                        {{0.1, 0.05}, {0.2, 0.1}, true}};
  double sum = 0.0;
  int n = 0;
  for (const Case& c : cases) {
    for (double speed : {10.0, 20.0}) {
      OfflineConfig cfg;
      cfg.actuator = c.actuator;
      cfg.plant = kind;
      cfg.speed = speed;
      cfg.dt = dt;
      auto controller = MakeClassicController(name, ControllerConfig{cfg.vehicle, c.assumed, PlantCar(kind)}, gains);
      const OfflineResult r = RunOffline(line, *controller, cfg);
      if (c.robustness) {
        if (r.diverged) {
          sum += 40.0 + 10.0 * (1.0 - r.progress);
        } else if (r.metrics.lateral_max_m > 1.0) {
          sum += 10.0 * (r.metrics.lateral_max_m - 1.0);
        }
        continue;
      }
      const double rmse = controller->front_axle_law() ? r.metrics.front_lateral_rmse_m : r.metrics.lateral_rmse_m;
      sum += r.diverged ? 10.0 : rmse + 0.01 * r.metrics.steer_rate_rms;
      ++n;
    }
  }
  return sum / n;
}

nlohmann::json Tune(const ReferenceLine& line, const std::vector<std::string>& controllers, VehicleModel::Kind kind,
                    double dt) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::string& name : controllers) {
    // The search starts from fixed textbook gains, not the current defaults, so it reproduces them.
    const std::map<std::string, std::map<std::string, double>> kStart = {
        {"pure_pursuit", {{"k_lookahead", 0.8}, {"min_lookahead", 1.0}, {"lag_preview", 1.0}}},
        {"stanley", {{"k", 2.0}, {"k_soft", 1.0}, {"k_yaw", 0.05}, {"k_steer", 0.2}, {"lag_preview", 1.0}}},
        {"lqr", {{"q_l", 1.0}, {"q_heading", 1.0}, {"q_steer", 0.01}, {"r", 1.0}}},
        {"mpc", {{"horizon", 1.5}, {"q_l", 10.0}, {"q_heading", 5.0}, {"q_steer", 0.01}, {"r_rate", 50.0}, {"r_ff", 0.1}}},
        {"lqr_dynamic", {{"q_l", 1.0}, {"q_heading", 1.0}, {"q_steer", 0.01}, {"r", 1.0}}},
        {"mpc_dynamic",
         {{"horizon", 1.5}, {"q_l", 10.0}, {"q_heading", 5.0}, {"q_steer", 0.01}, {"r_rate", 50.0}, {"r_ff", 0.1}}}};
    const auto start_it = kStart.find(name);
    if (start_it == kStart.end()) throw InputError("bench track --tune: '" + name + "' is not a classic controller");
    std::map<std::string, double> gains = start_it->second;
    const double start = Objective(line, name, gains, kind, dt);
    const double best = CoordinateSearch(&gains, {4.0, 2.0, 1.4, 1.15}, 3,
                                         [&](const Gains& g) { return Objective(line, name, g, kind, dt); });
    std::printf("%s: objective %.4f m (textbook start %.4f m):", name.c_str(), best, start);
    nlohmann::json g;
    for (const auto& [key, value] : gains) {
      std::printf(" %s=%.4g", key.c_str(), value);
      g[key] = value;
    }
    std::printf("\n");
    out.push_back({{"controller", name}, {"objective_m", best}, {"start_objective_m", start}, {"gains", g}});
  }
  return out;
}

}  // namespace

nlohmann::json BenchTrack(const BenchTrackOptions& o) {
  const std::vector<std::string> controllers = o.controllers.empty() ? TunableControllerNames() : o.controllers;
  const std::vector<double> speeds = o.speeds.empty() ? std::vector<double>{10.0, 20.0} : o.speeds;
  std::vector<ActuatorCase> cases;
  if (o.lags.empty() && o.delays.empty()) {
    cases = {{{0.0, 0.0}, {0.0, 0.0}, "ideal"},
             {{0.2, 0.1}, {0.2, 0.1}, "nominal"},
             {{0.3, 0.2}, {0.2, 0.1}, "mismatched"}};
  } else {
    const std::vector<double> lags = o.lags.empty() ? std::vector<double>{0.2} : o.lags;
    const std::vector<double> delays = o.delays.empty() ? std::vector<double>{0.1} : o.delays;
    for (double lag : lags) {
      for (double delay : delays) {
        ActuatorParams actuator{lag, delay};
        ActuatorParams assumed{o.model_lag >= 0 ? o.model_lag : lag, o.model_delay >= 0 ? o.model_delay : delay};
        cases.push_back({actuator, assumed, "custom"});
      }
    }
  }
  VehicleModel::Kind kind;
  if (o.vehicle_model == "kinematic") {
    kind = VehicleModel::Kind::kKinematic;
  } else if (o.vehicle_model == "dynamic") {
    kind = VehicleModel::Kind::kDynamic;
  } else {
    throw InputError("bench track --vehicle-model: expected kinematic or dynamic, got '" + o.vehicle_model + "'");
  }
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile(o.path), 1.0)));
  if (o.tune) return Tune(line, controllers, kind, o.dt);
  const auto gains = ParseGains(o.gains);
  for (const auto& [name, g] : gains) {
    if (std::find(controllers.begin(), controllers.end(), name) == controllers.end()) {
      throw InputError("--gains: controller '" + name + "' is not among --controllers");
    }
  }

  nlohmann::json out = nlohmann::json::array();
  std::printf("bench track: path %s (%.0f m), %s model, control %.0f Hz; rear-axle lateral error\n", o.path.c_str(),
              line.length(), o.vehicle_model.c_str(), 1.0 / o.dt);
  std::printf("%-13s %6s %-22s %10s %10s %9s\n", "controller", "speed", "actuator (plant/model)", "rmse_m",
              "max_m", "mean_v");
  for (const ActuatorCase& c : cases) {
    for (double speed : speeds) {
      for (const std::string& name : controllers) {
        OfflineConfig cfg;
        cfg.actuator = c.actuator;
        cfg.plant = kind;
        cfg.speed = speed;
        cfg.dt = o.dt;
        const auto it = gains.find(name);
        auto controller = MakeClassicController(name, ControllerConfig{cfg.vehicle, c.assumed, PlantCar(kind)},
                                                it == gains.end() ? std::map<std::string, double>{} : it->second);
        const OfflineResult r = RunOffline(line, *controller, cfg);
        char actuator[64];
        std::snprintf(actuator, sizeof actuator, "%s %.1f/%.1f %.1f/%.1f", c.label, c.actuator.lag, c.actuator.delay,
                      c.assumed.lag, c.assumed.delay);
        std::printf("%-13s %6.1f %-22s %10.4f %10.4f %9.2f%s\n", name.c_str(), speed, actuator,
                    r.metrics.lateral_rmse_m, r.metrics.lateral_max_m, r.metrics.mean_speed_mps,
                    r.diverged ? "  DIVERGED" : "");
        out.push_back({{"controller", name},
                       {"speed", speed},
                       {"lag", c.actuator.lag},
                       {"delay", c.actuator.delay},
                       {"model_lag", c.assumed.lag},
                       {"model_delay", c.assumed.delay},
                       {"path", o.path},
                       {"lateral_rmse_m", r.metrics.lateral_rmse_m},
                       {"lateral_max_m", r.metrics.lateral_max_m},
                       {"front_lateral_rmse_m", r.metrics.front_lateral_rmse_m},
                       {"mean_speed_mps", r.metrics.mean_speed_mps},
                       {"steer_rate_rms", r.metrics.steer_rate_rms},
                       {"control_step_us", r.metrics.control_step_us},
                       {"diverged", r.diverged}});
      }
    }
  }
  return out;
}

}  // namespace ft
