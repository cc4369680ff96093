"""pymunk world of one map: a round differential-drive robot and an optional scripted leader.

Timing: the controller decides at ``CONTROL_HZ`` = 10 Hz; each decision is held for
``SUBSTEPS`` = 5 physics steps of 20 ms. The robot is pulled by a kinematic control body through
a pivot and a gear joint whose forces are limited, so walls win against the drive and the robot
slides along them instead of sinking in (setting the body velocity directly sinks 7-17 cm).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from pyrelrl.extras import lazy
from pyrelrl.robot.geometry import WALL_HALF_THICKNESS
from pyrelrl.robot.maps import ROBOT_RADIUS, RobotMap, Task
from pyrelrl.robot.sensors import RayCaster, SensorReading, Sensors

# pymunk is the robot extra: imported when the first world is built (pyrelrl.extras).
pymunk = lazy("pymunk", "the robot domain")

CONTROL_HZ = 10
SUBSTEPS = 5
DT = 1.0 / (CONTROL_HZ * SUBSTEPS)
V_MAX = 0.6  # m/s, hard limit on commanded speed (either direction)
OMEGA_MAX = 1.5  # rad/s
ROBOT_MASS = 10.0
DRIVE_FORCE = 200.0  # N: 0.4 m/s within one 20 ms substep; 400 N let the robot sink 1 cm deeper
DRIVE_TORQUE = 100.0
LEADER_SPEED = 0.3  # m/s, below the experts' 0.4 so that a follower can catch up
LEADER_WAIT_M = 1.8  # the leader pauses while its follower is farther than this
STUCK_WINDOW = 30  # decisions (3 s) without progress while driving => stuck
ACTIONS = ("go_forward", "go_back", "turn_right", "turn_left")
# Fixed commands of the discrete actions; turns are in place, which is safe next to walls.
DISCRETE_COMMANDS: dict[str, tuple[float, float]] = {
    "go_forward": (0.3, 0.0),
    "go_back": (-0.2, 0.0),
    "turn_right": (0.0, -0.8),
    "turn_left": (0.0, 0.8),
}

_ROBOT_CAT = 0b01
_WORLD_CAT = 0b10


@dataclass
class StepInfo:
    """What happened during one control step."""

    hit: bool  # the robot touched a wall, obstacle or the leader
    stuck: bool  # driving for STUCK_WINDOW steps without moving
    broken: bool  # tunnelled: centre outside the map or inside a wall; the episode must end


class Leader:
    """A scripted robot moving along a polyline at constant speed, waiting for its follower."""

    def __init__(self, path: tuple[tuple[float, float], ...], speed: float = LEADER_SPEED):
        self.points = np.asarray(path, dtype=float)
        seg = np.diff(self.points, axis=0)
        self.cum = np.concatenate([[0.0], np.cumsum(np.hypot(seg[:, 0], seg[:, 1]))])
        self.length = float(self.cum[-1])
        self.speed = speed
        self.s = 0.0
        self.body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        self.body.position = tuple(self.points[0])
        self.shape = pymunk.Circle(self.body, ROBOT_RADIUS)
        self.shape.filter = pymunk.ShapeFilter(categories=_WORLD_CAT)

    @property
    def finished(self) -> bool:
        return self.s >= self.length - 1e-9

    def point_at(self, s: float) -> np.ndarray:
        s = min(max(s, 0.0), self.length)
        i = int(np.searchsorted(self.cum, s, side="right") - 1)
        i = min(i, len(self.points) - 2)
        seg_len = self.cum[i + 1] - self.cum[i]
        f = 0.0 if seg_len <= 0 else (s - self.cum[i]) / seg_len
        return self.points[i] + f * (self.points[i + 1] - self.points[i])

    def advance(self, dt: float, wait: bool) -> None:
        """Set the kinematic velocity that brings the body to its next arc-length position."""
        if not wait:
            self.s = min(self.s + self.speed * dt, self.length)
        target = self.point_at(self.s)
        pos = np.array(self.body.position)
        vel = (target - pos) / dt
        self.body.velocity = (float(vel[0]), float(vel[1]))
        if np.hypot(*vel) > 1e-6:
            self.body.angle = math.atan2(vel[1], vel[0])

    @property
    def position(self) -> tuple[float, float]:
        p = self.body.position
        return (float(p.x), float(p.y))


class World:
    """Physics, sensors and bookkeeping for one episode at a time (call :meth:`reset`)."""

    def __init__(
        self,
        robot_map: RobotMap,
        sensor_noise: bool = True,
        leader_wait_m: float | None = LEADER_WAIT_M,
    ):
        self.map = robot_map
        self.caster = RayCaster(robot_map.walls, robot_map.obstacles)
        self.sensor_noise = sensor_noise
        self.leader_wait_m = leader_wait_m
        self.task: Task | None = None
        self.reset(robot_map.tasks[0], seed=0)

    def reset(self, task: Task, seed: int = 0) -> None:
        """Start an episode of ``task``; sensor noise comes from a Generator seeded by ``seed``."""
        self.task = task
        self.rng = np.random.default_rng(seed)
        self.sensors = Sensors(self.caster, self.rng if self.sensor_noise else None)
        space = pymunk.Space()
        space.collision_slop = 0.001
        space.iterations = 20
        wf = pymunk.ShapeFilter(categories=_WORLD_CAT)
        for x1, y1, x2, y2 in self.map.walls:
            s = pymunk.Segment(space.static_body, (x1, y1), (x2, y2), WALL_HALF_THICKNESS)
            s.friction = 0.2
            s.filter = wf
            space.add(s)
        for x, y, r in self.map.obstacles:
            c = pymunk.Circle(space.static_body, r, (x, y))
            c.friction = 0.2
            c.filter = wf
            space.add(c)
        body = pymunk.Body(ROBOT_MASS, pymunk.moment_for_circle(ROBOT_MASS, 0, ROBOT_RADIUS))
        body.position = task.start[:2]
        body.angle = math.radians(task.start[2])
        shape = pymunk.Circle(body, ROBOT_RADIUS)
        shape.friction = 0.2
        shape.filter = pymunk.ShapeFilter(categories=_ROBOT_CAT)
        control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        control.position = body.position
        pivot = pymunk.PivotJoint(control, body, (0, 0), (0, 0))
        pivot.max_bias = 0.0  # velocity coupling only: no position correction to fight walls
        pivot.max_force = DRIVE_FORCE
        gear = pymunk.GearJoint(control, body, 0.0, 1.0)
        gear.max_bias = 0.0
        gear.max_force = DRIVE_TORQUE
        space.add(body, shape, control, pivot, gear)
        self.leader: Leader | None = None
        if task.kind == "follow" and task.leader is not None:
            self.leader = Leader(task.leader)
            space.add(self.leader.body, self.leader.shape)
        self.space, self.body, self.shape, self.control = space, body, shape, control
        self.steps = 0
        self.time_s = 0.0
        self._recent: deque[tuple[float, float, float, bool]] = deque(maxlen=STUCK_WINDOW + 1)
        self._recent.append((*self.pose, False))
        self._last_xy = self.pose[:2]

    @property
    def pose(self) -> tuple[float, float, float]:
        """(x, y, theta) with theta in radians, wrapped to [-pi, pi)."""
        p = self.body.position
        th = (self.body.angle + math.pi) % (2 * math.pi) - math.pi
        return (float(p.x), float(p.y), th)

    def leader_circles(self) -> np.ndarray | None:
        if self.leader is None:
            return None
        lx, ly = self.leader.position
        return np.array([[lx, ly, ROBOT_RADIUS]])

    def sense(self) -> SensorReading:
        """Laser and sonar readings at the current pose (the leader is visible to both)."""
        x, y, th = self.pose
        return self.sensors.read(x, y, th, self.leader_circles())

    def clearance(self) -> float:
        """Gap between the robot's surface and the nearest wall or obstacle (leader excluded)."""
        x, y, _ = self.pose
        return float(self.map.clearance(np.array([[x, y]]))[0]) - ROBOT_RADIUS

    def step(self, v: float, omega: float) -> StepInfo:
        """Hold command (v m/s, omega rad/s) for one control period."""
        v = float(np.clip(v, -V_MAX, V_MAX)) if math.isfinite(v) else 0.0
        omega = float(np.clip(omega, -OMEGA_MAX, OMEGA_MAX)) if math.isfinite(omega) else 0.0
        hit = False
        wait = False
        if self.leader is not None and self.leader_wait_m is not None:
            lx, ly = self.leader.position
            x, y, _ = self.pose
            wait = math.hypot(lx - x, ly - y) > self.leader_wait_m
        for _ in range(SUBSTEPS):
            th = self.body.angle
            self.control.position = self.body.position
            self.control.velocity = (v * math.cos(th), v * math.sin(th))
            self.control.angular_velocity = omega
            if self.leader is not None:
                self.leader.advance(DT, wait)
            self.space.step(DT)
            hit = hit or _touching(self.body)
        self.steps += 1
        self.time_s = self.steps / CONTROL_HZ
        x, y, th = self.pose
        driving = abs(v) > 0.05
        self._recent.append((x, y, th, driving))
        stuck = False
        if len(self._recent) > STUCK_WINDOW and all(r[3] for r in list(self._recent)[1:]):
            x0, y0, _, _ = self._recent[0]
            stuck = math.hypot(x - x0, y - y0) < 0.05
        w, h = self.map.size
        inside = 0.0 <= x <= w and 0.0 <= y <= h and math.isfinite(x) and math.isfinite(y)
        px, py = self._last_xy
        self._last_xy = (x, y)
        broken = (
            not inside
            or self.clearance() < -ROBOT_RADIUS
            or _crosses_wall(px, py, x, y, self.map.walls)
        )
        return StepInfo(hit, stuck, broken)


def _touching(body: pymunk.Body) -> bool:
    """Whether the body had at least one contact in the last physics step."""
    found: list[bool] = []
    body.each_arbiter(lambda _arb: found.append(True))
    return bool(found)


def _crosses_wall(x0: float, y0: float, x1: float, y1: float, walls: np.ndarray) -> bool:
    """Whether the move (x0, y0) -> (x1, y1) crosses a wall's centre line (tunnelling)."""
    if len(walls) == 0 or (x0 == x1 and y0 == y1):
        return False
    ax, ay, bx, by = walls[:, 0], walls[:, 1], walls[:, 2], walls[:, 3]
    dx, dy = x1 - x0, y1 - y0
    ex, ey = bx - ax, by - ay
    den = dx * ey - dy * ex
    with np.errstate(divide="ignore", invalid="ignore"):
        t = ((ax - x0) * ey - (ay - y0) * ex) / den
        u = ((ax - x0) * dy - (ay - y0) * dx) / den
    return bool(np.any((np.abs(den) > 1e-12) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)))
