#pragma once
// The ego's reference: the centre lines of the lanes along its route, stitched across the junctions'
// internal lanes (following each connection's `via` chain), smoothed into a ReferenceLine. Where the route
// needs another lane to continue, the line moves over in the last part of an edge (a lane change), the
// lanes being chosen to keep the start lane's index when the connections allow. Lane widths and the
// carriageway's extent are kept per piece, for the off-lane metric and the off-road check.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "plugin/geometry/reference_line.h"
#include "plugin/scenario/net_file.h"

namespace ft {

/// 1/m: the sharpest reference a route gets (radius 6 m; the default car turns at 5 m at full lock).
constexpr double kReferenceMaxCurvature = 1.0 / 6.0;

/// How the route's lane centre lines become its reference.
struct ReferenceShape {
  double max_curvature = kReferenceMaxCurvature;  ///< 1/m; sharper corners are eased beyond the corridor
  /// m: the reference keeps within min(max_deviation, (lane width - vehicle_width) / 2 - margin) of the
  /// lane centre (at least kMinCorridor), rounding the import's kinks into curves within that corridor.
  double max_deviation = 0.3;
  double margin = 0.2;         ///< m between the car's side and its lane's edge
  double vehicle_width = 1.8;  ///< m
  /// The corridor on a lane of `width` m.
  double Corridor(double width) const;
};

/// m: the corridor on a lane too narrow for the formula (today's fit still smooths within this).
constexpr double kMinCorridor = 0.05;

struct LaneSpan {
  double s0 = 0.0, s1 = 0.0;  ///< m along the reference line
  std::string lane_id;        ///< "e1_0", or ":n1_2_0" on a junction
  std::string edge_id;
  int lane_index = 0;
  bool internal = false;
  double width = 3.2;         ///< m
  double left_extent = 1.6;   ///< m from the lane centre to the carriageway's left edge
  double right_extent = 1.6;  ///< m from the lane centre to its right edge
  double lane_length = 0.0;   ///< m, SUMO's length of the lane (lane positions are in these units)
  int route_index = 0;        ///< the route edge this piece is, or follows (junction lanes)
};

/// A spot where the lanes' geometry was repaired to make the reference.
struct ReferenceRepair {
  std::string kind;     ///< "back-tracking point dropped", "near-duplicate point merged", "corner eased"
  std::string edge_id;  ///< the edge (or junction lane's edge) the spot belongs to
  Eigen::Vector2d at;   ///< m, the lane point concerned
  double distance = 0.0;  ///< m: how far the reference passes from that lane point
};

struct RouteReference {
  ReferenceLine line;
  std::vector<LaneSpan> spans;
  std::vector<Eigen::Vector2d> polyline;  ///< the stitched lane centre lines before smoothing
  double start_s = 0.0;                   ///< s of the ego's departure point (front bumper at depart_pos)
  std::vector<int> lanes;                 ///< the lane index chosen on each route edge (at its exit)
  std::vector<ReferenceRepair> repairs;   ///< what was repaired in the lanes' geometry, in route order

  /// The span holding s (clamped to the first and last).
  const LaneSpan& SpanAt(double s) const;
  /// s of a position SUMO reports (`road` edge id, `lane_pos` m along its lane), on the occurrence of that
  /// edge nearest `near_s` (a route may pass an edge twice); NaN when the route does not use that edge.
  double SFromLanePosition(const std::string& road, double lane_pos, double near_s) const;
};

/// How far SUMO's idea of a vehicle is from where it is (m): SUMO reports it on `road`/`lane` at `lane_pos`;
/// its front bumper is truly at `front`, `s_front` along the route. Infinite when that road is not the
/// route near s_front (another lap, the other level of an overpass: a jump); otherwise the difference
/// between lane_pos and front's own position on that lane (lane positions, not s, so the eased
/// reference's shorter corners do not count).
double PlacementError(const RouteReference& ref, const NetFile& net, const std::string& road, const std::string& lane,
                      double lane_pos, double s_front, const Eigen::Vector2d& front);

/// The lanes' centre lines are cleaned (near-duplicate and back-tracking points dropped, so overlaps at lane
/// joints and micro-edges go), their corners rounded within the corridor `shape` gives each lane, and
/// corners still sharper than `shape.max_curvature` (1/m) are eased, within
/// ReferenceLine::Options::ease_tolerance of the lanes; every repair is listed in `repairs`.
/// @throws InputError naming `where` and the edge when an edge has no connection to the next, the route
/// makes a U-turn, consecutive lanes leave a gap, or a corner cannot be eased within the tolerance.
RouteReference BuildRouteReference(const NetFile& net, const std::vector<std::string>& route, int start_lane,
                                   double depart_pos, const std::string& where, const ReferenceShape& shape = {});

}  // namespace ft
