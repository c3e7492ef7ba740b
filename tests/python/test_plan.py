# SPDX-License-Identifier: Apache-2.0
# ghpf.plan, trace, evaluate_path and map loading.
import json

import numpy as np
import pytest

import ghpf
from conftest import CLI_DATA, wall_with_gap


def polyline_length(path):
    return float(np.hypot(*np.diff(path, axis=0).T).sum())


def test_plan_through_the_gap():
    p = wall_with_gap()
    r = ghpf.plan(p, (3.5, 3.5), (36.5, 3.5))
    path = r.path
    assert path.shape[1] == 2 and path.shape[0] == r.metrics.points > 10
    np.testing.assert_allclose(path[0], (3.5, 3.5))
    assert np.hypot(*(path[-1] - (36.5, 3.5))) <= 1.0
    # The wall is column 20 below row 18: the path crosses x = 20..21 only through the gap.
    crossing = path[(path[:, 0] >= 20.0) & (path[:, 0] <= 21.0)]
    assert len(crossing) > 0 and np.all(crossing[:, 1] >= 18.0)
    assert r.metrics.length == pytest.approx(polyline_length(path), rel=1e-12)
    # Uniform P = 1 along the way: risk = length (eq. 5).
    assert r.metrics.risk == pytest.approx(r.metrics.length, rel=1e-12)
    assert r.metrics.min_fitness == 1.0
    assert r.report.converged and r.report is not None
    assert set(r.times) == {"solve", "trace", "total"}


def test_evaluate_path_matches_plan_and_integrates_risk():
    p = np.full((10, 10), 0.5)
    p[:, 5:] = 0.25
    # Straight across: 5 m at P = 0.5 and 4 m at P = 0.25 (x from 0.5 to 9.5).
    m = ghpf.evaluate_path(p, [[0.5, 4.5], [9.5, 4.5]])
    assert m.length == pytest.approx(9.0)
    assert m.risk == pytest.approx(4.5 / 0.5 + 4.5 / 0.25)
    assert m.min_fitness == 0.25 and m.total_turning == 0.0
    r = ghpf.plan(p, (0.5, 4.5), (9.5, 4.5))
    again = ghpf.evaluate_path(p, r.path)
    assert again.as_dict() == r.metrics.as_dict()


def test_many_starts_on_one_solve():
    p = wall_with_gap()
    pot = ghpf.solve(p, (3.5, 3.5), (36.5, 3.5))
    for start in [(1.5, 20.5), (10.5, 1.5), (35.5, 22.5)]:
        t = ghpf.trace(pot, start, (36.5, 3.5))
        assert t.reached_goal
        np.testing.assert_allclose(t.path[0], start)
        # Never inside the wall.
        cells = np.floor(t.path).astype(int)
        assert np.all(p[cells[:, 1].clip(0, 23), cells[:, 0].clip(0, 39)] > 0)


def test_nav2_map_as_the_cli_sees_it(wall_gap_yaml):
    m = ghpf.load_map(wall_gap_yaml)
    assert m.kind == "nav2" and m.shape == (12, 20) and m.resolution == pytest.approx(0.1)
    assert m.origin == pytest.approx((-1.0, -0.6))
    assert m.extent == pytest.approx((-1.0, 1.0, -0.6, 0.6))
    assert m.cell_center(0, 0) == pytest.approx((-0.95, -0.55))
    assert m.cell_at(-0.95, -0.55) == (0, 0) and m.cell_at(5.0, 0.0) is None
    r = ghpf.plan(m, (-0.75, -0.35), (0.75, -0.35))
    assert r.metrics.min_fitness > 0


def test_load_formats_agree():
    # The same map as MovingAI text and as a nav2 image (tests/cli/data/README.md).
    movingai = ghpf.load_map(CLI_DATA / "wall_gap.map")
    nav2 = ghpf.load_map(CLI_DATA / "wall_gap.yaml")
    assert movingai.kind == "movingai" and movingai.resolution == 1.0
    np.testing.assert_array_equal(movingai.p > 0, nav2.p > 0)
    npy = ghpf.load_map(CLI_DATA / "open_4x6.npy")
    assert npy.kind == "npy" and npy.shape == (4, 6)
    image = ghpf.load_map(CLI_DATA / "wall_gap.pgm", resolution=0.5, origin=(1.0, 2.0))
    assert image.kind == "image" and image.resolution == 0.5 and image.origin == (1.0, 2.0)


def test_npy_round_trip_with_placement(tmp_path):
    p = wall_with_gap()
    np.save(tmp_path / "p.npy", p)
    m = ghpf.load_map(tmp_path / "p.npy", resolution=0.25, origin=(-3.0, 4.0))
    np.testing.assert_array_equal(m.p, p)
    assert m.resolution == 0.25 and m.origin == (-3.0, 4.0)


def test_scenarios_follow_the_south_up_convention():
    entries = ghpf.read_scenarios(CLI_DATA / "wall_gap.scen")
    e = entries[0]
    # "2 9" in the file counts rows from the top of a 12-row map: row 12 - 1 - 9 = 2 from south.
    assert (e.width, e.height) == (20, 12)
    assert e.start_cell == (2, 2) and e.goal_cell == (17, 2)
    m = ghpf.load_map(CLI_DATA / "wall_gap.map")
    r = ghpf.plan(m, m.cell_center(*e.start_cell), m.cell_center(*e.goal_cell))
    assert r.metrics.length >= e.optimal_length * 0.99


def test_write_path(tmp_path):
    path = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]])
    ghpf.write_path(tmp_path / "p.json", path, frame_id="odom")
    doc = json.loads((tmp_path / "p.json").read_text())
    assert doc["header"]["frame_id"] == "odom"
    got = [[q["pose"]["position"]["x"], q["pose"]["position"]["y"]] for q in doc["poses"]]
    np.testing.assert_allclose(got, path)
    ghpf.write_path(tmp_path / "p.csv", path)
    np.testing.assert_allclose(np.loadtxt(tmp_path / "p.csv", delimiter=",", skiprows=1), path)
