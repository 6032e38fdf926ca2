#pragma once
// The one door to SUMO. Every SUMO call in FrenetTrack goes through a Session, from one thread; SUMO's
// exceptions come out as RuntimeFailure (or InputError for a rejected input) with the simulation time and
// the vehicle or lane concerned. Backends: libsumo in-process (default) and libtraci over a socket.

#include <memory>
#include <string>
#include <vector>

namespace ft {

enum class Backend { kLibsumo, kTraci };

/// "libsumo" or "traci"; @throws InputError otherwise.
Backend ParseBackend(const std::string& name);
const char* BackendName(Backend backend);

class Session {
 public:
  virtual ~Session() = default;

  /// Starts (or reloads) a simulation with SUMO options `args` (no binary name).
  virtual void Load(const std::vector<std::string>& args) = 0;
  virtual void Step() = 0;
  virtual void Close() = 0;

  virtual double Time() = 0;                 ///< s
  virtual int MinExpectedVehicles() = 0;     ///< running + waiting to depart
  virtual int DepartedThisStep() = 0;
  virtual std::vector<std::string> ArrivedThisStep() = 0;
  virtual int RunningVehicles() = 0;
  virtual std::string SumoVersion() = 0;

  virtual std::vector<std::string> FindRoute(const std::string& from, const std::string& to) = 0;
  virtual void AddRoute(const std::string& id, const std::vector<std::string>& edges) = 0;
  /// Copies SUMO's default car type to `id` with the given length and width (m).
  virtual void AddVehicleType(const std::string& id, double length, double width) = 0;
  /// Inserts a vehicle now, on lane `lane` at `pos` m along the route's first edge, standing still.
  virtual void AddVehicle(const std::string& id, const std::string& route, const std::string& type, int lane,
                          double pos) = 0;
  virtual void SetMaxSpeed(const std::string& id, double speed) = 0;
};

/// @throws InputError when the backend was not built.
std::unique_ptr<Session> CreateSession(Backend backend);

}  // namespace ft
