#pragma once
// The ego's conditions, one type for every command and for Python: the desired speed, the steering
// actuator (lag and delay) and the plant (what moves the ego). Two forms: `EgoConditions`, overrides of a
// scenario's own (run, eval, tune, replay, recordings, Python: unset = the scenario's), and
// `EgoConditionRanges`, what a training draws each episode's from (a config's `randomize:`).

#include <optional>
#include <string>
#include <utility>

#include "plugin/vehicle/vehicle_model.h"
#include "policy/control/tracking_state.h"

namespace ft {

class Rng;

struct EgoConditions {
  std::optional<double> speed;              ///< the desired speed, m/s
  std::optional<double> lag, delay;         ///< the steering actuator, s
  std::optional<VehicleModel::Kind> plant;  ///< what moves the ego

  double SpeedOr(double own) const { return speed.value_or(own); }
  ActuatorParams ActuatorOr(ActuatorParams own) const {
    if (lag) own.lag = *lag;
    if (delay) own.delay = *delay;
    return own;
  }
  VehicleModel::Kind PlantOr(VehicleModel::Kind own) const { return plant.value_or(own); }
  /// @throws InputError "<prefix>speed: expected a positive number of m/s, got ..." (and lag, delay: s >= 0)
  /// for a value that is set and out of range; `prefix` is how the caller names them ("--" on the command line).
  void Check(const std::string& prefix = "") const;
};

struct EgoConditionRanges {
  using Range = std::pair<double, double>;  ///< [min, max]
  std::optional<Range> speed, lag, delay;   ///< unset: each scenario's own
  /// The share of episodes whose actuator is the slowest of the ranges (both maxima): a uniform draw
  /// of each reaches that corner, where the benchmark's mismatch inside the range sits, rarely.
  double slow_share = 0.0;

  /// The fixed conditions of `c` as ranges of one value each (speed, lag, delay; the plant is not drawn).
  static EgoConditionRanges Fixed(const EgoConditions& c);
  /// One episode's desired speed and actuator for an ego whose own are `own_speed` and `own`, drawn from `rng`
  /// (one draw per range that is set, the slow share's first when it is not 0).
  std::pair<double, ActuatorParams> Draw(Rng& rng, double own_speed, const ActuatorParams& own) const;
};

}  // namespace ft
