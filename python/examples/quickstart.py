#!/usr/bin/env python3
"""frenettrack from Python: a random policy, then MPC, on the bundled default scenario.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/quickstart.py [SCENARIO]
"""
import pathlib
import sys

import numpy as np

import frenettrack

scenario = sys.argv[1] if len(sys.argv) > 1 else str(pathlib.Path(__file__).parents[2] / "scenarios/default.yaml")

# A random policy: the action is the steering residual in [-1, 1] on top of the road's feed-forward.
env = frenettrack.Env(scenario, seed=1)
obs, info = env.reset()
env.action_space.seed(0)
total, steps = 0.0, 0
while True:
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    total, steps = total + reward, steps + 1
    if terminated or truncated:
        break
print(f"random: {steps} steps, return {total:.1f}, ended by {info['reason']}, "
      f"lateral rmse {info['episode']['lateral_rmse_m']:.3f} m")

# A classic controller on the tracking state; a Command (steer, accel) drives the ego directly. On the
# kinematic plant, the model MPC predicts with (the bundled scenarios' dynamic plant understeers).
env.close()
env = frenettrack.Env(scenario, seed=1, plant="kinematic")
mpc = frenettrack.controllers.make("mpc", scenario=scenario)
mpc.reset()
obs, info = env.reset(seed=1)
while True:
    obs, reward, terminated, truncated, info = env.step(mpc.act(env.state))
    if terminated or truncated:
        break
m = info["episode"]
print(f"mpc: {m['steps']} steps, ended by {info['reason']}, lateral rmse {m['lateral_rmse_m']:.3f} m, "
      f"{m['collisions']} collisions")

# The route's reference, and Frenet coordinates of points near it.
ref = frenettrack.ReferenceLine.from_scenario(scenario)
sl = ref.to_frenet(ref.to_cartesian(np.array([[10.0, 0.5], [50.0, -1.0]]))[:, :2])
print(f"reference: {ref.length:.1f} m; (s, l) back from x, y: {np.round(sl[:, :2], 6).tolist()}")
env.close()
