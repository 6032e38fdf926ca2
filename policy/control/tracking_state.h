#pragma once
// The contract between the layers that observe the ego and the controllers that drive it. Controllers read a
// TrackingState and return a ControlAction; they never see SUMO or how the state was computed.
//
// Frames and signs (SI units, angles in rad counter-clockwise): the vehicle reference point is the REAR
// AXLE centre. Frenet errors follow plugin/geometry/frenet.h: l > 0 left of the reference, dtheta = vehicle
// heading - reference heading. The preview is in the vehicle frame: origin at the rear axle, x forward,
// y left; preview headings are relative to the vehicle's heading.

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace ft {

/// Ego geometry and limits. SI units: m, rad, rad/s, m/s^2.
struct VehicleParams {
  double wheelbase = 2.9;
  double length = 4.5;
  double width = 1.8;
  double max_steer = 0.5235987755982988;       ///< 30 deg, road-wheel angle
  double max_steer_rate = 0.5235987755982988;  ///< 30 deg/s
  double max_accel = 3.0;
  double max_decel = 6.0;
  double max_lat_accel = 4.0;  ///< caps the commanded speed along the previewed curvature
  double front_overhang() const { return 0.55 * (length - wheelbase); }  ///< front axle to front bumper
  double rear_axle_to_front() const { return wheelbase + front_overhang(); }  ///< rear axle to front bumper
};

/// Tyre and body parameters: the dynamic plant's (plugin/vehicle), and the car the dynamic-model controllers
/// assume; defaults are a mid-size car on dry asphalt.
struct TyreParams {
  double mass = 1500.0;          ///< kg
  double yaw_inertia = 2600.0;   ///< kg m^2
  double cg_to_front = 1.25;     ///< m; cg_to_rear = wheelbase - cg_to_front
  double cornering_front = 9.0e4;  ///< N/rad
  double cornering_rear = 1.0e5;   ///< N/rad
  double friction = 0.9;           ///< mu: an axle's lateral force is at most mu times its static load
  /// false: tyres that do not slip (the kinematic plant's car), where the dynamic-bicycle error model
  /// becomes the kinematic one; the dynamic-model laws then plan on that, its steering geometry exact.
  bool slips = true;
};

/// Steering actuator: the command is held for `delay` s (transport delay), then followed with a first-order
/// lag of time constant `lag` s, within the steering rate and angle limits.
struct ActuatorParams {
  double lag = 0.2;
  double delay = 0.1;
};

struct PreviewPoint {
  double ds = 0.0;       ///< m of reference ahead of the rear axle's matched point
  double x = 0.0;        ///< m, vehicle frame
  double y = 0.0;        ///< m, vehicle frame
  double heading = 0.0;  ///< rad, reference heading minus vehicle heading
  double kappa = 0.0;    ///< 1/m
  double v_ref = 0.0;    ///< m/s, the desired speed capped by the curvature ahead, at this point
};

constexpr int kPreviewPoints = 21;

struct TrackingState {
  double t = 0.0;   ///< s since the episode began
  double dt = 0.1;  ///< s, control period

  // Vehicle, rear axle, global frame.
  double x = 0.0, y = 0.0, theta = 0.0;
  double v = 0.0;         ///< m/s
  double a = 0.0;         ///< m/s^2
  double yaw_rate = 0.0;  ///< rad/s
  double v_lat = 0.0;     ///< m/s, the rear axle's lateral velocity (vehicle frame, left +): slip; 0 kinematic
  double steer = 0.0;     ///< rad, actual road-wheel angle now
  double prev_steer_cmd = 0.0, prev_accel_cmd = 0.0;  ///< the last action sent
  /// rad: the steering commands sent 2, 3 and 4 steps ago and the road-wheel angle one step ago (the
  /// episode's first values where it is younger): how the actuator answered, its lag and delay unknown.
  std::array<double, 3> older_steer_cmds{};
  double prev_steer = 0.0;

  // Frenet errors at the rear axle.
  double s = 0.0, l = 0.0, l_dot = 0.0, dtheta = 0.0, s_dot = 0.0;
  double kappa_r = 0.0, dkappa_r = 0.0;
  // The same at the front axle (Stanley's reference point).
  double front_l = 0.0, front_dtheta = 0.0, front_kappa_r = 0.0;

  /// preview[i].ds = i * preview_step; preview[0] is the matched point itself.
  double preview_step = 1.0;
  std::array<PreviewPoint, kPreviewPoints> preview{};

  // Speed.
  double v_target = 10.0;  ///< m/s, the scenario's desired speed
  double v_ref = 10.0;     ///< m/s, desired speed capped by lateral acceleration along the road ahead
  double leader_gap = std::numeric_limits<double>::infinity();  ///< m, bumper to bumper; inf: no leader
  double leader_speed = 0.0;
  double remaining = std::numeric_limits<double>::infinity();   ///< m of reference ahead

  /// m, the width of the ego's lane at the matched point; infinity where no lane bounds the path (offline).
  double lane_width = std::numeric_limits<double>::infinity();
};

struct ControlAction {
  double steer = 0.0;  ///< rad, road-wheel angle command
  double accel = 0.0;  ///< m/s^2
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  /// Called at the start of each episode.
  virtual void Reset() {}
  virtual ControlAction Act(const TrackingState& state) = 0;
};

}  // namespace ft
