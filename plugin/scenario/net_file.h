#pragma once
// A SUMO .net.xml read without SUMO, so scenarios can be checked before a simulation starts:
// edges and their lanes (centre-line shapes in network coordinates, m), connections between
// edges, and the geo-reference of the <location> element.

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ft {

struct NetLane {
  std::string id;
  int index = 0;
  double length = 0.0;  ///< m, as SUMO states it (may differ from the shape's length)
  double width = 3.2;   ///< m
  double speed = 0.0;   ///< m/s, speed limit
  std::vector<std::pair<double, double>> shape;  ///< centre line, m
  std::string allow, disallow;  ///< SUMO's vehicle-class lists as written ("" = not given)
  /// Whether a vehicle of class `vclass` ("passenger") may use the lane (SUMO's allow/disallow rules).
  bool Allows(const std::string& vclass) const;
};

struct NetEdge {
  std::string id;
  std::string function;  ///< "" for normal edges, "internal" for junction lanes, ...
  std::vector<NetLane> lanes;  ///< by index, 0 = rightmost
  bool internal() const { return function == "internal"; }
};

struct NetConnection {
  std::string from, to;
  int from_lane = 0, to_lane = 0;
  std::string via;  ///< internal lane id, "" when none
  std::string dir;  ///< SUMO's direction: s, l, r, L, R, t (turnaround), ...
};

struct NetLocation {
  double offset_x = 0.0, offset_y = 0.0;  ///< netOffset, m
  std::string proj_parameter = "!";       ///< "!" = no projection
};

class NetFile {
 public:
  /// Parses `path`. @throws InputError naming the file when it is missing, not XML, or not a SUMO net.
  static NetFile Load(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  const NetLocation& location() const { return location_; }
  /// nullptr when the net has no edge of that id.
  const NetEdge* FindEdge(const std::string& id) const;
  /// True when some lane of `from` connects to some lane of `to`.
  bool Connected(const std::string& from, const std::string& to) const;
  /// Normal (non-internal) edges reachable from `from`, following connections.
  bool Reachable(const std::string& from, const std::string& to) const;
  const std::vector<NetConnection>& connections() const { return connections_; }
  size_t normal_edge_count() const;
  std::vector<const NetEdge*> NormalEdges() const;
  /// Fewest-edges path from `from` to `to` following connections: the edges after `from`, `to` included;
  /// empty when there is none.
  std::vector<std::string> ShortestPath(const std::string& from, const std::string& to) const;

 private:
  std::filesystem::path path_;
  NetLocation location_;
  std::map<std::string, NetEdge> edges_;
  std::vector<NetConnection> connections_;
  std::multimap<std::string, std::string> successors_;  // normal edge -> normal edge
};

}  // namespace ft
