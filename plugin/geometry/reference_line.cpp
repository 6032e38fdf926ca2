#include "plugin/geometry/reference_line.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/errors.h"
#include "common/format.h"
#include "common/math.h"
#include "plugin/geometry/bspline_fit.h"
#include "plugin/geometry/corner_rounding.h"

namespace ft {
namespace {

// 5-point Gauss-Legendre on [0, 1].
constexpr double kGlX[5] = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                            0.95308992296933200};
constexpr double kGlW[5] = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444, 0.23931433524968324,
                            0.11846344252809454};

double SpeedAt(const CubicBSpline2d& spline, double u) {
  Eigen::Vector2d d1;
  spline.Eval(u, nullptr, &d1, nullptr);
  return d1.norm();
}

// Signed curvature of a parametric curve from its first two derivatives.
double Curvature(const Eigen::Vector2d& d1, const Eigen::Vector2d& d2) {
  const double speed = d1.norm();
  return (d1.x() * d2.y() - d1.y() * d2.x()) / (speed * speed * speed);
}

double ArcLength(const CubicBSpline2d& spline, double u0, double u1) {
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += kGlW[i] * SpeedAt(spline, u0 + kGlX[i] * (u1 - u0));
  return sum * (u1 - u0);
}

constexpr double kMaxVertexTurn = 3.0 * kPi / 4.0;
// Easing aims at max_curvature; a corner it brings within 10% of that is accepted (the aim has a margin
// over what the car can steer).
constexpr double kCurvatureSlack = 1.1;

// The input as the fit takes it: finite, near-duplicates merged, a closing duplicate dropped, no reversal.
struct Vertices {
  std::vector<Eigen::Vector2d> pts;
  std::vector<size_t> input_index;  // of each kept point
  bool closed = false;
  double length = 0.0;  // of the polyline, closing segment included
};

Vertices PrepareVertices(const std::vector<Eigen::Vector2d>& input, const ReferenceLine::Options& options) {
  Vertices v;
  std::vector<Eigen::Vector2d>& pts = v.pts;
  std::vector<size_t>& input_index = v.input_index;
  for (size_t i = 0; i < input.size(); ++i) {
    if (!input[i].allFinite()) {
      throw InputError("reference line: point " + std::to_string(i) + " is not finite (" + Num(input[i].x()) +
                       ", " + Num(input[i].y()) + ")");
    }
    if (pts.empty() || (input[i] - pts.back()).norm() > options.merge_distance) {
      pts.push_back(input[i]);
      input_index.push_back(i);
    }
  }
  bool closed = options.closure == ReferenceLine::Closure::kClosed;
  if (pts.size() >= 3 && (pts.back() - pts.front()).norm() <= options.merge_distance) {
    pts.pop_back();  // the closing point duplicates the first
    input_index.pop_back();
    closed = options.closure != ReferenceLine::Closure::kOpen;
  }
  if (pts.size() < 2 || (closed && pts.size() < 3)) {
    throw InputError("reference line: expected at least " + std::string(closed ? "3" : "2") +
                     " distinct points, got " + std::to_string(pts.size()) + " (of " +
                     std::to_string(input.size()) + " given)");
  }
  // A lane never reverses at one vertex; such input is a digitising error, not a curve to smooth.
  const size_t nv = pts.size();
  for (size_t i = closed ? 0 : 1; i < (closed ? nv : nv - 1); ++i) {
    const Eigen::Vector2d in = pts[i] - pts[(i + nv - 1) % nv], out = pts[(i + 1) % nv] - pts[i];
    if (in.dot(out) < std::cos(kMaxVertexTurn) * in.norm() * out.norm()) {
      throw ReferenceLineError("reference line: the polyline turns back on itself at point " + std::to_string(i) +
                                   " (" + Num(pts[i].x()) + ", " + Num(pts[i].y()) +
                                   "): more than 135 degrees at one vertex", pts[i]);
    }
  }
  double poly_length = 0.0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) poly_length += (pts[i + 1] - pts[i]).norm();
  if (closed) poly_length += (pts.front() - pts.back()).norm();
  if (poly_length < 0.01) {
    throw InputError("reference line: expected a polyline at least 1 cm long, got " + Num(poly_length) + " m");
  }

  v.closed = closed;
  v.length = poly_length;
  return v;
}

// The vertices replaced by the rounded line's samples, each remembering the input vertex it came from.
Vertices RoundVertices(const Vertices& v, const ReferenceLine::Options& options) {
  std::vector<double> corridor;
  for (const size_t i : v.input_index) corridor.push_back(options.corridor.at(i));
  const RoundedPolyline rounded = RoundCorners(v.pts, v.closed, corridor, options.corridor_max_sigma);
  Vertices out;
  out.closed = v.closed;
  for (size_t k = 0; k < rounded.points.size(); ++k) {
    if (!out.pts.empty() && (rounded.points[k] - out.pts.back()).norm() <= options.merge_distance) continue;
    out.pts.push_back(rounded.points[k]);
    out.input_index.push_back(v.input_index[rounded.vertex[k]]);
  }
  for (size_t i = 0; i + 1 < out.pts.size(); ++i) out.length += (out.pts[i + 1] - out.pts[i]).norm();
  if (out.closed) out.length += (out.pts.front() - out.pts.back()).norm();
  return out;
}

// Easing: the data's weight per kStep of chord length u (the spline's parameter), lowered around corners.
constexpr double kStep = 0.25;

// Eases the corners `fit` bends more sharply than options.max_curvature: lightens the data near each such
// spot (`u_weight`) and refits. Each round lightens a growing window (m of chord length) round every sharp
// spot: a tight corner needs room on both sides to become a wider one.
void EaseCorners(const Vertices& v, const ReferenceLine::Options& options, double target, double knot,
                 std::vector<double>* weights, SplineFitResult* result) {
  const std::vector<Eigen::Vector2d>& pts = v.pts;
  const bool closed = v.closed;
  std::vector<double>& u_weight = *weights;
  SplineFitResult& fit = *result;
  constexpr int kRounds = 24;
  u_weight.assign(static_cast<size_t>(std::ceil(v.length / kStep)) + 2, 1.0);
  double worst = 0.0, worst_u = 0.0;
  for (int round = 0; round <= kRounds; ++round) {
    const CubicBSpline2d& sp = fit.spline;
    std::vector<char> lighten(u_weight.size(), 0);
    bool any = false;
    worst = 0.0;
    const double window = std::min(20.0, 2.0 + 1.0 * round);  // m each side of a sharp spot
    const int samples = 4 * sp.spans();
    for (int k = 0; k <= samples; ++k) {
      const double u = sp.u_max() * k / samples;
      Eigen::Vector2d d1, d2;
      sp.Eval(u, nullptr, &d1, &d2);
      const double kappa = std::abs(Curvature(d1, d2));
      if (kappa > worst) {
        worst = kappa;
        worst_u = u;
      }
      if (kappa <= options.max_curvature) continue;
      any = true;
      const long lo = std::max(0L, std::lround((u - window) / kStep));
      const long hi = std::min(static_cast<long>(u_weight.size()) - 1, std::lround((u + window) / kStep));
      for (long j = lo; j <= hi; ++j) lighten[static_cast<size_t>(j)] = 1;
    }
    if (!any || round == kRounds) break;
    for (size_t j = 0; j < u_weight.size(); ++j) {
      if (lighten[j]) u_weight[j] = std::max(1e-10, u_weight[j] * 0.2);
    }
    fit = FitSmoothingSpline(pts, closed, target, knot, u_weight, kStep);
  }
  if (worst > options.max_curvature * kCurvatureSlack) {
    Eigen::Vector2d at;
    fit.spline.Eval(worst_u, &at, nullptr, nullptr);
    throw ReferenceLineError("reference line: a corner near (" + Num(at.x()) + ", " + Num(at.y()) +
                                 ") stays sharper than radius " + Num(1.0 / options.max_curvature) + " m (radius " +
                                 Num(1.0 / worst) + " m) after easing", at);
  }
}

// The eased vertices, each with how far the line now passes from it (Newton on the spline from its chord
// u). @throws ReferenceLineError when one leaves its lane by more than the options allow.
std::vector<ReferenceLine::EasedVertex> MeasureEased(const Vertices& v, const CubicBSpline2d& spline,
                                                     const std::vector<double>& u_weight,
                                                     const ReferenceLine::Options& options, double target) {
  const std::vector<Eigen::Vector2d>& pts = v.pts;
  const std::vector<size_t>& input_index = v.input_index;
  std::vector<ReferenceLine::EasedVertex> eased;
  std::vector<double> vertex_u(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) vertex_u[i] = vertex_u[i - 1] + (pts[i] - pts[i - 1]).norm();
  const auto vertex_weight = [&](size_t i) { return u_weight[static_cast<size_t>(std::lround(vertex_u[i] / kStep))]; };
  for (size_t i = 0; i < pts.size(); ++i) {
    if (vertex_weight(i) == 1.0) continue;
    double u = std::clamp(vertex_u[i], 0.0, spline.u_max());
    for (int it = 0; it < 30; ++it) {
      Eigen::Vector2d r, d1, d2;
      spline.Eval(u, &r, &d1, &d2);
      const Eigen::Vector2d e = pts[i] - r;
      const double den = d1.squaredNorm() - e.dot(d2);
      const double step = den > 1e-9 ? e.dot(d1) / den : e.dot(d1) / d1.squaredNorm();
      u = std::clamp(u + std::clamp(step, -2.0, 2.0), 0.0, spline.u_max());
      if (std::abs(step) < 1e-9) break;
    }
    Eigen::Vector2d r;
    spline.Eval(u, &r, nullptr, nullptr);
    const double dev = (pts[i] - r).norm();
    if (dev > target) {
      // Rounded lines have many samples per input vertex: one entry each, the farthest.
      if (!eased.empty() && eased.back().index == input_index[i]) {
        eased.back().deviation = std::max(eased.back().deviation, dev);
      } else {
        eased.push_back(ReferenceLine::EasedVertex{input_index[i], dev});
      }
    }
    const double allowed = options.ease_tolerances.empty() ? options.ease_tolerance
                                                           : options.ease_tolerances.at(input_index[i]);
    if (dev > allowed) {
      throw ReferenceLineError("reference line: easing the corner at point " + std::to_string(input_index[i]) +
                                   " (" + Num(pts[i].x()) + ", " + Num(pts[i].y()) + ") to radius " +
                                   Num(1.0 / options.max_curvature) + " m leaves the lane by " + Num(dev) +
                                   " m (at most " + Num(allowed) + " m allowed)", pts[i]);
    }
  }
  return eased;
}

// Samples at s_k = k h (h = length / n): position, unit tangent and second derivative kappa * normal.
struct Samples {
  std::vector<Eigen::Vector2d> pos, tan, acc;
};

Samples ResampleByArcLength(const CubicBSpline2d& spline, const std::vector<double>& knot_s, int n, double h, bool closed) {
  const int nspans = spline.spans();
  Samples out;
  std::vector<Eigen::Vector2d>& pos = out.pos;
  std::vector<Eigen::Vector2d>& tan = out.tan;
  std::vector<Eigen::Vector2d>& acc = out.acc;
  pos.resize(static_cast<size_t>(n) + 1);
  tan.resize(pos.size());
  acc.resize(pos.size());
  int j = 0;
  for (int k = 0; k <= n; ++k) {
    const double s_target = k * h;
    while (j + 1 < nspans && knot_s[static_cast<size_t>(j) + 1] < s_target) ++j;
    // Newton on the arc length from the knot: F(u) = knot_s[j] + L(u_j, u) - s_target.
    const double uj = j * spline.du();
    double u = uj + spline.du() * std::clamp((s_target - knot_s[static_cast<size_t>(j)]) /
                                                 (knot_s[static_cast<size_t>(j) + 1] - knot_s[static_cast<size_t>(j)]),
                                             0.0, 1.0);
    for (int it = 0; it < 20; ++it) {
      const double f = knot_s[static_cast<size_t>(j)] + ArcLength(spline, uj, u) - s_target;
      const double step = f / SpeedAt(spline, u);
      u -= step;
      if (std::abs(step) < 1e-13) break;
    }
    if (k == n) u = closed ? spline.u_max() : std::min(u, spline.u_max());
    Eigen::Vector2d r, d1, d2;
    spline.Eval(u, &r, &d1, &d2);
    const Eigen::Vector2d t = d1.normalized();
    const double kappa = Curvature(d1, d2);
    pos[static_cast<size_t>(k)] = r;
    tan[static_cast<size_t>(k)] = t;
    acc[static_cast<size_t>(k)] = kappa * Eigen::Vector2d(-t.y(), t.x());
  }
  if (closed) {  // the spline is periodic; make the wrap exact
    pos[static_cast<size_t>(n)] = pos[0];
    tan[static_cast<size_t>(n)] = tan[0];
    acc[static_cast<size_t>(n)] = acc[0];
  }

  return out;
}

// Per span: the quintic Hermite matching position, tangent and curvature at both ends, in powers of d.
std::vector<std::array<Eigen::Vector2d, 6>> HermiteSpans(const Samples& samples, int n, double h) {
  const std::vector<Eigen::Vector2d>& pos = samples.pos;
  const std::vector<Eigen::Vector2d>& tan = samples.tan;
  const std::vector<Eigen::Vector2d>& acc = samples.acc;
  const double h2 = h * h;
  std::vector<std::array<Eigen::Vector2d, 6>> coef(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d& p0 = pos[static_cast<size_t>(k)];
    const Eigen::Vector2d& p1 = pos[static_cast<size_t>(k) + 1];
    const Eigen::Vector2d v0 = h * tan[static_cast<size_t>(k)], v1 = h * tan[static_cast<size_t>(k) + 1];
    const Eigen::Vector2d a0 = h2 * acc[static_cast<size_t>(k)], a1 = h2 * acc[static_cast<size_t>(k) + 1];
    // Quintic Hermite in sigma = d / h, then scaled to powers of d.
    const std::array<Eigen::Vector2d, 6> c = {
        p0,
        v0,
        0.5 * a0,
        -10.0 * p0 - 6.0 * v0 - 1.5 * a0 + 0.5 * a1 - 4.0 * v1 + 10.0 * p1,
        15.0 * p0 + 8.0 * v0 + 1.5 * a0 - a1 + 7.0 * v1 - 15.0 * p1,
        -6.0 * p0 - 3.0 * v0 - 0.5 * a0 + 0.5 * a1 - 3.0 * v1 + 6.0 * p1};
    double scale = 1.0;
    for (size_t i = 0; i < 6; ++i) {
      coef[static_cast<size_t>(k)][i] = c[i] / scale;
      scale *= h;
    }
  }
  return coef;
}

}  // namespace


ReferenceLine ReferenceLine::FromPolyline(const std::vector<Eigen::Vector2d>& input, const Options& options) {
  if (!(options.tolerance > 0) || !(options.fit_target > 0) || !(options.knot_spacing > 0) || !(options.span > 0) ||
      !(options.merge_distance >= 0)) {
    throw InputError("reference line: options must be positive (tolerance, knot_spacing, span)");
  }
  if (!options.corridor.empty() && options.corridor.size() != input.size()) {
    throw InputError("reference line: expected one corridor width per point (" + std::to_string(input.size()) +
                     "), got " + std::to_string(options.corridor.size()));
  }
  const Vertices v = options.corridor.empty() ? PrepareVertices(input, options)
                                              : RoundVertices(PrepareVertices(input, options), options);
  const bool closed = v.closed;
  const double knot = std::min(options.knot_spacing, v.length / (closed ? 6.0 : 4.0));
  const double target = std::min(options.fit_target, options.tolerance);
  SplineFitResult fit = FitSmoothingSpline(v.pts, closed, target, knot);
  std::vector<double> u_weight;
  if (options.max_curvature > 0) EaseCorners(v, options, target, knot, &u_weight, &fit);
  const CubicBSpline2d& spline = fit.spline;
  std::vector<EasedVertex> eased;
  if (!u_weight.empty()) eased = MeasureEased(v, spline, u_weight, options, target);
  if (fit.max_deviation > options.tolerance) {
    throw InputError("reference line: the polyline cannot be smoothed within " + Num(options.tolerance) +
                     " m (best fit deviates " + Num(fit.max_deviation) + " m); it has too sharp a corner");
  }

  // Cumulative arc length at the knots.
  const int nspans = spline.spans();
  std::vector<double> knot_s(static_cast<size_t>(nspans) + 1, 0.0);
  for (int j = 0; j < nspans; ++j) {
    knot_s[static_cast<size_t>(j) + 1] = knot_s[static_cast<size_t>(j)] +
                                         ArcLength(spline, j * spline.du(), (j + 1) * spline.du());
  }
  ReferenceLine line;
  line.closed_ = closed;
  line.length_ = knot_s.back();
  line.eased_ = std::move(eased);
  const int n = std::max(1, static_cast<int>(std::ceil(line.length_ / options.span)));
  line.h_ = line.length_ / n;

  Samples samples = ResampleByArcLength(spline, knot_s, n, line.h_, closed);
  line.coef_ = HermiteSpans(samples, n, line.h_);
  line.sample_xy_ = std::move(samples.pos);
  line.sample_t_ = std::move(samples.tan);
  return line;
}

double ReferenceLine::Wrap(double s) const {
  if (!closed_) return s;
  double w = std::fmod(s, length_);
  if (w < 0) w += length_;
  return w >= length_ ? 0.0 : w;
}

double ReferenceLine::Delta(double a, double b) const {
  double d = b - a;
  if (closed_) {
    d = std::fmod(d, length_);
    if (d > 0.5 * length_) d -= length_;
    if (d < -0.5 * length_) d += length_;
  }
  return d;
}

void ReferenceLine::Eval(double s, Eigen::Vector2d* r, Eigen::Vector2d* d1, Eigen::Vector2d* d2,
                         Eigen::Vector2d* d3) const {
  const int n = static_cast<int>(coef_.size());
  double extra = 0.0;  // distance beyond an open end, driven straight
  if (closed_) {
    s = Wrap(s);
  } else if (s < 0.0) {
    extra = s;
    s = 0.0;
  } else if (s > length_) {
    extra = s - length_;
    s = length_;
  }
  int k = static_cast<int>(s / h_);
  k = std::clamp(k, 0, n - 1);
  const double d = s - k * h_;
  const Coeffs& c = coef_[static_cast<size_t>(k)];
  const Eigen::Vector2d p = ((((c[5] * d + c[4]) * d + c[3]) * d + c[2]) * d + c[1]) * d + c[0];
  const Eigen::Vector2d v = (((5.0 * c[5] * d + 4.0 * c[4]) * d + 3.0 * c[3]) * d + 2.0 * c[2]) * d + c[1];
  if (extra != 0.0) {
    const Eigen::Vector2d t = v.normalized();
    if (r != nullptr) *r = p + extra * t;
    if (d1 != nullptr) *d1 = t;
    if (d2 != nullptr) d2->setZero();
    if (d3 != nullptr) d3->setZero();
    return;
  }
  if (r != nullptr) *r = p;
  if (d1 != nullptr) *d1 = v;
  if (d2 != nullptr) *d2 = ((20.0 * c[5] * d + 12.0 * c[4]) * d + 6.0 * c[3]) * d + 2.0 * c[2];
  if (d3 != nullptr) *d3 = (60.0 * c[5] * d + 24.0 * c[4]) * d + 6.0 * c[3];
}

ReferencePoint ReferenceLine::At(double s) const {
  Eigen::Vector2d r, d1, d2, d3;
  Eval(s, &r, &d1, &d2, &d3);
  const double speed2 = d1.squaredNorm();
  const double speed = std::sqrt(speed2);
  const double cross = d1.x() * d2.y() - d1.y() * d2.x();
  const double cross_dot = d1.x() * d3.y() - d1.y() * d3.x();
  const double dot = d1.dot(d2);
  ReferencePoint p;
  p.s = closed_ ? Wrap(s) : s;
  p.x = r.x();
  p.y = r.y();
  p.theta = std::atan2(d1.y(), d1.x());
  p.kappa = cross / (speed2 * speed);
  // d/ds of cross / |r'|^3, divided by |r'| to turn the parameter derivative into an arc-length one.
  p.dkappa = (cross_dot * speed2 - 3.0 * cross * dot) / (speed2 * speed2 * speed2);
  return p;
}

}  // namespace ft
