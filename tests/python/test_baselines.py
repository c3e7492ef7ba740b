# SPDX-License-Identifier: Apache-2.0
# The baselines: A* against MovingAI's published optima, D* Lite's repairs against A* afresh,
# fast marching against the analytic distance, errors as ghpf.plan's.
import math

import numpy as np
import pytest

import ghpf
from conftest import CLI_DATA, SHARED_DATA, wall_with_gap

ROOMS_MAP = SHARED_DATA / "movingai" / "maps" / "rooms" / "8room_000.map"
ROOMS_SCEN = SHARED_DATA / "movingai" / "scenarios" / "rooms" / "8room_000.map.scen"


def assert_grid_path_is_valid(p, r, start_cell, goal_cell):
    cells = r.cells
    assert tuple(cells[0]) == start_cell and tuple(cells[-1]) == goal_cell
    steps = np.abs(np.diff(cells, axis=0))
    assert steps.max() == 1 and np.all(steps.sum(axis=1) >= 1)  # 8-neighbours, no repeats
    assert np.all(p[cells[:, 1], cells[:, 0]] > 0)
    # No corner cutting: both side cells of a diagonal step are free.
    for a, b in zip(cells[:-1], cells[1:]):
        if abs(b[0] - a[0]) + abs(b[1] - a[1]) == 2:
            assert p[a[1], b[0]] > 0 and p[b[1], a[0]] > 0


@pytest.mark.skipif(not ROOMS_MAP.exists(), reason="no shared MovingAI data")
def test_astar_cost_is_the_movingai_optimum():
    world = ghpf.load_map(ROOMS_MAP)
    scen = ghpf.read_scenarios(ROOMS_SCEN)
    for e in [scen[0], scen[len(scen) // 2], scen[-1]]:
        s, t = e.start_cell, e.goal_cell
        r = ghpf.astar(world, world.cell_center(*s), world.cell_center(*t))
        assert r.planner == "astar"
        # The .scen lengths are printed to 5-8 digits.
        assert r.cost == pytest.approx(e.optimal_length * world.resolution, abs=1e-3)
        assert_grid_path_is_valid(world.p, r, s, t)
        # P = 1 on free cells: the evaluated risk and length of the path are its cost.
        assert r.metrics.length == pytest.approx(r.cost, rel=1e-12)
        assert r.metrics.risk == pytest.approx(r.cost, rel=1e-12)
        np.testing.assert_allclose(r.path[0], world.cell_center(*s))
        np.testing.assert_allclose(r.path[-1], world.cell_center(*t))


def test_astar_cost_is_the_risk_of_its_cells():
    # Edge cost = length x mean 1/P of its two cells: recomputed here from the cells alone.
    rng = np.random.default_rng(5)
    p = rng.uniform(0.2, 1.0, (15, 20))
    r = ghpf.astar(p, (0.5, 0.5), (19.5, 14.5), resolution=1.0)
    c = r.cells
    lengths = np.hypot(*np.diff(c, axis=0).T)
    inv = 1.0 / p[c[:, 1], c[:, 0]]
    assert r.cost == pytest.approx(float(np.sum(lengths * 0.5 * (inv[:-1] + inv[1:]))), rel=1e-12)
    assert r.metrics.risk == pytest.approx(r.cost, rel=1e-12)
    # Placement: the same map at 0.5 m and origin (3, -2) scales the cost and moves the path.
    r2 = ghpf.astar(p, (3.25, -1.75), (12.75, 5.25), resolution=0.5, origin=(3.0, -2.0))
    assert r2.cost == pytest.approx(0.5 * r.cost, rel=1e-12)
    np.testing.assert_allclose(r2.path, 0.5 * r.path + (3.0, -2.0), atol=1e-12)


def test_dstar_lite_repairs_to_what_astar_finds_afresh():
    world = ghpf.load_map(CLI_DATA / "wall_gap.map")
    p = world.p.copy()
    start, goal = world.cell_center(2, 2), world.cell_center(17, 2)
    d = ghpf.DStarLite(world, start, goal)
    first = d.plan()
    assert first.planner == "dstar_lite"
    assert first.cost == pytest.approx(ghpf.astar(world, start, goal).cost, rel=1e-12)
    # Close the gap's lower cell: the path must squeeze through the upper one.
    gap = [c for c in map(tuple, first.cells) if c[0] == 10]
    assert gap
    d.update_cells(np.array(gap), 0.0)
    for i, j in gap:
        p[j, i] = 0.0
    np.testing.assert_array_equal(d.p, p)
    repaired = d.plan()
    fresh = ghpf.astar(p, start, goal, resolution=world.resolution, origin=world.origin)
    assert repaired.cost == pytest.approx(fresh.cost, rel=1e-12)
    assert repaired.cost > first.cost
    assert_grid_path_is_valid(p, repaired, (2, 2), (17, 2))
    # Graded cells: fitness per cell.
    d.update_cells([[5, 5], [6, 5]], [0.5, 0.25])
    p[5, 5], p[5, 6] = 0.5, 0.25
    again = d.plan()
    fresh = ghpf.astar(p, start, goal, resolution=world.resolution, origin=world.origin)
    assert again.cost == pytest.approx(fresh.cost, rel=1e-12)
    # The robot moves along the path: the repaired plan from there is A*'s from there.
    here = tuple(repaired.cells[len(repaired.cells) // 2])
    d.move_start(world.cell_center(*here))
    moved = d.plan()
    fresh = ghpf.astar(p, world.cell_center(*here), goal, resolution=world.resolution,
                       origin=world.origin)
    assert d.start_cell == here and tuple(moved.cells[0]) == here
    assert moved.cost == pytest.approx(fresh.cost, rel=1e-12)
    assert moved.expanded < first.expanded


def fmm_error(order, n, h, fitness=0.5, exact_radius=2.0):
    """Largest |T - exact| (metres) on an n x n map of side n h around a central goal."""
    p = np.full((n, n), fitness)
    goal = ((n // 2 + 0.5) * h, (n // 2 + 0.5) * h)
    times = ghpf.fast_marching(p, goal, order=order, exact_radius=exact_radius, resolution=h)
    x = (np.arange(n) + 0.5) * h
    exact = np.hypot(x[None, :] - goal[0], x[:, None] - goal[1]) / fitness
    assert times.t.shape == (n, n) and times.known.all() and times.accepted == n * n
    return float(np.max(np.abs(times.t - exact))), times, p


def test_fast_marching_converges_to_the_distance():
    # T = |x - goal| / P on a uniform map (|grad T| = 1/P). With the 2 m disc around the point
    # source fixed, halving the cell halves the first-order error and quarters the second's.
    e1 = [fmm_error(1, 41, 0.5)[0], fmm_error(1, 81, 0.25)[0]]
    e2 = [fmm_error(2, 41, 0.5)[0], fmm_error(2, 81, 0.25)[0]]
    assert 1.6 < e1[0] / e1[1] < 2.5
    assert e2[0] / e2[1] > 3.5
    assert e2[1] < 0.2 * e1[1]  # second order well below first on the fine grid
    _, times, p = fmm_error(2, 41, 0.5, exact_radius=0.0)
    # The geodesic from a corner is nearly straight and its risk is length / P (eq. 5).
    path = times.geodesic((0.25, 0.25))
    straight = math.hypot(10.25 - 0.25, 10.25 - 0.25)
    np.testing.assert_allclose(path[0], (0.25, 0.25))
    np.testing.assert_allclose(path[-1], times.goal)
    m = ghpf.evaluate_path(p, path, resolution=0.5)
    assert straight <= m.length < 1.01 * straight
    assert m.risk == pytest.approx(m.length / 0.5, rel=1e-12)


def test_fast_marching_path_goes_round_the_wall():
    p = wall_with_gap()
    r = ghpf.fast_marching_path(p, (3.5, 3.5), (36.5, 3.5), order=2)
    assert r.planner == "fmm2" and r.cells.shape == (0, 2)
    crossing = r.path[(r.path[:, 0] >= 20.0) & (r.path[:, 0] <= 21.0)]
    assert len(crossing) > 0 and np.all(crossing[:, 1] >= 18.0)
    assert r.metrics.min_fitness > 0
    # Via the gap: at least the two straight legs to its nearest corner and on to the goal.
    lower = math.hypot(20.0 - 3.5, 18.0 - 3.5) + math.hypot(36.5 - 21.0, 18.0 - 3.5)
    assert lower <= r.metrics.length < 1.05 * lower
    # The 8-connected cell path is longer than the continuous geodesic (docs/benchmarks.md).
    a = ghpf.astar(p, (3.5, 3.5), (36.5, 3.5))
    assert r.metrics.risk < a.metrics.risk
    assert ghpf.fast_marching_path(p, (3.5, 3.5), (36.5, 3.5), order=1).planner == "fmm1"


def test_stop_at_leaves_farther_cells_unknown():
    p = np.ones((20, 20))
    t = ghpf.fast_marching(p, (0.5, 0.5), stop_at=(5, 0))
    assert t.known[0, 5] and not t.known[19, 19] and np.isinf(t.t[19, 19])
    assert t.accepted < 400


def test_errors_are_the_planners():
    world = ghpf.load_map(CLI_DATA / "two_rooms.map")
    s, g = world.cell_center(1, 1), world.cell_center(18, 1)
    for run in [lambda: ghpf.astar(world, s, g), lambda: ghpf.DStarLite(world, s, g).plan(),
                lambda: ghpf.fast_marching_path(world, s, g)]:
        with pytest.raises(ghpf.NoPathError, match="no path"):
            run()
    with pytest.raises(ghpf.NoPathError):
        ghpf.fast_marching(world, g).geodesic(s)
    # Bad endpoints: the same words as ghpf.solve.
    p = wall_with_gap()
    with pytest.raises(ghpf.InvalidProblemError) as solve_error:
        ghpf.solve(p, (20.5, 3.5), (36.5, 3.5))
    with pytest.raises(ghpf.InvalidProblemError) as astar_error:
        ghpf.astar(p, (20.5, 3.5), (36.5, 3.5))
    assert str(astar_error.value) == str(solve_error.value)
    with pytest.raises(ghpf.InvalidProblemError, match="start"):
        ghpf.astar(p, (-1.0, 3.5), (36.5, 3.5))
    with pytest.raises(ghpf.UsageError, match="order"):
        ghpf.fast_marching_path(p, (3.5, 3.5), (36.5, 3.5), order=3)
    with pytest.raises(ghpf.InvalidMapError):
        ghpf.astar(np.full((4, 4), 2.0), (0.5, 0.5), (3.5, 3.5))
    d = ghpf.DStarLite(p, (3.5, 3.5), (36.5, 3.5))
    with pytest.raises(ghpf.UsageError, match="integer"):
        d.update_cells([[1.5, 2.0]], 0.0)
    with pytest.raises(ghpf.InvalidMapError):
        d.update_cells([[1, 2]], 1.5)
    with pytest.raises(ghpf.InvalidProblemError):
        d.update_cells([[40, 2]], 0.0)
