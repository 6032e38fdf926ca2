#include "plugin/scenario/lane_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "common/errors.h"

namespace ft {
namespace {

constexpr double kMinLaneChangeLength = 20.0;  // m of edge per lane changed
constexpr double kInf = std::numeric_limits<double>::infinity();

// The ego is a passenger car: a lane it may not use (bus lane, bike lane, sidewalk) is no lane for its line,
// since SUMO will not put it there (moveToXY finds no lane, and SUMO 1.15 then aborts at the route's end).
// An edge with no lane that says so keeps all its lanes, and so does the start lane a scenario names.
bool Usable(const std::vector<const NetEdge*>& edges, int start_lane, size_t k, size_t j) {
  const std::vector<NetLane>& ls = edges[k]->lanes;
  if (ls[j].Allows("passenger") || (k == 0 && static_cast<int>(j) == start_lane)) return true;
  return std::none_of(ls.begin(), ls.end(), [](const NetLane& l) { return l.Allows("passenger"); });
}

// The cheapest cost of leaving edge k by each of its lanes from the entry costs, and the entry lane each
// came from.
void ExitCosts(const std::vector<const NetEdge*>& edges, int start_lane, size_t k, const std::vector<double>& entry_cost,
               std::vector<double>* cost, std::vector<int>* entry_of) {
  const size_t lanes = edges[k]->lanes.size();
  cost->assign(lanes, kInf);
  entry_of->assign(lanes, -1);
  for (size_t j = 0; j < lanes; ++j) {
    if (!Usable(edges, start_lane, k, j)) continue;
    for (size_t i = 0; i < lanes; ++i) {
      if (entry_cost[i] == kInf) continue;
      // A lane change squeezed into a few metres (OSM imports cut edges 2 m long) is not drivable.
      const double change = std::abs(static_cast<double>(i) - static_cast<double>(j));
      if (change > 0 && edges[k]->lanes[j].length < kMinLaneChangeLength * change) continue;
      const double c = entry_cost[i] + 10.0 * std::abs(static_cast<double>(i) - static_cast<double>(j)) +
                       0.1 * std::abs(static_cast<double>(j) - start_lane);
      if (c < (*cost)[j]) {
        (*cost)[j] = c;
        (*entry_of)[j] = static_cast<int>(i);
      }
    }
  }
}

// The cost of entering edge k + 1 by each lane over the net's connections from edge k's exit costs.
void NextEntryCosts(const NetFile& net, const std::vector<std::string>& route, const std::vector<const NetEdge*>& edges,
                    int start_lane, size_t k, const std::vector<double>& exit_cost, std::vector<double>* next_cost,
                    std::vector<int>* next_prev) {
  const size_t lanes = edges[k]->lanes.size();
  next_cost->assign(edges[k + 1]->lanes.size(), kInf);
  next_prev->assign(edges[k + 1]->lanes.size(), -1);
  for (const NetConnection& c : net.connections()) {
    if (c.from != route[k] || c.to != route[k + 1]) continue;
    if (c.from_lane >= static_cast<int>(lanes) || c.to_lane >= static_cast<int>(next_cost->size())) continue;
    if (!Usable(edges, start_lane, k + 1, static_cast<size_t>(c.to_lane))) continue;
    const double v = exit_cost[static_cast<size_t>(c.from_lane)];
    if (v < (*next_cost)[static_cast<size_t>(c.to_lane)]) {
      (*next_cost)[static_cast<size_t>(c.to_lane)] = v;
      (*next_prev)[static_cast<size_t>(c.to_lane)] = c.from_lane;
    }
  }
}

}  // namespace

RouteLanes ChooseRouteLanes(const NetFile& net, const std::vector<std::string>& route,
                            const std::vector<const NetEdge*>& edges, int start_lane, const std::string& where) {
  const size_t n = route.size();
  std::vector<std::vector<double>> cost(n);
  std::vector<std::vector<int>> entry_of(n);   // for each exit lane: the entry lane it came from
  std::vector<std::vector<int>> prev_exit(n);  // for each entry lane of edge k: the exit lane on edge k-1
  std::vector<double> entry_cost(edges[0]->lanes.size(), kInf);
  entry_cost[static_cast<size_t>(start_lane)] = 0.0;
  std::vector<int> entry_prev(edges[0]->lanes.size(), -1);
  for (size_t k = 0; k < n; ++k) {
    prev_exit[k] = entry_prev;
    ExitCosts(edges, start_lane, k, entry_cost, &cost[k], &entry_of[k]);
    if (std::all_of(cost[k].begin(), cost[k].end(), [&](double v) { return v == kInf; })) {
      throw InputError(where + ": edge '" + route[k] + "' (" + std::to_string(edges[k]->lanes.front().length) +
                       " m) is too short for the lane change the route needs there; expected at least " +
                       std::to_string(static_cast<int>(kMinLaneChangeLength)) + " m per lane changed");
    }
    if (k + 1 == n) break;
    std::vector<double> next_cost;
    std::vector<int> next_prev;
    NextEntryCosts(net, route, edges, start_lane, k, cost[k], &next_cost, &next_prev);
    if (std::all_of(next_cost.begin(), next_cost.end(), [&](double v) { return v == kInf; })) {
      if (net.Connected(route[k], route[k + 1])) {
        throw InputError(where + ": edge '" + route[k] + "' (" + std::to_string(edges[k]->lanes.front().length) +
                         " m) is too short for the lane change the route needs to reach edge '" + route[k + 1] +
                         "'; expected at least " + std::to_string(static_cast<int>(kMinLaneChangeLength)) +
                         " m per lane changed");
      }
      throw InputError(where + ": no lane of edge '" + route[k] + "' connects to edge '" + route[k + 1] +
                       "' in the net " + net.path().string());
    }
    entry_cost = std::move(next_cost);
    entry_prev = std::move(next_prev);
  }
  // Backtrack: exit lane of the last edge = cheapest.
  RouteLanes lanes;
  std::vector<int>& exit_lane = lanes.exit;
  std::vector<int>& entry_lane = lanes.entry;
  exit_lane.resize(n);
  entry_lane.resize(n);
  exit_lane[n - 1] = static_cast<int>(std::min_element(cost[n - 1].begin(), cost[n - 1].end()) - cost[n - 1].begin());
  for (size_t k = n; k-- > 0;) {
    entry_lane[k] = entry_of[k][static_cast<size_t>(exit_lane[k])];
    if (k > 0) exit_lane[k - 1] = prev_exit[k][static_cast<size_t>(entry_lane[k])];
  }
  return lanes;
}

}  // namespace ft
