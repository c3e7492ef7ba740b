# SPDX-License-Identifier: Apache-2.0
# ghpf.Planner, the planner session: what it reuses, that its answers are a fresh plan's, and
# that a bad call changes nothing.
import numpy as np
import pytest

import ghpf
from conftest import wall_with_gap


def graded(n=40, seed=4):
    rng = np.random.default_rng(seed)
    p = 0.1 + 0.9 * rng.random((n, n))
    p[rng.random((n, n)) < 0.05] = 0.0
    p[1, 1] = p[n - 2, n - 2] = p[3, 2] = 1.0
    return p


def test_a_new_start_in_a_goal_rooted_field_is_one_trace():
    p = graded()
    s = ghpf.Planner(p, setting="dirichlet", tol=1e-12)
    s.set_start((1.5, 1.5))
    s.set_goal((38.5, 38.5))
    first = np.array(s.plan().path)
    assert s.report.reuse == "nothing" and s.report.iterations > 0
    s.plan()
    assert s.report.reuse == "result"
    s.set_start((2.5, 3.5))
    moved = np.array(s.plan().path)
    assert s.report.reuse == "field" and s.report.iterations == 0
    fresh = ghpf.plan(p, (2.5, 3.5), (38.5, 38.5), setting="dirichlet", tol=1e-12)
    np.testing.assert_array_equal(moved, fresh.path)
    assert not np.array_equal(moved[:3], first[:3])


def test_a_map_change_is_a_warm_solve_equal_to_a_fresh_plan():
    p = graded()
    s = ghpf.Planner(p, tol=1e-12)
    s.set_start((1.5, 1.5))
    s.set_goal((38.5, 38.5))
    s.plan()
    s.update_box((15, 15), (19, 19), 0.0)
    s.update_cells(np.array([[5, 6], [7, 8]]), np.array([0.3, 0.9]))
    r = s.plan()
    assert s.report.reuse == "warm_start" and s.report.changed_cells > 0
    q = p.copy()
    q[15:20, 15:20] = 0.0
    q[6, 5], q[8, 7] = 0.3, 0.9
    np.testing.assert_array_equal(s.map, q)
    fresh = ghpf.plan(q, (1.5, 1.5), (38.5, 38.5), tol=1e-12)
    np.testing.assert_allclose(np.asarray(r.potential), np.asarray(fresh.potential), atol=1e-9)
    # The path: every vertex within 0.1 cell of the fresh path's vertices' polyline.
    a, b = np.array(r.path), np.array(fresh.path)
    d = np.min(np.hypot(a[:, None, 0] - b[None, :, 0], a[:, None, 1] - b[None, :, 1]), axis=1)
    assert d.max() <= 0.3  # vertex-to-vertex, with steps of 0.25 cell


def test_bad_calls_raise_and_change_nothing():
    p = wall_with_gap()
    s = ghpf.Planner(p)
    with pytest.raises(ghpf.UsageError):
        s.plan()
    s.set_start((3.5, 3.5))
    s.set_goal((36.5, 3.5))
    s.plan()
    before = np.array(s.map)
    with pytest.raises(ghpf.InvalidProblemError, match="outside"):
        s.update_cells(np.array([[1, 1], [400, 1]]), np.array([0.5, 0.5]))
    with pytest.raises(ghpf.InvalidMapError):
        s.update_cells(np.array([[1, 1]]), np.array([np.nan]))
    with pytest.raises(ghpf.InvalidMapError):
        s.update_box((1, 1), (2, 2), -1.0)
    with pytest.raises(ghpf.UsageError):
        s.update_cells(np.array([1, 2, 3]), np.array([0.5]))
    np.testing.assert_array_equal(s.map, before)
    with pytest.raises(ghpf.InvalidProblemError, match="outside"):
        s.set_start((-1.0, 3.5))
    with pytest.raises(ghpf.InvalidProblemError, match="forbidden"):
        s.set_start((20.5, 3.5))  # in the wall
    s.plan()
    assert s.report.reuse == "result"
    with pytest.raises(ghpf.UsageError):
        ghpf.Planner(p, gamma=0.5)


def test_volume_planner_is_the_same_session_in_3d():
    p = np.ones((6, 8, 10))
    p[:5, :, 5] = 0.0  # a wall with a gap in the top layer
    s = ghpf.VolumePlanner(p, setting="dirichlet", tol=1e-12)
    s.set_start((1.5, 4.5, 1.5))
    s.set_goal((8.5, 4.5, 1.5))
    r = s.plan()
    assert r.reached_goal and s.report.reuse == "nothing"
    s.set_start((2.5, 3.5, 1.5))
    moved = np.array(s.plan().path)
    assert s.report.reuse == "field"
    fresh = ghpf.plan_volume(p, (2.5, 3.5, 1.5), (8.5, 4.5, 1.5), setting="dirichlet", tol=1e-12)
    np.testing.assert_array_equal(moved, fresh.path)
    s.update_box((0, 0, 3), (9, 7, 3), 0.5)
    s.update_cells(np.array([[1, 1, 1]]), np.array([0.25]))
    s.plan()
    assert s.report.reuse == "warm_start" and s.report.changed_cells == 81
    assert s.map[3, 0, 0] == 0.5 and s.map[1, 1, 1] == 0.25 and not s.map.flags.writeable
    with pytest.raises(ghpf.InvalidProblemError, match="forbidden"):
        s.set_start((5.5, 4.5, 1.5))  # in the wall
    with pytest.raises(ghpf.UsageError, match=r"\(N, 3\)"):
        s.update_cells(np.array([[1, 1]]), np.array([0.5]))
    with pytest.raises(ghpf.UsageError, match="biharmonic"):
        ghpf.VolumePlanner(p, setting="biharmonic")
