#pragma once
// Recordings (`run --record DIR`) and what `replay` reads back:
//   scenario.json    the resolved scenario path, seed, controller and the speed/actuator actually used
//   trajectory.csv   one row per step: t,x,y,heading,v,accel,steering,s,l,l_dot,heading_error,action_steer,
//                    action_accel (rear axle; heading in rad counter-clockwise from +x; full precision)
//   metrics.json     the run's metrics
//   fcd.xml          SUMO's floating-car data of every vehicle (6 decimals)
//   ego.geojson, reference.geojson   the ego's path and the reference line, in lon/lat (PROJ) when the net
//                    is geo-referenced, else in network metres with a note saying so
// Every file is written under a temporary name and renamed.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugin/scenario/ego_conditions.h"
#include "plugin/scenario/episode.h"

namespace ft {

struct RecordingInfo {
  std::filesystem::path scenario;
  unsigned long long seed = 0;
  std::string controller;
  EgoConditions conditions;  ///< the desired speed and actuator the run had (all three set)
  std::string failure;  ///< non-empty: the run stopped on this runtime failure (the files end there)
};

class RecordingWriter {
 public:
  /// Creates `dir` if needed. @throws RuntimeFailure when it cannot.
  explicit RecordingWriter(const std::filesystem::path& dir);
  /// Where SUMO writes its FCD while running (renamed into place by Finish).
  std::filesystem::path fcd_partial() const { return FcdPartial(dir_); }
  static std::filesystem::path FcdPartial(const std::filesystem::path& dir) { return dir / ".fcd.xml.partial"; }
  void AddStep(const EpisodeStep& step, const VehicleState& vehicle, const ControlAction& action);
  /// Steps recorded so far.
  size_t steps() const { return path_.size(); }
  /// Leaves nothing behind (a run that failed before its first step): SUMO's partial FCD, and the
  /// folder if this writer made it.
  void Discard() { DiscardIn(dir_, created_); }
  /// What a writer of `dir` leaves before Finish (SUMO's partial FCD and log), and the folder with all in
  /// it when the run made it (`created`): for a run whose process ended before it could Discard.
  static void DiscardIn(const std::filesystem::path& dir, bool created);
  /// Writes everything; call after the SUMO session is closed (so the FCD is complete).
  void Finish(const RecordingInfo& info, const nlohmann::json& metrics, const Episode& episode);

 private:
  std::filesystem::path dir_;
  bool created_ = false;
  std::string csv_;
  std::vector<std::pair<double, double>> path_;
};

struct RecordedStep {
  VehicleState state;
  double s = 0.0, l = 0.0;
  double action_steer = 0.0;  ///< rad, the command sent at the start of the step that ended here
};

struct Recording {
  std::filesystem::path dir;
  RecordingInfo info;
  std::vector<RecordedStep> steps;
};

/// @throws InputError naming the folder and file for a missing, truncated or malformed recording.
Recording LoadRecording(const std::filesystem::path& dir);

/// GeoJSON LineString feature collection of `xy` (network metres), in lon/lat when the net is projected.
nlohmann::json LineStringGeoJson(const std::vector<std::pair<double, double>>& xy, const NetFile& net,
                                 const std::string& name);

}  // namespace ft
