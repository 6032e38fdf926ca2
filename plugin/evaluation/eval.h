#pragma once
// `frenettrack eval`: every controller over scenarios, seeds and conditions (speed, actuator), in one
// process (libsumo reloads between runs); a table per controller and condition of the lateral RMSE over
// the completed runs (mean and 95% confidence interval) and the failed runs by cause.

#include <string>
#include <vector>

#include "plugin/isolation/isolated.h"

namespace ft {

struct EvalOptions {
  std::vector<std::string> scenarios, controllers;
  std::vector<std::string> policies;  ///< "FILE" (for every learned controller) or "name=FILE"
  int seeds = 10;
  std::vector<double> speeds, lags, delays;  ///< empty: the scenario's own
  std::string plant = "dynamic";  ///< "kinematic", "dynamic" or "scenario" (each scenario's ego.plant)
  std::string gains;  ///< a gains file from `tune` for the classic controllers ("" = their defaults)
  std::string car;    ///< a car file from `identify` for the dynamic-model controllers ("" = the plant's car)
  std::string json, csv, plots;
  bool shield = false;  ///< the safety shield on in every run (a scenario's `shield:` turns it on in its runs)
  int jobs = MachineCores();  ///< runs at once, each in its own child process (the results do not depend on it)
};

int RunEval(const EvalOptions& options);

}  // namespace ft
