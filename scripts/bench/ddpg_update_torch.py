#!/usr/bin/env python3
"""The DDPG update of `frenettrack bench ddpg`, in PyTorch, for a side-by-side figure.

Same sizes (obs, act, hidden, batch), same steps: target actor and critic forward, critic MSE step with
Adam, actor step through the critic's action gradient, soft updates of both targets; one thread.
Usage: /usr/bin/python3 scripts/bench/ddpg_update_torch.py [--hidden 64,64] [--batch 128] [--obs 8] [--act 2]
Prints one JSON line: {"updates_per_s": ...}. Needs Debian's python3-torch (and libopenblas0-pthread).
"""
import argparse
import json
import time

import torch
from torch import nn


def mlp(sizes, last):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        layers.append(nn.ReLU() if i + 2 < len(sizes) else last)
    return nn.Sequential(*layers)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hidden", default="64,64")
    p.add_argument("--batch", type=int, default=128)
    p.add_argument("--obs", type=int, default=8)
    p.add_argument("--act", type=int, default=2)
    a = p.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    hidden = [int(h) for h in a.hidden.split(",")]
    actor = mlp([a.obs] + hidden + [a.act], nn.Tanh())
    critic = mlp([a.obs + a.act] + hidden + [1], nn.Identity())
    actor_t = mlp([a.obs] + hidden + [a.act], nn.Tanh())
    critic_t = mlp([a.obs + a.act] + hidden + [1], nn.Identity())
    actor_t.load_state_dict(actor.state_dict())
    critic_t.load_state_dict(critic.state_dict())
    opt_a = torch.optim.Adam(actor.parameters(), lr=1e-3)
    opt_c = torch.optim.Adam(critic.parameters(), lr=1e-3)
    n = 5000
    buf_o, buf_n = torch.randn(n, a.obs), torch.randn(n, a.obs)
    buf_a, buf_r = torch.rand(n, a.act) * 2 - 1, torch.randn(n, 1)
    buf_d = (torch.arange(n) % 100 == 99).float().unsqueeze(1)
    gamma, tau = 0.99, 0.005

    def update():
        idx = torch.randint(0, n, (a.batch,))
        o, nx, ac, r, d = buf_o[idx], buf_n[idx], buf_a[idx], buf_r[idx], buf_d[idx]
        with torch.no_grad():
            y = r + gamma * (1 - d) * critic_t(torch.cat([nx, actor_t(nx)], 1))
        q = critic(torch.cat([o, ac], 1))
        loss_c = ((q - y) ** 2).mean()
        opt_c.zero_grad()
        loss_c.backward()
        opt_c.step()
        loss_a = -critic(torch.cat([o, actor(o)], 1)).mean()
        opt_a.zero_grad()
        loss_a.backward()  # also fills the critic's grads, which the next critic step zeroes
        opt_a.step()
        with torch.no_grad():
            for net, tgt in ((actor, actor_t), (critic, critic_t)):
                for pp, tp in zip(net.parameters(), tgt.parameters()):
                    tp.mul_(1 - tau).add_(pp, alpha=tau)

    for _ in range(50):
        update()
    rates = []
    for _ in range(5):
        t0, k = time.perf_counter(), 0
        while time.perf_counter() - t0 < 0.3:
            for _ in range(20):
                update()
            k += 20
        rates.append(k / (time.perf_counter() - t0))
    rates.sort()
    print(json.dumps({"updates_per_s": rates[len(rates) // 2]}))


if __name__ == "__main__":
    main()
