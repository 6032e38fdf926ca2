#include "plugin/evaluation/recording.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/format.h"
#include "common/parse.h"
#include "plugin/sumo/geo.h"

namespace ft {
namespace {

const char* const kColumns = "t,x,y,heading,v,accel,steering,s,l,l_dot,heading_error,action_steer,action_accel";

}  // namespace

nlohmann::json LineStringGeoJson(const std::vector<std::pair<double, double>>& xy, const NetFile& net,
                                 const std::string& name) {
  const NetLocation& loc = net.location();
  const Geo geo(loc.proj_parameter, loc.offset_x, loc.offset_y, net.path().string());
  nlohmann::json coords = nlohmann::json::array();
  for (const auto& [x, y] : xy) {
    if (geo.valid()) {
      const LonLat ll = geo.ToLonLat(x, y);
      coords.push_back({ll.lon, ll.lat});
    } else {
      coords.push_back({x, y});
    }
  }
  nlohmann::json props{{"name", name}};
  if (!geo.valid()) {
    props["note"] = "the net has no projection (projParameter \"!\"): coordinates are network metres, not lon/lat";
  } else {
    props["projParameter"] = loc.proj_parameter;
  }
  return {{"type", "FeatureCollection"},
          {"features", nlohmann::json::array({{{"type", "Feature"},
                                               {"properties", props},
                                               {"geometry", {{"type", "LineString"}, {"coordinates", coords}}}}})}};
}

RecordingWriter::RecordingWriter(const std::filesystem::path& dir) : dir_(dir) {
  std::error_code ec;
  created_ = !std::filesystem::exists(dir, ec);
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw RuntimeFailure(dir.string() + ": cannot create the recording folder: " + ec.message());
  }
  csv_ = std::string(kColumns) + "\n";
}

void RecordingWriter::AddStep(const EpisodeStep& step, const VehicleState& v, const ControlAction& a) {
  const TrackingState& s = step.state;
  for (double value : {v.t, v.x, v.y, v.theta, v.v, v.a, v.steer, s.s, s.l, s.l_dot, s.dtheta, a.steer, a.accel}) {
    csv_ += Num(value, 17);
    csv_ += ',';
  }
  csv_.back() = '\n';
  path_.emplace_back(v.x, v.y);
}

void RecordingWriter::DiscardIn(const std::filesystem::path& dir, bool created) {
  std::error_code ec;
  if (created) {
    std::filesystem::remove_all(dir, ec);  // made by this run: all of it the run's
    return;
  }
  std::filesystem::remove(FcdPartial(dir), ec);
  std::filesystem::remove(dir / "sumo.log", ec);
}

void RecordingWriter::Finish(const RecordingInfo& info, const nlohmann::json& metrics, const Episode& episode) {
  WriteFileAtomic(dir_ / "trajectory.csv", csv_);
  WriteFileAtomic(dir_ / "metrics.json", metrics.dump(2) + "\n");
  const nlohmann::json scenario{{"scenario", std::filesystem::absolute(info.scenario).lexically_normal().string()},
                                {"seed", info.seed},
                                {"controller", info.controller},
                                {"speed", info.conditions.speed.value()},
                                {"lag", info.conditions.lag.value()},
                                {"delay", info.conditions.delay.value()},
                                {"format", 1}};
  nlohmann::json header = scenario;
  if (!info.failure.empty()) {
    header["complete"] = false;
    header["failure"] = info.failure;
  }
  WriteFileAtomic(dir_ / "scenario.json", header.dump(2) + "\n");
  const NetFile net = NetFile::Load(episode.scenario().net);
  WriteFileAtomic(dir_ / "ego.geojson", LineStringGeoJson(path_, net, "ego").dump() + "\n");
  std::vector<std::pair<double, double>> ref;
  const ReferenceLine& line = episode.reference().line;
  for (double s = 0.0; s <= line.length(); s += 1.0) {
    const ReferencePoint p = line.At(s);
    ref.emplace_back(p.x, p.y);
  }
  WriteFileAtomic(dir_ / "reference.geojson", LineStringGeoJson(ref, net, "reference").dump() + "\n");
  std::error_code ec;
  std::filesystem::rename(fcd_partial(), dir_ / "fcd.xml", ec);
  if (ec && !info.failure.empty()) return;  // SUMO died before writing any FCD: nothing to move
  if (ec) throw RuntimeFailure((dir_ / "fcd.xml").string() + ": could not move SUMO's FCD output into place: " + ec.message());
}

Recording LoadRecording(const std::filesystem::path& dir) {
  Recording r;
  r.dir = dir;
  const std::string where = dir.string();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(where + ": not a recording folder (not found)");
  for (const char* f : {"scenario.json", "trajectory.csv", "fcd.xml", "metrics.json"}) {
    if (!std::filesystem::is_regular_file(dir / f, ec)) throw InputError(where + ": " + f + " is missing");
  }
  try {
    std::ifstream in(dir / "scenario.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    r.info.scenario = j.at("scenario").get<std::string>();
    // nlohmann converts a float to an integer with a plain cast (undefined when out of range): check first.
    if (!j.at("seed").is_number_unsigned()) throw InputError(where + ": scenario.json: seed: expected a non-negative integer");
    r.info.seed = j.at("seed").get<unsigned long long>();
    r.info.controller = j.at("controller").get<std::string>();
    EgoConditions& c = r.info.conditions;
    c.speed = j.at("speed").get<double>();
    c.lag = j.at("lag").get<double>();
    c.delay = j.at("delay").get<double>();
    for (const auto& [key, v] : {std::pair{"speed", *c.speed}, {"lag", *c.lag}, {"delay", *c.delay}}) {
      if (!(v >= 0.0)) throw InputError(where + ": scenario.json: " + key + ": expected a number >= 0");
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(where + ": scenario.json is not a FrenetTrack recording header (" + std::string(e.what()) + ")");
  }
  std::ifstream csv(dir / "trajectory.csv");
  std::string line;
  std::getline(csv, line);
  if (line != kColumns) throw InputError(where + ": trajectory.csv: expected the header " + std::string(kColumns));
  long line_no = 1;
  while (std::getline(csv, line)) {
    ++line_no;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      double value = 0.0;
      if (!ParseFinite(cell, &value)) {
        throw InputError(where + ": trajectory.csv: line " + std::to_string(line_no) + ": '" + cell +
                         "' is not a finite number");
      }
      v.push_back(value);
    }
    if (v.size() != 13) {
      throw InputError(where + ": trajectory.csv: line " + std::to_string(line_no) + ": expected 13 columns, got " +
                       std::to_string(v.size()));
    }
    RecordedStep st;
    st.state.t = v[0];
    st.state.x = v[1];
    st.state.y = v[2];
    st.state.theta = v[3];
    st.state.v = v[4];
    st.state.a = v[5];
    st.state.steer = v[6];
    st.s = v[7];
    st.l = v[8];
    st.action_steer = v[11];
    r.steps.push_back(st);
  }
  if (r.steps.empty()) throw InputError(where + ": trajectory.csv has no steps");
  return r;
}

}  // namespace ft
