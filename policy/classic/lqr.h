#pragma once
// LQR lateral control with curvature feed-forward, scheduled on speed (cached per 0.25 m/s), applied to the
// errors of the pose predicted over the actuator's delay: u = u_ff - K x~.
// `lqr`: the kinematic error model of linear_model.h (with the steering lag as a state when lag > 0),
// u_ff = atan(L kappa). `lqr_dynamic`: the dynamic-bicycle model of dynamic_model.h with the car's tyres,
// mass and inertia (ControllerConfig::car), u_ff the model's steady turn (understeer included), and the
// pose predicted on that model.

#include <map>

#include <Eigen/Core>

#include "policy/classic/classic_controller.h"

namespace ft {

// Defaults from `frenettrack bench track --tune`; the start was q_l 1, q_heading 1, q_steer 0.01, r 1.
struct LqrGains {
  double q_l = 0.2875;      ///< 1/m^2
  double q_heading = 18.4;  ///< 1/rad^2
  double q_steer = 0.01;    ///< 1/rad^2 (steering-state deviation, lag model only)
  double r = 1.0;           ///< 1/rad^2, on the command deviation
};

class Lqr final : public ClassicController {
 public:
  Lqr(const ControllerConfig& config, const LqrGains& gains = LqrGains(), ErrorModel model = ErrorModel::kKinematic);
  std::string name() const override { return model_ == ErrorModel::kDynamic ? "lqr_dynamic" : "lqr"; }
  std::vector<GainRef> Gains() override {
    cache_.clear();  // gains may change through the returned pointers
    return {{"q_l", &gains_.q_l}, {"q_heading", &gains_.q_heading}, {"q_steer", &gains_.q_steer}, {"r", &gains_.r}};
  }

 protected:
  double Steer(const TrackingState& state) override;

 private:
  const Eigen::RowVectorXd& Gain(double v, double dt);

  LqrGains gains_;
  ErrorModel model_;
  std::map<long, Eigen::RowVectorXd> cache_;
};

}  // namespace ft
