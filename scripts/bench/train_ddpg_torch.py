#!/usr/bin/env python3
"""The training task of `frenettrack bench train`, run by the Python stack: DDPG in PyTorch on
frenettrack.Env (Gymnasium's API over our libsumo), for a side-by-side figure.

The same task and budget as the C++ run beside it: the scenario at a fixed desired speed, DDPG with
64x64 ReLU networks, Adam 1e-3, gamma 0.98, tau 0.005, batch 128, a 200,000-transition buffer, 2,000
steps before learning, one update per step (or per --train-every K steps), Gaussian exploration 0.1, reward x 0.1, observations
normalised by running statistics; then one deterministic episode seeded 1000000 at the scenario's own
speed, a run that ends off the road or in a collision counting 1 m, as `train`'s validation counts it.
By default a lean loop written for this; with --sb3, Stable-Baselines3's DDPG with the same settings
(its VecNormalize for the observations, the reward scaled by a wrapper).

Usage: python3 scripts/bench/train_ddpg_torch.py MODULE_DIR SCENARIO.yaml STEPS SPEED [--train-every K] [--seed S] [--sb3]
Prints one JSON line: steps, wall_s, steps_per_s, lateral_rmse_m, learner. Needs python3-torch (and for
--sb3 the test set-up's .venv/bin/python, which has stable-baselines3 and gymnasium).
"""
import argparse
import json
import sys
import time

import numpy as np


FAILED_RUN_RMSE = 1.0  # train's kFailedRunRmse


def evaluate(frenettrack, scenario, act):
    env = frenettrack.Env(scenario)
    obs, _ = env.reset(seed=1000000)
    while True:
        obs, _, terminated, truncated, info = env.step(act(obs))
        if terminated or truncated:
            break
    env.close()
    return FAILED_RUN_RMSE if terminated else info["episode"]["lateral_rmse_m"]


def train_sb3(frenettrack, scenario, steps, speed, every, seed):
    import gymnasium
    import torch
    from stable_baselines3 import DDPG
    from stable_baselines3.common.noise import NormalActionNoise
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize
    torch.set_num_threads(1)

    def make():
        # Monitor as SB3 wraps a plain env itself (its info["episode"] replaces ours in its logger).
        return Monitor(gymnasium.wrappers.TransformReward(frenettrack.Env(scenario, speed=speed), lambda r: 0.1 * r))

    env = VecNormalize(DummyVecEnv([make]), norm_obs=True, norm_reward=False, clip_obs=5.0, gamma=0.98)
    model = DDPG("MlpPolicy", env, action_noise=NormalActionNoise(np.zeros(1), 0.1 * np.ones(1)),
                 learning_rate=1e-3, buffer_size=200_000, batch_size=128, learning_starts=2000, tau=0.005,
                 gamma=0.98, train_freq=every, gradient_steps=1, policy_kwargs={"net_arch": [64, 64]}, seed=seed,
                 device="cpu")
    t0 = time.perf_counter()
    model.learn(total_timesteps=steps)
    wall = time.perf_counter() - t0
    env.close()
    return wall, lambda o: model.predict(env.normalize_obs(o), deterministic=True)[0], "stable-baselines3"


def train_torch(frenettrack, scenario, steps, speed, every, seed):
    import torch
    from torch import nn
    torch.set_num_threads(1)
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    env = frenettrack.Env(scenario, speed=speed)
    k = env.observation_space.shape[0]

    def mlp(sizes, last):
        layers = []
        for i in range(len(sizes) - 1):
            layers += [nn.Linear(sizes[i], sizes[i + 1]), nn.ReLU() if i + 2 < len(sizes) else last]
        return nn.Sequential(*layers)

    actor, actor_t = mlp([k, 64, 64, 1], nn.Tanh()), mlp([k, 64, 64, 1], nn.Tanh())
    critic, critic_t = mlp([k + 1, 64, 64, 1], nn.Identity()), mlp([k + 1, 64, 64, 1], nn.Identity())
    actor_t.load_state_dict(actor.state_dict())
    critic_t.load_state_dict(critic.state_dict())
    opt_a = torch.optim.Adam(actor.parameters(), lr=1e-3)
    opt_c = torch.optim.Adam(critic.parameters(), lr=1e-3)
    cap, batch, starts, gamma, tau = 200_000, 128, 2000, 0.98, 0.005
    buf_o, buf_n = np.zeros((cap, k), np.float32), np.zeros((cap, k), np.float32)
    buf_a, buf_r, buf_d = np.zeros((cap, 1), np.float32), np.zeros((cap, 1), np.float32), np.zeros((cap, 1), np.float32)
    mean, m2, count = np.zeros(k), np.zeros(k), 0

    def norm(x):
        std = np.sqrt(m2 / max(count - 1, 1)) if count > 1 else np.ones(k)
        return np.clip((x - mean) / np.maximum(std, 1e-2), -5, 5).astype(np.float32)

    def act(o):
        with torch.no_grad():
            return actor(torch.from_numpy(norm(o)).unsqueeze(0)).numpy()[0]

    t0 = time.perf_counter()
    obs, _ = env.reset(seed=seed)
    for t in range(steps):
        a = np.clip(act(obs) + rng.normal(0, 0.1, 1), -1, 1).astype(np.float32)
        nxt, r, terminated, truncated, _ = env.step(a)
        i = t % cap
        buf_o[i], buf_a[i], buf_r[i], buf_n[i], buf_d[i] = obs, a, 0.1 * r, nxt, float(terminated)
        count += 1
        d = obs - mean
        mean += d / count
        m2 += d * (obs - mean)
        obs = nxt
        if terminated or truncated:
            obs, _ = env.reset(seed=seed + 1 + t)
        if t + 1 >= starts and (t + 1) % every == 0:
            idx = rng.integers(0, min(t + 1, cap), batch)
            o, nx = torch.from_numpy(norm(buf_o[idx])), torch.from_numpy(norm(buf_n[idx]))
            ac, rw, dn = torch.from_numpy(buf_a[idx]), torch.from_numpy(buf_r[idx]), torch.from_numpy(buf_d[idx])
            with torch.no_grad():
                y = rw + gamma * (1 - dn) * critic_t(torch.cat([nx, actor_t(nx)], 1))
            loss_c = ((critic(torch.cat([o, ac], 1)) - y) ** 2).mean()
            opt_c.zero_grad()
            loss_c.backward()
            opt_c.step()
            loss_a = -critic(torch.cat([o, actor(o)], 1)).mean()
            opt_a.zero_grad()
            loss_a.backward()
            opt_a.step()
            with torch.no_grad():
                for net, tgt in ((actor, actor_t), (critic, critic_t)):
                    for p, q in zip(net.parameters(), tgt.parameters()):
                        q.mul_(1 - tau).add_(tau * p)
    wall = time.perf_counter() - t0
    env.close()
    return wall, act, "pytorch"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("module_dir")
    p.add_argument("scenario")
    p.add_argument("steps", type=int)
    p.add_argument("speed", type=float)
    p.add_argument("--train-every", type=int, default=1)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--sb3", action="store_true")
    a = p.parse_args()
    sys.path.insert(0, a.module_dir)
    import frenettrack
    train = train_sb3 if a.sb3 else train_torch
    wall, act, learner = train(frenettrack, a.scenario, a.steps, a.speed, a.train_every, a.seed)
    steps, scenario = a.steps, a.scenario
    print(json.dumps({"steps": steps, "wall_s": wall, "steps_per_s": steps / wall,
                      "lateral_rmse_m": evaluate(frenettrack, scenario, act), "learner": learner}))


if __name__ == "__main__":
    main()
