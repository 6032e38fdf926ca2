"""FrenetTrack's controllers by name, as `frenettrack run --controller NAME` builds them.

    ctrl = frenettrack.controllers.make("mpc", scenario="scenarios/default.yaml")
    command = ctrl.act(env.state)        # a Command (steer, accel) for env.step
    a = frenettrack.controllers.make("ddpg").act(obs)   # learned: the raw action for an observation
"""
from ._core import Controller, controller_names


def make(name, policy=None, *, scenario=None, car=None):
    """A controller: classic ones (pure_pursuit, stanley, lqr, mpc, lqr_dynamic, mpc_dynamic) take the
    scenario's vehicle and actuator (the defaults without one), and the dynamic-model ones the car of `car`,
    a CAR.json from `frenettrack identify` (default: the dynamic plant's); learned ones (ddpg, td3, ppo,
    ddpg_cartesian, ppo_cartesian) load `policy`, else the scenario's `policy`, else the bundled policy of
    that name."""
    return Controller(str(name), None if policy is None else str(policy), None if scenario is None else str(scenario),
                      None if car is None else str(car))


def names():
    """Every name make() accepts."""
    return list(controller_names())


__all__ = ["Controller", "make", "names"]
