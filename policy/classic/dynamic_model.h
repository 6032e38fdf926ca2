#pragma once
// The dynamic-bicycle lateral error model of lqr_dynamic and mpc_dynamic: what the kinematic model of
// linear_model.h leaves out, the tyres' slip (linear, N/rad per axle), the mass and the yaw inertia.
//
// States at the rear axle (the point the benchmark measures): lateral error e, heading error e2, the rear
// axle's lateral velocity vyr (vehicle frame) and the yaw rate r, with speed v held:
//   e'   = v e2 + vyr
//   e2'  = r - v kappa
//   Fyf  = Cf (delta - (vyr + L r) / v),  Fyr = -Cr vyr / v
//   vy'  = (Fyf + Fyr) / m - v r,  r' = (lf Fyf - lr Fyr) / Iz,  vyr' = vy' - lr r'
//   delta' = (u - delta) / lag            (state dropped when lag = 0: then delta = u)
// About the steady turn on curvature kappa (r* = v kappa, vyr*, e2* = -vyr* / v, delta*: the understeer
// feed-forward L kappa + Kv v^2 kappa) the deviations follow x' = A x + B u~ with no constant term, so the
// same A and B serve every curvature and the feed-forward is the model's own steady state.

#include <Eigen/Core>

#include "policy/classic/linear_model.h"
#include "policy/classic/local_reference.h"
#include "policy/control/tracking_state.h"

namespace ft {

/// Below this speed the plant blends into the kinematic bicycle; the models are taken at it.
constexpr double kDynamicModelMinSpeed = 3.0;

/// The steady turn on curvature `kappa` at speed `v`: the model's states there ([e, e2, vyr, r] and delta
/// when `steer_state`) and the steering angle that holds it.
struct SteadyTurn {
  Eigen::VectorXd z;  ///< e* = 0, e2*, vyr*, r* (, delta*)
  double steer = 0.0;  ///< delta*, rad
};
SteadyTurn DynamicSteadyTurn(double v, double kappa, const VehicleParams& vehicle, const TyreParams& tyres,
                             bool steer_state);

/// d[vyr, r]/dt = F [vyr, r] + G delta at speed v (taken as at least kDynamicModelMinSpeed).
struct YawPlane {
  Eigen::Matrix2d F;
  Eigen::Vector2d G;
};
YawPlane DynamicYawPlane(double v, const VehicleParams& vehicle, const TyreParams& tyres);

/// The model's state [e, e2, vyr, r(, delta)] at a predicted pose with its Frenet errors.
Eigen::VectorXd DynamicState(const LocalErrors& e, const PredictedPose& pose, bool steer_state);

/// The discrete deviation model for step dt (exact zero-order hold); x = [e, e2, vyr, r(, delta~)].
LateralModel DiscreteDynamicModel(double v, const VehicleParams& vehicle, const TyreParams& tyres, double lag,
                                  double dt);

/// The pose `horizon` s ahead on the linear-tyre dynamic bicycle, from the state's pose, lateral velocity
/// and yaw rate, with the steering actuator `actuator` (already holding the commands sent so far) and speed
/// held; below kDynamicModelMinSpeed the kinematic prediction (PredictPose). Steps of 5 ms.
/// @pre actuator.angle() equals the state's current steering angle.
PredictedPose PredictDynamicPose(const TrackingState& state, const VehicleParams& vehicle, const TyreParams& tyres,
                                 double horizon, class SteeringActuator actuator);

}  // namespace ft
