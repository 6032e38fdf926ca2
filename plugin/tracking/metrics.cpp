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
  m->lateral_max_m = *std::max_element(abs_l_.begin(), abs_l_.end());
  std::vector<double> sorted = abs_l_;
  const size_t k = static_cast<size_t>(std::ceil(0.95 * n)) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
  m->lateral_p95_m = sorted[k];
  m->steer_rate_rms = rate_n_ > 0 ? std::sqrt(sum_rate2_ / static_cast<double>(rate_n_)) : 0.0;
  m->lat_jerk_rms = jerk_n_ > 0 ? std::sqrt(sum_jerk2_ / static_cast<double>(jerk_n_)) : 0.0;
}

}  // namespace ft
