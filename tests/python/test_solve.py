# SPDX-License-Identifier: Apache-2.0
# ghpf.solve and ghpf.policy against answers computed here, independently of the C++ code.
import numpy as np
import pytest

import ghpf
from conftest import wall_with_gap


def harmonic_faces(p):
    """Face conductances of the GHPF operator: harmonic mean of the two cells, 0 if either is 0."""
    def hm(a, b):
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where((a > 0) & (b > 0), 2 * a * b / (a + b), 0.0)
    return hm(p[:, :-1], p[:, 1:]), hm(p[:-1, :], p[1:, :])


def discrete_residual(p, v):
    """sum over faces g (V_n - V_c) at every cell: 0 at the unknowns of eq. (10)."""
    east, north = harmonic_faces(p)
    r = np.zeros_like(v)
    flux_e = east * (v[:, 1:] - v[:, :-1])
    flux_n = north * (v[1:, :] - v[:-1, :])
    r[:, :-1] += flux_e
    r[:, 1:] -= flux_e
    r[:-1, :] += flux_n
    r[1:, :] -= flux_n
    return r


@pytest.mark.parametrize("solve, shape, start, goal, start_cell", [
    # A 1 x 11 corridor on a map: V falls by 1/10 per cell from start to goal.
    (ghpf.solve, (1, 11), (0.5, 0.5), (10.5, 0.5), ("start_cell", (0, 0))),
    # A 1 x 1 x 9 column in a volume: V falls by 1/8 per voxel from the bottom to the top.
    (ghpf.solve_volume, (9, 1, 1), (0.5, 0.5, 0.5), (0.5, 0.5, 8.5), ("start_voxel", (0, 0, 0))),
], ids=["map", "volume"])
def test_uniform_corridor_is_linear(solve, shape, start, goal, start_cell):
    pot = solve(np.ones(shape), start, goal, tol=1e-13)
    assert pot.v.shape == shape and getattr(pot, start_cell[0]) == start_cell[1]
    n = max(shape)
    np.testing.assert_allclose(pot.v.reshape(n), np.linspace(1.0, 0.0, n), atol=1e-10)


def test_corridor_series_conductance():
    # Two halves of a corridor with P = 1 and P = 0.25: the current through every face is the
    # same, so V drops 4 times faster where P is 4 times smaller (harmonic mean at the joint).
    p = np.ones((1, 9))
    p[0, 5:] = 0.25
    pot = ghpf.solve(p, (0.5, 0.5), (8.5, 0.5), tol=1e-13)
    east, _ = harmonic_faces(p)
    current = east[0] * -np.diff(pot.v[0])
    np.testing.assert_allclose(current, current[0], rtol=1e-9)
    assert current[0] > 0


def test_residual_and_maximum_principle():
    rng = np.random.default_rng(7)
    p = rng.uniform(0.05, 1.0, size=(30, 45))
    p[rng.uniform(size=p.shape) < 0.15] = 0.0
    p[3, 3] = p[26, 40] = 1.0
    pot = ghpf.solve(p, (3.5, 3.5), (40.5, 26.5), tol=1e-12)
    active = pot.state == 2
    assert active.sum() == pot.unknowns > 0
    r = discrete_residual(p, pot.v)
    assert np.abs(r[active]).max() < 1e-9
    # Maximum principle: V of the unknowns lies strictly between the goal's 0 and the start's 1.
    assert pot.v[active].min() > 0.0 and pot.v[active].max() < 1.0
    assert pot.v[3, 3] == 1.0 and pot.v[26, 40] == 0.0
    # P = 0 cells are forbidden and carry V = 1 (no descent leads into them).
    assert np.all(pot.state[p == 0] == 0)
    assert np.all(pot.v[pot.state < 2] == 1.0)


def test_mg_and_cg_agree():
    p = wall_with_gap()
    a = ghpf.solve(p, (3.5, 3.5), (36.5, 3.5), solver="mg", tol=1e-12)
    b = ghpf.solve(p, (3.5, 3.5), (36.5, 3.5), solver="cg", tol=1e-12)
    assert a.report.solver == "mg" and b.report.solver == "cg"
    assert a.report.converged and b.report.relative_residual <= 1e-12
    np.testing.assert_allclose(a.v, b.v, atol=1e-9)


def test_floor_gives_a_field_inside_walls():
    p = wall_with_gap()
    plain = ghpf.solve(p, (3.5, 3.5), (36.5, 3.5))
    floored = ghpf.solve(p, (3.5, 3.5), (36.5, 3.5), floor=0.01)
    assert plain.forbidden_cells == 24 - 4 and floored.forbidden_cells == 0
    wall = p == 0
    assert np.all(floored.v[wall] < 1.0) and np.all(plain.v[wall] == 1.0)


def test_world_placement():
    # The same problem placed at another origin and resolution gives the same V.
    p = wall_with_gap()
    a = ghpf.solve(p, (3.5, 3.5), (36.5, 3.5))
    b = ghpf.solve(p, (10.0 + 3.5 * 0.2, -5.0 + 3.5 * 0.2), (10.0 + 36.5 * 0.2, -5.0 + 0.7),
                   resolution=0.2, origin=(10.0, -5.0))
    assert b.resolution == 0.2 and b.origin == (10.0, -5.0)
    assert b.start_cell == (3, 3) and b.goal_cell == (36, 3)
    np.testing.assert_allclose(a.v, b.v, atol=1e-12)


def test_policy_at_cell_centres_is_minus_central_difference():
    p = np.ones((20, 30))
    h = 0.5
    pot = ghpf.solve(p, (1.0, 1.0), (14.0, 9.0), resolution=h, tol=1e-12)
    u = ghpf.policy(pot)
    assert u.shape == (20, 30, 2)
    v = pot.v
    # Away from the edges and the two fixed cells: u = -(V_east - V_west) / (2 h), etc.
    ux = -(v[5:15, 7:23] - v[5:15, 5:21]) / (2 * h)
    uy = -(v[6:16, 6:22] - v[4:14, 6:22]) / (2 * h)
    np.testing.assert_allclose(u[5:15, 6:22, 0], ux, atol=1e-12)
    np.testing.assert_allclose(u[5:15, 6:22, 1], uy, atol=1e-12)


def test_policy_at_points_matches_cell_centres_and_is_zero_in_walls():
    p = wall_with_gap()
    pot = ghpf.solve(p, (3.5, 3.5), (36.5, 3.5))
    u = ghpf.policy(pot)
    cells = [(5, 5), (12, 20), (30, 10), (25, 2)]
    points = np.array([[i + 0.5, j + 0.5] for i, j in cells])
    at = ghpf.policy(pot, points)
    np.testing.assert_allclose(at, [u[j, i] for i, j in cells], atol=1e-12)
    assert np.all(ghpf.policy(pot, [[20.5, 5.5]]) == 0.0)  # inside the wall
    assert np.all(u[p == 0] == 0.0)


def test_progress_sees_every_iteration():
    seen = []
    pot = ghpf.solve(wall_with_gap(), (3.5, 3.5), (36.5, 3.5), solver="cg",
                     progress=lambda it, r: seen.append((it, r)))
    assert len(seen) == pot.report.iterations
    assert seen[-1][1] == pytest.approx(pot.report.relative_residual)
