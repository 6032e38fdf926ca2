"""frenettrack.ReferenceLine against the C++ core's own conversion (`frenettrack frenet`)."""
import csv
import math

import numpy as np
import pytest

import frenettrack
from conftest import DEFAULT, ROOT, run_cli


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def points_near_the_route(ref, n=400, seed=0):
    rng = np.random.default_rng(seed)
    s = np.sort(rng.uniform(0, ref.length, n))
    sl = np.column_stack([s, rng.uniform(-3, 3, n)])
    xyh = ref.to_cartesian(sl)
    return xyh[:, :2] + rng.normal(0, 0.05, (n, 2)), xyh[:, 2] + rng.normal(0, 0.05, n)


def test_to_frenet_matches_the_cli(tmp_path):
    ref = frenettrack.ReferenceLine.from_scenario(DEFAULT)
    xy, heading = points_near_the_route(ref)
    src = tmp_path / "in.csv"
    np.savetxt(src, np.column_stack([xy, heading]), delimiter=",", fmt="%.17g", header="x,y,heading", comments="")
    out = tmp_path / "out.csv"
    cli = run_cli("frenet", "--scenario", DEFAULT, "--input", src, "--output", out)
    assert cli.returncode == 0, cli.stderr
    header, expected = read_csv(out)
    got = ref.to_frenet(xy, heading)
    assert got.shape == (len(xy), 4) and got.dtype == np.float64
    for col, name in enumerate(["s", "l", "dtheta", "kappa_r"]):
        # The CLI prints 9 significant digits: half a unit of the last is 5e-9 relative.
        np.testing.assert_allclose(got[:, col], expected[:, header.index(name)], rtol=5.1e-9, atol=1e-12)
    no_heading = ref.to_frenet(xy)
    np.testing.assert_array_equal(no_heading[:, 1], got[:, 1])
    assert np.all(np.isnan(no_heading[:, 2]))


def test_to_cartesian_matches_the_cli(tmp_path):
    ref = frenettrack.ReferenceLine.from_scenario(DEFAULT)
    sl = np.column_stack([np.linspace(0, ref.length, 200), np.linspace(-2, 2, 200)])
    src, out = tmp_path / "in.csv", tmp_path / "out.csv"
    np.savetxt(src, sl, delimiter=",", fmt="%.17g")
    cli = run_cli("frenet", "--scenario", DEFAULT, "--input", src, "--output", out, "--inverse")
    assert cli.returncode == 0, cli.stderr
    _, expected = read_csv(out)
    np.testing.assert_allclose(ref.to_cartesian(sl), expected, rtol=5.1e-9, atol=1e-12)


def test_round_trip_and_geometry():
    ref = frenettrack.ReferenceLine.from_scenario(DEFAULT)
    sl = np.column_stack([np.linspace(1, ref.length - 1, 500), np.full(500, 1.5)])
    back = ref.to_frenet(ref.to_cartesian(sl)[:, :2])
    np.testing.assert_allclose(back[:, :2], sl, atol=1e-6)
    s = np.linspace(0, ref.length, 7)
    assert ref.heading(s).shape == (7,) and ref.curvature(s).shape == (7,)
    assert isinstance(ref.curvature(10.0), float)

    r = 40.0
    t = np.linspace(0, 2 * math.pi, 361)
    circle = frenettrack.ReferenceLine.from_polyline(np.column_stack([r * np.cos(t), r * np.sin(t)]))
    assert circle.closed and abs(circle.length - 2 * math.pi * r) < 0.01
    np.testing.assert_allclose(circle.curvature(np.linspace(0, circle.length, 50)), 1 / r, rtol=1e-3)
    f = circle.to_frenet(np.array([[r + 2.0, 0.0], [0.0, r - 1.0]]))
    np.testing.assert_allclose(f[:, 1], [-2.0, 1.0], atol=2e-3)  # left of a counter-clockwise circle is inside (chords: sagitta 1.5 mm)

    lanes = frenettrack.ReferenceLine.from_lanes(str(ROOT / "networks/s_curve/s_curve.net.xml"), ["e1_0"])
    assert 0 < lanes.length < ref.length
    ints = circle.to_frenet(np.array([[40, 0]]))  # integer arrays are converted
    assert abs(ints[0, 1]) < 2e-3


def test_bad_input():
    ref = frenettrack.ReferenceLine.from_scenario(DEFAULT)
    with pytest.raises(ValueError, match=r"xy: expected an \(N, 2\) array"):
        ref.to_frenet(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="xy: row 1: expected finite values"):
        ref.to_frenet(np.array([[0.0, 0.0], [np.nan, 1.0]]))
    with pytest.raises(ValueError, match=r"heading: expected an \(N,\) array"):
        ref.to_frenet(np.zeros((3, 2)), np.zeros(2))
    with pytest.raises(ValueError, match=r"sl: expected an \(N, 2\)"):
        ref.to_cartesian(np.zeros(4))
    with pytest.raises(ValueError, match="no lane 'nowhere_0'"):
        frenettrack.ReferenceLine.from_lanes(str(ROOT / "networks/s_curve/s_curve.net.xml"), ["nowhere_0"])
    with pytest.raises(ValueError, match="2 distinct points|at least 2"):
        frenettrack.ReferenceLine.from_polyline(np.zeros((3, 2)))
