#include <chrono>
#include <cstdio>

#include "plugin/app/bench.h"
#include "plugin/app/cli.h"
#include "policy/common/errors.h"
#include "plugin/scenario/episode.h"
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
};

CosimTiming TimeCosim(Backend backend, const Scenario& s, const std::string& controller_name, int repeats) {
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
    while (!step.terminated && !step.truncated) {
      step = episode.Step(controller->Act(step.state));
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
  return t;
}

}  // namespace

nlohmann::json BenchCosim(const BenchCosimOptions& o) {
  const Scenario s = Scenario::Load(o.scenario);
  // Bare: the same scenario and ego route, the ego driven by SUMO itself; as many steps as the co-simulation.
  const CosimTiming cosim = TimeCosim(Backend::kLibsumo, s, o.controller, o.repeats);
  Scenario bare_s = s;
  bare_s.duration = static_cast<double>(cosim.steps / o.repeats) * s.step_length;
  auto session = CreateSession(Backend::kLibsumo);
  double bare_total = 0.0;
  long bare_steps = 0;
  for (int r = 0; r < o.repeats; ++r) {
    const PlainRunSummary p = RunPlain(*session, bare_s, s.seed);
    bare_total += p.loop_time_s;
    bare_steps += p.steps;
  }
  session->Close();
  const CosimTiming traci = TimeCosim(Backend::kTraci, s, o.controller, 1);
  double python_us = 0.0;
  if (!o.python.empty()) {
    // The peers' loop, run right after ours on the same machine.
    const std::string script = BundledFile("scripts/bench/peer_loop.py").string();
    const std::string cmd = o.python + " " + script + " " + s.file.string() + " " + std::to_string(o.repeats);
    python_us = RunJsonCommand(cmd, "bench cosim --python")["python_step_us"].get<double>();
  }
  const double bare_us = 1e6 * bare_total / static_cast<double>(bare_steps);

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
  return out;
}

}  // namespace ft
