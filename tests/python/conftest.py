"""Shared fixtures: the repository's files, the frenettrack binary beside the module, Envs that close."""
import gc
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("FT_BINARY", str(ROOT / "build" / "frenettrack"))
DEFAULT = str(ROOT / "scenarios" / "default.yaml")


@pytest.fixture
def make_env():
    """Makes frenettrack.Envs and closes them after the test, so one failure leaves libsumo free."""
    import frenettrack
    made = []

    def make(scenario=DEFAULT, **kwargs):
        env = frenettrack.Env(scenario, **kwargs)
        made.append(env)
        return env

    yield make
    for env in made:
        env.close()
    gc.collect()


def run_cli(*args):
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, timeout=600)


def write_scenario(tmp_path, name="s.yaml", **changes):
    """A copy of the default scenario with absolute paths and top-level keys changed."""
    text = pathlib.Path(DEFAULT).read_text()
    lines = []
    for line in text.splitlines():
        key = line.split(":", 1)[0]
        if key in changes:
            continue
        line = line.replace("../networks/", str(ROOT / "networks") + "/")
        line = line.replace("[s_curve.rou.xml]", "[" + str(ROOT / "scenarios" / "s_curve.rou.xml") + "]")
        lines.append(line)
    lines += [f"{k}: {v}" for k, v in changes.items()]
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def sumo_children():
    """SUMO processes whose parent is this process."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            with open(f"/proc/{pid}/comm") as f:
                comm = f.read().strip()
        except OSError:
            continue
        if int(fields[1]) == os.getpid() and comm.startswith("sumo"):
            found.append(int(pid))
    return found
