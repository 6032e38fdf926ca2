// `frenettrack bench train`: training throughput, one ego against several in one SUMO, and optionally
// the Python stack (scripts/bench/train_ddpg_torch.py) on the same task and budget.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "plugin/app/bench.h"
#include "plugin/app/bundled.h"
#include "plugin/app/cli.h"
#include "plugin/app/train.h"
#include "policy/common/errors.h"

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
std::string TaskConfig(const BenchTrainOptions& o, int egos, bool overlap) {
  const std::string speed = SpeedText(o);
  return "algorithm: ddpg\nscenarios: [" + std::filesystem::absolute(o.scenario).lexically_normal().string() + "]\n" +
         "steps: " + std::to_string(o.steps) + "\ncheckpoint_every: " + std::to_string(o.steps) +
         "\neval_every: " + std::to_string(o.steps) + "\nseed: 1\negos: " + std::to_string(egos) + "\noverlap: " + (overlap ? "true" : "false") +
         "\nrandomize: {speed: [" + speed + ", " + speed + "]}\n" +
         "ddpg: {hidden: [64, 64], batch: 128, buffer: 200000, learning_starts: 2000, gamma: 0.98, noise_sigma: 0.1, "
         "reward_scale: 0.1, train_every: " + std::to_string(o.train_every) + "}\n";
}

}  // namespace

nlohmann::json BenchTrain(const BenchTrainOptions& o) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("frenettrack-bench-train-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  nlohmann::json rows = nlohmann::json::array();
  std::printf("bench train: %s, DDPG 64x64, batch 128, one update per %d transition%s, %.1f m/s, %lld steps\n",
              o.scenario.c_str(), o.train_every, o.train_every == 1 ? "" : "s", o.speed, o.steps);
  std::printf("| learner | egos | learning | steps/s | wall s | lateral RMSE after (m) |\n|---|---|---|---|---|---|\n");
  double one = 0.0;  // one ego, learning in turn: what vs_one_ego divides by
  try {
    for (int egos : o.egos) {
      for (const bool overlap : o.overlap ? std::vector<bool>{false, true} : std::vector<bool>{false}) {
        const std::string name = "egos" + std::to_string(egos) + (overlap ? "_overlap" : "");
        const auto cfg = dir / (name + ".yaml");
        std::ofstream(cfg) << TaskConfig(o, egos, overlap);
        TrainStats st;
        TrainOptions t;
        t.config = cfg.string();
        t.out = (dir / ("out_" + name)).string();
        t.quiet = true;
        t.stats = &st;
        RunTrain(t);
        if (st.stopped) throw RuntimeFailure("bench train: stopped by a signal during the training with " + std::to_string(egos) + " egos");
        if (egos == 1 && !overlap) one = st.steps_per_s;
        nlohmann::json row{{"learner", "frenettrack"}, {"egos", egos}, {"overlap", overlap}, {"steps", st.steps},
                           {"wall_s", st.wall_s}, {"steps_per_s", st.steps_per_s}, {"lateral_rmse_m", st.best_rmse}};
        if (one > 0) row["vs_one_ego"] = st.steps_per_s / one;
        std::printf("| frenettrack | %d | %s | %.0f | %.1f | %.4f |\n", egos, overlap ? "overlapped" : "in turn",
                    st.steps_per_s, st.wall_s, st.best_rmse);
        rows.push_back(row);
      }
    }
    if (!o.torch.empty()) {
      const std::filesystem::path module_dir = ExecutableDir() / "python";
      if (!std::filesystem::exists(module_dir / "frenettrack" / "__init__.py")) {
        throw RuntimeFailure("bench train --torch: the Python module is not built (" + module_dir.string() + ")");
      }
      const nlohmann::json py = RunJsonCommand(
          "env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OMP_NUM_THREADS=1 " + o.torch + " " +
              BundledFile("scripts/bench/train_ddpg_torch.py").string() + " " + module_dir.string() + " " + o.scenario +
               " " + std::to_string(o.steps) + " " + SpeedText(o) + " --train-every " + std::to_string(o.train_every),
          "bench train --torch");
      nlohmann::json row{{"learner", py.value("learner", "pytorch")}, {"egos", 1}, {"steps", py["steps"]},
                         {"wall_s", py["wall_s"]}, {"steps_per_s", py["steps_per_s"]},
                         {"lateral_rmse_m", py["lateral_rmse_m"]}};
      std::printf("| %s (Python, frenettrack.Env) | 1 | in turn | %.0f | %.1f | %.4f |\n", row["learner"].get<std::string>().c_str(),
                  py["steps_per_s"].get<double>(), py["wall_s"].get<double>(), py["lateral_rmse_m"].get<double>());
      const double rate = py["steps_per_s"].get<double>();
      for (auto& r : rows) r["vs_python"] = r["steps_per_s"].get<double>() / rate;
      rows.push_back(row);
    }
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
  std::filesystem::remove_all(dir);
  return {{"scenario", o.scenario}, {"steps", o.steps},          {"speed", o.speed},
          {"train_every", o.train_every}, {"overlap", o.overlap}, {"rows", rows}};
}

}  // namespace ft
