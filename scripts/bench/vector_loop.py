#!/usr/bin/env python3
"""frenettrack.VectorEnv throughput: environment steps per second with n = 1, 2, ... worker processes,
the bundled DDPG policy acting on each row of the batched observation in this process (autoresets, and
so SUMO's loading, included). On a machine with c cores, up to c workers should scale.

Usage: /usr/bin/python3 scripts/bench/vector_loop.py MODULE_DIR SCENARIO.yaml [N,N,...] [STEPS]
Prints one JSON line: single_env_steps_per_s (one Env in this process, the baseline) and rows of n,
env_steps_per_s, vs_single_env.
"""
import json
import sys
import time

import numpy as np


def main():
    sys.path.insert(0, sys.argv[1])
    import frenettrack
    scenario = sys.argv[2]
    ns = [int(v) for v in (sys.argv[3] if len(sys.argv) > 3 else "1,2").split(",")]
    steps = int(sys.argv[4]) if len(sys.argv) > 4 else 2000
    ddpg = frenettrack.controllers.make("ddpg", scenario=scenario)
    # The baseline: one Env in this process, the same policy and steps.
    env = frenettrack.Env(scenario)
    obs, _ = env.reset(seed=1)
    t0 = time.perf_counter()
    for _ in range(steps):
        obs, _, terminated, truncated, _ = env.step(ddpg.act(obs))
        if terminated or truncated:
            obs, _ = env.reset()
    single = steps / (time.perf_counter() - t0)
    env.close()
    rows = []
    for n in ns:
        with frenettrack.VectorEnv(scenario, n) as venv:
            obs, _ = venv.reset(seed=1)
            t0 = time.perf_counter()
            for _ in range(steps // n):
                actions = np.stack([ddpg.act(o) for o in obs])
                obs, *_ = venv.step(actions)
            rate = (steps // n) * n / (time.perf_counter() - t0)
        rows.append({"n": n, "env_steps_per_s": rate, "vs_single_env": rate / single})
    print(json.dumps({"scenario": scenario, "steps": steps, "single_env_steps_per_s": single, "rows": rows}))


if __name__ == "__main__":
    main()
