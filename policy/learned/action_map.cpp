#include "policy/learned/action_map.h"

#include <algorithm>

#include "policy/classic/mpc.h"
#include "policy/learned/learned_controller.h"

namespace ft {

std::string ResidualBaseName(ResidualBase base) {
  return base == ResidualBase::kMpcDynamic ? "mpc_dynamic" : "feedforward";
}

double ResidualRange(ResidualBase base) { return base == ResidualBase::kMpcDynamic ? 0.05 : kResidualSteer; }

LearnedActionMap::LearnedActionMap(ResidualAction action, const VehicleParams& vehicle, const ActuatorParams& told,
                                   const TyreParams& car)
    : action_(action), vehicle_(vehicle), told_(told), car_(car) {
  if (action_.base == ResidualBase::kMpcDynamic) estimate_ = std::make_unique<ActuatorEstimate>(told_, vehicle_);
}

LearnedActionMap::LearnedActionMap(LearnedActionMap&&) noexcept = default;
LearnedActionMap& LearnedActionMap::operator=(LearnedActionMap&&) noexcept = default;
LearnedActionMap::~LearnedActionMap() = default;

void LearnedActionMap::Reset() {
  mpc_.reset();
  if (estimate_) estimate_->Reset();
}

ControlAction LearnedActionMap::Map(float a, const TrackingState& s) {
  if (action_.base == ResidualBase::kFeedForward) return MapLearnedAction(a, s, vehicle_);
  // Rebuilt as the estimate moves, so the base is the MPC for the actuator the car has.
  const ActuatorParams& want = estimate_->identified() ? estimate_->estimate() : told_;
  if (!mpc_ || want.lag != built_for_.lag || want.delay != built_for_.delay) {
    mpc_ = std::make_unique<Mpc>(ControllerConfig{vehicle_, want, car_}, MpcGains(), ErrorModel::kDynamic);
    built_for_ = want;
  }
  const ControlAction base = mpc_->Act(s);
  ControlAction c = base;
  c.steer = std::clamp(base.steer + static_cast<double>(std::clamp(a, -1.0f, 1.0f)) * action_.Range(),
                       -vehicle_.max_steer, vehicle_.max_steer);
  mpc_->Sent(s.t, c.steer);
  estimate_->Add(s.t, s.steer, c.steer);
  return c;
}

}  // namespace ft
