# SPDX-License-Identifier: Apache-2.0
"""Type stubs of the ghpf module (python/src/*.cpp). Units: world metres (x east, y north,
origin at the lower-left corner of cell (0, 0)); arrays indexed [row j, column i], row 0 the
SOUTH edge; V dimensionless; u = -grad V in 1/m."""

from os import PathLike
from typing import Callable, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Point = Union[Tuple[float, float], Sequence[float], npt.ArrayLike]
FitnessLike = Union["Map", npt.ArrayLike]
Progress = Optional[Callable[[int, float], None]]

class Error(Exception):
    """Base of every ghpf failure; str(e) is the message `ghpf` prints after 'ghpf: error: '."""
    code: int  # the CLI's exit code (docs/cli.md)
    name: str  # short name, e.g. 'no_path'

class InternalError(Error): ...  # 1
class UsageError(Error, ValueError): ...  # 2: an invalid option value
class IoError(Error, OSError): ...  # 3: a file could not be opened, read or written
class FormatError(Error, ValueError): ...  # 4: a malformed file or array
class InvalidMapError(Error, ValueError): ...  # 5: P not in [0, 1], bad resolution/origin
class InvalidProblemError(Error, ValueError): ...  # 6: start/goal outside, forbidden or equal
class NoPathError(Error): ...  # 7: start and goal not connected through P > 0
class TooLargeError(Error, MemoryError): ...  # 8: refused before allocating
class NotConvergedError(Error): ...  # 9: tolerance not reached within max_iter
class CancelledError(Error): ...  # 10: stopped (Ctrl-C raises KeyboardInterrupt instead)

class Map:
    """P in [0, 1] per cell and where the grid lies in the world."""
    def __init__(
        self, p: npt.ArrayLike, resolution: float = 1.0, origin: Tuple[float, float] = (0.0, 0.0)
    ) -> None:
        """Copies p ([row j, column i], row 0 south) once; resolution metres per cell; origin
        (x, y) metres of the lower-left corner of cell (0, 0)."""
    @property
    def p(self) -> npt.NDArray[np.float64]:
        """Writable (ny, nx) view of the map's own storage (no copy)."""
    @property
    def kind(self) -> str: ...  # 'nav2', 'image', 'movingai', 'npy', 'array'
    @property
    def resolution(self) -> float: ...  # metres per cell side
    @property
    def origin(self) -> Tuple[float, float]: ...  # metres
    @property
    def shape(self) -> Tuple[int, int]: ...  # (ny, nx)
    @property
    def extent(self) -> Tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max), metres: imshow(extent=..., origin='lower')."""
    def cell_center(self, i: int, j: int) -> Tuple[float, float]:
        """World point (x, y), metres, of the centre of cell (i, j)."""
    def cell_at(self, x: float, y: float) -> Optional[Tuple[int, int]]:
        """Cell (i, j) holding world point (x, y) metres; None outside the map."""

class Scenario:
    """One problem of a MovingAI .scen file."""
    bucket: int
    map: str
    width: int
    height: int
    optimal_length: float  # cells
    @property
    def start_cell(self) -> Tuple[int, int]: ...  # (i, j), row j from the SOUTH edge
    @property
    def goal_cell(self) -> Tuple[int, int]: ...

class PathMetrics:
    """Scores of a path against a map."""
    length: float  # metres
    risk: float  # integral of 1/P ds (eq. 5), metres; inf through P = 0
    min_fitness: float  # smallest P crossed
    total_turning: float  # radians
    max_curvature: float  # 1/m
    points: int
    def as_dict(self) -> dict: ...

class SolveReport:
    """What the linear solve did."""
    solver: str
    iterations: int
    initial_residual: float
    final_residual: float
    relative_residual: float
    converged: bool
    setup_seconds: float
    solve_seconds: float
    def as_dict(self) -> dict: ...

class Potential:
    """The solved V of eq. (10); numpy.asarray(potential) is V."""
    @property
    def v(self) -> npt.NDArray[np.float64]:
        """Read-only (ny, nx) view (no copy): 1 at start, 0 at goal, 1 where not admissible."""
    @property
    def state(self) -> npt.NDArray[np.uint8]:
        """0 forbidden, 1 excluded, 2 active, 3 start, 4 goal."""
    @property
    def start_cell(self) -> Tuple[int, int]:
        """(i, j); (-1, -1) in the start-free settings."""
    @property
    def setting(self) -> str:
        """'neumann', 'neumann-inflow', 'dirichlet' or 'biharmonic'."""
    @property
    def goal_cell(self) -> Tuple[int, int]: ...
    unknowns: int
    forbidden_cells: int
    excluded_cells: int
    report: SolveReport
    @property
    def resolution(self) -> float: ...  # metres
    @property
    def origin(self) -> Tuple[float, float]: ...  # metres
    @property
    def shape(self) -> Tuple[int, int]: ...  # (ny, nx)
    def __array__(self, dtype: Optional[npt.DTypeLike] = None) -> np.ndarray: ...

class Trace:
    """A path traced down u = -grad V."""
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """Read-only (N, 2) view, (x, y) metres, start first."""
    reached_goal: bool
    rk4_steps: int
    slide_steps: int
    fallback_steps: int

class VolumeTrace:
    """A path traced down u = -grad V in a volume."""
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """Read-only (N, 3) view, (x, y, z) metres, start first."""
    reached_goal: bool
    rk4_steps: int
    slide_steps: int
    fallback_steps: int

class PlanResult:
    """ghpf.plan's answer."""
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """Read-only (N, 2) view, (x, y) metres, start to goal."""
    @property
    def trace(self) -> Trace: ...
    metrics: PathMetrics
    @property
    def report(self) -> SolveReport: ...
    @property
    def potential(self) -> Potential: ...
    @property
    def times(self) -> dict:
        """Seconds: 'solve', 'trace', 'total'."""

class TrialResult:
    """One trial of one agent (ghpf.simulate)."""
    @property
    def outcome(self) -> str:
        """'reached', 'collision', 'left_map', 'stuck' or 'time_out'."""
    time: float  # s, at the end of the trial
    travelled: float  # m under the agent's own command
    mean_deviation: float  # m, from the nominal path
    max_deviation: float  # m
    risk: float  # m, integral of 1/P along the agent's own motion (eq. 5)
    kicks: int
    @property
    def trajectory(self) -> npt.NDArray[np.float64]:
        """Read-only (N, 2) view, (x, y) metres; empty beyond recorded_trials."""

class AgentSummary:
    """One agent over all trials (ghpf.simulate)."""
    name: str  # 'policy', 'ghpf-track', 'astar-open-loop', ...
    @property
    def nominal(self) -> npt.NDArray[np.float64]:
        """Read-only (N, 2) view, (x, y) metres: the path deviations are measured from."""
    @property
    def trials(self) -> list[TrialResult]: ...
    successes: int
    success_rate: float
    mean_time: float  # s, over successful trials (0 if none)
    mean_deviation: float  # m
    max_deviation: float  # m
    mean_risk: float  # m, over successful trials
    @property
    def outcomes(self) -> dict[str, int]: ...

class VolumeTrialResult:
    """One trial of one agent in a volume (ghpf.simulate on a 3D P): TrialResult's fields."""
    @property
    def outcome(self) -> str: ...
    time: float  # s
    travelled: float  # m
    mean_deviation: float  # m
    max_deviation: float  # m
    risk: float  # m
    kicks: int
    @property
    def trajectory(self) -> npt.NDArray[np.float64]:
        """Read-only (N, 3) view, (x, y, z) metres; empty beyond recorded_trials."""

class VolumeAgentSummary:
    """One agent over all trials in a volume: AgentSummary's fields."""
    name: str
    @property
    def nominal(self) -> npt.NDArray[np.float64]:
        """Read-only (N, 3) view, (x, y, z) metres: the path deviations are measured from."""
    @property
    def trials(self) -> list[VolumeTrialResult]: ...
    successes: int
    success_rate: float
    mean_time: float  # s
    mean_deviation: float  # m
    max_deviation: float  # m
    mean_risk: float  # m
    @property
    def outcomes(self) -> dict[str, int]: ...

class SimulationResult:
    """ghpf.simulate's answer."""
    @property
    def policy(self) -> AgentSummary: ...
    @property
    def replays(self) -> list[AgentSummary]: ...
    @property
    def success_rate(self) -> dict[str, float]: ...
    @property
    def plan(self) -> PlanResult: ...
    @property
    def dt(self) -> float:
        """s, as used."""
    @property
    def time_limit(self) -> float:
        """s, as used."""
    @property
    def goal_radius(self) -> float:
        """m, as used."""
    @property
    def lookahead(self) -> float:
        """m, as used."""

class VolumeSimulationResult:
    """ghpf.simulate's answer on a volume: as SimulationResult, voxels for cells."""
    @property
    def policy(self) -> VolumeAgentSummary: ...
    @property
    def replays(self) -> list[VolumeAgentSummary]: ...
    @property
    def success_rate(self) -> dict[str, float]: ...
    @property
    def plan(self) -> VolumePlanResult: ...
    @property
    def dt(self) -> float:
        """s, as used."""
    @property
    def time_limit(self) -> float:
        """s, as used."""
    @property
    def goal_radius(self) -> float:
        """m, as used."""
    @property
    def lookahead(self) -> float:
        """m, as used."""

def simulate(
    p: Union[FitnessLike, VolumeLike],
    start: Union[Point, Point3],
    goal: Union[Point, Point3],
    *,
    resolution: Optional[float] = None,
    origin: Union[None, Tuple[float, float], Tuple[float, float, float]] = None,
    gamma: float = 1.0,
    floor: float = 0.0,
    solver: str = "mg",
    tol: float = 1e-10,
    abs_tol: float = 0.0,
    max_iter: int = 0,
    trials: int = 100,
    seed: int = 1,
    speed: float = 1.0,  # m/s
    dt: float = 0.0,  # s; 0 = a quarter cell at speed
    kick_size: float = 0.0,  # m
    kick_rate: float = 0.0,  # per kick_per
    kick_per: str = "metre",  # or 'second'
    walls: str = "solid",  # or 'soft'
    time_limit: float = 0.0,  # s; 0 = automatic
    goal_radius: float = 0.0,  # m; 0 = one cell
    lookahead: float = 0.0,  # m; 0 = two cells
    replay: str = "both",  # "track", "open-loop", "none"
    astar: bool = False,
    drift: Optional[npt.ArrayLike] = None,  # (ny, nx, 2) m/s; (nz, ny, nx, 3) in a volume
    recorded_trials: int = 0,
    progress: Progress = None,
    objective: str = "harmonic",  # or 'risk': the policy agent follows the risk field
    epsilon: float = 0.0,
) -> Union[SimulationResult, VolumeSimulationResult]:
    """As `ghpf simulate`: the policy agent against replayed fixed paths, same seeded kicks.

    A 3D P (ghpf.Volume or (nz, ny, nx) array) simulates in the volume: (x, y, z) points, kicks
    uniform over the sphere, a VolumeSimulationResult; astar=True is a UsageError there."""

def load_map(
    path: Union[str, PathLike],
    format: str = "auto",
    unknown: float = 0.5,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
) -> Map:
    """nav2 .yaml, .pgm/.png image, MovingAI .map or .npy, as `ghpf plan --map`."""

def read_scenarios(path: Union[str, PathLike]) -> list[Scenario]: ...
def write_path(file: Union[str, PathLike], path: npt.ArrayLike, frame_id: str = "map") -> None:
    """(N, 2) metres as nav_msgs/Path-shaped .json or .csv, written atomically."""

def evaluate_path(
    p: FitnessLike,
    path: npt.ArrayLike,
    *,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
) -> PathMetrics: ...
def solver_names() -> list[str]: ...
def solve(
    p: FitnessLike,
    start: Optional[Point],  # None only in the start-free settings
    goal: Point,
    *,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
    setting: str = "neumann",  # neumann | neumann-inflow | dirichlet | biharmonic (Fig. 7)
    gamma: float = 1.0,  # sigma = P**gamma, in [1, 16]
    floor: float = 0.0,
    solver: str = "mg",
    tol: float = 1e-10,
    abs_tol: float = 0.0,
    max_iter: int = 0,
    progress: Progress = None,
    objective: str = "harmonic",  # or 'risk': screened, V = least risk to the goal (start-free)
    epsilon: float = 0.0,  # cells; the risk objective's screening length, 0 = 3.5
    risk_faces: str = "mean",  # or 'fitted', 'fitted9' (9-point): the risk objective's faces
) -> Potential:
    """div(P grad V) = 0, V(start) = 1, V(goal) = 0 (eq. 10); start/goal (x, y) metres."""

def plan(
    p: FitnessLike,
    start: Point,
    goal: Point,
    *,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
    setting: str = "neumann",  # neumann | neumann-inflow | dirichlet | biharmonic (Fig. 7)
    gamma: float = 1.0,  # sigma = P**gamma, in [1, 16]
    floor: float = 0.0,
    solver: str = "mg",
    tol: float = 1e-10,
    abs_tol: float = 0.0,
    max_iter: int = 0,
    progress: Progress = None,
    step_cells: float = 0.25,
    min_step_cells: float = 0.015625,
    stall_cells: float = 6.0,
    goal_radius_cells: float = 1.0,
    objective: str = "harmonic",  # or 'risk'
    epsilon: float = 0.0,  # cells, 0 = 3.5
    fan: int = 0,  # best of the fan: extra streamlines a cell around the start
    risk_faces: str = "mean",  # as in solve
) -> PlanResult:
    """Solve, trace (eq. 11) and score (eq. 5) as `ghpf plan`."""

class SessionReport:
    """What the last Planner.plan() reused and what it cost."""
    reuse: str  # 'nothing' (cold solve) | 'warm_start' | 'field' (a new trace only) | 'result'
    changed_cells: int
    iterations: int
    setup_seconds: float
    solve_seconds: float
    trace_seconds: float

class Planner:
    """A planning session on one map: replans pay only for what changed (docs/python.md)."""
    def __init__(
        self,
        p: FitnessLike,
        *,
        resolution: Optional[float] = None,
        origin: Optional[Tuple[float, float]] = None,
        setting: str = "neumann",
        gamma: float = 1.0,
        floor: float = 0.0,
        solver: str = "mg",
        tol: float = 1e-10,
        abs_tol: float = 0.0,
        max_iter: int = 0,
        step_cells: float = 0.25,
        min_step_cells: float = 0.015625,
        stall_cells: float = 6.0,
        goal_radius_cells: float = 1.0,
        objective: str = "harmonic",
        epsilon: float = 0.0,
    ) -> None: ...
    def set_start(self, start: Point) -> None: ...  # (x, y) metres
    def set_goal(self, goal: Point) -> None: ...  # (x, y) metres
    def update_cells(self, cells: npt.ArrayLike, values: npt.ArrayLike) -> None:
        """cells: (N, 2) integer (i, j); values: (N,) P in [0, 1]."""
    def update_box(self, lo: Tuple[int, int], hi: Tuple[int, int], value: float) -> None:
        """P = value in the cells lo <= (i, j) <= hi."""
    def plan(self, progress: Progress = None) -> PlanResult:
        """The session's own result (not a copy): the next plan() changes it."""
    @property
    def report(self) -> SessionReport: ...
    @property
    def map(self) -> npt.NDArray[np.float64]: ...  # read-only (ny, nx) view of the session's P

def trace(
    potential: Union[Potential, VolumePotential],
    start: Point,
    goal: Point,
    *,
    step_cells: float = 0.25,
    min_step_cells: float = 0.015625,
    stall_cells: float = 6.0,
    goal_radius_cells: float = 1.0,
) -> Union[Trace, VolumeTrace]:
    """Another start on a solved field: one solve, many paths; (x, y, z) on a VolumePotential,
    which returns a VolumeTrace."""

def policy(
    potential: Union[Potential, VolumePotential], points: Optional[npt.ArrayLike] = None
) -> npt.NDArray[np.float64]:
    """u = -grad V in 1/m: (ny, nx, 2) at cell centres, or (N, 2) at (N, 2) points (metres);
    on a VolumePotential (nz, ny, nx, 3), or (N, 3) at (N, 3) points."""

# ---- drift (section IV, eq. 13-17) -----------------------------------------------------------

def uniform_drift(
    p: Union[FitnessLike, VolumeLike],
    velocity: Union[Tuple[float, float], Tuple[float, float, float]],
    *,
    resolution: Optional[float] = None,
    origin: Union[None, Tuple[float, float], Tuple[float, float, float]] = None,
) -> npt.NDArray[np.float64]:
    """(ny, nx, 2) drift, m/s (east, north), the same everywhere on p's grid; for a volume
    velocity (east, north, up) and (nz, ny, nx, 3)."""

def vortex_drift(
    p: Union[FitnessLike, VolumeLike],
    rotation: str = "ccw",
    strength: float = 1.0,
    *,
    resolution: Optional[float] = None,
    origin: Union[None, Tuple[float, float], Tuple[float, float, float]] = None,
) -> npt.NDArray[np.float64]:
    """Solid-body rotation about the map centre; |Psi| = strength m/s on the inscribed circle.
    For a volume about the vertical axis through its centre, up component 0."""

def random_drift(
    p: Union[FitnessLike, VolumeLike],
    seed: int,
    correlation: float = 0.0,
    *,
    resolution: Optional[float] = None,
    origin: Union[None, Tuple[float, float], Tuple[float, float, float]] = None,
) -> npt.NDArray[np.float64]:
    """Smoothed noise, largest |Psi| 1 m/s; correlation length in metres (<= 0: default).
    (nz, ny, nx, 3) for a volume."""

class DriftReport:
    """The outer (Picard) iteration of eq. (17)."""
    outer_iterations: int
    residual: float
    change: float
    converged: bool
    linear_solves: int
    linear_iterations: int
    @property
    def history(self) -> list[dict]: ...

class DriftPlanResult:
    """plan_drift's answer."""
    @property
    def aware(self) -> PlanResult: ...  # on the drift-aware field
    @property
    def blind(self) -> PlanResult: ...  # on the plain GHPF
    @property
    def utility(self) -> npt.NDArray[np.float64]: ...  # (ny, nx) in [0, 1], read-only view
    report: DriftReport

class VolumeDriftPlanResult:
    """plan_drift's answer on a volume."""
    @property
    def aware(self) -> VolumePlanResult: ...  # on the drift-aware field
    @property
    def blind(self) -> VolumePlanResult: ...  # on the plain GHPF
    @property
    def utility(self) -> npt.NDArray[np.float64]: ...  # (nz, ny, nx) in [0, 1], read-only view
    report: DriftReport

def plan_drift(
    p: Union[FitnessLike, VolumeLike],
    start: Union[Point, Point3],
    goal: Union[Point, Point3],
    drift: npt.ArrayLike,
    *,
    resolution: Optional[float] = None,
    origin: Union[None, Tuple[float, float], Tuple[float, float, float]] = None,
    floor: float = 0.0,
    solver: str = "mg",
    tol: float = 1e-10,
    abs_tol: float = 0.0,
    max_iter: int = 0,
    min_utility: float = 0.2,
    damping: float = 0.5,
    residual_tol: float = 1e-6,
    change_tol: float = 1e-5,
    max_outer: int = 60,
    forcing: float = 0.1,
    anderson_depth: int = 5,
    progress: Progress = None,
    step_cells: float = 0.25,
    min_step_cells: float = 0.015625,
    stall_cells: float = 6.0,
    goal_radius_cells: float = 1.0,
) -> Union[DriftPlanResult, VolumeDriftPlanResult]:
    """The drift-sensitive GHPF (eq. 17); drift (ny, nx, 2) m/s on p's grid, or for a 3D P
    (nz, ny, nx, 3) m/s and (x, y, z) points: a VolumeDriftPlanResult."""

# ---- volumes (3D, z up; arrays [layer k, row j, column i]) ------------------------------------

Point3 = Union[Tuple[float, float, float], Sequence[float], npt.ArrayLike]
VolumeLike = Union["Volume", npt.ArrayLike]

class Volume:
    """P in [0, 1] per voxel and where the volume lies in the world."""
    def __init__(
        self,
        p: npt.ArrayLike,
        resolution: float = 1.0,
        origin: Tuple[float, float, float] = (0.0, 0.0, 0.0),
    ) -> None: ...
    @property
    def p(self) -> npt.NDArray[np.float64]: ...  # writable (nz, ny, nx) view
    @property
    def kind(self) -> str: ...  # 'movingai3d', 'npy', 'vtk', 'array'
    @property
    def resolution(self) -> float: ...  # metres per voxel side
    @property
    def origin(self) -> Tuple[float, float, float]: ...  # metres
    @property
    def shape(self) -> Tuple[int, int, int]: ...  # (nz, ny, nx)
    def voxel_center(self, i: int, j: int, k: int) -> Tuple[float, float, float]: ...

class VolumePotential:
    """The solved V on a volume."""
    @property
    def v(self) -> npt.NDArray[np.float64]: ...  # read-only (nz, ny, nx) view
    @property
    def state(self) -> npt.NDArray[np.uint8]: ...
    @property
    def start_voxel(self) -> Tuple[int, int, int]: ...
    @property
    def goal_voxel(self) -> Tuple[int, int, int]: ...
    unknowns: int
    forbidden_voxels: int
    excluded_voxels: int
    report: SolveReport

class VolumePlanResult:
    """plan_volume's answer."""
    @property
    def path(self) -> npt.NDArray[np.float64]: ...  # read-only (N, 3) view, metres
    @property
    def reached_goal(self) -> bool: ...
    @property
    def trace(self) -> VolumeTrace: ...
    metrics: PathMetrics
    @property
    def report(self) -> SolveReport: ...
    @property
    def potential(self) -> VolumePotential: ...

class VolumePlanner:
    """ghpf.Planner in a volume: (x, y, z) metres, (i, j, k) voxels."""
    def __init__(
        self,
        p: VolumeLike,
        *,
        resolution: Optional[float] = None,
        origin: Optional[Tuple[float, float, float]] = None,
        setting: str = "neumann",
        gamma: float = 1.0,
        floor: float = 0.0,
        solver: str = "mg",
        tol: float = 1e-10,
        abs_tol: float = 0.0,
        max_iter: int = 0,
        step_cells: float = 0.25,
        min_step_cells: float = 0.015625,
        stall_cells: float = 6.0,
        goal_radius_cells: float = 1.0,
        objective: str = "harmonic",
        epsilon: float = 0.0,
    ) -> None: ...
    def set_start(self, start: Point3) -> None: ...
    def set_goal(self, goal: Point3) -> None: ...
    def update_cells(self, cells: npt.ArrayLike, values: npt.ArrayLike) -> None:
        """cells: (N, 3) integer (i, j, k); values: (N,) P in [0, 1]."""
    def update_box(self, lo: Tuple[int, int, int], hi: Tuple[int, int, int], value: float) -> None: ...
    def plan(self, progress: Progress = None) -> VolumePlanResult:
        """The session's own result (not a copy): the next plan() changes it."""
    @property
    def report(self) -> SessionReport: ...
    @property
    def map(self) -> npt.NDArray[np.float64]: ...  # read-only (nz, ny, nx) view

def load_volume(
    path: Union[str, PathLike],
    format: str = "auto",
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float, float]] = None,
) -> Volume:
    """MovingAI .3dmap, 3D .npy or VTK structured points."""

def solve_volume(
    p: VolumeLike,
    start: Optional[Point3],
    goal: Point3,
    *,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float, float]] = None,
    floor: float = 0.0,
    solver: str = "mg",
    tol: float = 1e-10,
    abs_tol: float = 0.0,
    max_iter: int = 0,
    progress: Progress = None,
    setting: str = "neumann",  # neumann | neumann-inflow | dirichlet (biharmonic is 2D only)
    gamma: float = 1.0,
    objective: str = "harmonic",  # or 'risk'
    epsilon: float = 0.0,
) -> VolumePotential: ...
def plan_volume(
    p: VolumeLike,
    start: Point3,
    goal: Point3,
    *,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float, float]] = None,
    floor: float = 0.0,
    solver: str = "mg",
    tol: float = 1e-10,
    abs_tol: float = 0.0,
    max_iter: int = 0,
    progress: Progress = None,
    step_cells: float = 0.25,
    min_step_cells: float = 0.015625,
    stall_cells: float = 6.0,
    goal_radius_cells: float = 1.0,
    setting: str = "neumann",
    gamma: float = 1.0,
    objective: str = "harmonic",
    epsilon: float = 0.0,
    fan: int = 0,
) -> VolumePlanResult: ...

# ---- baselines (`ghpf compare`): same maps, world points and metrics -------------------------

class BaselinePath:
    """A baseline planner's path, scored by evaluate_path as GHPF's is."""
    planner: str  # 'astar', 'dstar_lite', 'fmm1', 'fmm2'
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """Read-only (N, 2) view, (x, y) metres, start point to goal point."""
    @property
    def cells(self) -> npt.NDArray[np.int32]:
        """Read-only (M, 2) (i, j) of a grid path; (0, 2) for fast marching."""
    cost: float  # the planner's own cost, metres of risk (eq. 5)
    expanded: int  # cells expanded (A*, D* Lite: this call) or accepted (FMM)
    metrics: PathMetrics
    seconds: float

def astar(
    p: FitnessLike,
    start: Point,
    goal: Point,
    *,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
) -> BaselinePath:
    """Least-risk 8-connected cell path, no corner cutting; start/goal (x, y) metres."""

class DStarLite:
    """D* Lite: A*'s graph and costs, repaired incrementally after changes."""
    def __init__(
        self,
        p: FitnessLike,
        start: Point,
        goal: Point,
        *,
        resolution: Optional[float] = None,
        origin: Optional[Tuple[float, float]] = None,
    ) -> None: ...
    def plan(self) -> BaselinePath: ...
    def update_cells(self, cells: npt.ArrayLike, fitness: Union[float, npt.ArrayLike]) -> None:
        """cells: (K, 2) integer (i, j); fitness: P in [0, 1], one or K values."""
    def move_start(self, start: Point) -> None:
        """The robot is now at start, (x, y) metres."""
    @property
    def p(self) -> npt.NDArray[np.float64]: ...  # read-only (ny, nx) view of its current P
    @property
    def start(self) -> Tuple[float, float]: ...  # metres
    @property
    def goal(self) -> Tuple[float, float]: ...  # metres
    @property
    def start_cell(self) -> Tuple[int, int]: ...
    @property
    def goal_cell(self) -> Tuple[int, int]: ...

class TravelTimes:
    """Fast marching's T (|grad T| = 1/P): least risk to the goal point, metres."""
    @property
    def t(self) -> npt.NDArray[np.float64]: ...  # read-only (ny, nx) view, inf where unreached
    @property
    def known(self) -> npt.NDArray[np.bool_]: ...  # read-only (ny, nx): T final
    @property
    def goal_cell(self) -> Tuple[int, int]: ...
    @property
    def goal(self) -> Tuple[float, float]: ...  # metres
    @property
    def accepted(self) -> int: ...
    def geodesic(self, start: Point) -> npt.NDArray[np.float64]:
        """(N, 2) metres from start down T to the goal point."""

def fast_marching(
    p: FitnessLike,
    goal: Point,
    *,
    order: int = 2,
    exact_radius: float = 0.0,
    stop_at: Optional[Tuple[int, int]] = None,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
) -> TravelTimes:
    """T from every cell centre to goal ((x, y) metres); order 1 or 2; exact_radius metres."""

def fast_marching_path(
    p: FitnessLike,
    start: Point,
    goal: Point,
    *,
    order: int = 2,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
) -> BaselinePath:
    """March from the goal until the start is final, then the geodesic; .cost = T(start)."""

# ---- map tools (`ghpf map`): layers are float64 (ny, nx) arrays, NaN = unknown ---------------

def occupancy_to_p(occupancy: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """nav_msgs/OccupancyGrid -1..100 -> 1 - occ/100, NaN for -1."""

def costmap_to_p(cost: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """nav2 costs 0..255 -> 1 - cost/253, 0 for 253/254, NaN for 255."""

def fill_unknown(layer: npt.ArrayLike, unknown: float = 0.5) -> npt.NDArray[np.float64]:
    """NaN -> unknown, then checked to be a P in [0, 1]."""

def blur(
    layer: npt.ArrayLike, sigma: float, *, resolution: float = 1.0, times: int = 1
) -> npt.NDArray[np.float64]:
    """Gaussian blur, sigma metres on cells of resolution metres, mirrored edge."""

def combine(layers: Sequence[npt.ArrayLike]) -> npt.NDArray[np.float64]:
    """Cell-wise product of layers of one shape."""

def quantise(layer: npt.ArrayLike, threshold: float = 0.5) -> npt.NDArray[np.float64]:
    """P >= threshold -> 1, else 0; NaN stays NaN."""

def white_noise(
    shape: Tuple[int, int], seed: int, low: float = 0.0, high: float = 1.0
) -> npt.NDArray[np.float64]:
    """(ny, nx) uniforms on (low, high), as `ghpf map noise --seed`."""

def terrain_to_p(
    z: npt.ArrayLike,
    *,
    dx: float = 1.0,
    dy: Optional[float] = None,
    resolution: Optional[float] = None,
    s0: float = 0.25,
    s_max: float = 0.5,
    levels: int = 0,
) -> npt.NDArray[np.float64]:
    """Elevation (metres, cells dx by dy metres) -> P = exp(-(slope/s0)^2), 0 above s_max."""

class RiskLevels:
    """Cells at or above fractions of the largest risk (Fig. 19)."""
    @property
    def level(self) -> npt.NDArray[np.int32]: ...  # read-only (ny, nx) view
    @property
    def max_risk(self) -> float: ...
    @property
    def fractions(self) -> list[float]: ...
    @property
    def thresholds(self) -> list[float]: ...
    @property
    def area_share(self) -> list[float]: ...
    measure: str  # 'inverse' or 'complement'
    def shade(self) -> npt.NDArray[np.float64]: ...
    def path_share(self, path: npt.ArrayLike) -> list[float]:
        """Share of an (N, 2) path's length (metres) at or above each threshold."""

def risk_levels(
    p: FitnessLike,
    fractions: Sequence[float] = (0.85, 0.95),
    *,
    measure: str = "inverse",
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
) -> RiskLevels: ...

# ---- pictures (`ghpf plan --png`) --------------------------------------------------------------

def draw_plan(
    p: FitnessLike,
    plan: Union[PlanResult, Potential, None] = None,
    *,
    paths: Optional[Sequence[npt.ArrayLike]] = None,
    starts: Optional[npt.ArrayLike] = None,
    goals: Optional[npt.ArrayLike] = None,
    drift: Optional[npt.ArrayLike] = None,
    size: int = 1024,
    contours: int = 16,
    arrows: bool = True,
    colour: bool = True,
    resolution: Optional[float] = None,
    origin: Optional[Tuple[float, float]] = None,
) -> npt.NDArray[np.uint8]:
    """(H, W, 3) RGB, row 0 the north edge; the longest side is size pixels."""

def write_png(file: Union[str, PathLike], image: npt.ArrayLike) -> None:
    """(H, W, 3) uint8 RGB as a PNG, written atomically."""
