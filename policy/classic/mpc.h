#pragma once
// Linear MPC in Frenet coordinates. From the pose predicted over the actuator's delay (the commands already
// in flight are known), it optimises the next N steering commands on a linear error model with the
// steering lag as a state: `mpc` on the kinematic model of linear_model.h, linearised per step about the
// previewed curvature's feed-forward; `mpc_dynamic` on the dynamic-bicycle model of dynamic_model.h (the
// car's tyres, mass and inertia, ControllerConfig::car), in deviations about each step's steady turn. Cost: sum of q_l l^2 + q_heading dtheta^2 + q_steer delta~^2 over the horizon, plus
// r_rate (u_k - u_{k-1})^2 and r_ff (u_k - delta_ff,k)^2. Box limits |u_k| <= max_steer and
// |u_k - u_{k-1}| <= max_steer_rate dt. The QP (N variables, 2N constraints) is solved by ADMM (qp_admm.h),
// warm-started from the previous solution shifted by one step.

#include <Eigen/Core>

#include "policy/classic/classic_controller.h"

namespace ft {

// Defaults from `frenettrack bench track --tune`; the start was horizon 1.5 s, q_l 10, q_heading 5,
// q_steer 0.01, r_rate 50, r_ff 0.1.
struct MpcGains {
  double horizon = 1.071;    ///< s
  double q_l = 10.0;         ///< 1/m^2
  double q_heading = 653.1;  ///< 1/rad^2
  double q_steer = 0.01;     ///< 1/rad^2
  double r_rate = 0.01221;   ///< 1/rad^2 per step
  double r_ff = 0.025;       ///< 1/rad^2
  bool model_actuator = true;  ///< false: plan as if the actuator were ideal (the textbook MPC)
};

class Mpc final : public ClassicController {
 public:
  Mpc(const ControllerConfig& config, const MpcGains& gains = MpcGains(), ErrorModel model = ErrorModel::kKinematic);
  std::string name() const override { return model_ == ErrorModel::kDynamic ? "mpc_dynamic" : "mpc"; }
  std::vector<GainRef> Gains() override {
    return {{"horizon", &gains_.horizon}, {"q_l", &gains_.q_l}, {"q_heading", &gains_.q_heading},
            {"q_steer", &gains_.q_steer}, {"r_rate", &gains_.r_rate}, {"r_ff", &gains_.r_ff}};
  }
  void Reset() override;

 protected:
  double Steer(const TrackingState& state) override;

 private:
  MpcGains gains_;
  ErrorModel model_;
  Eigen::VectorXd warm_;
};

}  // namespace ft
