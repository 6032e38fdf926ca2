#pragma once
// Rounding a polyline's corners into the widest curves a corridor allows: the first stage of
// ReferenceLine when Options::corridor is set.
//
// An imported lane shape (OpenStreetMap through netconvert) is a polyline whose vertices kink by a degree
// or two every few metres: the road they approximate is smooth. Each vertex i turns the tangent by
// dt_i = t_i - t_(i-1); the polyline's second derivative is the sum of dt_i delta(u - u_i) (u = chord
// length). The rounded line spreads each kink over a Gaussian of its own width sigma_i:
//   r~(u) = r(u) + sum_i dt_i E_i(u - u_i),   E(x) = sigma phi(x / sigma) - |x| Phi(-|x| / sigma),
// so r~'' = sum_i dt_i phi_i(u - u_i): a kink on its own becomes a turn whose curvature has one sign
// only (r~' is a convex mix of the tangents either side, so r~' x dt_i has the sign of the kink) and
// changes smoothly. Each sigma_i starts as wide as the vertex's own corridor allows for its kink alone
// (the cut at the vertex is 0.399 sigma |dt_i|) and shrinks where neighbouring kinks together take the
// line further than the corridor: on a genuine arc, where the smoothing's pull inwards (sigma^2 kappa / 2)
// is what binds.

#include <Eigen/Core>

#include <vector>

namespace ft {

struct RoundedPolyline {
  std::vector<Eigen::Vector2d> points;  ///< the rounded line, sampled every `spacing` of chord length
  std::vector<size_t> vertex;           ///< per sample: the input vertex starting its polyline segment
  std::vector<double> sigma;            ///< per input vertex: the width its kink was spread over (m)
  double max_deviation = 0.0;           ///< m, max over the samples of |r~(u) - r(u)|
};

/// Rounds `points` (distinct consecutive vertices, no reversal; the last joins the first when `closed`)
/// within `corridor` (m per vertex, the bound on |r~(u) - r(u)| along the segments it starts). Widths
/// are at most `max_sigma` (m), and on an open line at most half the distance to its nearer end, so
/// the line keeps its end tangents. `spacing` (m) is the sample step.
RoundedPolyline RoundCorners(const std::vector<Eigen::Vector2d>& points, bool closed,
                             const std::vector<double>& corridor, double max_sigma = 40.0, double spacing = 0.25);

}  // namespace ft
