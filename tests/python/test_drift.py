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


# ---- in a volume: a 3D P takes a (nz, ny, nx, 3) drift and (x, y, z) points ----------------------

VOLUME = np.ones((6, 10, 20))  # nz, ny, nx
START3, GOAL3 = (1.5, 5.0, 1.5), (18.5, 5.0, 1.5)


def test_volume_generators():
    u = ghpf.uniform_drift(VOLUME, (0.5, -0.25, 1.0), resolution=2.0)
    assert u.shape == (6, 10, 20, 3) and u.flags.writeable
    assert np.all(u[..., 0] == 0.5) and np.all(u[..., 1] == -0.25) and np.all(u[..., 2] == 1.0)
    # About the vertical axis through the centre (10, 5): every layer is the map's vortex.
    v = ghpf.vortex_drift(ghpf.Volume(VOLUME), "cw", strength=2.0)
    np.testing.assert_array_equal(v[..., :2], np.broadcast_to(
        ghpf.vortex_drift(VOLUME[0], "cw", strength=2.0), (6, 10, 20, 2)))
    assert np.all(v[..., 2] == 0.0)
    r = ghpf.random_drift(VOLUME, seed=3, correlation=2.0)
    assert r.shape == (6, 10, 20, 3)
    assert np.sqrt((r ** 2).sum(axis=3)).max() == pytest.approx(1.0)
    assert np.abs(r[..., 2]).max() > 0.1  # a smoothed vertical component too
    with pytest.raises(ghpf.UsageError, match=r"velocity must be a point \(x, y, z\)"):
        ghpf.uniform_drift(VOLUME, (1.0, 0.0))


def test_volume_plan_drift_rides_a_jet_and_avoids_p_zero():
    # A block (P = 0) on the straight line and a jet along +x in the upper layers: the drift-
    # aware path climbs into the jet, the blind one does not; neither enters the block.
    p = VOLUME.copy()
    p[0:3, 3:7, 8:12] = 0.0
    z = np.arange(6) + 0.5
    jet = np.zeros((6, 10, 20, 3))
    jet[..., 0] = np.clip((z - 2.0) / 2.0, 0.0, 1.0)[:, None, None]
    r = ghpf.plan_drift(p, START3, GOAL3, jet)
    assert type(r).__name__ == "VolumeDriftPlanResult"
    assert r.report.converged and r.report.residual <= 1e-6
    assert r.aware.reached_goal and r.blind.reached_goal
    assert r.aware.path.shape[1] == 3 and r.utility.shape == (6, 10, 20)
    assert r.aware.metrics.min_fitness > 0.0 and r.blind.metrics.min_fitness > 0.0
    assert np.all(r.utility[p == 0.0] == 0.0)
    assert r.aware.path[:, 2].max() > r.blind.path[:, 2].max()
    np.testing.assert_allclose(r.aware.path[-1], GOAL3, atol=1e-9)


def test_volume_drift_shape_and_points_are_checked():
    with pytest.raises(ghpf.UsageError, match=r"\(nz, ny, nx, 3\)"):
        ghpf.plan_drift(VOLUME, START3, GOAL3, np.zeros((6, 10, 20, 2)))
    with pytest.raises(ghpf.UsageError, match=r"start must be a point \(x, y, z\)"):
        ghpf.plan_drift(VOLUME, (1.5, 5.0), GOAL3, np.zeros((6, 10, 20, 3)))
    with pytest.raises(ghpf.UsageError, match="places itself"):
        ghpf.plan_drift(ghpf.Volume(VOLUME), START3, GOAL3, np.zeros((6, 10, 20, 3)),
                        origin=(0.0, 0.0, 0.0))
