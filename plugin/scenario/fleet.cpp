#include "plugin/scenario/fleet.h"

#include <algorithm>

#include "common/errors.h"

namespace ft {

Fleet::Fleet(Session& session, const Scenario& scenario, int egos, const EpisodeOptions& options, double max_speed)
    : session_(session),
      scenario_(scenario),
      options_(options),
      net_(std::make_shared<const NetFile>(NetFile::Load(scenario.net))) {
  if (egos < 0) throw InputError(scenario.file.string() + ": egos: expected at least 1, got " + std::to_string(egos));
  std::vector<EgoSpec> specs = scenario.egos;
  if (egos > 0) specs.assign(static_cast<size_t>(egos), scenario.ego);
  if (specs.empty()) specs.push_back(scenario.ego);
  options_.shared = true;
  options_.gui = false;
  options_.net = net_;
  for (size_t i = 0; i < specs.size(); ++i) {
    EpisodeOptions o = options_;
    o.ego_id = "ego" + std::to_string(i);
    Scenario one = scenario_;
    one.ego = specs[i];
    one.egos.clear();
    egos_.push_back(std::make_unique<Episode>(session_, one, o));
    // One vType per ego for all its lives: its speed factor must cover the ego on any route.
    VehicleTypeSpec type = egos_.back()->EgoType("ft_fleet_type" + std::to_string(i));
    type.speed_factor = EgoSpeedFactor(*net_, std::max(max_speed, options.conditions.SpeedOr(specs[i].speed)));
    types_.push_back(type);
  }
}

std::uint64_t Fleet::SeedFor(int ego, long life) const {
  // Distinct routes per ego and life, the same ones for the same fleet seed.
  return seed_ * 1000003ull + static_cast<std::uint64_t>(ego) * 7919ull + static_cast<std::uint64_t>(life) * 104729ull;
}

std::vector<FleetObservation> Fleet::Reset(std::uint64_t seed) {
  seed_ = seed;
  ego_steps_ = 0;
  finished_.clear();
  lives_.assign(egos_.size(), 0);
  last_.assign(egos_.size(), FleetObservation{});
  routes_.clear();
  traffic_.Write(scenario_, *net_, seed, scenario_.EffectiveDuration());
  std::vector<std::string> args =
      BuildSumoArgs(scenario_, seed, traffic_.path(), sumo_net_.For(scenario_.net, scenario_.sumo_shape_tolerance));
  args.insert(args.end(), options_.extra_sumo_args.begin(), options_.extra_sumo_args.end());
  session_.SetWarningLimit(scenario_.max_sumo_warnings);
  session_.Load(args);
  for (const VehicleTypeSpec& type : types_) session_.AddVehicleType(type);
  for (auto& e : egos_) e->BeginSimulation();
  for (size_t i = 0; i < egos_.size(); ++i) Insert(static_cast<int>(i), SeedFor(static_cast<int>(i), 0));
  return Step(std::vector<ControlAction>(egos_.size()));
}

void Fleet::Reinsert(int i) {
  Episode& e = *egos_[static_cast<size_t>(i)];
  e.Remove();
  if (!reinsert_) return;
  Insert(i, SeedFor(i, ++lives_[static_cast<size_t>(i)]));
}

void Fleet::Insert(int i, std::uint64_t seed) {
  Episode& e = *egos_[static_cast<size_t>(i)];
  if (before_insert_) before_insert_(i, seed, e);
  e.Insert(seed, types_[static_cast<size_t>(i)], &routes_);
  if (reinsert_) e.PrefetchRoute(SeedFor(i, lives_[static_cast<size_t>(i)] + 1), *route_worker_);
}

bool Fleet::any_active() const {
  for (size_t i = 0; i < egos_.size(); ++i) {
    if (last_[i].driving || egos_[i]->pending()) return true;
  }
  return false;
}

void Fleet::End(int i) {
  FleetObservation& o = last_.at(static_cast<size_t>(i));
  if (!o.driving) return;
  o.driving = false;
  o.ended = true;
  o.step.truncated = true;
  o.step.reason = "ended by the caller";
  finished_.push_back(egos_[static_cast<size_t>(i)]->CurrentMetrics());
  Reinsert(i);
}

std::vector<FleetObservation> Fleet::StepWith(std::vector<std::unique_ptr<Controller>>& controllers) {
  if (controllers.size() != egos_.size()) {
    throw RuntimeFailure("Fleet::StepWith: " + std::to_string(controllers.size()) + " controllers for " +
                         std::to_string(egos_.size()) + " egos");
  }
  actions_.resize(egos_.size());
  for (size_t i = 0; i < egos_.size(); ++i) {
    if (last_[i].ended) controllers[i]->Reset();
    if (last_[i].driving) actions_[i] = controllers[i]->Act(last_[i].step.state);
  }
  return Step(actions_);
}

std::vector<FleetObservation> Fleet::Step(const std::vector<ControlAction>& actions) {
  if (actions.size() != egos_.size()) {
    throw RuntimeFailure("Fleet::Step: " + std::to_string(actions.size()) + " actions for " +
                         std::to_string(egos_.size()) + " egos");
  }
  for (size_t i = 0; i < egos_.size(); ++i) {
    if (last_[i].driving) egos_[i]->Act(actions[i]);
  }
  session_.Step();
  for (size_t i = 0; i < egos_.size(); ++i) {
    Episode& e = *egos_[i];
    FleetObservation& o = last_[i];
    o.ended = false;
    if (o.driving) {
      o.step = e.Sense();
      ++ego_steps_;
      if (o.step.terminated || o.step.truncated) {
        o.driving = false;
        o.ended = true;
        finished_.push_back(e.CurrentMetrics());
        Reinsert(static_cast<int>(i));
      }
    } else if (e.pending()) {
      EpisodeStep first;
      if (e.Inserted(&first)) {
        o.driving = true;
        o.step = first;
      }
    }
  }
  return last_;
}

}  // namespace ft
