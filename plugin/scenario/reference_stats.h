#pragma once
// What a route's reference looks like to a driver: how sharp it gets, how fast its curvature changes,
// and how far it leaves the lane centre it was built from (`frenettrack reference`, tests).

#include "plugin/scenario/route_reference.h"

namespace ft {

struct ReferenceStats {
  double length = 0.0;            ///< m
  double kappa_max = 0.0;         ///< 1/m, peak |curvature|
  double dkappa_p99 = 0.0;        ///< 1/m^2, 99th percentile of |dkappa/ds| over s
  double dkappa_max = 0.0;        ///< 1/m^2, peak |dkappa/ds|
  double lane_deviation_max = 0.0;  ///< m, farthest from the stitched lane centre lines (eased corners included)
  double corridor_excess_max = 0.0;  ///< m, farthest beyond the corridor `shape` gives each lane (0 = within)
  int eased_corners = 0;          ///< lane points the reference was allowed to leave beyond the corridor
};

/// Samples `ref` every `step` m (curvature in the open, deviation to the lane centre found near each
/// sample's own place along the route, so an overpass's other level does not count as near).
ReferenceStats MeasureReference(const RouteReference& ref, const ReferenceShape& shape, double step = 0.25);

}  // namespace ft
