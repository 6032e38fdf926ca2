#include "plugin/scenario/sumo_env.h"

#include "policy/common/errors.h"
#include "policy/learning/components.h"
#include "policy/learning/learned_controller.h"

namespace ft {

SumoEnvironment::SumoEnvironment(Session& session, const std::vector<Scenario>& scenarios, ObservationKind kind,
                                 const Randomisation& randomisation, const RewardWeights& reward,
                                 std::optional<VehicleModel::Kind> plant)
    : kind_(kind), rand_(randomisation) {
  EpisodeOptions o;
  o.reward = reward;
  o.plant = plant;
  for (const Scenario& s : scenarios) episodes_.push_back(std::make_unique<Episode>(session, s, o));
}

Eigen::VectorXd SumoEnvironment::Reset(std::uint64_t seed) {
  Rng rng(seed);
  const auto index = static_cast<size_t>(rng.Below(episodes_.size()));
  return Start(index, rng, seed);
}

Eigen::VectorXd SumoEnvironment::ResetScenario(size_t index, std::uint64_t seed) {
  if (index >= episodes_.size()) {
    throw InputError("scenario index " + std::to_string(index) + ": expected below " + std::to_string(episodes_.size()));
  }
  Rng rng(seed);
  (void)rng.Below(episodes_.size());  // the same draws after it as Reset(seed) makes
  return Start(index, rng, seed);
}

Eigen::VectorXd SumoEnvironment::Start(size_t index, Rng& rng, std::uint64_t seed) {
  current_ = index;
  Episode& e = *episodes_[current_];
  const auto draw = [&](std::pair<double, double> range, double own) {
    return range.first < 0 || (range.first == 0 && range.second == 0)
               ? own
               : range.first + (range.second - range.first) * rng.Uniform();
  };
  const ActuatorParams own = e.scenario().ego.actuator;
  e.SetConditions(draw(rand_.speed, e.scenario().ego.speed), {draw(rand_.lag, own.lag), draw(rand_.delay, own.delay)});
  const EpisodeStep first = e.Reset(seed);
  state_ = first.state;
  Eigen::VectorXd obs;
  BuildObservation(kind_, state_, &obs);
  return obs;
}

EnvStep SumoEnvironment::Step(const Eigen::VectorXf& action) {
  Episode& e = *episodes_[current_];
  const EpisodeStep st = e.Step(MapLearnedAction(action(0), state_, e.scenario().ego.vehicle));
  state_ = st.state;
  EnvStep out;
  BuildObservation(kind_, st.state, &out.obs);
  out.reward = st.reward;
  out.terminated = st.terminated;
  out.truncated = st.truncated;
  return out;
}

}  // namespace ft
