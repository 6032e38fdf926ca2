#pragma once
// The car files `frenettrack identify` writes, read where controllers are made: run, eval, tune and Python.

#include <nlohmann/json.hpp>

#include <string>

#include "policy/control/tracking_state.h"

namespace ft {

/// A JSON file. @throws InputError "<path>: file not found" or "<path>: not JSON (...)".
nlohmann::json ReadJsonFile(const std::string& path);

/// Reads a CAR.json written by identify ({"car": {mass, yaw_inertia, cg_to_front, cornering_front,
/// cornering_rear}}). @throws InputError naming the file and key.
TyreParams LoadCarFile(const std::string& path);

}  // namespace ft
