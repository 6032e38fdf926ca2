// How the ego gets into SUMO at every step: by lane where SUMO can express its pose (SUMO's own step
// drives it there, or a moveTo after the step), else by moveToXY with a route window that keeps SUMO's
// map search on the ego's own lap and level; and the check that SUMO has it where the model is.

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/errors.h"
#include "common/math.h"
#include "plugin/geometry/lane_pose.h"
#include "plugin/scenario/episode.h"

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
constexpr double kStandingSpeed = 0.1;  // m/s: slower, the ego stands (as SUMO's drivers would at a stop)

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


// SUMO's navigational angle (deg, 0 = north, clockwise) from a heading (rad, ccw from +x).
double SumoAngle(double theta) {
  double a = 90.0 - theta * 180.0 / kPi;
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

}  // namespace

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
  // SUMO plans the moved ego's approach to the links ahead with its own driver, who would go: a foe that
  // must yield waits for an ego that stands for it (a car in its path), and neither moves. Standing, the
  // ego holds speed 0 in SUMO's plan too, so it asks for no link.
  if (s.v < kStandingSpeed) {
    session_.SetSpeed(vid_, 0.0);
    speed_set_ = true;
  } else if (speed_set_) {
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

}  // namespace ft
