#pragma once
// Random routes drawn ahead on a second thread. A fleet knows the seed of each ego's next life, and a
// route draw (candidate walks, each smoothed into a reference) costs milliseconds where a SUMO step costs
// a fraction of one, so the draw is started when the previous life begins and taken when it ends. The
// result is the same as drawing it then: a pure function of the net, the ego's spec and the seed.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "plugin/scenario/net_file.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/scenario/scenario.h"

namespace ft {

/// One route draw: `scenario` (a copy) resolved for `seed`.
class RouteDraw {
 public:
  RouteDraw(Scenario scenario, std::shared_ptr<const NetFile> net, std::uint64_t seed);
  std::uint64_t seed() const { return seed_; }
  /// The drawn scenario (its ego.route, ego.lane and route_seed are the draw's), and in `reference` the
  /// reference the draw built (empty spans: none). Draws on this thread unless the worker has started;
  /// rethrows the draw's error. Once only.
  const Scenario& Take(RouteReference* reference);
  /// Draws unless someone (the worker, or Take) has started to.
  void RunIfUnclaimed();

 private:
  void Run();
  Scenario scenario_;
  std::shared_ptr<const NetFile> net_;
  std::uint64_t seed_;
  RouteReference reference_;
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool claimed_ = false, done_ = false;
};

/// A single worker thread that runs posted draws in order; started at the first Post.
class RouteWorker {
 public:
  RouteWorker() = default;
  RouteWorker(const RouteWorker&) = delete;
  RouteWorker& operator=(const RouteWorker&) = delete;
  ~RouteWorker();
  void Post(std::shared_ptr<RouteDraw> draw);

 private:
  void Loop();
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::shared_ptr<RouteDraw>> queue_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace ft
