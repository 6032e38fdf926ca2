#include "plugin/tracking/offline_run.h"

#include <chrono>
#include <cmath>

#include "plugin/tracking/speed_profile.h"
#include "plugin/tracking/state_builder.h"

namespace ft {

OfflineResult RunOffline(const ReferenceLine& line, Controller& controller, const OfflineConfig& cfg) {
  const auto wall0 = std::chrono::steady_clock::now();
  StateBuilder builder(line, cfg.vehicle);
  VehicleModel vehicle(cfg.plant, cfg.vehicle, cfg.actuator);
  const ReferencePoint start = line.At(0.0);
  VehicleState vs;
  vs.x = start.x - cfg.start_l * std::sin(start.theta);
  vs.y = start.y + cfg.start_l * std::cos(start.theta);
  vs.theta = start.theta;
  vs.v = std::min(cfg.speed, SpeedProfile(line, cfg.vehicle.max_lat_accel, 2.0).At(0.0));
  vs.steer = std::atan(cfg.vehicle.wheelbase * start.kappa);
  vehicle.Reset(vs);
  controller.Reset();

  OfflineResult result;
  MetricsAccumulator acc;
  ControlAction prev{vs.steer, 0.0};
  double control_s = 0.0;
  const long max_steps = std::lround(cfg.max_time / cfg.dt);
  for (long k = 0; k < max_steps; ++k) {
    const auto c0 = std::chrono::steady_clock::now();
    const TrackingState ts = builder.Build(vehicle.state(), cfg.speed, cfg.dt, prev);
    if (!line.closed() && ts.remaining < cfg.end_margin) {
      result.metrics.completed = true;
      break;
    }
    const ControlAction action = controller.Act(ts);
    control_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    acc.Add(ts.l, ts.dtheta, ts.front_l, ts.steer, ts.v, vehicle.state().lat_accel, false, cfg.dt);
    acc.AddProgress(ts.v * cfg.dt, ts.v_ref, cfg.dt);
    if (cfg.keep_trace) {
      const VehicleState& s = vehicle.state();
      result.trace.push_back({s.t, s.x, s.y, s.theta, s.v, s.steer, ts.s, ts.l});
    }
    result.progress = std::max(result.progress, ts.s / line.length());
    if (std::abs(ts.l) > cfg.diverge_l || !std::isfinite(ts.l)) {
      result.diverged = true;
      break;
    }
    vehicle.Step(action, cfg.dt);
    prev = action;
    if (line.closed() && ts.s > line.length() - cfg.end_margin && vehicle.state().t > 1.0 &&
        vehicle.state().t * std::max(ts.v, 0.1) > line.length()) {
      result.metrics.completed = true;  // once round the loop
      break;
    }
  }
  acc.Finish(&result.metrics);
  result.metrics.controller = controller.name();
  result.metrics.sim_time_s = vehicle.state().t;
  result.metrics.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  result.metrics.control_step_us = result.metrics.steps > 0 ? 1e6 * control_s / static_cast<double>(result.metrics.steps) : 0;
  return result;
}

}  // namespace ft
