#include "plugin/geometry/lane_pose.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ft {
namespace {

constexpr double kPositionEps = 0.1;  // SUMO's POSITION_EPS: the least shape length a lane divides by

double Length3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
}

void CheckShape(const std::vector<std::array<double, 3>>& shape, double length) {
  if (shape.size() < 2 || !(length > 0.0)) {
    throw std::invalid_argument("lane pose: a lane needs two shape points and a positive length (got " +
                                std::to_string(shape.size()) + " points, length " + std::to_string(length) + ")");
  }
}

// Geometry length per unit of lane position (SUMO's myLengthGeometryFactor).
double GeometryFactor(const std::vector<std::array<double, 3>>& shape, double length) {
  double total = 0.0;
  for (size_t i = 1; i < shape.size(); ++i) total += Length3(shape[i - 1], shape[i]);
  return std::max(kPositionEps, total) / length;
}

}  // namespace

Eigen::Vector2d LanePointAt(const std::vector<std::array<double, 3>>& shape, double length, double pos, double pos_lat) {
  CheckShape(shape, length);
  const double at = pos * GeometryFactor(shape, length);
  double seen = 0.0;
  size_t i = 1;
  // SUMO's PositionVector::positionAtOffset: the first segment whose end lies beyond `at` (else the last).
  for (; i + 1 < shape.size(); ++i) {
    const double d = Length3(shape[i - 1], shape[i]);
    if (seen + d > at) break;
    seen += d;
  }
  const Eigen::Vector2d a(shape[i - 1][0], shape[i - 1][1]), b(shape[i][0], shape[i][1]);
  const double d3 = Length3(shape[i - 1], shape[i]), d2 = (b - a).norm();
  if (d2 == 0.0 || d3 == 0.0) return a;
  const Eigen::Vector2d left(-(b - a).y() / d2, (b - a).x() / d2);
  return a + (b - a) * ((at - seen) / d3) + left * pos_lat;
}

LanePose LanePoseOf(const std::vector<std::array<double, 3>>& shape, double length, const Eigen::Vector2d& p) {
  CheckShape(shape, length);
  const double g = GeometryFactor(shape, length);
  LanePose best;
  best.error = INFINITY;
  double best_dist = INFINITY, seen = 0.0;
  for (size_t i = 1; i < shape.size(); ++i) {
    const Eigen::Vector2d a(shape[i - 1][0], shape[i - 1][1]), b(shape[i][0], shape[i][1]);
    const double d3 = Length3(shape[i - 1], shape[i]), d2 = (b - a).norm();
    if (d2 == 0.0) {
      seen += d3;
      continue;
    }
    const Eigen::Vector2d t = (b - a) / d2, left(-t.y(), t.x());
    const double u = std::clamp((p - a).dot(t), 0.0, d2);
    const double w = (p - a).dot(left);
    const double error = (a + t * u + left * w - p).norm();
    // The segment nearest the point (a lane's strip reaches sideways without end, so the nearest, not the
    // first exact one); at equal distance, inside a corner, the one that represents it exactly.
    const double dist = std::hypot(error, w);
    const bool better = dist < best_dist - 1e-9 || (dist <= best_dist + 1e-9 && error < best.error);
    if (better) {
      best_dist = dist;
      best.pos = (seen + u * d3 / d2) / g;
      best.pos_lat = w;
      best.error = error;
    }
    seen += d3;
  }
  return best;
}

}  // namespace ft
