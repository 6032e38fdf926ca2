#include "policy/safety/shield.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "common/errors.h"
#include "policy/classic/dynamic_model.h"
#include "policy/classic/local_reference.h"
#include "policy/control/steering_actuator.h"

namespace ft {
namespace {

constexpr double kStep = 0.01;      // s, the prediction's integration step (explicit Euler on the yaw plane)
constexpr double kInFlight = 1.0;   // s of sent commands kept: more than any delay the estimate allows
// s: the recovery's pure-pursuit lookahead, at least twice the wheel's delay and lag (then it stays damped)
constexpr double kLookaheadTime = 0.6;
constexpr double kUnknownLookaheadTime = 1.2;  // s, while the actuator is not identified
constexpr double kMinLookahead = 5.0;   // m

}  // namespace

SafetyShield::SafetyShield(const ShieldParams& params, const VehicleParams& vehicle, const ActuatorParams& actuator,
                           const TyreParams& car, bool dynamic, FallbackFactory make_fallback)
    : params_(params),
      vehicle_(vehicle),
      car_(car),
      dynamic_(dynamic),
      make_fallback_(std::move(make_fallback)),
      estimate_(actuator, vehicle) {
  if (!make_fallback_) throw RuntimeFailure("SafetyShield: no fallback controller");
}

void SafetyShield::Reset() {
  estimate_.Reset();
  sent_.clear();
  active_ = false;
  braking_ = false;
  safe_s_ = 0.0;
  interventions_ = steps_ = fallback_steps_ = 0;
}

double SafetyShield::FeedForward(double v, double kappa) const {
  if (dynamic_) return DynamicSteadyTurn(v, kappa, vehicle_, car_, false).steer;
  return std::atan(vehicle_.wheelbase * kappa);
}

double SafetyShield::Recovery(const LocalReference& ref, double ds, double e, double psi, double vyr, double v,
                              double min_lookahead_time) const {
  // Pure pursuit of the reference well ahead, which tolerates a slow wheel, on the course (the rear axle's
  // velocity) rather than the heading, which the tyres' slip turns in a curve; about the feed-forward of the
  // road where the wheel's angle takes effect.
  const ActuatorParams& act = estimate_.estimate();
  const double look = std::max(kMinLookahead, v * std::max(min_lookahead_time, 2 * (act.delay + act.lag)));
  const double alpha = std::atan2(-e, look) - (psi + std::atan2(vyr, v));
  return std::atan(2 * vehicle_.wheelbase * std::sin(alpha) / look) +
         FeedForward(v, ref.At(ds + v * (act.delay + act.lag)).kappa);
}

double SafetyShield::TimeToLeaveLane(const TrackingState& state, double steer) const {
  if (!std::isfinite(state.lane_width)) return std::numeric_limits<double>::infinity();
  const double bound = state.lane_width / 2 - params_.margin - vehicle_.width / 2;
  if (std::max(std::abs(state.l), std::abs(state.front_l)) > bound) return 0.0;

  const ActuatorParams& act = estimate_.estimate();
  SteeringActuator actuator(act, vehicle_);
  actuator.Reset(state.steer);
  for (const Sent& c : sent_) actuator.Command(c.t, c.steer);
  actuator.Command(state.t, steer);
  const LocalReference ref(state);
  const double v = std::max(state.v, 0.1);
  const double lead = v * (act.delay + act.lag);  // m: where the wheel's angle takes effect
  const double offset = steer - FeedForward(v, ref.At(lead).kappa);
  const bool slip = dynamic_ && v >= kDynamicModelMinSpeed;
  const YawPlane plane = DynamicYawPlane(v, vehicle_, car_);

  double ds = 0.0, e = state.l, psi = state.dtheta;
  double vyr = slip ? state.v_lat : 0.0, r = state.yaw_rate;
  double next_command = state.t + state.dt;
  const int n = static_cast<int>(std::ceil(params_.horizon / kStep - 1e-9));
  for (int k = 0; k < n; ++k) {
    // Beyond the preview the road is unknown (LocalReference goes straight there): stop, not predict a drift.
    if (ds + lead > ref.horizon()) break;
    const double t = state.t + k * kStep;
    if (t >= next_command - 1e-9) {
      const bool held = next_command - state.t < params_.hold - 1e-9;
      actuator.Command(next_command, held ? offset + FeedForward(v, ref.At(ds + lead).kappa)
                                          : Recovery(ref, ds, e, psi, vyr, v, kLookaheadTime));
      next_command += state.dt;
    }
    const double delta = actuator.Advance(t, kStep);
    const double kappa = ref.At(ds).kappa;
    if (slip) {
      const Eigen::Vector2d d = plane.F * Eigen::Vector2d(vyr, r) + plane.G * delta;
      vyr += kStep * d(0);
      r += kStep * d(1);
    } else {
      vyr = 0.0;
      r = v * std::tan(delta) / vehicle_.wheelbase;
    }
    const double s_dot = (v * std::cos(psi) - vyr * std::sin(psi)) / std::max(0.1, 1.0 - kappa * e);
    e += kStep * (v * std::sin(psi) + vyr * std::cos(psi));
    psi += kStep * (r - kappa * s_dot);
    ds += kStep * s_dot;
    const double front = e + vehicle_.wheelbase * std::sin(psi);
    if (std::max(std::abs(e), std::abs(front)) > bound) return (k + 1) * kStep;
  }
  return std::numeric_limits<double>::infinity();
}

ControlAction SafetyShield::Filter(const TrackingState& state, const ControlAction& command) {
  ++steps_;
  const bool unsafe = std::isfinite(TimeToLeaveLane(state, command.steer));
  if (!active_ && unsafe) {
    active_ = true;
    safe_s_ = 0.0;
    ++interventions_;
    if (fallback_) fallback_->Reset();
  } else if (active_) {
    safe_s_ = unsafe ? 0.0 : safe_s_ + state.dt;
    if (safe_s_ >= params_.return_after - 1e-9) active_ = false;
  }
  ControlAction out = command;
  if (active_ && estimate_.identified()) {
    // Built for the estimate, and rebuilt as it changes, also while it drives.
    const ActuatorParams& a = estimate_.estimate();
    if (!fallback_ || a.lag != fallback_actuator_.lag || a.delay != fallback_actuator_.delay) {
      fallback_ = make_fallback_(a);
      fallback_actuator_ = a;
    }
    out = fallback_->Act(state);
  } else if (active_) {
    // The actuator not known yet: a model-based fallback told the wrong one oscillates, so the recovery
    // steers, with a lookahead long enough for a wheel several times slower than the one assumed.
    out.steer = Recovery(LocalReference(state), 0.0, state.l, state.dtheta, dynamic_ ? state.v_lat : 0.0,
                         std::max(state.v, 0.1), kUnknownLookaheadTime);
  }

  bool braked = false;
  const double closing = state.v - state.leader_speed;
  if (std::isfinite(state.leader_gap) && closing > 0 && state.leader_gap < params_.ttc * closing) {
    const double room = std::max(0.1, state.leader_gap - params_.min_gap);
    const double cap = std::max(-vehicle_.max_decel, -closing * closing / (2 * room));
    if (cap < out.accel) {
      out.accel = cap;
      braked = true;
    }
  }
  if (braked && !braking_) ++interventions_;
  braking_ = braked;
  if (active_ || braked) ++fallback_steps_;

  estimate_.Add(state.t, state.steer, out.steer);
  sent_.push_back({state.t, out.steer});
  while (!sent_.empty() && sent_.front().t < state.t - kInFlight) sent_.pop_front();
  return out;
}

}  // namespace ft
