#include "plugin/scenario/gps_track.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/parse.h"

namespace ft {
namespace {

constexpr double kMaxDistance = 10.0;

struct Nearest {
  const NetEdge* edge = nullptr;
  int lane = 0;
  double distance = INFINITY;
  double along = 0.0;  // m along the lane's shape
};

// The nearest lane whose direction there agrees with `dir` (x, y).
Nearest NearestLane(const NetFile& net, double x, double y, double dx, double dy) {
  Nearest best;
  for (const NetEdge* e : net.NormalEdges()) {
    for (size_t li = 0; li < e->lanes.size(); ++li) {
      const auto& shape = e->lanes[li].shape;
      double along = 0.0;
      for (size_t k = 0; k + 1 < shape.size(); ++k) {
        const double ax = shape[k].first, ay = shape[k].second;
        const double bx = shape[k + 1].first - ax, by = shape[k + 1].second - ay;
        const double len2 = bx * bx + by * by;
        const double seg = std::sqrt(len2);
        if (len2 > 0 && bx * dx + by * dy > 0) {
          const double w = std::clamp(((x - ax) * bx + (y - ay) * by) / len2, 0.0, 1.0);
          const double d = std::hypot(x - ax - w * bx, y - ay - w * by);
          if (d < best.distance) best = {e, static_cast<int>(li), d, along + w * seg};
        }
        along += seg;
      }
    }
  }
  return best;
}

}  // namespace

std::vector<LonLat> ReadGpsTrack(const std::filesystem::path& file, const std::string& where) {
  std::ifstream in(file);
  if (!in) throw InputError(where + ": track file not found: " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<LonLat> pts;
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') {
    try {
      nlohmann::json j = nlohmann::json::parse(text);
      if (j["type"] == "FeatureCollection") j = j.at("features").at(0);
      if (j["type"] == "Feature") j = j.at("geometry");
      if (j.at("type") != "LineString") throw std::runtime_error("not a LineString");
      for (const auto& c : j.at("coordinates")) pts.push_back({c.at(0).get<double>(), c.at(1).get<double>()});
    } catch (const std::exception& e) {
      throw InputError(where + ": " + file.string() + ": expected a GeoJSON LineString of [lon, lat] (" + e.what() + ")");
    }
  } else {
    std::istringstream lines(text);
    std::string line;
    long n = 0;
    while (std::getline(lines, line)) {
      ++n;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty()) continue;
      const auto comma = line.find(',');
      double lon = 0, lat = 0;
      const bool ok = comma != std::string::npos && ParseFinite(line.substr(0, comma), &lon) &&
                      ParseFinite(line.substr(comma + 1, line.find(',', comma + 1) - comma - 1), &lat);
      if (!ok) {
        if (n == 1) continue;  // a header
        throw InputError(where + ": " + file.string() + ": line " + std::to_string(n) + ": expected lon,lat, got '" +
                         line + "'");
      }
      pts.push_back({lon, lat});
    }
  }
  for (const LonLat& p : pts) {
    if (std::abs(p.lon) > 180 || std::abs(p.lat) > 90) {
      throw InputError(where + ": " + file.string() + ": (" + std::to_string(p.lon) + ", " + std::to_string(p.lat) +
                       ") is not a longitude, latitude pair");
    }
  }
  if (pts.size() < 2) throw InputError(where + ": " + file.string() + ": expected at least 2 track points");
  return pts;
}

TrackMatch MatchGpsTrack(const NetFile& net, const std::filesystem::path& file, const std::string& where) {
  const std::vector<LonLat> ll = ReadGpsTrack(file, where);
  const NetLocation& loc = net.location();
  const Geo geo(loc.proj_parameter, loc.offset_x, loc.offset_y, net.path().string());
  if (!geo.valid()) {
    throw InputError(where + ": the net " + net.path().string() +
                     " has no projection (projParameter \"!\"): a GPS track needs a geo-referenced net");
  }
  std::vector<std::pair<double, double>> xy(ll.size());
  for (size_t i = 0; i < ll.size(); ++i) geo.FromLonLat(ll[i], &xy[i].first, &xy[i].second);
  TrackMatch m;
  std::vector<std::string> edges;
  for (size_t i = 0; i < xy.size(); ++i) {
    const size_t a = i + 1 < xy.size() ? i : i - 1, b = a + 1;
    const Nearest n = NearestLane(net, xy[i].first, xy[i].second, xy[b].first - xy[a].first, xy[b].second - xy[a].second);
    if (n.edge == nullptr || n.distance > kMaxDistance) {
      throw InputError(where + ": track point " + std::to_string(i + 1) + " (" + std::to_string(ll[i].lon) + ", " +
                       std::to_string(ll[i].lat) + ") is " + (n.edge ? std::to_string(n.distance) + " m" : "far") +
                       " from the nearest lane heading its way; expected within 10 m");
    }
    m.max_distance = std::max(m.max_distance, n.distance);
    if (i == 0) {
      m.lane = n.lane;
      const NetLane& lane = n.edge->lanes[static_cast<size_t>(n.lane)];
      double shape_len = 0.0;
      for (size_t k = 1; k < lane.shape.size(); ++k) {
        shape_len += std::hypot(lane.shape[k].first - lane.shape[k - 1].first, lane.shape[k].second - lane.shape[k - 1].second);
      }
      m.depart_pos = shape_len > 0 ? n.along * lane.length / shape_len : 0.0;
    }
    if (edges.empty() || edges.back() != n.edge->id) edges.push_back(n.edge->id);
  }
  // Fill gaps between matched edges with the shortest connection.
  m.route.push_back(edges.front());
  for (size_t i = 1; i < edges.size(); ++i) {
    if (net.Connected(m.route.back(), edges[i])) {
      m.route.push_back(edges[i]);
      continue;
    }
    const std::vector<std::string> path = net.ShortestPath(m.route.back(), edges[i]);
    if (path.empty()) {
      throw InputError(where + ": the track goes from edge '" + m.route.back() + "' to edge '" + edges[i] +
                       "', which the net " + net.path().string() + " does not connect");
    }
    m.route.insert(m.route.end(), path.begin(), path.end());
  }
  return m;
}

}  // namespace ft
