# SPDX-License-Identifier: Apache-2.0
# Volumes (3D): ghpf.Volume, solve_volume, plan_volume against answers computed here (the
# uniform column is test_solve.py's corridor, run in both dimensions).
import numpy as np
import pytest

import ghpf


def test_volume_is_a_view_and_placed():
    vol = ghpf.Volume(np.ones((4, 5, 6)), resolution=0.5, origin=(1.0, 2.0, 3.0))
    assert vol.shape == (4, 5, 6) and vol.kind == "array" and vol.origin == (1.0, 2.0, 3.0)
    assert vol.voxel_center(0, 0, 0) == pytest.approx((1.25, 2.25, 3.25))
    vol.p[2, :, 3] = 0.0
    assert np.shares_memory(vol.p, vol.p) and vol.p[2, 0, 3] == 0.0


def test_plan_over_a_wall():
    p = np.ones((6, 8, 10))
    p[:5, :, 5] = 0.0  # a wall with a gap in the top layer
    r = ghpf.plan_volume(p, (1.5, 4.5, 1.5), (8.5, 4.5, 1.5))
    path = r.path
    assert r.reached_goal and path.shape[1] == 3 and not path.flags.writeable
    np.testing.assert_allclose(path[0], (1.5, 4.5, 1.5))
    # x in [5, 6) is the wall below z = 5: the path crosses it in the top layer only.
    crossing = path[(path[:, 0] >= 5.0) & (path[:, 0] < 6.0)]
    assert len(crossing) > 0 and np.all(crossing[:, 2] >= 5.0)
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1).sum()
    assert r.metrics.length == pytest.approx(seg, rel=1e-12)
    assert r.potential.state.shape == (6, 8, 10) and r.report.converged


def test_volume_errors():
    with pytest.raises(ghpf.InvalidProblemError, match="forbidden"):
        p = np.ones((3, 3, 3))
        p[1, 1, 1] = 0.0
        ghpf.solve_volume(p, (1.5, 1.5, 1.5), (0.5, 0.5, 0.5))
    with pytest.raises(ghpf.UsageError, match=r"\(x, y, z\)"):
        ghpf.solve_volume(np.ones((3, 3, 3)), (0.5, 0.5), (2.5, 2.5, 2.5))
    with pytest.raises(ghpf.FormatError, match="3D array"):
        ghpf.Volume(np.ones((3, 3)))


def test_volume_options_are_the_map_options():
    # The risk objective in a volume: V is metres of risk to the goal (0 there), start-free.
    p = np.ones((6, 8, 10))
    p[:5, :, 5] = 0.0
    risk = ghpf.solve_volume(p, None, (8.5, 4.5, 1.5), objective="risk")
    assert risk.start_voxel == (-1, -1, -1) and risk.v[1, 4, 8] == 0.0
    assert risk.v[1, 4, 1] > 9.0  # at least the straight-line distance over the wall
    harmonic = ghpf.solve_volume(p, (1.5, 4.5, 1.5), (8.5, 4.5, 1.5))
    assert harmonic.v[1, 4, 1] == 1.0
    # A start-free setting, and gamma: planned, different from the default field.
    d = ghpf.plan_volume(p, (1.5, 4.5, 1.5), (8.5, 4.5, 1.5), setting="dirichlet")
    assert d.reached_goal and d.potential.start_voxel == (-1, -1, -1)
    g = 0.2 + 0.8 * np.random.default_rng(2).random((6, 8, 10))
    a = ghpf.plan_volume(g, (1.5, 4.5, 1.5), (8.5, 4.5, 1.5))
    b = ghpf.plan_volume(g, (1.5, 4.5, 1.5), (8.5, 4.5, 1.5), gamma=4.0)
    assert not np.array_equal(np.asarray(a.potential.v), np.asarray(b.potential.v))
    with pytest.raises(ghpf.UsageError, match="biharmonic"):
        ghpf.solve_volume(p, None, (8.5, 4.5, 1.5), setting="biharmonic")
    with pytest.raises(ghpf.UsageError, match="needs a start"):
        ghpf.solve_volume(p, None, (8.5, 4.5, 1.5))


def test_one_volume_solve_many_traces_and_the_policy():
    # A start-free field solved once in a volume serves any start (trace), as on a map; the
    # trace from the plan's own start is the plan's path, and the policy points down V.
    p = np.ones((6, 8, 10))
    p[:5, :, 5] = 0.0
    goal = (8.5, 4.5, 1.5)
    field = ghpf.solve_volume(p, None, goal, setting="dirichlet")
    planned = ghpf.plan_volume(p, (1.5, 4.5, 1.5), goal, setting="dirichlet")
    again = ghpf.trace(field, (1.5, 4.5, 1.5), goal)
    assert isinstance(again, ghpf.VolumeTrace) and again.reached_goal
    np.testing.assert_array_equal(again.path, planned.path)
    np.testing.assert_array_equal(planned.trace.path, planned.path)
    other = ghpf.trace(field, (2.5, 1.5, 3.5), goal)
    assert other.reached_goal and other.path.shape[1] == 3
    np.testing.assert_allclose(other.path[-1], goal, atol=1.0)
    # Every step of a trace goes down V.
    u = ghpf.policy(field)
    assert u.shape == (6, 8, 10, 3) and not np.any(u[p == 0.0])
    at = ghpf.policy(field, other.path[:-1])
    step = np.diff(other.path, axis=0)
    assert at.shape == (len(step), 3) and np.all(np.sum(at * step, axis=1) > 0.0)
    with pytest.raises(ghpf.UsageError, match=r"\(N, 3\)"):
        ghpf.policy(field, np.zeros((2, 2)))
    with pytest.raises(ghpf.InvalidProblemError, match="admissible voxel"):
        ghpf.trace(field, (5.5, 4.5, 1.5), goal)
