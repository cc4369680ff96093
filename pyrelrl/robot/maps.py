"""Map files (TOML): walls, obstacles, tasks and labelled place regions, strictly validated.

Format (metres, degrees)::

    name = "map1"
    size_m = [15.0, 8.0]
    walls = [[x1, y1, x2, y2], ...]          # wall centre lines; walls are 0.1 m thick
    obstacles = [[x, y, radius], ...]        # round obstacles
    [[task]]
    kind = "navigate"                        # or "follow"
    start = [x, y, heading_deg]
    goal = [x, y]                            # navigate only
    leader = [[x, y], ...]                   # follow only: the leader's path, >= 2 points
    [[region]]                               # optional ground truth for the place classifier
    kind = "in_corridor"                     # in_room | in_door | in_corridor | in_intersection
    rect = [x0, y0, x1, y1]

Regions may overlap: the first region (in file order) containing a point labels it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.config import read_toml
from pyrelrl.errors import ConfigError
from pyrelrl.paths import domain_dir
from pyrelrl.robot.geometry import clearance

ROBOT_RADIUS = 0.25
PLACES = ("in_room", "in_door", "in_corridor", "in_intersection")
TASK_KINDS = ("navigate", "follow")


@dataclass(frozen=True)
class Task:
    """One navigation or following task; heading in degrees as in the file."""

    kind: str
    start: tuple[float, float, float]
    goal: tuple[float, float] | None = None
    leader: tuple[tuple[float, float], ...] | None = None

    @property
    def target(self) -> tuple[float, float]:
        """Where the robot must end: the goal, or the leader's last waypoint."""
        if self.kind == "navigate":
            assert self.goal is not None
            return self.goal
        assert self.leader is not None
        return self.leader[-1]


@dataclass(frozen=True)
class Region:
    """An axis-aligned rectangle labelled with a place."""

    kind: str
    rect: tuple[float, float, float, float]

    def contains(self, x: float, y: float) -> bool:
        x0, y0, x1, y1 = self.rect
        return x0 <= x <= x1 and y0 <= y <= y1


@dataclass(frozen=True)
class RobotMap:
    """A loaded map; ``walls`` is (W, 4) and ``obstacles`` (O, 3), both float arrays."""

    name: str
    size: tuple[float, float]
    walls: np.ndarray
    obstacles: np.ndarray
    tasks: tuple[Task, ...]
    regions: tuple[Region, ...] = ()
    path: str | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    def place_at(self, x: float, y: float) -> str | None:
        """Ground-truth place label at a point, or None outside every region."""
        for r in self.regions:
            if r.contains(x, y):
                return r.kind
        return None

    def clearance(self, points: np.ndarray) -> np.ndarray:
        """Distance from points (P, 2) to the nearest wall/obstacle surface."""
        return clearance(points, self.walls, self.obstacles)


def map_path(name: str) -> Path:
    """Path of a shipped map (``map1``, ``map2``, ``map3``)."""
    return domain_dir("robot") / "maps" / f"{name}.toml"


def load_map(path_or_name: str | Path) -> RobotMap:
    """Load and validate a map file; a bare name such as ``"map1"`` means a shipped map."""
    p = Path(path_or_name)
    if not p.suffix and not p.exists():
        p = map_path(str(path_or_name))
    return parse_map(read_toml(p, "map"), p)


def _num(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _vec(v: Any, n: int, key: str, path: Path) -> tuple[float, ...]:
    if not isinstance(v, list) or len(v) != n or not all(_num(x) for x in v):
        raise ConfigError(f"{key}: expected a list of {n} finite numbers, got {v!r}", path)
    return tuple(float(x) for x in v)


def _vec_list(v: Any, n: int, key: str, path: Path) -> list[tuple[float, ...]]:
    if not isinstance(v, list):
        raise ConfigError(f"{key}: expected a list of [{n} numbers] entries", path)
    return [_vec(x, n, f"{key}[{i}]", path) for i, x in enumerate(v)]


def _check_keys(d: dict[str, Any], allowed: set[str], required: set[str], where: str, path: Path):
    for k in d:
        if k not in allowed:
            raise ConfigError(f"{where}unknown key {k!r} (allowed: {sorted(allowed)})", path)
    for k in sorted(required):
        if k not in d:
            raise ConfigError(f"{where}missing key {k!r}", path)


def _check_free(
    xy: tuple[float, float], size: tuple[float, float], walls, obstacles, key: str, path: Path
):
    x, y = xy
    if not (
        ROBOT_RADIUS <= x <= size[0] - ROBOT_RADIUS and ROBOT_RADIUS <= y <= size[1] - ROBOT_RADIUS
    ):
        raise ConfigError(f"{key}: point ({x}, {y}) is outside the map {size}", path)
    c = float(clearance(np.array([xy]), walls, obstacles)[0])
    if c < ROBOT_RADIUS:
        raise ConfigError(
            f"{key}: robot at ({x}, {y}) would overlap a wall or obstacle (clearance {c:.3f} m)",
            path,
        )


def parse_map(data: dict[str, Any], path: str | Path = "<map>") -> RobotMap:
    """Validate a parsed TOML table and build a :class:`RobotMap`."""
    path = Path(path)
    _check_keys(
        data,
        {"name", "size_m", "walls", "obstacles", "task", "region"},
        {"name", "size_m", "walls", "task"},
        "",
        path,
    )
    if not isinstance(data["name"], str) or not data["name"]:
        raise ConfigError("name: expected a non-empty string", path)
    size = _vec(data["size_m"], 2, "size_m", path)
    if size[0] <= 0 or size[1] <= 0:
        raise ConfigError(f"size_m: must be positive, got {size}", path)
    walls = np.array(_vec_list(data["walls"], 4, "walls", path), dtype=float).reshape(-1, 4)
    obstacles = np.array(
        _vec_list(data.get("obstacles", []), 3, "obstacles", path), dtype=float
    ).reshape(-1, 3)
    for i, o in enumerate(obstacles):
        if o[2] <= 0:
            raise ConfigError(f"obstacles[{i}]: radius must be positive", path)
    raw_tasks = data["task"]
    if not isinstance(raw_tasks, list) or not raw_tasks:
        raise ConfigError("task: expected at least one [[task]] table", path)
    tasks = []
    for i, t in enumerate(raw_tasks):
        where = f"task[{i}]: "
        if not isinstance(t, dict):
            raise ConfigError(f"{where}expected a table", path)
        _check_keys(t, {"kind", "start", "goal", "leader"}, {"kind", "start"}, where, path)
        kind = t["kind"]
        if kind not in TASK_KINDS:
            raise ConfigError(f"{where}kind: expected one of {TASK_KINDS}, got {kind!r}", path)
        start = _vec(t["start"], 3, f"task[{i}].start", path)
        _check_free(start[:2], size, walls, obstacles, f"task[{i}].start", path)
        goal = leader = None
        if kind == "navigate":
            if "leader" in t:
                raise ConfigError(f"{where}leader: only allowed for follow tasks", path)
            if "goal" not in t:
                raise ConfigError(f"{where}missing key 'goal' (navigate task)", path)
            goal = _vec(t["goal"], 2, f"task[{i}].goal", path)
            _check_free(goal, size, walls, obstacles, f"task[{i}].goal", path)
        else:
            if "goal" in t:
                raise ConfigError(f"{where}goal: not allowed for follow tasks (use leader)", path)
            if "leader" not in t:
                raise ConfigError(f"{where}missing key 'leader' (follow task needs a path)", path)
            pts = _vec_list(t["leader"], 2, f"task[{i}].leader", path)
            if len(pts) < 2:
                raise ConfigError(f"{where}leader: needs at least 2 waypoints", path)
            for j, q in enumerate(pts):
                _check_free(q, size, walls, obstacles, f"task[{i}].leader[{j}]", path)
            leader = tuple((q[0], q[1]) for q in pts)
        tasks.append(Task(kind, (start[0], start[1], start[2]), goal, leader))  # type: ignore[arg-type]
    regions = []
    raw_regions = data.get("region", [])
    if not isinstance(raw_regions, list):
        raise ConfigError("region: expected [[region]] tables", path)
    for i, r in enumerate(raw_regions):
        where = f"region[{i}]: "
        if not isinstance(r, dict):
            raise ConfigError(f"{where}expected a table", path)
        _check_keys(r, {"kind", "rect"}, {"kind", "rect"}, where, path)
        if r["kind"] not in PLACES:
            raise ConfigError(f"{where}kind: expected one of {PLACES}, got {r['kind']!r}", path)
        rect = _vec(r["rect"], 4, f"region[{i}].rect", path)
        if rect[2] <= rect[0] or rect[3] <= rect[1]:
            raise ConfigError(f"{where}rect: need x0 < x1 and y0 < y1", path)
        regions.append(Region(r["kind"], rect))  # type: ignore[arg-type]
    return RobotMap(data["name"], size, walls, obstacles, tuple(tasks), tuple(regions), str(path))
