#pragma once
// The offline harness: any controller on any reference line with the vehicle model, no SUMO.
// The ego starts on the line at s = 0, aligned, at the target speed (capped by the curvature ahead), and
// drives until its rear axle is `end_margin` m from the end, `max_time` passes, or it diverges.

#include <string>
#include <vector>

#include "plugin/geometry/reference_line.h"
#include "plugin/tracking/metrics.h"
#include "plugin/vehicle/vehicle_model.h"
#include "policy/control/tracking_state.h"

namespace ft {

struct OfflineConfig {
  VehicleParams vehicle;
  ActuatorParams actuator;  ///< the steering actuator the vehicle really has
  VehicleModel::Kind plant = VehicleModel::Kind::kKinematic;  ///< what moves the vehicle
  double speed = 10.0;        ///< m/s, target
  double dt = 0.05;           ///< s, control period (20 Hz)
  double max_time = 600.0;    ///< s
  double diverge_l = 5.0;     ///< m: |l| beyond this ends the run as diverged
  double end_margin = 5.0;    ///< m
  double start_l = 0.0;       ///< m, initial lateral offset
  bool keep_trace = false;
};

struct TracePoint {
  double t, x, y, theta, v, steer, s, l;
};

struct OfflineResult {
  Metrics metrics;
  bool diverged = false;
  double progress = 0.0;  ///< fraction of the line's length driven (rear axle's last s / length)
  std::vector<TracePoint> trace;
};

OfflineResult RunOffline(const ReferenceLine& line, Controller& controller, const OfflineConfig& config);

}  // namespace ft
