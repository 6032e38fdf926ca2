// `frenettrack bench train`: training throughput, one ego against several in one SUMO, and optionally
// the Python stack (scripts/bench/train_ddpg_torch.py) on the same task and budget.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "common/temp_files.h"
#include "plugin/app/bench.h"
#include "plugin/app/cli.h"
#include "plugin/scenario/bundled.h"
#include "plugin/training/train.h"

namespace ft {
namespace {

// The fixed speed as both sides of the comparison are given it.
std::string SpeedText(const BenchTrainOptions& o) {
  char speed[64];
  std::snprintf(speed, sizeof speed, "%.3f", o.speed);
  return speed;
}

// The task: DDPG 64x64 with one update per `train_every` transitions, the scenario at a fixed speed,
// evaluated once at the end on the same scenario (a throughput figure, not a result).
std::string TaskConfig(const BenchTrainOptions& o, int egos, bool overlap, int seed) {
  const std::string speed = SpeedText(o);
  return "algorithm: ddpg\nscenarios: [" + std::filesystem::absolute(o.scenario).lexically_normal().string() + "]\n" +
         "steps: " + std::to_string(o.steps) + "\ncheckpoint_every: " + std::to_string(o.steps) +
         "\neval_every: " + std::to_string(o.steps) + "\nseed: " + std::to_string(seed) + "\negos: " + std::to_string(egos) +
         "\noverlap: " + (overlap ? "true" : "false") + "\nrandomize: {speed: [" + speed + ", " + speed + "]}\n" +
         "ddpg: {hidden: [64, 64], batch: 128, buffer: 200000, learning_starts: 2000, gamma: 0.98, noise_sigma: 0.1, "
         "reward_scale: 0.1, train_every: " + std::to_string(o.train_every) + "}\n";
}

// One learner's row: the means over its seeds and each seed's own figures.
nlohmann::json LearnerRow(const std::string& learner, int egos, bool overlap, const nlohmann::json& runs) {
  double rate = 0.0, wall = 0.0, rmse = 0.0;
  for (const auto& r : runs) {
    rate += r["steps_per_s"].get<double>();
    wall += r["wall_s"].get<double>();
    rmse += r["lateral_rmse_m"].get<double>();
  }
  const auto n = static_cast<double>(runs.size());
  return {{"learner", learner}, {"egos", egos},        {"overlap", overlap},        {"steps", runs[0]["steps"]},
          {"wall_s", wall / n}, {"steps_per_s", rate / n}, {"lateral_rmse_m", rmse / n}, {"seeds", runs}};
}

void PrintRow(const nlohmann::json& row, const char* what) {
  std::string each;
  if (row["seeds"].size() > 1) {
    for (const auto& r : row["seeds"]) {
      char one[32];
      std::snprintf(one, sizeof one, "%s%.4f", each.empty() ? " (" : ", ", r["lateral_rmse_m"].get<double>());
      each += one;
    }
    each += ")";
  }
  std::printf("| %s%s | %d | %s | %.0f | %.1f | %.4f%s |\n", row["learner"].get<std::string>().c_str(), what,
              row["egos"].get<int>(), row["overlap"].get<bool>() ? "overlapped" : "in turn", row["steps_per_s"].get<double>(),
              row["wall_s"].get<double>(), row["lateral_rmse_m"].get<double>(), each.c_str());
  std::fflush(stdout);
}

// The same task trained by scripts/bench/train_ddpg_torch.py on frenettrack.Env, one seed.
nlohmann::json PythonRun(const BenchTrainOptions& o, const std::string& python, bool sb3, int seed) {
  const std::filesystem::path module_dir = ExecutableDir() / "python";
  const std::string what = sb3 ? "bench train --sb3" : "bench train --torch";
  if (!std::filesystem::exists(module_dir / "frenettrack" / "__init__.py")) {
    throw RuntimeFailure(what + ": the Python module is not built (" + module_dir.string() + ")");
  }
  // One thread each side, and no BLAS tuning variables of the caller's that would make the sides differ.
  return RunJsonCommand("env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OMP_NUM_THREADS=1 " + python + " " +
                            BundledFile("scripts/bench/train_ddpg_torch.py").string() + " " + module_dir.string() + " " +
                            o.scenario + " " + std::to_string(o.steps) + " " + SpeedText(o) + " --train-every " +
                            std::to_string(o.train_every) + " --seed " + std::to_string(seed) + (sb3 ? " --sb3" : ""),
                        what);
}

}  // namespace

std::string DefaultSb3Python() {
  try {
    return BundledFile(".venv/bin/python").string();  // the test set-up's venv, in the source tree
  } catch (const RuntimeFailure&) {
    return "";
  }
}

nlohmann::json BenchTrain(const BenchTrainOptions& o) {
  const TempDir tmp("bench-train");
  const std::filesystem::path& dir = tmp.path();
  nlohmann::json rows = nlohmann::json::array();
  std::printf("bench train: %s, DDPG 64x64, batch 128, one update per %d transition%s, %.1f m/s, %lld steps, %d seed%s each\n",
              o.scenario.c_str(), o.train_every, o.train_every == 1 ? "" : "s", o.speed, o.steps, o.seeds,
              o.seeds == 1 ? "" : "s");
  std::printf("| learner | egos | learning | steps/s | wall s | lateral RMSE after (m)%s |\n|---|---|---|---|---|---|\n",
              o.seeds > 1 ? ": mean (each seed)" : "");
  std::fflush(stdout);
  double one = 0.0;  // one ego, learning in turn: what vs_one_ego divides by
  for (int egos : o.egos) {
    for (const bool overlap : o.overlap ? std::vector<bool>{false, true} : std::vector<bool>{false}) {
      nlohmann::json runs = nlohmann::json::array();
      for (int seed = 1; seed <= o.seeds; ++seed) {
        const std::string name = "egos" + std::to_string(egos) + (overlap ? "_overlap" : "") + "_seed" + std::to_string(seed);
        const auto cfg = dir / (name + ".yaml");
        std::ofstream(cfg) << TaskConfig(o, egos, overlap, seed);
        TrainStats st;
        TrainOptions t;
        t.config = cfg.string();
        t.out = (dir / ("out_" + name)).string();
        t.quiet = true;
        t.stats = &st;
        RunTrain(t);
        if (st.stopped) throw RuntimeFailure("bench train: stopped by a signal during the training with " + std::to_string(egos) + " egos");
        runs.push_back({{"seed", seed}, {"steps", st.steps}, {"wall_s", st.wall_s}, {"steps_per_s", st.steps_per_s},
                        {"lateral_rmse_m", st.best_rmse}});
      }
      nlohmann::json row = LearnerRow("frenettrack", egos, overlap, runs);
      if (egos == 1 && !overlap) one = row["steps_per_s"].get<double>();
      if (one > 0) row["vs_one_ego"] = row["steps_per_s"].get<double>() / one;
      PrintRow(row, "");
      rows.push_back(row);
    }
  }
  // The Python peers: a lean PyTorch loop (--torch) and Stable-Baselines3 (--sb3), one ego each.
  for (const bool sb3 : {false, true}) {
    const std::string& python = sb3 ? o.sb3 : o.torch;
    if (python.empty()) continue;
    nlohmann::json runs = nlohmann::json::array();
    std::string learner;
    for (int seed = 1; seed <= o.seeds; ++seed) {
      nlohmann::json py = PythonRun(o, python, sb3, seed);
      learner = py.value("learner", sb3 ? "stable-baselines3" : "pytorch");
      runs.push_back({{"seed", seed}, {"steps", py["steps"]}, {"wall_s", py["wall_s"]}, {"steps_per_s", py["steps_per_s"]},
                      {"lateral_rmse_m", py["lateral_rmse_m"]}});
    }
    nlohmann::json row = LearnerRow(learner, 1, false, runs);
    PrintRow(row, " (Python, frenettrack.Env)");
    const double rate = row["steps_per_s"].get<double>();
    for (auto& r : rows) {
      if (r["learner"] == "frenettrack") r[sb3 ? "vs_sb3" : "vs_python"] = r["steps_per_s"].get<double>() / rate;
    }
    rows.push_back(row);
  }
  for (const auto& r : rows) {
    if (r["learner"] != "frenettrack") continue;
    for (const char* peer : {"vs_sb3", "vs_python"}) {
      if (r.contains(peer)) {
        std::printf("frenettrack, %d ego%s%s: %.1fx the steps/s of %s\n", r["egos"].get<int>(), r["egos"] == 1 ? "" : "s",
                    r["overlap"].get<bool>() ? " overlapped" : "", r[peer].get<double>(),
                    std::string(peer) == "vs_sb3" ? "Stable-Baselines3" : "the PyTorch loop");
      }
    }
  }
  return {{"scenario", o.scenario}, {"steps", o.steps},          {"speed", o.speed}, {"seeds", o.seeds},
          {"train_every", o.train_every}, {"overlap", o.overlap}, {"rows", rows}};
}

}  // namespace ft
