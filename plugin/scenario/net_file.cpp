#include "plugin/scenario/net_file.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>
#include <sstream>

#include "common/errors.h"

namespace ft {
namespace {

std::vector<std::pair<double, double>> ParseShape(const std::string& text, const std::string& where) {
  std::vector<std::pair<double, double>> points;
  std::istringstream in(text);
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    double x = NAN, y = NAN;
    try {
      if (comma == std::string::npos) throw std::invalid_argument("no comma");
      size_t used = 0;
      x = std::stod(pair.substr(0, comma), &used);
      y = std::stod(pair.substr(comma + 1));  // a z after a second comma is ignored by stod
    } catch (const std::exception&) {
      throw InputError(where + ": shape point '" + pair + "' is not 'x,y'");
    }
    if (!std::isfinite(x) || !std::isfinite(y)) throw InputError(where + ": shape point '" + pair + "' is not finite");
    points.emplace_back(x, y);
  }
  return points;
}

double NumberAttribute(const pugi::xml_node& node, const char* name, double fallback, const std::string& where) {
  const pugi::xml_attribute attr = node.attribute(name);
  if (!attr) return fallback;
  try {
    size_t used = 0;
    const std::string text = attr.value();
    const double value = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(value)) throw std::invalid_argument(text);
    return value;
  } catch (const std::exception&) {
    throw InputError(where + ": attribute " + name + "='" + attr.value() + "' is not a finite number");
  }
}

}  // namespace

NetFile NetFile::Load(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(file + ": net file not found");
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  if (!parsed) {
    throw InputError(file + ": not a readable XML file (" + parsed.description() + " at byte " +
                     std::to_string(parsed.offset) + ")");
  }
  const pugi::xml_node root = doc.child("net");
  if (!root) throw InputError(file + ": not a SUMO net (no <net> root element)");

  NetFile net;
  net.path_ = path;
  if (const pugi::xml_node loc = root.child("location")) {
    const std::string offset = loc.attribute("netOffset").value();
    if (!offset.empty()) {
      const auto points = ParseShape(offset, file + ": <location netOffset>");
      if (points.size() != 1) throw InputError(file + ": <location netOffset> is not one 'x,y' pair");
      net.location_.offset_x = points[0].first;
      net.location_.offset_y = points[0].second;
    }
    if (loc.attribute("projParameter")) net.location_.proj_parameter = loc.attribute("projParameter").value();
  }
  for (const pugi::xml_node e : root.children("edge")) {
    NetEdge edge;
    edge.id = e.attribute("id").value();
    edge.function = e.attribute("function").value();
    const std::string where = file + ": edge '" + edge.id + "'";
    if (edge.id.empty()) throw InputError(file + ": an <edge> has no id");
    for (const pugi::xml_node l : e.children("lane")) {
      NetLane lane;
      lane.id = l.attribute("id").value();
      const std::string lane_where = file + ": lane '" + lane.id + "'";
      lane.index = static_cast<int>(NumberAttribute(l, "index", static_cast<double>(edge.lanes.size()), lane_where));
      lane.length = NumberAttribute(l, "length", 0.0, lane_where);
      lane.width = NumberAttribute(l, "width", 3.2, lane_where);
      lane.speed = NumberAttribute(l, "speed", 13.89, lane_where);
      lane.shape = ParseShape(l.attribute("shape").value(), lane_where);
      lane.allow = l.attribute("allow").value();
      lane.disallow = l.attribute("disallow").value();
      if (lane.index != static_cast<int>(edge.lanes.size())) {
        throw InputError(lane_where + ": lane index " + std::to_string(lane.index) + " out of order");
      }
      edge.lanes.push_back(std::move(lane));
    }
    if (edge.lanes.empty()) throw InputError(where + " has no lanes");
    const std::string id = edge.id;
    if (!net.edges_.emplace(id, std::move(edge)).second) throw InputError(where + " appears twice");
  }
  std::set<std::pair<std::string, std::string>> seen;
  for (const pugi::xml_node c : root.children("connection")) {
    NetConnection con;
    con.from = c.attribute("from").value();
    con.to = c.attribute("to").value();
    const std::string where = file + ": connection " + con.from + "->" + con.to;
    con.from_lane = static_cast<int>(NumberAttribute(c, "fromLane", 0, where));
    con.to_lane = static_cast<int>(NumberAttribute(c, "toLane", 0, where));
    con.via = c.attribute("via").value();
    con.dir = c.attribute("dir").value();
    const NetEdge* from = net.FindEdge(con.from);
    const NetEdge* to = net.FindEdge(con.to);
    if (from == nullptr || to == nullptr) throw InputError(where + " names an edge the net does not have");
    if (!from->internal() && !to->internal() && seen.emplace(con.from, con.to).second) {
      net.successors_.emplace(con.from, con.to);
    }
    net.connections_.push_back(std::move(con));
  }
  if (net.normal_edge_count() == 0) throw InputError(file + ": the net has no edges");
  return net;
}

bool NetLane::Allows(const std::string& vclass) const {
  const auto has = [&](const std::string& list) {
    std::istringstream in(list);
    std::string token;
    while (in >> token) {
      if (token == vclass || token == "all") return true;
    }
    return false;
  };
  if (!allow.empty()) return has(allow);
  return disallow.empty() || !has(disallow);
}

const NetEdge* NetFile::FindEdge(const std::string& id) const {
  const auto it = edges_.find(id);
  return it == edges_.end() ? nullptr : &it->second;
}

bool NetFile::Connected(const std::string& from, const std::string& to) const {
  const auto [begin, end] = successors_.equal_range(from);
  for (auto it = begin; it != end; ++it) {
    if (it->second == to) return true;
  }
  return false;
}

bool NetFile::Reachable(const std::string& from, const std::string& to) const {
  std::set<std::string> visited{from};
  std::deque<std::string> queue{from};
  while (!queue.empty()) {
    const std::string edge = queue.front();
    queue.pop_front();
    if (edge == to) return true;
    const auto [begin, end] = successors_.equal_range(edge);
    for (auto it = begin; it != end; ++it) {
      if (visited.insert(it->second).second) queue.push_back(it->second);
    }
  }
  return false;
}

std::vector<const NetEdge*> NetFile::NormalEdges() const {
  std::vector<const NetEdge*> out;
  for (const auto& [id, edge] : edges_) {
    if (!edge.internal()) out.push_back(&edge);
  }
  return out;
}

std::vector<std::string> NetFile::ShortestPath(const std::string& from, const std::string& to) const {
  std::map<std::string, std::string> parent{{from, ""}};
  std::deque<std::string> queue{from};
  while (!queue.empty()) {
    const std::string edge = queue.front();
    queue.pop_front();
    if (edge == to && edge != from) break;
    const auto [begin, end] = successors_.equal_range(edge);
    for (auto it = begin; it != end; ++it) {
      if (parent.emplace(it->second, edge).second) queue.push_back(it->second);
    }
  }
  if (parent.count(to) == 0 || to == from) return {};
  std::vector<std::string> path;
  for (std::string e = to; e != from; e = parent[e]) path.push_back(e);
  std::reverse(path.begin(), path.end());
  return path;
}

size_t NetFile::normal_edge_count() const {
  size_t count = 0;
  for (const auto& [id, edge] : edges_) count += edge.internal() ? 0 : 1;
  return count;
}

}  // namespace ft
