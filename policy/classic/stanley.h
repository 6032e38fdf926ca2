#pragma once
// Stanley (Hoffmann et al. 2007), front-axle law with its soft and damping terms:
//   delta = -dtheta_f - atan(k l_f / (k_soft + v)) + k_yaw (v kappa - r) (+ steering damping)
// where l_f, dtheta_f are the errors at the front axle (on an arc, -dtheta_f alone is the steering needed). As for the others, the errors are those of the pose
// predicted over the actuator's delay (plus lag_preview times its lag).

#include "policy/classic/classic_controller.h"

namespace ft {

// Defaults from `frenettrack bench track --tune`; the start was k 2, k_soft 1, k_yaw 0.05, k_steer 0.2, 1.
struct StanleyGains {
  double k = 8.52;             ///< 1/s, cross-track gain
  double k_soft = 0.0156;      ///< m/s, keeps the gain finite at low speed
  double k_yaw = 0.00128;      ///< s, yaw-rate damping
  double k_steer = 0.00555;    ///< steering damping: blend towards the previous command
  double lag_preview = 0.821;  ///< prediction horizon = delay + lag_preview * lag
};

class Stanley final : public ClassicController {
 public:
  Stanley(const ControllerConfig& config, const StanleyGains& gains = StanleyGains())
      : ClassicController(config), gains_(gains) {}
  std::string name() const override { return "stanley"; }
  bool front_axle_law() const override { return true; }
  std::vector<GainRef> Gains() override {
    return {{"k", &gains_.k}, {"k_soft", &gains_.k_soft}, {"k_yaw", &gains_.k_yaw}, {"k_steer", &gains_.k_steer},
            {"lag_preview", &gains_.lag_preview}};
  }

 protected:
  double Steer(const TrackingState& state) override;

 private:
  StanleyGains gains_;
};

}  // namespace ft
