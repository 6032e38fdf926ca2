#include "plugin/tracking/state_builder.h"

#include <algorithm>
#include <cmath>

namespace ft {

StateBuilder::StateBuilder(const ReferenceLine& line, const VehicleParams& vehicle, double comfort_decel)
    : line_(&line), matcher_(line), vehicle_(vehicle), profile_(line, vehicle.max_lat_accel, comfort_decel, 1.0,
               // Half the steering rate's worth of curvature change per second (dkappa/dt ~ rate / L).
               0.5 * vehicle.max_steer_rate / vehicle.wheelbase) {}

void StateBuilder::Reset(double s_hint) {
  hint_rear_ = s_hint;
  hint_front_ = NAN;
  fresh_ = true;
}

TrackingState StateBuilder::Build(const VehicleState& vs, double v_target, double dt, const ControlAction& prev,
                                  double leader_gap, double leader_speed) {
  TrackingState s;
  s.t = vs.t;
  s.dt = dt;
  s.x = vs.x;
  s.y = vs.y;
  s.theta = vs.theta;
  s.v = vs.v;
  s.a = vs.a;
  s.yaw_rate = vs.yaw_rate;
  s.v_lat = vs.lat_velocity;
  s.steer = vs.steer;
  s.prev_steer_cmd = prev.steer;
  s.prev_accel_cmd = prev.accel;
  if (fresh_) {
    cmds_.fill(prev.steer);
    last_steer_ = vs.steer;
    fresh_ = false;
  } else {
    std::copy_backward(cmds_.begin(), cmds_.end() - 1, cmds_.end());
    cmds_[0] = prev.steer;
  }
  std::copy(cmds_.begin() + 1, cmds_.end(), s.older_steer_cmds.begin());
  s.prev_steer = last_steer_;
  last_steer_ = vs.steer;

  const MatchResult m = matcher_.Match({vs.x, vs.y}, vs.theta, hint_rear_);
  hint_rear_ = m.ref.s;
  CartesianState c;
  c.x = vs.x;
  c.y = vs.y;
  c.theta = vs.theta;
  c.v = vs.v;
  c.a = vs.a;
  c.kappa = vs.v > 0.1 ? vs.yaw_rate / vs.v : std::tan(vs.steer) / vehicle_.wheelbase;
  rear_ = ToFrenet(m.ref, c);
  s.s = rear_.s;
  s.l = rear_.l;
  s.l_dot = rear_.l_dot;
  s.dtheta = rear_.dtheta;
  s.s_dot = rear_.s_dot;
  s.kappa_r = m.ref.kappa;
  s.dkappa_r = m.ref.dkappa;

  const double fx = vs.x + vehicle_.wheelbase * std::cos(vs.theta);
  const double fy = vs.y + vehicle_.wheelbase * std::sin(vs.theta);
  const MatchResult f = matcher_.Match({fx, fy}, vs.theta, std::isnan(hint_front_) ? m.ref.s + vehicle_.wheelbase
                                                                                  : hint_front_);
  hint_front_ = f.ref.s;
  s.front_l = f.l;
  s.front_dtheta = WrapAngle(vs.theta - f.ref.theta);
  s.front_kappa_r = f.ref.kappa;

  // Preview long enough for a 2 s horizon plus lookahead at the current speed.
  s.preview_step = std::max(0.5, 0.11 * vs.v);
  const double ct = std::cos(vs.theta), st = std::sin(vs.theta);
  for (int i = 0; i < kPreviewPoints; ++i) {
    const double ds = i * s.preview_step;
    const ReferencePoint r = i == 0 ? m.ref : line_->At(m.ref.s + ds);
    PreviewPoint& p = s.preview[static_cast<size_t>(i)];
    p.ds = ds;
    p.x = ct * (r.x - vs.x) + st * (r.y - vs.y);
    p.y = -st * (r.x - vs.x) + ct * (r.y - vs.y);
    p.heading = WrapAngle(r.theta - vs.theta);
    p.kappa = r.kappa;
    p.v_ref = std::min(v_target, profile_.At(m.ref.s + ds));
  }
  s.v_target = v_target;
  s.v_ref = std::min(v_target, profile_.At(m.ref.s));
  s.leader_gap = leader_gap;
  s.leader_speed = leader_speed;
  s.remaining = line_->closed() ? INFINITY : line_->length() - m.ref.s;
  return s;
}

}  // namespace ft
