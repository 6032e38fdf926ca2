#include "plugin/scenario/sumo_env.h"

#include "common/errors.h"
#include "policy/learned/learned_controller.h"
#include "policy/learning/components.h"

namespace ft {
namespace {

// Draws the episode's desired speed and steering actuator from `ranges` (each scenario's own where a range
// is unset) and sets them on `e`.
void DrawConditions(const EgoConditionRanges& ranges, Rng& rng, Episode& e) {
  const auto [speed, actuator] = ranges.Draw(rng, e.scenario().ego.speed, e.scenario().ego.actuator);
  e.SetConditions(speed, actuator);
}

}  // namespace

SumoEnvironment::SumoEnvironment(Session& session, const std::vector<Scenario>& scenarios, ObservationKind kind,
                                 const EgoConditionRanges& randomisation, const RewardWeights& reward,
                                 std::optional<VehicleModel::Kind> plant, ResidualAction action)
    : kind_(kind), rand_(randomisation), action_(action) {
  EpisodeOptions o;
  o.reward = reward;
  o.conditions.plant = plant;
  for (const Scenario& s : scenarios) episodes_.push_back(std::make_unique<Episode>(session, s, o));
}

Eigen::VectorXd SumoEnvironment::Reset(std::uint64_t seed) {
  if (filter_) seed = filter_(seed);
  Rng rng(seed);
  const auto index = static_cast<size_t>(rng.Below(episodes_.size()));
  return Start(index, rng, seed);
}

Eigen::VectorXd SumoEnvironment::ResetScenario(size_t index, std::uint64_t seed) {
  if (index >= episodes_.size()) {
    throw InputError("scenario index " + std::to_string(index) + ": expected below " + std::to_string(episodes_.size()));
  }
  if (filter_) seed = filter_(seed);
  Rng rng(seed);
  (void)rng.Below(episodes_.size());  // the same draws after it as Reset(seed) makes
  return Start(index, rng, seed);
}

Eigen::VectorXd SumoEnvironment::Start(size_t index, Rng& rng, std::uint64_t seed) {
  current_ = index;
  Episode& e = *episodes_[current_];
  DrawConditions(rand_, rng, e);
  map_.emplace(action_, e.scenario().ego.vehicle, e.scenario().ego.actuator, PlantCar(e.plant()));
  const EpisodeStep first = e.Reset(seed);
  state_ = first.state;
  Eigen::VectorXd obs;
  BuildObservation(kind_, state_, &obs);
  return obs;
}

EnvStep SumoEnvironment::Step(const Eigen::VectorXf& action) {
  Episode& e = *episodes_[current_];
  const EpisodeStep st = e.Step(map_->Map(action(0), state_));
  state_ = st.state;
  EnvStep out;
  BuildObservation(kind_, st.state, &out.obs);
  out.reward = st.reward;
  out.terminated = st.terminated;
  out.truncated = st.truncated;
  return out;
}

SumoFleetEnvironment::SumoFleetEnvironment(Session& session, const std::vector<Scenario>& scenarios,
                                           ObservationKind kind, const EgoConditionRanges& randomisation,
                                           const RewardWeights& reward, std::optional<VehicleModel::Kind> plant,
                                           int egos, ResidualAction action)
    : kind_(kind), rand_(randomisation), egos_(egos), action_(action) {
  if (egos < 1) throw InputError("egos: expected at least 1, got " + std::to_string(egos));
  EpisodeOptions o;
  o.reward = reward;
  o.conditions.plant = plant;
  const double max_speed = rand_.speed ? rand_.speed->second : 0.0;
  for (const Scenario& s : scenarios) {
    fleets_.push_back(std::make_unique<Fleet>(session, s, egos, o, max_speed));
    fleets_.back()->set_before_insert([this](int, std::uint64_t seed, Episode& e) {
      Rng rng(seed);
      DrawConditions(rand_, rng, e);
    });
  }
  state_.resize(static_cast<size_t>(egos));
  slots_.resize(static_cast<size_t>(egos));
  controls_.resize(static_cast<size_t>(egos));
  maps_.resize(static_cast<size_t>(egos));
}

const std::vector<VecSlot>& SumoFleetEnvironment::Reset(std::uint64_t seed) {
  if (filter_) seed = filter_(seed);
  Rng rng(seed);
  current_ = static_cast<size_t>(rng.Below(fleets_.size()));
  for (VecSlot& slot : slots_) slot = VecSlot{};
  started_ = true;
  return Take(fleets_[current_]->Reset(seed));
}

const std::vector<VecSlot>& SumoFleetEnvironment::Step(const std::vector<Eigen::VectorXf>& actions) {
  if (!started_) throw RuntimeFailure("SumoFleetEnvironment::Step before Reset");
  Fleet& fleet = *fleets_[current_];
  for (size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].acts) controls_[i] = maps_[i]->Map(actions.at(i)(0), state_[i]);
  }
  return Take(fleet.Step(controls_));
}

const std::vector<VecSlot>& SumoFleetEnvironment::Take(const std::vector<FleetObservation>& seen) {
  Fleet& fleet = *fleets_[current_];
  for (size_t i = 0; i < slots_.size(); ++i) {
    VecSlot& slot = slots_[i];
    const FleetObservation& o = seen[i];
    slot.stepped = slot.acts;  // it acted in this step: o.step is the outcome
    if (slot.stepped) {
      BuildObservation(kind_, o.step.state, &slot.step.obs);
      slot.step.reward = o.step.reward;
      slot.step.terminated = o.step.terminated;
      slot.step.truncated = o.step.truncated;
    }
    const bool begins = o.driving && !slot.acts;  // a new life: it did not drive the step before
    slot.acts = o.driving;
    if (begins) {
      const Episode& ego = fleet.ego(static_cast<int>(i));
      maps_[i].emplace(action_, ego.scenario().ego.vehicle, ego.scenario().ego.actuator, PlantCar(ego.plant()));
    }
    if (slot.acts) {
      state_[i] = o.step.state;
      if (slot.stepped) slot.obs = slot.step.obs;
      else BuildObservation(kind_, o.step.state, &slot.obs);
    }
  }
  return slots_;
}

bool SumoFleetEnvironment::expired() const {
  if (!started_) return true;
  const Fleet& f = *fleets_[current_];
  const Scenario& s = f.ego(0).scenario();
  return f.time() >= s.EffectiveDuration() - s.step_length - 1e-9;
}

}  // namespace ft
