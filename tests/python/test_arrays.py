# SPDX-License-Identifier: Apache-2.0
# Which arrays are views over ghpf's storage (no copy) and which are copied (README.md).
import numpy as np
import pytest

import ghpf
from conftest import wall_with_gap


def test_map_p_is_a_writable_view():
    m = ghpf.Map(wall_with_gap(), resolution=0.5)
    a, b = m.p, m.p
    assert np.shares_memory(a, b) and a.flags.writeable and not a.flags.owndata
    a[0, 0] = 0.25
    assert m.p[0, 0] == 0.25
    # The view keeps the map alive.
    view = ghpf.Map(np.ones((3, 4))).p
    assert view.sum() == 12.0


def test_array_p_is_copied_once_and_converted():
    p = wall_with_gap()
    m = ghpf.Map(p)
    assert not np.shares_memory(m.p, p)
    np.testing.assert_array_equal(m.p, p)
    # Any numeric dtype and any strides: float32, a transposed (Fortran-ordered) and a strided view.
    np.testing.assert_array_equal(ghpf.Map(p.astype(np.float32)).p, p)
    t = np.asfortranarray(p)
    np.testing.assert_array_equal(ghpf.Map(t).p, p)
    big = np.ones((48, 80))
    np.testing.assert_array_equal(ghpf.Map(big[::2, ::2]).p, np.ones((24, 40)))
    np.testing.assert_array_equal(ghpf.Map(p > 0).p, (p > 0).astype(float))


def test_map_is_used_in_place_by_solve():
    m = ghpf.Map(np.ones((10, 10)))
    before = ghpf.solve(m, (0.5, 0.5), (9.5, 9.5))
    m.p[:, 5] = 0.0  # a wall written through the view
    m.p[9, 5] = 1.0
    after = ghpf.solve(m, (0.5, 0.5), (9.5, 9.5))
    assert before.forbidden_cells == 0 and after.forbidden_cells == 9


def test_results_are_read_only_views():
    r = ghpf.plan(wall_with_gap(), (3.5, 3.5), (36.5, 3.5))
    path = r.path
    assert not path.flags.owndata and not path.flags.writeable
    assert np.shares_memory(path, r.path) and np.shares_memory(path, r.trace.path)
    with pytest.raises(ValueError):
        path[0, 0] = 1.0
    v = r.potential.v
    assert not v.flags.owndata and not v.flags.writeable and np.shares_memory(v, r.potential.v)
    assert np.shares_memory(np.asarray(r.potential), v)
    assert r.potential.state.dtype == np.uint8
    # A view outlives the result object it came from.
    del r
    assert path.shape[1] == 2 and v.max() == 1.0


def test_policy_array_is_fresh_and_writable():
    pot = ghpf.solve(wall_with_gap(), (3.5, 3.5), (36.5, 3.5))
    u = ghpf.policy(pot)
    assert u.flags.writeable and u.flags.c_contiguous and u.dtype == np.float64
    u[...] = 0.0
    assert np.abs(ghpf.policy(pot)).max() > 0


def test_shapes_are_checked():
    with pytest.raises(ghpf.FormatError, match="2D array"):
        ghpf.Map(np.ones(5))
    with pytest.raises(ghpf.UsageError, match=r"\(N, 2\)"):
        ghpf.evaluate_path(np.ones((3, 3)), [1.0, 2.0, 3.0])
    with pytest.raises(ghpf.UsageError, match="start must be a point"):
        ghpf.solve(np.ones((3, 3)), (1.0, 2.0, 3.0), (2.5, 2.5))
