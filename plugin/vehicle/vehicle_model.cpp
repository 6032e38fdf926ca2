#include "plugin/vehicle/vehicle_model.h"

#include <algorithm>
#include <cmath>

namespace ft {

VehicleModel::VehicleModel(Kind kind, const VehicleParams& vehicle, const ActuatorParams& actuator,
                           const TyreParams& tyres)
    : kind_(kind), vehicle_(vehicle), tyres_(tyres), actuator_(actuator, vehicle) {}

std::optional<VehicleModel::Kind> ParsePlant(const std::string& name) {
  if (name == "kinematic") return VehicleModel::Kind::kKinematic;
  if (name == "dynamic") return VehicleModel::Kind::kDynamic;
  return std::nullopt;
}

const char* PlantName(VehicleModel::Kind kind) { return kind == VehicleModel::Kind::kDynamic ? "dynamic" : "kinematic"; }

TyreParams PlantCar(VehicleModel::Kind kind) {
  TyreParams car;
  if (kind == VehicleModel::Kind::kKinematic) {
    car.cornering_front = car.cornering_rear = kNoSlipCornering;
    car.slips = false;
  }
  return car;
}

void VehicleModel::Reset(const VehicleState& state) {
  state_ = state;
  actuator_.Reset(state.steer);
  state_.steer = actuator_.angle();
  state_.yaw_rate = state_.v * std::tan(state_.steer) / vehicle_.wheelbase;
  state_.lat_accel = state_.v * state_.yaw_rate;
  const double lr = vehicle_.wheelbase - tyres_.cg_to_front;
  vy_ = state_.yaw_rate * lr;  // steady kinematic slip at the centre of gravity
  state_.lat_velocity = 0.0;
}

void VehicleModel::Step(const ControlAction& action, double dt) {
  actuator_.Command(state_.t, action.steer);
  const double accel = std::clamp(action.accel, -vehicle_.max_decel, vehicle_.max_accel);
  const double max_h = kind_ == Kind::kDynamic ? 0.005 : 0.01;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / max_h - 1e-9)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const double steer = actuator_.Advance(state_.t, h);
    // Braking stops at standstill; the car does not reverse.
    const double a = state_.v <= 0.0 && accel < 0.0 ? 0.0 : std::max(accel, -state_.v / h);
    if (kind_ == Kind::kDynamic && state_.v > 3.0) {
      DynamicSubstep(h, steer, a);
    } else {
      KinematicSubstep(h, steer, a);
    }
    state_.t += h;
    state_.steer = steer;
    state_.a = a;
  }
  state_.lat_accel = state_.v * state_.yaw_rate;
  state_.lat_velocity = vy_ - (vehicle_.wheelbase - tyres_.cg_to_front) * state_.yaw_rate;
}

void VehicleModel::KinematicSubstep(double h, double steer, double a) {
  // Exact arc for constant steering and the sub-step's mean speed.
  const double v_mean = state_.v + 0.5 * a * h;
  const double k = std::tan(steer) / vehicle_.wheelbase;
  const double dist = v_mean * h;
  const double dtheta = k * dist;
  if (std::abs(dtheta) < 1e-9) {
    state_.x += dist * std::cos(state_.theta + 0.5 * dtheta);
    state_.y += dist * std::sin(state_.theta + 0.5 * dtheta);
  } else {
    state_.x += (std::sin(state_.theta + dtheta) - std::sin(state_.theta)) / k;
    state_.y -= (std::cos(state_.theta + dtheta) - std::cos(state_.theta)) / k;
  }
  state_.theta += dtheta;
  state_.v = std::max(0.0, state_.v + a * h);
  state_.yaw_rate = state_.v * k;
  vy_ = state_.yaw_rate * (vehicle_.wheelbase - tyres_.cg_to_front);
}

void VehicleModel::DynamicSubstep(double h, double steer, double a) {
  const double lf = tyres_.cg_to_front, lr = vehicle_.wheelbase - lf;
  // Centre-of-gravity state: position, heading, vx, vy, r.
  struct S {
    double x, y, th, vx, vy, r;
  };
  const S s0{state_.x + lr * std::cos(state_.theta), state_.y + lr * std::sin(state_.theta), state_.theta, state_.v,
             vy_, state_.yaw_rate};
  constexpr double kG = 9.81;
  const double max_f = tyres_.friction * tyres_.mass * kG * lr / vehicle_.wheelbase;
  const double max_r = tyres_.friction * tyres_.mass * kG * lf / vehicle_.wheelbase;
  const auto f = [&](const S& s) {
    const double alpha_f = steer - (s.vy + lf * s.r) / s.vx;
    const double alpha_r = -(s.vy - lr * s.r) / s.vx;
    const double fyf = std::clamp(tyres_.cornering_front * alpha_f, -max_f, max_f);
    const double fyr = std::clamp(tyres_.cornering_rear * alpha_r, -max_r, max_r);
    S d{};
    d.x = s.vx * std::cos(s.th) - s.vy * std::sin(s.th);
    d.y = s.vx * std::sin(s.th) + s.vy * std::cos(s.th);
    d.th = s.r;
    d.vx = a;
    d.vy = (fyf * std::cos(steer) + fyr) / tyres_.mass - s.vx * s.r;
    d.r = (lf * fyf * std::cos(steer) - lr * fyr) / tyres_.yaw_inertia;
    return d;
  };
  const auto add = [](const S& s, const S& d, double w) {
    return S{s.x + w * d.x, s.y + w * d.y, s.th + w * d.th, s.vx + w * d.vx, s.vy + w * d.vy, s.r + w * d.r};
  };
  const S k1 = f(s0), k2 = f(add(s0, k1, h / 2)), k3 = f(add(s0, k2, h / 2)), k4 = f(add(s0, k3, h));
  S s1 = s0;
  s1.x += h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x);
  s1.y += h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y);
  s1.th += h / 6 * (k1.th + 2 * k2.th + 2 * k3.th + k4.th);
  s1.vx += h / 6 * (k1.vx + 2 * k2.vx + 2 * k3.vx + k4.vx);
  s1.vy += h / 6 * (k1.vy + 2 * k2.vy + 2 * k3.vy + k4.vy);
  s1.r += h / 6 * (k1.r + 2 * k2.r + 2 * k3.r + k4.r);
  state_.theta = s1.th;
  state_.x = s1.x - lr * std::cos(s1.th);
  state_.y = s1.y - lr * std::sin(s1.th);
  state_.v = std::max(0.0, s1.vx);
  vy_ = s1.vy;
  state_.yaw_rate = s1.r;
}

}  // namespace ft
