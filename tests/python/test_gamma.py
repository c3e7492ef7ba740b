# SPDX-License-Identifier: Apache-2.0
# gamma= on solve/plan (sharper paths, sigma = P**gamma): checked against solving on P**gamma.
import math
import subprocess

import numpy as np
import pytest

import ghpf
from conftest import CLI_DATA, wall_with_gap


def graded(ny=20, nx=30, seed=3):
    """P in [0.2, 1] with a wall and a gap: gamma changes this field (it is not binary)."""
    p = 0.2 + 0.8 * np.random.default_rng(seed).random((ny, nx))
    p[2:, nx // 2] = 0.0
    return p


def test_gamma_2_is_solving_on_p_squared():
    p = graded()
    s, g = (2.5, 3.5), (27.5, 16.5)
    sharp = np.asarray(ghpf.solve(p, s, g, gamma=2.0, tol=1e-13))
    squared = np.asarray(ghpf.solve(p**2, s, g, tol=1e-13))
    plain = np.asarray(ghpf.solve(p, s, g, tol=1e-13))
    assert np.max(np.abs(sharp - squared)) <= 1e-12
    assert np.max(np.abs(sharp - plain)) > 1e-3  # the test could fail: gamma changes V


def test_plan_takes_gamma_and_default_is_eq_10():
    p = graded()
    s, g = (2.5, 3.5), (27.5, 16.5)
    sharp = ghpf.plan(p, s, g, gamma=3.0)
    cubed = ghpf.plan(p**3, s, g)
    np.testing.assert_allclose(sharp.path, cubed.path, atol=1e-9)
    assert np.array_equal(ghpf.plan(p, s, g, gamma=1.0).path, ghpf.plan(p, s, g).path)


def test_gamma_keeps_low_positive_cells_admissible():
    # 1e-3**16 = 1e-48 underflows the float multigrid; the library keeps it at 1e-30 (> 0).
    p = np.ones((8, 12))
    p[:, 6] = 1e-3
    pot = ghpf.solve(p, (1.5, 4.5), (10.5, 4.5), gamma=16.0)
    assert np.all(np.asarray(pot.state)[:, 6] == 2)


@pytest.mark.parametrize("gamma", [0.5, 17.0, math.nan])
def test_bad_gamma_is_a_usage_error(gamma):
    with pytest.raises(ghpf.UsageError, match=r"gamma must lie in \[1, 16\]"):
        ghpf.solve(wall_with_gap(), (2.5, 2.5), (37.5, 2.5), gamma=gamma)
    with pytest.raises(ghpf.UsageError, match=r"gamma must lie in \[1, 16\]"):
        ghpf.plan(wall_with_gap(), (2.5, 2.5), (37.5, 2.5), gamma=gamma)


def test_bad_gamma_message_is_the_clis(cli):
    run = subprocess.run([cli, "plan", "--map", str(CLI_DATA / "wall_gap.yaml"), "--start",
                          "-0.75,-0.35", "--goal", "0.75,-0.35", "--gamma", "0.5"],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == ghpf.UsageError.code
    line = run.stderr.strip()
    with pytest.raises(ghpf.UsageError) as caught:
        ghpf.plan(ghpf.load_map(CLI_DATA / "wall_gap.yaml"), (-0.75, -0.35), (0.75, -0.35),
                  gamma=0.5)
    # The CLI names its flag, Python the keyword (docs/python.md): the rest is the same.
    assert line == "ghpf: error: --gamma: " + str(caught.value)
