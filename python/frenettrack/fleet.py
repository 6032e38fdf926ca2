"""frenettrack.FleetEnv: several egos in one SUMO (libsumo, in this process, or with backend="traci" a
SUMO process of its own), stepped together, as `frenettrack train` explores with `egos: N`. One SUMO
step serves every ego, so n egos cost far less than n environments.

Not Gymnasium's vector API, because an ego whose episode ended does not come back at once: it waits
until SUMO has room to re-insert it on a new route while the others drive on. Arrays have one row per
ego and `infos` say which rows are real:
- reset(seed=None) -> (obs (n, k), {"acting": (n,) bool})
- step(actions (n,) or (n, 1)) -> (obs, rewards (n,), terminations (n,), truncations (n,), infos) with
  infos["stepped"]: the egos that acted in this step (their reward and flags are real; a transition is
  (previous obs row, action, reward, obs row) for exactly those), infos["acting"]: the egos whose obs row
  is what they act on next (the others' actions are ignored), infos["episodes"]: the metrics of the
  episodes that ended in this step. The obs row of an ego whose episode ended holds its last
  observation; rows of egos waiting to enter are zeros.
- `expired`: the simulation has run the scenario's duration (its generated traffic ends there); reset().
A SUMO failure in step() raises RuntimeError and loses every ego's episode; reset() starts SUMO again.
Over libsumo, what kills SUMO (an assertion of SUMO 1.15's) kills this process: backend="traci" survives it.
"""
import numpy as np

from . import _core
from .spaces import Box


class FleetEnv:
    def __init__(self, scenario, num_egos, *, seed=None, observation="frenet", plant=None, speed=None, lag=None,
                 delay=None, backend="libsumo"):
        self._core = _core.CoreFleetEnv(str(scenario), int(num_egos), seed, observation, plant, speed, lag, delay,
                                        backend)
        self.num_egos = self._core.num_egos
        self.single_observation_space = Box(self._core.low(), self._core.high(), dtype=np.float32)
        self.single_action_space = Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.step = self._core.step

    def reset(self, *, seed=None, options=None):
        return self._core.reset(seed)

    @property
    def expired(self):
        return self._core.expired

    def close(self):
        self._core.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
