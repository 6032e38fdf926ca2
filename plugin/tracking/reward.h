#pragma once
// The learning reward, in the spirit of the paper's Eq. 6 (drive l, l_dot, l_ddot to zero) but on
// magnitudes, so errors of opposite sign cannot cancel, plus progress, comfort and safety terms:
//   r = - w_l |l| - w_l_dot |l_dot| - w_l_ddot |l_ddot| - w_heading |dtheta|
//       + w_progress (ds / (v_ref dt))          (1 per step at the desired speed)
//       - w_steer_rate |steer rate| - w_jerk |lateral jerk|
//       - w_collision [collision] - w_off_road [off road]
// Every weight comes from the configuration (the `reward` map of a training config).

namespace ft {

struct RewardWeights {
  double l = 1.0;           ///< per m
  double l_dot = 0.2;       ///< per m/s
  double l_ddot = 0.05;     ///< per m/s^2
  double heading = 0.5;     ///< per rad
  double progress = 0.5;    ///< per step at the desired speed
  double steer_rate = 0.1;  ///< per rad/s
  double jerk = 0.005;      ///< per m/s^3
  double collision = 50.0;
  double off_road = 50.0;
};

struct RewardInputs {
  double l = 0, l_dot = 0, l_ddot = 0, dtheta = 0;
  double ds = 0, v_ref = 0, dt = 0.1;
  double steer_rate = 0, lat_jerk = 0;
  bool collision = false, off_road = false;
};

double Reward(const RewardWeights& w, const RewardInputs& in);

}  // namespace ft
