#pragma once
// One co-simulated episode: SUMO runs the background traffic, FrenetTrack's vehicle model moves the ego
// (moveToXY with keepRoute 2, front bumper and SUMO angle, true speed fed back), and each step yields the
// tracking state, reward and termination. This is both `frenettrack run`'s loop and the learning
// environment over SUMO.
//
// Step order: the controller's action goes through the vehicle model to t + dt; the ego is placed there;
// SUMO steps to t + dt; collisions and the neighbours are read; the new tracking state is built.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "plugin/scenario/ego_conditions.h"
#include "plugin/scenario/net_file.h"
#include "plugin/scenario/plain_run.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/scenario/scenario.h"
#include "plugin/scenario/sumo_net.h"
#include "plugin/scenario/traffic_sensor.h"
#include "plugin/sumo/session.h"
#include "plugin/tracking/metrics.h"
#include "plugin/tracking/reward.h"
#include "plugin/tracking/state_builder.h"
#include "plugin/vehicle/vehicle_model.h"
#include "policy/safety/shield.h"

namespace ft {

class RouteDraw;
class RouteWorker;

struct EpisodeOptions {
  EgoConditions conditions;  ///< overrides of the scenario's ego speed, actuator and plant
  RewardWeights reward;
  double neighbour_range = 100.0;  ///< m around the ego that SUMO reports
  std::string ego_id = "ego";
  std::vector<std::string> extra_sumo_args;  ///< e.g. --fcd-output for recordings
  bool gui = false;  ///< the session is sumo-gui's: draw the reference, follow the ego, colour it by its error
  /// SUMO runs for a Fleet of egos: Insert() and Act()/Sense() around its steps, never Reset() (no load).
  bool shared = false;
  /// The scenario's net already parsed (a Fleet's egos share one); loaded from scenario.net when null.
  std::shared_ptr<const NetFile> net;
  /// --shield: the safety shield on (with the scenario's `shield:` settings, else the defaults); a scenario
  /// with `shield:` has it on anyway.
  bool shield = false;
  TyreParams car;  ///< the car the shield's fallback and prediction assume (run/eval --car)
};

struct EpisodeStep {
  TrackingState state;
  double reward = 0.0;
  bool terminated = false;  ///< collision, off road, ego removed: the Bellman target stops here
  bool truncated = false;   ///< route end, time limit: not terminal states (the target bootstraps)
  std::string reason;       ///< "route end", "collision", "off road", "time limit", "stuck", "ego removed"
  bool off_lane = false;
  TrafficContext traffic;
};

class Episode {
 public:
  /// Reads the net and builds the route reference once; SUMO starts at the first Reset().
  Episode(Session& session, const Scenario& scenario, const EpisodeOptions& options);

  /// Changes the desired speed and the ego's real actuator for the next Reset (domain randomisation).
  void SetConditions(double speed, const ActuatorParams& actuator);
  /// Loads the scenario in SUMO with `seed`, inserts the ego and returns the first state.
  EpisodeStep Reset(std::uint64_t seed);
  /// What every Reset needs first and then keeps (SUMO's thinned copy of the net), made now: before runs in
  /// forked children (eval, tune), so that they share it instead of each making its own.
  void Prepare();
  EpisodeStep Step(const ControlAction& action);
  /// A replay step: the ego is put at `next` (a recorded state) instead of being driven by the model.
  EpisodeStep StepTo(const VehicleState& next);

  // In a shared simulation (EpisodeOptions::shared), around the Fleet's SUMO steps: Act before, Sense after.
  /// Adds the ego (SUMO id `ego_id`.N for its N-th life) on the route for `seed`, of vType `type` (already
  /// in SUMO); SUMO inserts it when there is room, which Inserted() tells after a step.
  /// `routes` (kept by the caller for the simulation's life) maps route windows to the SUMO routes already
  /// added for them: SUMO never frees a route added by TraCI, so lives reuse them.
  void Insert(std::uint64_t seed, const VehicleTypeSpec& type,
              std::map<std::vector<std::string>, std::string>* routes);
  /// After a SUMO step: true once SUMO has inserted the ego, with its first state in `first`.
  bool Inserted(EpisodeStep* first);
  bool pending() const { return pending_; }
  /// A fresh simulation (a Fleet's Reset): lives are numbered from 1 again, so the SUMO ids, and with them
  /// SUMO's order of vehicles, depend only on the simulation's own history.
  void BeginSimulation() { lives_ = 0; }
  /// Takes the ego out of SUMO (after its episode ended, before the next Insert).
  void Remove();
  void Act(const ControlAction& action);
  EpisodeStep Sense();
  const std::string& sumo_id() const { return vid_; }
  /// Starts drawing, on `worker`'s thread, the random route of a later Insert(seed); that Insert takes it
  /// (the same route and reference it would draw itself). Nothing when the scenario's route is fixed.
  void PrefetchRoute(std::uint64_t seed, RouteWorker& worker);
  /// The vType the ego uses (SUMO's copy of its default car with the ego's size).
  VehicleTypeSpec EgoType(const std::string& id) const;

  const RouteReference& reference() const { return reference_; }
  const VehicleState& vehicle() const { return vehicle_->state(); }
  const FrenetState& frenet() const { return builder_->rear_frenet(); }
  /// Metrics so far (identity, outcome and timings included).
  Metrics CurrentMetrics() const;
  double target_speed() const { return speed_; }
  /// Background vehicles in the route file `traffic:` wrote for this episode (0 without it).
  long generated_vehicles() const { return traffic_.vehicles(); }
  VehicleModel::Kind plant() const { return options_.conditions.PlantOr(scenario_.ego.plant); }
  const ActuatorParams& plant_actuator() const { return actuator_; }
  const Scenario& scenario() const { return scenario_; }
  /// The command the car was sent in the last step: the controller's, or the shield's where it took over.
  const ControlAction& last_command() const { return prev_action_; }
  double step_length() const { return scenario_.step_length; }
  long steps() const { return steps_; }
  long collisions() const { return collisions_; }  ///< so far in this episode

 private:
  /// The step's observation: traffic, state, reward, termination (and the GUI colour), from SUMO's answer.
  EpisodeStep Observe(bool first);
  /// The traffic around the ego (leader, a closed junction as a stopped leader) into `out` and `s`.
  void SenseTraffic(bool first, TrackingState* s, EpisodeStep* out);
  /// Adds the step to the metrics and returns its reward.
  double AccountStep(const TrackingState& s, bool off_lane, bool off_road, bool collision);
  /// Why the episode ends here, if it does.
  void DecideEnd(bool first, const TrackingState& s, bool collision, bool off_road, EpisodeStep* out);
  /// Gives SUMO the ego's pose for this step: by lane where SUMO can (the placement itself then comes after
  /// SUMO's step, FinishPlacement), else by moveToXY (applied during the step).
  void PlaceEgo();
  void FinishPlacement();
  /// SUMO took the ego out in the last step (it arrived, or was removed).
  bool EgoLeftSumoThisStep();
  struct LanePlacement {
    const LaneSpan* span = nullptr;
    double pos = 0.0, pos_lat = 0.0, error = 0.0;
  };
  /// The lane, lane position and lateral offset SUMO needs to draw the front bumper at `front`, on the
  /// reference's lane at s_front (or a neighbouring piece where that one cannot express it).
  std::optional<LanePlacement> LanePlacementFor(const Eigen::Vector2d& front, double s_front);
  /// How far SUMO moves the ego along its lanes in the step to reach `p` from where it is now (its lane
  /// and the next ones of the reference); nullopt when `p` is not ahead on those (a lane change, a jump).
  std::optional<double> DriveDistance(const LanePlacement& p);
  const LaneGeometry& SumoLane(const std::string& lane_id);
  /// The SUMO route the ego carries from route edge k: a short window ahead, so that moveToXY, which maps
  /// onto the route's edges, can never pick another lap or the other branch of an overpass.
  std::vector<std::string> RouteWindow(int k) const;
  /// Compares SUMO's idea of the ego with our s and moves the route window along.
  void CheckEgoInSumo(const NearbyVehicle& self, double s_front);
  /// Builds the reference and what depends on it for the scenario's current route.
  void BuildReference(std::optional<RouteReference> built = std::nullopt);
  void FindSelfCrossings();
  /// A fresh random route (and reference) for `seed`, when the scenario draws its route.
  void DrawRoute(std::uint64_t seed);
  /// Adds the route window and the ego vehicle to SUMO; sets the model at the start of the route.
  void AddEgo(const std::string& route_id, const std::string& type_id, bool add_route = true);
  /// Once SUMO has the ego: subscriptions, counters, the first observation.
  EpisodeStep Start();

  Session& session_;
  Scenario scenario_;
  EpisodeOptions options_;
  double speed_;
  ActuatorParams actuator_;
  std::shared_ptr<const NetFile> net_;  // shared by a fleet's egos
  RouteReference reference_;
  TrafficSensor sensor_;  // leaders, gaps and right of way along reference_
  GeneratedTraffic traffic_;
  SumoNet sumo_net_;
  std::unique_ptr<StateBuilder> builder_;
  std::unique_ptr<VehicleModel> vehicle_;
  std::unique_ptr<SafetyShield> shield_;  // null when off
  TrackingState observed_;                // the last observation's state: what the shield judges a command in
  std::shared_ptr<RouteDraw> next_route_;  // PrefetchRoute's draw, until an Insert takes it
  /// Stretches of the reference (s from, s to) that pass within a few metres of an edge the route drove
  /// earlier (an overpass over its own route): SUMO's route matching also searches the passed edges.
  std::vector<std::pair<double, double>> self_crossings_;
  bool NearSelfCrossing(double s) const;
  void SnapToLane(const LaneSpan& span, double* x, double* y) const;
  std::unordered_map<std::string, LaneGeometry> sumo_lanes_;  // lane id -> SUMO's shape and length, fetched once
  std::optional<LanePlacement> pending_placement_;              // to be done after SUMO's step
  std::optional<LanePlacement> placed_;                         // done after this step, for CheckEgoInSumo
  struct Drive {
    LanePlacement target;
    Eigen::Vector2d front;
  };
  std::optional<Drive> drive_;  // the pose SUMO's own step is to bring the ego to, checked after it
  NearbyVehicle sumo_ego_;      // SUMO's ego after the last step (lane, lane position, x, y)
  long lane_placements_ = 0, xy_placements_ = 0, lane_drives_ = 0;
  bool speed_set_ = false;  // SUMO holds the speed a placement by lane gave (setSpeed) until released
  MetricsAccumulator acc_;
  ControlAction prev_action_;
  std::uint64_t seed_ = 0;
  int window_start_ = 0;
  long ego_jumps_ = 0, insertion_collisions_ = 0, junction_stops_ = 0;
  bool waiting_at_junction_ = false;
  double sumo_s_err_ = 0.0, insertion_wait_ = 0.0;
  // s standing (below SUMO's halting speed), in all and since the ego last moved: SUMO teleports a vehicle
  // that stands for its time-to-teleport, so the episode ends as stuck before that.
  double wait_s_ = 0.0, standing_s_ = 0.0;
  // What held the ego at this step, and its standing by that.
  StopCause hold_ = StopCause::kNone;
  double wait_signal_s_ = 0.0, wait_right_of_way_s_ = 0.0, wait_traffic_s_ = 0.0;
  double teleport_s_;  // the scenario's TimeToTeleport(), read from its sumo_args once
  long steps_ = 0, collisions_ = 0;
  double min_ttc_ = 1e300;
  bool completed_ = false, done_ = false, pending_ = false;
  std::string vid_;  ///< the ego's SUMO id for this life
  long lives_ = 0;
  double insert_time_ = 0.0, start_s_ = 0.0;
  VehicleState start_state_;
  double t0_ = 0.0, prev_s_ = 0.0, prev_lat_ = 0.0, prev_steer_ = 0.0;
  double sumo_s_ = 0.0, control_s_ = 0.0, wall0_ = 0.0;
};

}  // namespace ft

namespace ft {

struct RunOutcome {
  Metrics metrics;
  std::string reason;  ///< why the episode ended
};

/// Called after each step with the step and the command that led to it (what the car was sent: with the
/// shield on, its command where it took over, so recordings hold what moved the car).
using StepObserver = std::function<void(const EpisodeStep&, const ControlAction&)>;

/// Drives one whole episode with `controller`; the metrics carry the controller's name.
RunOutcome RunEpisode(Episode& episode, Controller& controller, std::uint64_t seed,
                      const StepObserver& observer = nullptr);

}  // namespace ft
