#include "plugin/scenario/route_reference.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <limits>
#include <cstdio>
#include <map>

#include "common/errors.h"
#include "common/format.h"
#include "common/parse.h"
#include "plugin/geometry/path_matcher.h"
#include "plugin/geometry/polyline_clean.h"
#include "plugin/scenario/lane_choice.h"

namespace ft {
namespace {

using Points = std::vector<Eigen::Vector2d>;

// Consecutive lanes of a route meet within this (OSM imports overlap by about a metre); more is a gap.
constexpr double kMaxJointGap = 3.0;
// m: how far an eased corner may take the reference from the lane centre, on an edge and in a junction.
constexpr double kEdgeEaseTolerance = 3.5;
constexpr double kJunctionEaseTolerance = 5.0;

Points ToPoints(const std::vector<std::pair<double, double>>& shape) {
  Points out;
  out.reserve(shape.size());
  for (const auto& [x, y] : shape) out.emplace_back(x, y);
  return out;
}

double Length(const Points& p) {
  double l = 0.0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// The point at arc length d along p (clamped).
Eigen::Vector2d PointAt(const Points& p, double d) {
  if (d <= 0) return p.front();
  for (size_t i = 1; i < p.size(); ++i) {
    const double seg = (p[i] - p[i - 1]).norm();
    if (d <= seg && seg > 0) return p[i - 1] + (d / seg) * (p[i] - p[i - 1]);
    d -= seg;
  }
  return p.back();
}

// Lane i's shape moving over to lane j's in the last part of the edge (smoothstep blend by relative position).
Points Blend(const Points& from, const Points& to) {
  const double lf = Length(from), lt = Length(to);
  const double change = std::min(60.0, 0.6 * lt);
  const int n = std::max(8, static_cast<int>(std::ceil(lt / 1.0)));
  Points out;
  for (int k = 0; k <= n; ++k) {
    const double u = static_cast<double>(k) / n;
    const double x = std::clamp((u * lt - (lt - change)) / change, 0.0, 1.0);
    const double w = x * x * (3.0 - 2.0 * x);
    out.push_back((1.0 - w) * PointAt(from, u * lf) + w * PointAt(to, u * lt));
  }
  return out;
}

void Extents(const NetEdge& edge, int lane, LaneSpan* span) {
  span->width = edge.lanes[static_cast<size_t>(lane)].width;
  double right = 0.0, left = 0.0;
  for (int k = 0; k < lane; ++k) right += edge.lanes[static_cast<size_t>(k)].width;
  for (size_t k = static_cast<size_t>(lane) + 1; k < edge.lanes.size(); ++k) left += edge.lanes[k].width;
  span->right_extent = right + span->width / 2;
  span->left_extent = left + span->width / 2;
}

// The connection from lane `from_lane` of `from` to `to` (to its lane `to_lane` when that is >= 0).
const NetConnection* FindConnection(const NetFile& net, const std::string& from, int from_lane, const std::string& to,
                                    int to_lane = -1) {
  for (const NetConnection& c : net.connections()) {
    if (c.from == from && c.from_lane == from_lane && c.to == to && (to_lane < 0 || c.to_lane == to_lane)) return &c;
  }
  return nullptr;
}

// The internal lanes a connection runs over, following via chains.
std::vector<std::string> ViaChain(const NetFile& net, const NetConnection& c) {
  std::vector<std::string> chain;
  std::string via = c.via;
  while (!via.empty() && chain.size() < 16) {
    chain.push_back(via);
    const auto cut = via.rfind('_');
    const std::string edge = via.substr(0, cut);
    const int lane = std::stoi(via.substr(cut + 1));
    const NetConnection* next = FindConnection(net, edge, lane, c.to);
    via = next != nullptr ? next->via : "";
  }
  return chain;
}

const NetLane& LaneById(const NetFile& net, const std::string& lane_id, const std::string& where) {
  const auto cut = lane_id.rfind('_');
  const NetEdge* e = cut == std::string::npos ? nullptr : net.FindEdge(lane_id.substr(0, cut));
  if (e != nullptr) {
    for (const NetLane& l : e->lanes) {
      if (l.id == lane_id) return l;
    }
  }
  throw InputError(where + ": the net " + net.path().string() + " has a connection via lane '" + lane_id +
                   "', which it does not define");
}

}  // namespace

double ReferenceShape::Corridor(double width) const {
  return std::max(kMinCorridor, std::min(max_deviation, 0.5 * (width - vehicle_width) - margin));
}

const LaneSpan& RouteReference::SpanAt(double s) const {
  auto it = std::upper_bound(spans.begin(), spans.end(), s, [](double v, const LaneSpan& sp) { return v < sp.s1; });
  if (it == spans.end()) return spans.back();
  return *it;
}

double RouteReference::SFromLanePosition(const std::string& road, double lane_pos, double near_s) const {
  double best = NAN;
  for (size_t i = 0; i < spans.size(); ++i) {
    const LaneSpan& sp = spans[i];
    if (sp.edge_id != road) continue;
    const double s0 = i == 0 ? 0.0 : sp.s0;
    const double s1 = i + 1 == spans.size() ? line.length() : sp.s1;
    const double s = s0 + (sp.lane_length > 0 ? lane_pos * (s1 - s0) / sp.lane_length : lane_pos);
    if (std::isnan(best) || std::abs(s - near_s) < std::abs(best - near_s)) best = s;
  }
  return best;
}

namespace {

// Where `p` projects onto lane `lane_id` of edge `road`, in SUMO's lane length (the shape's length scaled
// to the lane's stated length): what SUMO's lane position of a vehicle at p should be.
std::optional<double> LanePosition(const NetFile& net, const std::string& road, const std::string& lane_id,
                                   const Eigen::Vector2d& p) {
  const NetEdge* e = net.FindEdge(road);
  if (e == nullptr) return std::nullopt;
  for (const NetLane& l : e->lanes) {
    if (l.id != lane_id || l.shape.size() < 2) continue;
    double total = 0.0, best_d2 = INFINITY, best_at = 0.0;
    for (size_t i = 1; i < l.shape.size(); ++i) {
      const Eigen::Vector2d a(l.shape[i - 1].first, l.shape[i - 1].second), b(l.shape[i].first, l.shape[i].second);
      const double seg = (b - a).norm();
      const double w = seg > 0 ? std::clamp((p - a).dot(b - a) / (seg * seg), 0.0, 1.0) : 0.0;
      const double d2 = (p - a - w * (b - a)).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best_at = total + w * seg;
      }
      total += seg;
    }
    return total > 0 && l.length > 0 ? best_at * l.length / total : best_at;
  }
  return std::nullopt;
}

}  // namespace

double PlacementError(const RouteReference& ref, const NetFile& net, const std::string& road, const std::string& lane,
                      double lane_pos, double s_front, const Eigen::Vector2d& front) {
  const double s = ref.SFromLanePosition(road, lane_pos, s_front);
  if (std::isnan(s) || std::abs(s - s_front) > 15.0) return INFINITY;
  const auto pos = LanePosition(net, road, lane, front);
  return pos ? std::abs(*pos - lane_pos) : INFINITY;
}

namespace {

// The route as pieces of lane shape: per edge the lane it is driven on (blended from the entry lane to the
// exit lane where they differ), then the junction lanes to the next edge.
struct Piece {
  Points points;
  LaneSpan span;
};

std::vector<Piece> StitchPieces(const NetFile& net, const std::vector<std::string>& route,
                                const std::vector<const NetEdge*>& edges, const RouteLanes& lanes, const std::string& where) {
  const size_t n = route.size();
  std::vector<Piece> pieces;
  for (size_t k = 0; k < n; ++k) {
    const NetEdge& e = *edges[k];
    const Points exit_shape = ToPoints(e.lanes[static_cast<size_t>(lanes.exit[k])].shape);
    Piece p;
    p.points = lanes.entry[k] == lanes.exit[k] ? exit_shape
                                               : Blend(ToPoints(e.lanes[static_cast<size_t>(lanes.entry[k])].shape), exit_shape);
    p.span.lane_id = e.lanes[static_cast<size_t>(lanes.exit[k])].id;
    p.span.edge_id = e.id;
    p.span.lane_index = lanes.exit[k];
    p.span.lane_length = e.lanes[static_cast<size_t>(lanes.exit[k])].length;
    p.span.route_index = static_cast<int>(k);
    Extents(e, lanes.exit[k], &p.span);
    pieces.push_back(p);
    if (k + 1 == n) break;
    const NetConnection* c = FindConnection(net, route[k], lanes.exit[k], route[k + 1], lanes.entry[k + 1]);
    if (c == nullptr) throw InputError(where + ": internal error: lost the connection " + route[k] + " -> " + route[k + 1]);
    if (c->dir == "t") {
      throw InputError(where + ": edge '" + route[k] + "' -> '" + route[k + 1] +
                       "' is a U-turn (a turnaround connection); expected a route that does not turn back");
    }
    for (const std::string& via : ViaChain(net, *c)) {
      const NetLane& lane = LaneById(net, via, where);
      Piece q;
      q.points = ToPoints(lane.shape);
      q.span = p.span;  // a junction's extent: that of the lane leading into it
      q.span.lane_id = via;
      q.span.edge_id = via.substr(0, via.rfind('_'));
      q.span.internal = true;
      q.span.width = lane.width;
      q.span.lane_length = lane.length;
      pieces.push_back(q);
    }
  }
  return pieces;
}

// The reference line through the pieces: joined (a gap between lanes is an error), cleaned, smoothed.
// Returns the cleaned polyline, whose points say which piece they came from.
CleanedPolyline FitLine(const std::vector<Piece>& pieces, const ReferenceShape& shape, const std::string& where,
                        RouteReference* out) {
  RouteReference& ref = *out;
  std::vector<Eigen::Vector2d> raw;
  std::vector<int> raw_piece;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Points& pts = pieces[i].points;
    if (i > 0 && !raw.empty()) {
      const double gap = (pts.front() - raw.back()).norm();
      if (gap > kMaxJointGap) {
        throw InputError(where + ": the lanes of '" + pieces[i - 1].span.edge_id + "' and '" + pieces[i].span.edge_id +
                         "' are " + Fixed(gap, 1) + " m apart where they should join (expected at most " +
                         Fixed(kMaxJointGap, 1) + " m); the net's geometry has a gap there");
      }
    }
    for (const Eigen::Vector2d& pt : pts) {
      raw.push_back(pt);
      raw_piece.push_back(static_cast<int>(i));
    }
  }
  const CleanedPolyline clean = CleanPolyline(raw, raw_piece);
  ref.polyline = clean.points;
  for (const PolylineRepair& r : clean.repairs) {
    ref.repairs.push_back(ReferenceRepair{RepairKindName(r.kind), pieces[static_cast<size_t>(r.piece)].span.edge_id,
                                          r.at, r.distance});
  }
  const auto piece_near = [&](const Eigen::Vector2d& at) {
    size_t best = 0;
    for (size_t i = 1; i < clean.points.size(); ++i) {
      if ((clean.points[i] - at).squaredNorm() < (clean.points[best] - at).squaredNorm()) best = i;
    }
    return clean.points.empty() ? std::string("?") : pieces[static_cast<size_t>(clean.piece[best])].span.edge_id;
  };
  ReferenceLine::Options options;
  options.closure = ReferenceLine::Closure::kOpen;  // a route that ends where it began is still driven once
  options.max_curvature = shape.max_curvature;
  // The spline follows the rounded line closely (a looser fit rings: curvature of the other sign beside
  // a rounded kink); the rounding gets the rest of the corridor.
  options.fit_target = 0.002;
  for (const int piece : clean.piece) {
    const double corridor = shape.Corridor(pieces[static_cast<size_t>(piece)].span.width);
    options.corridor.push_back(std::max(0.0, corridor - options.fit_target));
  }
  // A junction is wider than its lanes: a car swings wide through a tight turn there.
  for (const int piece : clean.piece) {
    options.ease_tolerances.push_back(pieces[static_cast<size_t>(piece)].span.internal ? kJunctionEaseTolerance : kEdgeEaseTolerance);
  }
  try {
    ref.line = ReferenceLine::FromPolyline(ref.polyline, options);
  } catch (const ReferenceLineError& e) {
    throw InputError(where + ": the lanes along the route do not make a drivable reference at edge '" +
                     piece_near(e.at()) + "': " + e.what());
  } catch (const InputError& e) {
    throw InputError(where + ": the lanes along the route do not make a drivable reference: " + e.what());
  }
  for (const ReferenceLine::EasedVertex& v : ref.line.eased()) {
    ref.repairs.push_back(ReferenceRepair{"corner eased", pieces[static_cast<size_t>(clean.piece[v.index])].span.edge_id,
                                          clean.points[v.index], v.deviation});
  }
  return clean;
}

// Spans: each piece begins at the arc length of its first kept point, scaled from the polyline's chord
// length to the line's and refined by a local projection (a global match could land on another lap or
// on the other branch of an overpass). Then the departure point: depart_pos on `first_lane`.
void PlaceSpans(const std::vector<Piece>& pieces, const CleanedPolyline& clean, const NetLane& first_lane,
                double depart_pos, RouteReference* out) {
  RouteReference& ref = *out;
  const PathMatcher matcher(ref.line);
  std::vector<double> chord(clean.points.size(), 0.0);
  for (size_t i = 1; i < chord.size(); ++i) chord[i] = chord[i - 1] + (clean.points[i] - clean.points[i - 1]).norm();
  const double scale = chord.back() > 0 ? ref.line.length() / chord.back() : 1.0;
  const auto local_s = [&](const Eigen::Vector2d& p, double estimate) { return matcher.MatchNear(p, estimate, 5.0).ref.s; };
  size_t k = 0;
  for (size_t i = 0; i < pieces.size(); ++i) {
    LaneSpan span = pieces[i].span;
    while (k < clean.piece.size() && clean.piece[k] < static_cast<int>(i)) ++k;
    if (i == 0) {
      span.s0 = -1e9;
    } else {
      // The piece's own first point may have been merged into the previous piece's last: place it on the
      // cleaned segment that holds it.
      const Eigen::Vector2d& p = pieces[i].points.front();
      double estimate = chord.back();
      if (k < clean.points.size()) {
        estimate = chord[k];
        if (k > 0) {
          const Eigen::Vector2d seg = clean.points[k] - clean.points[k - 1];
          const double w = std::clamp((p - clean.points[k - 1]).dot(seg) / std::max(seg.squaredNorm(), 1e-12), 0.0, 1.0);
          estimate = chord[k - 1] + w * seg.norm();
        }
      }
      span.s0 = std::max(ref.spans.back().s0, local_s(p, estimate * scale));
    }
    ref.spans.push_back(span);
  }
  for (size_t i = 0; i + 1 < ref.spans.size(); ++i) ref.spans[i].s1 = ref.spans[i + 1].s0;
  ref.spans.back().s1 = 1e9;

  // The departure point: depart_pos in SUMO's lane length, scaled to the shape's length, on the first edge.
  const Points first_shape = ToPoints(first_lane.shape);
  const double lane_scale = first_lane.length > 0 ? Length(first_shape) / first_lane.length : 1.0;
  ref.start_s = std::max(0.0, local_s(PointAt(first_shape, depart_pos * lane_scale), depart_pos * lane_scale * scale));
}

}  // namespace

RouteReference BuildRouteReference(const NetFile& net, const std::vector<std::string>& route, int start_lane,
                                   double depart_pos, const std::string& where, const ReferenceShape& shape) {
  std::vector<const NetEdge*> edges;
  for (const std::string& id : route) {
    const NetEdge* e = net.FindEdge(id);
    if (e == nullptr) throw InputError(where + ": edge '" + id + "' is not in the net " + net.path().string());
    edges.push_back(e);
  }
  const RouteLanes lanes = ChooseRouteLanes(net, route, edges, start_lane, where);
  const std::vector<Piece> pieces = StitchPieces(net, route, edges, lanes, where);
  RouteReference ref;
  ref.lanes = lanes.exit;
  const CleanedPolyline clean = FitLine(pieces, shape, where, &ref);
  PlaceSpans(pieces, clean, edges[0]->lanes[static_cast<size_t>(start_lane)], depart_pos, &ref);
  return ref;
}

}  // namespace ft
