"""Relational glue of the robot domain: state terms, the environment, teachers, BC frames.

The state term handed to ``domains/robot/rules.pl`` is (see that file's header)::

    robot(Place, goal(A, D), route(A, D), Leader, free(Ahead, Left, Right),
          [door(A, D)], [wall(A, D, Length)], [corner(A, D)], [obstacle(A, D)])

``route`` is the next point of the global route, ``ROUTE_LOOKAHEAD`` m ahead along it: for
navigation the grid planner's path on the map (the robot knows the map and its pose, as with
the chapter's localisation), for following the trail the leader left. Deviation from the
chapter, documented: the relational policy steers by that route point, while the chapter's
``goal_position`` (the goal itself, or the leader) stays in the state and in the
``chapter_*`` kinds.

Rewards (:class:`RobotEnv`): +100 at the goal (navigate within 0.5 m; follow: leader finished
and within 1.6 m), -20 on touching anything (the episode then ends during training), and 0
otherwise as in the chapter, *plus* (deviation, documented) a progress reward of
``PROGRESS_GAIN`` per metre gained along the route and a step cost ``STEP_COST``: with the
chapter's sparse reward alone a tiny step cost lets the agent spin in place
(docs/calibration.md, "Robot probe").
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Term, t
from pyrelrl.learn import Frame, LWRDatabase, Transition
from pyrelrl.robot.experts import _densify, discrete_action
from pyrelrl.robot.features import relative
from pyrelrl.robot.landmarks import Landmarks, extract
from pyrelrl.robot.maps import PLACES, RobotMap, Task, load_map
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.places import PlaceClassifier, default_classifier, sample_poses
from pyrelrl.robot.planner import GridPlanner
from pyrelrl.robot.run import FOLLOW_END_M, FOLLOW_GRACE_S, FOLLOW_LOST_M, GOAL_RADIUS
from pyrelrl.robot.sensors import LASER_ANGLES_DEG, LASER_RANGE, RayCaster, Sensors
from pyrelrl.robot.traces import Trace
from pyrelrl.robot.world import DISCRETE_COMMANDS, World

ROUTE_LOOKAHEAD = 0.6  # m, as the reference expert's pure pursuit
REPLAN_DEVIATION = 0.8  # m off the route => plan again (navigate)
LANE_HALF_WIDTH = 0.28  # m: robot radius 0.25 + 3 cm
SIDE_CAP = 3.0  # m: free ranges are capped here in the state term
BLOCKED_M = 0.45  # m: free_ahead(blocked) below this in rules.pl; the teacher never drives on
FRONT_HALF_DEG = 22.5  # half width of the front sector of rules.pl
PROGRESS_GAIN = 10.0  # reward per metre gained along the route (deviation, see docstring)
STEP_COST = 0.1  # reward per decision (deviation)
HIT_REWARD = -20.0
GOAL_REWARD = 100.0
MAX_STEPS = 1500
KINDS = ("navigate", "follow", "chapter_navigate", "chapter_follow")
# LWR features: what the experts' commands are functions of (pure pursuit on the route
# point, speed from the leader gap). The free ranges are left out: no expert looks at them,
# and at a 0.3 m bandwidth they only split the neighbourhoods by wall geometry.
LWR_FEATURES = ("route_angle", "route_dist", "gap")
LWR_SCALE = (15.0, 0.3, 0.3)

_RAD = np.radians(LASER_ANGLES_DEG)
_COS, _SIN = np.cos(_RAD), np.sin(_RAD)
_LEFT = (LASER_ANGLES_DEG >= 45.0) & (LASER_ANGLES_DEG <= 90.0)
_RIGHT = (LASER_ANGLES_DEG <= -45.0) & (LASER_ANGLES_DEG >= -90.0)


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
    lane = (np.abs(y) < LANE_HALF_WIDTH) & (x > 0) & (r < LASER_RANGE - 0.05)
    ahead = float(x[lane].min()) if lane.any() else SIDE_CAP
    return (
        min(ahead, SIDE_CAP),
        min(float(r[_LEFT].min()), SIDE_CAP),
        min(float(r[_RIGHT].min()), SIDE_CAP),
    )


class Route:
    """A polyline followed with a forward-only progress index; gives the route point."""

    def __init__(self, points: Iterable[tuple[float, float]], lookahead: float = ROUTE_LOOKAHEAD):
        self.path = _densify(np.asarray(list(points), dtype=float).reshape(-1, 2))
        self.lookahead = lookahead
        self.idx = 0
        self.progress_m = 0.0

    def extend(self, point: tuple[float, float]) -> None:
        """Append a point (the leader's new position) if it moved more than 5 cm."""
        last = self.path[-1]
        if math.hypot(point[0] - last[0], point[1] - last[1]) > 0.05:
            seg = np.vstack([self.path[-1:], np.asarray(point, dtype=float)[None]])
            self.path = np.vstack([self.path, _densify(seg)[1:]])

    def deviation(self, x: float, y: float) -> float:
        d = np.hypot(self.path[self.idx :, 0] - x, self.path[self.idx :, 1] - y)
        return float(d.min())

    def update(self, x: float, y: float) -> tuple[float, float]:
        """Advance the index to the nearest point ahead and return the route point."""
        p = self.path
        window = p[self.idx : self.idx + 40]
        d = np.hypot(window[:, 0] - x, window[:, 1] - y)
        step = int(np.argmin(d))
        if step:
            seg = np.hypot(*np.diff(p[self.idx : self.idx + step + 1], axis=0).T)
            self.progress_m += float(seg.sum())
        self.idx += step
        rest = p[self.idx :]
        dr = np.hypot(rest[:, 0] - x, rest[:, 1] - y)
        far = np.flatnonzero(dr >= self.lookahead)
        q = rest[far[0]] if len(far) else rest[-1]
        return (float(q[0]), float(q[1]))


class RouteTracker:
    """The route of one task: planned (navigate, re-planned when far off) or the leader's
    trail (follow). Call :meth:`update` once per decision."""

    def __init__(self, task: Task, planner: GridPlanner | None):
        self.task = task
        self.planner = planner
        if task.kind == "navigate":
            assert task.goal is not None and planner is not None
            self.route = Route(self._plan(task.start[:2]))
        else:
            self.route = Route([task.start[:2]])
        self.point = task.start[:2]
        self.progress_m = 0.0

    def _plan(self, start: tuple[float, float]) -> list[tuple[float, float]]:
        assert self.task.goal is not None and self.planner is not None
        path = self.planner.plan(start, self.task.goal)
        return path if path else [start, self.task.goal]

    def update(
        self, pose: tuple[float, float, float], leader: tuple[float, float] | None
    ) -> tuple[float, float]:
        x, y, _ = pose
        if self.task.kind == "navigate":
            if self.route.deviation(x, y) > REPLAN_DEVIATION:
                done = self.route.progress_m
                self.route = Route(self._plan((x, y)))
                self.route.progress_m = done
        elif leader is not None:
            self.route.extend(leader)
        self.point = self.route.update(x, y)
        self.progress_m = self.route.progress_m
        return self.point


def _lm_terms(lms: Landmarks) -> tuple[list[Term], list[Term], list[Term], list[Term]]:
    doors = [t("door", float(d.angle), float(d.distance)) for d in lms.doors]
    walls = [t("wall", float(w.angle), float(w.distance), float(w.length)) for w in lms.walls]
    corners = [t("corner", float(c.angle), float(c.distance)) for c in lms.corners]
    obst = [t("obstacle", float(o.angle), float(o.distance)) for o in lms.obstacles]
    return doors, walls, corners, obst


@dataclass(frozen=True)
class Snapshot:
    """The numbers behind one state term (also the LWR features)."""

    place: str
    goal: tuple[float, float]  # angle deg, distance m (goal or leader)
    route: tuple[float, float]
    leader: tuple[float, float, bool] | None
    free: tuple[float, float, float]

    def lwr_features(self) -> list[float]:
        """The values of :data:`LWR_FEATURES`."""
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


def state_term(snap: Snapshot, lms: Landmarks) -> Term:
    """The ground state term of rules.pl from a snapshot and the landmarks."""
    if snap.place not in PLACES:
        raise ValueError(f"unknown place {snap.place!r}")
    leader: Any = "none"
    if snap.leader is not None:
        a, d, fin = snap.leader
        leader = t("leader", float(a), float(d), "true" if fin else "false")
    doors, walls, corners, obst = _lm_terms(lms)
    return t(
        "robot",
        snap.place,
        t("goal", float(snap.goal[0]), float(snap.goal[1])),
        t("route", float(snap.route[0]), float(snap.route[1])),
        leader,
        t("free", *(float(v) for v in snap.free)),
        doors,
        walls,
        corners,
        obst,
    )


def observe(obs: Observation, tracker: RouteTracker) -> tuple[Snapshot, Term]:
    """Snapshot and state term of an :class:`Observation` (advances the route tracker)."""
    point = tracker.update(obs.pose, obs.leader)
    snap = snapshot(
        obs.pose, obs.laser, obs.place, obs.task, point, obs.leader, obs.leader_finished
    )
    return snap, state_term(snap, obs.landmarks)


def route_action(snap: Snapshot) -> str:
    """The scripted teacher's discrete action: pure pursuit on the route point (as the
    planner expert), backing off when the leader is too close, and never driving into a
    blocked lane (:func:`blocked_turn`)."""
    if snap.leader is not None and snap.leader[1] < 0.7:
        return "go_back"
    if snap.free[0] < BLOCKED_M:
        return blocked_turn(snap)
    err = math.radians(snap.route[0])
    if abs(err) > 0.9:
        return "turn_left" if err > 0 else "turn_right"
    v = 0.4 * (1.0 - 0.5 * abs(err) / 0.9)
    omega = 2.0 * v * math.sin(err) / max(snap.route[1], 1e-6)
    return discrete_action(v, float(np.clip(omega, -1.0, 1.0)))


def blocked_turn(snap: Snapshot) -> str:
    """The teacher's answer when the lane ahead is blocked: turn in place (always safe for a
    round robot) towards the route point when it lies outside the front sector, otherwise
    away from the nearer side.

    The experts never reach a blocked lane, so the teacher is asked there; pure pursuit
    alone would answer go_forward whenever the route point is roughly ahead and push the
    robot into the wall end next to a door (the map2/map3 failures of issue 5).
    """
    a = snap.route[0] - 360.0 * round(snap.route[0] / 360.0)
    if a >= FRONT_HALF_DEG or a < -FRONT_HALF_DEG:  # rules.pl's front is [-22.5, 22.5)
        return "turn_left" if a > 0 else "turn_right"
    _, left, right = snap.free
    return "turn_right" if left < right else "turn_left"


# ---------------------------------------------------------------------------------------
# Environment


class RobotEnv:
    """A :class:`~pyrelrl.learn.loop.RelationalEnv` over :class:`World`: one task of the
    map per episode (chosen by the episode seed), one decision per control step (10 Hz),
    discrete commands of :data:`DISCRETE_COMMANDS`."""

    def __init__(
        self,
        robot_map: RobotMap,
        kind: str = "navigate",
        *,
        classifier: PlaceClassifier | None = None,
        tasks: list[int] | None = None,
        max_steps: int = MAX_STEPS,
        end_on_hit: bool = True,
    ):
        self.map = robot_map
        self.kind = kind
        self.kinds = (kind,)
        self.task_kind = task_kind(kind)
        self.task_ids = (
            tasks
            if tasks is not None
            else [i for i, tk in enumerate(robot_map.tasks) if tk.kind == self.task_kind]
        )
        if not self.task_ids:
            raise ValueError(f"map {robot_map.name} has no {self.task_kind} task")
        self.world = World(robot_map)
        self.planner = GridPlanner(robot_map)
        self.classifier = classifier or default_classifier()
        self.max_steps = max_steps
        self.end_on_hit = end_on_hit
        self.snap: Snapshot | None = None
        self.obs: Observation | None = None

    def _observe(self) -> Term:
        w = self.world
        reading = w.sense()
        leader = w.leader.position if w.leader is not None else None
        assert self.task is not None
        self.obs = Observation(
            w.steps,
            w.time_s,
            w.pose,
            reading.laser,
            reading.sonar,
            self.task,
            leader,
            w.leader.finished if w.leader is not None else False,
            self.classifier,
        )
        self.snap, term = observe(self.obs, self.tracker)
        return term

    def reset(self, *, seed: int | None = None) -> tuple[Term, dict[str, Any]]:
        seed = 0 if seed is None else int(seed)
        self.task_index = self.task_ids[seed % len(self.task_ids)]
        self.task = self.map.tasks[self.task_index]
        self.world.reset(self.task, seed)
        self.tracker = RouteTracker(self.task, self.planner)
        self.was_hit = False
        return self._observe(), {"task": self.task_index}

    def step(self, actions: Mapping[str, Any]) -> tuple[Term, float, bool, bool, dict[str, Any]]:
        action = actions[self.kind]
        v, omega = DISCRETE_COMMANDS[str(action)]
        return self.step_command(v, omega)

    def step_command(self, v: float, omega: float) -> tuple[Term, float, bool, bool, dict]:
        """Apply a continuous command for one control period."""
        before = self.tracker.progress_m
        info = self.world.step(v, omega)
        state = self._observe()
        reward = PROGRESS_GAIN * (self.tracker.progress_m - before) - STEP_COST
        out: dict[str, Any] = {"success": False, "task": self.task_index}
        terminated = False
        hit_onset = info.hit and not self.was_hit
        self.was_hit = info.hit
        if hit_onset:
            reward += HIT_REWARD
            terminated = self.end_on_hit
            out["reason"] = "hit"
        x, y, _ = self.world.pose
        if self.task.kind == "navigate":
            gx, gy = self.task.target
            if math.hypot(gx - x, gy - y) <= GOAL_RADIUS:
                reward += GOAL_REWARD
                terminated, out["success"], out["reason"] = True, True, "goal"
        else:
            assert self.world.leader is not None
            lx, ly = self.world.leader.position
            gap = math.hypot(lx - x, ly - y)
            if self.world.leader.finished and gap <= FOLLOW_END_M:
                reward += GOAL_REWARD
                terminated, out["success"], out["reason"] = True, True, "leader_end"
            elif self.world.time_s > FOLLOW_GRACE_S and gap > FOLLOW_LOST_M:
                reward += HIT_REWARD  # losing the leader ends the episode like a crash
                terminated, out["reason"] = True, "lost"
        if info.broken or info.stuck:
            reward += HIT_REWARD
            terminated, out["reason"] = True, "broken" if info.broken else "stuck"
        truncated = not terminated and self.world.steps >= self.max_steps
        if truncated:
            out["reason"] = "timeout"
        out["steps"] = self.world.steps
        return state, float(reward), terminated, truncated, out


class RouteTeacher:
    """Scripted teacher: asked only when no r-action applies; answers with the planner
    expert's discrete choice for the current route point, turning in place when the lane
    ahead is blocked (:func:`route_action`)."""

    def __init__(self, env: RobotEnv):
        self.env = env
        self.asked = 0

    def advise(self, kind, state, rstate, applicable):  # noqa: ARG002
        if applicable:
            return None
        self.asked += 1
        assert self.env.snap is not None
        return route_action(self.env.snap)


class KeyboardTeacher:
    """Interactive teacher (optional, needs pygame-ce): arrow keys choose the action.

    Up = go_forward, Down = go_back, Left = turn_left, Right = turn_right; waits for a key.
    """

    KEYS = {"up": "go_forward", "down": "go_back", "left": "turn_left", "right": "turn_right"}

    def __init__(self) -> None:
        try:
            import pygame  # noqa: PLC0415
        except ImportError as e:  # pragma: no cover - optional
            raise RuntimeError(
                "the interactive teacher needs pygame-ce: pip install pygame-ce"
            ) from e
        self.pg = pygame
        pygame.init()
        self.screen = pygame.display.set_mode((320, 80))
        pygame.display.set_caption("pyrelrl robot teacher: arrow keys")
        self.asked = 0

    def advise(self, kind, state, rstate, applicable):  # noqa: ARG002  # pragma: no cover
        if applicable:
            return None
        self.asked += 1
        pg = self.pg
        while True:
            for ev in pg.event.get():
                if ev.type == pg.KEYDOWN:
                    name = pg.key.name(ev.key)
                    if name in self.KEYS:
                        return self.KEYS[name]
                    if name == "escape":
                        return None
            pg.time.wait(20)


# ---------------------------------------------------------------------------------------
# Traces -> frames, transitions and LWR registers


@dataclass
class TraceStates:
    """The per-step snapshots and state terms of one trace, plus what the expert did."""

    trace: Trace
    source: str
    snaps: list[Snapshot]
    terms: list[Term]
    progress: list[float]


def trace_states(trace: Trace, robot_map: RobotMap, source: str = "") -> TraceStates:
    """Replay a trace's poses through the route tracker and build its state terms."""
    if trace.map != robot_map.name:
        raise ValueError(f"trace {source} is for map {trace.map!r}, not {robot_map.name!r}")
    task = robot_map.tasks[trace.task_index]
    planner = GridPlanner(robot_map) if task.kind == "navigate" else None
    tracker = RouteTracker(task, planner)
    snaps, terms, progress = [], [], []
    for st in trace.steps:
        leader = None
        finished = False
        if task.kind == "follow":
            a = st.features.get("leader_angle")
            d = st.features.get("leader_distance")
            if a is None or d is None:
                raise ValueError(f"{source}: follow trace step without leader features")
            x, y, th = st.pose
            ang = th + math.radians(a)
            leader = (x + d * math.cos(ang), y + d * math.sin(ang))
            assert task.leader is not None
            end = task.leader[-1]
            finished = math.hypot(leader[0] - end[0], leader[1] - end[1]) < 0.03
        point = tracker.update(st.pose, leader)
        snap = snapshot(st.pose, st.laser, st.place, task, point, leader, finished)
        snaps.append(snap)
        terms.append(state_term(snap, st.landmarks))
        progress.append(tracker.progress_m)
    return TraceStates(trace, source, snaps, terms, progress)


def frames(traces: Iterable[TraceStates], kind: str) -> list[Frame]:
    """BC frames: every step's state term with the expert's discrete action."""
    out = []
    for ts in traces:
        for i, (term, st) in enumerate(zip(ts.terms, ts.trace.steps, strict=True)):
            out.append(Frame(term, {kind: st.action}, ts.source, i))
    return out


def transitions(traces: Iterable[TraceStates], kind: str) -> list[list[Transition]]:
    """Expert transitions with the environment's reward, for Q seeding."""
    episodes = []
    for ts in traces:
        steps = ts.trace.steps
        success = bool(ts.trace.summary and ts.trace.summary.get("success"))
        ep = []
        for i in range(len(steps) - 1):
            r = PROGRESS_GAIN * (ts.progress[i + 1] - ts.progress[i]) - STEP_COST
            last = i == len(steps) - 2
            if last and success:
                r += GOAL_REWARD
            ep.append(
                Transition(
                    ts.terms[i], {kind: steps[i].action}, r, ts.terms[i + 1], last and success
                )
            )
        episodes.append(ep)
    return episodes


def lwr_key(rstate: tuple, action: str) -> tuple:
    """LWR registers are grouped by r-state *and* the discrete action taken (so a
    go_forward never averages with a turn)."""
    return (*rstate, t("action", action))


def metres_per_step(trace: Trace) -> float:
    """Path length of a trace over its number of steps (its mean speed per decision)."""
    if len(trace.steps) < 2:
        return 0.0
    xy = np.array([st.pose[:2] for st in trace.steps], dtype=float)
    return float(np.hypot(*np.diff(xy, axis=0).T).sum()) / len(trace.steps)


def build_lwr(
    domain: Any, traces: Iterable[TraceStates], kind: str, *, speed_power: float = 1.0
) -> LWRDatabase:
    """The register database (r-state + action, features, (v, omega)) of the traces.

    Each register weighs its trace's metres per step, normalised to a mean of 1 over the
    traces, to the power ``speed_power``. At 1 each trace counts by the route it covers,
    not by how long it took (a slow driver leaves more registers per metre; see
    :mod:`pyrelrl.learn.lwr`); above 1 the faster demonstrations count more, so that the
    continuous policy drives like the faster drivers instead of like their average.
    """
    if not (math.isfinite(speed_power) and speed_power >= 0):
        raise ValueError(f"speed_power must be finite and >= 0, not {speed_power!r}")
    traces = list(traces)
    per = [metres_per_step(ts.trace) for ts in traces]
    moving = [p for p in per if p > 0]
    unit = float(np.mean(moving)) if moving else 1.0
    db = LWRDatabase(LWR_SCALE)
    for ts, p in zip(traces, per, strict=True):
        w = (p / unit) ** speed_power if p > 0 else 1.0
        for term, snap, st in zip(ts.terms, ts.snaps, ts.trace.steps, strict=True):
            rs = domain.rstate(kind, term)
            db.add(lwr_key(rs, st.action), snap.lwr_features(), (st.v, st.omega), w)
    return db


# ---------------------------------------------------------------------------------------
# Sampling (pyrelrl check)


def sample_states(kind: str, n: int, seed: int) -> list[Term]:
    """``n`` state terms of random poses on the training map (map1) for ``kind``: robot,
    goal (or leader) and route point placed at random in free space, real sensor readings
    and landmarks, the place classifier's place."""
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


def rules_path() -> Path:
    """The shipped ``rules.pl`` of the robot domain."""
    from pyrelrl.paths import domain_dir

    return domain_dir("robot") / "rules.pl"
