"""render_mode="human": sumo-gui over TraCI, under a virtual X server."""
import os
import subprocess
import sys
import textwrap

from conftest import DEFAULT

SCRIPT = textwrap.dedent(f"""
    import os, numpy as np, frenettrack
    def guis():
        found = []
        for pid in filter(str.isdigit, os.listdir("/proc")):
            try:
                ppid = int(open(f"/proc/{{pid}}/stat").read().rsplit(")", 1)[1].split()[1])
                comm = open(f"/proc/{{pid}}/comm").read().strip()
            except OSError:
                continue
            if ppid == os.getpid() and comm.startswith("sumo-gui"):
                found.append(pid)
        return found
    env = frenettrack.Env({DEFAULT!r}, render_mode="human")
    assert env.render_mode == "human"
    obs, info = env.reset(seed=1)
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step(np.zeros(1, dtype=np.float32))
        assert env.render() is None
    print("gui processes while running:", len(guis()))
    env.close()
    import time
    deadline = time.time() + 10
    while guis() and time.time() < deadline:
        time.sleep(0.05)
    print("gui processes after close:", len(guis()))
""")


def test_human_render_mode_runs_sumo_gui_and_closes_it():
    run = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", sys.executable, "-c", SCRIPT],
                         capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert run.returncode == 0, run.stderr[-2000:]
    assert "gui processes while running: 1" in run.stdout
    assert "gui processes after close: 0" in run.stdout
