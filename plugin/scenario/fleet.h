#pragma once
// Several controlled egos in one SUMO simulation: each with its own route reference, vehicle model,
// actuator and metrics (an Episode in shared mode), all placed before one SUMO step. An ego whose episode
// ends (route end, collision, off road, time limit) is taken out and re-inserted on a new route while the
// simulation goes on: no Simulation::load per episode, so SUMO's step is shared by every ego.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <memory>
#include <vector>

#include "plugin/scenario/episode.h"
#include "plugin/scenario/route_prefetch.h"

namespace ft {

/// What one ego saw in the last step.
struct FleetObservation {
  bool driving = false;  ///< in SUMO and driving: `step.state` is its state, an action for it is applied next
  bool ended = false;    ///< this step ended its episode (`step` is the last one); it is being re-inserted
  EpisodeStep step;
};

class Fleet {
 public:
  /// `egos` egos of the scenario's `ego:`, or (egos = 0) the scenario's `egos:` (one ego when it has none).
  /// Each life drives the route drawn for its own seed when the route is random; egos on one fixed route
  /// queue at its start. SUMO starts at Reset(). `max_speed` (m/s, 0 = the desired speed) is the fastest
  /// desired speed a life may be given (before_insert), which the egos' vTypes must allow.
  Fleet(Session& session, const Scenario& scenario, int egos, const EpisodeOptions& options, double max_speed = 0.0);
  /// Called before each life of ego i is inserted with that life's seed: e.g. to set its conditions
  /// (Episode::SetConditions) for domain randomisation.
  void set_before_insert(std::function<void(int ego, std::uint64_t seed, Episode& episode)> f) { before_insert_ = std::move(f); }
  /// false: an ego whose episode ended stays out (a `run` drives each ego once).
  void set_reinsert(bool reinsert) { reinsert_ = reinsert; }
  /// True while some ego is driving or waiting to be inserted.
  bool any_active() const;

  /// Loads the scenario in SUMO with `seed` (generated traffic for the whole duration), adds every ego and
  /// steps SUMO once.
  std::vector<FleetObservation> Reset(std::uint64_t seed);
  /// Applies `actions[i]` to every driving ego i (others' are ignored), steps SUMO once, and re-inserts the
  /// egos whose episode ended.
  std::vector<FleetObservation> Step(const std::vector<ControlAction>& actions);

  /// Step() with a controller per ego: each driving ego's acts on its last state, and the controller of an
  /// ego whose episode just ended (by itself or by End) is reset for its next life.
  std::vector<FleetObservation> StepWith(std::vector<std::unique_ptr<Controller>>& controllers);
  /// Ends ego i's episode now (as a time limit would; its metrics go to finished()) and re-inserts it. The
  /// caller resets its own controller for that ego.
  void End(int i);

  int size() const { return static_cast<int>(egos_.size()); }
  Episode& ego(int i) { return *egos_[static_cast<size_t>(i)]; }
  const Episode& ego(int i) const { return *egos_[static_cast<size_t>(i)]; }
  /// Metrics of every episode that ended since Reset or the last TakeFinished, in the order they ended.
  const std::vector<Metrics>& finished() const { return finished_; }
  /// Hands them over and forgets them (a long run that kept them all would grow without bound).
  std::vector<Metrics> TakeFinished() { return std::exchange(finished_, {}); }
  /// Ego steps driven (sum over egos) since Reset.
  long ego_steps() const { return ego_steps_; }
  /// Simulation time, s.
  double time() const { return session_.Time(); }

 private:
  std::uint64_t SeedFor(int ego, long life) const;
  void Reinsert(int i);
  void Insert(int i, std::uint64_t seed);

  Session& session_;
  Scenario scenario_;
  EpisodeOptions options_;
  std::shared_ptr<const NetFile> net_;  // parsed once, shared by every ego
  SumoNet sumo_net_;
  GeneratedTraffic traffic_;
  std::vector<std::unique_ptr<Episode>> egos_;
  std::vector<FleetObservation> last_;
  std::vector<ControlAction> actions_;  ///< StepWith's, kept across steps
  std::vector<long> lives_;
  std::vector<Metrics> finished_;
  std::map<std::vector<std::string>, std::string> routes_;  ///< route windows added to SUMO, by edges
  std::uint64_t seed_ = 0;
  long ego_steps_ = 0;
  std::vector<VehicleTypeSpec> types_;  ///< one per ego
  bool reinsert_ = true;
  std::function<void(int, std::uint64_t, Episode&)> before_insert_;
  std::unique_ptr<RouteWorker> route_worker_ = std::make_unique<RouteWorker>();  ///< the egos' next routes
};

}  // namespace ft
