"""frenettrack.Env: Gymnasium's Env contract on real SUMO (libsumo, headless)."""
import gc
import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import frenettrack
from conftest import DEFAULT, ROOT, run_cli, sumo_children, write_scenario

INFO_KEYS = {"t", "s", "l", "heading_error", "v", "collisions", "leader_gap", "off_lane"}


def drive(env, obs, policy):
    """Steps from observation `obs` with policy(i, obs) until the episode ends; returns the steps' tuples."""
    out = []
    i = 0
    while True:
        step = env.step(policy(i, obs))
        obs = step[0]
        out.append(step)
        i += 1
        if step[2] or step[3]:
            return out


def track(i, obs):
    """A residual that keeps the default road: back towards the line against l and the heading error."""
    return np.clip(-(0.1 * obs[0] + 1.0 * obs[2]) / 0.15, -1, 1).astype(np.float32).reshape(1)


def test_spaces_types_and_bounds(make_env):
    env = make_env()
    assert env.action_space.shape == (1,) and env.action_space.dtype == np.float32
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    space = env.observation_space
    assert space.shape == (21,) and space.dtype == np.float32
    assert np.all(np.isfinite(space.low)) and np.all(np.isfinite(space.high)) and np.all(space.low < space.high)
    obs, info = env.reset(seed=3)
    first = obs
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == (21,)
    assert space.contains(obs)
    assert INFO_KEYS <= set(info)
    rng = np.random.default_rng(0)
    steps = drive(env, first, lambda i, o: rng.uniform(-1, 1, size=1).astype(np.float32))
    for obs, reward, terminated, truncated, info in steps:
        assert obs.dtype == np.float32 and obs.shape == (21,) and space.contains(obs)
        assert isinstance(reward, float) and math.isfinite(reward)
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        assert INFO_KEYS <= set(info)
    last = steps[-1][4]
    assert last["reason"] and last["episode"]["steps"] == len(steps)
    # The steering history the observation ends with is the state's.
    state = env.state
    assert len(state.older_steer_cmds) == 3
    np.testing.assert_allclose(steps[-1][0][17:], [state.prev_steer, *state.older_steer_cmds], rtol=1e-6, atol=1e-7)
    assert env.metadata["render_modes"] == ["human"] and env.render_mode is None


def test_cartesian_observation(make_env):
    env = make_env(observation="cartesian")
    obs, _ = env.reset()
    assert obs.shape == (28,) and env.observation_space.shape == (28,)
    assert abs(obs[0] ** 2 + obs[1] ** 2 - 1) < 1e-5  # heading as (cos, sin)


def test_same_seed_same_trajectory(make_env):
    env = make_env()
    runs = []
    for _ in range(2):
        obs, _ = env.reset(seed=7)
        steps = drive(env, obs, track)
        runs.append((obs, [s[0] for s in steps], [s[1] for s in steps]))
    assert np.array_equal(runs[0][0], runs[1][0])
    assert len(runs[0][1]) == len(runs[1][1]) > 100
    assert all(np.array_equal(a, b) for a, b in zip(runs[0][1], runs[1][1]))
    assert runs[0][2] == runs[1][2]


def test_seeds_follow_on_without_a_seed(make_env):
    env = make_env(seed=11)
    env.reset()
    assert env.seed == 11
    env.reset()
    assert env.seed == 12
    env.reset(seed=4)
    env.reset()
    assert env.seed == 5


def test_route_end_and_time_limit_truncate(make_env, tmp_path):
    # Neither is a terminal state: the observation does not see the road's end coming. The hand-made
    # residual below holds the road on the kinematic plant (on the dynamic one it understeers off it).
    env = make_env(plant="kinematic")
    steps = drive(env, env.reset(seed=1)[0], track)
    _, _, terminated, truncated, info = steps[-1]
    assert truncated and not terminated and info["reason"] == "route end"
    assert info["episode"]["completed"]
    assert not any(s[2] or s[3] for s in steps[:-1])

    env.close()  # libsumo: one at a time
    short = make_env(write_scenario(tmp_path, duration=5))
    steps = drive(short, short.reset(seed=1)[0], track)
    _, _, terminated, truncated, info = steps[-1]
    assert truncated and not terminated and info["reason"] == "time limit"
    assert len(steps) == 50


def test_step_outside_an_episode_raises(make_env):
    env = make_env()
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.zeros(1, dtype=np.float32))
    drive(env, env.reset()[0], track)
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.zeros(1, dtype=np.float32))


def test_close_frees_the_simulation():
    env = frenettrack.Env(DEFAULT)
    env.reset()
    with pytest.raises(RuntimeError, match="one simulation per process"):
        frenettrack.Env(DEFAULT)
    env.close()
    env.close()  # twice is fine
    with pytest.raises(RuntimeError, match="closed"):
        env.reset()
    again = frenettrack.Env(DEFAULT)
    again.reset()
    del again  # garbage collection closes it as well
    gc.collect()
    third = frenettrack.Env(DEFAULT)
    third.close()


def test_traci_backend_leaves_no_process(make_env):
    env = make_env(backend="traci")
    obs, _ = env.reset(seed=2)
    for _ in range(20):
        obs, *_ = env.step(np.zeros(1, dtype=np.float32))
    assert len(sumo_children()) == 1
    env.close()
    deadline = time.time() + 10
    while sumo_children() and time.time() < deadline:
        time.sleep(0.05)
    assert sumo_children() == []


def test_a_dead_sumo_raises_and_reset_starts_it_again(make_env):
    """SUMO aborting under TraCI (as its assertions do) costs the episode, not the Env: step() raises
    RuntimeError, and reset() starts a new SUMO that drives the same seed as a fresh Env does."""
    fresh = make_env(backend="traci")
    first, _ = fresh.reset(seed=7)
    fresh.close()
    env = make_env(backend="traci")
    env.reset(seed=3)
    for _ in range(10):
        env.step(np.zeros(1, dtype=np.float32))
    (pid,) = sumo_children()
    os.kill(pid, signal.SIGABRT)
    with pytest.raises(RuntimeError, match=r"killed by signal 6.*reset\(\) starts SUMO again"):
        for _ in range(5):
            env.step(np.zeros(1, dtype=np.float32))
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.zeros(1, dtype=np.float32))
    assert env.sumo_restarts == 0
    obs, _ = env.reset(seed=7)
    assert env.sumo_restarts == 1
    assert np.array_equal(obs, first)
    assert sumo_children() != [pid]
    for _ in range(10):
        obs, reward, terminated, truncated, _ = env.step(np.zeros(1, dtype=np.float32))
    assert math.isfinite(reward) and not terminated


def test_gil_is_released_while_sumo_steps(make_env):
    env = make_env(str(ROOT / "scenarios" / "mountain.yaml"))
    ctrl = frenettrack.controllers.make("pure_pursuit")
    done = {}
    thread = threading.Thread(target=lambda: done.update(env.run_episode(ctrl, 1)))
    stalls, last = [], time.perf_counter()
    start = last
    thread.start()
    while thread.is_alive():
        now = time.perf_counter()
        stalls.append(now - last)
        last = now
    elapsed = time.perf_counter() - start
    assert done["steps"] > 500 and elapsed > 0.05
    # Holding the GIL would stall this loop for the whole episode.
    assert max(stalls) < 0.5 * elapsed


def test_bad_input_raises_value_error_with_the_cli_message(make_env, tmp_path):
    bad = write_scenario(tmp_path, step_length=-1)
    with pytest.raises(ValueError) as e:
        frenettrack.Env(bad)
    message = str(e.value)
    assert "step_length" in message and "\n" not in message
    cli = run_cli("run", bad)
    assert cli.returncode == 2 and message in cli.stderr
    for kwargs, text in [({"observation": "polar"}, "observation: expected 'frenet' or 'cartesian'"),
                         ({"plant": "rocket"}, "plant: expected 'kinematic' or 'dynamic'"),
                         ({"speed": -3.0}, "speed: expected a positive"),
                         ({"lag": float("nan")}, "lag: expected"),
                         ({"backend": "carrier-pigeon"}, "carrier-pigeon"),
                         ({"render_mode": "rgb_array"}, "render_mode: expected None or 'human'"),
                         ({"seed": -1}, "seed: expected a non-negative")]:
        with pytest.raises(ValueError, match=text):
            frenettrack.Env(DEFAULT, **kwargs)
    with pytest.raises(ValueError, match="file not found"):
        frenettrack.Env(str(tmp_path / "missing.yaml"))
    env = make_env()
    env.reset()
    with pytest.raises(ValueError, match="action: expected a finite"):
        env.step(np.array([np.nan], dtype=np.float32))
    with pytest.raises(ValueError, match=r"action: expected an array of shape \(1,\)"):
        env.step(np.zeros(2, dtype=np.float32))
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"speed": 3})
    env.step(np.zeros(1, dtype=np.float32))  # still usable after refused input


def test_speed_and_actuator_overrides(make_env):
    env = make_env(speed=8.0, lag=0.3, delay=0.2, plant="dynamic")
    obs, _ = env.reset(seed=1)
    assert env._core.target_speed == 8.0
    steps = drive(env, obs, track)
    assert steps[-1][4]["episode"]["mean_speed_mps"] < 8.5


def test_shield_takes_over_a_policy_that_steers_off_the_road(make_env):
    """Full left residual every step leaves the road; with shield=True the fallback brings the car home."""
    def left(i, obs):
        return np.ones(1, dtype=np.float32)

    plain = make_env(seed=1)
    obs, _ = plain.reset(seed=1)
    off = drive(plain, obs, left)[-1][4]
    assert off["reason"] == "off road"
    assert off["episode"]["shield"] is False and off["episode"]["shield_interventions"] == 0
    plain.close()
    shielded = make_env(seed=1, shield=True)
    obs, _ = shielded.reset(seed=1)
    on = drive(shielded, obs, left)[-1][4]
    assert on["reason"] == "route end"
    episode = on["episode"]
    assert episode["shield"] is True and episode["collisions"] == 0
    assert episode["shield_interventions"] >= 1
    assert 0.5 < episode["shield_time_share"] < 1.0
    with pytest.raises(TypeError, match="shield: expected True or False"):
        make_env(shield="on")
