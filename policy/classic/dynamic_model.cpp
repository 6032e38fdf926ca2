#include "policy/classic/dynamic_model.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "policy/control/steering_actuator.h"

namespace ft {
YawPlane DynamicYawPlane(double v, const VehicleParams& vehicle, const TyreParams& t) {
  v = std::max(v, kDynamicModelMinSpeed);
  const double L = vehicle.wheelbase, lf = t.cg_to_front, lr = L - lf;
  const double cf = t.cornering_front, cr = t.cornering_rear, m = t.mass, iz = t.yaw_inertia;
  // vy' and r' in terms of vyr and r (vy = vyr + lr r).
  const double vy_vyr = -(cf + cr) / (m * v), vy_r = -cf * L / (m * v) - v, vy_d = cf / m;
  const double r_vyr = (lr * cr - lf * cf) / (iz * v), r_r = -lf * cf * L / (iz * v), r_d = lf * cf / iz;
  YawPlane p;
  p.F << vy_vyr - lr * r_vyr, vy_r - lr * r_r, r_vyr, r_r;
  p.G << vy_d - lr * r_d, r_d;
  return p;
}

SteadyTurn DynamicSteadyTurn(double v, double kappa, const VehicleParams& vehicle, const TyreParams& tyres,
                             bool steer_state) {
  v = std::max(v, kDynamicModelMinSpeed);
  const YawPlane p = DynamicYawPlane(v, vehicle, tyres);
  // 0 = F [vyr, r*] + G delta with r* = v kappa: two equations in vyr and delta.
  const double r = v * kappa;
  Eigen::Matrix2d M;
  M << p.F(0, 0), p.G(0), p.F(1, 0), p.G(1);
  const Eigen::Vector2d sol = M.partialPivLu().solve(-p.F.col(1) * r);
  SteadyTurn s;
  s.z = Eigen::VectorXd::Zero(steer_state ? 5 : 4);
  s.z(1) = -sol(0) / v;
  s.z(2) = sol(0);
  s.z(3) = r;
  s.steer = sol(1);
  if (steer_state) s.z(4) = s.steer;
  return s;
}

Eigen::VectorXd DynamicState(const LocalErrors& e, const PredictedPose& pose, bool steer_state) {
  Eigen::VectorXd x(steer_state ? 5 : 4);
  x(0) = e.l;
  x(1) = e.dtheta;
  x(2) = pose.v_lat;
  x(3) = pose.yaw_rate;
  if (steer_state) x(4) = pose.steer;
  return x;
}

LateralModel DiscreteDynamicModel(double v, const VehicleParams& vehicle, const TyreParams& tyres, double lag,
                                  double dt) {
  v = std::max(v, kDynamicModelMinSpeed);
  const YawPlane p = DynamicYawPlane(v, vehicle, tyres);
  LateralModel model;
  model.has_steer_state = lag > 1e-6;
  const int n = model.has_steer_state ? 5 : 4;
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(n, n), Bc = Eigen::MatrixXd::Zero(n, 1);
  Ac(0, 1) = v;
  Ac(0, 2) = 1.0;
  Ac(1, 3) = 1.0;
  Ac.block<2, 2>(2, 2) = p.F;
  if (model.has_steer_state) {
    Ac.block<2, 1>(2, 4) = p.G;
    Ac(4, 4) = -1.0 / lag;
    Bc(4, 0) = 1.0 / lag;
  } else {
    Bc.block<2, 1>(2, 0) = p.G;
  }
  ZeroOrderHold(Ac, Bc, dt, &model);
  return model;
}

PredictedPose PredictDynamicPose(const TrackingState& state, const VehicleParams& vehicle, const TyreParams& tyres,
                                 double horizon, SteeringActuator actuator) {
  if (state.v < kDynamicModelMinSpeed) {
    PredictedPose p = PredictPose(state, vehicle, horizon, actuator);
    p.yaw_rate = p.v * std::tan(p.steer) / vehicle.wheelbase;
    return p;
  }
  const YawPlane yp = DynamicYawPlane(state.v, vehicle, tyres);
  PredictedPose p;
  p.v = state.v;
  p.v_lat = state.v_lat;
  p.yaw_rate = state.yaw_rate;
  const int n = std::max(0, static_cast<int>(std::ceil(horizon / 0.005 - 1e-9)));
  const double h = n > 0 ? horizon / n : 0.0;
  double t = state.t;
  double steer = actuator.angle();
  // Semi-implicit: the yaw plane first (stiff at low speed), then the pose with its new rates.
  const Eigen::Matrix2d implicit = (Eigen::Matrix2d::Identity() - h * yp.F).inverse();
  for (int i = 0; i < n; ++i) {
    steer = actuator.Advance(t, h);
    const Eigen::Vector2d next = implicit * (Eigen::Vector2d(p.v_lat, p.yaw_rate) + h * yp.G * steer);
    p.v_lat = next(0);
    p.yaw_rate = next(1);
    const double th = p.theta + 0.5 * h * p.yaw_rate;
    p.x += h * (p.v * std::cos(th) - p.v_lat * std::sin(th));
    p.y += h * (p.v * std::sin(th) + p.v_lat * std::cos(th));
    p.theta += h * p.yaw_rate;
    t += h;
  }
  p.steer = steer;
  return p;
}

}  // namespace ft
