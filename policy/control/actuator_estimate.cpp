#include "policy/control/actuator_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "policy/control/steering_actuator.h"

namespace ft {
namespace {

constexpr size_t kWindow = 40;    // samples (4 s at 10 Hz): several swings of the wheel in a curve
constexpr size_t kLead = 7;       // samples replayed before the first compared one: commands still in flight
constexpr size_t kMinSamples = kLead + 5;  // the first fit, after 1.2 s: a fallback needs the estimate soon
constexpr long kRefitEvery = 3;   // samples, until identified: the fallback needs the estimate early
constexpr long kRefitAfter = 10;  // samples, once identified: the actuator changes slowly if at all
constexpr double kGrid = 0.05;    // s
constexpr int kLags = 21;         // 0 .. 1.0 s
constexpr int kDelays = 13;       // 0 .. 0.6 s (under kLead samples at 10 Hz)
constexpr int kSubsteps = 10;     // per sample, as the plant's 10 ms
constexpr double kMinSwing = 0.01;  // rad the wheel must move in the window for the fit to tell

}  // namespace

ActuatorEstimate::ActuatorEstimate(const ActuatorParams& prior, const VehicleParams& vehicle)
    : prior_(prior), estimate_(prior), vehicle_(vehicle) {}

void ActuatorEstimate::Reset() {
  window_.clear();
  estimate_ = prior_;
  since_fit_ = 0;
  identified_ = false;
}

void ActuatorEstimate::Add(double t, double angle, double command) {
  window_.push_back({t, angle, command});
  if (window_.size() > kWindow) window_.pop_front();
  if (window_.size() >= kMinSamples && ++since_fit_ >= (identified_ ? kRefitAfter : kRefitEvery)) {
    since_fit_ = 0;
    Fit();
  }
}

double ActuatorEstimate::Cost(const ActuatorParams& candidate) const {
  SteeringActuator a(candidate, vehicle_);
  a.Reset(window_[kLead].angle);
  for (size_t i = 0; i <= kLead; ++i) a.Command(window_[i].t, window_[i].command);
  double cost = 0.0;
  for (size_t i = kLead; i + 1 < window_.size(); ++i) {
    const double h = (window_[i + 1].t - window_[i].t) / kSubsteps;
    for (int k = 0; k < kSubsteps; ++k) a.Advance(window_[i].t + k * h, h);
    const double e = a.angle() - window_[i + 1].angle;
    cost += e * e;
    a.Command(window_[i + 1].t, window_[i + 1].command);
  }
  return cost;
}

void ActuatorEstimate::Fit() {
  const auto [lo, hi] = std::minmax_element(window_.begin() + kLead, window_.end(),
                                            [](const Sample& a, const Sample& b) { return a.angle < b.angle; });
  if (hi->angle - lo->angle < kMinSwing) return;  // a held wheel fits any actuator
  // Every other grid point, then the eight around the best of those: a third of the full grid's replays.
  double best = std::numeric_limits<double>::infinity();
  int best_l = 0, best_d = 0;
  const auto consider = [&](int l, int d) {
    if (l < 0 || l >= kLags || d < 0 || d >= kDelays) return;
    const double cost = Cost(ActuatorParams{l * kGrid, d * kGrid});
    if (cost < best || (cost == best && (d < best_d || (d == best_d && l < best_l)))) {
      best = cost;
      best_l = l;
      best_d = d;
    }
  };
  for (int d = 0; d < kDelays; d += 2) {
    for (int l = 0; l < kLags; l += 2) consider(l, d);
  }
  const int cl = best_l, cd = best_d;
  for (int d = cd - 1; d <= cd + 1; ++d) {
    for (int l = cl - 1; l <= cl + 1; ++l) {
      if ((l - cl) != 0 || (d - cd) != 0) consider(l, d);
    }
  }
  estimate_ = ActuatorParams{best_l * kGrid, best_d * kGrid};
  identified_ = true;
}

}  // namespace ft
