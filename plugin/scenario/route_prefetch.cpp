#include "plugin/scenario/route_prefetch.h"

#include <utility>

namespace ft {

RouteDraw::RouteDraw(Scenario scenario, std::shared_ptr<const NetFile> net, std::uint64_t seed)
    : scenario_(std::move(scenario)), net_(std::move(net)), seed_(seed) {}

void RouteDraw::Run() {
  try {
    scenario_.ResolveRoute(*net_, seed_, &reference_);
  } catch (...) {
    error_ = std::current_exception();
  }
}

void RouteDraw::RunIfUnclaimed() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (claimed_) return;
    claimed_ = true;
  }
  Run();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
}

const Scenario& RouteDraw::Take(RouteReference* reference) {
  RunIfUnclaimed();  // not started by the worker: drawn here
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return done_; });
  if (error_) std::rethrow_exception(error_);
  *reference = std::move(reference_);
  return scenario_;
}

RouteWorker::~RouteWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RouteWorker::Post(std::shared_ptr<RouteDraw> draw) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(draw));
    if (!thread_.joinable()) thread_ = std::thread([this] { Loop(); });
  }
  cv_.notify_one();
}

void RouteWorker::Loop() {
  for (;;) {
    std::shared_ptr<RouteDraw> draw;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;  // draws left in the queue are drawn by whoever takes them
      draw = std::move(queue_.front());
      queue_.pop_front();
    }
    draw->RunIfUnclaimed();
  }
}

}  // namespace ft
