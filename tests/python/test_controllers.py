"""frenettrack.controllers: the same controllers as the CLI, giving the same runs."""
import json

import numpy as np
import pytest

import frenettrack
from conftest import DEFAULT, run_cli

# Wall-clock fields differ run to run; the controller's name is the caller's.
UNTIMED = {"wall_time_s", "sumo_step_us", "control_step_us", "controller"}
# `run` counts SUMO's warnings after closing it (its log is complete only then); an Env keeps SUMO open.
RUN_ONLY = {"sumo_warnings", "sumo_warning_kinds", "sumo_teleports", "sumo_junction_collisions"}


def python_loop(env, ctrl, seed):
    ctrl.reset()
    env.reset(seed=seed)
    while True:
        _, _, terminated, truncated, info = env.step(ctrl.act(env.state))
        if terminated or truncated:
            return info


@pytest.mark.parametrize("name", ["mpc", "pure_pursuit", "ddpg"])
def test_a_python_loop_gives_the_cli_run(make_env, tmp_path, name):
    out = tmp_path / "run.json"
    cli = run_cli("run", DEFAULT, "--controller", name, "--seed", 3, "--json", out)
    assert cli.returncode == 0, cli.stderr
    expected = json.loads(out.read_text())
    env = make_env()
    ctrl = frenettrack.controllers.make(name, scenario=DEFAULT)
    info = python_loop(env, ctrl, 3)
    got = info["episode"]
    assert got["steps"] > 100
    assert set(got) == set(expected) - RUN_ONLY
    for key in set(expected) - UNTIMED - RUN_ONLY:
        assert got[key] == expected[key], key
    inside = env.run_episode(ctrl, 3)  # the same loop in C++
    for key in set(expected) - UNTIMED - RUN_ONLY:
        assert inside[key] == expected[key], key


def test_learned_controllers_act_on_observations(make_env):
    env = make_env()
    obs, _ = env.reset(seed=1)
    ddpg = frenettrack.controllers.make("ddpg")
    assert ddpg.learned and ddpg.observation == "frenet"
    a = ddpg.act(obs)
    assert a.dtype == np.float32 and a.shape == (1,) and env.action_space.contains(a)
    command = ddpg.act(env.state)
    assert isinstance(command, frenettrack.Command) and abs(command.steer) < 0.6
    steps = 0
    while True:
        obs, _, terminated, truncated, info = env.step(ddpg.act(obs))
        steps += 1
        if terminated or truncated:
            break
    assert steps > 100 and info["episode"]["collisions"] == 0
    cart = frenettrack.controllers.make("ddpg_cartesian")
    assert cart.observation == "cartesian"
    with pytest.raises(ValueError, match="expected an observation of 28 values, got 21"):
        cart.act(obs)


def test_a_residual_on_the_mpc_acts_on_the_state_only(make_env):
    """ddpg_mpc's action is a residual on its MPC, which env.step(action) does not apply: act(obs) is
    refused; act(env.state) gives its Command, and it drives the default scenario to the end."""
    env = make_env()
    obs, _ = env.reset(seed=1)
    residual = frenettrack.controllers.make("ddpg_mpc")
    assert residual.learned and residual.observation == "frenet"
    with pytest.raises(ValueError, match="a residual on mpc_dynamic, which env.step\\(action\\) does not apply"):
        residual.act(obs)
    residual.reset()
    while True:
        obs, _, terminated, truncated, info = env.step(residual.act(env.state))
        if terminated or truncated:
            break
    assert info["episode"]["completed"] and info["episode"]["collisions"] == 0


def test_names_and_bad_input():
    names = frenettrack.controllers.names()
    assert {"pure_pursuit", "stanley", "lqr", "mpc", "ddpg", "td3", "ppo"} <= set(names)
    mpc = frenettrack.controllers.make("mpc")
    assert not mpc.learned and mpc.observation is None and mpc.name == "mpc"
    with pytest.raises(ValueError, match="takes the tracking state"):
        mpc.act(np.zeros(17, dtype=np.float32))
    with pytest.raises(ValueError, match="pure_pursuit"):  # the message lists the known names
        frenettrack.controllers.make("bang_bang")
    with pytest.raises(ValueError, match="policy: lqr is a classic controller"):
        frenettrack.controllers.make("lqr", policy="x.policy")
    with pytest.raises(ValueError, match="missing.policy"):
        frenettrack.controllers.make("ddpg", policy="missing.policy")


def test_a_car_file_gives_the_cli_run_with_car(make_env, tmp_path):
    """make(..., car=CAR.json) is run --car: a softer front axle changes mpc_dynamic's run, as in the CLI."""
    car = tmp_path / "car.json"
    car.write_text(json.dumps({"car": {"mass": 1500, "yaw_inertia": 2600, "cg_to_front": 1.25,
                                       "cornering_front": 60000, "cornering_rear": 100000}}))
    out = tmp_path / "run.json"
    cli = run_cli("run", DEFAULT, "--controller", "mpc_dynamic", "--seed", 3, "--car", car, "--json", out)
    assert cli.returncode == 0, cli.stderr
    expected = json.loads(out.read_text())
    env = make_env()
    got = python_loop(env, frenettrack.controllers.make("mpc_dynamic", scenario=DEFAULT, car=car), 3)["episode"]
    assert got["lateral_rmse_m"] == expected["lateral_rmse_m"]
    plain = python_loop(env, frenettrack.controllers.make("mpc_dynamic", scenario=DEFAULT), 3)["episode"]
    assert plain["lateral_rmse_m"] != got["lateral_rmse_m"]
    bad = tmp_path / "bad.json"
    bad.write_text('{"car": {"mass": -1}}')
    with pytest.raises(ValueError, match="bad.json: car.mass: expected a positive number"):
        frenettrack.controllers.make("mpc_dynamic", car=bad)
