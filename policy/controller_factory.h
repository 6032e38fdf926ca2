#pragma once
// Controllers by name, from the ControllerRegistry (controller_registry.h): the built-in pure_pursuit,
// stanley, lqr, mpc; the learned ones (ddpg, td3, ppo, ddpg_cartesian, ppo_cartesian) take a policy file.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "policy/classic/classic_controller.h"

namespace ft {

std::vector<std::string> ControllerNames();
/// The learned ones (what `train` can make).
std::vector<std::string> LearnedControllerNames();

/// @throws InputError for an unknown name, or a learned controller (those need a policy file).
std::unique_ptr<Controller> MakeController(const std::string& name, const ControllerConfig& config);

/// The built-in classic controllers, whose gains MakeClassicController can set (`bench track`).
std::vector<std::string> TunableControllerNames();

/// A classic controller with some gains overridden ("k_lookahead" -> 0.5, ...).
/// @throws InputError for an unknown controller or gain.
std::unique_ptr<ClassicController> MakeClassicController(const std::string& name, const ControllerConfig& config,
                                                         const std::map<std::string, double>& gains = {});

}  // namespace ft
