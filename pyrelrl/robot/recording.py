"""The experts' demonstrations: traces recorded by the scripted drivers (or read from
files), replayed into state terms, and turned into cloning frames and seeding transitions.

``record_traces`` drives trace ``i`` with driver ``drivers[i % len(drivers)]`` on the map's
task ``i % tasks`` of the kind, sensor-noise seed ``i``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from pyrelrl.engine import Term
from pyrelrl.errors import ConfigError
from pyrelrl.learn import Demonstrations, Frame, Transition
from pyrelrl.robot.env import GOAL_REWARD, progress_reward
from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.places import default_classifier
from pyrelrl.robot.planner import GridPlanner
from pyrelrl.robot.route import RouteTracker
from pyrelrl.robot.state import Snapshot, snapshot, state_term, task_kind
from pyrelrl.robot.traces import Trace, read_trace, record_task

TRACE_DRIVERS = ("planner", "planner_slow", "planner_fast", "planner_noisy")


def record_traces(
    robot_map: RobotMap,
    kind: str,
    n: int,
    out: Path | None = None,
    drivers: Sequence[str] = TRACE_DRIVERS,
) -> list[Trace]:
    """``n`` traces of the map's tasks of ``kind`` by ``drivers`` in turn (see the module
    docstring); written to ``out/<task kind>_<i>.jsonl`` when ``out`` is given."""
    ids = [i for i, tk in enumerate(robot_map.tasks) if tk.kind == task_kind(kind)]
    if not ids:
        raise ConfigError(f"no {task_kind(kind)} task in the map", robot_map.path)
    clf = default_classifier()
    traces = []
    for i in range(n):
        driver = drivers[i % len(drivers)]
        path = None if out is None else Path(out) / f"{task_kind(kind)}_{i:02d}.jsonl"
        tr, _ = record_task(
            robot_map, ids[i % len(ids)], driver, seed=i, out=path, place_classifier=clf
        )
        traces.append(tr)
    return traces


def load_traces(paths: Iterable[Path], kind: str) -> list[Trace]:
    """The traces of ``paths``: ``.jsonl`` files, or folders of ``<task kind>_*.jsonl``
    (sorted); errors name file and line."""
    files: list[Path] = []
    for p in paths:
        if p.is_dir():
            found = sorted(p.glob(f"{task_kind(kind)}_*.jsonl"))
            if not found:
                raise ConfigError(f"no {task_kind(kind)}_*.jsonl traces", p)
            files += found
        elif p.is_file():
            files.append(p)
        else:
            raise ConfigError("no such trace file or folder", p)
    return [read_trace(f) for f in files]


@dataclass
class TraceStates:
    """The per-step snapshots and state terms of one trace, plus what the expert did."""

    trace: Trace
    source: str
    snaps: list[Snapshot]
    terms: list[Term]
    progress: list[float]


def trace_source(trace: Trace) -> str:
    """How the clauses a trace induces name it in ``learned.pl``."""
    return f"trace {trace.driver} task {trace.task_index} seed {trace.seed}"


def trace_states(trace: Trace, robot_map: RobotMap, source: str = "") -> TraceStates:
    """Replay a trace's poses through the route tracker and build its state terms."""
    if trace.map != robot_map.name:
        raise ConfigError(f"trace {source} is for map {trace.map!r}, not {robot_map.name!r}")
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
            out.append(Frame(term, {kind: st.action}, ts.source, i, ts.trace.driver))
    return out


def transitions(traces: Iterable[TraceStates], kind: str) -> list[list[Transition]]:
    """Expert transitions with the environment's reward, for Q seeding."""
    episodes = []
    for ts in traces:
        steps = ts.trace.steps
        success = bool(ts.trace.summary and ts.trace.summary.get("success"))
        ep = []
        for i in range(len(steps) - 1):
            r = progress_reward(ts.progress[i], ts.progress[i + 1])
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


@dataclass
class RobotDemonstrations(Demonstrations):
    """The core's demonstrations plus the replayed traces (the LWR registers come from
    them)."""

    traces: list[TraceStates] = field(default_factory=list)


def demonstrations(
    traces: Sequence[Trace], robot_map: RobotMap, kind: str, sources: Sequence[str]
) -> RobotDemonstrations:
    """Frames, transitions and replayed traces of ``traces`` for ``kind``."""
    states = [trace_states(tr, robot_map, trace_source(tr)) for tr in traces]
    return RobotDemonstrations(
        frames=frames(states, kind),
        episodes=transitions(states, kind),
        sources=list(sources),
        traces=states,
    )
