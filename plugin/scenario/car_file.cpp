#include "plugin/scenario/car_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <utility>

#include "common/errors.h"

namespace ft {
namespace {

double Positive(const nlohmann::json& car, const std::string& path, const char* key) {
  if (!car.contains(key)) throw InputError(path + ": car." + key + ": missing (expected a positive number)");
  const nlohmann::json& v = car.at(key);
  if (!v.is_number() || !(v.get<double>() > 0.0) || !std::isfinite(v.get<double>())) {
    throw InputError(path + ": car." + key + ": expected a positive number, got " + v.dump());
  }
  return v.get<double>();
}

}  // namespace

nlohmann::json ReadJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": file not found");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON (" + std::string(e.what()) + ")");
  }
}

TyreParams LoadCarFile(const std::string& path) {
  const nlohmann::json j = ReadJsonFile(path);
  if (!j.is_object() || !j.contains("car") || !j.at("car").is_object()) {
    throw InputError(path + ": car: expected an object (a file from frenettrack identify)");
  }
  const nlohmann::json& car = j.at("car");
  TyreParams t;
  const std::pair<const char*, double*> keys[] = {{"mass", &t.mass},
                                                  {"yaw_inertia", &t.yaw_inertia},
                                                  {"cg_to_front", &t.cg_to_front},
                                                  {"cornering_front", &t.cornering_front},
                                                  {"cornering_rear", &t.cornering_rear}};
  for (const auto& item : car.items()) {
    const std::string& key = item.key();
    if (std::none_of(std::begin(keys), std::end(keys), [&](const auto& k) { return key == k.first; })) {
      throw InputError(path + ": car." + key + ": unknown key (known: mass, yaw_inertia, cg_to_front, cornering_front, "
                       "cornering_rear)");
    }
  }
  for (const auto& [key, value] : keys) *value = Positive(car, path, key);
  return t;
}

}  // namespace ft
