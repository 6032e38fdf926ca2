#include "plugin/scenario/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "common/errors.h"
#include "common/math.h"
#include "plugin/geometry/lane_pose.h"
#include "plugin/scenario/plain_run.h"
#include "plugin/scenario/route_prefetch.h"

namespace ft {
namespace {

// SUMO searches lanes this far from the ego for moveToXY (its default, 100 m, costs a lot per step); an ego
// further than this from every lane is off the road anyway.
constexpr double kMoveMatchThreshold = 15.0;
constexpr int kKeepRoute = 2 | 1;
// Near a self-crossing the ego is given to SUMO on its lane's centre line, exact position (2) without the
// route search (1): the lane hint, the heading and the distance then all pick its own lane, not the one below.
constexpr int kKeepRouteAtCrossing = 2;
constexpr double kCrossingRadius = 5.0;  // m: beyond half a carriageway and the ego's offsets
constexpr double kCrossingStep = 1.0;    // m between the reference's samples

// The point of polyline `shape` nearest to q (q itself for an empty shape).
Eigen::Vector2d NearestOnPolyline(const std::vector<std::pair<double, double>>& shape, const Eigen::Vector2d& q) {
  if (shape.size() == 1) return Eigen::Vector2d(shape[0].first, shape[0].second);
  double best = INFINITY;
  Eigen::Vector2d at = q;
  for (size_t i = 0; i + 1 < shape.size(); ++i) {
    const Eigen::Vector2d a(shape[i].first, shape[i].second), c(shape[i + 1].first, shape[i + 1].second);
    const Eigen::Vector2d d = c - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    const Eigen::Vector2d p = a + t * d;
    if ((p - q).squaredNorm() < best) best = (p - q).squaredNorm(), at = p;
  }
  return at;
}


double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// SUMO's navigational angle (deg, 0 = north, clockwise) from a heading (rad, ccw from +x), and back.
double SumoAngle(double theta) {
  double a = 90.0 - theta * 180.0 / kPi;
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}
double HeadingFromSumo(double angle_deg) { return (90.0 - angle_deg) * kPi / 180.0; }


}  // namespace

Episode::Episode(Session& session, const Scenario& scenario, const EpisodeOptions& options)
    : session_(session),
      scenario_(scenario),
      options_(options),
      speed_(options.speed.value_or(scenario.ego.speed)),
      actuator_(scenario.ego.actuator),
      net_(options.net ? options.net : std::make_shared<const NetFile>(NetFile::Load(scenario.net))) {
  if (!options.shared && scenario.egos.size() > 1) {
    throw InputError(scenario.file.string() + ": egos: " + std::to_string(scenario.egos.size()) +
                     " egos run with `run` and `bench cosim --egos` only so far; this command drives one ego");
  }
  if (options.lag) actuator_.lag = *options.lag;
  if (options.delay) actuator_.delay = *options.delay;
  if (scenario.ego.route.empty()) {
    throw InputError(scenario.file.string() + ": ego.from/ego.to: routing by SUMO happens at Reset; "
                     "give ego.route for a controlled ego");
  }
  BuildReference();
  vehicle_ = std::make_unique<VehicleModel>(plant(), scenario.ego.vehicle, actuator_);
}

void Episode::BuildReference(std::optional<RouteReference> built) {
  reference_ = built ? std::move(*built)
                     : BuildRouteReference(*net_, scenario_.ego.route, scenario_.ego.lane, scenario_.ego.depart_pos,
                                           scenario_.file.string() + ": ego.route");
  builder_ = std::make_unique<StateBuilder>(reference_.line, scenario_.ego.vehicle);
  other_matcher_ = std::make_unique<PathMatcher>(reference_.line);
  FindSelfCrossings();
}

void Episode::FindSelfCrossings() {
  // SUMO keeps the passed edges in a replaced route and moveToXY's route matching searches them too, so
  // where the route passes over (or beside) an edge it drove before, an ego off its lane's centre line can
  // be nearer the old edge and is mapped onto it: the overpass jump.
  self_crossings_.clear();
  struct Box {
    int route_index;
    double x0, y0, x1, y1;
    const NetEdge* edge;
  };
  std::vector<Box> boxes;
  const auto add = [&](int route_index, const NetEdge* e) {
    if (e == nullptr) return;
    for (const Box& b : boxes) {
      if (b.edge == e && b.route_index == route_index) return;
    }
    Box b{route_index, INFINITY, INFINITY, -INFINITY, -INFINITY, e};
    for (const NetLane& l : e->lanes) {
      for (const auto& [x, y] : l.shape) {
        b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
      }
    }
    boxes.push_back(b);
  };
  const std::vector<std::string>& route = scenario_.ego.route;
  for (size_t r = 0; r < route.size(); ++r) add(static_cast<int>(r), net_->FindEdge(route[r]));
  // The search covers the junction lanes after each passed edge as well: a route through a junction twice
  // crosses its first pass there, and an ego mapped back onto it leaves SUMO's route index behind, which
  // SUMO 1.15 turns into a dangling best-lanes entry and a segfault at the route's end.
  for (const LaneSpan& span : reference_.spans) {
    if (span.internal) add(span.route_index, net_->FindEdge(span.edge_id));
  }
  std::stable_sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.route_index < b.route_index; });
  const double length = reference_.line.length();
  bool open = false;
  for (double s = 0.0; s <= length; s += kCrossingStep) {
    const ReferencePoint p = reference_.line.At(s);
    const int here = reference_.SpanAt(s).route_index;
    bool near = false;
    for (const Box& b : boxes) {
      if (b.route_index >= here - 1) break;  // only edges passed before the previous one
      if (p.x < b.x0 - kCrossingRadius || p.x > b.x1 + kCrossingRadius || p.y < b.y0 - kCrossingRadius ||
          p.y > b.y1 + kCrossingRadius) {
        continue;
      }
      const Eigen::Vector2d q(p.x, p.y);
      for (const NetLane& l : b.edge->lanes) {
        near = near || (!l.shape.empty() && (NearestOnPolyline(l.shape, q) - q).norm() < kCrossingRadius);
      }
      if (near) break;
    }
    if (near && !open) self_crossings_.push_back({s - kCrossingStep, s});
    if (near) self_crossings_.back().second = s + kCrossingStep;
    open = near;
  }
}

void Episode::SnapToLane(const LaneSpan& span, double* x, double* y) const {
  // Onto the lane's centre line: SUMO then finds the ego's own lane nearest, whatever lies below.
  // By id: a junction piece's lane_index is that of the lane leading into it.
  const NetEdge* e = net_->FindEdge(span.edge_id);
  if (e == nullptr) return;
  for (const NetLane& l : e->lanes) {
    if (l.id != span.lane_id || l.shape.empty()) continue;
    const Eigen::Vector2d at = NearestOnPolyline(l.shape, Eigen::Vector2d(*x, *y));
    *x = at.x();
    *y = at.y();
  }
}

bool Episode::NearSelfCrossing(double s) const {
  for (const auto& [a, b] : self_crossings_) {
    if (s >= a && s <= b) return true;
  }
  return false;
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
  other_hints_.clear();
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

void Episode::PlaceEgo() {
  const VehicleState& s = vehicle_->state();
  const VehicleParams& vp = scenario_.ego.vehicle;
  const double front = vp.rear_axle_to_front();
  const double fx = s.x + front * std::cos(s.theta), fy = s.y + front * std::sin(s.theta);
  const double s_front = builder_->rear_frenet().s + front;
  const bool crossing = NearSelfCrossing(s_front);
  if (session_.PlacesByLane()) {
    if (const auto placement = LanePlacementFor(Eigen::Vector2d(fx, fy), s_front)) {
      speed_set_ = true;
      // SUMO drives the ego itself, along its lanes, exactly as far as the model moved (setSpeed with every
      // check off: the step moves it speed x dt), at the model's offset from the lane's centre: no map
      // search, and no re-insertion, so its approach at the links ahead stays registered for the foes
      // that must yield to it. FinishPlacement checks where the step left it.
      if (const auto d = DriveDistance(*placement)) {
        session_.SetSpeed(vid_, *d / scenario_.step_length);
        session_.SetLateralLanePosition(vid_, placement->pos_lat);
        drive_ = Drive{*placement, Eigen::Vector2d(fx, fy)};
        ++lane_drives_;
        return;
      }
      // Elsewhere on the route's lanes (a lane change within an edge): SUMO drives it through the step at
      // its speed, then FinishPlacement puts it exactly where the model is (moveTo: a re-insertion).
      session_.SetSpeed(vid_, s.v);
      pending_placement_ = placement;
      ++lane_placements_;
      return;
    }
  }
  ++xy_placements_;
  const LaneSpan& span = reference_.SpanAt(s_front);
  // keepRoute 2 (exact position, lateral offset kept, off-road allowed) | 1 (map onto the route's edges
  // only): the ego follows its route, and SUMO's lane search over the route alone costs a third less.
  double px = fx, py = fy;
  if (crossing) SnapToLane(span, &px, &py);
  if (speed_set_) {
    session_.SetSpeed(vid_, -1.0);  // moveToXY's implied speed rules again
    speed_set_ = false;
  }
  session_.MoveToXY(vid_, span.internal ? "" : span.edge_id, span.lane_index, px, py, SumoAngle(s.theta),
                    crossing ? kKeepRouteAtCrossing : kKeepRoute, kMoveMatchThreshold);
  session_.SetPreviousSpeed(vid_, s.v, s.a);
}

const LaneGeometry& Episode::SumoLane(const std::string& lane_id) {
  auto it = sumo_lanes_.find(lane_id);
  if (it == sumo_lanes_.end()) it = sumo_lanes_.emplace(lane_id, session_.GetLaneGeometry(lane_id)).first;
  return it->second;
}

std::optional<Episode::LanePlacement> Episode::LanePlacementFor(const Eigen::Vector2d& front, double s_front) {
  // 1 cm: SUMO's position of the ego must agree with the model's; the pieces of a route overlap at their
  // joints, so a point just past one lane's end is exact on the next.
  constexpr double kTolerance = 0.01;
  constexpr double kHair = 1e-4;  // m along the lane
  const auto& spans = reference_.spans;
  if (spans.empty()) return std::nullopt;
  const size_t k = static_cast<size_t>(&reference_.SpanAt(s_front) - spans.data());
  std::optional<LanePlacement> best;
  for (const size_t j : {k, k + 1, k - 1}) {  // k - 1 wraps to a huge index for k = 0
    if (j >= spans.size()) continue;
    const LaneGeometry& lane = SumoLane(spans[j].lane_id);
    if (lane.shape.size() < 2 || !(lane.length > 0.0)) continue;
    LanePose pose = LanePoseOf(lane.shape, lane.length, front);
    // Outside the lane (where the reference moves over to another lane of its edge, the ego is still on
    // the first): SUMO would hold it on a lane it is not on, and insert cars into the one it is on.
    if (std::abs(pose.pos_lat) > 0.5 * spans[j].width) continue;
    // At a vertex of the lane's shape SUMO draws an offset point on one segment or the next, so a position
    // a hair away (SUMO's own arithmetic) can be drawn centimetres off: not a pose to hand over by lane.
    for (const double hair : {-kHair, kHair}) {
      pose.error = std::max(pose.error, (LanePointAt(lane.shape, lane.length, pose.pos + hair, pose.pos_lat) - front).norm());
    }
    if (!best || pose.error < best->error) best = LanePlacement{&spans[j], pose.pos, pose.pos_lat, pose.error};
    if (best->error <= kTolerance) break;
  }
  if (!best || best->error > kTolerance) return std::nullopt;
  return best;
}

std::optional<double> Episode::DriveDistance(const LanePlacement& p) {
  const NearbyVehicle& now = sumo_ego_;
  if (now.lane.empty()) return std::nullopt;
  const auto& spans = reference_.spans;
  size_t i = static_cast<size_t>(p.span - spans.data());
  double ahead = p.pos;  // along the lanes, from the start of lane spans[i] on
  // The target's lane, or up to two lanes behind it (a short junction lane can be passed in one step).
  for (int lanes_back = 0;;) {
    if (spans[i].lane_id == now.lane) {
      const double d = ahead - now.lane_pos;
      return d >= 0.0 ? std::optional<double>(d) : std::nullopt;
    }
    if (i == 0 || lanes_back == 2) return std::nullopt;
    const LaneSpan& later = spans[i--];
    if (spans[i].lane_id == later.lane_id) continue;  // one lane in several pieces
    if (spans[i].edge_id == later.edge_id) return std::nullopt;  // a lane change, which SUMO would not make
    ahead += spans[i].lane_length;
    ++lanes_back;
  }
}

void Episode::FinishPlacement() {
  if (drive_) {
    const Drive d = *drive_;
    drive_.reset();
    if (EgoLeftSumoThisStep()) return;
    NearbyVehicle self;
    session_.Nearby(vid_, &self);
    constexpr double kTolerance = 0.01;  // m, as LanePlacementFor
    if (self.lane == d.target.span->lane_id && (Eigen::Vector2d(self.x, self.y) - d.front).norm() <= kTolerance) return;
    // SUMO's step went elsewhere (another lane at a junction, a lateral offset it reset): by lane now.
    --lane_drives_;
    ++lane_placements_;
    pending_placement_ = d.target;
  }
  if (!pending_placement_) return;
  const LanePlacement p = *pending_placement_;
  pending_placement_.reset();
  // SUMO may have taken the ego out in its step (the route's end): nothing to place then.
  if (EgoLeftSumoThisStep()) return;
  session_.PlaceOnLane(vid_, p.span->lane_id, p.pos, p.pos_lat);
  placed_ = p;
}

bool Episode::EgoLeftSumoThisStep() {
  const std::vector<std::string> arrived = session_.ArrivedThisStep();
  return std::count(arrived.begin(), arrived.end(), vid_) > 0;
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
  vehicle_->Step(action, scenario_.step_length);
  prev_action_ = action;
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

std::vector<std::string> Episode::RouteWindow(int k) const {
  constexpr double kAhead = 30.0;  // m beyond the current edge: a few steps of travel at any speed
  const std::vector<std::string>& route = scenario_.ego.route;
  std::vector<std::string> out;
  double ahead = 0.0;
  for (size_t i = static_cast<size_t>(k); i < route.size(); ++i) {
    out.push_back(route[i]);
    if (i > static_cast<size_t>(k)) {
      const NetEdge* e = net_->FindEdge(route[i]);
      ahead += e != nullptr && !e->lanes.empty() ? e->lanes.front().length : 0.0;
      if (ahead >= kAhead) break;
    }
  }
  return out;
}

void Episode::CheckEgoInSumo(const NearbyVehicle& self, double s_front) {
  if (self.road.empty()) return;
  const double s_sumo = reference_.SFromLanePosition(self.road, self.lane_pos, s_front);
  const VehicleState& vs = vehicle_->state();
  const double front = scenario_.ego.vehicle.rear_axle_to_front();
  const Eigen::Vector2d p(vs.x + front * std::cos(vs.theta), vs.y + front * std::sin(vs.theta));
  const double err = PlacementError(reference_, *net_, self.road, self.lane, self.lane_pos, s_front, p);
  if (err > 1.0) ++ego_jumps_;
  sumo_s_err_ = std::max(sumo_s_err_, std::isfinite(err) ? err : 1e9);
  if (self.road[0] == ':' || std::isnan(s_sumo)) return;
  // On a new route edge: move the window so SUMO's route starts at the edge the ego is on.
  const LaneSpan& span = reference_.SpanAt(s_sumo);
  if (span.edge_id == self.road && span.route_index != window_start_) {
    window_start_ = span.route_index;
    session_.SetRoute(vid_, RouteWindow(window_start_));
  }
}

double Episode::JunctionStopGap(double s_front, double v, const std::vector<NearbyVehicle>& nearby,
                                const TrafficContext& traffic) {
  constexpr double kComfortDecel = 3.0;  // m/s^2: closer than this needs to stop, the ego is committed
  constexpr double kLookAhead = 15.0;    // m beyond the comfortable stopping distance
  // m/s^2: an internal junction's foe (oncoming traffic) shows up late, when SUMO's driver registers its
  // approach; the ego brakes as hard as SUMO's drivers would (their default decel) rather than drive into it.
  constexpr double kYieldDecel = 4.5;
  constexpr double kLineMargin = 1.0;    // m: the gap the controllers keep to a leader stops them short of the line
  const auto& spans = reference_.spans;
  const size_t k = static_cast<size_t>(&reference_.SpanAt(s_front) - spans.data());
  const double reach = v * v / (2.0 * kComfortDecel) + kLookAhead;
  // Too late to stop comfortably and not already stopping: go on (a yellow is meant for this; a foe
  // that appears now yields to a car that is already committed, as SUMO's drivers do).
  const auto committed = [&](double d, double decel) { return !waiting_at_junction_ && d < v * v / (2.0 * decel); };
  // A car standing (or still driving) on a junction lane that crosses the ego's path from span `from` on:
  // wait until it is clear, as SUMO's own drivers do; the link's state does not show it.
  // SUMO lists a lane's foes from the side that must yield, so the relation is checked both ways.
  const auto foes_of = [&](const std::string& lane) -> const std::vector<std::string>& {
    auto it = internal_foes_.find(lane);
    if (it == internal_foes_.end()) it = internal_foes_.emplace(lane, session_.InternalFoes(lane)).first;
    return it->second;
  };
  const auto contains = [](const std::vector<std::string>& list, const std::string& x) {
    return std::find(list.begin(), list.end(), x) != list.end();
  };
  const auto path_blocked = [&](size_t from) {
    for (size_t j = from; j < spans.size() && spans[j].internal; ++j) {
      for (const NearbyVehicle& o : nearby) {
        if (o.lane.empty() || o.lane[0] != ':' || o.lane == spans[j].lane_id) continue;
        if (contains(foes_of(spans[j].lane_id), o.lane) || contains(foes_of(o.lane), spans[j].lane_id)) return true;
      }
    }
    return false;
  };
  // SUMO's verdict on the link from span j into span j + 1: a red or yellow light, or a foe on a link the
  // ego must yield to (SUMO's `opened` times the ego's passage, so a foe due before it has left counts).
  const auto link_blocks = [&](size_t j) {
    for (const LaneLink& link : session_.LaneLinks(spans[j].lane_id)) {
      if (link.via_lane != spans[j + 1].lane_id && link.to_lane != spans[j + 1].lane_id) continue;
      switch (link.state) {
        case 'r':
        case 'u':
        case 'y':
        case 'Y':
          return true;
        default:
          return !link.has_prio && (link.has_foe || !link.is_open);
      }
    }
    return false;
  };
  if (k + 1 >= spans.size()) return INFINITY;
  const LaneSpan& here = spans[k];
  bool path_checked = false;  // the entry's check covered the whole path through the junction
  if (!here.internal) {
    const double d = here.s1 - s_front;
    if (d > reach) return INFINITY;
    const LaneSpan& next = spans[k + 1];
    if (next.edge_id == here.edge_id) return INFINITY;  // a lane change within the edge, not a junction
    if (!committed(d, kComfortDecel)) {
      // No room beyond the junction (a queue on the exit): wait at the line rather than block the junction.
      size_t exit = k + 1;
      while (exit < spans.size() && spans[exit].internal) ++exit;
      const double clear = (exit < spans.size() ? spans[exit].s0 : reference_.line.length()) - s_front;
      if (traffic.leader_gap < clear + scenario_.ego.vehicle.length + 2.0 && traffic.leader_speed < 3.0) return d + kLineMargin;
      if (path_blocked(k + 1) || link_blocks(k)) return d + kLineMargin;
      path_checked = true;
    }
  }
  // Inside the junction, an internal junction (one junction lane into the next): where SUMO's left-turners
  // wait for the oncoming traffic their minor link yields to. The entry's link does not cover that conflict.
  const size_t j = here.internal ? k : k + 1;
  if (j + 1 < spans.size() && spans[j].internal && spans[j + 1].internal) {
    const double d = spans[j].s1 - s_front;
    if (d <= reach && !committed(d, kYieldDecel) && ((!path_checked && path_blocked(j + 1)) || link_blocks(j))) {
      return d + kLineMargin;
    }
  }
  return INFINITY;
}

TrafficContext Episode::Traffic(const TrackingState& s, const std::vector<NearbyVehicle>& nearby) {
  TrafficContext t;
  const VehicleParams& vp = scenario_.ego.vehicle;
  const double ego_front = s.s + vp.rear_axle_to_front();
  const double ego_rear = s.s - (vp.length - vp.wheelbase - vp.front_overhang());
  const LaneSpan& span = reference_.SpanAt(s.s);
  const double half = span.width / 2;
  for (const NearbyVehicle& v : nearby) {
    ++t.neighbours;
    const double heading = HeadingFromSumo(v.angle_deg);
    const Eigen::Vector2d front(v.x, v.y);
    // A vehicle on the route's edges is placed by its lane position (the occurrence nearest the ego), so it
    // can never land on another lap or on the other level of an overpass; l comes from a local projection.
    const double s_lane = reference_.SFromLanePosition(v.road, v.lane_pos, ego_front);
    MatchResult mf;
    bool on_route = false;
    if (!std::isnan(s_lane)) {
      mf = other_matcher_->MatchNear(front, s_lane, 5.0);
      on_route = true;
    } else {
      // Elsewhere (crossing roads, oncoming lanes): matched by geometry, heading-gated, for the side gaps only;
      // one farther from the whole line than the side lanes reach cannot be in them.
      if (!other_matcher_->Within(front, half + span.width)) continue;
      const auto hint = other_hints_.find(v.id);
      mf = other_matcher_->Match(front, heading, hint == other_hints_.end() ? NAN : hint->second);
      other_hints_[v.id] = mf.ref.s;
      if (std::abs(mf.ref.s - ego_front) > options_.neighbour_range + v.length) continue;
    }
    const double other_front = mf.ref.s;
    const double other_rear = other_front - v.length;
    const double along = v.speed * std::cos(WrapAngle(heading - mf.ref.theta));
    if (on_route && std::abs(mf.l) < half) {
      if (other_rear >= ego_front && other_rear - ego_front < t.leader_gap) {
        t.leader_gap = other_rear - ego_front;
        t.leader_speed = along;
      } else if (other_front <= ego_rear && ego_rear - other_front < t.follower_gap) {
        t.follower_gap = ego_rear - other_front;
        t.follower_speed = along;
      }
    } else if (std::abs(mf.l) >= half && std::abs(mf.l) < half + span.width) {
      const double gap = other_rear > ego_front ? other_rear - ego_front
                         : other_front < ego_rear ? ego_rear - other_front
                                                  : 0.0;
      double& side = mf.l > 0 ? t.left_gap : t.right_gap;
      side = std::min(side, gap);
    }
  }
  if (std::isfinite(t.leader_gap) && s.v > t.leader_speed) t.ttc = t.leader_gap / (s.v - t.leader_speed);
  return t;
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
  out->traffic = Traffic(*s, nearby);
  if (!first) {
    // A closed junction ahead is a stopped leader at the stop line: every controller brakes for it as for a car.
    const double stop = JunctionStopGap(s->s + front, s->v, nearby, out->traffic);
    if (stop < out->traffic.leader_gap) {
      out->traffic.leader_gap = stop;
      out->traffic.leader_speed = 0.0;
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
  out.state = s;

  const LaneSpan& span = reference_.SpanAt(s.s);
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
  m.insertion_collisions = insertion_collisions_;
  m.ego_jumps = ego_jumps_;
  m.sumo_s_max_error_m = sumo_s_err_;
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
    if (observer) observer(step, action);
  }
  out.reason = step.reason;
  out.metrics = episode.CurrentMetrics();
  out.metrics.controller = controller.name();
  return out;
}

}  // namespace ft
