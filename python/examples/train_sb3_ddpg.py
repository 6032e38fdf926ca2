#!/usr/bin/env python3
"""Training Stable-Baselines3's DDPG on FrenetTrack-v0, then driving a seed it did not train on.

Needs gymnasium and stable-baselines3 (the test set-up's .venv/ has both, pinned; the suite runs this
with a short budget):

    PYTHONPATH=build/python .venv/bin/python python/examples/train_sb3_ddpg.py scenarios/urban.yaml 50000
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
             tau=0.005, gamma=0.99, verbose=0, seed=1)
model.learn(total_timesteps=steps)
model.save("ddpg_frenettrack_sb3")  # ddpg_frenettrack_sb3.zip; DDPG.load() reads it back

obs, info = env.reset(seed=100)  # a seed not trained on
while True:
    action, _ = model.predict(obs, deterministic=True)
    obs, reward, terminated, truncated, info = env.step(action)
    if terminated or truncated:
        break
print(f"stable-baselines3 DDPG, {steps} steps: {info['episode']['steps']} steps driven, ended by {info['reason']}, "
      f"lateral rmse {info['episode']['lateral_rmse_m']:.3f} m")
env.close()
