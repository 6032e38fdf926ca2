"""frenettrack.VectorEnv: n environments stepped together, one SUMO each (libsumo holds one simulation
per process): the last in this process, the others in worker processes, all stepping at once, so n cores
are used. in_process=False puts every environment in a worker.

Gymnasium's vector API: reset(seed=...) -> (obs (n, k), infos), step(actions (n, 1)) -> (obs, rewards,
terminations, truncations, infos), infos as dicts of arrays with "_key" masks. Autoreset is Gymnasium
1.x's default ("next_step"): the step after an episode ended resets that environment, ignores its action
and returns its first observation with reward 0 and neither flag set.
"""
import mmap
import multiprocessing
import os
import pickle
import platform
import tempfile
import time

import numpy as np

from . import _core
from .spaces import Box

_ERRORS = {"ValueError": ValueError, "RuntimeError": RuntimeError, "TypeError": TypeError}


def _serve(env, cmd, arg):
    """One request to an environment -> ("ok", result) or ("error", (exception type, message))."""
    try:
        if cmd == "step":
            return "ok", env.step(arg)
        if cmd == "reset":
            return "ok", env.reset(seed=arg)
        env.close()  # "close"
        return "ok", None
    except Exception as e:
        return "error", (type(e).__name__, str(e))


_SPIN_S = 0.002  # s a side spins on the channel before it polls: longer than a step, shorter than a pause
_SIZE = 1 << 22  # bytes of a channel: a 64 KiB request area, the rest for replies (episode metrics ~2 KiB)
_REQUEST_AT, _REPLY_AT = 64, 64 + (1 << 16)


class _Channel:
    """A worker's requests and replies through shared memory instead of its pipe: each side writes its
    message, then bumps a sequence number the other side spins on (no system call and no sleep per step,
    which on a VM cost more than a light step). After `spin` s of spinning a side waits on the pipe in short
    polls, which also tells it when the other side has died. Relies on x86-64's in-order stores."""

    def __init__(self, path, pipe, spin, create):
        fd = os.open(path, os.O_RDWR | (os.O_CREAT | os.O_EXCL if create else 0), 0o600)
        try:
            if create:
                os.ftruncate(fd, _SIZE)
            self._mm = mmap.mmap(fd, _SIZE)
        finally:
            os.close(fd)
        # request seq, reply seq, request length, reply length
        self._head = np.frombuffer(self._mm, dtype=np.int64, count=4)
        self._pipe, self._spin, self.path = pipe, spin, path
        self._sent = self._taken = 0

    def _put(self, at, data, seq_index):
        size = len(data)
        if at + size > (_REPLY_AT if at == _REQUEST_AT else _SIZE):
            raise RuntimeError(f"VectorEnv: a message of {size} bytes does not fit the shared channel")
        self._mm[at:at + size] = data
        self._head[seq_index + 2] = size
        self._head[seq_index] += 1

    def _wait(self, seq_index, seq):
        head = self._head
        if head[seq_index] >= seq:
            return
        deadline = time.perf_counter() + self._spin
        while head[seq_index] < seq:
            if time.perf_counter() > deadline and self._pipe.poll(0.0002) and head[seq_index] < seq:
                # Nothing is sent on the pipe once the channel is in use: what arrives is its end (the other
                # side died) or a close sent before the channel took over; either ends this side.
                raise EOFError

    def _get(self, at, seq_index):
        return pickle.loads(self._mm[at:at + int(self._head[seq_index + 2])])

    # The parent's side, a Connection's send/recv/poll.
    def send(self, message):
        self._put(_REQUEST_AT, pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL), 0)
        self._sent += 1

    def recv(self):
        try:
            self._wait(1, self._sent)
        except EOFError:
            raise RuntimeError("VectorEnv: a worker process ended unexpectedly") from None
        return self._get(_REPLY_AT, 1)

    def poll(self, timeout=0):
        deadline = time.perf_counter() + timeout
        while self._head[1] < self._sent:
            if self._pipe.poll(0.0005):
                return True  # the worker is gone: recv() says so
            if time.perf_counter() > deadline:
                return False
        return True

    # The worker's side.
    def serve(self, env):
        while True:
            self._taken += 1
            self._wait(0, self._taken)
            cmd, arg = self._get(_REQUEST_AT, 0)
            self._put(_REPLY_AT, pickle.dumps(_serve(env, cmd, arg), protocol=pickle.HIGHEST_PROTOCOL), 1)
            if cmd == "close":
                return

    def close(self):
        del self._head
        self._mm.close()
        self._pipe.close()


def _worker(pipe, scenario, kwargs, channel=None, spin=0.0):
    try:
        from frenettrack.env import Env
        env = Env(scenario, **kwargs)
        shared = _Channel(channel, pipe, spin, create=False) if channel else None
        pipe.send(("ok", (env.observation_space.low, env.observation_space.high, os.getpid())))
    except Exception as e:  # reported to the parent, which raises it
        pipe.send(("error", (type(e).__name__, str(e))))
        return
    if shared:
        try:
            shared.serve(env)
        except EOFError:  # the parent is gone
            env.close()
        return
    while True:
        try:
            cmd, arg = pipe.recv()
        except EOFError:  # the parent is gone
            env.close()
            return
        pipe.send(_serve(env, cmd, arg))
        if cmd == "close":
            return


class _InProcess:
    """The last environment, stepped in this process while the workers step theirs (the parent would only
    wait): a pipe's send/recv with the work done at send."""

    def __init__(self, scenario, kwargs):
        from .env import Env
        self.env = Env(scenario, **kwargs)
        self._reply = ("ok", (self.env.observation_space.low, self.env.observation_space.high, os.getpid()))

    def send(self, message):
        self._reply = _serve(self.env, *message)

    def recv(self):
        return self._reply

    def poll(self, timeout=0):
        return True

    def close(self):
        self.env.close()


def _merge_infos(infos):
    """Per-environment dicts -> one dict of arrays, with a boolean mask "_key" saying who has the key."""
    n = len(infos)
    first = infos[0]
    keys = tuple(first)
    kinds = _SCALAR_KINDS.get(keys)
    if kinds is None and all(type(v) in (float, int, bool) for v in first.values()):
        kinds = _SCALAR_KINDS[keys] = tuple(type(v) for v in first.values())
    if kinds is not None and all(tuple(info) == keys for info in infos[1:]):
        # The usual step: the same numbers from every environment, stacked with one array call.
        table = np.array([list(info.values()) for info in infos], dtype=np.float64)
        masks = np.ones((len(keys), n), dtype=bool)
        out = {}
        for j, (k, kind) in enumerate(zip(keys, kinds)):
            out[k] = table[:, j] if kind is float else table[:, j].astype(np.int64 if kind is int else bool)
            out["_" + k] = masks[j]
        return out
    keys = list(first)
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
_SCALAR_KINDS = {}  # info keys -> their value types, for infos of numbers only (every step's)


class VectorEnv:
    metadata = {"autoreset_mode": "next_step"}

    def __init__(self, scenarios, n=None, *, in_process=True, transport="auto", **env_kwargs):
        """`scenarios`: one scenario file or a list; environment i runs scenarios[i % len(scenarios)]. `n`
        defaults to the number of scenarios. With `in_process` the last environment runs in this process
        (which would otherwise only wait for the workers) when its libsumo is free; the others each get a
        worker process. `transport`: "shared" (shared memory, spun on), "pipe" (the workers' pipes), or
        "auto": shared when every process can have a core of its own on x86-64. Other keywords go to each
        frenettrack.Env."""
        if transport not in ("auto", "shared", "pipe"):
            raise ValueError(f"transport: expected 'auto', 'shared' or 'pipe', got {transport!r}")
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
        self._ctx = multiprocessing.get_context("spawn")  # a fresh interpreter: no SUMO state inherited
        self._scenarios, self._env_kwargs = scenarios, env_kwargs
        self._pipes, self._procs = [], []
        self._dead = set()  # workers that died (SUMO aborted in them): reset() starts them again
        self._failed = False  # a step or reset lost its replies: the next call must be reset()
        self.worker_restarts = 0
        local = None
        libsumo_taken = env_kwargs.get("backend", "libsumo") == "libsumo" and _core.libsumo_in_use()
        if in_process and not libsumo_taken:
            local = _InProcess(scenarios[(n - 1) % len(scenarios)], env_kwargs)
        workers = n - (local is not None)
        if transport == "auto":
            shared = platform.machine() in ("x86_64", "AMD64") and workers + 1 <= (os.cpu_count() or 1)
        else:
            shared = transport == "shared"
        self.transport = "shared" if shared else "pipe"
        unlinks = []
        try:
            channels = []
            for i in range(workers):
                pipe, channel, proc, unlink = self._start(i)
                unlinks.append(unlink)
                self._pipes.append(pipe)
                self._procs.append(proc)
                channels.append(channel)
            if local is not None:
                self._pipes.append(local)  # last: the workers get their requests before it works on its own
            ready = self._gather()  # each worker says it is ready on its pipe; the channel carries the rest
            for i, channel in enumerate(channels):
                self._pipes[i] = channel or self._pipes[i]
        except BaseException:
            self.close()
            raise
        finally:
            for unlink in unlinks:  # opened by every worker that got going: the name can go
                unlink()
        low, high, _ = ready[0]
        self.worker_pids = [r[2] for r in ready]
        self.single_observation_space = Box(low, high, dtype=np.float32)
        self.single_action_space = Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.observation_space = Box(np.tile(low, (n, 1)), np.tile(high, (n, 1)), dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(n, 1), dtype=np.float32)
        self._autoreset = np.zeros(n, dtype=bool)

    def _start(self, i):
        """Worker i's process -> (its pipe, its shared channel or None, the process, a call that unlinks the
        channel's name once the worker has opened it)."""
        parent, child = self._ctx.Pipe()
        path = channel = None
        if self.transport == "shared":
            path = os.path.join("/dev/shm" if os.path.isdir("/dev/shm") else tempfile.gettempdir(),
                                f"frenettrack-{os.getpid()}-{id(self)}-{i}-{self.worker_restarts}")
            channel = _Channel(path, parent, _SPIN_S, create=True)
        proc = self._ctx.Process(target=_worker, daemon=True,
                                 args=(child, self._scenarios[i % len(self._scenarios)], self._env_kwargs, path, _SPIN_S))
        try:
            proc.start()
        except BaseException:
            if path:
                os.unlink(path)
            raise
        child.close()
        return parent, channel, proc, (lambda: os.unlink(path)) if path else (lambda: None)

    def _gather(self, indices=None):
        """The replies of the environments in `indices` (default all), every one read even when one failed,
        so the others stay in step with their requests."""
        indices = range(len(self._pipes)) if indices is None else indices
        replies, dead = [], []
        for i in indices:
            try:
                replies.append(self._pipes[i].recv())
            except (EOFError, OSError, RuntimeError):
                dead.append(i)
                replies.append(None)
        if dead:
            self._dead.update(dead)
            self._failed = True
            for i in dead:
                self._procs[i].join(5)
            what = ", ".join(f"worker {i} (exit code {self._procs[i].exitcode})" for i in dead)
            raise RuntimeError(f"VectorEnv: {what} ended unexpectedly (SUMO aborted or was killed); this call's "
                               "results are lost: reset() starts it again")
        for status, payload in replies:
            if status == "error":
                kind, message = payload
                if kind == "RuntimeError":  # SUMO failed in that environment: the step is not whole
                    self._failed = True
                raise _ERRORS.get(kind, RuntimeError)(message)
        return [payload for _, payload in replies]

    def _restart_dead(self):
        starting, unlinks = [], []
        try:
            for i in sorted(self._dead):
                try:
                    self._pipes[i].close()
                except (OSError, RuntimeError):
                    pass
                pipe, channel, proc, unlink = self._start(i)
                starting.append((i, channel))
                unlinks.append(unlink)
                self._pipes[i], self._procs[i] = pipe, proc
            restarted = sorted(self._dead)
            self._dead.clear()
            for i, r in zip(restarted, self._gather(restarted)):
                self.worker_pids[i] = r[2]
            for i, channel in starting:
                self._pipes[i] = channel or self._pipes[i]
            self.worker_restarts += len(restarted)
        finally:
            for unlink in unlinks:
                unlink()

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
        if self._dead:
            self._restart_dead()
        self._failed = False
        for p, s in zip(self._pipes, seeds):
            p.send(("reset", s))
        replies = self._gather()
        self._autoreset[:] = False
        return np.stack([r[0] for r in replies]), _merge_infos([r[1] for r in replies])

    def step(self, actions):
        if self._failed:
            raise RuntimeError("VectorEnv: an earlier call failed and its results are lost: call reset()")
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
            except (EOFError, OSError, RuntimeError):
                pass
            try:
                p.close()
            except (OSError, RuntimeError):
                pass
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
