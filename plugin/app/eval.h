#pragma once
// `frenettrack eval`: every controller over scenarios, seeds and conditions (speed, actuator), in one
// process (libsumo reloads between runs); a table of mean and spread per controller and condition.

#include <string>
#include <vector>

namespace ft {

struct EvalOptions {
  std::vector<std::string> scenarios, controllers;
  std::vector<std::string> policies;  ///< "FILE" (for every learned controller) or "name=FILE"
  int seeds = 5;
  std::vector<double> speeds, lags, delays;  ///< empty: the scenario's own
  std::string json, plots;
};

int RunEval(const EvalOptions& options);

}  // namespace ft
