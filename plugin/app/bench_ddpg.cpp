#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "common/errors.h"
#include "plugin/app/bench.h"
#include "plugin/app/cli.h"
#include "policy/learning/ddpg.h"

namespace ft {

nlohmann::json BenchDdpg(const BenchDdpgOptions& o) {
  DdpgConfig c;
  c.hidden = o.hidden;
  c.batch = o.batch;
  c.buffer = 20000;
  c.learning_starts = c.batch;
  Ddpg agent(o.obs, o.act, c);
  Rng rng(5);
  // A buffer of random transitions; Observe() starts updating once learning_starts is reached, so fill
  // it through Observe and count only the timed updates below.
  Eigen::VectorXd obs(o.obs), next(o.obs);
  Eigen::VectorXf act(o.act);
  for (int i = 0; i < 5000; ++i) {
    for (int k = 0; k < o.obs; ++k) obs(k) = rng.Normal();
    for (int k = 0; k < o.obs; ++k) next(k) = rng.Normal();
    for (int k = 0; k < o.act; ++k) act(k) = static_cast<float>(2.0 * rng.Uniform() - 1.0);
    agent.Observe(obs, act, rng.Normal(), next, i % 100 == 99);
  }
  // Median of 5 timed runs of at least 0.3 s each.
  std::vector<double> rates;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    long n = 0;
    double elapsed = 0.0;
    while (elapsed < 0.3) {
      for (int k = 0; k < 50; ++k) agent.Update();
      n += 50;
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    rates.push_back(static_cast<double>(n) / elapsed);
  }
  std::sort(rates.begin(), rates.end());
  const double rate = rates[rates.size() / 2];
  std::string hidden;
  for (int h : o.hidden) hidden += (hidden.empty() ? "" : ",") + std::to_string(h);
  nlohmann::json out{{"updates_per_s", rate}, {"hidden", hidden}, {"batch", o.batch}, {"obs", o.obs}, {"act", o.act},
                     {"threads", 1}};
  std::printf("bench ddpg: obs %d, act %d, hidden %s, batch %d: %.0f updates/s (median of 5)\n", o.obs, o.act,
              hidden.c_str(), o.batch, rate);
  if (!o.torch.empty()) {
    const std::string cmd = o.torch + " " + BundledFile("scripts/bench/ddpg_update_torch.py").string() + " --hidden " +
                            hidden + " --batch " + std::to_string(o.batch) + " --obs " + std::to_string(o.obs) +
                            " --act " + std::to_string(o.act);
    // OpenBLAS's core-type override slows current builds: unset for this command alone, one thread.
    const double torch_rate =
        RunJsonCommand("env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OMP_NUM_THREADS=1 " + cmd, "bench ddpg --torch")
            ["updates_per_s"].get<double>();
    out["torch_updates_per_s"] = torch_rate;
    out["ratio_to_torch"] = rate / torch_rate;
    std::printf("  PyTorch (same update, 1 thread): %.0f updates/s; ours is %.2fx\n", torch_rate, rate / torch_rate);
  }
  return out;
}

}  // namespace ft
