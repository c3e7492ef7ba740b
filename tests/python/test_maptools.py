# SPDX-License-Identifier: Apache-2.0
# The map tools on arrays, against answers computed here: the cell-integrated Gaussian, the
# nav2 tables, a plane's slope, risk levels counted with NumPy, and `ghpf map noise`.
import math
import subprocess

import numpy as np
import pytest

import ghpf


def cell_gaussian(sigma_cells):
    """1D weights of a Gaussian integrated over each cell, truncated at 5 sigma, renormalised."""
    r = math.ceil(5 * sigma_cells)
    phi = lambda x: 0.5 * (1.0 + math.erf(x / (sigma_cells * math.sqrt(2.0))))
    w = np.array([phi(k + 0.5) - phi(k - 0.5) for k in range(-r, r + 1)])
    return w / w.sum()


def test_blur_of_a_delta_is_the_gaussian():
    n, h, sigma = 41, 0.5, 1.3  # sigma = 2.6 cells; the kernel (13 cells) stays inside
    delta = np.zeros((n, n))
    delta[20, 20] = 1.0
    b = ghpf.blur(delta, sigma, resolution=h)
    w = cell_gaussian(sigma / h)
    r = len(w) // 2
    expected = np.zeros((n, n))
    expected[20 - r : 21 + r, 20 - r : 21 + r] = np.outer(w, w)
    np.testing.assert_allclose(b, expected, atol=1e-15)
    assert b.sum() == pytest.approx(1.0, rel=1e-13)
    # Far from the cell box the weights are the continuous density times the cell area.
    density = math.exp(-0.5 * (2.0 / sigma) ** 2) / (2 * math.pi * sigma**2) * h * h
    assert b[20, 24] == pytest.approx(density, rel=0.02)  # 4 cells = 2 m east
    assert delta[20, 20] == 1.0  # the input is not touched


def test_blur_edges_times_and_unknown_cells():
    rng = np.random.default_rng(1)
    p = rng.uniform(0, 1, (12, 17))
    once = ghpf.blur(p, 3.0)
    assert once.sum() == pytest.approx(p.sum(), rel=1e-12)  # the mirrored edge keeps the mass
    np.testing.assert_allclose(ghpf.blur(np.full((6, 9), 0.3), 2.0), 0.3, rtol=1e-14)
    twice = ghpf.blur(p, 3.0, times=2)
    np.testing.assert_allclose(twice, ghpf.blur(once, 3.0), rtol=1e-14)
    # An unknown cell takes the value of its known surroundings; known cells are not pulled.
    q = np.full((9, 9), 0.7)
    q[4, 4] = np.nan
    np.testing.assert_allclose(ghpf.blur(q, 1.0), 0.7, rtol=1e-14)
    with pytest.raises(ghpf.UsageError, match="sigma"):
        ghpf.blur(p, 0.0)
    with pytest.raises(ghpf.UsageError, match="times"):
        ghpf.blur(p, 1.0, times=0)


def test_occupancy_and_costmap_tables():
    occ = np.array([[0, 25, 100, -1]], dtype=np.int8)
    np.testing.assert_array_equal(ghpf.occupancy_to_p(occ), [[1.0, 0.75, 0.0, np.nan]])
    with pytest.raises(ghpf.InvalidMapError):
        ghpf.occupancy_to_p([[0, 101]])
    cost = np.array([[0, 100, 252, 253, 254, 255]], dtype=np.uint8)
    expected = [[1.0, 1 - 100 / 253, 1 / 253, 0.0, 0.0, np.nan]]
    np.testing.assert_allclose(ghpf.costmap_to_p(cost), expected, rtol=1e-14)
    with pytest.raises(ghpf.InvalidMapError):
        ghpf.costmap_to_p([[0.5]])
    filled = ghpf.fill_unknown(ghpf.occupancy_to_p(occ), 0.2)
    np.testing.assert_array_equal(filled, [[1.0, 0.75, 0.0, 0.2]])
    with pytest.raises(ghpf.UsageError):
        ghpf.fill_unknown(occ, 1.5)
    with pytest.raises(ghpf.FormatError, match="occupancy"):
        ghpf.occupancy_to_p(np.zeros(5))


def test_combine_quantise():
    rng = np.random.default_rng(2)
    a, b, c = (rng.uniform(0, 1, (5, 7)) for _ in range(3))
    b[1, 1] = np.nan
    np.testing.assert_allclose(ghpf.combine([a, b, c]), a * b * c, rtol=1e-15)
    assert np.isnan(ghpf.combine([a, b])[1, 1])
    with pytest.raises(ghpf.UsageError, match="layer 1"):
        ghpf.combine([a, np.ones((5, 6))])
    with pytest.raises(ghpf.UsageError):
        ghpf.combine([])
    q = ghpf.quantise(b, 0.4)
    known = ~np.isnan(b)
    np.testing.assert_array_equal(q[known], (b[known] >= 0.4).astype(float))
    assert np.isnan(q[1, 1])
    with pytest.raises(ghpf.UsageError):
        ghpf.quantise(a, 0.0)


def test_white_noise_is_the_clis(tmp_path, cli):
    a = ghpf.white_noise((30, 40), 7, 0.1, 0.9)
    assert a.shape == (30, 40) and a.min() > 0.1 and a.max() < 0.9
    np.testing.assert_array_equal(a, ghpf.white_noise((30, 40), 7, 0.1, 0.9))
    assert not np.array_equal(a, ghpf.white_noise((30, 40), 8, 0.1, 0.9))
    out = tmp_path / "noise.npy"
    subprocess.run([cli, "map", "noise", "--size", "40,30", "--seed", "7", "--low", "0.1",
                    "--high", "0.9", "--out", str(out)], check=True, capture_output=True,
                   timeout=60)
    np.testing.assert_array_equal(a, np.load(out))


def test_white_noise_moments():
    a = ghpf.white_noise((100, 100), 3)
    se = math.sqrt(1 / 12 / a.size)
    assert abs(a.mean() - 0.5) < 4 * se
    assert abs(a.var() - 1 / 12) < 4 * math.sqrt(1 / 180 / a.size)
    with pytest.raises(ghpf.UsageError):
        ghpf.white_noise((0, 3), 1)
    with pytest.raises(ghpf.UsageError):
        ghpf.white_noise((3, 3), 1, 0.6, 0.5)


def test_terrain_of_a_plane():
    # z = 0.1 x + 0.2 y on 2 m x 1 m cells: slope sqrt(0.05) everywhere, P = exp(-(s/s0)^2).
    dx, dy = 2.0, 1.0
    x = (np.arange(20) + 0.5) * dx
    y = (np.arange(30) + 0.5) * dy
    z = 0.1 * x[None, :] + 0.2 * y[:, None]
    s = math.sqrt(0.05)
    p = ghpf.terrain_to_p(z, dx=dx, dy=dy, resolution=2.0)
    assert p.shape == (15, 20)  # 30 m / 2 m by 40 m / 2 m
    np.testing.assert_allclose(p, math.exp(-((s / 0.25) ** 2)), rtol=1e-12)
    np.testing.assert_array_equal(ghpf.terrain_to_p(z, dx=dx, dy=dy, s_max=0.2), 0.0)
    steps = ghpf.terrain_to_p(z, dx=dx, dy=dy, levels=10)
    np.testing.assert_allclose(steps, round(10 * math.exp(-((s / 0.25) ** 2))) / 10, rtol=1e-12)
    assert ghpf.terrain_to_p(z, dx=dx, dy=dy).shape == (15, 20)  # resolution = dx
    with pytest.raises(ghpf.UsageError):
        ghpf.terrain_to_p(z, dx=-1.0)


def test_risk_levels_against_numpy():
    rng = np.random.default_rng(4)
    p = rng.uniform(0.05, 1, (20, 30))
    p[3, 3] = 0.0
    r = ghpf.risk_levels(p, [0.5, 0.85])
    risk = np.where(p > 0, 1 / np.where(p > 0, p, 1), np.inf)
    top = risk[p > 0].max()
    assert r.max_risk == pytest.approx(top, rel=1e-15)
    np.testing.assert_allclose(r.thresholds, [0.5 * top, 0.85 * top], rtol=1e-15)
    level = (risk[..., None] >= np.array(r.thresholds)).sum(axis=-1)
    np.testing.assert_array_equal(r.level, level)
    shares = [float(np.mean(risk[p > 0] >= t)) for t in r.thresholds]
    np.testing.assert_allclose(r.area_share, shares, rtol=1e-12)
    shade = r.shade()
    np.testing.assert_array_equal(shade[level == 0], 1.0)
    np.testing.assert_array_equal(shade[level == 2], 0.0)
    # Along row 10 from x = 0 to 30: each cell holds 1 m of the 30 m path.
    share = r.path_share([[0.0, 10.5], [30.0, 10.5]])
    row = level[10]
    np.testing.assert_allclose(share, [np.mean(row >= 1), np.mean(row >= 2)], atol=1e-12)
    c = ghpf.risk_levels(p, [0.9], measure="complement")
    top_c = (1 - p[p > 0]).max()
    np.testing.assert_array_equal(c.level, (np.where(p > 0, 1 - p, np.inf) >= 0.9 * top_c))
    with pytest.raises(ghpf.UsageError, match="measure"):
        ghpf.risk_levels(p, measure="log")
    with pytest.raises(ghpf.UsageError):
        ghpf.risk_levels(p, [1.5])
