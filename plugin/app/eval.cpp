#include "plugin/app/eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "plugin/app/cli.h"
#include "plugin/app/metrics_json.h"
#include "plugin/scenario/episode.h"
#include "policy/common/atomic_file.h"
#include "policy/common/errors.h"
#include "policy/controller_factory.h"
#include "policy/learning/learned_controller.h"

namespace ft {
namespace {

std::string PolicyFor(const std::string& controller, const std::vector<std::string>& policies) {
  std::string any;
  for (const std::string& p : policies) {
    const auto eq = p.find('=');
    if (eq == std::string::npos) {
      any = p;
    } else if (p.substr(0, eq) == controller) {
      return p.substr(eq + 1);
    }
  }
  if (!any.empty()) return any;
  if (controller == "ddpg") return BundledFile("policy/models/ddpg_frenet.policy").string();
  throw InputError("--policy: " + controller + " is a learned controller and needs a policy (--policy " + controller +
                   "=FILE)");
}

}  // namespace

int RunEval(const EvalOptions& o) {
  if (!o.plots.empty()) throw InputError("eval --plots is not built yet in this version of frenettrack");
  if (o.seeds < 1) throw InputError("--seeds: expected at least 1, got " + std::to_string(o.seeds));
  std::vector<Scenario> scenarios;
  for (const std::string& f : o.scenarios) scenarios.push_back(Scenario::Load(f));
  const auto& classic = ClassicControllerNames();
  const auto& all = ControllerNames();
  for (const std::string& c : o.controllers) {
    if (std::find(all.begin(), all.end(), c) == all.end()) MakeController(c, ControllerConfig{});
    if (std::find(classic.begin(), classic.end(), c) == classic.end()) PolicyFor(c, o.policies);  // checks early
  }
  auto session = CreateSession(Backend::kLibsumo);
  nlohmann::json results = nlohmann::json::array();
  struct Cell {
    std::vector<double> rmse;
    int failed = 0;
    long off_lane = 0, collisions = 0;
  };
  std::map<std::string, std::map<std::string, Cell>> table;  // row (scenario, condition) -> controller -> cell
  std::vector<std::string> row_order;
  for (const Scenario& s : scenarios) {
    const std::vector<double> speeds = o.speeds.empty() ? std::vector<double>{s.ego.speed} : o.speeds;
    const std::vector<double> lags = o.lags.empty() ? std::vector<double>{s.ego.actuator.lag} : o.lags;
    const std::vector<double> delays = o.delays.empty() ? std::vector<double>{s.ego.actuator.delay} : o.delays;
    for (double v : speeds) {
      for (double lag : lags) {
        for (double delay : delays) {
          char row[256];
          std::snprintf(row, sizeof row, "%s | %.1f | %.2f/%.2f", s.file.stem().c_str(), v, lag, delay);
          row_order.push_back(row);
          EpisodeOptions eo;
          eo.speed = v;
          eo.lag = lag;
          eo.delay = delay;
          Episode episode(*session, s, eo);
          for (const std::string& name : o.controllers) {
            std::unique_ptr<Controller> c;
            if (std::find(classic.begin(), classic.end(), name) != classic.end()) {
              c = MakeController(name, ControllerConfig{s.ego.vehicle, s.ego.actuator});
            } else {
              c = std::make_unique<LearnedController>(name, PolicyFor(name, o.policies), s.ego.vehicle);
            }
            Cell& cell = table[row][name];
            for (int seed = 1; seed <= o.seeds; ++seed) {
              const RunOutcome r = RunEpisode(episode, *c, static_cast<std::uint64_t>(seed));
              nlohmann::json j = MetricsToJson(r.metrics);
              j["speed"] = v;
              j["lag"] = lag;
              j["delay"] = delay;
              j["ended"] = r.reason;
              results.push_back(j);
              cell.rmse.push_back(r.metrics.lateral_rmse_m);
              cell.failed += r.metrics.completed ? 0 : 1;
              cell.off_lane += r.metrics.off_lane_steps;
              cell.collisions += r.metrics.collisions;
            }
          }
        }
      }
    }
  }
  session->Close();
  std::printf("lateral RMSE (m, rear axle), mean +- std over %d seeds; [n failed] = runs that did not complete\n",
              o.seeds);
  std::printf("| scenario | speed | lag/delay |");
  for (const std::string& c : o.controllers) std::printf(" %s |", c.c_str());
  std::printf("\n|---|---|---|");
  for (size_t i = 0; i < o.controllers.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const std::string& row : row_order) {
    std::printf("| %s |", row.c_str());
    for (const std::string& c : o.controllers) {
      const Cell& cell = table[row][c];
      double mean = 0, var = 0;
      for (double x : cell.rmse) mean += x / static_cast<double>(cell.rmse.size());
      for (double x : cell.rmse) var += (x - mean) * (x - mean) / static_cast<double>(cell.rmse.size());
      std::printf(" %.3f +- %.3f%s%s |", mean, std::sqrt(var),
                  cell.failed ? (" [" + std::to_string(cell.failed) + " failed]").c_str() : "",
                  cell.collisions ? (" (" + std::to_string(cell.collisions) + " collisions)").c_str() : "");
    }
    std::printf("\n");
  }
  if (!o.json.empty()) WriteFileAtomic(o.json, results.dump(2) + "\n");
  return 0;
}

}  // namespace ft
