#pragma once
// A smooth, arc-length parameterised reference line built from a polyline (e.g. SUMO lane centre lines).
//
// Construction: the polyline is cleaned (duplicate and near-duplicate points dropped), its corners
// optionally rounded within a corridor (Options::corridor), fitted by a
// smoothing cubic B-spline (continuous heading and curvature, deviation from the polyline bounded by
// Options::tolerance, normally within Options::fit_target), then resampled by arc length into spans of equal length h <= Options::span, each a
// quintic Hermite polynomial matching position, tangent and curvature at both ends. Evaluating at s is an
// O(1) span lookup and a Horner evaluation; s is arc length to within ~1e-7 relative.
// The input points are taken as lying on the road's true centre line: the line passes within the tolerance of
// each of them, and between two of them may leave the straight chord by the chord's sagitta.
//
// Conventions: x, y in network coordinates (m); theta counter-clockwise from +x (rad); kappa > 0 when the
// line turns left (counter-clockwise); dkappa = dkappa/ds (1/m^2). Open lines extend beyond [0, length] as
// straight continuations of their end tangents; closed lines (ring roads) wrap s into [0, length).

#include <Eigen/Core>

#include <array>
#include <vector>

#include "common/errors.h"

namespace ft {

/// A polyline the reference cannot be built from, with the spot where it fails (network coordinates, m),
/// so a caller can say which lane or edge is at fault.
class ReferenceLineError : public InputError {
 public:
  ReferenceLineError(const std::string& what, const Eigen::Vector2d& at) : InputError(what), at_(at) {}
  const Eigen::Vector2d& at() const { return at_; }

 private:
  Eigen::Vector2d at_;
};

struct ReferencePoint {
  double s = 0.0;       ///< m
  double x = 0.0;       ///< m
  double y = 0.0;       ///< m
  double theta = 0.0;   ///< rad, heading of the line
  double kappa = 0.0;   ///< 1/m
  double dkappa = 0.0;  ///< 1/m^2
};

class ReferenceLine {
 public:
  enum class Closure { kAuto, kOpen, kClosed };
  struct Options {
    double tolerance = 0.1;     ///< m, hard bound on the distance of every input point from the line
    double fit_target = 0.01;   ///< m, the smoothing picked is the strongest that stays within this
    double knot_spacing = 1.0;  ///< m, B-spline knot spacing (shorter lines use shorter spacing)
    double span = 0.5;          ///< m, max length of one evaluation span
    double merge_distance = 1e-3;  ///< m, consecutive points closer than this are merged
    Closure closure = Closure::kAuto;  ///< kAuto: closed when the first and last points coincide
    /// 1/m; when > 0, corners sharper than this are eased: the vertices around them lose weight until the
    /// line's curvature stays within it (a kink of an imported net is no curve a car can follow).
    double max_curvature = 0.0;
    double ease_tolerance = 2.0;  ///< m, hard bound on an eased vertex's distance from the line
    /// Per input point, overriding ease_tolerance (empty = none); e.g. wider inside junctions.
    std::vector<double> ease_tolerances;
    /// m per input point (empty = none): before the fit, the polyline's corners are rounded into the
    /// widest curves that stay within this of it along the segment the point starts (corner_rounding.h),
    /// so an import's kinks become arcs with smoothly changing curvature instead of being followed.
    std::vector<double> corridor;
    double corridor_max_sigma = 40.0;  ///< m, the widest a kink is spread (Gaussian sigma)
  };
  /// An input vertex the line was allowed to leave by more than fit_target, to keep within max_curvature.
  struct EasedVertex {
    size_t index = 0;       ///< into the input points
    double deviation = 0.0; ///< m from the line
  };

  ReferenceLine() = default;

  /// @throws InputError if fewer than 2 distinct points, a non-finite coordinate, a line shorter than
  ///         1 cm, or a polyline the smoothing cannot follow within Options::tolerance.
  static ReferenceLine FromPolyline(const std::vector<Eigen::Vector2d>& points, const Options& options);
  static ReferenceLine FromPolyline(const std::vector<Eigen::Vector2d>& points) {
    return FromPolyline(points, Options());
  }

  double length() const { return length_; }
  bool closed() const { return closed_; }
  double span_length() const { return h_; }
  int span_count() const { return static_cast<int>(coef_.size()); }
  /// Vertices eased to respect Options::max_curvature (empty when none was needed).
  const std::vector<EasedVertex>& eased() const { return eased_; }

  /// The reference point at arc length s (wrapped when closed, extrapolated straight beyond open ends).
  ReferencePoint At(double s) const;
  /// Position r(s) and its first three derivatives in s; any pointer may be null.
  void Eval(double s, Eigen::Vector2d* r, Eigen::Vector2d* d1, Eigen::Vector2d* d2, Eigen::Vector2d* d3) const;
  /// s mapped into [0, length) for closed lines; unchanged for open ones.
  double Wrap(double s) const;
  /// Signed difference b - a along the line; for closed lines the shorter way round.
  double Delta(double a, double b) const;

  /// Samples at the span boundaries: s = k h, k = 0..span_count() (the last equals the first when closed).
  const std::vector<Eigen::Vector2d>& sample_points() const { return sample_xy_; }
  const std::vector<Eigen::Vector2d>& sample_tangents() const { return sample_t_; }

 private:
  // Per span: r(s_k + d) = sum_i c[i] d^i, i = 0..5.
  using Coeffs = std::array<Eigen::Vector2d, 6>;
  std::vector<Coeffs> coef_;
  std::vector<Eigen::Vector2d> sample_xy_, sample_t_;
  double h_ = 1.0;
  double length_ = 0.0;
  bool closed_ = false;
  std::vector<EasedVertex> eased_;
};

}  // namespace ft
