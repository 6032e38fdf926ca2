#include "plugin/evaluation/tune.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/progress.h"
#include "plugin/evaluation/gain_search.h"
#include "plugin/evaluation/identify.h"
#include "plugin/isolation/isolated.h"
#include "plugin/scenario/controller_choice.h"
#include "plugin/scenario/episode.h"
#include "policy/controller_factory.h"
#include "policy/controller_registry.h"

namespace ft {
namespace {

// The slow end of the actuator range the bundled policies train over (randomize: lag and delay maxima).
constexpr ActuatorParams kSlowestTrainedActuator{0.3, 0.2};

// The scenarios of one split, each with its episode (the reference is built once).
struct Split {
  std::vector<Scenario> scenarios;
  std::vector<std::unique_ptr<Episode>> episodes;
  Split(Session& session, const std::vector<std::string>& files, VehicleModel::Kind plant) {
    EpisodeOptions o;
    o.conditions.plant = plant;
    for (const std::string& f : files) scenarios.push_back(Scenario::Load(f));
    for (const Scenario& s : scenarios) {
      episodes.push_back(std::make_unique<Episode>(session, s, o));
      episodes.back()->Prepare();  // once here, not in every run's child
    }
  }
};

// How a search goes: runs at once, and its progress line (on a terminal).
struct SearchRun {
  int jobs = 1;
  TyreParams car;  ///< what the dynamic-model controllers assume
  ProgressLine* progress = nullptr;
  long trials = 0, failed_runs = 0;
};

// The mean over scenarios, speeds and actuators of the rear-axle lateral RMSE (the benchmark's measure)
// plus 0.01 m per rad/s of steering-rate RMS; a run that does not complete counts 1 m more than its
// RMSE so far, so the search keeps away from failing and can still climb out of it.
double Objective(Split& split, const std::string& name, const std::map<std::string, double>& gains,
                 const std::vector<double>& speeds, SearchRun& run) {
  struct Id {
    size_t scenario;
    double speed;
  };
  std::vector<Id> ids;
  // Each run in a child process: a SUMO crash costs this run (counted as failing at 1 m), not the search.
  IsolatedPool pool(run.jobs);
  for (size_t i = 0; i < split.episodes.size(); ++i) {
    const EgoSpec& ego = split.scenarios[i].ego;
    // The nominal actuator, and the slow end of the range the learners are trained over.
    for (const ActuatorParams& actuator : {ego.actuator, kSlowestTrainedActuator}) {
      for (double speed : speeds) {
        split.episodes[i]->SetConditions(speed, actuator);  // the child forked next sees these
        auto controller = MakeClassicController(name, ControllerConfig{ego.vehicle, ego.actuator, run.car}, gains);
        pool.Submit([&] {
          const RunOutcome r = RunEpisode(*split.episodes[i], *controller, split.scenarios[i].seed);
          const double v = r.metrics.lateral_rmse_m + (r.metrics.completed ? 0.01 * r.metrics.steer_rate_rms : 1.0);
          return std::string(reinterpret_cast<const char*>(&v), sizeof v) + (r.metrics.completed ? "c" : "f");  // bit for bit
        });
        ids.push_back({i, speed});
      }
    }
  }
  const std::vector<IsolatedOutcome> outcomes = pool.Wait();
  double sum = 0.0;
  for (size_t k = 0; k < outcomes.size(); ++k) {  // in order: the sum does not depend on which child ended first
    const IsolatedOutcome& o = outcomes[k];
    double v = 2.0;
    if (o.ok && o.payload.size() == sizeof v + 1) {
      std::memcpy(&v, o.payload.data(), sizeof v);
      if (o.payload.back() != 'c') ++run.failed_runs;
    } else if (o.crashed()) {
      ++run.failed_runs;
      if (run.progress) run.progress->Finish();
      std::fprintf(stderr, "tune: %s on %s at %.1f m/s ended in a crash (%s), most likely SUMO's; counted as a "
                   "failed run: 2 m (1 m more than an RMSE taken as 1 m)\n",
                   name.c_str(), split.scenarios[ids[k].scenario].file.c_str(), ids[k].speed, o.Describe().c_str());
    } else {
      throw RuntimeFailure("tune: the run of " + name + " on " + split.scenarios[ids[k].scenario].file.string() +
                           " stopped: " + o.Describe());
    }
    sum += v;
  }
  ++run.trials;
  if (run.progress) run.progress->Update(run.trials, run.failed_runs);
  return sum / static_cast<double>(outcomes.size());
}

Gains DefaultGains(const std::string& name) {
  auto c = MakeClassicController(name, ControllerConfig{}, {});
  std::map<std::string, double> out;
  for (const GainRef& g : c->Gains()) out[g.name] = *g.value;
  return out;
}

nlohmann::json TuneOne(const std::string& name, Split& train, Split& validation, const std::vector<double>& speeds,
                       int jobs, const TyreParams& car) {
  Gains gains = DefaultGains(name);
  const Gains defaults = gains;
  std::vector<std::pair<Gains, double>> candidates;
  int trials = 0;
  const std::vector<double> factors{2.0, 1.4, 1.15};
  constexpr int kRounds = 2;
  // The search may stop early: its trials are at most the first point and two per gain, round and factor.
  ProgressLine search_progress("tune " + name, "trials", static_cast<long>(1 + 2 * kRounds * factors.size() * gains.size()),
                               true, "runs failed");
  SearchRun search{jobs, car, &search_progress};
  const auto objective = [&](const Gains& g) {
    const double obj = Objective(train, name, g, speeds, search);
    if (candidates.empty()) candidates.emplace_back(g, obj);  // the defaults: the first candidate
    return obj;
  };
  CoordinateSearch(&gains, factors, kRounds, objective,
                   [&](const Gains& g, double obj, int trial) {
                     candidates.emplace_back(g, obj);
                     search_progress.Finish();
                     std::fprintf(stderr, "tune       %s: trial %d, training objective %.4f m\n", name.c_str(), trial, obj);
                   },
                   &trials);
  search_progress.Finish();
  // Chosen on validation: the search's path, each point judged on scenarios it never saw.
  size_t chosen = 0;
  double chosen_val = INFINITY, default_val = NAN;
  ProgressLine choice_progress("tune " + name + " validation", "candidates", static_cast<long>(candidates.size()), false,
                               "runs failed");
  SearchRun choice{jobs, car, &choice_progress};
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double v = Objective(validation, name, candidates[i].first, speeds, choice);
    if (i == 0) default_val = v;
    if (v < chosen_val) {
      chosen_val = v;
      chosen = i;
    }
  }
  choice_progress.Finish();
  std::printf("tune       %s: %d trials, %zu candidates; validation objective %.4f m (defaults %.4f m); training %.4f m:",
              name.c_str(), trials, candidates.size(), chosen_val, default_val, candidates[chosen].second);
  nlohmann::json g, d;
  for (const auto& [key, value] : candidates[chosen].first) {
    std::printf(" %s=%.4g", key.c_str(), value);
    g[key] = value;
  }
  for (const auto& [key, value] : defaults) d[key] = value;
  std::printf("\n");
  return {{"gains", g},
          {"default_gains", d},
          {"training_objective_m", candidates[chosen].second},
          {"validation_objective_m", chosen_val},
          {"default_validation_objective_m", default_val},
          {"trials", trials},
          {"candidates", candidates.size()}};
}

bool IsTunable(const std::string& name) { return static_cast<bool>(ControllerRegistry::Global().Get(name).make_tunable); }

}  // namespace

int RunTune(const TuneOptions& o, const std::string& command_line) {
  const std::vector<std::string> tunable = TunableControllerNames();
  const std::vector<std::string> names = o.controllers.empty() ? tunable : o.controllers;
  for (const std::string& n : names) {
    if (!IsTunable(n)) {  // Get, inside, names the known controllers for an unknown one
      std::string list;
      for (const std::string& t : tunable) list += (list.empty() ? "" : ", ") + t;
      throw InputError("--controllers: " + n + " has no tunable gains (tunable: " + list + ")");
    }
  }
  if (o.jobs < 1) throw InputError("--jobs: expected at least 1, got " + std::to_string(o.jobs));
  const VehicleModel::Kind plant = *ParsePlant(o.plant);
  const TyreParams car = o.car.empty() ? PlantCar(plant) : LoadCarFile(o.car);
  auto session = CreateSession(Backend::kLibsumo);
  Split train(*session, o.scenarios, plant), validation(*session, o.validation, plant);
  nlohmann::json out{{"command", command_line},
                     {"plant", o.plant},
                     {"speeds", o.speeds},
                     {"scenarios", o.scenarios},
                     {"validation", o.validation},
                     {"controllers", nlohmann::json::object()}};
  for (const std::string& n : names) {
    out["controllers"][n] = TuneOne(n, train, validation, o.speeds, o.jobs, car);
    WriteFileAtomic(o.out, out.dump(2) + "\n");  // what is tuned so far survives an interruption
  }
  session->Close();
  std::printf("tune       gains in %s (eval --gains %s)\n", o.out.c_str(), o.out.c_str());
  return 0;
}

GainTable LoadGainFile(const std::string& path) {
  const nlohmann::json j = ReadJsonFile(path);
  if (!j.is_object() || !j.contains("controllers") || !j["controllers"].is_object()) {
    throw InputError(path + ": controllers: expected an object of controller -> {gains: {...}} (a file from `tune`)");
  }
  GainTable table;
  for (const auto& [name, entry] : j["controllers"].items()) {
    if (!ControllerRegistry::Global().Find(name) || !IsTunable(name)) {
      throw InputError(path + ": controllers." + name + ": expected a controller with tunable gains");
    }
    if (!entry.is_object() || !entry.contains("gains") || !entry["gains"].is_object()) {
      throw InputError(path + ": controllers." + name + ".gains: expected an object of gain -> number");
    }
    for (const auto& [gain, value] : entry["gains"].items()) {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() <= 0) {
        throw InputError(path + ": controllers." + name + ".gains." + gain + ": expected a positive number");
      }
      table[name][gain] = value.get<double>();
    }
    try {
      MakeClassicController(name, ControllerConfig{}, table[name]);  // an unknown gain is named here
    } catch (const InputError& e) {
      throw InputError(path + ": controllers." + name + ": " + e.what());
    }
  }
  return table;
}

std::unique_ptr<Controller> MakeControllerWithGains(const std::string& name, const std::string& policy,
                                                    const std::string& fallback_policy, const VehicleParams& vehicle,
                                                    const ActuatorParams& actuator, const GainTable& table,
                                                    const TyreParams& car) {
  const auto it = table.find(name);
  // With a policy too, MakeNamedController refuses it for a classic controller, as without gains.
  if (it == table.end() || !policy.empty()) {
    return MakeNamedController(name, policy, fallback_policy, vehicle, actuator, {}, car);
  }
  return MakeClassicController(name, ControllerConfig{vehicle, actuator, car}, it->second);
}

}  // namespace ft
