#pragma once
// Which lane of each route edge the ego drives: by dynamic programming over the route, a lane change within
// an edge costing 10 per lane and straying from the start lane's index 0.1 per lane; entry lanes follow the
// net's connections, lanes a passenger car may not use are left out, and a lane change needs room.

#include <string>
#include <vector>

#include "plugin/scenario/net_file.h"

namespace ft {

struct RouteLanes {
  std::vector<int> entry, exit;  ///< per route edge: the lane entered by and the lane left by
};

/// `edges[k]` is route[k]'s edge in `net`. @throws InputError naming `where` and the edge when no lane
/// sequence drives the route (a lane change on too short an edge, edges that do not connect).
RouteLanes ChooseRouteLanes(const NetFile& net, const std::vector<std::string>& route,
                            const std::vector<const NetEdge*>& edges, int start_lane, const std::string& where);

}  // namespace ft
