# SPDX-License-Identifier: Apache-2.0
# Failures raise ghpf.Error subclasses that carry the CLI's exit code and its message.
import subprocess

import numpy as np
import pytest

import ghpf
from conftest import CLI_DATA, wall_with_gap

CODES = {
    "InternalError": (1, "internal", Exception),
    "UsageError": (2, "usage", ValueError),
    "IoError": (3, "io", OSError),
    "FormatError": (4, "format", ValueError),
    "InvalidMapError": (5, "invalid_map", ValueError),
    "InvalidProblemError": (6, "invalid_problem", ValueError),
    "NoPathError": (7, "no_path", Exception),
    "TooLargeError": (8, "too_large", MemoryError),
    "NotConvergedError": (9, "not_converged", Exception),
    "CancelledError": (10, "cancelled", Exception),
}


@pytest.mark.parametrize("name", sorted(CODES))
def test_hierarchy(name):
    code, short, builtin = CODES[name]
    cls = getattr(ghpf, name)
    assert issubclass(cls, ghpf.Error) and issubclass(cls, builtin)
    assert cls.code == code and cls.name == short


def cli_error(cli, *args):
    """The message of `ghpf plan ARGS`, which must fail with one 'ghpf: error:' line."""
    run = subprocess.run([cli, "plan", *args], capture_output=True, text=True, timeout=60)
    assert run.returncode != 0
    line = run.stderr.strip()
    assert line.startswith("ghpf: error: ") and "\n" not in line
    return run.returncode, line[len("ghpf: error: "):]


# (CLI arguments, the same problem in Python) for failures of the library itself.
SAME_PROBLEMS = [
    (["--map", "{d}/wall_gap.yaml", "--start", "0.05,-0.35", "--goal", "0.75,-0.35"],
     lambda d: ghpf.plan(ghpf.load_map(d / "wall_gap.yaml"), (0.05, -0.35), (0.75, -0.35))),
    (["--map", "{d}/wall_gap.yaml", "--start", "-5,0", "--goal", "0.75,-0.35"],
     lambda d: ghpf.plan(ghpf.load_map(d / "wall_gap.yaml"), (-5, 0), (0.75, -0.35))),
    (["--map", "{d}/nan.npy", "--start-cell", "0,0", "--goal-cell", "1,1"],
     lambda d: ghpf.load_map(d / "nan.npy")),
    (["--map", "{d}/no_such.yaml", "--start", "0,0", "--goal", "1,1"],
     lambda d: ghpf.load_map(d / "no_such.yaml")),
    (["--map", "{d}/two_rooms.map", "--start-cell", "1,1", "--goal-cell", "18,1"],
     lambda d: ghpf.plan(ghpf.load_map(d / "two_rooms.map"), (1.5, 1.5), (18.5, 1.5))),
    (["--map", "{d}/wall_gap.yaml", "--start", "-0.75,-0.35", "--goal", "0.75,-0.35",
      "--solver", "cg", "--max-iter", "3"],
     lambda d: ghpf.plan(ghpf.load_map(d / "wall_gap.yaml"), (-0.75, -0.35), (0.75, -0.35),
                         solver="cg", max_iter=3)),
]


@pytest.mark.parametrize("case", range(len(SAME_PROBLEMS)))
def test_same_message_and_code_as_the_cli(cli, case):
    args, call = SAME_PROBLEMS[case]
    code, message = cli_error(cli, *[a.format(d=CLI_DATA) for a in args])
    with pytest.raises(ghpf.Error) as caught:
        call(CLI_DATA)
    assert type(caught.value).code == code
    assert str(caught.value) == message


def test_library_errors():
    p = wall_with_gap()
    with pytest.raises(ghpf.InvalidProblemError, match="forbidden"):
        ghpf.solve(p, (20.5, 3.5), (36.5, 3.5))
    with pytest.raises(ghpf.InvalidProblemError, match="same cell"):
        ghpf.solve(p, (3.2, 3.5), (3.7, 3.5))
    with pytest.raises(ghpf.InvalidMapError, match=r"cell \(1, 0\) is greater than 1"):
        ghpf.Map(np.array([[0.5, 2.0]]))
    with pytest.raises(ghpf.InvalidMapError, match="resolution"):
        ghpf.Map(np.ones((2, 2)), resolution=-1.0)
    with pytest.raises(ghpf.NoPathError):
        q = p.copy()
        q[18:22, 20] = 0.0
        ghpf.plan(q, (3.5, 3.5), (36.5, 3.5))
    with pytest.raises(ghpf.TooLargeError):
        # 4e10 cells without memory behind them (a zero-stride view): refused before copying.
        ghpf.Map(np.broadcast_to(np.float64(1.0), (200000, 200000)))


def test_usage_errors():
    p = np.ones((5, 5))
    with pytest.raises(ghpf.UsageError, match="unknown solver 'amg'"):
        ghpf.solve(p, (0.5, 0.5), (4.5, 4.5), solver="amg")
    with pytest.raises(ghpf.UsageError, match="tol must be a positive number"):
        ghpf.solve(p, (0.5, 0.5), (4.5, 4.5), tol=-1)
    with pytest.raises(ghpf.UsageError, match="floor must lie in"):
        ghpf.solve(p, (0.5, 0.5), (4.5, 4.5), floor=2)
    with pytest.raises(ghpf.UsageError, match="step_cells"):
        ghpf.plan(p, (0.5, 0.5), (4.5, 4.5), step_cells=0)
    with pytest.raises(ghpf.UsageError, match="places itself"):
        ghpf.solve(ghpf.Map(p), (0.5, 0.5), (4.5, 4.5), resolution=2)
    with pytest.raises(ghpf.UsageError, match="places itself"):
        ghpf.load_map(CLI_DATA / "wall_gap.yaml", resolution=2)
    with pytest.raises(ghpf.UsageError, match="format: unknown"):
        ghpf.load_map(CLI_DATA / "wall_gap.yaml", format="geotiff")


def test_io_error_is_an_oserror():
    with pytest.raises(OSError, match="no_such.yaml"):
        ghpf.load_map("no_such.yaml")
