#include "plugin/scenario/scenario.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.h"
#include "common/math.h"
#include "plugin/scenario/gps_track.h"
#include "plugin/scenario/net_file.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/scenario/yaml_reader.h"
#include "policy/controller_factory.h"
#include "policy/controller_registry.h"

namespace ft {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::filesystem::path Resolve(const std::filesystem::path& scenario_file, const std::string& relative) {
  const std::filesystem::path p(relative);
  return (p.is_absolute() ? p : scenario_file.parent_path() / p).lexically_normal();
}

void ReadVehicle(YamlMap& m, VehicleParams* v) {
  v->wheelbase = m.Number("wheelbase", 0.5, 20.0).value_or(v->wheelbase);
  v->length = m.Number("length", 0.5, 30.0).value_or(v->length);
  v->width = m.Number("width", 0.3, 5.0).value_or(v->width);
  v->max_steer = m.Number("max_steer", 0.01, kPi / 2 - 0.01).value_or(v->max_steer);
  v->max_steer_rate = m.Number("max_steer_rate", 0.01, 10.0).value_or(v->max_steer_rate);
  v->max_accel = m.Number("max_accel", 0.1, 20.0).value_or(v->max_accel);
  v->max_decel = m.Number("max_decel", 0.1, 20.0).value_or(v->max_decel);
  v->max_lat_accel = m.Number("max_lat_accel", 0.1, 20.0).value_or(v->max_lat_accel);
  m.Finish();
  if (v->wheelbase >= v->length) {
    throw InputError(m.Where("wheelbase") + ": expected less than ego.vehicle.length (" +
                     std::to_string(v->length) + " m), got " + std::to_string(v->wheelbase));
  }
}

void ReadEgo(YamlMap& m, const std::filesystem::path& scenario_file, EgoSpec* ego) {
  if (m.IsMap("route")) {
    auto route = m.Map("route");
    auto random = route->Map("random");
    if (!random) throw InputError(route->Where("random") + ": expected a list of edge ids or {random: {min_length: M}}");
    RandomRouteSpec spec;
    spec.min_length = random->Number("min_length", 1.0, 1e6).value_or(spec.min_length);
    spec.prefer_curved = random->Bool("prefer_curved").value_or(false);
    random->Finish();
    route->Finish();
    ego->random_route = spec;
  } else if (auto route = m.StringList("route")) {
    ego->route = *route;
  }
  if (auto track = m.String("track")) ego->track = Resolve(scenario_file, *track);
  ego->from = m.String("from").value_or("");
  ego->to = m.String("to").value_or("");
  ego->lane = static_cast<int>(m.Integer("lane", 0, 64).value_or(-1));  // -1: the rightmost the ego may use
  ego->lane_auto = ego->lane < 0;
  ego->depart_pos = m.Number("depart_pos", 0.0, kInf).value_or(0.0);
  ego->speed = m.Number("speed", 0.0, 70.0).value_or(ego->speed);
  if (auto vehicle = m.Map("vehicle")) ReadVehicle(*vehicle, &ego->vehicle);
  ego->plant = ReadPlant(m).value_or(ego->plant);
  if (auto actuator = m.Map("actuator")) {
    ego->actuator.lag = actuator->Number("lag", 0.0, 5.0).value_or(ego->actuator.lag);
    ego->actuator.delay = actuator->Number("delay", 0.0, 5.0).value_or(ego->actuator.delay);
    actuator->Finish();
  }
  m.Finish();

  const bool has_route = m.Has("route");
  const bool has_from_to = !ego->from.empty() || !ego->to.empty();
  const bool has_track = !ego->track.empty();
  if (static_cast<int>(has_route) + static_cast<int>(has_from_to) + static_cast<int>(has_track) != 1) {
    throw InputError(m.Where("route") +
                     ": expected one of ego.route (a list of edge ids), ego.from + ego.to, or ego.track (a GPS track)");
  }
  if (has_route && ego->route.empty() && !ego->random_route) throw InputError(m.Where("route") + ": expected at least one edge id");
  if (has_from_to && (ego->from.empty() || ego->to.empty())) {
    throw InputError(m.Where(ego->from.empty() ? "from" : "to") + ": expected both ego.from and ego.to");
  }
}

void CheckRouteAgainstNet(const Scenario& s, const NetFile& net) {
  const std::string file = s.file.string();
  const auto check_edge = [&](const std::string& key, const std::string& id) -> const NetEdge& {
    const NetEdge* edge = net.FindEdge(id);
    if (edge == nullptr) {
      throw InputError(file + ": " + key + ": edge '" + id + "' is not in the net " + s.net.string());
    }
    if (edge->internal()) {
      throw InputError(file + ": " + key + ": edge '" + id + "' is a junction-internal edge; expected a normal edge");
    }
    return *edge;
  };
  const EgoSpec& ego = s.ego;
  const NetEdge* first = nullptr;
  if (!ego.route.empty()) {
    for (size_t i = 0; i < ego.route.size(); ++i) {
      const NetEdge& edge = check_edge("ego.route[" + std::to_string(i) + "]", ego.route[i]);
      if (i == 0) first = &edge;
      if (i > 0 && !net.Connected(ego.route[i - 1], ego.route[i])) {
        throw InputError(file + ": ego.route: edges '" + ego.route[i - 1] + "' and '" + ego.route[i] +
                         "' are not connected in the net " + s.net.string());
      }
    }
  } else {
    first = &check_edge("ego.from", ego.from);
    check_edge("ego.to", ego.to);
    if (!net.Reachable(ego.from, ego.to)) {
      throw InputError(file + ": ego.to: edge '" + ego.to + "' cannot be reached from ego.from '" + ego.from +
                       "' in the net " + s.net.string());
    }
  }
  if (ego.lane >= static_cast<int>(first->lanes.size())) {
    throw InputError(file + ": ego.lane: expected a lane index below " + std::to_string(first->lanes.size()) +
                     " (lanes of edge '" + first->id + "'), got " + std::to_string(ego.lane));
  }
  const double length = first->lanes[static_cast<size_t>(ego.lane)].length;
  if (ego.depart_pos > length) {
    throw InputError(file + ": ego.depart_pos: expected at most the length of edge '" + first->id + "' (" +
                     std::to_string(length) + " m), got " + std::to_string(ego.depart_pos));
  }
}

void CheckRouteFile(const std::string& scenario_file, const std::string& key, const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(scenario_file + ": " + key + ": file not found: " + path.string());
  }
  const std::string where = scenario_file + ": " + key + ": " + path.string() + ": ";
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  if (!parsed) {
    throw InputError(where + "not a readable XML file (" + parsed.description() + ")");
  }
  if (!doc.child("routes")) throw InputError(where + "not a SUMO route file (no <routes> root element)");
  for (const pugi::xml_node v : doc.child("routes").children()) {
    if (std::string(v.attribute("id").value()) == "ego") {
      throw InputError(where + "the id 'ego' is reserved for FrenetTrack's ego vehicle");
    }
  }
}

// The ego's route and lane from its track, random draw or automatic lane, checked against the net.
void ResolveEgo(Scenario* s, const NetFile& net_file, bool depart_pos_given, const std::string& key) {
  const std::string file = s->file.string();
  if (!s->ego.track.empty()) {
    const TrackMatch m = MatchGpsTrack(net_file, s->ego.track, file + ": " + key + ".track");
    s->ego.route = m.route;
    s->ego.lane = m.lane;
    if (!depart_pos_given) s->ego.depart_pos = m.depart_pos;
  }
  if (s->ego.random_route) {
    s->ResolveRoute(net_file, s->seed);
  } else if (s->ego.lane_auto) {
    // Lane 0 of a real net is often a sidewalk or a bus lane: take the rightmost a passenger car may use.
    const std::string& first = s->ego.route.empty() ? s->ego.from : s->ego.route.front();
    const NetEdge* e = net_file.FindEdge(first);
    s->ego.lane = e != nullptr ? RightmostAllowedLane(*e) : 0;
  }
  CheckRouteAgainstNet(*s, net_file);
}

// The simulation's keys: step, duration, seed, SUMO's options, criteria and the controller to drive with.
void ReadSimulation(YamlMap& top, const std::string& file, Scenario* out) {
  Scenario& s = *out;
  s.step_length = top.Number("step_length", 0.001, 1.0).value_or(s.step_length);
  s.duration = top.Number("duration", 0.001, 86400.0);
  s.seed = static_cast<std::uint64_t>(top.Integer("seed", 0, 2147483647).value_or(1));
  s.lateral_resolution = top.Number("lateral_resolution", 0.0, 10.0).value_or(s.lateral_resolution);
  s.sumo_shape_tolerance = top.Number("sumo_shape_tolerance", 0.0, 1.0).value_or(s.sumo_shape_tolerance);
  s.max_sumo_warnings = top.Integer("max_sumo_warnings", 0, 1000000000).value_or(s.max_sumo_warnings);
  if (auto reference = top.Map("reference")) {
    s.reference_shape.max_deviation =
        reference->Number("max_deviation", kMinCorridor, 5.0).value_or(s.reference_shape.max_deviation);
    s.reference_shape.margin = reference->Number("margin", 0.0, 2.0).value_or(s.reference_shape.margin);
    reference->Finish();
  }
  if (auto args = top.StringList("sumo_args")) {
    for (const std::string& arg : *args) {
      if (IsReservedSumoOption(arg)) {
        throw InputError(file + ": sumo_args: '" + arg + "' is set by FrenetTrack itself; use the scenario key instead");
      }
    }
    s.sumo_args = *args;
    s.TimeToTeleport();  // a bad value is the file's error now, not the episode's later
  }
  if (auto criteria = top.Map("criteria")) s.criteria = ReadCriteria(*criteria);
  if (auto controller = top.String("controller")) {
    const auto& names = ControllerNames();
    if (std::find(names.begin(), names.end(), *controller) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(top.Where("controller") + ": expected one of " + known + ", got '" + *controller + "'");
    }
    s.controller = *controller;
  }
  if (top.IsMap("shield")) {
    YamlMap m = *top.Map("shield");
    ShieldParams p;
    p.horizon = m.Number("horizon", 0.1, 10.0).value_or(p.horizon);
    p.hold = m.Number("hold", 0.0, 10.0).value_or(p.hold);
    p.margin = m.Number("margin", -2.0, 2.0).value_or(p.margin);
    p.return_after = m.Number("return_after", 0.0, 60.0).value_or(p.return_after);
    p.ttc = m.Number("ttc", 0.0, 60.0).value_or(p.ttc);
    p.min_gap = m.Number("min_gap", 0.0, 100.0).value_or(p.min_gap);
    if (auto fallback = m.String("fallback")) {
      const ControllerInfo* info = ControllerRegistry::Global().Find(*fallback);
      if (info == nullptr || info->learned()) {
        std::string known;
        for (const std::string& n : ControllerNames()) {
          if (!ControllerRegistry::Global().Get(n).learned()) known += (known.empty() ? "" : ", ") + n;
        }
        throw InputError(m.Where("fallback") + ": expected a classic controller (" + known + "), got '" + *fallback + "'");
      }
      p.fallback = *fallback;
    }
    m.Finish();
    s.shield = p;
  } else if (top.Has("shield")) {
    const std::optional<std::string> text = top.IsList("shield") ? std::nullopt : top.String("shield");
    if (!text || (*text != "true" && *text != "false")) {
      throw InputError(top.Where("shield") + ": expected true, false or a map of settings (horizon, hold, margin, "
                       "return_after, ttc, min_gap, fallback)" + (text ? ", got '" + *text + "'" : ""));
    }
    if (*text == "true") s.shield = ShieldParams{};
  }
  if (auto policy = top.String("policy")) {
    s.policy = Resolve(s.file, *policy);
    std::error_code pec;
    if (!std::filesystem::is_regular_file(s.policy, pec)) {
      throw InputError(file + ": policy: file not found: " + s.policy.string());
    }
  }
}

// Checks the ego (or every ego of `egos:`) against the net: routes drawn or checked, lanes, departure.
void ResolveEgos(const std::string& file, bool ego_given, bool ego_depart_pos_given, const std::vector<bool>& depart_given,
                 long long ego_count, Scenario* out) {
  Scenario& s = *out;
  const bool ego = ego_given;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.net, ec)) {
    throw InputError(file + ": net: file not found: " + s.net.string());
  }
  const NetFile net_file = NetFile::Load(s.net);
  if (ego) ResolveEgo(&s, net_file, ego_depart_pos_given, "ego");
  for (size_t i = 0; i < s.egos.size(); ++i) {
    Scenario one = s;  // each entry checked as the scenario's ego
    one.ego = s.egos[i];
    ResolveEgo(&one, net_file, depart_given[i], "egos[" + std::to_string(i) + "]");
    s.egos[i] = one.ego;
    if (i == 0 && !ego) {  // `ego` is the list's first entry
      s.ego = one.ego;
      s.route_seed = one.route_seed;
    }
  }
  // A count: copies of `ego` as resolved (each copy would draw the same route again).
  if (ego_count > 0) s.egos.assign(static_cast<size_t>(ego_count), s.ego);
}

}  // namespace

std::optional<VehicleModel::Kind> ReadPlant(YamlMap& m) {
  const auto name = m.String("plant");
  if (!name) return std::nullopt;
  const auto kind = ParsePlant(*name);
  if (!kind) throw InputError(m.Where("plant") + ": expected kinematic or dynamic, got '" + *name + "'");
  return kind;
}

std::string RefusalReason(const std::string& error) {
  static const std::pair<const char*, const char*> kReasons[] = {
      {"U-turn", "making a U-turn"},
      {"apart where they should join", "with a gap between lanes"},
      {"leaves the lane by", "with a corner easing would take beyond its bound"},
      {"stays sharper than radius", "with a corner sharper than the reference allows after easing"},
      {"too short for the lane change", "with a lane change squeezed into too short an edge"},
      {"turns back on itself", "with lanes that turn back on themselves"},
      {"connects to edge", "with edges whose lanes do not connect"}};
  for (const auto& [needle, reason] : kReasons) {
    if (error.find(needle) != std::string::npos) return std::string("refused by the reference builder, ") + reason;
  }
  return "refused by the reference builder";
}

double Scenario::TimeToTeleport() const {
  double value = 300.0;  // SUMO's default
  for (size_t i = 0; i < sumo_args.size(); ++i) {
    const std::string& a = sumo_args[i];
    std::string text;
    if (a == "--time-to-teleport" && i + 1 < sumo_args.size()) text = sumo_args[i + 1];
    else if (a.rfind("--time-to-teleport=", 0) == 0) text = a.substr(19);
    else continue;
    try {
      value = std::stod(text);
    } catch (const std::exception&) {
      throw InputError(file.string() + ": sumo_args: --time-to-teleport expects seconds, got '" + text + "'");
    }
  }
  return value;
}

bool IsReservedSumoOption(const std::string& arg) {
  static const char* const kReserved[] = {
      "n", "net-file", "r", "route-files", "seed", "step-length", "c", "configuration-file", "remote-port",
      "begin", "b", "end", "e", "collision.action", "collision.check-junctions", "collision.mingap-factor",
      "lateral-resolution", "num-clients", "load-state", "save-state.times", "random"};
  if (arg.size() < 2 || arg[0] != '-') return false;
  std::string name = arg.substr(arg[1] == '-' ? 2 : 1);
  name = name.substr(0, name.find('='));
  for (const char* reserved : kReserved) {
    if (name == reserved) return true;
  }
  return false;
}

Scenario Scenario::Load(const std::filesystem::path& path) {
  Scenario s;
  s.file = path.lexically_normal();
  const std::string file = s.file.string();
  YamlMap top = YamlMap::LoadFile(s.file);

  const auto net = top.String("net");
  if (!net) throw InputError(file + ": net: required key missing (a .net.xml path)");
  s.net = Resolve(s.file, *net);
  if (auto traffic = top.Map("traffic")) {
    TrafficSpec t;
    t.density = traffic->Number("density", 0.0, 200.0).value_or(t.density);
    traffic->Finish();
    s.traffic = t;
  }
  if (auto routes = top.StringList("routes")) {
    for (size_t i = 0; i < routes->size(); ++i) {
      s.routes.push_back(Resolve(s.file, (*routes)[i]));
      CheckRouteFile(file, "routes[" + std::to_string(i) + "]", s.routes.back());
    }
  }
  std::optional<std::vector<YamlMap>> ego_list;
  long long ego_count = 0;
  if (top.IsList("egos")) {
    ego_list = top.MapList("egos");
  } else if (top.Has("egos")) {
    ego_count = *top.Integer("egos", 1, 256);
  }
  auto ego = top.Map("ego");
  const bool ego_depart_pos_given = ego && ego->Has("depart_pos");
  if (!ego && !ego_list) throw InputError(file + ": ego: required key missing (with ego.route or ego.from + ego.to)");
  ReadSimulation(top, file, &s);
  if (ego) ReadEgo(*ego, s.file, &s.ego);
  std::vector<bool> depart_given;
  if (ego_list) {
    for (YamlMap& entry : *ego_list) {
      depart_given.push_back(entry.Has("depart_pos"));
      EgoSpec spec;
      ReadEgo(entry, s.file, &spec);
      s.egos.push_back(spec);
    }
  }
  top.Finish();

  ResolveEgos(file, ego.has_value(), ego_depart_pos_given, depart_given, ego_count, &s);
  return s;
}


void Scenario::ResolveRoute(const NetFile& net_file, std::uint64_t route_for, RouteReference* reference) {
  if (!ego.random_route || (route_seed == route_for && !ego.route.empty())) return;
  const auto drivable = [&](const std::vector<std::string>& route) -> std::string {
    const NetEdge* first = net_file.FindEdge(route.front());
    const int lane = ego.lane_auto ? RightmostAllowedLane(*first) : ego.lane;
    if (lane >= static_cast<int>(first->lanes.size())) return "with too few lanes on the first edge for ego.lane";
    if (ego.depart_pos > first->lanes[static_cast<size_t>(lane)].length) return "with a first edge shorter than ego.depart_pos";
    try {
      RouteReference built = BuildRouteReference(net_file, route, lane, ego.depart_pos, "", ReferenceFor(ego));
      if (reference != nullptr) *reference = std::move(built);
    } catch (const InputError& e) {
      return RefusalReason(e.what());  // a corner that cannot be eased, a gap: draw again
    }
    return "";
  };
  ego.route = DrawRoute(net_file, *ego.random_route, route_for, file.string() + ": ego.route.random", drivable);
  if (ego.lane_auto) ego.lane = RightmostAllowedLane(*net_file.FindEdge(ego.route.front()));
  route_seed = route_for;
}

}  // namespace ft
