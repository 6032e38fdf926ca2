#include "plugin/scenario/net_draw.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/format.h"
#include "common/parse.h"

namespace ft {
namespace {

constexpr double kMinStartLength = 20.0;  // m: room for the ego (or a car) to be inserted on the first edge

// std::mt19937_64 is specified bit for bit; the standard distributions are not, so draw by hand.
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// The passenger graph of a net: normal edges a car may use and their successors without U-turns.
class Graph {
 public:
  explicit Graph(const NetFile& net) {
    for (const NetEdge* e : net.NormalEdges()) {
      if (e->function != "") continue;
      const int lane = RightmostAllowedLane(*e);
      if (!e->lanes[static_cast<size_t>(lane)].Allows("passenger")) continue;
      Node n;
      n.edge = e;
      n.length = e->lanes[static_cast<size_t>(lane)].length;
      n.lanes = static_cast<int>(std::count_if(e->lanes.begin(), e->lanes.end(),
                                               [](const NetLane& l) { return l.Allows("passenger"); }));
      double turn = 0.0;
      const auto& sh = e->lanes[static_cast<size_t>(lane)].shape;
      for (size_t i = 2; i < sh.size(); ++i) {
        const double ax = sh[i - 1].first - sh[i - 2].first, ay = sh[i - 1].second - sh[i - 2].second;
        const double bx = sh[i].first - sh[i - 1].first, by = sh[i].second - sh[i - 1].second;
        turn += std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
      }
      n.turn_per_m = n.length > 1.0 ? turn / n.length : 0.0;
      index_[e->id] = static_cast<int>(nodes_.size());
      nodes_.push_back(n);
    }
    std::set<std::pair<int, int>> seen;
    for (const NetConnection& c : net.connections()) {
      if (c.dir == "t" || c.dir == "T") continue;
      const auto from = index_.find(c.from), to = index_.find(c.to);
      if (from == index_.end() || to == index_.end() || from->second == to->second) continue;
      const NetEdge& fe = *nodes_[static_cast<size_t>(from->second)].edge;
      const NetEdge& te = *nodes_[static_cast<size_t>(to->second)].edge;
      if (c.from_lane < 0 || c.from_lane >= static_cast<int>(fe.lanes.size()) || c.to_lane < 0 ||
          c.to_lane >= static_cast<int>(te.lanes.size()))
        continue;
      if (!fe.lanes[static_cast<size_t>(c.from_lane)].Allows("passenger") ||
          !te.lanes[static_cast<size_t>(c.to_lane)].Allows("passenger"))
        continue;
      if (seen.emplace(from->second, to->second).second) {
        nodes_[static_cast<size_t>(from->second)].next.push_back(to->second);
      }
    }
  }

  struct Node {
    const NetEdge* edge = nullptr;
    double length = 0.0;      // m, rightmost passenger lane
    int lanes = 1;            // passenger lanes
    double turn_per_m = 0.0;  // rad/m along the lane's shape
    std::vector<int> next;
  };
  const std::vector<Node>& nodes() const { return nodes_; }
  /// km of lane a passenger car may use (traffic densities are per this).
  double LaneKm() const {
    double km = 0.0;
    for (const Node& n : nodes_) km += n.length * n.lanes / 1000.0;
    return km;
  }

  enum class WalkEnd { kDone, kNoStart, kDeadEnd, kTooManyEdges };

  // A random walk from a random start until `length` m (or, for `stop_at_dead_end`, the first dead end or
  // an edge it would have to revisit). Empty when it failed, `end` saying why.
  std::vector<int> Walk(std::mt19937_64& rng, double length, bool curved, bool stop_at_dead_end,
                        WalkEnd* end = nullptr) const {
    WalkEnd ignored;
    WalkEnd& why = end != nullptr ? *end : ignored;
    why = WalkEnd::kDone;
    const auto weight = [&](int k) {
      return curved ? 1.0 + 200.0 * nodes_[static_cast<size_t>(k)].turn_per_m : 1.0;
    };
    const int start = PickStart(rng, curved);
    if (start < 0) {
      why = WalkEnd::kNoStart;
      return {};
    }
    std::vector<int> route{start};
    std::set<int> used{start};
    double total = nodes_[static_cast<size_t>(start)].length;
    while (total < length && route.size() < 2000) {
      const auto& next = nodes_[static_cast<size_t>(route.back())].next;
      std::vector<int> fresh;
      for (const int k : next) {
        if (!used.count(k)) fresh.push_back(k);
      }
      const std::vector<int>& pool = fresh.empty() && !stop_at_dead_end ? next : fresh;
      if (pool.empty()) {
        if (stop_at_dead_end) return route;
        why = WalkEnd::kDeadEnd;
        return {};
      }
      double sum = 0.0;
      for (const int k : pool) sum += weight(k);
      double pick = Uniform(rng) * sum;
      int chosen = pool.back();
      for (const int k : pool) {
        pick -= weight(k);
        if (pick < 0.0) {
          chosen = k;
          break;
        }
      }
      route.push_back(chosen);
      used.insert(chosen);
      total += nodes_[static_cast<size_t>(chosen)].length;
    }
    if (total >= length || stop_at_dead_end) return route;
    why = WalkEnd::kTooManyEdges;
    return {};
  }

  // A start edge, each alike (by length, a net's few long edges would make most routes), weighted
  // towards curved edges when asked.
  int PickStart(std::mt19937_64& rng, bool curved) const {
    double sum = 0.0;
    for (const Node& n : nodes_) sum += StartWeight(n, curved);
    if (sum <= 0.0) return -1;
    double pick = Uniform(rng) * sum;
    for (size_t k = 0; k < nodes_.size(); ++k) {
      pick -= StartWeight(nodes_[k], curved);
      if (pick < 0.0) return static_cast<int>(k);
    }
    for (size_t k = nodes_.size(); k-- > 0;) {
      if (StartWeight(nodes_[k], curved) > 0.0) return static_cast<int>(k);
    }
    return -1;
  }

 private:
  static double StartWeight(const Node& n, bool curved) {
    if (n.length < kMinStartLength || n.next.empty()) return 0.0;
    return curved ? 1.0 + 200.0 * n.turn_per_m : 1.0;
  }

  std::vector<Node> nodes_;
  std::map<std::string, int> index_;
};

std::vector<std::string> Ids(const Graph& g, const std::vector<int>& walk) {
  std::vector<std::string> ids;
  for (const int k : walk) ids.push_back(g.nodes()[static_cast<size_t>(k)].edge->id);
  return ids;
}

}  // namespace

int RightmostAllowedLane(const NetEdge& edge, const std::string& vclass) {
  for (const NetLane& l : edge.lanes) {
    if (l.Allows(vclass)) return l.index;
  }
  return 0;
}

std::vector<std::string> DrawRoute(const NetFile& net, const RandomRouteSpec& spec, std::uint64_t seed,
                                   const std::string& where, const RouteCheck& drivable) {
  const Graph g(net);
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 0x5EED);
  constexpr int kWalks = 3000, kChecks = 60;
  int checks = 0, walks = 0, dead_ends = 0, too_long = 0;
  std::map<std::string, int> refused;
  for (; walks < kWalks && checks < kChecks; ++walks) {
    Graph::WalkEnd end = Graph::WalkEnd::kDone;
    const std::vector<int> route = g.Walk(rng, spec.min_length, spec.prefer_curved, false, &end);
    if (end == Graph::WalkEnd::kNoStart) {
      throw InputError(where + ": expected a net with a lane a passenger car may use, at least " +
                       Fixed(kMinStartLength, 0) + " m long and leading on; " + std::to_string(net.NormalEdges().size()) +
                       " edges, none such (lanes that allow only other classes do not count)");
    }
    dead_ends += end == Graph::WalkEnd::kDeadEnd;
    too_long += end == Graph::WalkEnd::kTooManyEdges;
    if (route.empty()) continue;
    ++checks;
    const std::vector<std::string> ids = Ids(g, route);
    const std::string why = drivable(ids);
    if (why.empty()) return ids;
    ++refused[why];
  }
  std::string reasons;
  for (const auto& [why, count] : refused) reasons += (reasons.empty() ? ": " : ", ") + std::to_string(count) + " " + why;
  std::string walked = std::to_string(walks) + " random walks";
  if (dead_ends > 0) walked += ", " + std::to_string(dead_ends) + " reaching a dead end before " + Fixed(spec.min_length, 0) + " m";
  if (too_long > 0) walked += ", " + std::to_string(too_long) + " of 2000 edges still shorter";
  throw InputError(where + ": expected a net with a drivable route of at least " + Fixed(spec.min_length, 0) +
                   " m for a passenger car; none found (" + walked + "; " + std::to_string(checks) +
                   " candidate routes" + reasons + "); lower min_length, or give ego.route");
}

double PassengerLaneKm(const NetFile& net) { return Graph(net).LaneKm(); }

long WriteTraffic(const NetFile& net, const TrafficSpec& spec, std::uint64_t seed, double horizon,
                  const std::filesystem::path& out) {
  const Graph g(net);
  std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ull + 0x7AFF1C);
  const long initial = std::lround(spec.density * g.LaneKm());

  struct Trip {
    double depart;
    std::vector<int> route;
  };
  std::vector<Trip> trips;
  const auto trip = [&]() {
    for (int attempt = 0; attempt < 50; ++attempt) {
      std::vector<int> r = g.Walk(rng, 200.0 + 1300.0 * Uniform(rng), false, true);
      if (!r.empty() && g.nodes()[static_cast<size_t>(r.front())].edge->id != spec.keep_clear) return r;
    }
    return std::vector<int>{};
  };
  double trip_time = 0.0;
  for (long i = 0; i < initial; ++i) {
    std::vector<int> r = trip();
    if (r.empty()) break;
    double t = 0.0;
    for (const int k : r) {
      const auto& n = g.nodes()[static_cast<size_t>(k)];
      t += n.length / std::max(1.0, 0.5 * n.edge->lanes[static_cast<size_t>(RightmostAllowedLane(*n.edge))].speed);
    }
    trip_time += t;
    trips.push_back({0.0, std::move(r)});
  }
  // Arrivals replace the vehicles that finish, so the density holds: rate = N / mean trip time (at half the
  // speed limit: junctions and queues make trips slower than the limits say).
  if (!trips.empty() && trip_time > 0.0) {
    const double rate = static_cast<double>(trips.size()) / (trip_time / static_cast<double>(trips.size()));
    for (double t = -std::log(1.0 - Uniform(rng)) / rate; t < horizon; t += -std::log(1.0 - Uniform(rng)) / rate) {
      std::vector<int> r = trip();
      if (r.empty()) break;
      trips.push_back({t, std::move(r)});
    }
  }
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- generated by FrenetTrack: density " << spec.density
      << " veh/lane-km, seed " << seed << " -->\n<routes>\n"
      << "    <vType id=\"ft_background\" vClass=\"passenger\"/>\n";
  long id = 0;
  for (const Trip& t : trips) {
    xml << "    <vehicle id=\"bg" << id++ << "\" type=\"ft_background\" depart=\"" << Fixed(t.depart, 2)
        << "\" departLane=\"best\" departPos=\"random_free\" departSpeed=\"max\">\n        <route edges=\"";
    const auto ids = Ids(g, t.route);
    for (size_t k = 0; k < ids.size(); ++k) xml << (k ? " " : "") << ids[k];
    xml << "\"/>\n    </vehicle>\n";
  }
  xml << "</routes>\n";
  WriteFileAtomic(out, xml.str());
  return id;
}

}  // namespace ft
