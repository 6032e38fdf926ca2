#include "plugin/app/controller_choice.h"

#include <algorithm>

#include "plugin/app/cli.h"
#include "policy/common/errors.h"
#include "policy/controller_factory.h"
#include "policy/learning/learned_controller.h"

namespace ft {

std::unique_ptr<Controller> MakeNamedController(const std::string& name, const std::string& policy,
                                                const std::string& fallback_policy, const VehicleParams& vehicle,
                                                const ActuatorParams& actuator, const ControllerKeys& keys) {
  const auto& classic = ClassicControllerNames();
  if (std::find(classic.begin(), classic.end(), name) != classic.end()) {
    if (!policy.empty()) throw InputError(keys.policy + ": " + name + " is a classic controller; it takes no policy");
    return MakeController(name, ControllerConfig{vehicle, actuator});
  }
  const auto& all = ControllerNames();
  if (std::find(all.begin(), all.end(), name) == all.end()) {
    MakeController(name, ControllerConfig{});  // throws: unknown, with the list of names
  }
  std::string file = !policy.empty() ? policy : fallback_policy;
  if (file.empty()) file = BundledPolicy(name);
  if (file.empty()) {
    throw InputError(keys.name + " " + name + ": a learned controller needs " + keys.policy + " FILE (from train)");
  }
  return std::make_unique<LearnedController>(name, file, vehicle);
}

}  // namespace ft
