#pragma once
// A GPS track as the ego's reference (`ego.track:` in a scenario): lon/lat points from a CSV
// (lon,lat per line, header optional) or a GeoJSON LineString, converted with PROJ into the net's
// coordinates and matched to the lanes they follow (nearest lane heading the track's way, within 10 m),
// giving the route of edges (gaps filled by the shortest connection), the start lane and position.

#include <filesystem>
#include <string>
#include <vector>

#include "plugin/scenario/net_file.h"
#include "plugin/sumo/geo.h"

namespace ft {

struct TrackMatch {
  std::vector<std::string> route;
  int lane = 0;
  double depart_pos = 0.0;    ///< m along the first edge, in SUMO's lane length
  double max_distance = 0.0;  ///< m, the worst point's distance to its lane
};

/// @throws InputError naming `where` for an unreadable track, a net without a projection, a point far
/// from every lane, or a track whose edges the net does not connect.
std::vector<LonLat> ReadGpsTrack(const std::filesystem::path& file, const std::string& where);
TrackMatch MatchGpsTrack(const NetFile& net, const std::filesystem::path& file, const std::string& where);

}  // namespace ft
