#pragma once
// Pure pursuit with a speed-scaled lookahead Ld = k_lookahead v + min_lookahead, steering towards the
// reference point at distance Ld from the rear axle: delta = atan(2 L sin(alpha) / Ld). The pose is first
// predicted over the actuator's delay plus `lag_preview` times its lag, using the commands already sent,
// so the command suits the pose at which it takes effect.

#include "policy/classic/classic_controller.h"

namespace ft {

// Defaults from `frenettrack bench track --tune` (see docs/design.md); the textbook start was 0.8 s, 1 m, 1.
struct PurePursuitGains {
  double k_lookahead = 0.2;      ///< s
  double min_lookahead = 0.621;  ///< m
  double lag_preview = 1.0;      ///< prediction horizon = delay + lag_preview * lag
};

class PurePursuit final : public ClassicController {
 public:
  PurePursuit(const ControllerConfig& config, const PurePursuitGains& gains = PurePursuitGains())
      : ClassicController(config), gains_(gains) {}
  std::string name() const override { return "pure_pursuit"; }
  std::vector<GainRef> Gains() override {
    return {{"k_lookahead", &gains_.k_lookahead}, {"min_lookahead", &gains_.min_lookahead},
            {"lag_preview", &gains_.lag_preview}};
  }

 protected:
  double Steer(const TrackingState& state) override;

 private:
  PurePursuitGains gains_;
};

}  // namespace ft
