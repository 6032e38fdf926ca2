#include "plugin/evaluation/eval.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/format.h"
#include "common/progress.h"
#include "plugin/evaluation/identify.h"
#include "plugin/evaluation/plots.h"
#include "plugin/evaluation/tune.h"
#include "plugin/isolation/isolated.h"
#include "plugin/scenario/bundled.h"
#include "plugin/scenario/controller_choice.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/metrics_json.h"
#include "plugin/tracking/metrics.h"
#include "policy/controller_registry.h"
#include "policy/learned/learned_controller.h"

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

// Why a run did not complete, from how its episode ended: "" for a completed run.
std::string FailureCause(const RunOutcome& r) {
  if (r.metrics.completed) return "";
  if (r.reason == "insertion collision") return "insertion";
  return r.reason;  // "off road", "collision", "time limit" (too slow), "stuck" (standing until SUMO would
                    // teleport it), "ego removed" (by SUMO)
}

// The causes every table, CSV and JSON names, in this order (others, rarer, follow).
// A run whose process crashed (SUMO 1.15 aborts on some of its own assertions).
constexpr const char* kSumoAbort = "SUMO abort";
const std::vector<std::string> kCauses = {"off road", "collision", "insertion", "time limit", kSumoAbort, "stuck"};

struct Cell {
  std::vector<double> rmse;  ///< completed runs only: a failed run's RMSE is over a different, shorter drive
  std::vector<double> steer_rate, lat_jerk;  ///< comfort of the completed runs: rad/s and m/s^3, RMS over a run
  std::vector<double> speed_ratio;           ///< of the completed runs: mean speed / free-flow speed
  /// The shield's, of every run that reported metrics (failed ones too: failures are what it is for).
  std::vector<double> shield_interventions, shield_time_share;
  std::map<std::string, int> failures;  ///< cause -> runs
  int runs = 0;
  long collisions = 0;
  int failed() const {
    int n = 0;
    for (const auto& [cause, k] : failures) n += k;
    return n;
  }
};

struct Condition {
  EgoConditions ego;   ///< speed, lag and delay all set; the plant is eval's --plant
  bool first = false;  ///< the scenario's first condition (its figures)
  double speed() const { return *ego.speed; }
  double lag() const { return *ego.lag; }
  double delay() const { return *ego.delay; }
};

// One scenario under one condition: its label in the table and each controller's cell.
struct Row {
  std::string label;  ///< "scenario | plant | speed | lag/delay"
  std::string scenario, plant;
  Condition c;
  std::map<std::string, Cell> cells;  ///< controller -> cell
};

// What the runs leave for the table, the JSON and the figures.
struct EvalResults {
  nlohmann::json runs = nlohmann::json::array();
  std::vector<Row> rows;  // in the order they ran
  // For the figures: seed 1 of the first condition of each scenario, per controller.
  std::map<std::string, std::vector<PlotSeries>> paths, errors;
  std::map<std::string, std::vector<std::pair<double, double>>> references;
  std::map<std::string, std::string> logs;  // learned controller -> its training log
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

// One run, driven in a child process (a SUMO crash then costs this run only): what the child reports,
// as JSON text. `keep`: with the path and error along s for the plots; `want_reference`: and the line.
std::string DriveInChild(Episode& episode, Controller& controller, int seed, bool keep, bool want_reference) {
  nlohmann::json child;
  std::vector<std::pair<double, double>> path, error;
  const RunOutcome r = RunEpisode(episode, controller, static_cast<std::uint64_t>(seed),
                                  [&](const EpisodeStep& st, const ControlAction&) {
                                    if (!keep) return;
                                    path.emplace_back(st.state.x, st.state.y);
                                    error.emplace_back(st.state.s, st.state.l);
                                  });
  child["metrics"] = MetricsToJson(r.metrics);
  child["reason"] = r.reason;
  child["path"] = path;
  child["error"] = error;
  if (want_reference) {
    std::vector<std::pair<double, double>> ref;
    const ReferenceLine& line = episode.reference().line;
    for (double d = 0.0; d <= line.length(); d += 1.0) ref.emplace_back(line.At(d).x, line.At(d).y);
    child["reference"] = ref;
  }
  return child.dump();
}

// Which run this is, for what it records.
struct RunId {
  const Scenario* scenario;
  std::string controller;
  int seed;
  std::string plant;
  bool keep, want_reference;
  size_t row;  ///< in EvalResults::rows
};

// The run's metrics JSON and outcome from its child; a child that crashed is a failed run (most likely
// SUMO's crash). The plots' series go to `out`. @throws RuntimeFailure when the child ended otherwise.
nlohmann::json RunRecord(const IsolatedOutcome& iso, const RunId& id, EvalResults* out, RunOutcome* outcome) {
  RunOutcome& r = *outcome;
  nlohmann::json j;
  const std::string key = id.scenario->file.stem().string();
  if (iso.ok) {
    const nlohmann::json child = nlohmann::json::parse(iso.payload);
    r.reason = child["reason"].get<std::string>();
    j = child["metrics"];
    r.metrics.completed = j["completed"].get<bool>();
    r.metrics.lateral_rmse_m = j["lateral_rmse_m"].get<double>();
    r.metrics.collisions = j["collisions"].get<long>();
    if (id.keep) {
      out->paths[key].push_back(PlotSeries{id.controller, child["path"].get<std::vector<std::pair<double, double>>>()});
      out->errors[key].push_back(PlotSeries{id.controller, child["error"].get<std::vector<std::pair<double, double>>>()});
      if (id.want_reference && out->references[key].empty()) {
        out->references[key] = child["reference"].get<std::vector<std::pair<double, double>>>();
      }
    }
  } else if (iso.crashed()) {
    r.reason = kSumoAbort;
    r.metrics.scenario = id.scenario->file.string();
    r.metrics.controller = id.controller;
    r.metrics.seed = static_cast<unsigned long long>(id.seed);
    r.metrics.plant = id.plant;
    j = MetricsToJson(r.metrics);
    std::fprintf(stderr, "eval: the run of %s on %s, seed %d, ended in a crash (%s), most likely SUMO's; counted as "
                 "a failure (%s)\n", id.controller.c_str(), id.scenario->file.c_str(), id.seed, iso.Describe().c_str(),
                 kSumoAbort);
  } else {
    throw RuntimeFailure("eval: the run of " + id.controller + " on " + id.scenario->file.string() + ", seed " +
                         std::to_string(id.seed) + " stopped: " + iso.Describe());
  }
  return j;
}

// Adds a run to its cell and to the runs of `eval --json`.
void CountRun(const RunOutcome& r, const Condition& c, nlohmann::json j, Cell& cell, EvalResults* out) {
  j["speed"] = c.speed();
  j["lag"] = c.lag();
  j["delay"] = c.delay();
  j["ended"] = r.reason;
  const std::string cause = FailureCause(r);
  j["failure"] = cause.empty() ? nlohmann::json(nullptr) : nlohmann::json(cause);
  ++cell.runs;
  if (cause != kSumoAbort) {
    cell.shield_interventions.push_back(j["shield_interventions"].get<double>());
    cell.shield_time_share.push_back(j["shield_time_share"].get<double>());
  }
  if (cause.empty()) {
    cell.rmse.push_back(r.metrics.lateral_rmse_m);
    cell.steer_rate.push_back(j["steer_rate_rms"].get<double>());
    cell.lat_jerk.push_back(j["lat_jerk_rms"].get<double>());
    cell.speed_ratio.push_back(j["speed_ratio"].get<double>());
  } else {
    ++cell.failures[cause];
  }
  cell.collisions += r.metrics.collisions;
  out->runs.push_back(std::move(j));
}

// Every controller, every seed, on one scenario under one condition: each run submitted to `pool` (forked
// from this episode as it is now) and listed in `ids`. Returns the episode, which must outlive its runs:
// the files it made (a net's copy) are removed with it.
std::unique_ptr<Episode> EvalCondition(Session& session, const Scenario& s, const Condition& c, const EvalOptions& o,
                                       const GainTable& gains, const std::optional<TyreParams>& car_file, EvalResults* out,
                                       IsolatedPool& pool, std::vector<RunId>* ids) {
  EpisodeOptions eo;
  eo.conditions = c.ego;
  if (o.plant != "scenario") eo.conditions.plant = ParsePlant(o.plant);
  eo.shield = o.shield;
  eo.car = car_file.value_or(PlantCar(eo.conditions.PlantOr(s.ego.plant)));
  auto owner = std::make_unique<Episode>(session, s, eo);
  Episode& episode = *owner;
  episode.Prepare();  // once here, not in every run's child
  char label[256];
  std::snprintf(label, sizeof label, "%s | %s | %.1f | %.2f/%.2f", s.file.stem().c_str(), PlantName(episode.plant()),
                c.speed(), c.lag(), c.delay());
  out->rows.push_back(Row{label, s.file.stem().string(), PlantName(episode.plant()), c, {}});
  const size_t row = out->rows.size() - 1;
  for (const std::string& name : o.controllers) {
    const std::filesystem::path policy = ControllerRegistry::Global().Get(name).learned() ? PolicyFor(name, o.policies) : "";
    std::unique_ptr<Controller> controller =
        MakeControllerWithGains(name, policy.string(), "", s.ego.vehicle, s.ego.actuator, gains, eo.car);
    if (!policy.empty()) {
      const std::string log = TrainingLogOf(policy);
      if (!log.empty()) out->logs[name] = log;
    }
    out->rows[row].cells[name];  // the cell exists even before its runs are counted
    for (int seed = 1; seed <= o.seeds; ++seed) {
      const bool keep = !o.plots.empty() && seed == 1 && c.first;
      const bool want_reference = keep;  // the first that reports one draws it
      pool.Submit([&] { return DriveInChild(episode, *controller, seed, keep, want_reference); });
      ids->push_back(RunId{&s, name, seed, PlantName(episode.plant()), keep, want_reference, row});
    }
  }
  return owner;
}

// Whether a child's report is of a run that did not complete (for the progress line).
bool FailedRun(const IsolatedOutcome& iso) {
  if (!iso.ok) return true;
  const nlohmann::json child = nlohmann::json::parse(iso.payload, nullptr, false);
  return child.is_discarded() || !child["metrics"].value("completed", false);
}

// The causes in the table's order, then any other.
std::vector<std::pair<std::string, int>> OrderedFailures(const Cell& cell) {
  std::vector<std::pair<std::string, int>> out;
  for (const std::string& c : kCauses) {
    if (auto it = cell.failures.find(c); it != cell.failures.end()) out.emplace_back(c, it->second);
  }
  for (const auto& [c, n] : cell.failures) {
    if (std::find(kCauses.begin(), kCauses.end(), c) == kCauses.end()) out.emplace_back(c, n);
  }
  return out;
}

std::string CellText(const Cell& cell) {
  const MeanCi s = MeanWithCi95(cell.rmse);
  char buf[96];
  if (s.n == 0) std::snprintf(buf, sizeof buf, "-");
  else if (s.n == 1) std::snprintf(buf, sizeof buf, "%.3f (1 run)", s.mean);
  else std::snprintf(buf, sizeof buf, "%.3f +- %.3f", s.mean, s.ci95);
  std::string text = buf;
  if (cell.failed() > 0) {
    std::string causes;
    for (const auto& [c, n] : OrderedFailures(cell)) causes += (causes.empty() ? "" : ", ") + std::to_string(n) + " " + c;
    text += " [" + std::to_string(cell.failed()) + "/" + std::to_string(cell.runs) + " failed: " + causes + "]";
  }
  if (cell.collisions > 0) text += " (" + std::to_string(cell.collisions) + " collisions)";
  return text;
}

void PrintTable(const EvalOptions& o, const EvalResults& r) {
  std::printf("lateral RMSE (m, rear axle) over the completed runs of %d seeds: mean +- 95%% confidence half-width "
              "(t); [k/n failed: by cause] = runs that did not complete, not in the RMSE\n",
              o.seeds);
  std::printf("| scenario | plant | speed | lag/delay |");
  for (const std::string& c : o.controllers) std::printf(" %s |", c.c_str());
  std::printf("\n|---|---|---|---|");
  for (size_t i = 0; i < o.controllers.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const Row& row : r.rows) {
    std::printf("| %s |", row.label.c_str());
    for (const std::string& c : o.controllers) std::printf(" %s |", CellText(row.cells.at(c)).c_str());
    std::printf("\n");
  }
}

// One row per scenario, condition and controller: what the table shows, as numbers.
std::string SummaryCsv(const EvalOptions& o, const EvalResults& r) {
  std::string out = "scenario,plant,speed,lag,delay,controller,runs,completed,lateral_rmse_mean_m,lateral_rmse_ci95_m,"
                    "lateral_rmse_min_m,lateral_rmse_max_m,collisions";
  for (const std::string& c : kCauses) {
    std::string key = c;
    std::replace(key.begin(), key.end(), ' ', '_');
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char ch) { return std::tolower(ch); });
    out += ",failed_" + key;
  }
  out += ",failed_other,steer_rate_rms_mean_rad_s,lat_jerk_rms_mean_m_s3,speed_ratio_mean,shield_interventions,"
         "shield_time_share\n";
  const auto num = [](double x) { return std::isfinite(x) ? Num(x) : std::string(); };
  for (const Row& k : r.rows) {
    for (const std::string& name : o.controllers) {
      const Cell& cell = k.cells.at(name);
      const MeanCi s = MeanWithCi95(cell.rmse);
      const auto [lo, hi] = cell.rmse.empty() ? std::pair<double, double>{NAN, NAN}
                                               : std::pair<double, double>{*std::min_element(cell.rmse.begin(), cell.rmse.end()),
                                                                           *std::max_element(cell.rmse.begin(), cell.rmse.end())};
      out += k.scenario + "," + k.plant + "," + num(k.c.speed()) + "," + num(k.c.lag()) + "," + num(k.c.delay()) + "," + name +
             "," + std::to_string(cell.runs) + "," + std::to_string(s.n) + "," + num(s.mean) + "," + num(s.ci95) + "," +
             num(lo) + "," + num(hi) + "," + std::to_string(cell.collisions);
      int other = cell.failed();
      for (const std::string& c : kCauses) {
        const auto it = cell.failures.find(c);
        const int n = it == cell.failures.end() ? 0 : it->second;
        other -= n;
        out += "," + std::to_string(n);
      }
      out += "," + std::to_string(other) + "," + num(MeanWithCi95(cell.steer_rate).mean) + "," +
             num(MeanWithCi95(cell.lat_jerk).mean) + "," + num(MeanWithCi95(cell.speed_ratio).mean) + "," +
             num(MeanWithCi95(cell.shield_interventions).mean) + "," + num(MeanWithCi95(cell.shield_time_share).mean) +
             "\n";
    }
  }
  return out;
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

void WritePlots(const std::filesystem::path& dir, const EvalOptions& o, EvalResults& r) {
  int written = 0;
  // A box plot per condition: each controller's RMSE over its completed runs.
  for (const Row& k : r.rows) {
    std::vector<BoxGroup> groups;
    for (const std::string& name : o.controllers) {
      const Cell& cell = k.cells.at(name);
      groups.push_back({name + (cell.failed() ? " (" + std::to_string(cell.failed()) + " failed)" : ""), cell.rmse});
    }
    char file[256], title[256];
    std::snprintf(file, sizeof file, "rmse_%s_%s_v%g_lag%g_delay%g.png", k.scenario.c_str(), k.plant.c_str(), k.c.speed(),
                  k.c.lag(), k.c.delay());
    std::snprintf(title, sizeof title, "Lateral RMSE of the completed runs, %s, %s plant, %.1f m/s, lag %.2f s, delay %.2f s",
                  k.scenario.c_str(), k.plant.c_str(), k.c.speed(), k.c.lag(), k.c.delay());
    PlotBoxes(dir / file, title, "lateral RMSE (m)", groups);
    ++written;
  }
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
    PlotLines(dir / "training_curves.png", "Validation lateral RMSE during training (the checkpoint choice)", "environment steps",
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
  if (o.jobs < 1) throw InputError("--jobs: expected at least 1, got " + std::to_string(o.jobs));
  std::vector<Scenario> scenarios;
  for (const std::string& f : o.scenarios) scenarios.push_back(Scenario::Load(f));
  for (const std::string& c : o.controllers) {
    if (ControllerRegistry::Global().Get(c).learned()) PolicyFor(c, o.policies);  // checks early (Get: the name itself)
  }
  const GainTable gains = o.gains.empty() ? GainTable{} : LoadGainFile(o.gains);
  const std::optional<TyreParams> car = o.car.empty() ? std::nullopt : std::optional<TyreParams>(LoadCarFile(o.car));
  auto session = CreateSession(Backend::kLibsumo);
  EvalResults results;
  const long total = static_cast<long>(scenarios.size() * std::max<size_t>(1, o.speeds.size()) *
                                       std::max<size_t>(1, o.lags.size()) * std::max<size_t>(1, o.delays.size()) *
                                       o.controllers.size()) * o.seeds;
  ProgressLine progress("eval", "runs", total);
  long done = 0, failed = 0;
  IsolatedPool pool(o.jobs, [&](size_t, const IsolatedOutcome& iso) {
    ++done;
    if (FailedRun(iso)) ++failed;
    progress.Update(done, failed);
  });
  std::vector<RunId> ids;
  std::vector<std::unique_ptr<Episode>> episodes;  // until their runs have ended
  for (const Scenario& s : scenarios) {
    const std::vector<double> speeds = o.speeds.empty() ? std::vector<double>{s.ego.speed} : o.speeds;
    const std::vector<double> lags = o.lags.empty() ? std::vector<double>{s.ego.actuator.lag} : o.lags;
    const std::vector<double> delays = o.delays.empty() ? std::vector<double>{s.ego.actuator.delay} : o.delays;
    for (double v : speeds) {
      for (double lag : lags) {
        for (double delay : delays) {
          const bool first = v == speeds.front() && lag == lags.front() && delay == delays.front();
          episodes.push_back(EvalCondition(*session, s, Condition{EgoConditions{v, lag, delay, std::nullopt}, first}, o,
                                           gains, car, &results, pool, &ids));
        }
      }
    }
  }
  const std::vector<IsolatedOutcome> outcomes = pool.Wait();
  progress.Finish();
  // Counted in the order submitted: the tables and the JSON do not depend on which child ended first.
  for (size_t i = 0; i < ids.size(); ++i) {
    RunOutcome r;
    const nlohmann::json j = RunRecord(outcomes[i], ids[i], &results, &r);
    Row& row = results.rows[ids[i].row];
    CountRun(r, row.c, j, row.cells[ids[i].controller], &results);
  }
  session->Close();
  PrintTable(o, results);
  if (!o.json.empty()) WriteFileAtomic(o.json, results.runs.dump(2) + "\n");
  if (!o.csv.empty()) WriteFileAtomic(o.csv, SummaryCsv(o, results));
  if (!o.plots.empty()) WritePlots(o.plots, o, results);
  return 0;
}

}  // namespace ft
