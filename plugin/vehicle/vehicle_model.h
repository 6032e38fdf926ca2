#pragma once
// The ego's motion between control steps, at a fine internal step, with the steering actuator inside.
//
// Kinematic bicycle (reference point: rear axle): x' = v cos(theta), y' = v sin(theta),
// theta' = v tan(delta) / L, v' = a; integrated exactly per sub-step as an arc (constant delta).
// Dynamic bicycle (states at the centre of gravity: vx, vy, yaw rate r), RK4, with tyres linear in the slip
// angle up to the friction limit mu Fz of their axle's static load, where the force saturates; it blends
// into the kinematic model below 3 m/s, where slip angles are ill-defined. States are reported at the rear
// axle. Neither the saturation nor the slip is in the models the classic controllers predict with.

#include <optional>
#include <string>

#include "policy/control/steering_actuator.h"
#include "policy/control/tracking_state.h"

namespace ft {

struct VehicleState {
  double t = 0.0;  ///< s
  double x = 0.0, y = 0.0, theta = 0.0;  ///< rear axle, m, rad
  double v = 0.0;                        ///< m/s, speed of the rear axle along the heading
  double a = 0.0;                        ///< m/s^2, longitudinal
  double yaw_rate = 0.0;                 ///< rad/s
  double lat_accel = 0.0;                ///< m/s^2, v * yaw rate
  double steer = 0.0;                    ///< rad, actual road-wheel angle
  double lat_velocity = 0.0;             ///< m/s, the rear axle's, vehicle frame (the tyres' slip; 0 kinematic)
};

class VehicleModel {
 public:
  enum class Kind { kKinematic, kDynamic };

  VehicleModel(Kind kind, const VehicleParams& vehicle, const ActuatorParams& actuator,
               const TyreParams& tyres = TyreParams());

  void Reset(const VehicleState& state);
  /// Sends `action` now and advances by dt (s) in sub-steps of at most 10 ms (5 ms dynamic).
  void Step(const ControlAction& action, double dt);
  const VehicleState& state() const { return state_; }
  Kind kind() const { return kind_; }

 private:
  void KinematicSubstep(double h, double steer, double accel);
  void DynamicSubstep(double h, double steer, double accel);

  Kind kind_;
  VehicleParams vehicle_;
  TyreParams tyres_;
  SteeringActuator actuator_;
  VehicleState state_;
  double vy_ = 0.0;  // lateral velocity at the centre of gravity (dynamic model)
};

/// "kinematic" or "dynamic" (the names of ego.plant and --plant); nullopt for anything else.
std::optional<VehicleModel::Kind> ParsePlant(const std::string& name);
const char* PlantName(VehicleModel::Kind kind);

/// The car a plant moves the ego with, as the dynamic-model controllers assume it when not told another
/// (`--car`): the dynamic bicycle's, or for the kinematic bicycle a car whose tyres do not slip
/// (`slips` false, stiffness kNoSlipCornering for what still takes the dynamic model, the limit).
TyreParams PlantCar(VehicleModel::Kind kind);
/// N/rad per axle: tyres this stiff slip under 1e-5 rad at 1 g.
constexpr double kNoSlipCornering = 1e9;

}  // namespace ft
