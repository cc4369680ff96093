"""State terms of the robot domain: the numbers of one decision and the ground term for
``domains/robot/rules.pl``.

The state term (see that file's header)::

    robot(Place, goal(A, D), route(A, D), Leader, free(Ahead, Left, Right),
          [door(A, D)], [wall(A, D, Length)], [corner(A, D)], [obstacle(A, D)])

``route`` is the next point of the global route (:mod:`pyrelrl.robot.route`): for navigation
the grid planner's path on the map (the robot knows the map and its pose, as with the
chapter's localisation), for following the trail the leader left. Deviation from the
chapter, documented: the relational policy steers by that route point, while the chapter's
``goal_position`` (the goal itself, or the leader) stays in the state and in the
``chapter_*`` kinds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from pyrelrl.engine import Term
from pyrelrl.robot.features import relative
from pyrelrl.robot.landmarks import Landmarks, extract
from pyrelrl.robot.maps import PLACES, Task, load_map
from pyrelrl.robot.places import default_classifier, sample_poses
from pyrelrl.robot.sensors import LASER_ANGLES_DEG, LASER_RANGE, RayCaster, Sensors

KINDS = ("navigate", "follow", "chapter_navigate", "chapter_follow")
LANE_HALF_WIDTH = 0.28  # m: robot radius 0.25 + 3 cm
SIDE_CAP = 3.0  # m: free ranges are capped here in the state term

_RAD = np.radians(LASER_ANGLES_DEG)
_COS, _SIN = np.cos(_RAD), np.sin(_RAD)
# The side sectors as slices (the rays run from -90 to 90 degrees): cheaper than masks.
_LEFT = slice(int(np.argmax(LASER_ANGLES_DEG >= 45.0)), len(LASER_ANGLES_DEG))
_RIGHT = slice(0, int(np.argmax(LASER_ANGLES_DEG > -45.0)))


def task_kind(kind: str) -> str:
    """The task kind (navigate/follow) a feature kind learns."""
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}; expected one of {KINDS}")
    return "follow" if kind.endswith("follow") else "navigate"


def free_ranges(laser: np.ndarray) -> tuple[float, float, float]:
    """(ahead, left, right): free range along the robot-wide lane ahead, nearest range on
    the left (45..90 deg) and right (-90..-45 deg), each capped at ``SIDE_CAP``."""
    r = np.asarray(laser, dtype=float)
    x, y = r * _COS, r * _SIN
    lane = x[(np.abs(y) < LANE_HALF_WIDTH) & (x > 0) & (r < LASER_RANGE - 0.05)]
    # a[a.argmin()] is a.min() without the wrapper's overhead
    ahead = float(lane[lane.argmin()]) if len(lane) else SIDE_CAP
    left, right = r[_LEFT], r[_RIGHT]
    return (
        min(ahead, SIDE_CAP),
        min(float(left[left.argmin()]), SIDE_CAP),
        min(float(right[right.argmin()]), SIDE_CAP),
    )


@dataclass(frozen=True)
class Snapshot:
    """The numbers behind one state term (also the LWR features)."""

    place: str
    goal: tuple[float, float]  # angle deg, distance m (goal or leader)
    route: tuple[float, float]
    leader: tuple[float, float, bool] | None
    free: tuple[float, float, float]

    def lwr_features(self) -> list[float]:
        """The values of :data:`pyrelrl.robot.lwr.LWR_FEATURES`."""
        gap = self.leader[1] if self.leader is not None else 0.0
        return [*self.route, gap]


def snapshot(
    pose: tuple[float, float, float],
    laser: np.ndarray,
    place: str | None,
    task: Task,
    route_point: tuple[float, float],
    leader: tuple[float, float] | None,
    leader_finished: bool,
) -> Snapshot:
    """Relative geometry of one decision."""
    if place is None:
        raise ValueError("the robot state needs a place (give the run a place classifier)")
    if task.kind == "navigate":
        assert task.goal is not None
        goal = relative(pose, task.goal)
        lead = None
    else:
        if leader is None:
            raise ValueError("a follow task needs the leader's position")
        goal = relative(pose, leader)
        lead = (goal[0], goal[1], bool(leader_finished))
    return Snapshot(place, goal, relative(pose, route_point), lead, free_ranges(laser))


def _landmark_terms(
    lms: Landmarks,
) -> tuple[tuple[Term, ...], tuple[Term, ...], tuple[Term, ...], tuple[Term, ...]]:
    # Term.from_args: the arguments are floats and tuples already, so skip Term's freezing pass
    # (the same terms, well under half the cost).
    raw = Term.from_args
    doors = tuple(raw("door", (float(d.angle), float(d.distance))) for d in lms.doors)
    walls = tuple(
        raw("wall", (float(w.angle), float(w.distance), float(w.length))) for w in lms.walls
    )
    corners = tuple(raw("corner", (float(c.angle), float(c.distance))) for c in lms.corners)
    obst = tuple(raw("obstacle", (float(o.angle), float(o.distance))) for o in lms.obstacles)
    return doors, walls, corners, obst


def state_term(snap: Snapshot, lms: Landmarks) -> Term:
    """The ground state term of rules.pl from a snapshot and the landmarks."""
    if snap.place not in PLACES:
        raise ValueError(f"unknown place {snap.place!r}")
    raw = Term.from_args
    leader: Any = "none"
    if snap.leader is not None:
        a, d, fin = snap.leader
        leader = raw("leader", (float(a), float(d), "true" if fin else "false"))
    doors, walls, corners, obst = _landmark_terms(lms)
    return raw(
        "robot",
        (
            snap.place,
            raw("goal", (float(snap.goal[0]), float(snap.goal[1]))),
            raw("route", (float(snap.route[0]), float(snap.route[1]))),
            leader,
            raw("free", tuple(float(v) for v in snap.free)),
            doors,
            walls,
            corners,
            obst,
        ),
    )


def sample_states(kind: str, n: int, seed: int) -> list[Term]:
    """``n`` state terms of random poses on the training map (map1) for ``kind``: robot,
    goal (or leader) and route point placed at random in free space, real sensor readings
    and landmarks, the place classifier's place (``pyrelrl check``)."""
    m = load_map("map1")
    rng = np.random.default_rng(seed)
    sensors = Sensors(RayCaster(m.walls, m.obstacles), rng)
    clf = default_classifier()
    tk = task_kind(kind)
    per = max(1, -(-n // len(PLACES)))
    poses = np.concatenate([sample_poses(m, p, per, rng) for p in PLACES])
    rng.shuffle(poses)
    targets = np.concatenate([sample_poses(m, p, per, rng) for p in PLACES])
    out = []
    for i in range(n):
        x, y, th = poses[i % len(poses)]
        gx, gy, _ = targets[int(rng.integers(len(targets)))]
        leader = None
        if tk == "follow":
            ang = th + rng.uniform(-np.pi, np.pi)
            dist = rng.uniform(0.3, 2.5)
            leader = (x + dist * math.cos(ang), y + dist * math.sin(ang))
            task = Task("follow", (x, y, math.degrees(th)), None, ((x, y), leader))
        else:
            task = Task("navigate", (x, y, math.degrees(th)), (float(gx), float(gy)))
        rd = sensors.read(x, y, th, None if leader is None else np.array([[*leader, 0.25]]))
        ra = th + rng.uniform(-np.pi, np.pi)
        rdist = rng.uniform(0.05, 0.8)
        point = (x + rdist * math.cos(ra), y + rdist * math.sin(ra))
        snap = snapshot(
            (float(x), float(y), float(th)),
            rd.laser,
            clf.predict(rd.laser, rd.sonar),
            task,
            point,
            leader,
            bool(rng.random() < 0.1),
        )
        out.append(state_term(snap, extract(rd.laser, rd.sonar)))
    return out
