#include "policy/controller_factory.h"

#include <functional>

#include "common/errors.h"
#include "policy/controller_registry.h"

namespace ft {

std::vector<std::string> ControllerNames() { return ControllerRegistry::Global().Names(); }

namespace {

std::vector<std::string> NamesWhere(const std::function<bool(const ControllerInfo&)>& keep) {
  std::vector<std::string> names;
  for (const std::string& n : ControllerNames()) {
    if (keep(ControllerRegistry::Global().Get(n))) names.push_back(n);
  }
  return names;
}

}  // namespace

std::vector<std::string> LearnedControllerNames() {
  return NamesWhere([](const ControllerInfo& c) { return c.learned(); });
}

std::vector<std::string> TunableControllerNames() {
  return NamesWhere([](const ControllerInfo& c) { return static_cast<bool>(c.make_tunable); });
}

std::unique_ptr<ClassicController> MakeClassicController(const std::string& name, const ControllerConfig& config,
                                                         const std::map<std::string, double>& gains) {
  const ControllerInfo& info = ControllerRegistry::Global().Get(name);  // throws for an unknown name
  if (!info.make_tunable) {
    throw InputError("controller '" + name + "' is not one of the built-in classic controllers (with tunable gains)");
  }
  std::unique_ptr<ClassicController> c = info.make_tunable(ControllerContext{config.vehicle, config.actuator, "", config.car});
  for (const auto& [key, value] : gains) c->SetGain(key, value);
  return c;
}

std::unique_ptr<Controller> MakeController(const std::string& name, const ControllerConfig& config) {
  return ControllerRegistry::Global().Make(name, ControllerContext{config.vehicle, config.actuator, "", config.car});
}

}  // namespace ft
