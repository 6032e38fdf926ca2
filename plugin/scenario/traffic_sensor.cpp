#include "plugin/scenario/traffic_sensor.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"
#include "plugin/geometry/frenet.h"

namespace ft {
namespace {

constexpr double kComfortDecel = 3.0;  // m/s^2: closer than this needs to stop, the ego is committed
constexpr double kLookAhead = 15.0;    // m beyond the comfortable stopping distance
// m/s^2: an internal junction's foe (oncoming traffic) shows up late, when SUMO's driver registers its
// approach; the ego brakes as hard as SUMO's drivers would (their default decel) rather than drive into it.
constexpr double kYieldDecel = 4.5;
constexpr double kLineMargin = 1.0;    // m: the gap the controllers keep to a leader stops them short of the line
// A foe on a crossing junction lane is ignored when it will have left that lane this long before the
// ego could arrive, accelerating at kArrivalAccel: the earliest arrival, so the doubt goes to waiting.
constexpr double kClearMargin = 1.5;   // s
constexpr double kArrivalAccel = 2.5;  // m/s^2
constexpr double kMovingSpeed = 1.0;   // m/s: slower, a foe counts as standing on the lane

// SUMO's angle (degrees clockwise from north) as a heading (rad counter-clockwise from +x).
double HeadingFromSumo(double angle_deg) { return (90.0 - angle_deg) * kPi / 180.0; }

bool Contains(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

}  // namespace

TrafficSensor::TrafficSensor(Session& session, const VehicleParams& vehicle, double neighbour_range)
    : session_(session), vehicle_(vehicle), neighbour_range_(neighbour_range) {}

void TrafficSensor::SetReference(const RouteReference& reference) {
  reference_ = &reference;
  matcher_ = std::make_unique<PathMatcher>(reference.line);
}

TrafficContext TrafficSensor::Gaps(const TrackingState& s, const std::vector<NearbyVehicle>& nearby) {
  TrafficContext t;
  const VehicleParams& vp = vehicle_;
  const double ego_front = s.s + vp.rear_axle_to_front();
  const double ego_rear = s.s - (vp.length - vp.wheelbase - vp.front_overhang());
  const LaneSpan& span = reference_->SpanAt(s.s);
  const double half = span.width / 2;
  for (const NearbyVehicle& v : nearby) {
    ++t.neighbours;
    const double heading = HeadingFromSumo(v.angle_deg);
    const Eigen::Vector2d front(v.x, v.y);
    // A vehicle on the route's edges is placed by its lane position (the occurrence nearest the ego), so it
    // can never land on another lap or on the other level of an overpass; l comes from a local projection.
    const double s_lane = reference_->SFromLanePosition(v.road, v.lane_pos, ego_front);
    MatchResult mf;
    bool on_route = false;
    if (!std::isnan(s_lane)) {
      mf = matcher_->MatchNear(front, s_lane, 5.0);
      on_route = true;
    } else {
      // Elsewhere (crossing roads, oncoming lanes): matched by geometry, heading-gated, for the side gaps only;
      // one farther from the whole line than the side lanes reach cannot be in them.
      if (!matcher_->Within(front, half + span.width)) continue;
      const auto hint = hints_.find(v.id);
      mf = matcher_->Match(front, heading, hint == hints_.end() ? NAN : hint->second);
      hints_[v.id] = mf.ref.s;
      if (std::abs(mf.ref.s - ego_front) > neighbour_range_ + v.length) continue;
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

const std::vector<std::string>& TrafficSensor::FoesOf(const std::string& lane) {
  auto it = internal_foes_.find(lane);
  if (it == internal_foes_.end()) it = internal_foes_.emplace(lane, session_.InternalFoes(lane)).first;
  return it->second;
}

double TrafficSensor::ClearTime(const NearbyVehicle& o) {
  if (o.speed < kMovingSpeed) return INFINITY;
  auto it = lane_lengths_.find(o.lane);
  if (it == lane_lengths_.end()) it = lane_lengths_.emplace(o.lane, session_.GetLaneGeometry(o.lane).length).first;
  return std::max(0.0, it->second - o.lane_pos + o.length) / o.speed;
}

// Wait until it is clear, as SUMO's own drivers do; the link's state does not show it. SUMO lists a lane's
// foes from the side that must yield, so the relation is checked both ways. A foe that is driving and will
// have left its lane well before the ego can get there does not make the ego wait.
bool TrafficSensor::PathBlocked(size_t from, double s_front, double v, const std::vector<NearbyVehicle>& nearby) {
  const auto& spans = reference_->spans;
  for (size_t j = from; j < spans.size() && spans[j].internal; ++j) {
    const double d = std::max(0.0, spans[j].s0 - s_front);
    const double arrival = (std::sqrt(v * v + 2.0 * kArrivalAccel * d) - v) / kArrivalAccel;
    for (const NearbyVehicle& o : nearby) {
      if (o.lane.empty() || o.lane[0] != ':' || o.lane == spans[j].lane_id) continue;
      if (!Contains(FoesOf(spans[j].lane_id), o.lane) && !Contains(FoesOf(o.lane), spans[j].lane_id)) continue;
      if (ClearTime(o) + kClearMargin > arrival) return true;
    }
  }
  return false;
}

// A red or yellow light, or a foe on a link the ego must yield to (SUMO's `opened` times the ego's passage,
// so a foe due before it has left counts).
bool TrafficSensor::LinkBlocks(size_t j) {
  const auto& spans = reference_->spans;
  const std::string& next = spans[j + 1].lane_id;
  const auto blocks = [](const LaneLink& link) {
    switch (link.state) {
      case 'r':
      case 'u':
      case 'y':
      case 'Y':
        return true;
      default:
        return !link.has_prio && (link.has_foe || !link.is_open);
    }
  };
  if (!spans[j].internal) {
    // SUMO's links ahead of the ego name where they lead, not where they start: the junction lane (or, in a
    // net without them, the lane after) identifies the link.
    if (!next_links_) next_links_ = session_.NextLinks(ego_);
    for (const LaneLink& link : *next_links_) {
      if (spans[j + 1].internal ? link.via_lane == next : (link.via_lane.empty() && link.to_lane == next)) return blocks(link);
    }
  }
  for (const LaneLink& link : session_.LaneLinks(spans[j].lane_id)) {
    if (link.via_lane == next || link.to_lane == next) return blocks(link);
  }
  return false;
}

bool TrafficSensor::EntryBlocked(size_t k, double s_front, double v, const std::vector<NearbyVehicle>& nearby,
                                 const TrafficContext& traffic) {
  const auto& spans = reference_->spans;
  // No room beyond the junction (a queue on the exit): wait at the line rather than block the junction.
  size_t exit = k + 1;
  while (exit < spans.size() && spans[exit].internal) ++exit;
  const double clear = (exit < spans.size() ? spans[exit].s0 : reference_->line.length()) - s_front;
  if (traffic.leader_gap < clear + vehicle_.length + 2.0 && traffic.leader_speed < 3.0) return true;
  return PathBlocked(k + 1, s_front, v, nearby) || LinkBlocks(k);
}

double TrafficSensor::JunctionStopGap(const std::string& ego, double s_front, double v,
                                      const std::vector<NearbyVehicle>& nearby, const TrafficContext& traffic,
                                      bool waiting) {
  ego_ = ego;
  next_links_.reset();
  const auto& spans = reference_->spans;
  const size_t k = static_cast<size_t>(&reference_->SpanAt(s_front) - spans.data());
  const double reach = v * v / (2.0 * kComfortDecel) + kLookAhead;
  // Too late to stop comfortably and not already stopping: go on (a yellow is meant for this; a foe
  // that appears now yields to a car that is already committed, as SUMO's drivers do).
  const auto committed = [&](double d, double decel) { return !waiting && d < v * v / (2.0 * decel); };
  if (k + 1 >= spans.size()) return INFINITY;
  const LaneSpan& here = spans[k];
  bool path_checked = false;  // the entry's check covered the whole path through the junction
  if (!here.internal) {
    const double d = here.s1 - s_front;
    if (d > reach) return INFINITY;
    if (spans[k + 1].edge_id == here.edge_id) return INFINITY;  // a lane change within the edge, not a junction
    if (!committed(d, kComfortDecel)) {
      if (EntryBlocked(k, s_front, v, nearby, traffic)) return d + kLineMargin;
      path_checked = true;
    }
  }
  // Inside the junction, an internal junction (one junction lane into the next): where SUMO's left-turners
  // wait for the oncoming traffic their minor link yields to. The entry's link does not cover that conflict.
  const size_t j = here.internal ? k : k + 1;
  if (j + 1 < spans.size() && spans[j].internal && spans[j + 1].internal) {
    const double d = spans[j].s1 - s_front;
    if (d <= reach && !committed(d, kYieldDecel) && ((!path_checked && PathBlocked(j + 1, s_front, v, nearby)) || LinkBlocks(j))) {
      return d + kLineMargin;
    }
  }
  return INFINITY;
}

}  // namespace ft
