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
// Cars in a junction the ego crosses are checked against the path it sweeps, not only by SUMO's foe lists:
// OpenStreetMap imports put a left-turner's waiting position on the oncoming lane's centre line, where
// SUMO's own drivers run into it. A car's body counts within this margin of the ego's side (m), in this
// much of the path ahead (m) and of the normal lanes either side of a junction (m), and predicted along
// its junction lane this far (s, in steps of kPredictStep).
constexpr double kIntrusionMargin = 0.3;
constexpr double kPathReach = 60.0;
constexpr double kJunctionApron = 3.0;
constexpr double kPredictHorizon = 2.0;
constexpr double kPredictStep = 0.5;
constexpr double kPassMargin = 0.5;    // s: a car due later than the ego has passed, plus this, is behind it

// SUMO's angle (degrees clockwise from north) as a heading (rad counter-clockwise from +x).
double HeadingFromSumo(double angle_deg) { return (90.0 - angle_deg) * kPi / 180.0; }

bool Contains(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

const std::string kNone;

// ":J_2_0" (lane 0 of a junction's edge ":J_2") -> "J"; "" for a normal lane.
std::string JunctionOfLane(const std::string& lane) {
  if (lane.empty() || lane[0] != ':') return "";
  const size_t last = lane.rfind('_');
  if (last == std::string::npos || last == 0) return "";
  const size_t edge = lane.rfind('_', last - 1);
  if (edge == std::string::npos || edge == 0) return "";
  return lane.substr(1, edge - 1);
}

// Distance from p to the body of a car: front bumper centre `front`, heading `h`, `length` x `width`.
double DistanceToBody(const Eigen::Vector2d& p, const Eigen::Vector2d& front, double h, double length, double width) {
  const Eigen::Vector2d dir(std::cos(h), std::sin(h));
  const Eigen::Vector2d d = p - (front - dir * (length / 2));
  const double u = std::abs(d.dot(dir)) - length / 2;
  const double w = std::abs(d.x() * -dir.y() + d.y() * dir.x()) - width / 2;
  return std::hypot(std::max(u, 0.0), std::max(w, 0.0));
}

}  // namespace

TrafficSensor::TrafficSensor(Session& session, const VehicleParams& vehicle, double neighbour_range)
    : session_(session), vehicle_(vehicle), neighbour_range_(neighbour_range) {}

void TrafficSensor::SetReference(const RouteReference& reference) {
  reference_ = &reference;
  matcher_ = std::make_unique<PathMatcher>(reference.line);
  span_junctions_.clear();
  for (const LaneSpan& sp : reference.spans) span_junctions_.push_back(sp.internal ? JunctionOfLane(sp.lane_id) : "");
}

TrafficContext TrafficSensor::Gaps(const TrackingState& s, const std::vector<NearbyVehicle>& nearby) {
  TrafficContext t;
  const VehicleParams& vp = vehicle_;
  const double ego_front = s.s + vp.rear_axle_to_front();
  const double ego_rear = s.s - (vp.length - vp.wheelbase - vp.front_overhang());
  const LaneSpan& span = reference_->SpanAt(s.s);
  const double half = span.width / 2;
  const ReferenceLine& line = reference_->line;
  const auto& spans = reference_->spans;
  path_.clear();
  // A turn split at an internal junction has its own wait there (JunctionStopGap); beyond it, cars count
  // only once the ego has passed it, or the ego would wait at the line for the oncoming traffic.
  double split_at = INFINITY;
  const std::string* split_junction = nullptr;
  for (size_t k = static_cast<size_t>(&reference_->SpanAt(line.Wrap(ego_front)) - spans.data()); k + 1 < spans.size(); ++k) {
    if (spans[k].s0 > ego_front + kPathReach) break;
    if (spans[k].internal && spans[k + 1].internal) {
      split_at = spans[k].s1;
      split_junction = &span_junctions_[k];
      break;
    }
  }
  const double reach = std::min(kPathReach, s.v * s.v / (2.0 * kComfortDecel) + kLookAhead);
  for (double d = 0.0; d <= reach; d += 1.0) {
    if (!line.closed() && ego_front + d > line.length()) break;
    const double at = line.Wrap(ego_front + d);
    const size_t k = static_cast<size_t>(&reference_->SpanAt(at) - spans.data());
    const std::string* junction = &span_junctions_[k];
    // On the normal lane just before or after a junction, a car's body in the junction still reaches.
    if (junction->empty() && k > 0 && spans[k - 1].internal && at - spans[k].s0 < kJunctionApron) junction = &span_junctions_[k - 1];
    if (junction->empty() && k + 1 < spans.size() && spans[k + 1].internal && spans[k].s1 - at < kJunctionApron) {
      junction = &span_junctions_[k + 1];
    }
    if (ego_front + d > split_at && split_junction != nullptr && *junction == *split_junction) junction = &kNone;
    const ReferencePoint r = line.At(at);
    path_.push_back({d, Eigen::Vector2d(r.x, r.y), r.theta, junction});
  }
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
      if (!v.lane.empty()) FindIntrusion(v, s.v, &t);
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
  if (t.intrusion_gap < t.leader_gap) {
    t.leader_gap = t.intrusion_gap;
    t.leader_speed = t.intrusion_speed;
  }
  if (std::isfinite(t.leader_gap) && s.v > t.leader_speed) t.ttc = t.leader_gap / (s.v - t.leader_speed);
  return t;
}

const LaneGeometry& TrafficSensor::GeometryOf(const std::string& lane) {
  auto it = lanes_.find(lane);
  if (it == lanes_.end()) it = lanes_.emplace(lane, session_.GetLaneGeometry(lane)).first;
  return it->second;
}

std::string TrafficSensor::ViaOf(const NearbyVehicle& o) {
  auto next = next_edges_.find(o.id);
  if (next == next_edges_.end() || next->second.first != o.lane) {
    next = next_edges_.insert_or_assign(o.id, std::make_pair(o.lane, session_.NextEdge(o.id))).first;
  }
  for (const LaneLink& link : session_.LaneLinks(o.lane)) {
    if (link.via_lane.empty() || link.to_lane.substr(0, link.to_lane.rfind('_')) != next->second.second) continue;
    switch (link.state) {
      case 'r': case 'u': case 'y': case 'Y': return "";  // it stops at its line
      default: break;
    }
    if (link.has_prio) return link.via_lane;
    // A minor link waits at its line, unless its junction lane leads into another: then it waits inside.
    auto inside = waits_inside_.find(link.via_lane);
    if (inside == waits_inside_.end()) {
      const std::vector<LaneLink> on = session_.LaneLinks(link.via_lane);
      inside = waits_inside_.emplace(link.via_lane, std::any_of(on.begin(), on.end(), [](const LaneLink& l) {
                                       return !l.via_lane.empty() || (!l.to_lane.empty() && l.to_lane[0] == ':');
                                     })).first;
    }
    return inside->second ? link.via_lane : "";
  }
  return "";
}

void TrafficSensor::FindIntrusion(const NearbyVehicle& o, double v, TrafficContext* t) {
  if (path_.empty()) return;
  const double heading = HeadingFromSumo(o.angle_deg);
  const Eigen::Vector2d front(o.x, o.y);
  // A car behind the ego's front going its way follows it, or turns off: not in its path ahead.
  const Eigen::Vector2d ego_dir(std::cos(path_[0].theta), std::sin(path_[0].theta));
  const bool behind = (front - path_[0].p).dot(ego_dir) < 0 && std::cos(WrapAngle(heading - path_[0].theta)) > std::cos(kPi / 4);
  const bool in_junction = o.lane[0] == ':';
  std::string lane = o.lane;  // the junction lane it is on or is about to enter
  double pos0 = o.lane_pos;   // its front along that lane (SUMO's units; < 0 before it)
  if (!in_junction) {
    if (behind || o.speed < kMovingSpeed || (front - path_[0].p).norm() > kPathReach + o.speed * kPredictHorizon) return;
    const double remaining = GeometryOf(o.lane).length - o.lane_pos;
    if (remaining > o.speed * kPredictHorizon) return;
    lane = ViaOf(o);
    pos0 = -remaining;
  }
  const std::string junction = JunctionOfLane(lane);
  if (junction.empty() || std::none_of(path_.begin(), path_.end(), [&](const PathPoint& p) { return *p.junction == junction; })) {
    return;
  }
  const double length = o.length > 0 ? o.length : 5.0, width = o.width > 0 ? o.width : 1.8;
  const double side = vehicle_.width / 2 + kIntrusionMargin;
  const double ego_v = std::max(v, 0.5);
  const double ego_clear = (vehicle_.length + width) / ego_v;
  // The body at `tau` s from now; true when it is in the path (the first place counts).
  const auto test = [&](const Eigen::Vector2d& f, double h, double tau) {
    for (const PathPoint& p : path_) {
      if (*p.junction != junction || DistanceToBody(p.p, f, h, length, width) >= side) continue;
      if (tau > 0 && p.d / ego_v + ego_clear + kPassMargin < tau) continue;  // the ego will have passed
      if (p.d < t->intrusion_gap) {
        t->intrusion_gap = p.d;
        t->intrusion_speed = tau > 0 ? 0.0 : std::max(0.0, o.speed * std::cos(WrapAngle(h - p.theta)));
      }
      return true;
    }
    return false;
  };
  if (in_junction && test(front, heading, 0.0)) return;
  if (behind || o.speed < kMovingSpeed) return;
  // On along its junction lane at its speed, to the lane's end at most: a waiting position is where it stops.
  const LaneGeometry& g = GeometryOf(lane);
  if (g.shape.size() < 2) return;
  std::vector<double> at(1, 0.0);
  for (size_t i = 1; i < g.shape.size(); ++i) {
    at.push_back(at.back() + std::hypot(g.shape[i][0] - g.shape[i - 1][0], g.shape[i][1] - g.shape[i - 1][1]));
  }
  const double scale = g.length > 0 ? at.back() / g.length : 1.0;
  for (double tau = kPredictStep; tau <= kPredictHorizon + 1e-9; tau += kPredictStep) {
    const double ahead = pos0 + o.speed * tau;
    if (ahead < 0) continue;  // still before the junction
    const double pos = std::min(at.back(), ahead * scale);
    size_t i = 1;
    while (i + 1 < at.size() && at[i] < pos) ++i;
    const Eigen::Vector2d a(g.shape[i - 1][0], g.shape[i - 1][1]), b(g.shape[i][0], g.shape[i][1]);
    const double seg = std::max(at[i] - at[i - 1], 1e-9);
    const Eigen::Vector2d p = a + (b - a) * std::clamp((pos - at[i - 1]) / seg, 0.0, 1.0);
    if (test(p, std::atan2(b.y() - a.y(), b.x() - a.x()), tau) || pos >= at.back()) return;
  }
}

const std::vector<std::string>& TrafficSensor::FoesOf(const std::string& lane) {
  auto it = internal_foes_.find(lane);
  if (it == internal_foes_.end()) it = internal_foes_.emplace(lane, session_.InternalFoes(lane)).first;
  return it->second;
}

double TrafficSensor::ClearTime(const NearbyVehicle& o) {
  if (o.speed < kMovingSpeed) return INFINITY;
  return std::max(0.0, GeometryOf(o.lane).length - o.lane_pos + o.length) / o.speed;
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
StopCause TrafficSensor::LinkBlocks(size_t j) {
  const auto& spans = reference_->spans;
  const std::string& next = spans[j + 1].lane_id;
  const auto blocks = [](const LaneLink& link) {
    switch (link.state) {
      case 'r':
      case 'u':
      case 'y':
      case 'Y':
        return StopCause::kSignal;
      default:
        return !link.has_prio && (link.has_foe || !link.is_open) ? StopCause::kRightOfWay : StopCause::kNone;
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
  return StopCause::kNone;
}

StopCause TrafficSensor::EntryBlocked(size_t k, double s_front, double v, const std::vector<NearbyVehicle>& nearby,
                                      const TrafficContext& traffic) {
  const auto& spans = reference_->spans;
  // No room beyond the junction (a queue on the exit): wait at the line rather than block the junction.
  size_t exit = k + 1;
  while (exit < spans.size() && spans[exit].internal) ++exit;
  const double clear = (exit < spans.size() ? spans[exit].s0 : reference_->line.length()) - s_front;
  if (traffic.leader_gap < clear + vehicle_.length + 2.0 && traffic.leader_speed < 3.0) return StopCause::kTraffic;
  if (PathBlocked(k + 1, s_front, v, nearby)) return StopCause::kRightOfWay;
  return LinkBlocks(k);
}

double TrafficSensor::JunctionStopGap(const std::string& ego, double s_front, double v,
                                      const std::vector<NearbyVehicle>& nearby, const TrafficContext& traffic,
                                      bool waiting) {
  ego_ = ego;
  next_links_.reset();
  stop_cause_ = StopCause::kNone;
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
      stop_cause_ = EntryBlocked(k, s_front, v, nearby, traffic);
      if (stop_cause_ != StopCause::kNone) return d + kLineMargin;
      path_checked = true;
    }
  }
  // Inside the junction, an internal junction (one junction lane into the next): where SUMO's left-turners
  // wait for the oncoming traffic their minor link yields to. The entry's link does not cover that conflict.
  const size_t j = here.internal ? k : k + 1;
  if (j + 1 < spans.size() && spans[j].internal && spans[j + 1].internal) {
    const double d = spans[j].s1 - s_front;
    if (d <= reach && !committed(d, kYieldDecel)) {
      stop_cause_ = !path_checked && PathBlocked(j + 1, s_front, v, nearby) ? StopCause::kRightOfWay : LinkBlocks(j);
      if (stop_cause_ != StopCause::kNone) return d + kLineMargin;
    }
  }
  return INFINITY;
}

}  // namespace ft
