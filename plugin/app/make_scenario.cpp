#include "plugin/app/make_scenario.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <sstream>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/format.h"
#include "plugin/app/commands.h"
#include "plugin/scenario/net_file.h"
#include "plugin/scenario/scenario.h"

namespace ft {
namespace {

// Edge ids of OSM imports hold '#', '[', '-' and the like: always a double-quoted YAML scalar.
std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string MakeScenario(const MakeScenarioOptions& o) {
  namespace fs = std::filesystem;
  const fs::path out = fs::absolute(o.out).lexically_normal();
  const fs::path net = fs::absolute(o.net).lexically_normal();
  NetFile::Load(net);  // a clear error for a bad net before anything else
  std::error_code ec;
  if (!fs::is_directory(out.parent_path(), ec)) {
    throw InputError(o.out + ": --out: expected a file in an existing folder");
  }
  fs::path rel = net.lexically_relative(out.parent_path());
  if (rel.empty() || *rel.begin() == "..") rel = net;  // outside the scenario's folder: absolute is clearer
  const std::string head = "net: " + Quote(rel.string()) + "\n";
  const std::string tail = "traffic: {density: " + Num(o.density) + "}\nseed: " + std::to_string(o.seed) + "\n";
  const std::string ego_rest = "  speed: " + Num(o.speed) + "\n  plant: dynamic\n";

  // Drawn by the scenario loader itself, so the route is exactly what `ego.route: {random: ...}` would give.
  const fs::path probe = out.parent_path() / ("." + out.filename().string() + ".draft");
  WriteFileAtomic(probe, head + "ego:\n  route: {random: {min_length: " + Num(o.min_length) +
                             ", prefer_curved: " + (o.prefer_curved ? "true" : "false") + "}}\n" + ego_rest + tail);
  Scenario drawn;
  try {
    drawn = Scenario::Load(probe);
  } catch (const InputError& e) {
    fs::remove(probe, ec);
    // Name what the user gave (the net and the option), not the draft file.
    std::string msg = e.what();
    const std::string draft = probe.string() + ": ego.route.random";
    if (msg.rfind(draft, 0) == 0) msg = o.net + ": --min-length" + msg.substr(draft.size());
    throw InputError(msg);
  } catch (...) {
    fs::remove(probe, ec);
    throw;
  }
  fs::remove(probe, ec);

  std::string route;
  for (const std::string& id : drawn.ego.route) route += (route.empty() ? "" : ", ") + Quote(id);
  std::ostringstream text;
  text << "# Written by `frenettrack scenario " << o.net << " --out " << o.out << " --seed " << o.seed
       << "`: a random\n# drivable route of at least " << Num(o.min_length)
       << " m for the ego among generated traffic. Edit freely.\n"
       << head << "ego:\n  route: [" << route << "]\n" << ego_rest << tail;
  WriteFileAtomic(out, text.str());
  try {
    Scenario::Load(out);
  } catch (...) {
    fs::remove(out, ec);
    throw;
  }
  const NetFile n = NetFile::Load(net);
  double length = 0.0;
  for (const std::string& id : drawn.ego.route) length += n.FindEdge(id)->lanes[static_cast<size_t>(drawn.ego.lane)].length;
  return "scenario: wrote " + o.out + ": ego route of " + std::to_string(drawn.ego.route.size()) + " edges (" +
         std::to_string(static_cast<long>(length)) + " m) from '" + drawn.ego.route.front() + "' to '" +
         drawn.ego.route.back() + "', traffic " + Num(o.density) + " vehicles per lane-km, seed " +
         std::to_string(o.seed);
}

void AddScenarioCommand(CLI::App& app, CommandAction& action) {
  auto make = std::make_shared<MakeScenarioOptions>();
  CLI::App* cmd = app.add_subcommand("scenario", "Write a ready scenario for a bare net (random route, generated traffic)");
  cmd->add_option("net", make->net, "The net (.net.xml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", make->out, "Scenario file to write (.yaml)")->required();
  cmd->add_option("--seed", make->seed, "Seed for the route (and the scenario's seed)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--min-length", make->min_length, "Shortest ego route, m (default 1000)")
      ->check(CLI::Range(1.0, 1e6));
  cmd->add_flag("--prefer-curved", make->prefer_curved, "Prefer roads that turn");
  cmd->add_option("--density", make->density, "Background vehicles per lane-km (default 3)")
      ->check(CLI::Range(0.0, 200.0));
  cmd->add_option("--speed", make->speed, "Ego target speed, m/s (default 10)")->check(CLI::Range(0.0, 70.0));
  cmd->callback([make, &action] {
    action = [make] {
      std::printf("%s\n", MakeScenario(*make).c_str());
      return kExitOk;
    };
  });
}

}  // namespace ft
