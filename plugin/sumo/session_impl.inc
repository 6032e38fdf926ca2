// Included by session_libsumo.cpp and session_traci.cpp after `namespace api = libsumo|libtraci;`:
// the two libraries share one API under different namespaces, so one implementation serves both.

#include <exception>
#include <sstream>

#include "plugin/sumo/session.h"
#include "policy/common/errors.h"

namespace ft {
namespace {

class SessionImpl final : public Session {
 public:
  ~SessionImpl() override {
    try {
      Close();
    } catch (...) {  // a destructor must not throw; Close() reports its own failures when called directly
    }
  }

  void Load(const std::vector<std::string>& args) override {
    Guard("load", "", [&] {
      if (loaded_) {
        api::Simulation::load(args);
      } else {
        std::vector<std::string> cmd{"sumo"};
        cmd.insert(cmd.end(), args.begin(), args.end());
        api::Simulation::start(cmd);
      }
      loaded_ = true;
    });
  }
  void Step() override { Guard("step", "", [] { api::Simulation::step(); }); }
  void Close() override {
    if (!loaded_) return;
    loaded_ = false;
    Guard("close", "", [] { api::Simulation::close(); });
  }

  double Time() override { return Guard("getTime", "", [] { return api::Simulation::getTime(); }); }
  int MinExpectedVehicles() override {
    return Guard("getMinExpectedNumber", "", [] { return api::Simulation::getMinExpectedNumber(); });
  }
  int DepartedThisStep() override {
    return Guard("getDepartedNumber", "", [] { return api::Simulation::getDepartedNumber(); });
  }
  std::vector<std::string> ArrivedThisStep() override {
    return Guard("getArrivedIDList", "", [] { return api::Simulation::getArrivedIDList(); });
  }
  int RunningVehicles() override { return Guard("getIDCount", "", [] { return api::Vehicle::getIDCount(); }); }
  std::string SumoVersion() override {
    return Guard("getVersion", "", [] { return api::Simulation::getVersion().second; });
  }

  std::vector<std::string> FindRoute(const std::string& from, const std::string& to) override {
    return Guard("findRoute", from + "->" + to, [&] { return api::Simulation::findRoute(from, to).edges; });
  }
  void AddRoute(const std::string& id, const std::vector<std::string>& edges) override {
    Guard("Route::add", "route " + id, [&] { api::Route::add(id, edges); });
  }
  void AddVehicleType(const std::string& id, double length, double width) override {
    Guard("VehicleType::copy", "type " + id, [&] {
      api::VehicleType::copy("DEFAULT_VEHTYPE", id);
      api::VehicleType::setLength(id, length);
      api::VehicleType::setWidth(id, width);
    });
  }
  void AddVehicle(const std::string& id, const std::string& route, const std::string& type, int lane,
                  double pos) override {
    Guard("Vehicle::add", "vehicle " + id, [&] {
      api::Vehicle::add(id, route, type, "now", std::to_string(lane), std::to_string(pos), "0");
    });
  }
  void SetMaxSpeed(const std::string& id, double speed) override {
    Guard("Vehicle::setMaxSpeed", "vehicle " + id, [&] { api::Vehicle::setMaxSpeed(id, speed); });
  }

 private:
  // Runs one SUMO call and turns whatever it throws into a RuntimeFailure that says where it happened.
  template <class F>
  auto Guard(const char* call, const std::string& object, F&& f) -> decltype(f()) {
    try {
      return f();
    } catch (const std::exception& e) {
      std::ostringstream msg;
      msg << "SUMO (" << BackendName(kBackend) << ") failed in " << call;
      if (!object.empty()) msg << " for " << object;
      if (loaded_ && std::string(call) != "getTime") {
        try {
          msg << " at t=" << api::Simulation::getTime() << " s";
        } catch (...) {  // the simulation is gone; the time is unknown
          loaded_ = false;
        }
      }
      msg << ": " << OneLine(e.what());
      throw RuntimeFailure(msg.str());
    }
  }

  static std::string OneLine(std::string text) {
    for (char& c : text) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text.empty() ? "unknown error" : text;
  }

  bool loaded_ = false;
};

}  // namespace
}  // namespace ft
