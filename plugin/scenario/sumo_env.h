#pragma once
// The learning environment over SUMO: episodes drawn from a list of scenarios, with the desired speed and
// the steering actuator randomised per episode; the action is the learned steering residual on its base
// (LearnedActionMap), the observation the Frenet or Cartesian one, the reward the Episode's.

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "plugin/scenario/ego_conditions.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/fleet.h"
#include "policy/learned/action_map.h"
#include "policy/learned/observation.h"
#include "policy/learning/environment.h"

namespace ft {

class Rng;

/// Decides the seed an episode (or a fleet's simulation) really runs with, given the one asked for; `train`
/// uses it to drive another episode in place of one SUMO died in (see plugin/training/sumo_aborts.h).
using SeedFilter = std::function<std::uint64_t(std::uint64_t)>;

class SumoEnvironment final : public Environment {
 public:
  /// `plant` overrides each scenario's ego.plant; `action` what the actions mean.
  SumoEnvironment(Session& session, const std::vector<Scenario>& scenarios, ObservationKind kind,
                  const EgoConditionRanges& randomisation, const RewardWeights& reward,
                  std::optional<VehicleModel::Kind> plant = std::nullopt,
                  ResidualAction action = {});
  int obs_dim() const override { return ObservationSize(kind_); }
  int act_dim() const override { return 1; }
  /// An episode of a scenario drawn by the seed.
  Eigen::VectorXd Reset(std::uint64_t seed) override;
  /// An episode of scenario `index` (the evaluation runs each scenario once this way).
  Eigen::VectorXd ResetScenario(size_t index, std::uint64_t seed);
  EnvStep Step(const Eigen::VectorXf& action) override;
  /// The episode now running (for its metrics).
  Episode& current() { return *episodes_[current_]; }
  void set_seed_filter(SeedFilter filter) { filter_ = std::move(filter); }

 private:
  ObservationKind kind_;
  EgoConditionRanges rand_;
  std::vector<std::unique_ptr<Episode>> episodes_;
  SeedFilter filter_;
  Eigen::VectorXd Start(size_t index, Rng& rng, std::uint64_t seed);

  size_t current_ = 0;
  TrackingState state_;
  ResidualAction action_;
  std::optional<LearnedActionMap> map_;  ///< the episode's, for its ego's vehicle and actuator
};

/// The same task with `egos` egos in one SUMO (a Fleet per scenario): each life of each ego has its own
/// conditions drawn by its seed; an ego whose episode ended is re-inserted on a new route while the others
/// drive on. A simulation is one scenario, drawn by the reset's seed, and expires when its generated
/// traffic does (the scenario's duration).
class SumoFleetEnvironment final : public VectorEnvironment {
 public:
  SumoFleetEnvironment(Session& session, const std::vector<Scenario>& scenarios, ObservationKind kind,
                       const EgoConditionRanges& randomisation, const RewardWeights& reward,
                       std::optional<VehicleModel::Kind> plant, int egos,
                       ResidualAction action = {});
  // The fleets' insertion hooks hold `this`.
  SumoFleetEnvironment(const SumoFleetEnvironment&) = delete;
  SumoFleetEnvironment& operator=(const SumoFleetEnvironment&) = delete;
  int size() const override { return egos_; }
  int obs_dim() const override { return ObservationSize(kind_); }
  int act_dim() const override { return 1; }
  const std::vector<VecSlot>& Reset(std::uint64_t seed) override;
  const std::vector<VecSlot>& Step(const std::vector<Eigen::VectorXf>& actions) override;
  bool expired() const override;
  /// What the last Reset or Step returned.
  const std::vector<VecSlot>& slots() const { return slots_; }
  void set_seed_filter(SeedFilter filter) { filter_ = std::move(filter); }
  /// The simulation now running.
  Fleet& current() { return *fleets_[current_]; }

 private:
  const std::vector<VecSlot>& Take(const std::vector<FleetObservation>& seen);

  ObservationKind kind_;
  EgoConditionRanges rand_;
  int egos_;
  std::vector<std::unique_ptr<Fleet>> fleets_;
  SeedFilter filter_;
  size_t current_ = 0;
  bool started_ = false;
  std::vector<TrackingState> state_;
  std::vector<VecSlot> slots_;
  std::vector<ControlAction> controls_;
  ResidualAction action_;
  std::vector<std::optional<LearnedActionMap>> maps_;  ///< per ego, made when its life begins
};

}  // namespace ft
