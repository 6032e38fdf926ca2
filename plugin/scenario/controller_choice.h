#pragma once
// A controller by name, as `run` and the Python module pick one: a classic controller with the ego's
// vehicle and actuator, or a learned one from a policy file (the bundled policy of that name by default).

#include <memory>
#include <string>

#include "policy/control/tracking_state.h"

namespace ft {

/// How the caller names its inputs in error messages ("--controller"/"--policy" on the command line).
struct ControllerKeys {
  std::string name = "--controller";
  std::string policy = "--policy";
};

/// `car`: what the dynamic-model controllers assume (default: the dynamic plant's car).
/// `policy`: a policy the user gave explicitly (a classic controller refuses one); `fallback_policy`: one
/// from elsewhere (the scenario's `policy`), used by learned controllers only; both may be empty.
/// @throws InputError for an unknown name, a policy for a classic controller, a learned one without any.
std::unique_ptr<Controller> MakeNamedController(const std::string& name, const std::string& policy,
                                                const std::string& fallback_policy, const VehicleParams& vehicle,
                                                const ActuatorParams& actuator, const ControllerKeys& keys = {},
                                                const TyreParams& car = {});

}  // namespace ft
