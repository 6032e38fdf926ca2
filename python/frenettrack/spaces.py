"""Gymnasium's Env base class and Box when gymnasium is importable; otherwise stand-ins with the same
attributes and methods, so the environment works (and type-checks the same way) without it."""
import numpy as np

try:
    import gymnasium
    from gymnasium.spaces import Box
    EnvBase = gymnasium.Env
except ImportError:
    gymnasium = None

    class EnvBase:
        """What gymnasium.Env gives a subclass that the environment uses."""
        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        np_random = None

        def reset(self, *, seed=None, options=None):
            if seed is not None or self.np_random is None:
                self.np_random = np.random.default_rng(seed)

        def close(self):
            pass

        @property
        def unwrapped(self):
            return self

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.close()
            return False

    class Box:
        """A bounded box of float values: gymnasium.spaces.Box's attributes and methods that agents use."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            if shape is None:
                shape = np.shape(low) if np.ndim(low) else np.shape(high)
            self.shape = tuple(int(d) for d in shape)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
            self._rng = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            return self._rng.uniform(self.low, self.high).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype) and bool(np.all(x >= self.low))
                    and bool(np.all(x <= self.high)))

        __contains__ = contains

        def is_bounded(self, manner="both"):
            return bool(np.all(np.isfinite(self.low)) and np.all(np.isfinite(self.high)))

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                    and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
