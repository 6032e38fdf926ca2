#pragma once
// What the ego senses of the traffic around it, along its reference: the leader and follower on its lane,
// the nearest vehicles in the adjacent lanes, and where SUMO's link logic (lights, right of way, a foe on
// the ego's path through a junction, no room beyond it) makes it wait at a junction's stop line.

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "plugin/geometry/path_matcher.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/sumo/session.h"
#include "policy/control/tracking_state.h"

namespace ft {

/// Background traffic seen from the ego, in its reference's Frenet frame.
struct TrafficContext {
  double leader_gap = INFINITY, leader_speed = 0.0;      ///< same lane ahead; gap bumper to bumper
  double follower_gap = INFINITY, follower_speed = 0.0;  ///< same lane behind
  double left_gap = INFINITY, right_gap = INFINITY;      ///< nearest in the adjacent lanes, |ds| bumper to bumper
  double ttc = INFINITY;                                 ///< s to contact with the leader at current speeds
  /// A car in a junction ahead whose body is, or soon will be, in the ego's path (also the leader when
  /// nearer): the gap from the ego's front to where it intrudes, and its speed along the path (0 when
  /// predicted).
  double intrusion_gap = INFINITY, intrusion_speed = 0.0;
  int neighbours = 0;
};

/// What holds the ego back: a light (red or yellow), a junction foe it yields to (or a car in its path
/// through the junction), or traffic (a car ahead, or a queue leaving no room beyond the junction).
enum class StopCause { kNone, kSignal, kRightOfWay, kTraffic };

class TrafficSensor {
 public:
  /// `neighbour_range`: how far along the reference (m) a vehicle off the route still counts.
  TrafficSensor(Session& session, const VehicleParams& vehicle, double neighbour_range);

  /// The reference the ego follows (kept by reference: it must outlive its use here).
  void SetReference(const RouteReference& reference);
  /// A new episode: the matching hints of the background vehicles go.
  void Reset() {
    hints_.clear();
    next_edges_.clear();
  }

  /// The gaps around the ego (rear-axle state `s`) to the vehicles SUMO reports `nearby`.
  TrafficContext Gaps(const TrackingState& s, const std::vector<NearbyVehicle>& nearby);
  /// The distance from the ego's front at `s_front` (speed `v`) to where it must stop for the junction
  /// ahead, INFINITY where it may go on. `waiting`: it stopped for this junction at the last step (so it
  /// is not committed to driving through).
  /// `ego`: its SUMO id, whose links SUMO judges for it where it can.
  double JunctionStopGap(const std::string& ego, double s_front, double v, const std::vector<NearbyVehicle>& nearby,
                         const TrafficContext& traffic, bool waiting);
  /// Why the last JunctionStopGap asked for a stop (kNone where it did not).
  StopCause stop_cause() const { return stop_cause_; }

 private:
  const std::vector<std::string>& FoesOf(const std::string& lane);
  const LaneGeometry& GeometryOf(const std::string& lane);
  /// Where a car on a junction lane the ego is about to cross is, or will be within a short prediction
  /// along its lane, in the ego's swept path ahead (`v`: the ego's speed).
  void FindIntrusion(const NearbyVehicle& o, double v, TrafficContext* t);
  /// The junction lane a car on a normal lane drives into next, where it may drive into the junction: ""
  /// where it waits at its line (a red light, a minor link with no wait inside) or leaves no junction lane.
  std::string ViaOf(const NearbyVehicle& o);
  /// A car on a junction lane that crosses the ego's path from span `from` on, and still on it when the
  /// ego (front at `s_front`, speed `v`) could get there.
  bool PathBlocked(size_t from, double s_front, double v, const std::vector<NearbyVehicle>& nearby);
  /// s before a car on junction lane `lane` has left it (INFINITY when it stands).
  double ClearTime(const NearbyVehicle& o);
  /// SUMO's verdict on the link from span j into span j + 1: for the ego itself where SUMO offers it
  /// (NextLinks, from normal lanes), else for a default car. kNone where it may go.
  StopCause LinkBlocks(size_t j);
  /// The ego must wait at the entry of the junction span k leads into: no room beyond it, a foe on its
  /// path through it, or the link says so.
  StopCause EntryBlocked(size_t k, double s_front, double v, const std::vector<NearbyVehicle>& nearby,
                         const TrafficContext& traffic);

  Session& session_;
  const VehicleParams vehicle_;
  const double neighbour_range_;
  const RouteReference* reference_ = nullptr;
  std::unique_ptr<PathMatcher> matcher_;                // of the background vehicles on the reference
  std::unordered_map<std::string, double> hints_;        // background vehicle -> last matched s
  std::unordered_map<std::string, std::vector<std::string>> internal_foes_;  // junction lane -> its foe lanes
  std::unordered_map<std::string, LaneGeometry> lanes_;  // lane -> its shape and length
  std::vector<std::string> span_junctions_;             // per span: its junction's id, "" off junctions
  std::unordered_map<std::string, std::pair<std::string, std::string>> next_edges_;  // car -> (its lane, next edge)
  std::unordered_map<std::string, bool> waits_inside_;  // junction lane -> it leads into another
  // The ego's path ahead at this step, sampled every metre: position and the junction it crosses there.
  struct PathPoint {
    double d;  // m from the ego's front
    Eigen::Vector2d p;
    double theta;
    const std::string* junction;
  };
  std::vector<PathPoint> path_;
  std::string ego_;                                      // of the JunctionStopGap in progress
  std::optional<std::vector<LaneLink>> next_links_;      // its NextLinks, fetched once when needed
  StopCause stop_cause_ = StopCause::kNone;              // of the last JunctionStopGap
};

}  // namespace ft
