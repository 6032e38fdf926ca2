#pragma once
// Penalised least-squares fit of a uniform cubic B-spline to a polyline (a P-spline): the smoothing stage
// of ReferenceLine. Cubic B-splines are C2, so heading and curvature come out continuous even though the
// input (a SUMO lane shape) has a kink at every vertex. The penalty is on third differences of the control
// points, which leaves straights and constant arcs free and damps changes of curvature.
//
// Notation: u is chord length along the input polyline (m), the spline's parameter; knots are uniform with
// spacing du; r(u) = sum_i c_i B_i(u); r', r'' are derivatives in u (not arc length).

#include <Eigen/Core>

#include <vector>

namespace ft {

class CubicBSpline2d {
 public:
  CubicBSpline2d() = default;
  /// `control` holds n control points; open: n = spans + 3, closed (periodic): n = spans.
  CubicBSpline2d(std::vector<Eigen::Vector2d> control, double du, int spans, bool closed);

  double u_max() const { return du_ * spans_; }
  int spans() const { return spans_; }
  double du() const { return du_; }
  bool closed() const { return closed_; }
  /// r(u) and its first two u-derivatives; u is clamped to [0, u_max] (wrapped when closed).
  void Eval(double u, Eigen::Vector2d* r, Eigen::Vector2d* d1, Eigen::Vector2d* d2) const;

 private:
  std::vector<Eigen::Vector2d> control_;
  double du_ = 1.0;
  int spans_ = 0;
  bool closed_ = false;
};

struct SplineFitResult {
  CubicBSpline2d spline;
  double lambda = 0.0;         ///< the smoothing weight chosen
  double max_deviation = 0.0;  ///< m, max over the vertices of |P - r(u_P)|: an upper bound on distance
};

/// Fits the smoothest spline (largest penalty on a fixed ladder) whose deviation from every vertex stays
/// within `target` metres; when none does, the closest fit (the caller checks it against its hard bound).
/// The target must be small: the penalty pulls arcs inwards (r''' = -kappa^2 r' on a circle), so a fit that
/// uses up a large deviation biases the curvature of tight arcs. `points` are distinct consecutive polyline vertices; when `closed`, the last
/// point connects back to the first. `knot_spacing` is the target du (m).
/// @pre points.size() >= 2, total length > 0.
/// `u_weight` (empty = all 1) scales the pull of the data along the line: the data at chord length u weigh
/// u_weight[round(u / u_step)] times their usual weight. Only vertices at full weight count towards the
/// deviation the target bounds (lighter ones are being eased, see ReferenceLine::Options::max_curvature).
SplineFitResult FitSmoothingSpline(const std::vector<Eigen::Vector2d>& points, bool closed, double target,
                                   double knot_spacing, const std::vector<double>& u_weight = {}, double u_step = 1.0);

}  // namespace ft
