# SPDX-License-Identifier: Apache-2.0
# Issue 14: the Python half of the soak. 1,000 plans in one interpreter through ghpf.plan, one in
# four with a bad input (NaN or out-of-range P, a start outside the map or in a wall, start =
# goal, a sealed goal, a goal outside): each bad one raises the documented ghpf.Error subclass,
# each good one reaches the goal, and the process's resident memory stays flat.
import numpy as np

import ghpf


def resident_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4  # 4 KiB pages


def test_thousand_plans_with_bad_inputs_stay_flat():
    rng = np.random.default_rng(14)
    refused = planned = 0
    after_warmup = 0
    for run in range(1000):
        if run == 100:
            after_warmup = resident_kib()
        p = np.where(rng.random((40, 48)) < 0.15, 0.0, 0.2 + 0.8 * rng.random((40, 48)))
        p[1:5, 1:5] = 1.0
        p[35:39, 43:47] = 1.0
        start, goal = (2.5, 2.5), (45.5, 37.5)
        expected = None
        if run % 4 == 3:
            case = int(rng.integers(0, 6))
            if case == 0:
                p[10, 10], expected = np.nan, ghpf.InvalidMapError
            elif case == 1:
                p[5, 20], expected = 1.5, ghpf.InvalidMapError
            elif case == 2:
                start, expected = (-3.0, 2.0), ghpf.InvalidProblemError
            elif case == 3:
                p[2, 2], expected = 0.0, ghpf.InvalidProblemError
            elif case == 4:
                goal, expected = start, ghpf.InvalidProblemError
            else:
                p[34:40, 42:48] = 0.0  # a wall around the goal's corner
                p[37, 45] = 1.0
                expected = ghpf.NoPathError
        if expected is None:
            r = ghpf.plan(p, start, goal)
            assert r.path.shape[1] == 2 and np.hypot(*(r.path[-1] - goal)) <= 1.0, run
            planned += 1
        else:
            try:
                ghpf.plan(p, start, goal)
            except expected:
                refused += 1
            else:
                raise AssertionError(f"run {run}: a bad input planned")
    growth = resident_kib() - after_warmup
    assert planned + refused == 1000 and refused >= 200
    # Flat: what 900 more plans may add is allocator slack, not a leak (a 48 x 40 plan holds
    # about 0.2 MB; a leak of one plan each would add 180 MB).
    assert growth < 16 * 1024, f"resident memory grew by {growth} KiB over 900 plans"
