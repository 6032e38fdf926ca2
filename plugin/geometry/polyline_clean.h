#pragma once
// Cleaning of stitched lane centre lines before smoothing. Real nets (OpenStreetMap imports above all)
// carry artefacts no car drives: duplicate and near-duplicate points, micro-edges a few decimetres long
// whose direction is noise, a lane's end overlapping the next lane's start so the stitched line steps back,
// internal lanes that back-track. Clean() drops such points and says what it dropped and where.
//
// Each input point carries the index of the piece (route edge or junction lane) it came from, so repairs
// can name the edge.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ft {

struct PolylineRepair {
  enum class Kind { kMerged, kBackTrack };
  Kind kind = Kind::kMerged;
  int piece = 0;            ///< the piece the dropped point belonged to
  Eigen::Vector2d at;       ///< m, the dropped point
  double distance = 0.0;    ///< m, how far the dropped point lay from the cleaned line's neighbour
};

struct CleanedPolyline {
  std::vector<Eigen::Vector2d> points;
  std::vector<int> piece;  ///< per kept point
  std::vector<PolylineRepair> repairs;
};

struct CleanOptions {
  double min_spacing = 0.3;  ///< m; a point closer than this to the previous kept one is merged into it
  double max_turn = 1.9198621771937625;  ///< rad (110 deg); a sharper turn at one vertex is a step back
};

/// @pre points.size() == piece.size().
CleanedPolyline CleanPolyline(const std::vector<Eigen::Vector2d>& points, const std::vector<int>& piece,
                              const CleanOptions& options = CleanOptions());

const char* RepairKindName(PolylineRepair::Kind kind);

}  // namespace ft
