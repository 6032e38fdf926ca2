#!/usr/bin/env python3
"""Training Stable-Baselines3's DDPG on FrenetTrack-v0 (not run in CI: needs gymnasium and
stable-baselines3, which Debian 12 does not package; e.g. `pip install stable-baselines3` in a venv made
with --system-site-packages, so Debian's numpy stays in use).

    PYTHONPATH=build/python python3 python/examples/train_sb3_ddpg.py scenarios/urban.yaml 50000
"""
import sys

import gymnasium
import numpy as np
from stable_baselines3 import DDPG
from stable_baselines3.common.noise import NormalActionNoise

import frenettrack  # noqa: F401  (registers FrenetTrack-v0)

scenario = sys.argv[1] if len(sys.argv) > 1 else "scenarios/default.yaml"
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 50_000

env = gymnasium.make("FrenetTrack-v0", scenario=scenario)
noise = NormalActionNoise(mean=np.zeros(1), sigma=0.2 * np.ones(1))
model = DDPG("MlpPolicy", env, action_noise=noise, learning_rate=1e-3, buffer_size=200_000, batch_size=256,
             tau=0.005, gamma=0.99, verbose=1, seed=1)
model.learn(total_timesteps=steps)
model.save("ddpg_frenettrack_sb3")

obs, info = env.reset(seed=100)  # a seed not trained on
while True:
    action, _ = model.predict(obs, deterministic=True)
    obs, reward, terminated, truncated, info = env.step(action)
    if terminated or truncated:
        break
print(info["reason"], info["episode"]["lateral_rmse_m"])
env.close()
