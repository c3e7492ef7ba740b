# SPDX-License-Identifier: Apache-2.0
# ghpf.plan_drift and the drift generators (section IV), checked from NumPy.
import numpy as np
import pytest

import ghpf

OPEN = np.ones((16, 24))
START, GOAL = (2.5, 8.5), (21.5, 8.5)


def test_generators():
    u = ghpf.uniform_drift(OPEN, (0.5, -0.25), resolution=2.0)
    assert u.shape == (16, 24, 2) and u.flags.writeable
    assert np.all(u[..., 0] == 0.5) and np.all(u[..., 1] == -0.25)
    m = ghpf.Map(OPEN, resolution=1.0)
    v = ghpf.vortex_drift(m, "ccw", strength=2.0)
    # Solid-body rotation about the centre (12, 8): Psi is perpendicular to the radius, counter-
    # clockwise, |Psi| = 2 m/s at r = 8 m (half the shorter side).
    ys, xs = np.mgrid[0:16, 0:24] + 0.5
    rx, ry = xs - 12.0, ys - 8.0
    np.testing.assert_allclose(v[..., 0] * rx + v[..., 1] * ry, 0.0, atol=1e-12)
    assert np.all(rx * v[..., 1] - ry * v[..., 0] >= -1e-12)
    np.testing.assert_allclose(np.hypot(v[..., 0], v[..., 1]), 2.0 / 8.0 * np.hypot(rx, ry),
                               rtol=1e-12)
    r = ghpf.random_drift(m, seed=3)
    assert np.hypot(r[..., 0], r[..., 1]).max() == pytest.approx(1.0)
    np.testing.assert_array_equal(r, ghpf.random_drift(m, seed=3))
    with pytest.raises(ghpf.UsageError, match="ccw or cw"):
        ghpf.vortex_drift(m, "sideways")


def test_no_drift_changes_nothing():
    # Psi = 0: cos Theta is the neutral 0, the utility a constant, so V is the plain GHPF's.
    r = ghpf.plan_drift(OPEN, START, GOAL, ghpf.uniform_drift(OPEN, (0.0, 0.0)), min_utility=0.2)
    assert r.report.converged
    np.testing.assert_allclose(r.aware.potential.v, r.blind.potential.v, atol=1e-6)
    np.testing.assert_allclose(r.utility, 0.2 + 0.8 * 0.5, atol=1e-12)


def test_utility_is_eq_15_of_the_returned_field():
    m = ghpf.Map(OPEN)
    drift = ghpf.vortex_drift(m, "cw", 1.0)
    r = ghpf.plan_drift(m, START, GOAL, drift, min_utility=0.3)
    assert r.report.converged and r.report.residual <= 1e-6
    assert len(r.report.history) >= 1 and r.report.history[0]["iteration"] == 0
    u = ghpf.policy(r.aware.potential)
    speed = np.hypot(u[..., 0], u[..., 1])
    u_eps = 1e-3 * speed.mean()
    psi_eps = 1e-3 * np.hypot(drift[..., 0], drift[..., 1]).max()
    cos = (u * drift).sum(axis=2) / (np.sqrt(speed**2 + u_eps**2)
                                     * np.sqrt((drift**2).sum(axis=2) + psi_eps**2))
    np.testing.assert_allclose(r.utility, 0.3 + 0.7 * 0.5 * (1 + cos), atol=1e-9)
    # Against a clockwise current the drift-aware path differs from the blind one.
    assert r.aware.path.shape[1] == 2 and r.blind.path.shape[1] == 2
    assert not np.array_equal(r.aware.path, r.blind.path)


def test_drift_shape_is_checked():
    with pytest.raises(ghpf.UsageError, match=r"\(ny, nx, 2\)"):
        ghpf.plan_drift(OPEN, START, GOAL, np.zeros((16, 24)))
    with pytest.raises(ghpf.UsageError, match="min_utility"):
        ghpf.plan_drift(OPEN, START, GOAL, np.zeros((16, 24, 2)), min_utility=0.0)
