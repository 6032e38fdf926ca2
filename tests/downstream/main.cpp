// A user's controller on FrenetTrack's installed package: curvature feed-forward plus a proportional
// correction of the lateral and heading errors, registered by name beside the built-in controllers.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "plugin/app/cli.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/scenario.h"
#include "plugin/sumo/session.h"
#include "policy/control/longitudinal.h"
#include "policy/controller_registry.h"

namespace {

class Weave final : public ft::Controller {
 public:
  explicit Weave(const ft::VehicleParams& vehicle) : vehicle_(vehicle) {}
  std::string name() const override { return "weave"; }
  ft::ControlAction Act(const ft::TrackingState& s) override {
    ft::ControlAction c;
    // Gains of a 10 m look-ahead (2 L / Ld^2, 2 L / Ld): damped at 15 m/s behind the 0.3 s actuator.
    const double steer = std::atan(vehicle_.wheelbase * s.kappa_r) - 0.06 * s.l - 0.6 * s.dtheta;
    c.steer = std::fmax(-vehicle_.max_steer, std::fmin(vehicle_.max_steer, steer));
    c.accel = ft::LongitudinalAccel(s, vehicle_, ft::LongitudinalGains());
    return c;
  }

 private:
  ft::VehicleParams vehicle_;
};

}  // namespace

int main(int argc, char** argv) {
  ft::ControllerRegistry::Global().Add({"weave", "feed-forward + P on l and heading (a downstream example)",
                                        ft::ControllerInfo::Kind::kClassic, [](const ft::ControllerContext& c) {
                                          return std::make_unique<Weave>(c.vehicle);
                                        }});
  if (argc == 3 && std::strcmp(argv[1], "demo") == 0) {
    try {
      const ft::Scenario scenario = ft::Scenario::Load(argv[2]);
      auto session = ft::CreateSession(ft::Backend::kLibsumo);
      ft::Episode episode(*session, scenario, ft::EpisodeOptions{});
      auto controller = ft::ControllerRegistry::Global().Make("weave", {scenario.ego.vehicle, scenario.ego.actuator, ""});
      const ft::RunOutcome r = ft::RunEpisode(episode, *controller, scenario.seed);
      session->Close();
      std::printf("weave: %ld steps, %s, lateral rmse %.3f m, %ld collisions\n", r.metrics.steps, r.reason.c_str(),
                  r.metrics.lateral_rmse_m, r.metrics.collisions);
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "weave: %s\n", e.what());
      return 2;
    }
  }
  return ft::RunCli(argc, argv);  // `weave run --controller weave`, `weave eval ...`, `weave test ...`
}
