#include "plugin/geometry/bspline_fit.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ft {
namespace {

// Uniform cubic B-spline basis on a span, local t in [0, 1], and its derivatives in t.
void Basis(double t, double b[4], double db[4], double ddb[4]) {
  const double t2 = t * t, t3 = t2 * t, s = 1.0 - t;
  b[0] = s * s * s / 6.0;
  b[1] = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
  b[2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
  b[3] = t3 / 6.0;
  if (db != nullptr) {
    db[0] = -0.5 * s * s;
    db[1] = 1.5 * t2 - 2.0 * t;
    db[2] = -1.5 * t2 + t + 0.5;
    db[3] = 0.5 * t2;
  }
  if (ddb != nullptr) {
    ddb[0] = s;
    ddb[1] = 3.0 * t - 2.0;
    ddb[2] = -3.0 * t + 1.0;
    ddb[3] = t;
  }
}

// Span index and local parameter for u; the last span is closed on the right.
void Locate(double u, double du, int spans, bool closed, int* span, double* t) {
  if (closed) {
    const double period = du * spans;
    u = std::fmod(u, period);
    if (u < 0) u += period;
  } else {
    u = std::clamp(u, 0.0, du * spans);
  }
  int j = static_cast<int>(std::floor(u / du));
  j = std::clamp(j, 0, spans - 1);
  *span = j;
  *t = u / du - j;
}

}  // namespace

CubicBSpline2d::CubicBSpline2d(std::vector<Eigen::Vector2d> control, double du, int spans, bool closed)
    : control_(std::move(control)), du_(du), spans_(spans), closed_(closed) {}

void CubicBSpline2d::Eval(double u, Eigen::Vector2d* r, Eigen::Vector2d* d1, Eigen::Vector2d* d2) const {
  int j = 0;
  double t = 0.0;
  Locate(u, du_, spans_, closed_, &j, &t);
  double b[4], db[4], ddb[4];
  Basis(t, b, db, ddb);
  const int n = static_cast<int>(control_.size());
  Eigen::Vector2d p = Eigen::Vector2d::Zero(), v = p, a = p;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& c = control_[static_cast<size_t>(closed_ ? (j + i) % n : j + i)];
    p += b[i] * c;
    v += db[i] * c;
    a += ddb[i] * c;
  }
  if (r != nullptr) *r = p;
  if (d1 != nullptr) *d1 = v / du_;
  if (d2 != nullptr) *d2 = a / (du_ * du_);
}

namespace {

// The data the spline is fitted to: the vertices (on the true curve, weight 1) plus fill points every du/4
// along each chord, weighted lightly: they keep the spline near long chords without pulling it onto the
// chords of a curve.
constexpr double kFillWeight = 0.01;

struct FitData {
  std::vector<Eigen::Vector2d> data;
  std::vector<double> data_u, weight;
  std::vector<char> is_vertex;
  int spans = 0;
  double du = 0.0;
};

FitData SampleData(const std::vector<Eigen::Vector2d>& points, bool closed, double knot_spacing,
                   const std::vector<double>& u_weight, double u_step) {
  FitData f;
  std::vector<double> seg_len;
  const size_t nseg = closed ? points.size() : points.size() - 1;
  double total = 0.0;
  for (size_t i = 0; i < nseg; ++i) {
    seg_len.push_back((points[(i + 1) % points.size()] - points[i]).norm());
    total += seg_len.back();
  }
  const int min_spans = closed ? 6 : 4;
  const int spans = f.spans = std::max(min_spans, static_cast<int>(std::ceil(total / knot_spacing)));
  const double du = f.du = total / spans;
  const double step = du / 4.0;
  std::vector<Eigen::Vector2d>& data = f.data;
  std::vector<double>& data_u = f.data_u;
  std::vector<double>& weight = f.weight;
  std::vector<char>& is_vertex = f.is_vertex;
  const auto weight_at = [&](double u) {
    if (u_weight.empty()) return 1.0;
    const long j = std::lround(u / u_step);
    return u_weight[static_cast<size_t>(std::clamp(j, 0L, static_cast<long>(u_weight.size()) - 1))];
  };
  double u0 = 0.0;
  for (size_t i = 0; i < nseg; ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    const int pieces = std::max(1, static_cast<int>(std::ceil(seg_len[i] / step)));
    for (int k = 0; k < pieces; ++k) {
      const double w = static_cast<double>(k) / pieces;
      data.push_back(a + w * (b - a));
      data_u.push_back(u0 + w * seg_len[i]);
      weight.push_back((k == 0 ? 1.0 : kFillWeight) * weight_at(u0 + w * seg_len[i]));
      is_vertex.push_back(k == 0);
    }
    u0 += seg_len[i];
  }
  if (!closed) {
    data.push_back(points.back());
    data_u.push_back(total);
    weight.push_back(weight_at(total));
    is_vertex.push_back(1);
  }
  return f;
}

// Normal equations pieces: B^T B (banded) and B^T P, and each datum's span and basis values.
struct NormalEquations {
  Eigen::SparseMatrix<double> btb;
  Eigen::MatrixXd btp;
  std::vector<int> rows_span;
  std::vector<std::array<double, 4>> rows_b;
};

NormalEquations BuildNormalEquations(const FitData& f, int n, bool closed) {
  const std::vector<Eigen::Vector2d>& data = f.data;
  const std::vector<double>& data_u = f.data_u;
  const std::vector<double>& weight = f.weight;
  const double du = f.du;
  const int spans = f.spans;
  const auto index = [&](int j) { return closed ? ((j % n) + n) % n : j; };
  NormalEquations ne;
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> btb;
  btb.reserve(data.size() * 16);
  Eigen::MatrixXd& btp = ne.btp;
  btp = Eigen::MatrixXd::Zero(n, 2);
  std::vector<int>& rows_span = ne.rows_span;
  std::vector<std::array<double, 4>>& rows_b = ne.rows_b;
  rows_span.resize(data.size());
  rows_b.resize(data.size());
  for (size_t m = 0; m < data.size(); ++m) {
    int j = 0;
    double t = 0.0;
    Locate(data_u[m], du, spans, closed, &j, &t);
    double b[4];
    Basis(t, b, nullptr, nullptr);
    rows_span[m] = j;
    for (int i = 0; i < 4; ++i) {
      rows_b[m][static_cast<size_t>(i)] = b[i];
      btp.row(index(j + i)) += weight[m] * b[i] * data[m].transpose();
      for (int k = 0; k < 4; ++k) btb.emplace_back(index(j + i), index(j + k), weight[m] * b[i] * b[k]);
    }
  }
  ne.btb.resize(n, n);
  ne.btb.setFromTriplets(btb.begin(), btb.end());
  return ne;
}

// The third-difference penalty D^T D on n control points.
Eigen::SparseMatrix<double> PenaltyMatrix(int n, bool closed) {
  const auto index = [&](int j) { return closed ? ((j % n) + n) % n : j; };
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> dtd;
  const double coeff[4] = {-1.0, 3.0, -3.0, 1.0};
  const int ndiff = closed ? n : n - 3;
  dtd.reserve(static_cast<size_t>(ndiff) * 16);
  for (int r = 0; r < ndiff; ++r) {
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 4; ++k) dtd.emplace_back(index(r + i), index(r + k), coeff[i] * coeff[k]);
    }
  }
  Eigen::SparseMatrix<double> DtD(n, n);
  DtD.setFromTriplets(dtd.begin(), dtd.end());
  return DtD;
}

}  // namespace

SplineFitResult FitSmoothingSpline(const std::vector<Eigen::Vector2d>& points, bool closed, double target,
                                   double knot_spacing, const std::vector<double>& u_weight, double u_step) {
  const FitData f = SampleData(points, closed, knot_spacing, u_weight, u_step);
  const std::vector<Eigen::Vector2d>& data = f.data;
  const std::vector<double>& weight = f.weight;
  const std::vector<char>& is_vertex = f.is_vertex;
  const int spans = f.spans;
  const double du = f.du;
  const int n = closed ? spans : spans + 3;
  const auto index = [&](int j) { return closed ? ((j % n) + n) % n : j; };
  const NormalEquations ne = BuildNormalEquations(f, n, closed);
  const Eigen::SparseMatrix<double>& BtB = ne.btb;
  const Eigen::MatrixXd& btp = ne.btp;
  const std::vector<int>& rows_span = ne.rows_span;
  const std::vector<std::array<double, 4>>& rows_b = ne.rows_b;
  const Eigen::SparseMatrix<double> DtD = PenaltyMatrix(n, closed);

  // Scale the penalty with the data weight per span so the ladder means the same on any line.
  double total_weight = 0.0;  // as if no vertex were eased, so easing one corner leaves the rest alone
  for (size_t m = 0; m < data.size(); ++m) total_weight += is_vertex[m] ? 1.0 : kFillWeight;
  const double rows_per_span = total_weight / spans;
  SplineFitResult best;
  bool have = false;
  // Every rung has the same sparsity pattern, so the fill-reducing ordering is computed once: factorize()
  // then permutes and factors exactly as a fresh solver would, at a fraction of the cost.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.analyzePattern(Eigen::SparseMatrix<double>(BtB + DtD));
  for (double lambda : {1e4, 3e3, 1e3, 3e2, 1e2, 3e1, 1e1, 3.0, 1.0, 0.3, 0.1, 3e-2, 1e-2, 1e-3, 1e-4, 1e-6}) {
    const Eigen::SparseMatrix<double> A = BtB + (lambda * rows_per_span) * DtD;
    solver.factorize(A);
    if (solver.info() != Eigen::Success) continue;
    const Eigen::MatrixXd c = solver.solve(btp);
    double dev = 0.0;
    for (size_t m = 0; m < data.size(); ++m) {
      Eigen::Vector2d r = Eigen::Vector2d::Zero();
      for (int i = 0; i < 4; ++i) r += rows_b[m][static_cast<size_t>(i)] * c.row(index(rows_span[m] + i)).transpose();
      if (is_vertex[m] && weight[m] == 1.0) dev = std::max(dev, (r - data[m]).norm());
    }
    std::vector<Eigen::Vector2d> control(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) control[static_cast<size_t>(i)] = c.row(i).transpose();
    SplineFitResult result{CubicBSpline2d(std::move(control), du, spans, closed), lambda, dev};
    if (dev <= target) return result;
    if (!have || dev < best.max_deviation) {
      best = std::move(result);
      have = true;
    }
  }
  if (!have) throw std::runtime_error("spline fit: no factorisation succeeded");
  return best;  // the closest fit; the caller checks it against its hard bound
}

}  // namespace ft
