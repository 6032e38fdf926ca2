#pragma once
// Routes and background traffic drawn from a seed on any net, so a bare .net.xml is enough to run:
// the ego's random route (`ego.route: {random: ...}`) and generated traffic (`traffic: {density: D}`).
// Everything here is a pure function of (net, settings, seed): the same seed gives the same file.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "plugin/scenario/net_file.h"

namespace ft {

struct RandomRouteSpec {
  double min_length = 1000.0;  ///< m along the route
  bool prefer_curved = false;  ///< weight the walk towards edges that turn more per metre
};

struct TrafficSpec {
  TrafficSpec() = default;
  explicit TrafficSpec(double vehicles_per_lane_km) : density(vehicles_per_lane_km) {}
  double density = 20.0;  ///< vehicles per km of passenger lane, kept up by arrivals through the run
  std::string keep_clear;  ///< an edge no generated vehicle departs on (the ego's first: it is inserted there)
};

/// The rightmost lane of `edge` that `vclass` may use; 0 when none says so.
int RightmostAllowedLane(const NetEdge& edge, const std::string& vclass = "passenger");

/// Why a candidate route cannot be driven ("" = it can): a short reason, counted in DrawRoute's error.
using RouteCheck = std::function<std::string(const std::vector<std::string>&)>;

/// A random walk over the net's passenger lanes from `seed`: no U-turns, edges revisited only when the
/// walk has no other way on, at least `spec.min_length` m long. `drivable` says why a candidate cannot
/// be driven (the reference builder's check); candidates it refuses are redrawn.
/// @throws InputError naming `where` when no drivable route is found in a bounded number of draws, saying
/// how many walks and candidates were tried and why each was refused.
std::vector<std::string> DrawRoute(const NetFile& net, const RandomRouteSpec& spec, std::uint64_t seed,
                                   const std::string& where, const RouteCheck& drivable);

/// km of lane a passenger car may use: what `TrafficSpec::density` is per.
double PassengerLaneKm(const NetFile& net);

/// Writes a SUMO route file of background traffic: `density` vehicles per lane-km spread over the net at
/// t = 0, then Poisson arrivals (rate from the mean trip time) up to `horizon` s, each on a random walk.
/// Written atomically. Returns how many vehicles it holds.
long WriteTraffic(const NetFile& net, const TrafficSpec& spec, std::uint64_t seed, double horizon,
                  const std::filesystem::path& out);

}  // namespace ft
