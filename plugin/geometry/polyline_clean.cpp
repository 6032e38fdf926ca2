#include "plugin/geometry/polyline_clean.h"

#include <cmath>
#include <stdexcept>

namespace ft {

const char* RepairKindName(PolylineRepair::Kind kind) {
  switch (kind) {
    case PolylineRepair::Kind::kMerged: return "near-duplicate point merged";
    case PolylineRepair::Kind::kBackTrack: return "back-tracking point dropped";
  }
  return "?";
}

CleanedPolyline CleanPolyline(const std::vector<Eigen::Vector2d>& points, const std::vector<int>& piece,
                              const CleanOptions& options) {
  if (points.size() != piece.size()) throw std::invalid_argument("CleanPolyline: points and piece differ in size");
  CleanedPolyline out;
  const double cos_max = std::cos(options.max_turn);
  const auto record = [&](PolylineRepair::Kind kind, int piece_of, const Eigen::Vector2d& at,
                          const Eigen::Vector2d& neighbour) {
    out.repairs.push_back(PolylineRepair{kind, piece_of, at, (at - neighbour).norm()});
  };
  const auto drop = [&](PolylineRepair::Kind kind, size_t k, const Eigen::Vector2d& neighbour) {
    record(kind, out.piece[k], out.points[k], neighbour);
  };
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& p = points[i];
    const bool last = i + 1 == points.size();
    // A step back: the turn at the last kept point is sharper than max_turn. Drop that point (the one that
    // overshot) and look again from the one before.
    while (out.points.size() >= 2) {
      const Eigen::Vector2d& a = out.points[out.points.size() - 2];
      const Eigen::Vector2d& b = out.points.back();
      const Eigen::Vector2d in = b - a, next = p - b;
      if (next.norm() < 1e-12 || in.dot(next) >= cos_max * in.norm() * next.norm()) break;
      drop(PolylineRepair::Kind::kBackTrack, out.points.size() - 1, p);
      out.points.pop_back();
      out.piece.pop_back();
    }
    if (!out.points.empty() && (p - out.points.back()).norm() < options.min_spacing) {
      // Keep the line's end where it is: the last point replaces the kept one (unless that is the first).
      if (last && out.points.size() >= 2) {
        drop(PolylineRepair::Kind::kMerged, out.points.size() - 1, p);
        out.points.back() = p;
        out.piece.back() = piece[i];
      } else if ((p - out.points.back()).norm() > 1e-3) {  // exact joints of consecutive lanes are no repair
        record(PolylineRepair::Kind::kMerged, piece[i], p, out.points.back());
      }
      continue;
    }
    out.points.push_back(p);
    out.piece.push_back(piece[i]);
  }
  return out;
}

}  // namespace ft
