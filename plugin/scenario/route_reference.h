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

struct LaneSpan {
  double s0 = 0.0, s1 = 0.0;  ///< m along the reference line
  std::string lane_id;        ///< "e1_0", or ":n1_2_0" on a junction
  std::string edge_id;
  int lane_index = 0;
  bool internal = false;
  double width = 3.2;         ///< m
  double left_extent = 1.6;   ///< m from the lane centre to the carriageway's left edge
  double right_extent = 1.6;  ///< m from the lane centre to its right edge
};

struct RouteReference {
  ReferenceLine line;
  std::vector<LaneSpan> spans;
  std::vector<Eigen::Vector2d> polyline;  ///< the stitched lane centre lines before smoothing
  double start_s = 0.0;                   ///< s of the ego's departure point (front bumper at depart_pos)
  std::vector<int> lanes;                 ///< the lane index chosen on each route edge (at its exit)

  /// The span holding s (clamped to the first and last).
  const LaneSpan& SpanAt(double s) const;
};

/// @throws InputError naming `where` when an edge has no connection to the next, or the lanes cannot be
/// stitched into a smooth line.
RouteReference BuildRouteReference(const NetFile& net, const std::vector<std::string>& route, int start_lane,
                                   double depart_pos, const std::string& where);

}  // namespace ft
