# SPDX-License-Identifier: Apache-2.0
# ghpf.solve / ghpf.plan with setting=: the start-free HPF settings of Fig. 7, checked by their
# defining properties and against `ghpf plan --setting ... --potential V.npy`.
import os
import subprocess

import numpy as np
import pytest

import ghpf

GOAL = (18.5, 3.5)


def room():
    """20 x 14 cells of 1 m, a wall with a gap; P graded so the field is not trivial."""
    p = np.full((14, 20), 0.8)
    p[2:12, 9] = 0.0
    p[:, 0:3] = 0.5
    return p


def interior_extrema(v, state):
    """Interior active cells (off the map edge, whose 4 neighbours are all active or the goal,
    so no boundary data enters their row) whose V lies outside the range of their neighbours':
    V there is a weighted mean of the neighbours (eq. 10), so there must be none. Returns that
    count and how many cells were checked."""
    bad = checked = 0
    ny, nx = v.shape
    for j in range(1, ny - 1):
        for i in range(1, nx - 1):
            around = ((j, i - 1), (j, i + 1), (j - 1, i), (j + 1, i))
            if state[j, i] != 2 or any(state[jj, ii] not in (2, 4) for jj, ii in around):
                continue
            checked += 1
            nb = [v[jj, ii] for jj, ii in around]
            if v[j, i] > max(nb) + 1e-12 or v[j, i] < min(nb) - 1e-12:
                bad += 1
    return bad, checked


@pytest.mark.parametrize("setting", ["neumann-inflow", "dirichlet"])
def test_start_free_second_order_settings_hold_the_maximum_principle(setting):
    pot = ghpf.solve(room(), None, GOAL, setting=setting)
    assert pot.setting == setting
    assert pot.start_cell == (-1, -1)
    v = np.asarray(pot)
    assert v[3, 18] == 0.0  # the goal cell (row j = 3, column i = 18)
    assert v.min() >= 0.0 and v.max() <= 1.0 + 1e-12
    bad, checked = interior_extrema(v, np.asarray(pot.state))
    assert checked > 100
    assert bad == 0


def test_dirichlet_field_equals_the_cli(tmp_path):
    p = room()
    np.save(tmp_path / "p.npy", p)
    exe = os.environ.get("GHPF_CLI")
    if not exe:
        pytest.skip("GHPF_CLI not set (no ghpf CLI target)")
    subprocess.run([exe, "plan", "--map", str(tmp_path / "p.npy"), "--goal", "18.5,3.5",
                    "--setting", "dirichlet", "--potential", str(tmp_path / "v.npy")],
                   check=True, capture_output=True)
    v_cli = np.load(tmp_path / "v.npy")
    v_py = np.asarray(ghpf.solve(p, None, GOAL, setting="dirichlet"))
    assert np.allclose(v_py, v_cli, rtol=0, atol=1e-9)


@pytest.mark.parametrize("setting", ["neumann-inflow", "dirichlet", "biharmonic"])
def test_plans_in_start_free_settings_reach_the_goal(setting):
    r = ghpf.plan(room(), (1.5, 12.5), GOAL, setting=setting)
    assert r.potential.setting == setting
    end = r.path[-1]
    assert np.hypot(end[0] - GOAL[0], end[1] - GOAL[1]) < 1e-9
    assert r.metrics.min_fitness > 0.0  # never enters P = 0


def test_neumann_needs_a_start_and_unknown_settings_are_refused():
    with pytest.raises(ghpf.UsageError, match="needs a start"):
        ghpf.solve(room(), None, GOAL)
    with pytest.raises(ghpf.UsageError, match="setting: unknown 'harmonic'"):
        ghpf.solve(room(), (1.5, 1.5), GOAL, setting="harmonic")
    with pytest.raises(ghpf.UsageError):
        ghpf.solve(room(), None, GOAL, setting="biharmonic", solver="cg")


def test_one_start_free_solve_serves_many_starts():
    # As `ghpf plan --starts`: one solve, one trace per start, each reaching the goal.
    pot = ghpf.solve(room(), None, GOAL, setting="dirichlet")
    for start in [(1.5, 12.5), (5.5, 1.5), (12.5, 10.5), (15.5, 0.5)]:
        t = ghpf.trace(pot, start, GOAL)
        assert t.reached_goal
        end = np.asarray(t.path)[-1]
        assert np.hypot(end[0] - GOAL[0], end[1] - GOAL[1]) < 1e-9
