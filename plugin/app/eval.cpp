#include "plugin/app/eval.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "plugin/app/cli.h"
#include "plugin/app/commands.h"
#include "plugin/app/controller_choice.h"
#include "plugin/app/metrics_json.h"
#include "plugin/app/plots.h"
#include "plugin/scenario/episode.h"
#include "policy/common/atomic_file.h"
#include "policy/common/errors.h"
#include "policy/controller_registry.h"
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
  const std::string bundled = BundledPolicy(controller);
  if (!bundled.empty()) return bundled;
  throw InputError("--policy: " + controller + " is a learned controller and needs a policy (--policy " + controller +
                   "=FILE)");
}

struct Cell {
  std::vector<double> rmse;
  int failed = 0;
  long off_lane = 0, collisions = 0;
};

// What the runs leave for the table, the JSON and the figures.
struct EvalResults {
  nlohmann::json runs = nlohmann::json::array();
  std::map<std::string, std::map<std::string, Cell>> table;  // row (scenario, condition) -> controller -> cell
  std::vector<std::string> row_order;
  // For the figures: seed 1 of the first condition of each scenario, per controller.
  std::map<std::string, std::vector<PlotSeries>> paths, errors;
  std::map<std::string, std::vector<std::pair<double, double>>> references;
  std::map<std::string, std::string> logs;  // learned controller -> its training log
};

struct Condition {
  double speed = 0, lag = 0, delay = 0;
  bool first = false;  ///< the scenario's first condition (its figures)
};

// A learned controller's training curve: log.csv beside its policy (a train --out folder) or
// <stem>_training_log.csv; "" when neither is there.
std::string TrainingLogOf(const std::filesystem::path& policy) {
  std::string found;
  for (const auto& candidate : {policy.parent_path() / "log.csv",
                                policy.parent_path() / (policy.stem().string() + "_training_log.csv")}) {
    if (std::filesystem::exists(candidate)) found = candidate.string();
  }
  return found;
}

// Every controller, every seed, on one scenario under one condition.
void EvalCondition(Session& session, const Scenario& s, const Condition& c, const EvalOptions& o, EvalResults* out) {
  char row[256];
  std::snprintf(row, sizeof row, "%s | %.1f | %.2f/%.2f", s.file.stem().c_str(), c.speed, c.lag, c.delay);
  out->row_order.push_back(row);
  EpisodeOptions eo;
  eo.speed = c.speed;
  eo.lag = c.lag;
  eo.delay = c.delay;
  Episode episode(session, s, eo);
  const std::string key = s.file.stem().string();
  for (const std::string& name : o.controllers) {
    const std::filesystem::path policy = ControllerRegistry::Global().Get(name).learned() ? PolicyFor(name, o.policies) : "";
    std::unique_ptr<Controller> controller = MakeNamedController(name, policy.string(), "", s.ego.vehicle, s.ego.actuator);
    if (!policy.empty()) {
      const std::string log = TrainingLogOf(policy);
      if (!log.empty()) out->logs[name] = log;
    }
    Cell& cell = out->table[row][name];
    for (int seed = 1; seed <= o.seeds; ++seed) {
      PlotSeries path{name, {}}, error{name, {}};
      const bool keep = !o.plots.empty() && seed == 1 && c.first;
      const RunOutcome r = RunEpisode(episode, *controller, static_cast<std::uint64_t>(seed),
                                      [&](const EpisodeStep& st, const ControlAction&) {
                                        if (!keep) return;
                                        path.points.emplace_back(st.state.x, st.state.y);
                                        error.points.emplace_back(st.state.s, st.state.l);
                                      });
      if (keep) {
        out->paths[key].push_back(path);
        out->errors[key].push_back(error);
        if (out->references[key].empty()) {
          const ReferenceLine& line = episode.reference().line;
          for (double d = 0.0; d <= line.length(); d += 1.0) out->references[key].emplace_back(line.At(d).x, line.At(d).y);
        }
      }
      nlohmann::json j = MetricsToJson(r.metrics);
      j["speed"] = c.speed;
      j["lag"] = c.lag;
      j["delay"] = c.delay;
      j["ended"] = r.reason;
      out->runs.push_back(j);
      cell.rmse.push_back(r.metrics.lateral_rmse_m);
      cell.failed += r.metrics.completed ? 0 : 1;
      cell.off_lane += r.metrics.off_lane_steps;
      cell.collisions += r.metrics.collisions;
    }
  }
}

void PrintTable(const EvalOptions& o, const EvalResults& r) {
  std::printf("lateral RMSE (m, rear axle), mean +- std over %d seeds; [n failed] = runs that did not complete\n",
              o.seeds);
  std::printf("| scenario | speed | lag/delay |");
  for (const std::string& c : o.controllers) std::printf(" %s |", c.c_str());
  std::printf("\n|---|---|---|");
  for (size_t i = 0; i < o.controllers.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const std::string& row : r.row_order) {
    std::printf("| %s |", row.c_str());
    for (const std::string& c : o.controllers) {
      const Cell& cell = r.table.at(row).at(c);
      double mean = 0, var = 0;
      for (double x : cell.rmse) mean += x / static_cast<double>(cell.rmse.size());
      for (double x : cell.rmse) var += (x - mean) * (x - mean) / static_cast<double>(cell.rmse.size());
      std::printf(" %.3f +- %.3f%s%s |", mean, std::sqrt(var),
                  cell.failed ? (" [" + std::to_string(cell.failed) + " failed]").c_str() : "",
                  cell.collisions ? (" (" + std::to_string(cell.collisions) + " collisions)").c_str() : "");
    }
    std::printf("\n");
  }
}

// The held-out RMSE column of a training log (steps,wall_s,steps_per_s,train_return,eval_return,eval_lateral_rmse_m).
PlotSeries TrainingCurve(const std::string& name, const std::string& file) {
  PlotSeries curve{name, {}};
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (cells.size() == 6 && cells[5] != "nan") curve.points.emplace_back(std::stod(cells[0]), std::stod(cells[5]));
  }
  return curve;
}

void WritePlots(const std::filesystem::path& dir, EvalResults& r) {
  int written = 0;
  for (auto& [key, series] : r.paths) {
    std::vector<PlotSeries> with_ref{{"reference", r.references[key]}};
    with_ref.insert(with_ref.end(), series.begin(), series.end());
    PlotLines(dir / ("path_" + key + ".png"), "Tracked path, " + key, "x (m)", "y (m)", with_ref, true);
    PlotLines(dir / ("lateral_error_" + key + ".png"), "Lateral error along the reference, " + key, "s (m)",
              "l (m, rear axle)", r.errors[key]);
    written += 2;
  }
  std::vector<PlotSeries> curves;
  for (const auto& [name, file] : r.logs) {
    PlotSeries curve = TrainingCurve(name, file);
    if (!curve.points.empty()) curves.push_back(curve);
  }
  if (!curves.empty()) {
    PlotLines(dir / "training_curves.png", "Held-out lateral RMSE during training", "environment steps",
              "lateral RMSE (m)", curves);
    ++written;
  }
  std::printf("plots      %d figures in %s\n", written, dir.c_str());
}

}  // namespace

int RunEval(const EvalOptions& o) {
  if (!o.plots.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.plots, ec);
    if (ec) throw RuntimeFailure(o.plots + ": cannot create the plot folder: " + ec.message());
  }
  if (o.seeds < 1) throw InputError("--seeds: expected at least 1, got " + std::to_string(o.seeds));
  std::vector<Scenario> scenarios;
  for (const std::string& f : o.scenarios) scenarios.push_back(Scenario::Load(f));
  for (const std::string& c : o.controllers) {
    if (ControllerRegistry::Global().Get(c).learned()) PolicyFor(c, o.policies);  // checks early (Get: the name itself)
  }
  auto session = CreateSession(Backend::kLibsumo);
  EvalResults results;
  for (const Scenario& s : scenarios) {
    const std::vector<double> speeds = o.speeds.empty() ? std::vector<double>{s.ego.speed} : o.speeds;
    const std::vector<double> lags = o.lags.empty() ? std::vector<double>{s.ego.actuator.lag} : o.lags;
    const std::vector<double> delays = o.delays.empty() ? std::vector<double>{s.ego.actuator.delay} : o.delays;
    for (double v : speeds) {
      for (double lag : lags) {
        for (double delay : delays) {
          const bool first = v == speeds.front() && lag == lags.front() && delay == delays.front();
          EvalCondition(*session, s, {v, lag, delay, first}, o, &results);
        }
      }
    }
  }
  session->Close();
  PrintTable(o, results);
  if (!o.json.empty()) WriteFileAtomic(o.json, results.runs.dump(2) + "\n");
  if (!o.plots.empty()) WritePlots(o.plots, results);
  return kExitOk;
}

void AddEvalCommand(CLI::App& app, CommandAction& action) {
  auto ev = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate controllers over scenarios and seeds");
  cmd->add_option("--scenarios", ev->scenarios, "Scenario files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--controllers", ev->controllers, "Comma-separated controller names")->required()->delimiter(',');
  cmd->add_option("--policy", ev->policies, "Policy file for the learned controllers, or name=FILE,...")
      ->delimiter(',');
  cmd->add_option("--seeds", ev->seeds, "Seeds 1..N per condition (default 5)")->check(CLI::Range(1, 1000));
  cmd->add_option("--speed", ev->speeds, "Ego target speeds, m/s (comma-separated)")->delimiter(',')
      ->check(CLI::Range(0.5, 70.0));
  cmd->add_option("--lag", ev->lags, "Steering lags, s")->delimiter(',')->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--delay", ev->delays, "Steering delays, s")->delimiter(',')->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--json", ev->json, "Write all metrics to this JSON file");
  cmd->add_option("--plots", ev->plots, "Write PNG figures to this folder (gnuplot)");
  cmd->callback([ev, &action] { action = [ev] { return RunEval(*ev); }; });
}

}  // namespace ft
