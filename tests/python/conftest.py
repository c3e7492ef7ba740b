# SPDX-License-Identifier: Apache-2.0
# Shared fixtures of the ghpf Python tests. ctest (tests/python/CMakeLists.txt) puts the built
# module on PYTHONPATH and says where the repository and the ghpf CLI are.
import os
import pathlib

import numpy as np
import pytest

REPO = pathlib.Path(os.environ.get("GHPF_REPO", pathlib.Path(__file__).resolve().parents[2]))
CLI_DATA = REPO / "tests" / "cli" / "data"
# The public data beside the checkout (MovingAI maps and scenarios); tests skip without it.
SHARED_DATA = pathlib.Path(os.environ.get("GHPF_SHARED_DATA", REPO.parent / "shared" / "data"))


@pytest.fixture
def wall_gap_yaml():
    return CLI_DATA / "wall_gap.yaml"


@pytest.fixture
def cli():
    """The ghpf executable, or a skip when the tree was built without apps."""
    path = os.environ.get("GHPF_CLI", "")
    if not path or not os.path.exists(path):
        pytest.skip("GHPF_CLI not set: the tree was built without the ghpf tool")
    return path


def wall_with_gap(ny=24, nx=40, gap=(18, 22)):
    """P = 1 with a wall down column nx // 2 except rows gap[0]..gap[1]-1."""
    p = np.ones((ny, nx))
    p[:, nx // 2] = 0.0
    p[gap[0] : gap[1], nx // 2] = 1.0
    return p
