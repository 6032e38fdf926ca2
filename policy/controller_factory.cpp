#include "policy/controller_factory.h"

#include "policy/classic/lqr.h"
#include "policy/classic/mpc.h"
#include "policy/classic/pure_pursuit.h"
#include "policy/classic/stanley.h"
#include "policy/common/errors.h"
#include "policy/controller_registry.h"

namespace ft {

std::vector<std::string> ControllerNames() { return ControllerRegistry::Global().Names(); }

std::vector<std::string> ClassicControllerNames() {
  std::vector<std::string> names;
  for (const std::string& n : ControllerNames()) {
    if (!ControllerRegistry::Global().Get(n).learned()) names.push_back(n);
  }
  return names;
}

const std::vector<std::string>& TunableControllerNames() {
  static const std::vector<std::string> names{"pure_pursuit", "stanley", "lqr", "mpc"};
  return names;
}

std::unique_ptr<ClassicController> MakeClassicController(const std::string& name, const ControllerConfig& config,
                                                         const std::map<std::string, double>& gains) {
  std::unique_ptr<ClassicController> c;
  if (name == "pure_pursuit") c = std::make_unique<PurePursuit>(config);
  if (name == "stanley") c = std::make_unique<Stanley>(config);
  if (name == "lqr") c = std::make_unique<Lqr>(config);
  if (name == "mpc") c = std::make_unique<Mpc>(config);
  if (c == nullptr) {
    ControllerRegistry::Global().Get(name);  // throws for an unknown name, with the known ones
    throw InputError("controller '" + name + "' is not one of the built-in classic controllers (with tunable gains)");
  }
  for (const auto& [key, value] : gains) c->SetGain(key, value);
  return c;
}

std::unique_ptr<Controller> MakeController(const std::string& name, const ControllerConfig& config) {
  return ControllerRegistry::Global().Make(name, ControllerContext{config.vehicle, config.actuator, ""});
}

}  // namespace ft
