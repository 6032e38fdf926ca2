#include "plugin/tracking/metrics.h"

#include <algorithm>
#include <cmath>

namespace ft {

void MetricsAccumulator::Reset() { *this = MetricsAccumulator(); }

void MetricsAccumulator::Add(double l, double dtheta, double front_l, double steer, double v, double lat_accel,
                             bool off_lane, double dt) {
  abs_l_.push_back(std::abs(l));
  sum_l2_ += l * l;
  sum_h2_ += dtheta * dtheta;
  sum_f2_ += front_l * front_l;
  max_f_ = std::max(max_f_, std::abs(front_l));
  sum_v_ += v;
  off_lane_ += off_lane ? 1 : 0;
  if (have_prev_ && dt > 0) {
    const double rate = (steer - prev_steer_) / dt;
    sum_rate2_ += rate * rate;
    ++rate_n_;
    const double jerk = (lat_accel - prev_lat_) / dt;
    sum_jerk2_ += jerk * jerk;
    ++jerk_n_;
  }
  prev_steer_ = steer;
  prev_lat_ = lat_accel;
  have_prev_ = true;
}

void MetricsAccumulator::AddProgress(double ds, double v_free, double dt) {
  // Backwards (a wrap on a closed line is the caller's to unwrap) is no progress; a standstill on the
  // free-flow profile (the end of an open line) is not a reason to divide by zero.
  if (ds > 0) free_time_ += ds / std::max(v_free, 0.1);
  progress_time_ += dt;
}

void MetricsAccumulator::Finish(Metrics* m) const {
  const double n = static_cast<double>(abs_l_.size());
  m->steps = static_cast<long>(abs_l_.size());
  m->off_lane_steps = off_lane_;
  if (abs_l_.empty()) return;
  m->lateral_rmse_m = std::sqrt(sum_l2_ / n);
  m->heading_rmse_rad = std::sqrt(sum_h2_ / n);
  m->front_lateral_rmse_m = std::sqrt(sum_f2_ / n);
  m->front_lateral_max_m = max_f_;
  m->mean_speed_mps = sum_v_ / n;
  m->speed_ratio = progress_time_ > 0 ? free_time_ / progress_time_ : 0.0;
  m->lateral_max_m = *std::max_element(abs_l_.begin(), abs_l_.end());
  std::vector<double> sorted = abs_l_;
  const size_t k = static_cast<size_t>(std::ceil(0.95 * n)) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
  m->lateral_p95_m = sorted[k];
  m->steer_rate_rms = rate_n_ > 0 ? std::sqrt(sum_rate2_ / static_cast<double>(rate_n_)) : 0.0;
  m->lat_jerk_rms = jerk_n_ > 0 ? std::sqrt(sum_jerk2_ / static_cast<double>(jerk_n_)) : 0.0;
}

MeanCi MeanWithCi95(const std::vector<double>& samples) {
  // t_{0.975} for 1..30 degrees of freedom; beyond, the normal 1.96 is within 2%.
  static constexpr double kT975[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                     2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                     2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  MeanCi out;
  out.n = static_cast<int>(samples.size());
  if (out.n == 0) return {0, NAN, NAN};
  for (double x : samples) out.mean += x / out.n;
  if (out.n < 2) {
    out.ci95 = NAN;
    return out;
  }
  double ss = 0.0;
  for (double x : samples) ss += (x - out.mean) * (x - out.mean);
  const int dof = out.n - 1;
  const double t = dof <= 30 ? kT975[dof - 1] : 1.96;
  out.ci95 = t * std::sqrt(ss / dof) / std::sqrt(static_cast<double>(out.n));
  return out;
}

}  // namespace ft
