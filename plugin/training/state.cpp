#include "plugin/training/state.h"

#include <cstdio>
#include <fstream>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace ft {

std::set<std::uint64_t> AbortedSeeds(const nlohmann::json& state) {
  std::set<std::uint64_t> seeds;
  const auto a = state.find("sumo_aborts");
  if (a != state.end() && a->is_array()) {
    for (const auto& seed : *a) {
      if (seed.is_number_unsigned()) seeds.insert(seed.get<std::uint64_t>());
    }
  }
  return seeds;
}

SavedState ReadState(const std::filesystem::path& state) {
  std::ifstream in(state);
  if (!in) return {};
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    SavedState out;
    const auto it = j.find("best_eval_lateral_rmse_m");
    if (it != j.end() && it->is_number()) out.best_rmse = it->get<double>();
    const auto p = j.find("plant");
    if (p != j.end() && p->is_string()) out.plant = p->get<std::string>();
    const auto e = j.find("selection");
    if (e != j.end() && e->is_string()) out.selection = e->get<std::string>();
    out.sumo_aborts = AbortedSeeds(j);
    const auto r = j.find("rank_sumo_aborts");
    if (r != j.end() && r->is_number_integer()) out.rank_aborts = r->get<long long>();
    return out;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(state.string() + ": not a training state file (" + e.what() + ")");
  }
}

void RecordAbortInState(const std::filesystem::path& state, std::uint64_t seed) {
  if (!std::filesystem::exists(state)) return;
  std::ifstream in(state);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return;  // the child's next save writes it whole
  std::set<std::uint64_t> seeds = AbortedSeeds(j);
  seeds.insert(seed);
  j["sumo_aborts"] = seeds;
  WriteFileAtomic(state, j.dump(2) + "\n");
}


std::string LogUpTo(const std::filesystem::path& log, long long steps, const std::string& fresh) {
  std::ifstream in(log);
  if (!in) return fresh;
  std::string out, line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      out = line + "\n";
      header = false;
      continue;
    }
    long long row_steps = 0;
    if (std::sscanf(line.c_str(), "%lld,", &row_steps) == 1 && row_steps <= steps) out += line + "\n";
  }
  return out.empty() ? fresh : out;
}

}  // namespace ft
