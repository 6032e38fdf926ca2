#pragma once
// A point given as SUMO gives a vehicle's: by lane position and lateral offset. SUMO draws a vehicle on
// lane L at lane position `pos` with lateral offset `pos_lat` at
//   shape.positionAtOffset(pos * g, -pos_lat),   g = max(0.1, |shape|) / length
// (MSLane::geometryPositionAtOffset, with |shape| and the segment lengths in 3D): on the segment where the
// cumulative length passes pos * g, that far along it, moved pos_lat along the segment's left normal
// (2D). LanePoseOf inverts this, so a pose FrenetTrack knows can be handed to SUMO by lane
// (Vehicle::moveTo + setLateralLanePosition) and SUMO puts the vehicle exactly there.

#include <Eigen/Core>

#include <array>
#include <vector>

namespace ft {

struct LanePose {
  double pos = 0.0;      ///< m along the lane, in SUMO's lane length
  double pos_lat = 0.0;  ///< m from the lane's centre line, left positive
  double error = 0.0;    ///< m between the point and where SUMO draws (pos, pos_lat); 0 up to rounding
                         ///< inside a lane's reach, > 0 in the wedge outside a corner or past the ends
};

/// `shape`: the lane's centre line as SUMO holds it (x, y, z), `length` SUMO's lane length (m).
/// Uses the segment nearest `p` (at equal distance, the one that represents it exactly).
/// @throws std::invalid_argument for a shape of fewer than two points or a non-positive length.
LanePose LanePoseOf(const std::vector<std::array<double, 3>>& shape, double length, const Eigen::Vector2d& p);

/// Where SUMO draws (pos, pos_lat) on that lane (the forward formula above), 2D.
Eigen::Vector2d LanePointAt(const std::vector<std::array<double, 3>>& shape, double length, double pos, double pos_lat);

}  // namespace ft
