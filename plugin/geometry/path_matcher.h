#pragma once
// Matching a point to a reference line: finding s*, the arc length of its foot point, where
// (p - r(s*)) . t(s*) = 0. Kept apart from the Frenet conversion, which works relative to the matched point.
//
// Warm start: Newton from the previous s. The result is accepted when it converged to a local minimum of
// the distance (1 - kappa l > 0), moved at most Options::max_jump along the line, and the line's heading
// there is within Options::heading_gate of the vehicle's; without a heading, also only when no part of
// the line is nearer (a local minimum on a far leg is not the foot point). Otherwise a global search over
// a uniform grid of the line's samples picks the nearest heading-compatible candidate, refined by Newton.
// So on a hairpin the match stays on the leg being driven, and a lost hint recovers.

#include <Eigen/Core>

#include <cmath>
#include <vector>

#include "plugin/geometry/reference_line.h"

namespace ft {

struct MatchResult {
  ReferencePoint ref;  ///< the reference point at s*
  double l = 0.0;      ///< m, signed offset along the left normal (l > 0 left of the line)
  bool warm = false;   ///< true when the warm start was accepted
};

class PathMatcher {
 public:
  struct Options {
    double heading_gate = 1.5707963267948966;  ///< rad; candidates whose heading differs more are skipped
    double max_jump = 15.0;                    ///< m along the line a warm start may move
    double cell = 8.0;                         ///< m, grid cell size (grown for very large extents)
  };

  /// Keeps a reference to `line`, which must outlive the matcher.
  explicit PathMatcher(const ReferenceLine& line) : PathMatcher(line, Options()) {}
  PathMatcher(const ReferenceLine& line, const Options& options);

  /// Global search. `heading` (rad) gates candidates; pass NaN for no gate.
  MatchResult MatchGlobal(const Eigen::Vector2d& p, double heading) const;
  /// Warm start from `hint` (previous s), falling back to MatchGlobal when the checks fail.
  MatchResult Match(const Eigen::Vector2d& p, double heading, double hint) const;

  /// The foot point near a known position `s_estimate` (e.g. from a lane position): Newton from there,
  /// kept only if it converged within `max_move` m of the estimate, else the estimate itself. Never global,
  /// so it cannot land on another lap or on the other level of an overpass.
  MatchResult MatchNear(const Eigen::Vector2d& p, double s_estimate, double max_move) const;
  /// Newton projection from `s0`; returns false when it did not converge.
  bool Project(const Eigen::Vector2d& p, double s0, double* s) const;

  /// True when some part of the line passes within `d` m of `p` (a grid lookup within d: cheap when no
  /// part does, so a vehicle far from the route needs no matching at all).
  bool Within(const Eigen::Vector2d& p, double d) const;

  const ReferenceLine& line() const { return *line_; }

 private:
  MatchResult Finish(const Eigen::Vector2d& p, double s, bool warm) const;
  bool HeadingOk(double theta_ref, double heading) const;
  /// True when some part of the line is clearly nearer to `p` than `d` (a grid lookup within d only, so
  /// it is cheap for the small offsets of a tracked vehicle).
  bool CloserExists(const Eigen::Vector2d& p, double d) const;
  /// True when a chord of the sampled line lies strictly within `d` of `p`.
  bool ChordWithin(const Eigen::Vector2d& p, double d) const;
  /// Squared distance from `p` to the chord between samples k and k+1; `w` in [0, 1] along it.
  double SegmentDistance2(int k, const Eigen::Vector2d& p, double* w) const;
  /// True only when no segment of the line can pass the heading gate for `heading` (checked with a margin,
  /// so a false answer says nothing): MatchGlobal then needs the nearest segment only, not a gated one.
  bool NoneWithinGate(double heading) const;

  const ReferenceLine* line_;
  Options options_;
  double cos_gate_;
  // Grid over the sample points: cells_ in row-major CSR form; each entry is a segment (sample k -> k+1).
  double x0_ = 0.0, y0_ = 0.0, cell_ = 8.0;
  double chord_sagitta_ = 0.0;  ///< m, bound on how far a chord lies inside the curve
  int nx_ = 1, ny_ = 1;
  std::vector<int> cell_start_, cell_items_;
  std::vector<double> tangent_angles_;  ///< sorted headings of the segments; empty: NoneWithinGate is off
};

}  // namespace ft
