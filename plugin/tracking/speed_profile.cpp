#include "plugin/tracking/speed_profile.h"

#include <algorithm>
#include <cmath>

namespace ft {

SpeedProfile::SpeedProfile(const ReferenceLine& line, double max_lat_accel, double decel, double step,
                           double max_curvature_rate)
    : length_(line.length()), closed_(line.closed()) {
  const int n = std::max(2, static_cast<int>(std::ceil(line.length() / step)) + 1);
  step_ = line.length() / (n - 1);
  v_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    // The worst curvature over the sample's neighbourhood, so no sharp peak hides between samples.
    double k = 0.0, dk = 0.0;
    for (double d = -0.5; d <= 0.5; d += 0.25) {
      const ReferencePoint r = line.At(i * step_ + d * step_);
      k = std::max(k, std::abs(r.kappa));
      dk = std::max(dk, std::abs(r.dkappa));
    }
    double v = std::sqrt(max_lat_accel / std::max(k, 1e-6));
    if (max_curvature_rate > 0) v = std::min(v, std::max(1.0, max_curvature_rate / std::max(dk, 1e-9)));
    v_[static_cast<size_t>(i)] = v;
  }
  // Backward pass for braking; twice round on a loop so the seam sees what lies beyond it.
  const int passes = closed_ ? 2 : 1;
  for (int p = 0; p < passes; ++p) {
    for (int i = n - 2; i >= 0; --i) {
      const double ahead = v_[static_cast<size_t>(i) + 1];
      v_[static_cast<size_t>(i)] = std::min(v_[static_cast<size_t>(i)], std::sqrt(ahead * ahead + 2.0 * decel * step_));
    }
    if (closed_) v_[static_cast<size_t>(n) - 1] = std::min(v_[static_cast<size_t>(n) - 1], v_[0]);
  }
}

double SpeedProfile::At(double s) const {
  if (v_.empty()) return 1e9;
  if (closed_) {
    s = std::fmod(s, length_);
    if (s < 0) s += length_;
  }
  const double x = std::clamp(s / step_, 0.0, static_cast<double>(v_.size() - 1));
  const size_t i = std::min(static_cast<size_t>(x), v_.size() - 2);
  const double w = x - static_cast<double>(i);
  return v_[i] + w * (v_[i + 1] - v_[i]);
}

}  // namespace ft
