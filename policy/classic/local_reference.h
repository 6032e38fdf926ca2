#pragma once
// The reference ahead, rebuilt from a TrackingState's preview (vehicle frame): cubic Hermite curves between
// preview points (positions and headings), curvature interpolated linearly. Lets a controller evaluate the
// road at any distance ahead and find its Frenet errors at a predicted pose, without the full reference.

#include <Eigen/Core>

#include "policy/control/tracking_state.h"

namespace ft {

struct LocalPoint {
  double x = 0.0, y = 0.0, heading = 0.0, kappa = 0.0;  ///< vehicle frame of the TrackingState
};

struct LocalErrors {
  double ds = 0.0;      ///< m ahead of preview[0] along the reference
  double l = 0.0;       ///< m, left positive
  double dtheta = 0.0;  ///< rad, pose heading - reference heading
  double kappa = 0.0;   ///< 1/m at the foot point
};

class LocalReference {
 public:
  explicit LocalReference(const TrackingState& state);

  /// The reference at `ds` m ahead of preview[0] (clamped to the preview's extent; straight beyond it).
  LocalPoint At(double ds) const;
  double horizon() const { return step_ * (kPreviewPoints - 1); }
  /// The previewed speed cap at `ds` (linear between preview points, held beyond them).
  double VRefAt(double ds) const;
  /// Frenet errors of a pose (vehicle frame) by Newton projection from `ds_guess`.
  LocalErrors Project(double x, double y, double heading, double ds_guess) const;

 private:
  const TrackingState& state_;
  double step_;
};

/// A pose in the vehicle frame of a TrackingState, predicted forward.
struct PredictedPose {
  double x = 0.0, y = 0.0, theta = 0.0;  ///< rear axle, vehicle frame of the state
  double steer = 0.0;                    ///< rad, actual road-wheel angle at the end
  double v = 0.0;
  double v_lat = 0.0, yaw_rate = 0.0;    ///< m/s, rad/s at the end (dynamic prediction only)
};

/// Integrates the kinematic bicycle forward by `horizon` s from the state's pose, with the steering actuator
/// `actuator` (already holding the commands sent so far) and speed held. Steps of 10 ms.
/// @pre actuator.angle() equals the state's current steering angle.
PredictedPose PredictPose(const TrackingState& state, const VehicleParams& vehicle, double horizon,
                          class SteeringActuator actuator);

}  // namespace ft
