#include "policy/controller_registry.h"

#include <utility>

#include "common/errors.h"
#include "policy/classic/lqr.h"
#include "policy/classic/mpc.h"
#include "policy/classic/pure_pursuit.h"
#include "policy/classic/stanley.h"
#include "policy/learned/learned_controller.h"

namespace ft {
namespace {

template <typename T, typename... Args>
ControllerInfo Classic(const std::string& name, const std::string& description, Args... args) {
  ControllerInfo info;
  info.name = name;
  info.description = description;
  info.make_tunable = [args...](const ControllerContext& c) -> std::unique_ptr<ClassicController> {
    return std::make_unique<T>(ControllerConfig{c.vehicle, c.actuator, c.car}, args...);
  };
  info.make = info.make_tunable;
  return info;
}

ControllerInfo Learned(const std::string& name, const std::string& algorithm, ObservationKind observation,
                       const std::string& description, ResidualBase base = ResidualBase::kFeedForward) {
  ControllerInfo info;
  info.name = name;
  info.description = description;
  info.kind = ControllerInfo::Kind::kLearned;
  info.make = [name](const ControllerContext& c) -> std::unique_ptr<Controller> {
    return std::make_unique<LearnedController>(name, c.policy, c.vehicle, c.actuator, c.car);
  };
  info.algorithm = algorithm;
  info.residual_base = base;
  info.observation = observation;
  info.bundled_policy = "policy/models/" + name + (observation == ObservationKind::kFrenet ? "_frenet" : "") + ".policy";
  return info;
}

}  // namespace

ControllerRegistry& ControllerRegistry::Global() {
  // Built on first use, so that no static-initialisation order matters and no registration is dropped
  // by the linker.
  static ControllerRegistry* registry = [] {
    auto* r = new ControllerRegistry();
    const auto frenet = ObservationKind::kFrenet, cartesian = ObservationKind::kCartesian;
    r->Add(Learned("ddpg", "ddpg", frenet, "DDPG on the Frenet observation (steering residual)"));
    r->Add(Learned("td3", "td3", frenet, "TD3 on the Frenet observation"));
    r->Add(Learned("ppo", "ppo", frenet, "PPO on the Frenet observation"));
    r->Add(Learned("ddpg_cartesian", "ddpg", cartesian, "DDPG on the Cartesian observation"));
    r->Add(Learned("ppo_cartesian", "ppo", cartesian, "PPO on the Cartesian observation"));
    r->Add(Learned("ddpg_mpc", "ddpg", frenet, "DDPG on the Frenet observation, a residual on mpc_dynamic "
                   "(actuator estimated on line)", ResidualBase::kMpcDynamic));
    r->Add(Classic<PurePursuit>("pure_pursuit", "pure pursuit, speed-scheduled lookahead"));
    r->Add(Classic<Stanley>("stanley", "Stanley, front-axle law"));
    r->Add(Classic<Lqr>("lqr", "LQR on the error dynamics with the actuator, curvature feed-forward"));
    r->Add(Classic<Mpc>("mpc", "linear MPC over a preview horizon with the actuator model"));
    // The dynamic-model laws start from the kinematic ones' default gains.
    r->Add(Classic<Lqr>("lqr_dynamic", "LQR on the dynamic-bicycle error model (tyres, mass, inertia), understeer "
                        "feed-forward", LqrGains(), ErrorModel::kDynamic));
    r->Add(Classic<Mpc>("mpc_dynamic", "linear MPC on the dynamic-bicycle error model with the actuator",
                        MpcGains(), ErrorModel::kDynamic));
    ControllerInfo ff;
    ff.name = "feedforward";
    ff.description = "the learned controllers' curvature feed-forward with a zero residual (no feedback)";
    ff.make = [](const ControllerContext& c) -> std::unique_ptr<Controller> {
      return std::make_unique<FeedforwardController>(c.vehicle);
    };
    r->Add(std::move(ff));
    ControllerInfo adaptive;
    adaptive.name = "mpc_adaptive";
    adaptive.description = "mpc_dynamic built for the actuator estimated on line (ddpg_mpc with a zero residual)";
    adaptive.make = [](const ControllerContext& c) -> std::unique_ptr<Controller> {
      return std::make_unique<MpcAdaptiveController>(c.vehicle, c.actuator, c.car);
    };
    r->Add(std::move(adaptive));
    return r;
  }();
  return *registry;
}

void ControllerRegistry::Add(ControllerInfo info) {
  if (info.name.empty()) throw InputError("controller registry: a controller needs a name");
  if (!info.make) throw InputError("controller registry: '" + info.name + "' has no factory");
  if (Find(info.name)) throw InputError("controller registry: '" + info.name + "' is registered already");
  entries_.push_back(std::move(info));
}

const ControllerInfo* ControllerRegistry::Find(const std::string& name) const {
  for (const ControllerInfo& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const ControllerInfo& ControllerRegistry::Get(const std::string& name) const {
  if (const ControllerInfo* e = Find(name)) return *e;
  std::string known;
  for (const ControllerInfo& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError("unknown controller '" + name + "' (known: " + known + ")");
}

std::vector<std::string> ControllerRegistry::Names() const {
  std::vector<std::string> names;
  for (const ControllerInfo& e : entries_) names.push_back(e.name);
  return names;
}

std::unique_ptr<Controller> ControllerRegistry::Make(const std::string& name, const ControllerContext& context) const {
  const ControllerInfo& info = Get(name);
  if (info.learned() && context.policy.empty()) {
    throw InputError("controller '" + name + "': a learned controller is built from its policy file");
  }
  return info.make(context);
}

}  // namespace ft
