#include "plugin/scenario/controller_choice.h"

#include "common/errors.h"
#include "plugin/scenario/bundled.h"
#include "policy/controller_registry.h"

namespace ft {

std::unique_ptr<Controller> MakeNamedController(const std::string& name, const std::string& policy,
                                                const std::string& fallback_policy, const VehicleParams& vehicle,
                                                const ActuatorParams& actuator, const ControllerKeys& keys,
                                                const TyreParams& car) {
  const ControllerInfo& info = ControllerRegistry::Global().Get(name);  // throws: unknown, with the names
  if (!info.learned()) {
    if (!policy.empty()) throw InputError(keys.policy + ": " + name + " is a classic controller; it takes no policy");
    return info.make(ControllerContext{vehicle, actuator, "", car});
  }
  std::string file = !policy.empty() ? policy : fallback_policy;
  if (file.empty()) file = BundledPolicy(name);
  if (file.empty()) {
    throw InputError(keys.name + " " + name + ": a learned controller needs " + keys.policy + " FILE (from train)");
  }
  return info.make(ControllerContext{vehicle, actuator, file, car});  // ddpg_mpc's base models the car
}

}  // namespace ft
