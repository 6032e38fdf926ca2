#include "policy/classic/local_reference.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"
#include "policy/control/steering_actuator.h"

namespace ft {
namespace {

double Wrap(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

LocalReference::LocalReference(const TrackingState& state) : state_(state), step_(state.preview_step) {}

LocalPoint LocalReference::At(double ds) const {
  const auto& p = state_.preview;
  const double last = horizon();
  if (ds >= last || ds <= 0.0) {
    const PreviewPoint& e = ds <= 0.0 ? p[0] : p[kPreviewPoints - 1];
    const double extra = ds <= 0.0 ? ds : ds - last;
    return {e.x + extra * std::cos(e.heading), e.y + extra * std::sin(e.heading), e.heading, e.kappa};
  }
  const int i = std::min(static_cast<int>(ds / step_), kPreviewPoints - 2);
  const double t = ds / step_ - i;
  const PreviewPoint &a = p[static_cast<size_t>(i)], &b = p[static_cast<size_t>(i) + 1];
  const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
  const double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
  const double ta_x = step_ * std::cos(a.heading), ta_y = step_ * std::sin(a.heading);
  const double tb_x = step_ * std::cos(b.heading), tb_y = step_ * std::sin(b.heading);
  LocalPoint out;
  out.x = h00 * a.x + h10 * ta_x + h01 * b.x + h11 * tb_x;
  out.y = h00 * a.y + h10 * ta_y + h01 * b.y + h11 * tb_y;
  out.heading = a.heading + t * Wrap(b.heading - a.heading);
  out.kappa = a.kappa + t * (b.kappa - a.kappa);
  return out;
}

double LocalReference::VRefAt(double ds) const {
  const auto& p = state_.preview;
  const double x = std::clamp(ds / step_, 0.0, static_cast<double>(kPreviewPoints - 1));
  const int i = std::min(static_cast<int>(x), kPreviewPoints - 2);
  const double w = x - i;
  return p[static_cast<size_t>(i)].v_ref + w * (p[static_cast<size_t>(i) + 1].v_ref - p[static_cast<size_t>(i)].v_ref);
}

LocalErrors LocalReference::Project(double x, double y, double heading, double ds_guess) const {
  double ds = ds_guess;
  LocalPoint r = At(ds);
  for (int it = 0; it < 8; ++it) {
    const double c = std::cos(r.heading), s = std::sin(r.heading);
    const double along = (x - r.x) * c + (y - r.y) * s;
    const double lat = -(x - r.x) * s + (y - r.y) * c;
    const double step = along / std::max(0.1, 1.0 - r.kappa * lat);
    ds += step;
    r = At(ds);
    if (std::abs(step) < 1e-9) break;
  }
  LocalErrors e;
  e.ds = ds;
  e.l = -(x - r.x) * std::sin(r.heading) + (y - r.y) * std::cos(r.heading);
  e.dtheta = Wrap(heading - r.heading);
  e.kappa = r.kappa;
  return e;
}

PredictedPose PredictPose(const TrackingState& state, const VehicleParams& vehicle, double horizon,
                          SteeringActuator actuator) {
  PredictedPose p;
  p.v = state.v;
  const int n = std::max(0, static_cast<int>(std::ceil(horizon / 0.01 - 1e-9)));
  const double h = n > 0 ? horizon / n : 0.0;
  double t = state.t;
  double steer = actuator.angle();
  for (int i = 0; i < n; ++i) {
    steer = actuator.Advance(t, h);
    const double k = std::tan(steer) / vehicle.wheelbase;
    const double dist = p.v * h, dth = k * dist;
    p.x += dist * std::cos(p.theta + 0.5 * dth);
    p.y += dist * std::sin(p.theta + 0.5 * dth);
    p.theta += dth;
    t += h;
  }
  p.steer = steer;
  return p;
}

}  // namespace ft
