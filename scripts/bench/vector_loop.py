#!/usr/bin/env python3
"""frenettrack.VectorEnv throughput against one Env: environment steps per second, the bundled DDPG
policy acting on each row of the observation in this process (autoresets, and so SUMO's loading,
included). The configurations run in turn, round after round, so that each ratio compares runs close in
time on a shared machine: one Env in this process; VectorEnv(n) for each n (the last environment in this
process, the others in workers); VectorEnv(n, in_process=False) (all in workers) for n > 1; and, for
each of FLEET_NS, FleetEnv(m): m egos in one SUMO in this process, ego steps counted (the egos that acted).

Usage: /usr/bin/python3 scripts/bench/vector_loop.py MODULE_DIR SCENARIO.yaml [N,N,...] [STEPS] [ROUNDS] [FLEET_NS]
Prints one JSON line: per configuration its steps/s per round and vs_single, the median over rounds of
its rate over the single Env's rate in the same round.
"""
import json
import statistics
import sys
import time

import numpy as np


def main():
    sys.path.insert(0, sys.argv[1])
    import frenettrack
    scenario = sys.argv[2]
    ns = [int(v) for v in (sys.argv[3] if len(sys.argv) > 3 else "2").split(",")]
    steps = int(sys.argv[4]) if len(sys.argv) > 4 else 2000
    rounds = int(sys.argv[5]) if len(sys.argv) > 5 else 3
    fleets = [int(v) for v in sys.argv[6].split(",")] if len(sys.argv) > 6 else []
    ddpg = frenettrack.controllers.make("ddpg", scenario=scenario)

    def single():
        env = frenettrack.Env(scenario)
        obs, _ = env.reset(seed=1)
        t0 = time.perf_counter()
        for _ in range(steps):
            obs, _, terminated, truncated, _ = env.step(ddpg.act(obs))
            if terminated or truncated:
                obs, _ = env.reset()
        rate = steps / (time.perf_counter() - t0)
        env.close()
        return rate

    def vector(n, in_process):
        with frenettrack.VectorEnv(scenario, n, in_process=in_process) as venv:
            obs, _ = venv.reset(seed=1)
            t0 = time.perf_counter()
            for _ in range(steps // n):
                obs, *_ = venv.step(np.stack([ddpg.act(o) for o in obs]))
            return (steps // n) * n / (time.perf_counter() - t0)

    def fleet(m):
        with frenettrack.FleetEnv(scenario, m) as env:
            obs, infos = env.reset(seed=1)
            acting, done = infos["acting"], 0
            t0 = time.perf_counter()
            while done < steps:
                if env.expired:
                    obs, infos = env.reset()
                    acting = infos["acting"]
                actions = np.zeros(m, dtype=np.float32)
                for i in np.flatnonzero(acting):
                    actions[i] = ddpg.act(obs[i])[0]
                obs, _, _, _, infos = env.step(actions)
                done += int(infos["stepped"].sum())
                acting = infos["acting"]
            return done / (time.perf_counter() - t0)

    configs = [("single", single)]
    for n in ns:
        configs.append((f"vector_{n}", lambda n=n: vector(n, True)))
        if n > 1:
            configs.append((f"vector_{n}_all_workers", lambda n=n: vector(n, False)))
    for m in fleets:
        configs.append((f"fleet_{m}", lambda m=m: fleet(m)))
    rates = {name: [] for name, _ in configs}
    for _ in range(rounds):
        for name, run in configs:
            rates[name].append(run())
    out = {"scenario": scenario, "steps": steps, "rounds": rounds, "configs": {}}
    for name, _ in configs:
        ratios = [r / s for r, s in zip(rates[name], rates["single"])]
        out["configs"][name] = {"steps_per_s": rates[name], "vs_single": statistics.median(ratios)}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
