"""frenettrack.VectorEnv: worker processes, batched arrays, next-step autoreset."""
import os

import numpy as np
import pytest

import frenettrack
from conftest import DEFAULT, write_scenario


def test_batches_in_separate_processes_with_next_step_autoreset(tmp_path):
    short = write_scenario(tmp_path, duration=3)  # 30 steps
    with frenettrack.VectorEnv([DEFAULT, short]) as venv:
        assert venv.num_envs == 2
        assert len(set(venv.worker_pids)) == 2 and os.getpid() not in venv.worker_pids
        assert venv.observation_space.shape == (2, 17) and venv.action_space.shape == (2, 1)
        obs, infos = venv.reset(seed=5)
        assert obs.shape == (2, 17) and obs.dtype == np.float32
        assert infos["t"].tolist() == [0.0, 0.0] and infos["_t"].all()
        zeros = np.zeros((2, 1), dtype=np.float32)
        for step in range(30):
            obs, rewards, terms, truncs, infos = venv.step(zeros)
            assert obs.shape == (2, 17) and rewards.shape == (2,)
        assert truncs.tolist() == [False, True] and not terms.any()
        assert infos["_reason"].tolist() == [False, True] and infos["reason"][1] == "time limit"
        assert infos["episode"]["_steps"].tolist() == [False, True] and infos["episode"]["steps"][1] == 30
        # The next step resets the ended one: its action is ignored, reward 0, neither flag.
        obs, rewards, terms, truncs, infos = venv.step(zeros)
        assert rewards[1] == 0.0 and not terms[1] and not truncs[1] and infos["t"][1] == 0.0
        assert infos["t"][0] > 3.0
        obs, rewards, terms, truncs, infos = venv.step(zeros)
        assert abs(infos["t"][1] - 0.1) < 1e-9
        procs = venv._procs
    assert all(not p.is_alive() for p in procs)


def test_same_seed_as_a_single_env():
    with frenettrack.VectorEnv(DEFAULT, 2) as venv:
        batched, _ = venv.reset(seed=9)
    env = frenettrack.Env(DEFAULT)
    try:
        for i in range(2):
            single, _ = env.reset(seed=9 + i)
            np.testing.assert_array_equal(batched[i], single)
    finally:
        env.close()


def test_bad_input(tmp_path):
    with pytest.raises(ValueError, match="step_length"):
        frenettrack.VectorEnv([write_scenario(tmp_path, step_length=0)], 2)
    with pytest.raises(ValueError, match="n: expected a positive"):
        frenettrack.VectorEnv(DEFAULT, 0)
    with frenettrack.VectorEnv(DEFAULT, 2) as venv:
        venv.reset()
        with pytest.raises(ValueError, match=r"actions: expected shape \(2, 1\)"):
            venv.step(np.zeros(3, dtype=np.float32))
