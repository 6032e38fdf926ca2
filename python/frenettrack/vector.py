"""frenettrack.VectorEnv: n environments stepped together, one SUMO each in its own worker process
(libsumo holds one simulation per process), so n cores are used.

Gymnasium's vector API: reset(seed=...) -> (obs (n, k), infos), step(actions (n, 1)) -> (obs, rewards,
terminations, truncations, infos), infos as dicts of arrays with "_key" masks. Autoreset is Gymnasium
1.x's default ("next_step"): the step after an episode ended resets that environment, ignores its action
and returns its first observation with reward 0 and neither flag set.
"""
import multiprocessing
import os

import numpy as np

from .spaces import Box

_ERRORS = {"ValueError": ValueError, "RuntimeError": RuntimeError, "TypeError": TypeError}


def _worker(pipe, scenario, kwargs):
    try:
        from frenettrack.env import Env
        env = Env(scenario, **kwargs)
        pipe.send(("ok", (env.observation_space.low, env.observation_space.high, os.getpid())))
    except Exception as e:  # reported to the parent, which raises it
        pipe.send(("error", (type(e).__name__, str(e))))
        return
    while True:
        try:
            cmd, arg = pipe.recv()
        except EOFError:  # the parent is gone
            env.close()
            return
        try:
            if cmd == "step":
                pipe.send(("ok", env.step(arg)))
            elif cmd == "reset":
                pipe.send(("ok", env.reset(seed=arg)))
            elif cmd == "close":
                env.close()
                pipe.send(("ok", None))
                return
        except Exception as e:
            pipe.send(("error", (type(e).__name__, str(e))))


def _merge_infos(infos):
    """Per-environment dicts -> one dict of arrays, with a boolean mask "_key" saying who has the key."""
    n = len(infos)
    keys = list(infos[0])
    for info in infos[1:]:
        keys.extend(k for k in info if k not in keys)
    out = {}
    for k in keys:
        values = [info.get(k, _MISSING) for info in infos]
        has = [v is not _MISSING for v in values]
        present = [v for v in values if v is not _MISSING]
        if all(isinstance(v, dict) for v in present):
            out[k] = _merge_infos([v if h else {} for v, h in zip(values, has)])
        else:
            sample = present[0]
            if all(has) and isinstance(sample, (bool, int, float)) and not isinstance(sample, np.ndarray):
                out[k] = np.array(values)  # the common case: a number from every environment
            else:
                kind = bool if isinstance(sample, (bool, np.bool_)) else \
                    np.float64 if isinstance(sample, float) else np.int64 if isinstance(sample, int) else object
                arr = np.zeros(n, dtype=kind) if kind is not object else np.empty(n, dtype=object)
                for i, (v, h) in enumerate(zip(values, has)):
                    if h:
                        arr[i] = v
                out[k] = arr
        out["_" + k] = np.array(has)
    return out


_MISSING = object()


class VectorEnv:
    metadata = {"autoreset_mode": "next_step"}

    def __init__(self, scenarios, n=None, **env_kwargs):
        """`scenarios`: one scenario file or a list; environment i runs scenarios[i % len(scenarios)]. `n`
        defaults to the number of scenarios. Other keywords go to each frenettrack.Env."""
        if isinstance(scenarios, (str, os.PathLike)):
            scenarios = [scenarios]
        scenarios = [str(s) for s in scenarios]
        if not scenarios:
            raise ValueError("scenarios: expected at least one scenario file")
        n = len(scenarios) if n is None else n
        if not isinstance(n, int) or n < 1:
            raise ValueError(f"n: expected a positive number of environments, got {n!r}")
        if env_kwargs.get("render_mode") is not None:
            raise ValueError("render_mode: a VectorEnv is headless (render one Env instead)")
        self.num_envs = n
        self.closed = False
        ctx = multiprocessing.get_context("spawn")  # a fresh interpreter: no SUMO state inherited
        self._pipes, self._procs = [], []
        for i in range(n):
            parent, child = ctx.Pipe()
            proc = ctx.Process(target=_worker, args=(child, scenarios[i % len(scenarios)], env_kwargs), daemon=True)
            proc.start()
            child.close()
            self._pipes.append(parent)
            self._procs.append(proc)
        try:
            ready = self._gather()
        except BaseException:
            self.close()
            raise
        low, high, _ = ready[0]
        self.worker_pids = [r[2] for r in ready]
        self.single_observation_space = Box(low, high, dtype=np.float32)
        self.single_action_space = Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.observation_space = Box(np.tile(low, (n, 1)), np.tile(high, (n, 1)), dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(n, 1), dtype=np.float32)
        self._autoreset = np.zeros(n, dtype=bool)

    def _gather(self):
        replies = [p.recv() for p in self._pipes]
        for status, payload in replies:
            if status == "error":
                kind, message = payload
                raise _ERRORS.get(kind, RuntimeError)(message)
        return [payload for _, payload in replies]

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError(f"options: this environment takes none, got {sorted(options)}")
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int):
            seeds = [seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: expected {self.num_envs} seeds, got {len(seeds)}")
        for p, s in zip(self._pipes, seeds):
            p.send(("reset", s))
        replies = self._gather()
        self._autoreset[:] = False
        return np.stack([r[0] for r in replies]), _merge_infos([r[1] for r in replies])

    def step(self, actions):
        if isinstance(actions, (list, tuple)) and len(actions) == self.num_envs:
            per_env = list(actions)  # may hold Commands
        else:
            arr = np.asarray(actions, dtype=np.float32)
            if arr.shape not in ((self.num_envs, 1), (self.num_envs,)):
                raise ValueError(f"actions: expected shape ({self.num_envs}, 1), got {arr.shape}")
            per_env = arr.reshape(self.num_envs, 1)[:, 0].tolist()  # floats: cheaper to send than arrays
        resetting = self._autoreset.copy()
        for p, a, r in zip(self._pipes, per_env, resetting):
            p.send(("reset", None) if r else ("step", a))
        replies = self._gather()
        obs, rewards, terms, truncs, infos = [], np.zeros(self.num_envs), np.zeros(self.num_envs, bool), \
            np.zeros(self.num_envs, bool), []
        for i, (reply, r) in enumerate(zip(replies, resetting)):
            if r:
                obs.append(reply[0])
                infos.append(reply[1])
            else:
                o, rewards[i], terms[i], truncs[i], info = reply
                obs.append(o)
                infos.append(info)
        self._autoreset = terms | truncs
        return np.stack(obs), rewards, terms, truncs, _merge_infos(infos)

    def close(self):
        if self.closed:
            return
        self.closed = True
        for p in self._pipes:
            try:
                p.send(("close", None))
            except (BrokenPipeError, OSError):
                pass
        for p in self._pipes:
            try:
                if p.poll(10):
                    p.recv()
            except (EOFError, OSError):
                pass
            p.close()
        for proc in self._procs:
            proc.join(5)
            if proc.is_alive():
                proc.terminate()
                proc.join(5)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        if hasattr(self, "closed"):
            self.close()
