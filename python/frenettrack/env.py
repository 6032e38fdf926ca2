"""frenettrack.Env: one ego among SUMO's traffic, in Gymnasium's Env API.

The action is the learned steering residual a in [-1, 1] (shape (1,)), mapped as in training: the
curvature feed-forward of the road ahead plus a * 0.15 rad; speed follows the shared longitudinal law. A
frenettrack.Command (steer, accel), e.g. from controllers.make("mpc").act(env.state), drives the ego
directly instead. The observation is the Frenet (21 values) or Cartesian (28) one of the learned
controllers, float32, within observation_space's bounds.

shield=True puts the safety shield between the actions and the car (as `frenettrack run --shield`): when an
action would take the car out of its lane or too close to its leader, a fallback controller drives; the
episode's metrics (info["episode"]) count shield_interventions and shield_time_share.

A SUMO failure in step() or reset() (an error of SUMO's, or its process killed or aborted) raises
RuntimeError and loses the episode; the next reset() starts SUMO again. Over libsumo SUMO runs in this
process, so what kills SUMO (an assertion of SUMO 1.15's) kills the process too: backend="traci", or
VectorEnv(..., in_process=False), whose dead workers reset() starts again, survive it.
"""
import numpy as np

from . import _core
from .spaces import Box, EnvBase


class Env(EnvBase):
    """One ego among SUMO's traffic (see the module's help); a gymnasium.Env when gymnasium is importable."""

    metadata = {"render_modes": ["human"], "render_fps": 10}

    def __init__(self, scenario, *, backend="libsumo", seed=None, observation="frenet", plant=None, speed=None,
                 lag=None, delay=None, render_mode=None, shield=False):
        if render_mode not in (None, "human"):
            raise ValueError(f"render_mode: expected None or 'human', got {render_mode!r}")
        human = render_mode == "human"
        if human and backend == "libsumo":
            backend = "traci"  # sumo-gui is a separate process, reached over TraCI
        if not isinstance(shield, bool):
            raise TypeError(f"shield: expected True or False, got {shield!r}")
        self._core = _core.CoreEnv(str(scenario), backend, seed, observation, plant, speed, lag, delay, human, shield)
        self.render_mode = render_mode
        self.observation_space = Box(self._core.low(), self._core.high(), dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.step = self._core.step  # one Python call less per step; same signature and result as Env.step

    def reset(self, *, seed=None, options=None):
        """Loads the scenario with `seed` (else the constructor's seed, else the scenario's, then one more at
        each reset), inserts the ego and returns (observation, info)."""
        if options:
            raise ValueError(f"options: this environment takes none, got {sorted(options)}")
        super().reset(seed=seed)
        return self._core.reset(seed)

    def step(self, action):
        """(observation, reward, terminated, truncated, info): terminated at a collision or off road;
        truncated at route end and at the scenario's duration (not terminal states: nothing in the observation
        says the road ends, so a learner should bootstrap there). info has t, s, l, heading_error, v, collisions, leader_gap,
        off_lane; at the end also reason and episode (the run's metrics, as `run --json`)."""
        return self._core.step(action)

    @property
    def state(self):
        """The ego's TrackingState now (what the classic controllers act on)."""
        return self._core.state

    @property
    def seed(self):
        """The seed of the current episode."""
        return self._core.seed

    @property
    def sumo_restarts(self):
        """How often reset() has started SUMO again after a SUMO failure (its process killed or aborted,
        or an error of SUMO's) raised RuntimeError in step() or reset()."""
        return self._core.sumo_restarts

    def metrics(self):
        """The episode's metrics so far (as `run --json`)."""
        return self._core.metrics()

    def reference_polyline(self):
        """The current route's reference, sampled: (N, 2) x, y."""
        return np.asarray(self._core.reference_polyline(), dtype=np.float64).reshape(-1, 2)

    def run_episode(self, controller, seed):
        """A whole episode driven by `controller` inside C++ (as `frenettrack run`); its metrics."""
        return self._core.run_episode(controller, seed)

    def render(self):
        """sumo-gui draws itself in render_mode "human"; nothing to return."""
        return None

    def close(self):
        """Ends the SUMO session (also done when the Env is garbage-collected)."""
        self._core.close()

