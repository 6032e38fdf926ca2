"""FrenetTrack from Python: a Gymnasium-style environment over SUMO co-simulation (Env, VectorEnv; FleetEnv: several egos in one SUMO),
Frenet references (ReferenceLine) and FrenetTrack's controllers (controllers.make).

Bad input raises ValueError and SUMO failures RuntimeError, with the command line's one-line message.
"""
import os
import pathlib
import sys

from . import _core  # noqa: E402

# SUMO's data must be the linked release's (the command line does the same).
os.environ["SUMO_HOME"] = _core.sumo_home
# The bundled policies and scenarios of an installed package: pip install . puts them under the
# environment's share/frenettrack, cmake --install under the prefix's (P/lib/python3/dist-packages/..).
_up = pathlib.Path(__file__).resolve().parents
for _data in [pathlib.Path(sys.prefix) / "share" / "frenettrack"] + ([_up[3] / "share" / "frenettrack"] if len(_up) > 3 else []):
    if (_data / "policy" / "models").is_dir():
        _core.set_data_dir(str(_data))
        break
from ._core import Command, ReferenceLine, TrackingState, __version__, sumo_version  # noqa: E402
from . import controllers  # noqa: E402
from .env import Env  # noqa: E402
from .vector import VectorEnv  # noqa: E402
from .fleet import FleetEnv  # noqa: E402
from .spaces import gymnasium as _gymnasium  # noqa: E402

if _gymnasium is not None and "FrenetTrack-v0" not in _gymnasium.registry:
    _gymnasium.register(id="FrenetTrack-v0", entry_point="frenettrack.env:Env")

__all__ = ["Env", "VectorEnv", "FleetEnv", "ReferenceLine", "TrackingState", "Command", "controllers", "__version__",
           "sumo_version"]
