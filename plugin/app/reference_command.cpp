// `frenettrack reference`: the reference each scenario's route gets, measured as a driver would feel it.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/format.h"
#include "plugin/app/commands.h"
#include "plugin/scenario/net_file.h"
#include "plugin/scenario/reference_stats.h"
#include "plugin/scenario/scenario.h"

namespace ft {
namespace {

struct Args {
  std::vector<std::string> scenarios;
  int seeds = 0;
  std::string json;
};

int RunReference(const Args& a) {
  nlohmann::json rows = nlohmann::json::array();
  std::printf("%-28s %5s %9s %9s %11s %11s %12s %6s\n", "scenario", "seed", "length_m", "kappa_max", "dkappa_p99",
              "dkappa_max", "lane_dev_max", "eased");
  for (const std::string& file : a.scenarios) {
    Scenario s = Scenario::Load(file);
    if (s.ego.route.empty()) {
      throw InputError(file + ": ego.from/ego.to: routed by SUMO at run time; the reference command needs "
                       "ego.route (a list or {random: ...})");
    }
    const NetFile net = NetFile::Load(s.net);
    const int seeds = s.ego.random_route ? std::max(1, a.seeds) : 1;
    for (int k = 0; k < seeds; ++k) {
      const std::uint64_t seed = a.seeds > 0 && s.ego.random_route ? static_cast<std::uint64_t>(k + 1) : s.seed;
      RouteReference ref;
      if (s.ego.random_route) s.ResolveRoute(net, seed, &ref);
      if (ref.spans.empty()) {
        ref = BuildRouteReference(net, s.ego.route, s.ego.lane, s.ego.depart_pos, file + ": ego.route",
                                  s.ReferenceFor(s.ego));
      }
      const ReferenceStats st = MeasureReference(ref, s.ReferenceFor(s.ego));
      std::printf("%-28s %5llu %9.1f %9.4f %11.5f %11.5f %12.3f %6d\n", s.file.filename().string().c_str(),
                  static_cast<unsigned long long>(seed), st.length, st.kappa_max, st.dkappa_p99, st.dkappa_max,
                  st.lane_deviation_max, st.eased_corners);
      rows.push_back({{"scenario", s.file.string()},
                      {"seed", seed},
                      {"edges", s.ego.route.size()},
                      {"length_m", st.length},
                      {"kappa_max", st.kappa_max},
                      {"dkappa_p99", st.dkappa_p99},
                      {"dkappa_max", st.dkappa_max},
                      {"lane_deviation_max_m", st.lane_deviation_max},
                      {"corridor_excess_max_m", st.corridor_excess_max},
                      {"eased_corners", st.eased_corners}});
    }
  }
  if (!a.json.empty()) WriteFileAtomic(a.json, rows.dump(2) + "\n");
  return kExitOk;
}

}  // namespace

void AddReferenceCommand(CLI::App& app, CommandAction& action) {
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("reference", "Measure the reference each scenario's route gets (no SUMO)");
  cmd->add_option("scenarios", a->scenarios, "Scenario files")->required();
  cmd->add_option("--seeds", a->seeds, "Random routes: draw seeds 1..N (default: the scenario's seed)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--json", a->json, "Write the rows as JSON");
  cmd->callback([a, &action] { action = [a] { return RunReference(*a); }; });
}

}  // namespace ft
