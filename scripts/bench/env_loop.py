#!/usr/bin/env python3
"""FrenetTrack's co-simulation step driven from Python, beside the same episode looped in C++ in the same
process (Env.run_episode). `frenettrack bench cosim --python` runs it next to the peers' loop.

Two Python loops, runs interleaved with the C++ one:
- classic: pure pursuit, env.step(ctrl.act(env.state)) (a Command each step);
- agent: what an RL agent does, obs -> policy -> action array -> env.step, with the bundled DDPG policy
  (controllers.make("ddpg").act(obs)).
Every run uses the scenario's seed. Per loop: the mean wall time of a step after the first (loading excluded) and the Python overhead, the part
of it not spent in C++ (the module times its own C++ work: SUMO, our step, the controller).

Usage: /usr/bin/python3 scripts/bench/env_loop.py MODULE_DIR SCENARIO.yaml [REPEATS]
Prints one JSON line: env_step_us, python_overhead_us (classic loop), agent_step_us,
agent_python_overhead_us, cpp_step_us (pure pursuit looped in C++), steps.
"""
import json
import sys
import time


def timed_episode(env, seed, policy, core):
    """Steps one episode with policy(obs) -> action; (wall us per step, non-C++ us per step, steps)."""
    obs, _ = env.reset(seed=seed)
    n, first, work0 = 0, 0.0, 0
    while True:
        obs, _, terminated, truncated, _ = env.step(policy(obs))
        n += 1
        if n == 1:
            first, work0 = time.perf_counter(), core.cpp_work_ns()
        if terminated or truncated:
            break
    wall, work = time.perf_counter() - first, 1e-9 * (core.cpp_work_ns() - work0)
    return (1e6 * wall / (n - 1), 1e6 * (wall - work) / (n - 1), n) if n > 1 else None


def main():
    sys.path.insert(0, sys.argv[1])
    import frenettrack
    core = frenettrack._core
    scenario = sys.argv[2]
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    env = frenettrack.Env(scenario)
    pp = frenettrack.controllers.make("pure_pursuit", scenario=scenario)
    ddpg = frenettrack.controllers.make("ddpg", scenario=scenario)
    env.reset()
    seed = env.seed  # the scenario's, as `bench cosim` times its C++ loop with
    classic, agent, cpp, steps = [], [], [], 0
    for _ in range(repeats):
        pp.reset()
        run = timed_episode(env, seed, lambda obs: pp.act(env.state), core)
        if run:
            classic.append(run)
            steps = run[2]
        ddpg.reset()
        run = timed_episode(env, seed, ddpg.act, core)
        if run:
            agent.append(run)
        cpp.append(env.run_episode(pp, seed)["loop_step_us"])
    env.close()

    def mean(rows, i):
        return sum(row[i] for row in rows) / len(rows)

    print(json.dumps({"env_step_us": mean(classic, 0), "python_overhead_us": mean(classic, 1),
                      "agent_step_us": mean(agent, 0), "agent_python_overhead_us": mean(agent, 1),
                      "cpp_step_us": sum(cpp) / len(cpp), "steps": steps}))


if __name__ == "__main__":
    main()
