#include <chrono>
#include <cstdio>
#include <limits>

#include "common/errors.h"
#include "plugin/app/bench.h"
#include "plugin/app/cli.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/fleet.h"
#include "plugin/scenario/plain_run.h"
#include "plugin/scenario/scenario.h"
#include "policy/controller_factory.h"

namespace ft {
namespace {

double Seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

// Mean wall time per step of the co-simulated episode (load excluded), and the socket round trips.
struct CosimTiming {
  double step_us = 0.0, control_us = 0.0;
  long steps = 0;
  double round_trips_per_step = 0.0;
  double mean_running = 0.0;  ///< vehicles in the net, mean over the steps
};

CosimTiming TimeCosim(Backend backend, const Scenario& s, const std::string& controller_name, int repeats,
                      long max_steps = std::numeric_limits<long>::max(), bool count_vehicles = false) {
  auto session = CreateSession(backend);
  Episode episode(*session, s, EpisodeOptions{});
  auto controller = MakeController(controller_name, ControllerConfig{s.ego.vehicle, s.ego.actuator});
  CosimTiming t;
  double total = 0.0;
  for (int r = 0; r < repeats; ++r) {
    controller->Reset();
    EpisodeStep step = episode.Reset(s.seed);
    const long trips0 = session->RoundTrips();
    const auto t0 = std::chrono::steady_clock::now();
    long n = 0;
    while (!step.terminated && !step.truncated && n < max_steps) {
      step = episode.Step(controller->Act(step.state));
      if (count_vehicles) t.mean_running += session->RunningVehicles();  // the bare loop reads it too
      ++n;
    }
    total += Seconds(t0);
    t.steps += n;
    t.round_trips_per_step = static_cast<double>(session->RoundTrips() - trips0) / static_cast<double>(n);
    t.control_us += episode.CurrentMetrics().control_step_us;
  }
  session->Close();
  t.step_us = 1e6 * total / static_cast<double>(t.steps);
  t.control_us /= repeats;
  t.mean_running /= static_cast<double>(t.steps);
  return t;
}

// Mean bare SUMO step (us) of `s` with the ego as a plain SUMO car, `steps` steps per run.
double TimeBare(const Scenario& s, long steps, int repeats, double* mean_running) {
  Scenario bare_s = s;
  bare_s.duration = static_cast<double>(steps) * s.step_length;
  auto session = CreateSession(Backend::kLibsumo);
  double total = 0.0, running = 0.0;
  long n = 0;
  for (int r = 0; r < repeats; ++r) {
    const PlainRunSummary p = RunPlain(*session, bare_s, s.seed);
    total += p.loop_time_s;
    n += p.steps;
    running += p.mean_running * static_cast<double>(p.steps);
  }
  session->Close();
  if (mean_running != nullptr) *mean_running = running / static_cast<double>(n);
  return 1e6 * total / static_cast<double>(n);
}

// One row per traffic level: the scenario's background traffic replaced by `n` generated vehicles.
nlohmann::json BenchCosimTraffic(const BenchCosimOptions& o, const Scenario& base) {
  // SUMO's own step grows to tens of ms with thousands of vehicles (the sublane model): fewer steps there.
  const auto max_steps = [](long vehicles) -> long { return vehicles >= 5000 ? 150 : vehicles >= 1000 ? 300 : 1000; };
  const NetFile net = NetFile::Load(base.net);
  const double lane_km = PassengerLaneKm(net);
  if (lane_km <= 0) throw InputError(base.file.string() + ": net: no lane a passenger car may use, so no traffic to add");
  nlohmann::json rows = nlohmann::json::array();
  std::printf("bench cosim --traffic: %s (%.1f passenger lane-km), controller %s (loading excluded)\n",
              base.file.c_str(), lane_km, o.controller.c_str());
  std::printf("  %8s %9s %13s %15s %9s %7s %5s\n", "traffic", "vehicles", "bare_step_us", "cosim_step_us", "overhead",
              "steps", "runs");
  for (const long n : o.traffic) {
    Scenario s = base;
    s.routes.clear();
    s.traffic.reset();
    if (n > 0) s.traffic = TrafficSpec{static_cast<double>(n) / lane_km};
    const int repeats = n >= 1000 ? 1 : 3;
    const CosimTiming cosim = TimeCosim(Backend::kLibsumo, s, o.controller, repeats, max_steps(n), true);
    double bare_running = 0.0;
    const double bare_us = TimeBare(s, cosim.steps / repeats, repeats, &bare_running);
    nlohmann::json row;
    row["traffic"] = n;
    row["vehicles"] = cosim.mean_running;
    row["bare_vehicles"] = bare_running;
    row["steps"] = cosim.steps / repeats;
    row["bare_step_us"] = bare_us;
    row["cosim_step_us"] = cosim.step_us;
    row["cosim_control_step_us"] = cosim.control_us;
    row["overhead_ratio"] = cosim.step_us / bare_us;
    rows.push_back(row);
    std::printf("  %8ld %9.0f %13.1f %15.1f %9.2f %7ld %5d\n", n, cosim.mean_running, bare_us, cosim.step_us,
                cosim.step_us / bare_us, cosim.steps / repeats, repeats);
    std::fflush(stdout);
  }
  nlohmann::json out;
  out["scenario"] = base.file.string();
  out["controller"] = o.controller;
  out["passenger_lane_km"] = lane_km;
  out["rows"] = rows;
  return out;
}

// One row per fleet size: ego steps per second with that many egos sharing one SUMO.
nlohmann::json BenchCosimEgos(const BenchCosimOptions& o, const Scenario& s) {
  constexpr long kSteps = 600;  // SUMO steps per row (60 s simulated at 0.1 s)
  nlohmann::json rows = nlohmann::json::array();
  std::printf("bench cosim --egos: %s, controller %s, %ld SUMO steps per row (loading excluded)\n", s.file.c_str(),
              o.controller.c_str(), kSteps);
  std::printf("  %5s %10s %14s %16s %8s %9s %10s\n", "egos", "ego_steps", "sumo_step_us", "ego_steps_per_s",
              "speedup", "episodes", "collisions");
  double one = 0.0;
  for (const int n : o.egos) {
    auto session = CreateSession(Backend::kLibsumo);
    Fleet fleet(*session, s, n, EpisodeOptions{});
    std::vector<std::unique_ptr<Controller>> controllers;
    for (int i = 0; i < n; ++i) controllers.push_back(MakeController(o.controller, ControllerConfig{s.ego.vehicle, s.ego.actuator}));
    fleet.Reset(s.seed);
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < kSteps; ++k) fleet.StepWith(controllers);
    const double wall = Seconds(t0);
    long collisions = 0;
    for (const Metrics& m : fleet.finished()) collisions += m.collisions + m.insertion_collisions;
    session->Close();
    const double rate = static_cast<double>(fleet.ego_steps()) / wall;
    if (one == 0.0) one = rate / n;  // the first row's rate per ego
    nlohmann::json row;
    row["egos"] = n;
    row["sumo_steps"] = kSteps;
    row["ego_steps"] = fleet.ego_steps();
    row["sumo_step_us"] = 1e6 * wall / static_cast<double>(kSteps);
    row["ego_steps_per_s"] = rate;
    row["episodes_ended"] = static_cast<long>(fleet.finished().size());
    row["collisions"] = collisions;
    rows.push_back(row);
    std::printf("  %5d %10ld %14.1f %16.0f %8.2f %9zu %10ld\n", n, fleet.ego_steps(), 1e6 * wall / kSteps, rate,
                rate / (one * static_cast<double>(o.egos.front())), fleet.finished().size(), collisions);
    std::fflush(stdout);
  }
  nlohmann::json out;
  out["scenario"] = s.file.string();
  out["controller"] = o.controller;
  out["rows"] = rows;
  return out;
}

}  // namespace

nlohmann::json BenchCosim(const BenchCosimOptions& o) {
  const Scenario s = Scenario::Load(o.scenario);
  if (!o.traffic.empty()) return BenchCosimTraffic(o, s);
  if (!o.egos.empty()) return BenchCosimEgos(o, s);
  // Bare: the same scenario and ego route, the ego driven by SUMO itself; as many steps as the co-simulation.
  const CosimTiming cosim = TimeCosim(Backend::kLibsumo, s, o.controller, o.repeats);
  const double bare_us = TimeBare(s, cosim.steps / o.repeats, o.repeats, nullptr);
  const CosimTiming traci = TimeCosim(Backend::kTraci, s, o.controller, 1);
  double python_us = 0.0;
  if (!o.python.empty()) {
    // The peers' loop, run right after ours on the same machine.
    const std::string script = BundledFile("scripts/bench/peer_loop.py").string();
    const std::string cmd = o.python + " " + script + " " + s.file.string() + " " + std::to_string(o.repeats);
    python_us = RunJsonCommand(cmd, "bench cosim --python")["python_step_us"].get<double>();
  }
  // Our own Python module (build/python beside the binary) stepping the same scenario, when it is built.
  nlohmann::json env_loop;
  const std::filesystem::path module_dir = ExecutableDir() / "python";
  if (!o.python.empty() && std::filesystem::exists(module_dir / "frenettrack" / "__init__.py")) {
    const std::string script = BundledFile("scripts/bench/env_loop.py").string();
    env_loop = RunJsonCommand(o.python + " " + script + " " + module_dir.string() + " " + s.file.string() + " " +
                                  std::to_string(o.repeats),
                              "bench cosim --python (frenettrack.Env)");
  }

  nlohmann::json out;
  out["scenario"] = s.file.string();
  out["controller"] = o.controller;
  out["steps"] = cosim.steps / o.repeats;
  out["bare_step_us"] = bare_us;
  out["cosim_step_us"] = cosim.step_us;
  out["cosim_control_step_us"] = cosim.control_us;
  out["traci_cosim_step_us"] = traci.step_us;
  out["traci_round_trips_per_step"] = traci.round_trips_per_step;
  out["overhead_ratio"] = cosim.step_us / bare_us;
  out["steps_per_s"] = 1e6 / cosim.step_us;
  if (python_us > 0) {
    out["python_libsumo_step_us"] = python_us;
    out["speedup_vs_python"] = python_us / cosim.step_us;
  }
  if (!env_loop.is_null()) {
    // JSON names: what env_loop.py measured, prefixed with where it ran.
    const std::pair<const char*, const char*> keys[] = {{"env_step_us", "python_env_step_us"},
                                                        {"python_overhead_us", "python_env_overhead_us"},
                                                        {"agent_step_us", "python_agent_step_us"},
                                                        {"agent_python_overhead_us", "python_agent_overhead_us"},
                                                        {"cpp_step_us", "python_env_cpp_step_us"}};
    for (const auto& [from, to] : keys) out[to] = env_loop[from];
    if (python_us > 0) out["python_env_speedup_vs_python"] = python_us / env_loop["env_step_us"].get<double>();
  }
  std::printf("bench cosim: %s, %ld steps, controller %s, mean of %d runs each (loading excluded)\n", s.file.c_str(),
              cosim.steps / o.repeats, o.controller.c_str(), o.repeats);
  std::printf("  bare SUMO step (ego as a SUMO car): %8.1f us\n", bare_us);
  std::printf("  co-simulation step, libsumo:        %8.1f us  (overhead ratio %.2f; %.0f steps/s)\n", cosim.step_us,
              cosim.step_us / bare_us, 1e6 / cosim.step_us);
  std::printf("  co-simulation step, libtraci:       %8.1f us  (%.1f socket round trips per step)\n", traci.step_us,
              traci.round_trips_per_step);
  if (python_us > 0) {
    std::printf("  Python loop on libsumo (peers):     %8.1f us  (ours is %.2fx faster)\n", python_us,
                python_us / cosim.step_us);
  }
  if (!env_loop.is_null()) {
    const double env_us = env_loop["env_step_us"].get<double>();
    std::printf("  frenettrack.Env from Python:        %8.1f us  (Python overhead %.1f us; %.2fx the peers' loop)\n",
                env_us, env_loop["python_overhead_us"].get<double>(), python_us > 0 ? python_us / env_us : 0.0);
    std::printf("    the same episodes looped in C++:  %8.1f us  (in that process, interleaved)\n",
                env_loop["cpp_step_us"].get<double>());
    std::printf("  frenettrack.Env, RL agent's loop:   %8.1f us  (Python overhead %.1f us; bundled DDPG on obs)\n",
                env_loop["agent_step_us"].get<double>(), env_loop["agent_python_overhead_us"].get<double>());
  }
  return out;
}

}  // namespace ft
