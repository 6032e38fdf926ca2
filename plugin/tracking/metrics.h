#pragma once
// Tracking metrics as named by the interface (metrics JSON). Lateral error is the rear axle's, by projection
// onto the reference line.

#include <string>
#include <vector>

namespace ft {

struct Metrics {
  std::string scenario, controller;
  std::string plant;  ///< "kinematic" or "dynamic" (SUMO runs)
  unsigned long long seed = 0;
  long steps = 0;
  double sim_time_s = 0.0;
  bool completed = false;
  long collisions = 0;
  long off_lane_steps = 0;
  double lateral_rmse_m = 0.0, lateral_p95_m = 0.0, lateral_max_m = 0.0;
  double heading_rmse_rad = 0.0;
  double steer_rate_rms = 0.0;  ///< rad/s
  double lat_jerk_rms = 0.0;    ///< m/s^3
  double mean_speed_mps = 0.0;
  /// The free-flow time for the distance driven over the time taken: the mean speed as a share of what the
  /// desired speed, capped by the reference's curvature (the speed profile), allows on that stretch.
  double speed_ratio = 0.0;
  double wall_time_s = 0.0;
  double sumo_step_us = 0.0;     ///< mean wall time of one SUMO step (0 offline)
  double control_step_us = 0.0;  ///< mean wall time of observe + act + move
  double front_lateral_rmse_m = 0.0, front_lateral_max_m = 0.0;
  double min_ttc_s = 1e300;  ///< smallest time to collision with the leader; 1e300 = never closing on one
  // Co-simulation health (SUMO runs only).
  double insertion_wait_s = 0.0;   ///< s the ego waited for SUMO to find room at its departure position
  double ego_wait_s = 0.0;         ///< s the ego stood (below 0.1 m/s) after its insertion: lights, right of way, jams
  // Of ego_wait_s, what held it: a red or yellow light, a junction foe it yields to, a car ahead (a queue,
  // or no room beyond a junction). The rest had nothing ahead (setting off, the route's start).
  double ego_wait_signal_s = 0.0, ego_wait_right_of_way_s = 0.0, ego_wait_traffic_s = 0.0;
  long insertion_collisions = 0;   ///< collisions in the first step after insertion (not the controller's)
  long ego_jumps = 0;              ///< steps where SUMO's lane position of the ego disagreed with our s by > 1 m
  double sumo_s_max_error_m = 0.0; ///< m, the largest such disagreement
  long lane_placements = 0;        ///< steps the ego was put on its lane after SUMO's step (moveTo; SUMO >= 1.17)
  long xy_placements = 0;          ///< steps it was handed over by moveToXY
  long lane_drives = 0;            ///< steps SUMO drove it by lane to the model's pose (SUMO >= 1.17)
  long reference_repairs = 0;      ///< spots where the lanes' geometry was repaired to build the reference
  double reference_max_ease_m = 0.0;  ///< m, the farthest the reference passes from a lane point it eased
  // The safety shield (policy/safety/shield.h), when on.
  bool shield = false;
  long shield_interventions = 0;   ///< times it took control (lane) or capped the acceleration (leader)
  double shield_time_share = 0.0;  ///< share of the steps whose command it changed
};

/// The mean of samples and the half-width of its 95% confidence interval (Student's t, n - 1 degrees of
/// freedom); the half-width is NaN below two samples, the mean NaN without any.
struct MeanCi {
  int n = 0;
  double mean = 0.0, ci95 = 0.0;
};
MeanCi MeanWithCi95(const std::vector<double>& samples);

class MetricsAccumulator {
 public:
  void Reset();
  /// One control step's sample. `dt` s since the previous sample.
  void Add(double l, double dtheta, double front_l, double steer, double v, double lat_accel, bool off_lane,
           double dt);
  /// One step's progress: `ds` m along the reference in `dt` s, where the free-flow speed is `v_free` m/s.
  void AddProgress(double ds, double v_free, double dt);
  /// Fills the tracking fields of `m` (the caller sets the run's identity, outcome and timings).
  void Finish(Metrics* m) const;
  long steps() const { return static_cast<long>(abs_l_.size()); }

 private:
  std::vector<double> abs_l_;
  double sum_l2_ = 0, sum_h2_ = 0, sum_f2_ = 0, max_f_ = 0, sum_rate2_ = 0, sum_jerk2_ = 0, sum_v_ = 0;
  long rate_n_ = 0, jerk_n_ = 0, off_lane_ = 0;
  double free_time_ = 0, progress_time_ = 0;
  double prev_steer_ = 0, prev_lat_ = 0;
  bool have_prev_ = false;
};

}  // namespace ft
