#include "plugin/evaluation/replay.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/errors.h"
#include "common/temp_files.h"
#include "plugin/evaluation/recording.h"
#include "plugin/geometry/lane_pose.h"
#include "plugin/scenario/episode.h"

namespace ft {
namespace {

using Positions = std::map<std::pair<std::string, std::string>, std::pair<double, double>>;  // (time, id) -> xy

Positions ReadFcd(const std::filesystem::path& file, const std::string& where) {
  pugi::xml_document doc;
  if (!doc.load_file(file.c_str())) throw InputError(where + ": " + file.filename().string() + " is not readable XML");
  const pugi::xml_node root = doc.child("fcd-export");
  if (!root) throw InputError(where + ": " + file.filename().string() + " is not SUMO FCD output (no <fcd-export>)");
  Positions p;
  for (const pugi::xml_node ts : root.children("timestep")) {
    const std::string t = ts.attribute("time").value();
    for (const pugi::xml_node v : ts.children("vehicle")) {
      p[{t, v.attribute("id").value()}] = {v.attribute("x").as_double(), v.attribute("y").as_double()};
    }
  }
  return p;
}

// m: both FCD files print 6 decimals, so a replay that reproduces gives the same digits.
constexpr double kExact = 1e-6;

// Where SUMO has the ego after a replayed step (front bumper, as SUMO draws it).
Eigen::Vector2d SumoEgoPosition(Session& session, const Episode& episode, long moved_before) {
  NearbyVehicle ego = session.GetVehicle("ego");
  if (episode.CurrentMetrics().lane_placements > moved_before) {
    // Put on its lane after SUMO's step: SUMO's x, y predate that until its next step, its lane state is
    // the truth (drawn as SUMO draws it).
    const LaneGeometry lane = session.GetLaneGeometry(ego.lane);
    return LanePointAt(lane.shape, lane.length, ego.lane_pos, ego.lane_pos_lat);
  }
  return Eigen::Vector2d(ego.x, ego.y);
}

// The replayed FCD against the recorded one.
struct FcdComparison {
  long compared = 0, missing = 0;
  double worst = 0.0, ego_worst = 0.0;  // m, over every vehicle and over the ego
  std::string first_bad;  // the first difference, in words
};

FcdComparison CompareFcd(const Positions& recorded, const Positions& replayed) {
  FcdComparison c;
  long& compared = c.compared;
  long& missing = c.missing;
  double& worst = c.worst;
  std::string& first_bad = c.first_bad;
  for (const auto& [key, xy] : recorded) {
    const auto it = replayed.find(key);
    if (it == replayed.end()) {
      ++missing;
      if (first_bad.empty()) first_bad = key.second + " at t=" + key.first + " s is missing";
      continue;
    }
    ++compared;
    const double d = std::hypot(it->second.first - xy.first, it->second.second - xy.second);
    if (d > worst) worst = d;
    if (key.second == "ego") c.ego_worst = std::max(c.ego_worst, d);
    if (d > kExact && first_bad.empty()) first_bad = key.second + " at t=" + key.first + " s is " + std::to_string(d) + " m off";
  }
  return c;
}

}  // namespace

int RunReplay(const ReplayOptions& o) {
  const Recording rec = LoadRecording(o.dir);
  const Scenario scenario = Scenario::Load(rec.info.scenario);
  const Positions recorded = ReadFcd(rec.dir / "fcd.xml", rec.dir.string());
  if (!o.screenshots.empty()) {
    if (!o.gui) throw InputError("--screenshots needs --gui (they are sumo-gui's)");
    std::error_code ec;
    std::filesystem::create_directories(o.screenshots, ec);
    if (ec) throw RuntimeFailure(o.screenshots + ": cannot create the screenshot folder: " + ec.message());
  }
  if (o.screenshot_every < 1) throw InputError("--screenshot-every: expected at least 1, got " + std::to_string(o.screenshot_every));

  const TempDir tmp_dir("replay");
  const std::filesystem::path& tmp = tmp_dir.path();
  EpisodeOptions eo;
  eo.conditions = rec.info.conditions;
  eo.extra_sumo_args = {"--fcd-output", (tmp / "fcd.xml").string(), "--precision", "6"};
  eo.gui = o.gui;
  SessionOptions so;
  so.backend = o.gui ? Backend::kTraci : Backend::kLibsumo;
  so.gui = o.gui;
  auto session = CreateSession(so);
  Episode episode(*session, scenario, eo);
  episode.Reset(rec.info.seed);
  const VehicleParams& vp = scenario.ego.vehicle;
  const double front = vp.rear_axle_to_front();
  double placement = 0.0;  // SUMO's ego against the recorded model pose: how it was put there, not the replay
  int shots = 0;
  size_t k = 0;
  for (; k < rec.steps.size(); ++k) {
    const RecordedStep& r = rec.steps[k];
    const long moved_before = episode.CurrentMetrics().lane_placements;
    const EpisodeStep step = episode.StepTo(r.state);
    const Eigen::Vector2d ego = SumoEgoPosition(*session, episode, moved_before);
    const double fx = r.state.x + front * std::cos(r.state.theta), fy = r.state.y + front * std::sin(r.state.theta);
    placement = std::max(placement, std::hypot(ego.x() - fx, ego.y() - fy));
    if (o.gui) {
      if (!o.screenshots.empty() && k % static_cast<size_t>(o.screenshot_every) == 0) {
        char name[64];
        std::snprintf(name, sizeof name, "step_%05zu.png", k);
        session->GuiScreenshot((std::filesystem::path(o.screenshots) / name).string(), o.width, o.height);
        ++shots;
      }
    }
    if (step.terminated || step.truncated) {
      ++k;
      break;
    }
  }
  session->Close();
  const Positions replayed = ReadFcd(tmp / "fcd.xml", tmp.string());

  const FcdComparison fcd = CompareFcd(recorded, replayed);
  const long compared = fcd.compared, missing = fcd.missing;
  const double worst = fcd.worst;
  std::string first_bad = fcd.first_bad;
  const bool reproduced = missing == 0 && worst <= kExact && replayed.size() == recorded.size();
  std::printf("replay     %s: %zu of %zu recorded steps (%s, seed %llu)\n", o.dir.c_str(), k, rec.steps.size(),
              rec.info.scenario.c_str(), rec.info.seed);
  std::printf("ego        at most %.2e m from its recorded position in SUMO (front bumper, FCD); SUMO has it at most "
              "%.2e m from the model's pose (its lane placement)\n",
              fcd.ego_worst, placement);
  std::printf("traffic    %ld vehicle positions compared with the recorded FCD, max deviation %.2e m%s\n", compared,
              worst, missing > 0 ? (", " + std::to_string(missing) + " missing").c_str() : "");
  if (shots > 0) std::printf("screenshots %d written to %s\n", shots, o.screenshots.c_str());
  if (first_bad.empty()) {
    first_bad = "FCD sizes differ (" + std::to_string(replayed.size()) + " replayed rows, " +
                std::to_string(recorded.size()) + " recorded)";
  }
  std::printf("%s\n", reproduced ? "reproduced" : ("DIVERGED: " + first_bad).c_str());
  return reproduced ? 0 : 1;
}

}  // namespace ft
