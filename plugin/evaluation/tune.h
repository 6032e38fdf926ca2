#pragma once
// `frenettrack tune`: the classic controllers' gains tuned where they are evaluated, so the benchmark's
// baselines are fair: SUMO scenarios at their own step (10 Hz), the dynamic plant, and the actuators the
// learners train over (the nominal one and the slow end of the training range, the controller assuming
// the nominal). A coordinate search in log space on the training scenarios; every point it accepts is a
// candidate, and the one best on the validation scenarios is kept. Writes a gains file (JSON) that
// `eval --gains` and `run --gains` read.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugin/isolation/isolated.h"
#include "plugin/scenario/car_file.h"
#include "policy/control/tracking_state.h"

namespace ft {

struct TuneOptions {
  std::vector<std::string> scenarios, validation, controllers;
  std::string plant = "dynamic";
  std::vector<double> speeds{10.0, 20.0};
  std::string out;
  int jobs = MachineCores();  ///< runs at once, each in its own child process (the gains do not depend on it)
  std::string car;  ///< a car file from `identify` for the dynamic-model controllers ("" = the plant's car)
};
/// Tunes and writes `o.out` (after each controller, so what is tuned survives an interruption);
/// `command_line` is recorded in it. Returns the exit code.
int RunTune(const TuneOptions& o, const std::string& command_line);

using GainTable = std::map<std::string, std::map<std::string, double>>;  ///< controller -> gain -> value

/// Reads a gains file written by `tune` ({"controllers": {name: {"gains": {...}}}}).
/// @throws InputError naming the file and what is wrong.
GainTable LoadGainFile(const std::string& path);

/// `name` with the gains of `table` when it has any for it, else as MakeNamedController makes it.
std::unique_ptr<Controller> MakeControllerWithGains(const std::string& name, const std::string& policy,
                                                    const std::string& fallback_policy, const VehicleParams& vehicle,
                                                    const ActuatorParams& actuator, const GainTable& table,
                                                    const TyreParams& car = {});

}  // namespace ft
