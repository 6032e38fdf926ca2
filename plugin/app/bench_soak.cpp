#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "plugin/app/bench.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/fleet.h"
#include "plugin/scenario/scenario.h"
#include "policy/controller_factory.h"

namespace ft {
namespace {

// VmRSS of a process in MiB (from /proc), -1 if it is gone.
double RssMiB(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return -1.0;
}

// The sumo server this process spawned (traci), if any.
pid_t SumoChild() {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const auto close = line.rfind(')');
    if (close == std::string::npos || line.find("(sumo)") == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    int ppid = 0;
    rest >> state >> ppid;
    if (ppid == getpid()) return static_cast<pid_t>(std::stoi(entry.path().filename().string()));
  }
  return -1;
}

// A fleet in one simulation: every ego drives `steps` steps per life and is re-inserted, `episodes` times.
nlohmann::json SoakFleet(const BenchSoakOptions& o, const Scenario& s, bool* within_budget) {
  auto session = CreateSession(ParseBackend(o.backend));
  Fleet fleet(*session, s, o.egos, EpisodeOptions{});
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int i = 0; i < o.egos; ++i) controllers.push_back(MakeController("mpc", ControllerConfig{s.ego.vehicle, s.ego.actuator}));
  std::vector<FleetObservation> obs = fleet.Reset(s.seed);
  std::vector<int> driven(static_cast<size_t>(o.egos), 0), lives(static_cast<size_t>(o.egos), 0);
  nlohmann::json samples = nlohmann::json::array();
  double ours_100 = 0.0;
  int next_sample = 100;
  long sumo_steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (*std::min_element(lives.begin(), lives.end()) < o.episodes) {
    for (size_t i = 0; i < obs.size(); ++i) {
      // A life ends by itself (route end, ...) or after `steps` steps; StepWith resets its controller.
      const bool due = obs[i].driving && driven[i]++ >= o.steps && lives[i] < o.episodes;
      if (due) fleet.End(static_cast<int>(i));
      if (obs[i].ended || due) {
        ++lives[i];
        driven[i] = 0;
      }
    }
    obs = fleet.StepWith(controllers);
    fleet.TakeFinished();  // a trainer would consume them; kept, they are growth of our own making
    ++sumo_steps;
    const int done = *std::min_element(lives.begin(), lives.end());
    if (done >= next_sample) {
      const double ours = RssMiB(getpid());
      if (next_sample == 100) ours_100 = ours;
      samples.push_back({{"episode", next_sample}, {"rss_mib", ours}, {"sumo_rss_mib", 0.0}});
      std::fprintf(stderr, "\rsoak %d/%d lives per ego, RSS %.1f MiB", next_sample, o.episodes, ours);
      next_sample += 100;
    }
  }
  std::fprintf(stderr, "\n");
  session->Close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double end = samples.back()["rss_mib"].get<double>();
  const double growth = end - ours_100;
  *within_budget = o.max_growth_mb < 0 || growth <= o.max_growth_mb;
  std::printf("soak       %s, %s: %d egos in one SUMO, %d lives each of up to %d steps, %ld SUMO steps in %.1f s\n",
              o.scenario.c_str(), o.backend.c_str(), o.egos, o.episodes, o.steps, sumo_steps, wall);
  std::printf("rss        after 100 lives: %.1f MiB, after %d: %.1f MiB (growth %+.1f MiB)\n", ours_100, o.episodes, end,
              growth);
  if (o.max_growth_mb >= 0) {
    std::printf("budget     %s (at most %+.1f MiB after warm-up)\n", *within_budget ? "met" : "EXCEEDED", o.max_growth_mb);
  }
  return {{"scenario", o.scenario}, {"backend", o.backend}, {"egos", o.egos}, {"episodes", o.episodes},
          {"steps_per_episode", o.steps}, {"rss_mib_at_100", ours_100}, {"rss_mib_at_end", end},
          {"rss_growth_mib", growth}, {"sumo_steps", sumo_steps}, {"samples", samples}, {"wall_s", wall}};
}

}  // namespace

nlohmann::json BenchSoak(const BenchSoakOptions& o, bool* within_budget) {
  if (o.episodes < 200) throw InputError("bench soak: --episodes: expected at least 200 (100 are the warm-up)");
  const Scenario s = Scenario::Load(o.scenario);
  if (o.egos > 0) {
    if (o.backend != "libsumo") throw InputError("bench soak: --egos: runs on libsumo only");
    return SoakFleet(o, s, within_budget);
  }
  auto session = CreateSession(ParseBackend(o.backend));
  Episode episode(*session, s, EpisodeOptions{});
  auto controller = MakeController("mpc", ControllerConfig{s.ego.vehicle, s.ego.actuator});
  nlohmann::json samples = nlohmann::json::array();
  double ours_100 = 0, sumo_100 = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int e = 1; e <= o.episodes; ++e) {
    controller->Reset();
    EpisodeStep step = episode.Reset(s.seed + static_cast<std::uint64_t>(e));
    for (int k = 0; k < o.steps && !step.terminated && !step.truncated; ++k) step = episode.Step(controller->Act(step.state));
    if (e % 100 == 0) {
      const pid_t sumo = SumoChild();
      const double ours = RssMiB(getpid()), server = sumo > 0 ? RssMiB(sumo) : 0.0;
      if (e == 100) {
        ours_100 = ours;
        sumo_100 = server;
      }
      samples.push_back({{"episode", e}, {"rss_mib", ours}, {"sumo_rss_mib", server}});
      std::fprintf(stderr, "\rsoak %d/%d episodes, RSS %.1f MiB (sumo %.1f MiB)", e, o.episodes, ours, server);
    }
  }
  std::fprintf(stderr, "\n");
  session->Close();
  const nlohmann::json& last = samples.back();
  const double growth = last["rss_mib"].get<double>() - ours_100;
  const double sumo_growth = last["sumo_rss_mib"].get<double>() - sumo_100;
  *within_budget = o.max_growth_mb < 0 || (growth <= o.max_growth_mb && sumo_growth <= o.max_growth_mb);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("soak       %s, %s: %d resets of %d steps in %.1f s\n", o.scenario.c_str(), o.backend.c_str(), o.episodes,
              o.steps, wall);
  std::printf("rss        after 100: %.1f MiB, after %d: %.1f MiB (growth %+.1f MiB)\n", ours_100, o.episodes,
              last["rss_mib"].get<double>(), growth);
  if (o.backend == "traci") {
    std::printf("sumo rss   after 100: %.1f MiB, after %d: %.1f MiB (growth %+.1f MiB)\n", sumo_100, o.episodes,
                last["sumo_rss_mib"].get<double>(), sumo_growth);
  }
  if (o.max_growth_mb >= 0) {
    std::printf("budget     %s (at most %+.1f MiB after warm-up)\n", *within_budget ? "met" : "EXCEEDED", o.max_growth_mb);
  }
  return {{"scenario", o.scenario}, {"backend", o.backend}, {"episodes", o.episodes}, {"steps_per_episode", o.steps},
          {"rss_mib_at_100", ours_100}, {"rss_mib_at_end", last["rss_mib"]}, {"rss_growth_mib", growth},
          {"sumo_rss_growth_mib", sumo_growth}, {"samples", samples}, {"wall_s", wall}};
}

}  // namespace ft
