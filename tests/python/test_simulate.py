# SPDX-License-Identifier: Apache-2.0
# ghpf.simulate: as `ghpf simulate`, checked by what undisturbed agents must do and by seeds.
import json
import subprocess

import numpy as np
import pytest

import ghpf
from conftest import CLI_DATA, wall_with_gap

START, GOAL = (5.5, 5.5), (34.5, 5.5)  # on either side of wall_with_gap()'s wall


def test_no_disturbance_every_agent_reaches_the_goal():
    r = ghpf.simulate(wall_with_gap(), START, GOAL, trials=3, replay="both", recorded_trials=1)
    assert r.policy.name == "policy"
    assert [a.name for a in r.replays] == ["ghpf-track", "ghpf-open-loop"]
    for agent in [r.policy, *r.replays]:
        assert agent.success_rate == 1.0 and agent.successes == 3, agent.name
        assert agent.outcomes == {"reached": 3, "collision": 0, "left_map": 0, "stuck": 0,
                                  "time_out": 0}
        assert [t.kicks for t in agent.trials] == [0, 0, 0]
    trajectory = r.policy.trials[0].trajectory
    assert trajectory.shape[1] == 2 and len(r.policy.trials[1].trajectory) == 0
    # Independent of the simulator: it starts at the start, ends within goal_radius (one cell).
    np.testing.assert_allclose(trajectory[0], START)
    assert np.hypot(*(trajectory[-1] - GOAL)) <= r.goal_radius + 1e-9
    assert r.goal_radius == 1.0 and r.dt == pytest.approx(0.25)
    # It went through the gap (rows 18..21), the only way across column 20.
    crossing = trajectory[np.argmin(np.abs(trajectory[:, 0] - 20.5))]
    assert 18.0 <= crossing[1] <= 22.0
    # Time = path length / speed, to the last step.
    length = np.sum(np.hypot(*np.diff(trajectory, axis=0).T))
    assert r.policy.trials[0].time == pytest.approx(length / 1.0, abs=r.dt + 1e-9)
    np.testing.assert_array_equal(r.policy.nominal, r.plan.path)
    assert r.success_rate == {"policy": 1.0, "ghpf-track": 1.0, "ghpf-open-loop": 1.0}


def test_deterministic_under_a_seed():
    kw = dict(trials=6, kick_size=1.5, kick_rate=0.3, recorded_trials=6, replay="both",
              astar=True)
    a = ghpf.simulate(wall_with_gap(), START, GOAL, seed=7, **kw)
    b = ghpf.simulate(wall_with_gap(), START, GOAL, seed=7, **kw)
    c = ghpf.simulate(wall_with_gap(), START, GOAL, seed=8, **kw)
    assert [x.name for x in a.replays] == ["ghpf-track", "ghpf-open-loop", "astar-track",
                                           "astar-open-loop"]
    def figures(r):
        return [(t.outcome, t.time, t.kicks, t.trajectory.tobytes())
                for agent in [r.policy, *r.replays] for t in agent.trials]
    assert figures(a) == figures(b)
    assert figures(a) != figures(c)
    assert sum(t.kicks for t in a.policy.trials) > 0
    assert a.policy.mean_deviation > 0.0


def test_same_figures_as_the_cli(cli):
    args = ["--map", str(CLI_DATA / "wall_gap.yaml"), "--start", "-0.75,-0.35", "--goal",
            "0.75,-0.35", "--trials", "4", "--seed", "3", "--kick-size", "0.05", "--kick-rate",
            "2", "--json"]
    run = subprocess.run([cli, "simulate", *args], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    r = ghpf.simulate(ghpf.load_map(CLI_DATA / "wall_gap.yaml"), (-0.75, -0.35), (0.75, -0.35),
                      trials=4, seed=3, kick_size=0.05, kick_rate=2.0)
    assert r.success_rate == doc["success_rate"]
    agents = {a["name"]: a for a in doc["agents"]}
    for agent in [r.policy, *r.replays]:
        assert agent.outcomes == agents[agent.name]["outcomes"]
        assert agent.max_deviation == pytest.approx(agents[agent.name]["max_deviation_m"])


@pytest.mark.parametrize("kw, match", [
    (dict(kick_per="hour"), "kick_per: unknown 'hour'"),
    (dict(walls="glass"), "walls: unknown 'glass'"),
    (dict(replay="sometimes"), "replay: unknown 'sometimes'"),
    (dict(speed=-1.0), "simulate: speed must be positive"),
    (dict(trials=0), r"simulate: trials must lie in \[1, 1000000\]"),
    (dict(gamma=0.5), r"gamma must lie in \[1, 16\]"),
    (dict(drift=np.zeros((3, 3, 2))), r"drift must be an \(ny, nx, 2\) array"),
])
def test_bad_keywords_are_usage_errors(kw, match):
    with pytest.raises(ghpf.UsageError, match=match):
        ghpf.simulate(wall_with_gap(), START, GOAL, trials=kw.pop("trials", 1), **kw)


def test_start_in_a_wall_is_an_invalid_problem():
    with pytest.raises(ghpf.InvalidProblemError):
        ghpf.simulate(wall_with_gap(), (20.5, 3.5), GOAL, trials=1)


# ---- in a volume ---------------------------------------------------------------------------------

def test_volume_simulate_same_seed_same_bytes_and_kicks_leave_a_thin_volume():
    p = np.ones((3, 20, 30))  # three layers: kicks of 2 m up or down leave it
    start, goal = (5.5, 10.5, 1.5), (24.5, 10.5, 1.5)
    kw = dict(trials=20, kick_size=2.0, kick_rate=0.2, recorded_trials=20, seed=5,
              drift=ghpf.uniform_drift(p, (0.1, 0.0, 0.0)))
    a = ghpf.simulate(p, start, goal, **kw)
    b = ghpf.simulate(p, start, goal, **kw)
    assert type(a).__name__ == "VolumeSimulationResult"
    assert [x.name for x in a.replays] == ["ghpf-track", "ghpf-open-loop"]
    def figures(r):
        return [(t.outcome, t.time, t.kicks, t.trajectory.tobytes())
                for agent in [r.policy, *r.replays] for t in agent.trials]
    assert figures(a) == figures(b)
    assert a.policy.trials[0].trajectory.shape[1] == 3
    assert a.plan.path.shape[1] == 3
    assert a.policy.outcomes["left_map"] > 0  # through the top or the bottom
    heights = np.concatenate([t.trajectory[:, 2] for t in a.policy.trials])
    assert heights.min() < 1.0 or heights.max() > 2.0  # kicks are not horizontal


def test_volume_simulate_without_disturbance_reaches_the_goal_and_refuses_astar():
    p = np.ones((4, 12, 24))
    r = ghpf.simulate(ghpf.Volume(p), (2.5, 6.5, 2.5), (21.5, 6.5, 2.5), trials=2)
    assert r.success_rate == {"policy": 1.0, "ghpf-track": 1.0, "ghpf-open-loop": 1.0}
    with pytest.raises(ghpf.UsageError, match="astar"):
        ghpf.simulate(p, (2.5, 6.5, 2.5), (21.5, 6.5, 2.5), trials=1, astar=True)
    with pytest.raises(ghpf.UsageError, match=r"\(nz, ny, nx, 3\)"):
        ghpf.simulate(p, (2.5, 6.5, 2.5), (21.5, 6.5, 2.5), trials=1, drift=np.zeros((4, 12, 24, 2)))
