"""frenettrack.FleetEnv: several egos in one SUMO, masks for who acted and who acts next, re-insertion."""
import os
import signal
import time

import numpy as np
import pytest

import frenettrack
from conftest import DEFAULT, sumo_children

ACOSTA = "/usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml"


def short_routes(tmp_path):
    path = tmp_path / "fleet.yaml"
    path.write_text(f"net: {ACOSTA}\nego:\n  route: {{random: {{min_length: 200}}}}\n  speed: 10\n"
                    "traffic: {density: 2}\nseed: 1\nduration: 80\n")
    return str(path)


def drive(scenario, n, seed):
    rewards, ended, lives = [], 0, 0
    with frenettrack.FleetEnv(scenario, n, speed=9.0) as env:
        assert env.num_egos == n and env.single_observation_space.shape == (21,)
        obs, infos = env.reset(seed=seed)
        acting = infos["acting"]
        assert obs.shape == (n, 21) and obs.dtype == np.float32 and acting.shape == (n,)
        assert not obs[~acting].any()  # rows of egos not yet in are zeros
        while not env.expired:
            obs, r, term, trunc, infos = env.step(np.full(n, 0.1, dtype=np.float32))
            stepped = infos["stepped"]
            assert (stepped == acting).all()  # exactly the egos that acted have a transition
            assert not r[~stepped].any() and not term[~stepped].any() and not trunc[~stepped].any()
            done = term | trunc
            assert not (infos["acting"] & done).any()  # an ego does not act in the step it ended
            ended += int(done.sum())
            lives += len(infos["episodes"])
            rewards.append(r.copy())
            acting = infos["acting"]
        with pytest.raises(RuntimeError, match="call reset"):
            env.step(np.zeros(n))
        with pytest.raises(ValueError, match="expected 4 values"):
            env.reset(seed=seed)
            env.step(np.zeros(n + 1))
    return np.array(rewards), ended, lives


def test_egos_share_one_sumo_and_come_back_on_new_routes(tmp_path):
    scenario = short_routes(tmp_path)
    rewards, ended, lives = drive(scenario, 4, 3)
    assert rewards.shape[1] == 4 and 700 < rewards.shape[0] < 800  # 80 s of 0.1 s steps
    assert ended >= 4 and lives == ended
    again, _, _ = drive(scenario, 4, 3)
    assert np.array_equal(again, rewards)  # the same seed repeats bit for bit
    other, _, _ = drive(scenario, 4, 4)
    assert not np.array_equal(other, rewards)


def test_bad_arguments_and_libsumo_held(make_env):
    with pytest.raises(ValueError, match="num_egos: expected 1 to 256"):
        frenettrack.FleetEnv(DEFAULT, 0)
    with pytest.raises(ValueError, match="speed: expected a positive number"):
        frenettrack.FleetEnv(DEFAULT, 2, speed=-1.0)
    make_env()
    with pytest.raises(RuntimeError, match="one simulation per process"):
        frenettrack.FleetEnv(DEFAULT, 2)


def test_over_traci_a_dead_sumo_raises_and_reset_starts_it_again(tmp_path):
    scenario = short_routes(tmp_path)
    with frenettrack.FleetEnv(scenario, 3, speed=9.0, backend="traci") as env:
        first, _ = env.reset(seed=5)
        for _ in range(20):
            env.step(np.zeros(3))
        (pid,) = sumo_children()
        os.kill(pid, signal.SIGABRT)
        with pytest.raises(RuntimeError, match=r"reset\(\) starts SUMO again"):
            for _ in range(5):
                env.step(np.zeros(3))
        with pytest.raises(RuntimeError, match="call reset"):
            env.step(np.zeros(3))
        obs, _ = env.reset(seed=5)
        assert np.array_equal(obs, first)
        assert sumo_children() != [pid]
        for _ in range(20):
            obs, rewards, *_ = env.step(np.zeros(3))
        assert np.isfinite(rewards).all()
    deadline = time.time() + 10
    while sumo_children() and time.time() < deadline:
        time.sleep(0.05)
    assert sumo_children() == []
