#include "policy/controller_factory.h"

#include <algorithm>

#include "policy/classic/lqr.h"
#include "policy/classic/mpc.h"
#include "policy/classic/pure_pursuit.h"
#include "policy/classic/stanley.h"
#include "policy/common/errors.h"

namespace ft {

const std::vector<std::string>& ControllerNames() {
  static const std::vector<std::string> names{"ddpg", "td3", "ppo", "ddpg_cartesian", "ppo_cartesian",
                                              "pure_pursuit", "stanley", "lqr", "mpc"};
  return names;
}

const std::vector<std::string>& ClassicControllerNames() {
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
    MakeController(name, config);  // throws the right message
    throw InputError("controller '" + name + "' is not a classic controller");
  }
  for (const auto& [key, value] : gains) c->SetGain(key, value);
  return c;
}

std::unique_ptr<Controller> MakeController(const std::string& name, const ControllerConfig& config) {
  const auto& classic = ClassicControllerNames();
  if (std::find(classic.begin(), classic.end(), name) != classic.end()) return MakeClassicController(name, config);
  const auto& all = ControllerNames();
  if (std::find(all.begin(), all.end(), name) != all.end()) {
    throw InputError("controller '" + name + "': a learned controller is built from its policy file "
                     "(LearnedController), not by name alone");
  }
  std::string known;
  for (const auto& n : all) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown controller '" + name + "' (known: " + known + ")");
}

}  // namespace ft
