# SPDX-License-Identifier: Apache-2.0
# objective= on solve/plan: the risk objective (screened field, V in metres of risk to the goal).
import numpy as np
import pytest

import ghpf


def graded(ny=24, nx=36, seed=5):
    """P in [0.1, 1] with a wall and a gap."""
    p = 0.1 + 0.9 * np.random.default_rng(seed).random((ny, nx))
    p[3:, nx // 2] = 0.0
    return p


def test_risk_objective_plans_and_v_is_risk_to_the_goal():
    p = graded()
    s, g = (2.5, 3.5), (33.5, 20.5)
    r = ghpf.plan(p, s, g, objective="risk")
    assert r.report.solver == "screened-lse"
    v = np.asarray(r.potential)
    assert v[20, 33] == 0.0  # the goal cell
    assert np.all(np.isfinite(v))
    # V is metres of risk, not [0, 1]: at the start about the path's risk.
    assert 0.8 * r.metrics.risk < v[3, 2] < 1.3 * r.metrics.risk
    assert r.metrics.min_fitness > 0.0
    harmonic = ghpf.plan(p, s, g)
    assert r.metrics.risk < harmonic.metrics.risk  # the test could fail: the objectives differ


def test_risk_solve_is_start_free():
    p = graded()
    v = ghpf.solve(p, None, (33.5, 20.5), objective="risk", epsilon=3.0)
    t = ghpf.trace(v, (2.5, 20.5), (33.5, 20.5))
    assert t.reached_goal


def test_risk_objective_refuses_what_it_does_not_take():
    p = graded()
    with pytest.raises(ghpf.UsageError, match="gamma must stay 1"):
        ghpf.plan(p, (2.5, 3.5), (33.5, 20.5), objective="risk", gamma=2.0)
    with pytest.raises(ghpf.UsageError, match="objective: unknown"):
        ghpf.plan(p, (2.5, 3.5), (33.5, 20.5), objective="fast")
    with pytest.raises(ghpf.UsageError, match="epsilon"):
        ghpf.plan(p, (2.5, 3.5), (33.5, 20.5), epsilon=3.0)


def test_simulate_follows_the_objective_asked_for():
    # The policy agent's plan is the risk field's: its nominal path is ghpf.plan's with the
    # same objective, not the harmonic one's.
    p = graded()
    s, g = (2.5, 3.5), (33.5, 20.5)
    sim = ghpf.simulate(p, s, g, objective="risk", trials=2, seed=3)
    risk_plan = ghpf.plan(p, s, g, objective="risk")
    assert sim.plan.report.solver == "screened-lse"
    np.testing.assert_array_equal(np.asarray(sim.plan.path), np.asarray(risk_plan.path))
    assert ghpf.simulate(p, s, g, trials=2, seed=3).plan.report.solver == "mg"
    with pytest.raises(ghpf.UsageError, match="gamma must stay 1"):
        ghpf.simulate(p, s, g, objective="risk", gamma=2.0, trials=1)


def test_best_of_the_fan_never_raises_the_risk():
    # plan(fan=K) keeps the least-risk of the start's streamline and K more from around it, as
    # `ghpf plan --fan` does: the risk can only go down, the ends stay, P = 0 is never crossed.
    rng = np.random.default_rng(4)
    p = 0.05 + 0.95 * rng.random((40, 48))
    p[rng.random((40, 48)) < 0.12] = 0.0
    p[1, 1] = p[38, 46] = 1.0
    start, goal = (1.5, 1.5), (46.5, 38.5)
    plain = ghpf.plan(p, start, goal)
    fan = ghpf.plan(p, start, goal, fan=16)
    assert fan.metrics.risk <= plain.metrics.risk
    assert fan.metrics.min_fitness > 0.0 and fan.trace.reached_goal
    np.testing.assert_allclose(fan.path[0], start)
    np.testing.assert_allclose(fan.path[-1], goal)
    np.testing.assert_array_equal(ghpf.plan(p, start, goal, fan=0).path, plain.path)
    vol = ghpf.plan_volume(np.ones((6, 8, 10)), (1.5, 1.5, 1.5), (8.5, 6.5, 4.5), fan=8)
    assert vol.reached_goal
    with pytest.raises(ghpf.UsageError, match="fan"):
        ghpf.plan(p, start, goal, fan=5000)


def test_risk_faces_reach_the_solve_and_are_refused_without_risk():
    # risk_faces= is `ghpf plan --risk-faces`: each value solves another field (the test could
    # fail if the keyword were dropped), every one a plan that reaches the goal.
    p = graded()
    s, g = (2.5, 3.5), (33.5, 20.5)
    fields = {}
    for faces in ("mean", "fitted", "fitted9"):
        r = ghpf.plan(p, s, g, objective="risk", epsilon=0.5, risk_faces=faces)
        assert r.trace.reached_goal
        assert r.metrics.min_fitness > 0.0
        fields[faces] = np.asarray(r.potential)
        v = np.asarray(ghpf.solve(p, None, g, objective="risk", epsilon=0.5, risk_faces=faces))
        np.testing.assert_array_equal(v, fields[faces])
    assert not np.array_equal(fields["mean"], fields["fitted"])
    assert not np.array_equal(fields["fitted"], fields["fitted9"])
    with pytest.raises(ghpf.UsageError, match="risk_faces is the risk objective's"):
        ghpf.plan(p, s, g, risk_faces="fitted")
    with pytest.raises(ghpf.UsageError, match="risk_faces: unknown"):
        ghpf.plan(p, s, g, objective="risk", risk_faces="exact")
