#pragma once
// The one door to SUMO. Every SUMO call in FrenetTrack goes through a Session, from one thread; SUMO's
// exceptions come out as RuntimeFailure with the call, the object (vehicle, lane, route) and the
// simulation time. Backends: libsumo in-process (default) and libtraci over a socket to a `sumo` or
// `sumo-gui` process that the session spawns on loopback (or to a server already running at host:port).

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ft {

enum class Backend { kLibsumo, kTraci };

/// "libsumo" or "traci"; @throws InputError otherwise.
Backend ParseBackend(const std::string& name);
const char* BackendName(Backend backend);

struct SessionOptions {
  Backend backend = Backend::kLibsumo;
  bool gui = false;          ///< traci only: spawn sumo-gui (--start --quit-on-end)
  std::string server;        ///< traci only: "host:port" of a running server; empty = spawn one
  std::string binary;        ///< override of "sumo" / "sumo-gui"
  /// SUMO's warnings and errors also go to this file (--error-log); empty = a temporary file of the
  /// session's. Not used with `server` (that SUMO was started by someone else).
  std::string log_file;
  /// SUMO also prints its warnings to stderr (`run --verbose`); by default they go to the log only, and
  /// the summary counts them by kind.
  bool warnings_to_terminal = false;
};

/// A vehicle near the ego, as SUMO reports it (front bumper position, navigational angle).
struct NearbyVehicle {
  std::string id;
  double x = 0.0, y = 0.0;  ///< m, front bumper centre
  double angle_deg = 0.0;   ///< SUMO angle: 0 = north, clockwise
  double speed = 0.0;       ///< m/s
  double length = 0.0, width = 0.0;
  std::string lane;
  std::string road;       ///< edge id (":junction_..." on a junction)
  double lane_pos = 0.0;  ///< m along the lane, front bumper, in SUMO's lane length
  double lane_pos_lat = 0.0;  ///< m left of the lane's centre line (GetVehicle only)
};

/// A link from a lane's end into a junction, with its state now (SUMO's link state letter: G/g/y/r/u/M/m/s/...).
struct LaneLink {
  std::string to_lane;   ///< the lane after the junction
  std::string via_lane;  ///< the first internal lane ("" when none)
  char state = 'O';
  bool has_prio = false;  ///< a major link
  bool is_open = false;   ///< SUMO's own verdict: a vehicle could enter now
  bool has_foe = false;   ///< a foe is approaching on a conflicting link
};

/// A lane as SUMO holds it: its centre line (x, y, z; the copy SUMO loaded, so thinned) and its length,
/// the unit of lane positions.
struct LaneGeometry {
  std::vector<std::array<double, 3>> shape;
  double length = 0.0;  ///< m
};

struct VehicleTypeSpec {
  std::string id;
  double length = 4.5, width = 1.8, min_gap = 2.5;
  double max_speed = 70.0;     ///< m/s; high so SUMO never clamps the remote-controlled ego
  double speed_factor = 1.0;  ///< times the lane limit; a remote-controlled ego needs more (EgoSpeedFactor)
  std::string color = "255,40,40";
};

class Session {
 public:
  virtual ~Session() = default;

  /// Starts (first call) or reloads a simulation with SUMO options `args` (no binary name).
  virtual void Load(const std::vector<std::string>& args) = 0;
  /// More warnings than this in one simulation (from the next Load on) stop it with a RuntimeFailure: a
  /// flood means something is badly wrong, and would bury everything else on the terminal. 0 = no limit;
  /// the default is 1000 (a scenario's max_sumo_warnings).
  virtual void SetWarningLimit(long limit) = 0;
  /// SUMO's warnings since the last Load, counted by kind (WarningKind); empty for a server's SUMO.
  /// Complete once Close() has returned: while SUMO runs, its buffered log may hold the latest back.
  virtual std::map<std::string, long> WarningCounts() = 0;
  virtual void Step() = 0;
  /// Ends the simulation (and the spawned process, waited for). Safe to call twice.
  virtual void Close() = 0;
  virtual Backend backend() const = 0;
  /// True once the SUMO process this session spawned (libtraci) has ended on its own, as an assertion or
  /// a crash ends it: what failed was SUMO, not the call. Always false for libsumo, whose SUMO is this
  /// process, and for a server started by someone else.
  virtual bool SumoDied() = 0;

  virtual double Time() = 0;  ///< s
  virtual int MinExpectedVehicles() = 0;
  virtual int DepartedThisStep() = 0;
  virtual std::vector<std::string> ArrivedThisStep() = 0;
  virtual std::vector<std::string> CollidingThisStep() = 0;
  virtual int RunningVehicles() = 0;
  /// "SUMO X.Y.Z" as the running SUMO says (a TraCI server may be another release than the one linked);
  /// known from the first Load on, also after Close.
  virtual std::string SumoVersion() = 0;

  virtual std::vector<std::string> FindRoute(const std::string& from, const std::string& to) = 0;
  virtual void AddRoute(const std::string& id, const std::vector<std::string>& edges) = 0;
  virtual void AddVehicleType(const VehicleTypeSpec& type) = 0;
  /// Inserts a vehicle now on lane `lane` at `pos` m along the route's first edge, at `speed` m/s.
  virtual void AddVehicle(const std::string& id, const std::string& route, const std::string& type, int lane,
                          double pos, double speed) = 0;
  virtual bool HasVehicle(const std::string& id) = 0;
  /// Takes a vehicle out of the simulation at once (vaporised: no arrival statistics).
  virtual void RemoveVehicle(const std::string& id) = 0;
  virtual void SetMaxSpeed(const std::string& id, double speed) = 0;
  virtual void SetSpeedMode(const std::string& id, int mode) = 0;
  virtual void SetLaneChangeMode(const std::string& id, int mode) = 0;
  /// Places the vehicle's FRONT BUMPER at (x, y) with SUMO angle `angle_deg` for the next step.
  /// `match_threshold` (m) bounds SUMO's search for the lane; small is fast.
  virtual void MoveToXY(const std::string& id, const std::string& edge, int lane, double x, double y,
                        double angle_deg, int keep_route, double match_threshold) = 0;
  /// Whether this SUMO can place a vehicle by lane (PlaceOnLane): Vehicle::setLateralLanePosition came
  /// with SUMO 1.17. False for Debian's 1.15, where moveToXY is the only way.
  virtual bool PlacesByLane() const = 0;
  /// Puts the vehicle now (not at the next step) on `lane` at `pos` m along it, `pos_lat` m left of its
  /// centre line: SUMO's moveTo then setLateralLanePosition, with no map search. The lane must be on the
  /// vehicle's route (a junction lane: between two consecutive route edges).
  /// @throws RuntimeFailure where !PlacesByLane(), or as SUMO refuses.
  virtual void PlaceOnLane(const std::string& id, const std::string& lane, double pos, double pos_lat) = 0;
  /// Sets the vehicle's offset from its lane's centre line now (m, left positive), where it is: no
  /// re-insertion, so its approach at the links ahead stays registered. SUMO's x, y follow at its next step.
  /// @throws RuntimeFailure where !PlacesByLane(), or as SUMO refuses.
  virtual void SetLateralLanePosition(const std::string& id, double pos_lat) = 0;
  virtual LaneGeometry GetLaneGeometry(const std::string& lane) = 0;
  virtual void SetPreviousSpeed(const std::string& id, double speed, double accel) = 0;
  virtual void SetSpeed(const std::string& id, double speed) = 0;
  /// Position (front bumper), angle and speed of one vehicle.
  virtual NearbyVehicle GetVehicle(const std::string& id) = 0;
  /// Subscribes to the vehicles within `range` m of `ego` (one round trip per step with libtraci).
  virtual void SubscribeNearby(const std::string& ego, double range) = 0;
  /// The subscribed vehicles after the last step, the ego excluded; the ego's own entry goes to `self`.
  virtual std::vector<NearbyVehicle> Nearby(const std::string& ego, NearbyVehicle* self) = 0;
  std::vector<NearbyVehicle> Nearby(const std::string& ego) { return Nearby(ego, nullptr); }
  /// The links leaving `lane` (a normal lane), for right of way and traffic lights.
  virtual std::vector<LaneLink> LaneLinks(const std::string& lane) = 0;
  /// The links from normal lanes ahead of `vehicle` on its route, as SUMO judges them for that vehicle (its
  /// length, impatience, deceleration and waiting time; LaneLinks judges for a default car); empty where
  /// the SUMO built against cannot say (1.15), so callers fall back to LaneLinks.
  virtual std::vector<LaneLink> NextLinks(const std::string& vehicle) = 0;
  /// The junction lanes that cross or merge with junction lane `lane`.
  virtual std::vector<std::string> InternalFoes(const std::string& lane) = 0;
  /// The edge after the one a vehicle is on, by its route ("" at its route's end).
  virtual std::string NextEdge(const std::string& vehicle) = 0;
  /// Replaces the vehicle's route; the first edge must be the one it is on.
  virtual void SetRoute(const std::string& id, const std::vector<std::string>& edges) = 0;
  /// Socket round trips since the session started (0 for libsumo).
  virtual long RoundTrips() const = 0;

  // sumo-gui (traci with gui, or libsumo under a GUI build).
  virtual void GuiTrack(const std::string& vehicle) = 0;
  virtual void GuiZoom(double zoom) = 0;
  virtual void GuiScreenshot(const std::string& file, int width, int height) = 0;
  virtual void AddPolygon(const std::string& id, const std::vector<std::pair<double, double>>& shape,
                          const std::string& color, double line_width) = 0;
  virtual void SetColor(const std::string& vehicle, int r, int g, int b) = 0;
  /// SUMO's own network -> lon/lat conversion (for checking ours).
  virtual std::pair<double, double> ConvertGeo(double x, double y) = 0;
};

/// After a failed call: when SumoDied(), closes what is left of the session (the next Load starts a new
/// SUMO) and returns true; otherwise false, and the failure is the caller's to report.
bool RecoverFromDeadSumo(Session& session);

/// @throws InputError for a bad option combination (e.g. --gui with libsumo).
std::unique_ptr<Session> CreateSession(const SessionOptions& options);
inline std::unique_ptr<Session> CreateSession(Backend backend) {
  SessionOptions o;
  o.backend = backend;
  return CreateSession(o);
}

}  // namespace ft
