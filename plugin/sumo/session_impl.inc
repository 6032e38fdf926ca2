// Included by session_libsumo.cpp and session_traci.cpp after `namespace api = libsumo|libtraci;` and
// `kBackend` (and FT_SESSION_TRACI for libtraci): the two libraries share one API under different namespaces, so one implementation serves both.

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <sstream>

#include "common/errors.h"
#include "common/format.h"
#include "plugin/sumo/session.h"
#include "plugin/sumo/sumo_build.h"
#include "plugin/sumo/sumo_log.h"
#include "plugin/sumo/sumo_process.h"

namespace ft {
namespace {

class SessionImpl final : public Session {
 public:
  explicit SessionImpl(const SessionOptions& options) : options_(options), log_(options.log_file) {}
  ~SessionImpl() override {
    try {
      Close();
    } catch (...) {  // a destructor must not throw; Close() reports its own failures when called directly
    }
  }

  Backend backend() const override { return kBackend; }
  bool SumoDied() override {
#ifdef FT_SESSION_TRACI
    return loaded_ && options_.server.empty() && !process_.Alive();
#else
    return false;
#endif
  }

  void Load(const std::vector<std::string>& given) override {
    std::vector<std::string> args = given;
    log_.Restart();  // first: it may choose a new file
    if (options_.server.empty()) {
      args.insert(args.end(), {"--error-log", log_.path().string()});
      if (!options_.warnings_to_terminal) args.emplace_back("--no-warnings");
    }
    steps_since_poll_ = 0;
    nearby_range_.clear();
    load_args_ = args;
    if (loaded_) {
      Guard("Simulation::load", "", [&] { api::Simulation::load(args); });
      SubscribeSimulation();
      return;
    }
#ifndef FT_SESSION_TRACI
    Guard("Simulation::start", "", [&] { api::Simulation::load(args); });
#else
    {
      std::string host = "127.0.0.1";
      int port = 0;
      if (options_.server.empty()) {
        std::vector<std::string> cmd = args;
        if (options_.gui) cmd.insert(cmd.end(), {"--start", "true", "--quit-on-end", "true"});
        const std::string binary = !options_.binary.empty() ? options_.binary : SumoBinary(options_.gui ? "sumo-gui" : "sumo");
        port = process_.Start(binary, cmd);
      } else {
        ParseServer(options_.server, &host, &port);
      }
      Guard("Simulation::init", host + ":" + std::to_string(port),
            [&] { api::Simulation::init(port, 0, host); });
    }
#endif
    loaded_ = true;
    version_ = Guard("Simulation::getVersion", "", [] { return api::Simulation::getVersion().second; });
    SubscribeSimulation();
  }
  void SetWarningLimit(long limit) override { max_warnings_ = limit; }
  std::map<std::string, long> WarningCounts() override {
    if (!options_.server.empty()) return {};
    log_.Poll();
    return log_.kinds();
  }
  void Step() override {
    InjectedAbort();
    Guard("Simulation::step", "", [] { api::Simulation::step(); });
    ReadSimulation();
    if (++steps_since_poll_ >= 10 && options_.server.empty()) {
      steps_since_poll_ = 0;
      if (max_warnings_ > 0 && log_.Poll() > max_warnings_) {
        throw RuntimeFailure("SUMO (" + std::string(BackendName(kBackend)) + ") printed more than " +
                             std::to_string(max_warnings_) + " warnings by t=" + std::to_string(time_) +
                             " s (the last: " + log_.last_warning() + "); stopped; all of them are in " +
                             log_.path().string());
      }
    }
  }
  void Close() override {
    if (loaded_) {
      loaded_ = false;
      try {
        api::Simulation::close();
      } catch (const std::exception& e) {
        process_.Stop();
        throw RuntimeFailure(std::string("SUMO (") + BackendName(kBackend) + ") failed in Simulation::close: " +
                             OneLine(e.what()));
      }
    }
    process_.Stop();
    if (options_.server.empty()) log_.Poll();  // SUMO flushes its log on close: the last warnings are in
  }

  // These come with each step's answer (a subscription): no extra round trip.
  double Time() override { return time_; }
  int MinExpectedVehicles() override { return min_expected_; }
  int DepartedThisStep() override { return departed_; }
  std::vector<std::string> ArrivedThisStep() override { return arrived_; }
  std::vector<std::string> CollidingThisStep() override { return colliding_; }
  int RunningVehicles() override {
    return Guard("Vehicle::getIDCount", "", [] { return api::Vehicle::getIDCount(); });
  }
  std::string SumoVersion() override { return version_; }

  std::vector<std::string> FindRoute(const std::string& from, const std::string& to) override {
    return Guard("Simulation::findRoute", "edges " + from + " -> " + to,
                 [&] { return api::Simulation::findRoute(from, to).edges; });
  }
  void AddRoute(const std::string& id, const std::vector<std::string>& edges) override {
    Guard("Route::add", "route " + id, [&] { api::Route::add(id, edges); });
  }
  void AddVehicleType(const VehicleTypeSpec& t) override {
    Guard("VehicleType::copy", "type " + t.id, [&] {
      api::VehicleType::copy("DEFAULT_VEHTYPE", t.id);
      api::VehicleType::setLength(t.id, t.length);
      api::VehicleType::setWidth(t.id, t.width);
      api::VehicleType::setMinGap(t.id, t.min_gap);
      api::VehicleType::setMaxSpeed(t.id, t.max_speed);
      api::VehicleType::setSpeedFactor(t.id, t.speed_factor);
      api::VehicleType::setSpeedDeviation(t.id, 0.0);
      int r = 255, g = 0, b = 0;
      std::sscanf(t.color.c_str(), "%d,%d,%d", &r, &g, &b);
      libsumo::TraCIColor c;
      c.r = r;
      c.g = g;
      c.b = b;
      c.a = 255;
      api::VehicleType::setColor(t.id, c);
    });
  }
  void AddVehicle(const std::string& id, const std::string& route, const std::string& type, int lane, double pos,
                  double speed) override {
    Guard("Vehicle::add", "vehicle " + id, [&] {
      api::Vehicle::add(id, route, type, "now", std::to_string(lane), Num(pos, 17), Num(speed, 17));
    });
  }
  bool HasVehicle(const std::string& id) override {
    const auto ids = Guard("Vehicle::getIDList", "", [] { return api::Vehicle::getIDList(); });
    for (const auto& v : ids) {
      if (v == id) return true;
    }
    return false;
  }
  void RemoveVehicle(const std::string& id) override {
    // SUMO keeps a context subscription of a removed vehicle and fails the next step on it: drop it first.
    const auto sub = nearby_range_.find(id);
    if (sub != nearby_range_.end()) {
      Guard("Vehicle::unsubscribeContext", "vehicle " + id, [&] {
        api::Vehicle::unsubscribeContext(id, libsumo::CMD_GET_VEHICLE_VARIABLE, sub->second);
      });
      nearby_range_.erase(sub);
    }
    Guard("Vehicle::remove", "vehicle " + id, [&] { api::Vehicle::remove(id, libsumo::REMOVE_VAPORIZED); });
  }
  void SetMaxSpeed(const std::string& id, double speed) override {
    Guard("Vehicle::setMaxSpeed", "vehicle " + id, [&] { api::Vehicle::setMaxSpeed(id, speed); });
  }
  void SetSpeedMode(const std::string& id, int mode) override {
    Guard("Vehicle::setSpeedMode", "vehicle " + id, [&] { api::Vehicle::setSpeedMode(id, mode); });
  }
  void SetLaneChangeMode(const std::string& id, int mode) override {
    Guard("Vehicle::setLaneChangeMode", "vehicle " + id, [&] { api::Vehicle::setLaneChangeMode(id, mode); });
  }
  void MoveToXY(const std::string& id, const std::string& edge, int lane, double x, double y, double angle_deg,
                int keep_route, double match_threshold) override {
    Guard("Vehicle::moveToXY", "vehicle " + id + " near lane " + edge + "_" + std::to_string(lane),
          [&] { api::Vehicle::moveToXY(id, edge, lane, x, y, angle_deg, keep_route, match_threshold); });
  }
  bool PlacesByLane() const override { return FT_SUMO_HAS_LATERAL_LANE_POSITION; }
  void PlaceOnLane(const std::string& id, const std::string& lane, double pos, double pos_lat) override {
#if FT_SUMO_HAS_LATERAL_LANE_POSITION
    Guard("Vehicle::moveTo", "vehicle " + id + " onto lane " + lane + " at " + Num(pos, 17) + " m",
          [&] { api::Vehicle::moveTo(id, lane, pos, libsumo::MOVE_AUTOMATIC); });
    Guard("Vehicle::setLateralLanePosition", "vehicle " + id + " on lane " + lane,
          [&] { api::Vehicle::setLateralLanePosition(id, pos_lat); });
#else
    (void)pos;
    (void)pos_lat;
    throw RuntimeFailure("placing vehicle " + id + " on lane " + lane + " by lane needs SUMO 1.17 or later; this build links SUMO " +
                         sumo_build::kVersion);
#endif
  }
  void SetLateralLanePosition(const std::string& id, double pos_lat) override {
#if FT_SUMO_HAS_LATERAL_LANE_POSITION
    Guard("Vehicle::setLateralLanePosition", "vehicle " + id, [&] { api::Vehicle::setLateralLanePosition(id, pos_lat); });
#else
    (void)pos_lat;
    throw RuntimeFailure("setting vehicle " + id + "'s lateral lane position needs SUMO 1.17 or later; this build links SUMO " +
                         sumo_build::kVersion);
#endif
  }
  LaneGeometry GetLaneGeometry(const std::string& lane) override {
    return Guard("Lane::getShape", "lane " + lane, [&] {
      LaneGeometry g;
      for (const libsumo::TraCIPosition& p : api::Lane::getShape(lane).value) g.shape.push_back({p.x, p.y, p.z});
      g.length = api::Lane::getLength(lane);
      return g;
    });
  }
  void SetPreviousSpeed(const std::string& id, double speed, double accel) override {
    Guard("Vehicle::setPreviousSpeed", "vehicle " + id, [&] { api::Vehicle::setPreviousSpeed(id, speed, accel); });
  }
  void SetSpeed(const std::string& id, double speed) override {
    Guard("Vehicle::setSpeed", "vehicle " + id, [&] { api::Vehicle::setSpeed(id, speed); });
  }
  NearbyVehicle GetVehicle(const std::string& id) override {
    return Guard("Vehicle::getPosition", "vehicle " + id, [&] {
      NearbyVehicle v;
      v.id = id;
      const libsumo::TraCIPosition p = api::Vehicle::getPosition(id);
      v.x = p.x;
      v.y = p.y;
      v.angle_deg = api::Vehicle::getAngle(id);
      v.speed = api::Vehicle::getSpeed(id);
      v.length = api::Vehicle::getLength(id);
      v.width = api::Vehicle::getWidth(id);
      v.lane = api::Vehicle::getLaneID(id);
      v.road = api::Vehicle::getRoadID(id);
      v.lane_pos = api::Vehicle::getLanePosition(id);
      v.lane_pos_lat = api::Vehicle::getLateralLanePosition(id);
      return v;
    });
  }
  void SubscribeNearby(const std::string& ego, double range) override {
    nearby_range_[ego] = range;
    Guard("Vehicle::subscribeContext", "vehicle " + ego, [&] {
      api::Vehicle::subscribeContext(ego, libsumo::CMD_GET_VEHICLE_VARIABLE, range,
                                     {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_SPEED,
                                      libsumo::VAR_LENGTH, libsumo::VAR_LANE_ID,
                                      libsumo::VAR_ROAD_ID, libsumo::VAR_LANEPOSITION});
    });
  }
  static std::vector<LaneLink> ToLinks(const std::vector<libsumo::TraCIConnection>& connections) {
    std::vector<LaneLink> out;
    for (const libsumo::TraCIConnection& c : connections) {
      LaneLink l;
      l.to_lane = c.approachedLane;
      l.via_lane = c.approachedInternal;
      l.state = c.state.empty() ? 'O' : c.state[0];
      l.has_prio = c.hasPrio;
      l.is_open = c.isOpen;
      l.has_foe = c.hasFoe;
      out.push_back(std::move(l));
    }
    return out;
  }
  std::vector<LaneLink> LaneLinks(const std::string& lane) override {
    return Guard("Lane::getLinks", "lane " + lane, [&] { return ToLinks(api::Lane::getLinks(lane)); });
  }
  std::vector<LaneLink> NextLinks(const std::string& vehicle) override {
#if FT_SUMO_HAS_NEXT_LINKS
    return Guard("Vehicle::getNextLinks", "vehicle " + vehicle, [&] { return ToLinks(api::Vehicle::getNextLinks(vehicle)); });
#else
    (void)vehicle;
    return {};
#endif
  }
  std::vector<std::string> InternalFoes(const std::string& lane) override {
    return Guard("Lane::getInternalFoes", "lane " + lane, [&] { return api::Lane::getInternalFoes(lane); });
  }
  std::string NextEdge(const std::string& vehicle) override {
    return Guard("Vehicle::getRoute", "vehicle " + vehicle, [&] {
      const std::vector<std::string> route = api::Vehicle::getRoute(vehicle);
      const int i = api::Vehicle::getRouteIndex(vehicle);
      return i >= 0 && static_cast<size_t>(i) + 1 < route.size() ? route[i + 1] : std::string();
    });
  }
  void SetRoute(const std::string& id, const std::vector<std::string>& edges) override {
    Guard("Vehicle::setRoute", "vehicle " + id + " from edge " + (edges.empty() ? std::string() : edges.front()),
          [&] { api::Vehicle::setRoute(id, edges); });
  }
  std::vector<NearbyVehicle> Nearby(const std::string& ego, NearbyVehicle* self) override {
    --calls_;  // read from the step's answer, not a round trip
    return Guard("Vehicle::getContextSubscriptionResults", "vehicle " + ego, [&] {
      std::vector<NearbyVehicle> out;
      const libsumo::SubscriptionResults results = api::Vehicle::getContextSubscriptionResults(ego);
      out.reserve(results.size());
      if (self != nullptr) *self = NearbyVehicle();
      for (const auto& [id, vars] : results) {
        NearbyVehicle v;
        v.id = id;
        for (const auto& [var, value] : vars) {
          switch (var) {
            case libsumo::VAR_POSITION: {
              const auto* p = dynamic_cast<const libsumo::TraCIPosition*>(value.get());
              if (p != nullptr) {
                v.x = p->x;
                v.y = p->y;
              }
              break;
            }
            case libsumo::VAR_ANGLE: v.angle_deg = Double(value); break;
            case libsumo::VAR_SPEED: v.speed = Double(value); break;
            case libsumo::VAR_LENGTH: v.length = Double(value); break;
            case libsumo::VAR_WIDTH: v.width = Double(value); break;
            case libsumo::VAR_LANE_ID: v.lane = value->getString(); break;
            case libsumo::VAR_ROAD_ID: v.road = value->getString(); break;
            case libsumo::VAR_LANEPOSITION: v.lane_pos = Double(value); break;
            default: break;
          }
        }
        if (id == ego) {
          if (self != nullptr) *self = std::move(v);
          continue;
        }
        out.push_back(std::move(v));
      }
      return out;
    });
  }
  long RoundTrips() const override { return kBackend == Backend::kTraci ? calls_ : 0; }

  void GuiTrack(const std::string& vehicle) override {
    Guard("GUI::trackVehicle", "vehicle " + vehicle, [&] { api::GUI::trackVehicle("View #0", vehicle); });
  }
  void GuiZoom(double zoom) override {
    Guard("GUI::setZoom", "", [&] { api::GUI::setZoom("View #0", zoom); });
  }
  void GuiScreenshot(const std::string& file, int width, int height) override {
    Guard("GUI::screenshot", file, [&] { api::GUI::screenshot("View #0", file, width, height); });
  }
  void AddPolygon(const std::string& id, const std::vector<std::pair<double, double>>& shape,
                  const std::string& color, double line_width) override {
    Guard("Polygon::add", "polygon " + id, [&] {
      libsumo::TraCIPositionVector pv;
      for (const auto& [x, y] : shape) {
        libsumo::TraCIPosition p;
        p.x = x;
        p.y = y;
        pv.value.push_back(p);
      }
      int r = 0, g = 0, b = 255;
      std::sscanf(color.c_str(), "%d,%d,%d", &r, &g, &b);
      libsumo::TraCIColor c;
      c.r = r;
      c.g = g;
      c.b = b;
      c.a = 255;
      api::Polygon::add(id, pv, c, false, "reference", 10, line_width);
    });
  }
  std::pair<double, double> ConvertGeo(double x, double y) override {
    return Guard("Simulation::convertGeo", "", [&] {
      const libsumo::TraCIPosition p = api::Simulation::convertGeo(x, y, false);
      return std::make_pair(p.x, p.y);
    });
  }
  void SetColor(const std::string& vehicle, int r, int g, int b) override {
    Guard("Vehicle::setColor", "vehicle " + vehicle, [&] {
      libsumo::TraCIColor c;
      c.r = r;
      c.g = g;
      c.b = b;
      c.a = 255;
      api::Vehicle::setColor(vehicle, c);
    });
  }

 private:
  static double Double(const std::shared_ptr<libsumo::TraCIResult>& r) {
    const auto* d = dynamic_cast<const libsumo::TraCIDouble*>(r.get());
    return d != nullptr ? d->value : 0.0;
  }
  static void ParseServer(const std::string& server, std::string* host, int* port) {
    const auto colon = server.rfind(':');
    try {
      if (colon == std::string::npos || colon == 0) throw std::invalid_argument(server);
      *host = server.substr(0, colon);
      size_t used = 0;
      *port = std::stoi(server.substr(colon + 1), &used);
      if (used != server.size() - colon - 1 || *port <= 0 || *port > 65535) throw std::invalid_argument(server);
    } catch (const std::logic_error&) {
      throw InputError("--traci-server: expected HOST:PORT, got '" + server + "'");
    }
  }

  void SubscribeSimulation() {
    Guard("Simulation::subscribe", "", [] {
      api::Simulation::subscribe("", {libsumo::VAR_TIME, libsumo::VAR_MIN_EXPECTED_VEHICLES,
                                      libsumo::VAR_DEPARTED_VEHICLES_NUMBER, libsumo::VAR_ARRIVED_VEHICLES_IDS,
                                      libsumo::VAR_COLLIDING_VEHICLES_IDS});
    });
    time_ = Guard("Simulation::getTime", "", [] { return api::Simulation::getTime(); });
    departed_ = 0;
    arrived_.clear();
    colliding_.clear();
  }
  void ReadSimulation() {
    const libsumo::TraCIResults r = api::Simulation::getSubscriptionResults("");
    for (const auto& [var, value] : r) {
      if (var == libsumo::VAR_TIME) time_ = Double(value);
      if (var == libsumo::VAR_MIN_EXPECTED_VEHICLES) min_expected_ = Int(value);
      if (var == libsumo::VAR_DEPARTED_VEHICLES_NUMBER) departed_ = Int(value);
      if (var == libsumo::VAR_ARRIVED_VEHICLES_IDS) arrived_ = Strings(value);
      if (var == libsumo::VAR_COLLIDING_VEHICLES_IDS) colliding_ = Strings(value);
    }
  }
  static int Int(const std::shared_ptr<libsumo::TraCIResult>& r) {
    const auto* d = dynamic_cast<const libsumo::TraCIInt*>(r.get());
    return d != nullptr ? d->value : 0;
  }
  static std::vector<std::string> Strings(const std::shared_ptr<libsumo::TraCIResult>& r) {
    const auto* d = dynamic_cast<const libsumo::TraCIStringList*>(r.get());
    return d != nullptr ? d->value : std::vector<std::string>();
  }

  // Runs one SUMO call and turns whatever it throws into a RuntimeFailure that says where it happened.
  template <class F>
  auto Guard(const char* call, const std::string& object, F&& f) -> decltype(f()) {
    ++calls_;
    try {
      return f();
    } catch (const std::exception& e) {
      std::ostringstream msg;
      msg << "SUMO (" << BackendName(kBackend) << ") failed in " << call;
      if (!object.empty()) msg << " for " << object;
      const std::string what = OneLine(e.what());
      if (loaded_ && std::string(call) != "Simulation::getTime" && process_.Alive()) {
        try {
          msg << " at t=" << time_ << " s";
        } catch (...) {
        }
      }
      msg << ": " << what;
      // A dropped connection usually means the server died; give the kernel a moment to report it. A
      // refused command (TraCIException) comes from a server that is alive: nothing to wait for.
      if (dynamic_cast<const libsumo::TraCIException*>(&e) == nullptr) process_.WaitForExit(std::chrono::milliseconds(500));
      log_.Poll();
      std::string reason = log_.last_error();
#ifndef FT_SESSION_TRACI
      const std::string name = call;
      if (reason.empty() && (name == "Simulation::start" || name == "Simulation::load")) reason = SumoLoadError(load_args_);
#endif
      if (!reason.empty()) msg << "; SUMO says: " << reason;
      const std::string exit_note = process_.ExitNote();
      if (!exit_note.empty()) msg << " (" << exit_note << ")";
      throw RuntimeFailure(msg.str());
    }
  }

  // FRENETTRACK_TEST_SUMO_ABORT=N[:FILE] aborts SUMO at the N-th step this process makes, as SUMO's own
  // assertions do (SUMO 1.15 asserts on some real nets; later releases have no assertions to test with):
  // libsumo's SUMO is this process; a spawned TraCI server is sent SIGABRT and this call fails after it.
  // With FILE, only while FILE does not exist, and FILE is made first: one abort across restarts.
  void InjectedAbort() {
    static const char* spec = std::getenv("FRENETTRACK_TEST_SUMO_ABORT");
    static long steps = 0;
    if (spec == nullptr) return;
    const long at = std::strtol(spec, nullptr, 10);
    if (++steps != at) return;
    const char* colon = std::strchr(spec, ':');
    if (colon != nullptr) {
      if (std::ifstream(colon + 1).good()) return;
      std::ofstream(colon + 1) << "aborted\n";
    }
    std::fprintf(stderr, "frenettrack: FRENETTRACK_TEST_SUMO_ABORT: Assertion injected at SUMO step %ld\n", at);
#ifdef FT_SESSION_TRACI
    if (options_.server.empty() && process_.pid() > 0) {
      ::kill(process_.pid(), SIGABRT);
      process_.WaitForExit(std::chrono::seconds(5));
      return;
    }
#endif
    std::abort();
  }

  static std::string OneLine(std::string text) {
    for (char& c : text) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text.empty() ? "unknown error" : text;
  }

  SessionOptions options_;
  SumoLog log_;
  int steps_since_poll_ = 0;
  long max_warnings_ = 1000;
  std::map<std::string, double> nearby_range_;  ///< context subscriptions by vehicle, their range
  std::vector<std::string> load_args_;
  SumoProcess process_;
  bool loaded_ = false;
  std::string version_;  ///< SUMO's own "SUMO X.Y.Z", read at the first Load
  long calls_ = 0;
  double time_ = 0.0;
  int min_expected_ = 0, departed_ = 0;
  std::vector<std::string> arrived_, colliding_;
};

}  // namespace
}  // namespace ft
