#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "plugin/app/bench.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/scenario.h"
#include "policy/common/errors.h"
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

}  // namespace

nlohmann::json BenchSoak(const BenchSoakOptions& o, bool* within_budget) {
  if (o.episodes < 200) throw InputError("bench soak: --episodes: expected at least 200 (100 are the warm-up)");
  const Scenario s = Scenario::Load(o.scenario);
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
