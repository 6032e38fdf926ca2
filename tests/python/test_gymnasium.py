"""The gymnasium path: Env subclasses gymnasium.Env, its spaces are gymnasium Boxes, FrenetTrack-v0 is
registered. Against the real gymnasium when importable, else against a minimal stand-in package (Debian 12
has no gymnasium; it is not vendored)."""
import importlib.util
import os
import subprocess
import sys
import textwrap

import numpy as np

from conftest import DEFAULT

CHECK = textwrap.dedent(f"""
    import gymnasium, numpy as np, frenettrack
    assert issubclass(frenettrack.Env, gymnasium.Env)
    assert "FrenetTrack-v0" in gymnasium.registry
    env = gymnasium.make("FrenetTrack-v0", scenario={DEFAULT!r})
    assert isinstance(env.observation_space, gymnasium.spaces.Box)
    assert isinstance(env.action_space, gymnasium.spaces.Box)
    obs, info = env.reset(seed=2)
    assert env.observation_space.contains(obs)
    obs, reward, terminated, truncated, info = env.step(np.zeros(1, dtype=np.float32))
    assert env.observation_space.contains(obs) and "s" in info
    env.close()
    print("ok")
""")

STAND_IN = textwrap.dedent("""
    # A stand-in with the parts of gymnasium's API the module uses.
    import importlib
    import numpy as np
    from . import spaces
    registry = {}

    class Env:
        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        np_random = None
        def reset(self, *, seed=None, options=None):
            if seed is not None or self.np_random is None:
                self.np_random = np.random.default_rng(seed)
        def close(self):
            pass

    class EnvSpec:
        def __init__(self, id, entry_point):
            self.id, self.entry_point = id, entry_point

    def register(id, entry_point):
        if id in registry:
            raise ValueError("registered twice: " + id)
        registry[id] = EnvSpec(id, entry_point)

    def make(id, **kwargs):
        module, name = registry[id].entry_point.split(":")
        env = getattr(importlib.import_module(module), name)(**kwargs)
        env.spec = registry[id]
        return env
""")

BOX = textwrap.dedent("""
    import numpy as np
    class Box:
        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            shape = shape if shape is not None else np.shape(low)
            self.shape = tuple(shape)
            self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape)
            self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape)
        def contains(self, x):
            x = np.asarray(x)
            return x.shape == self.shape and x.dtype == self.dtype and bool(((x >= self.low) & (x <= self.high)).all())
""")


def test_gymnasium_path(tmp_path):
    env = dict(os.environ)
    if importlib.util.find_spec("gymnasium") is None:
        pkg = tmp_path / "gymnasium"
        pkg.mkdir()
        (pkg / "__init__.py").write_text(STAND_IN)
        (pkg / "spaces.py").write_text(BOX)
        env["PYTHONPATH"] = str(tmp_path) + os.pathsep + env.get("PYTHONPATH", "")
    run = subprocess.run([sys.executable, "-c", CHECK], capture_output=True, text=True, env=env, timeout=300)
    assert run.returncode == 0 and run.stdout.strip() == "ok", run.stderr


def test_real_gymnasium_check_env_passes():
    """gymnasium's own checker on FrenetTrack-v0: spaces, reset and step signatures, seeding (the same seed
    gives the same first observation), dtypes. The test set-up's environment has the real gymnasium
    (FT_REQUIRE_GYMNASIUM=1); elsewhere there is nothing to check against."""
    if os.environ.get("FT_REQUIRE_GYMNASIUM") != "1" and importlib.util.find_spec("gymnasium") is None:
        import pytest
        pytest.skip("no gymnasium here (bash scripts/setup.sh test installs it into .venv/)")
    import gymnasium
    from gymnasium.utils.env_checker import check_env
    import frenettrack
    assert gymnasium.__version__ == "0.29.1", gymnasium.__version__
    # Over TraCI: the checker makes a second environment from the spec beside the first, and libsumo
    # holds one simulation per process.
    env = gymnasium.make("FrenetTrack-v0", scenario=DEFAULT, backend="traci")
    assert isinstance(env.unwrapped, frenettrack.Env)
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


def test_without_gymnasium_the_same_api(make_env):
    import frenettrack
    from frenettrack import spaces
    env = make_env()
    if spaces.gymnasium is None:
        assert env.spec is None and env.unwrapped is env
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    sample = env.action_space.sample()
    assert env.action_space.contains(sample) and sample.dtype == np.float32
    assert frenettrack.Env.reset.__kwdefaults__ == {"seed": None, "options": None}



