"""frenettrack.VectorEnv: worker processes, batched arrays, next-step autoreset."""
import os
import signal

import numpy as np
import pytest

import frenettrack
from conftest import DEFAULT, write_scenario


@pytest.mark.parametrize("transport", ["shared", "pipe"])
def test_batches_in_separate_processes_with_next_step_autoreset(tmp_path, transport):
    short = write_scenario(tmp_path, duration=3)  # 30 steps
    with frenettrack.VectorEnv([DEFAULT, short], in_process=False, transport=transport) as venv:
        assert venv.num_envs == 2 and venv.transport == transport
        assert len(set(venv.worker_pids)) == 2 and os.getpid() not in venv.worker_pids
        assert venv.observation_space.shape == (2, 21) and venv.action_space.shape == (2, 1)
        obs, infos = venv.reset(seed=5)
        assert obs.shape == (2, 21) and obs.dtype == np.float32
        assert infos["t"].tolist() == [0.0, 0.0] and infos["_t"].all()
        zeros = np.zeros((2, 1), dtype=np.float32)
        for step in range(30):
            obs, rewards, terms, truncs, infos = venv.step(zeros)
            assert obs.shape == (2, 21) and rewards.shape == (2,)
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
    assert not [f for f in os.listdir("/dev/shm") if f.startswith(f"frenettrack-{os.getpid()}-")]


@pytest.mark.parametrize("transport", ["shared", "pipe"])
def test_a_dead_worker_is_reported_not_waited_for(transport):
    venv = frenettrack.VectorEnv(DEFAULT, 2, in_process=False, transport=transport)
    try:
        venv.reset(seed=1)
        venv._procs[0].kill()
        venv._procs[0].join(10)
        with pytest.raises((RuntimeError, EOFError, BrokenPipeError)):
            for _ in range(5):
                venv.step(np.zeros((2, 1), dtype=np.float32))
    finally:
        venv.close()
    assert all(not p.is_alive() for p in venv._procs)


@pytest.mark.parametrize("transport", ["shared", "pipe"])
def test_a_worker_whose_sumo_aborted_is_started_again_by_reset(transport):
    """A SIGABRT in a worker (as a SUMO assertion under libsumo) raises RuntimeError naming it; the other
    worker's reply is read, so after reset() both step on as a new VectorEnv with the same seeds would."""
    venv = frenettrack.VectorEnv(DEFAULT, 2, in_process=False, transport=transport)
    try:
        first, _ = venv.reset(seed=11)
        for _ in range(5):
            venv.step(np.zeros((2, 1), dtype=np.float32))
        old = list(venv.worker_pids)
        os.kill(old[0], signal.SIGABRT)
        with pytest.raises(RuntimeError, match=r"worker 0 \(exit code -6\) ended unexpectedly.*reset\(\) starts"):
            for _ in range(5):
                venv.step(np.zeros((2, 1), dtype=np.float32))
        with pytest.raises(RuntimeError, match="call reset"):
            venv.step(np.zeros((2, 1), dtype=np.float32))
        obs, _ = venv.reset(seed=11)
        assert venv.worker_restarts == 1
        assert venv.worker_pids[0] != old[0] and venv.worker_pids[1] == old[1]
        assert np.array_equal(obs, first)
        for _ in range(5):
            obs, rewards, *_ = venv.step(np.zeros((2, 1), dtype=np.float32))
        assert np.isfinite(rewards).all()
    finally:
        venv.close()
    assert all(not p.is_alive() for p in venv._procs)
    assert not [f for f in os.listdir("/dev/shm") if f.startswith(f"frenettrack-{os.getpid()}-")]


def test_the_last_env_in_this_process_unless_libsumo_is_taken(tmp_path):
    short = write_scenario(tmp_path, duration=2)
    with frenettrack.VectorEnv([DEFAULT, short]) as venv:
        assert venv.worker_pids[1] == os.getpid() and venv.worker_pids[0] != os.getpid()
        venv.reset(seed=1)
        for _ in range(21):  # through the short one's end and autoreset
            obs, rewards, terms, truncs, infos = venv.step(np.zeros((2, 1), dtype=np.float32))
        assert rewards[1] == 0.0 and infos["t"][1] == 0.0 and infos["t"][0] > 2.0
        with pytest.raises(RuntimeError, match="one simulation per process"):
            frenettrack.Env(DEFAULT)
    frenettrack.Env(DEFAULT).close()  # freed by close()
    env = frenettrack.Env(DEFAULT)
    try:
        with frenettrack.VectorEnv(DEFAULT, 2) as venv:  # this process's libsumo is taken: all in workers
            assert os.getpid() not in venv.worker_pids
            venv.reset()
    finally:
        env.close()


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
    with pytest.raises(ValueError, match="transport: expected"):
        frenettrack.VectorEnv(DEFAULT, 1, transport="carrier-pigeon")
    with frenettrack.VectorEnv(DEFAULT, 2) as venv:
        venv.reset()
        with pytest.raises(ValueError, match=r"actions: expected shape \(2, 1\)"):
            venv.step(np.zeros(3, dtype=np.float32))
