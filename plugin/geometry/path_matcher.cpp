#include "plugin/geometry/path_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ft {
namespace {
constexpr double kGateMargin = 1e-3;  // rad: far beyond the rounding of atan2 and of the unit tangents
}  // namespace

PathMatcher::PathMatcher(const ReferenceLine& line, const Options& options)
    : line_(&line), options_(options), cos_gate_(std::cos(options.heading_gate)) {
  const auto& pts = line.sample_points();
  Eigen::Vector2d lo = pts.front(), hi = pts.front();
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Keep the grid at a few million cells at most, whatever the extent.
  const double area = std::max(1.0, (hi.x() - lo.x()) * (hi.y() - lo.y()));
  cell_ = std::max(options.cell, std::sqrt(area / 4e6));
  x0_ = lo.x();
  y0_ = lo.y();
  nx_ = static_cast<int>((hi.x() - lo.x()) / cell_) + 1;
  ny_ = static_cast<int>((hi.y() - lo.y()) / cell_) + 1;
  const int nseg = line.span_count();
  for (int k = 1; k < nseg; ++k) {
    const Eigen::Vector2d a = pts[static_cast<size_t>(k)] - pts[static_cast<size_t>(k) - 1];
    const Eigen::Vector2d b = pts[static_cast<size_t>(k) + 1] - pts[static_cast<size_t>(k)];
    const double turn = std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
    chord_sagitta_ = std::max(chord_sagitta_, 0.25 * turn * b.norm());  // twice h * angle / 8, for margin
  }
  std::vector<int> cell_of(static_cast<size_t>(nseg));
  cell_start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (int k = 0; k < nseg; ++k) {
    const Eigen::Vector2d mid = 0.5 * (pts[static_cast<size_t>(k)] + pts[static_cast<size_t>(k) + 1]);
    const int ix = std::clamp(static_cast<int>((mid.x() - x0_) / cell_), 0, nx_ - 1);
    const int iy = std::clamp(static_cast<int>((mid.y() - y0_) / cell_), 0, ny_ - 1);
    cell_of[static_cast<size_t>(k)] = iy * nx_ + ix;
    ++cell_start_[static_cast<size_t>(cell_of[static_cast<size_t>(k)]) + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.resize(static_cast<size_t>(nseg));
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int k = 0; k < nseg; ++k) cell_items_[static_cast<size_t>(fill[static_cast<size_t>(cell_of[static_cast<size_t>(k)])]++)] = k;
  // The gate compares dot products with unit tangents; the angle index stands in for it only while the
  // tangents are unit to well within its margin.
  const auto& tans = line.sample_tangents();
  bool unit = options.heading_gate + kGateMargin < M_PI;
  for (int k = 0; k < nseg && unit; ++k) unit = std::abs(tans[static_cast<size_t>(k)].norm() - 1.0) < 1e-6;
  if (unit) {
    tangent_angles_.reserve(static_cast<size_t>(nseg));
    for (int k = 0; k < nseg; ++k) {
      tangent_angles_.push_back(std::atan2(tans[static_cast<size_t>(k)].y(), tans[static_cast<size_t>(k)].x()));
    }
    std::sort(tangent_angles_.begin(), tangent_angles_.end());
  }
}

bool PathMatcher::NoneWithinGate(double heading) const {
  if (tangent_angles_.empty() || !std::isfinite(heading)) return false;
  const double h = std::remainder(heading, 2.0 * M_PI);
  const double reach = options_.heading_gate + kGateMargin;
  for (const double shift : {-2.0 * M_PI, 0.0, 2.0 * M_PI}) {
    const auto it = std::lower_bound(tangent_angles_.begin(), tangent_angles_.end(), h - reach + shift);
    if (it != tangent_angles_.end() && *it <= h + reach + shift) return false;
  }
  return true;
}

bool PathMatcher::HeadingOk(double theta_ref, double heading) const {
  return std::isnan(heading) || std::cos(heading - theta_ref) >= cos_gate_;
}

bool PathMatcher::Project(const Eigen::Vector2d& p, double s0, double* s_out) const {
  double s = s0;
  const double max_step = 4.0 * line_->span_length() + 1.0;
  for (int it = 0; it < 30; ++it) {
    Eigen::Vector2d r, d1, d2;
    line_->Eval(s, &r, &d1, &d2, nullptr);
    const Eigen::Vector2d e = p - r;
    const double g = e.dot(d1);
    double gp = e.dot(d2) - d1.squaredNorm();
    // Beyond the centre of curvature the distance has a maximum here; step along the tangent instead.
    double step = gp < -1e-9 ? -g / gp : g / d1.squaredNorm();
    step = std::clamp(step, -max_step, max_step);
    s += step;
    if (std::abs(step) < 1e-11) {
      *s_out = line_->Wrap(s);
      return gp < 0;
    }
  }
  *s_out = line_->Wrap(s);
  return false;
}

MatchResult PathMatcher::Finish(const Eigen::Vector2d& p, double s, bool warm) const {
  MatchResult m;
  m.ref = line_->At(s);
  m.l = (p.y() - m.ref.y) * std::cos(m.ref.theta) - (p.x() - m.ref.x) * std::sin(m.ref.theta);
  m.warm = warm;
  return m;
}

MatchResult PathMatcher::Match(const Eigen::Vector2d& p, double heading, double hint) const {
  double s = 0.0;
  if (std::isfinite(hint) && Project(p, hint, &s) && std::abs(line_->Delta(hint, s)) <= options_.max_jump) {
    MatchResult m = Finish(p, s, true);
    // With a heading the warm start is kept for continuity (the same spot on a later lap, the other level
    // of an overpass are not taken); without one, only the globally nearest point will do.
    const bool nearest = !std::isnan(heading) || !CloserExists(p, std::abs(m.l));
    if (HeadingOk(m.ref.theta, heading) && 1.0 - m.ref.kappa * m.l > 0.0 && nearest) return m;
  }
  return MatchGlobal(p, heading);
}

double PathMatcher::SegmentDistance2(int k, const Eigen::Vector2d& p, double* w) const {
  const auto& pts = line_->sample_points();
  const Eigen::Vector2d& a = pts[static_cast<size_t>(k)];
  const Eigen::Vector2d ab = pts[static_cast<size_t>(k) + 1] - a;
  *w = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - a - *w * ab).squaredNorm();
}

bool PathMatcher::CloserExists(const Eigen::Vector2d& p, double d) const {
  // The grid holds chords, which lie inside the curve by at most the sagitta: nearer by more than that
  // means a genuinely nearer leg, not the same curve sampled at other points (a second lap).
  const double margin = chord_sagitta_ + 1e-6;
  if (!(d > margin) || !p.allFinite()) return false;
  return ChordWithin(p, d - margin);
}

bool PathMatcher::Within(const Eigen::Vector2d& p, double d) const {
  if (!p.allFinite()) return false;
  return ChordWithin(p, d + chord_sagitta_ + 1e-6);  // the curve may bulge past its chords by the sagitta
}

bool PathMatcher::ChordWithin(const Eigen::Vector2d& p, double d) const {
  const double limit2 = d * d;
  const double reach = d + line_->span_length();  // a segment may reach out of its midpoint's cell
  // Clamped as doubles: a point far off the grid must not overflow the cell index.
  const auto cell = [&](double v, double origin, int n) {
    return static_cast<int>(std::clamp(std::floor((v - origin) / cell_), 0.0, static_cast<double>(n - 1)));
  };
  const int ix0 = cell(p.x() - reach, x0_, nx_), ix1 = cell(p.x() + reach, x0_, nx_);
  const int iy0 = cell(p.y() - reach, y0_, ny_), iy1 = cell(p.y() + reach, y0_, ny_);
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const int c = iy * nx_ + ix;
      for (int e = cell_start_[static_cast<size_t>(c)]; e < cell_start_[static_cast<size_t>(c) + 1]; ++e) {
        double w = 0.0;
        if (SegmentDistance2(cell_items_[static_cast<size_t>(e)], p, &w) < limit2) return true;
      }
    }
  }
  return false;
}

MatchResult PathMatcher::MatchNear(const Eigen::Vector2d& p, double s_estimate, double max_move) const {
  double s = s_estimate;
  const bool ok = Project(p, s_estimate, &s) && std::abs(line_->Delta(s_estimate, s)) < max_move;
  return Finish(p, ok ? s : s_estimate, false);
}

MatchResult PathMatcher::MatchGlobal(const Eigen::Vector2d& p, double heading) const {
  const auto& tans = line_->sample_tangents();
  const double inf = std::numeric_limits<double>::infinity();
  double best_gated = inf, best_any = inf;
  double s_gated = 0.0, s_any = 0.0;
  const double h = line_->span_length();
  const Eigen::Vector2d dir = std::isnan(heading) ? Eigen::Vector2d::Zero()
                                                  : Eigen::Vector2d(std::cos(heading), std::sin(heading));

  // Searched from the grid cell nearest the point: for a point outside the grid, the distance to any cell
  // is at least its distance from that cell's point in the box, so the ring bound still holds.
  const int cx = static_cast<int>(std::clamp(std::floor((p.x() - x0_) / cell_), 0.0, static_cast<double>(nx_ - 1)));
  const int cy = static_cast<int>(std::clamp(std::floor((p.y() - y0_) / cell_), 0.0, static_cast<double>(ny_ - 1)));
  const int max_ring = std::max({cx, nx_ - 1 - cx, cy, ny_ - 1 - cy, 0}) + 1;
  const double slack = h;  // a segment may reach out of the cell that holds its midpoint
  // A vehicle heading where the line never does (oncoming, crossing) takes the nearest segment: the search
  // may stop at it instead of visiting the whole grid for a gated one that does not exist.
  const bool ungated = NoneWithinGate(heading);
  for (int ring = 0; ring <= max_ring; ++ring) {
    for (int iy = cy - ring; iy <= cy + ring; ++iy) {
      if (iy < 0 || iy >= ny_) continue;
      const bool edge_row = iy == cy - ring || iy == cy + ring;
      for (int ix = cx - ring; ix <= cx + ring; ix += (edge_row || ring == 0) ? 1 : 2 * ring) {
        if (ix < 0 || ix >= nx_) continue;
        const int c = iy * nx_ + ix;
        for (int e = cell_start_[static_cast<size_t>(c)]; e < cell_start_[static_cast<size_t>(c) + 1]; ++e) {
          const int k = cell_items_[static_cast<size_t>(e)];
          double w = 0.0;
          const double d2 = SegmentDistance2(k, p, &w);
          const double s = (k + w) * h;
          if (d2 < best_any) {
            best_any = d2;
            s_any = s;
          }
          if (d2 < best_gated && (std::isnan(heading) || tans[static_cast<size_t>(k)].dot(dir) >= cos_gate_)) {
            best_gated = d2;
            s_gated = s;
          }
        }
      }
    }
    // Cells beyond this ring are at least ring * cell_ away.
    const double reach = ring * cell_ - slack;
    const double best = ungated ? best_any : best_gated;
    if (best < inf && reach > 0 && best <= reach * reach) break;
  }
  const double s0 = best_gated < inf ? s_gated : s_any;
  double s = s0;
  const bool converged = Project(p, s0, &s);
  // Newton may slide into another leg's basin from a coarse start; keep it local (open ends excepted).
  const bool beyond_end = !line_->closed() && (s < 0.0 || s > line_->length());
  if (!converged || (!beyond_end && std::abs(line_->Delta(s0, s)) > 2.0 * h + 1.0)) s = s0;
  return Finish(p, s, false);
}

}  // namespace ft
