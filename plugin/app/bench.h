#pragma once
// `frenettrack bench ...`: benchmarks whose figures README.md and docs/ quote. Each prints a human summary and,
// with --json, writes the fields named in the interface.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ft {

struct BenchFrenetOptions {
  double length = 5000.0;  ///< m of reference line
  long queries = 1000000;  ///< warm queries per repetition (cold: a tenth)
  int repeats = 5;         ///< the median repetition is reported
};

/// Matching + conversion cost per query, warm-started and cold, on a winding reference.
nlohmann::json BenchFrenet(const BenchFrenetOptions& options);

}  // namespace ft

namespace ft {

struct BenchTrackOptions {
  std::vector<std::string> controllers;  ///< default: the classic ones
  std::vector<double> speeds;            ///< default: 10, 20
  std::vector<double> lags, delays;      ///< plant actuator; default: ideal, nominal, mismatched
  double model_lag = -1, model_delay = -1;  ///< controllers' assumed actuator; default: the plant's
  std::string path = "clothoid_road";
  std::string vehicle_model = "kinematic";
  double dt = 0.05;
  std::vector<std::string> gains;  ///< "controller.gain=value" overrides
  bool tune = false;               ///< search the gains instead of reporting a table
};

/// Each controller x speed x actuator on a built-in path with the vehicle model; a JSON list.
nlohmann::json BenchTrack(const BenchTrackOptions& options);

}  // namespace ft

namespace ft {

struct BenchCosimOptions {
  std::string scenario;
  std::string controller = "pure_pursuit";
  int repeats = 5;
  std::string python;  ///< a python3 with SUMO's libsumo bindings: also time scripts/bench/peer_loop.py
  std::vector<int> egos;  ///< egos sharing one SUMO, per row (ego steps per second); empty = one ego
  std::vector<long> traffic;  ///< background vehicles per row (the scenario's own traffic replaced); empty = one row
};

/// The co-simulation loop against a bare SUMO run of the same scenario, libsumo and libtraci.
nlohmann::json BenchCosim(const BenchCosimOptions& options);

}  // namespace ft

namespace ft {

struct BenchDdpgOptions {
  std::vector<int> hidden = {64, 64};
  int batch = 128, obs = 8, act = 2;
  std::string torch;  ///< a python3 with torch: also time scripts/bench/ddpg_update_torch.py
};

/// DDPG gradient updates per second, single thread.
nlohmann::json BenchDdpg(const BenchDdpgOptions& options);

struct BenchTrainOptions {
  std::string scenario;
  std::vector<int> egos = {1, 16};  ///< one training per entry
  long long steps = 20000;
  double speed = 15.0;  ///< m/s, fixed
  int train_every = 1;  ///< one update per this many transitions
  bool overlap = false; ///< each entry of egos also with the learning on a second thread
  std::string torch;    ///< a python3 with torch: also train with scripts/bench/train_ddpg_torch.py
  std::string sb3;      ///< a python3 with stable-baselines3: also train its DDPG on the same task
  int seeds = 1;        ///< each learner trained with seeds 1..seeds
};

/// The test set-up's .venv/bin/python (which has stable-baselines3), or "" when there is no source tree.
std::string DefaultSb3Python();

/// Training throughput (steps/s) and the RMSE after it, per number of egos: `rows`, one each (and the Python one).
nlohmann::json BenchTrain(const BenchTrainOptions& options);

}  // namespace ft

namespace ft {

/// Runs a comparison script (`command`, through the shell) and parses the JSON object it prints last.
/// @throws RuntimeFailure naming `what` when it cannot run, fails, or prints no JSON.
nlohmann::json RunJsonCommand(const std::string& command, const std::string& what);

}  // namespace ft

namespace ft {

struct BenchSoakOptions {
  std::string scenario;
  std::string backend = "libsumo";
  int episodes = 1000;
  int steps = 20;              ///< steps driven per episode before the next reset
  double max_growth_mb = -1;   ///< >= 0: fail (exit 1) when RSS grows more than this after warm-up
  int egos = 0;                ///< > 0: that many egos in one SUMO, each re-inserted `episodes` times (no reload)
};

/// Episode resets in one process: resident memory (ours, and the sumo server's with traci) after the
/// warm-up (episode 100) and at the end; flat means it stops growing once SUMO's caches are warm.
nlohmann::json BenchSoak(const BenchSoakOptions& options, bool* within_budget);

}  // namespace ft
