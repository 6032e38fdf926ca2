#include "plugin/scenario/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "common/errors.h"
#include "plugin/scenario/controller_choice.h"
#include "plugin/scenario/plain_run.h"
#include "plugin/scenario/route_prefetch.h"

namespace ft {
namespace {

double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

constexpr double kHaltingSpeed = 0.1;  // m/s: SUMO's, below which a vehicle's waiting time runs
constexpr double kStuckMargin = 2.0;   // s before SUMO's time-to-teleport: its count and ours differ by a step or so

}  // namespace

Episode::Episode(Session& session, const Scenario& scenario, const EpisodeOptions& options)
    : session_(session),
      scenario_(scenario),
      options_(options),
      speed_(options.conditions.SpeedOr(scenario.ego.speed)),
      actuator_(options.conditions.ActuatorOr(scenario.ego.actuator)),
      net_(options.net ? options.net : std::make_shared<const NetFile>(NetFile::Load(scenario.net))),
      sensor_(session, scenario.ego.vehicle, options.neighbour_range),
      teleport_s_(scenario.TimeToTeleport()) {
  if (!options.shared && scenario.egos.size() > 1) {
    throw InputError(scenario.file.string() + ": egos: " + std::to_string(scenario.egos.size()) +
                     " egos run with `run` and `bench cosim --egos` only so far; this command drives one ego");
  }
  if (scenario.ego.route.empty()) {
    throw InputError(scenario.file.string() + ": ego.from/ego.to: routing by SUMO happens at Reset; "
                     "give ego.route for a controlled ego");
  }
  BuildReference();
  vehicle_ = std::make_unique<VehicleModel>(plant(), scenario.ego.vehicle, actuator_);
  if (options.shield || scenario.shield) {
    const ShieldParams params = scenario.shield.value_or(ShieldParams{});
    const bool dynamic = plant() == VehicleModel::Kind::kDynamic;
    const std::string fallback = !params.fallback.empty() ? params.fallback : dynamic ? "mpc_dynamic" : "mpc";
    const VehicleParams vehicle = scenario.ego.vehicle;
    const TyreParams car = options.car;
    // The shield knows only what the controllers were told of the actuator (the scenario's), and estimates the rest.
    shield_ = std::make_unique<SafetyShield>(params, vehicle, scenario.ego.actuator, car, dynamic,
                                             [fallback, vehicle, car](const ActuatorParams& a) {
                                               return MakeNamedController(fallback, "", "", vehicle, a,
                                                                          ControllerKeys{"shield.fallback", ""}, car);
                                             });
  }
}

void Episode::BuildReference(std::optional<RouteReference> built) {
  reference_ = built ? std::move(*built)
                     : BuildRouteReference(*net_, scenario_.ego.route, scenario_.ego.lane, scenario_.ego.depart_pos,
                                           scenario_.file.string() + ": ego.route", scenario_.ReferenceFor(scenario_.ego));
  builder_ = std::make_unique<StateBuilder>(reference_.line, scenario_.ego.vehicle);
  sensor_.SetReference(reference_);
  FindSelfCrossings();
}

void Episode::SetConditions(double speed, const ActuatorParams& actuator) {
  speed_ = speed;
  actuator_ = actuator;
  vehicle_ = std::make_unique<VehicleModel>(plant(), scenario_.ego.vehicle, actuator_);
}

void Episode::DrawRoute(std::uint64_t seed) {
  std::shared_ptr<RouteDraw> ahead = std::move(next_route_);
  if (scenario_.ego.random_route && scenario_.route_seed != seed) {
    RouteReference drawn;
    if (ahead && ahead->seed() == seed) {
      const Scenario& s = ahead->Take(&drawn);
      scenario_.ego.route = s.ego.route;
      scenario_.ego.lane = s.ego.lane;
      scenario_.route_seed = s.route_seed;
    } else {
      scenario_.ResolveRoute(*net_, seed, &drawn);  // a fresh route per seed, its reference built by the check
    }
    BuildReference(drawn.spans.empty() ? std::nullopt : std::optional<RouteReference>(std::move(drawn)));
  }
}

void Episode::PrefetchRoute(std::uint64_t seed, RouteWorker& worker) {
  if (!scenario_.ego.random_route) return;
  next_route_ = std::make_shared<RouteDraw>(scenario_, net_, seed);
  worker.Post(next_route_);
}

void Episode::Prepare() { sumo_net_.For(scenario_.net, scenario_.sumo_shape_tolerance); }

EpisodeStep Episode::Reset(std::uint64_t seed) {
  if (options_.shared) throw RuntimeFailure("Episode::Reset on a shared simulation: use Insert");
  wall0_ = Now();
  seed_ = seed;
  DrawRoute(seed);
  traffic_.Write(scenario_, *net_, seed, TrafficHorizon(scenario_, reference_.line.length(), speed_));
  std::vector<std::string> args =
      BuildSumoArgs(scenario_, seed, traffic_.path(), sumo_net_.For(scenario_.net, scenario_.sumo_shape_tolerance));
  args.insert(args.end(), options_.extra_sumo_args.begin(), options_.extra_sumo_args.end());
  session_.SetWarningLimit(scenario_.max_sumo_warnings);
  session_.Load(args);
  vid_ = options_.ego_id;
  VehicleTypeSpec type = EgoType("ft_ego_type");
  type.speed_factor = EgoSpeedFactor(reference_, *net_, speed_);
  session_.AddVehicleType(type);
  AddEgo("ft_ego_route", type.id);
  const EgoSpec& ego = scenario_.ego;
  const double t_add = session_.Time();
  const double t_sumo = Now();
  for (;;) {
    session_.Step();
    if (session_.HasVehicle(vid_)) break;
    if (session_.Time() - t_add >= scenario_.EffectiveDuration() - 1e-9) {
      throw RuntimeFailure(scenario_.file.string() + ": the ego could not be inserted on edge '" + ego.route.front() +
                           "' lane " + std::to_string(ego.lane) + " at " + std::to_string(ego.depart_pos) +
                           " m within the scenario's " + std::to_string(scenario_.EffectiveDuration()) +
                           " s: traffic never left room there");
    }
  }
  sumo_s_ = Now() - t_sumo;
  insertion_wait_ = session_.Time() - t_add - scenario_.step_length;
  return Start();
}

VehicleTypeSpec Episode::EgoType(const std::string& id) const {
  VehicleTypeSpec type;
  type.id = id;
  type.length = scenario_.ego.vehicle.length;
  type.width = scenario_.ego.vehicle.width;
  return type;
}

void Episode::AddEgo(const std::string& route_id, const std::string& type_id, bool add_route) {
  const EgoSpec& ego = scenario_.ego;
  window_start_ = 0;
  if (add_route) session_.AddRoute(route_id, RouteWindow(0));

  // Rear axle on the reference, the front bumper at depart_pos, aligned, at the desired speed (capped).
  const VehicleParams& vp = ego.vehicle;
  const double front = vp.rear_axle_to_front();
  const double s0 = std::max(0.0, reference_.start_s - front);
  const ReferencePoint r = reference_.line.At(s0);
  VehicleState vs;
  vs.t = 0.0;
  vs.x = r.x;
  vs.y = r.y;
  vs.theta = r.theta;
  vs.steer = std::atan(vp.wheelbase * r.kappa);
  builder_->Reset(s0);
  const TrackingState probe = builder_->Build(vs, speed_, scenario_.step_length, ControlAction{});
  vs.v = probe.v_ref;
  vehicle_->Reset(vs);
  builder_->Reset(s0);
  start_s_ = s0;
  start_state_ = vs;

  // SUMO inserts the ego itself, where and when there is room at the departure position for its speed (it
  // checks the leader and the follower); placing it by moveToXY first would force it in on top of a car.
  // Where the rear axle had to move up to the line's start (depart_pos shorter than the car), SUMO inserts
  // the front bumper where the ego really is, not a few metres behind it.
  const double depart = ego.depart_pos + std::max(0.0, front - reference_.start_s);
  session_.AddVehicle(vid_, route_id, type_id, ego.lane, depart, vs.v);
  session_.SetSpeedMode(vid_, 0);
  session_.SetLaneChangeMode(vid_, 0);
}

EpisodeStep Episode::Start() {
  VehicleState vs = start_state_;
  const double s0 = start_s_;
  session_.SubscribeNearby(vid_, options_.neighbour_range);
  sensor_.Reset();
  if (options_.gui) {
    std::vector<std::pair<double, double>> shape;
    const ReferenceLine& line = reference_.line;
    for (double d = 0.0; d <= line.length(); d += 2.0) shape.emplace_back(line.At(d).x, line.At(d).y);
    session_.AddPolygon("ft_reference", shape, "0,120,255", 0.4);
    session_.GuiTrack(vid_);
    session_.GuiZoom(600.0);
  }
  t0_ = session_.Time();
  acc_.Reset();
  steps_ = 0;
  collisions_ = 0;
  insertion_collisions_ = 0;
  junction_stops_ = 0;
  waiting_at_junction_ = false;
  wait_s_ = 0.0;
  standing_s_ = 0.0;
  hold_ = StopCause::kNone;
  wait_signal_s_ = wait_right_of_way_s_ = wait_traffic_s_ = 0.0;
  ego_jumps_ = 0;
  sumo_s_err_ = 0.0;
  lane_placements_ = 0;
  xy_placements_ = 0;
  lane_drives_ = 0;
  drive_.reset();
  pending_placement_.reset();
  placed_.reset();
  speed_set_ = false;
  min_ttc_ = 1e300;
  completed_ = false;
  done_ = false;
  control_s_ = 0.0;
  prev_action_ = ControlAction{vs.steer, 0.0};
  if (shield_) shield_->Reset();
  prev_s_ = s0;
  prev_lat_ = 0.0;
  prev_steer_ = vs.steer;
  EpisodeStep first = Observe(true);
  // SUMO judged the room at insertion by its own driver, who would brake at once; start no faster than
  // lets the ego keep a 1 s gap to a close leader, so a tight insertion is not a crash a step later.
  const TrafficContext& t = first.traffic;
  if (std::isfinite(t.leader_gap)) {
    const double v_safe = std::max(0.0, std::max(0.0, t.leader_speed) + (t.leader_gap - 2.0) / 1.0);
    if (v_safe < vs.v) {
      vs.v = v_safe;
      vehicle_->Reset(vs);
      session_.SetPreviousSpeed(vid_, vs.v, 0.0);
      builder_->Reset(s0);
      first = Observe(true);
    }
  }
  return first;
}

void Episode::Insert(std::uint64_t seed, const VehicleTypeSpec& type,
                     std::map<std::vector<std::string>, std::string>* routes) {
  if (!options_.shared) throw RuntimeFailure("Episode::Insert needs EpisodeOptions::shared (a Fleet's simulation)");
  wall0_ = Now();
  seed_ = seed;
  DrawRoute(seed);
  ++lives_;
  vid_ = options_.ego_id + "." + std::to_string(lives_);
  const std::vector<std::string> window = RouteWindow(0);
  auto known = routes->find(window);
  const bool add = known == routes->end();
  if (add) known = routes->emplace(window, "ft_route_" + std::to_string(routes->size())).first;
  AddEgo(known->second, type.id, add);
  pending_ = true;
  done_ = true;
  insert_time_ = session_.Time();
  sumo_s_ = 0.0;
}

bool Episode::Inserted(EpisodeStep* first) {
  if (!pending_ || !session_.HasVehicle(vid_)) return false;
  pending_ = false;
  insertion_wait_ = session_.Time() - insert_time_ - scenario_.step_length;
  *first = Start();
  return true;
}

void Episode::Remove() {
  if (!vid_.empty() && session_.HasVehicle(vid_)) session_.RemoveVehicle(vid_);
  pending_ = false;
  done_ = true;
}

EpisodeStep Episode::Step(const ControlAction& action) {
  Act(action);
  const double c1 = Now();
  session_.Step();
  sumo_s_ += Now() - c1;
  return Sense();
}

void Episode::Act(const ControlAction& action) {
  if (done_) throw RuntimeFailure("Episode::Step called after the episode ended; call Reset first");
  const double c0 = Now();
  const ControlAction sent = shield_ ? shield_->Filter(observed_, action) : action;
  vehicle_->Step(sent, scenario_.step_length);
  prev_action_ = sent;
  PlaceEgo();
  control_s_ += Now() - c0;
}

EpisodeStep Episode::Sense() {
  const double c0 = Now();
  EpisodeStep out = Observe(false);
  control_s_ += Now() - c0;
  return out;
}

EpisodeStep Episode::StepTo(const VehicleState& next) {
  if (done_) throw RuntimeFailure("Episode::StepTo called after the episode ended; call Reset first");
  vehicle_->Reset(next);
  PlaceEgo();
  const double c1 = Now();
  session_.Step();
  sumo_s_ += Now() - c1;
  return Observe(false);
}

void Episode::SenseTraffic(bool first, TrackingState* s, EpisodeStep* out) {
  NearbyVehicle self;
  const std::vector<NearbyVehicle> nearby = session_.Nearby(vid_, &self);
  const double front = scenario_.ego.vehicle.rear_axle_to_front();
  if (placed_) {
    // Placed by lane after the step: SUMO's answer to the step predates it; the ego is where it was put.
    self.road = placed_->span->edge_id;
    self.lane = placed_->span->lane_id;
    self.lane_pos = placed_->pos;
    placed_.reset();
  }
  sumo_ego_ = self;
  if (!first) CheckEgoInSumo(self, s->s + front);
  out->traffic = sensor_.Gaps(*s, nearby);
  hold_ = StopCause::kNone;
  if (!first) {
    const TrafficContext& t = out->traffic;
    if (std::isfinite(t.leader_gap)) hold_ = t.intrusion_gap <= t.leader_gap ? StopCause::kRightOfWay : StopCause::kTraffic;
    // A closed junction ahead is a stopped leader at the stop line: every controller brakes for it as for a car.
    const double stop = sensor_.JunctionStopGap(vid_, s->s + front, s->v, nearby, out->traffic, waiting_at_junction_);
    if (stop < out->traffic.leader_gap) {
      out->traffic.leader_gap = stop;
      out->traffic.leader_speed = 0.0;
      hold_ = sensor_.stop_cause();
    }
    if (std::isfinite(stop) && !waiting_at_junction_) ++junction_stops_;
    waiting_at_junction_ = std::isfinite(stop);
    min_ttc_ = std::min(min_ttc_, out->traffic.ttc);
  }
  s->leader_gap = out->traffic.leader_gap;
  s->leader_speed = out->traffic.leader_speed;
}

double Episode::AccountStep(const TrackingState& s, bool off_lane, bool off_road, bool collision) {
  const double dt = scenario_.step_length;
  ++steps_;
  const double lat = vehicle_->state().lat_accel;
  acc_.Add(s.l, s.dtheta, s.front_l, s.steer, s.v, lat, off_lane, dt);
  double ds = s.s - prev_s_;
  if (reference_.line.closed() && ds < -reference_.line.length() / 2) ds += reference_.line.length();
  acc_.AddProgress(ds, s.v_ref, dt);
  if (s.v < kHaltingSpeed) {
    wait_s_ += dt;
    standing_s_ += dt;
    switch (hold_) {
      case StopCause::kSignal: wait_signal_s_ += dt; break;
      case StopCause::kRightOfWay: wait_right_of_way_s_ += dt; break;
      case StopCause::kTraffic: wait_traffic_s_ += dt; break;
      case StopCause::kNone: break;
    }
  } else {
    standing_s_ = 0.0;
  }
  RewardInputs in;
  in.l = s.l;
  in.l_dot = s.l_dot;
  in.l_ddot = builder_->rear_frenet().l_ddot;
  in.dtheta = s.dtheta;
  in.ds = s.s - prev_s_;
  in.v_ref = std::max(s.v_ref, 0.1);
  in.dt = dt;
  in.steer_rate = (s.steer - prev_steer_) / dt;
  in.lat_jerk = (lat - prev_lat_) / dt;
  in.collision = collision;
  in.off_road = off_road;
  prev_s_ = s.s;
  prev_lat_ = lat;
  prev_steer_ = s.steer;
  return Reward(options_.reward, in);
}

void Episode::DecideEnd(bool first, const TrackingState& s, bool collision, bool off_road, EpisodeStep* out) {
  const double front = scenario_.ego.vehicle.rear_axle_to_front();
  if (collision && steps_ == 1) {
    // SUMO inserted the ego where it judged there was room; a crash in the very next step is the spawn's.
    ++insertion_collisions_;
    out->terminated = true;
    out->reason = "insertion collision";
  } else if (collision) {
    ++collisions_;
    out->terminated = true;
    out->reason = "collision";
  } else if (off_road) {
    out->terminated = true;
    out->reason = "off road";
  } else if (s.s + front >= reference_.line.length() - 1.0) {
    // Not a terminal state: nothing in the observation says the road ends here, so the learners
    // bootstrap the value past it, as at a time limit.
    out->truncated = true;
    out->reason = "route end";
    completed_ = true;
  } else if (!first && EgoLeftSumoThisStep()) {
    out->terminated = true;
    out->reason = "ego removed";
  } else if (session_.Time() - t0_ >= scenario_.EffectiveDuration() - 1e-9) {
    out->truncated = true;
    out->reason = "time limit";
  } else if (teleport_s_ > 0 && standing_s_ >= teleport_s_ - kStuckMargin) {
    // Waiting in a jam, not a state the learners should take for terminal; SUMO would take the ego away next.
    out->truncated = true;
    out->reason = "stuck";
  }
}

EpisodeStep Episode::Observe(bool first) {
  EpisodeStep out;
  bool collision = false;
  if (!first) FinishPlacement();
  if (!first) {
    for (const std::string& id : session_.CollidingThisStep()) {
      if (id == vid_) collision = true;
    }
  }
  // Traffic first (for the leader), then the state with it.
  TrackingState s = builder_->Build(vehicle_->state(), speed_, scenario_.step_length, prev_action_);
  SenseTraffic(first, &s, &out);
  s.t = vehicle_->state().t;
  const LaneSpan& span = reference_.SpanAt(s.s);
  s.lane_width = span.width;
  out.state = s;
  observed_ = s;

  const double reach = std::max(std::abs(s.l), std::abs(s.front_l)) + scenario_.ego.vehicle.width / 2;
  out.off_lane = reach > span.width / 2;
  const bool off_road = s.l > span.left_extent || s.l < -span.right_extent;
  if (!first) out.reward = AccountStep(s, out.off_lane, off_road, collision);
  DecideEnd(first, s, collision, off_road, &out);
  done_ = out.terminated || out.truncated;
  if (options_.gui && !first) {
    // Green on the line, red at half a metre or more.
    const double e = std::min(1.0, std::abs(s.l) / 0.5);
    session_.SetColor(vid_, static_cast<int>(255 * e), static_cast<int>(255 * (1 - e)), 0);
  }
  return out;
}

Metrics Episode::CurrentMetrics() const {
  Metrics m;
  acc_.Finish(&m);
  m.scenario = scenario_.file.string();
  m.plant = PlantName(plant());
  m.seed = seed_;
  m.steps = steps_;
  m.sim_time_s = static_cast<double>(steps_) * scenario_.step_length;
  m.completed = completed_;
  m.collisions = collisions_;
  m.min_ttc_s = min_ttc_;
  m.insertion_wait_s = insertion_wait_;
  m.ego_wait_s = wait_s_;
  m.ego_wait_signal_s = wait_signal_s_;
  m.ego_wait_right_of_way_s = wait_right_of_way_s_;
  m.ego_wait_traffic_s = wait_traffic_s_;
  m.insertion_collisions = insertion_collisions_;
  m.ego_jumps = ego_jumps_;
  m.sumo_s_max_error_m = sumo_s_err_;
  if (shield_) {
    m.shield = true;
    m.shield_interventions = shield_->interventions();
    m.shield_time_share = shield_->time_share();
  }
  m.lane_placements = lane_placements_;
  m.xy_placements = xy_placements_;
  m.lane_drives = lane_drives_;
  m.reference_repairs = static_cast<long>(reference_.repairs.size());
  for (const ReferenceRepair& r : reference_.repairs) m.reference_max_ease_m = std::max(m.reference_max_ease_m, r.distance);
  m.wall_time_s = Now() - wall0_;
  m.sumo_step_us = steps_ > 0 ? 1e6 * sumo_s_ / static_cast<double>(steps_ + 1) : 0.0;
  m.control_step_us = steps_ > 0 ? 1e6 * control_s_ / static_cast<double>(steps_) : 0.0;
  return m;
}

}  // namespace ft

namespace ft {

RunOutcome RunEpisode(Episode& episode, Controller& controller, std::uint64_t seed, const StepObserver& observer) {
  controller.Reset();
  EpisodeStep step = episode.Reset(seed);
  RunOutcome out;
  while (!step.terminated && !step.truncated) {
    const ControlAction action = controller.Act(step.state);
    step = episode.Step(action);
    if (observer) observer(step, episode.last_command());
  }
  out.reason = step.reason;
  out.metrics = episode.CurrentMetrics();
  out.metrics.controller = controller.name();
  return out;
}

}  // namespace ft
