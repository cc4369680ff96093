"""Evaluation of a robot policy: every task of its kind on a map, driven by the greedy policy
in discrete, continuous (LWR regression) or triangulated (the chapter's continuous actions)
mode, scored by :func:`pyrelrl.robot.run.run_task` (path
error against the planner expert's driven path for the same task, proximity penalty, time).

Run ``j`` of an evaluation drives the kind's task ``ids[j % len(ids)]`` (task index ``i``)
with sensor-noise seed ``i + 1000 * (seed + j // len(ids))``: one lap over the tasks with
seed 0 is the chapter's experiment (noise seed = task index).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import Any

import numpy as np

from pyrelrl.errors import ConfigError
from pyrelrl.learn import LWRDatabase, Policy, TriangulatedRegisters
from pyrelrl.progress import Progress
from pyrelrl.robot.experts import make_driver
from pyrelrl.robot.lwr import anchors, lwr_key
from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.places import default_classifier
from pyrelrl.robot.planner import GridPlanner
from pyrelrl.robot.route import RouteTracker, observe
from pyrelrl.robot.run import RunResult, run_task
from pyrelrl.robot.state import task_kind
from pyrelrl.robot.teaching import Taught, Teacher, scripted_teacher
from pyrelrl.robot.world import DISCRETE_COMMANDS, World

MODES = ("discrete", "continuous", "triangulated")
LAP_SEEDS = 1000


def modes_with(triangulation: TriangulatedRegisters | None) -> tuple[str, ...]:
    """The :data:`MODES` a policy folder can be driven in: ``triangulated`` needs its
    ``triangulation.json`` (a folder trained before it existed: ``pyrelrl robot registers``)."""
    return tuple(m for m in MODES if m != "triangulated" or triangulation is not None)


class PolicyController:
    """The greedy policy as a controller for :func:`run_task`.

    Each decision: state term -> :meth:`Policy.act` (r-state, offered r-actions, the one
    greedy rule) -> discrete command, or (``continuous``) the LWR over the registers of the
    same r-state and action, or (``triangulated``) the discrete command plus the chapter's
    triangulated corrections of the registers of the same r-state; both fall back to the
    discrete command without a register of weight. Where
    no r-action applies the teacher answers (counted in ``counts["teacher"]``; the default
    is the scripted route teacher); with no teacher, or a teacher who gives no answer, the
    run ends there (``quit_reason`` ``no_action``, counted in ``counts["unanswered"]``). With
    ``taught`` each answer is also induced as an r-action (:mod:`pyrelrl.robot.teaching`).
    """

    def __init__(
        self,
        policy: Policy,
        robot_map: RobotMap,
        mode: str,
        *,
        lwr: LWRDatabase | None = None,
        triangulation: TriangulatedRegisters | None = None,
        seed: int = 0,
        teacher: Teacher | None = scripted_teacher,
        taught: Taught | None = None,
        where: str = "",
    ):
        if mode not in MODES:
            raise ValueError(f"mode must be one of {', '.join(MODES)}, not {mode!r}")
        if mode == "continuous" and lwr is None:
            raise ValueError("the continuous mode needs the policy's LWR registers (lwr.json)")
        if mode == "triangulated" and triangulation is None:
            raise ValueError(
                "the triangulated mode needs the policy's registers (triangulation.json)"
            )
        self.policy, self.mode, self.lwr = policy, mode, lwr
        self.triangulation = triangulation
        self.kind = policy.kinds[0]
        self.planner = GridPlanner(robot_map)
        self.rng = np.random.default_rng(seed)
        self.tracker: RouteTracker | None = None
        self.counts: Counter[str] = Counter()
        self.teacher, self.taught, self.where = teacher, taught, where
        self.quit = False
        self.quit_reason = "no_action"

    def __call__(self, obs: Observation) -> tuple[float, float]:
        if obs.step == 0 or self.tracker is None:
            self.tracker = RouteTracker(obs.task, self.planner)
        snap, term = observe(obs, self.tracker)
        decision = self.policy.act(self.kind, term, self.rng)
        self.counts["decisions"] += 1
        if decision.action is None:
            answer = None if self.teacher is None else self.teacher(obs, snap)
            if answer is None:  # nobody to ask (no_action), or the person ended the run
                self.counts["unanswered"] += 1
                self.quit = True
                self.quit_reason = "no_action" if self.teacher is None else "ended"
                return 0.0, 0.0
            self.counts["teacher"] += 1
            action = answer
            if self.taught is not None:
                where = f"{self.where} step {obs.step}".strip()
                self.counts["stored"] += self.taught.learn(
                    self.policy, self.kind, term, action, where
                )
        else:
            action = str(decision.action)
        if self.mode == "continuous" and self.lwr is not None:
            cmd = self.lwr.predict(lwr_key(decision.rstate, action), snap.lwr_features())
            if cmd is not None:
                self.counts["lwr"] += 1
                return float(cmd[0]), float(cmd[1])
            self.counts["fallback"] += 1
        elif self.mode == "triangulated" and self.triangulation is not None:
            v, omega = DISCRETE_COMMANDS[action]
            fix = self.triangulation.correction(decision.rstate, anchors(term))
            if fix is not None:
                self.counts["lwr"] += 1
                return v + float(fix[0]), omega + float(fix[1])
            self.counts["fallback"] += 1
        return DISCRETE_COMMANDS[action]


def kind_tasks(robot_map: RobotMap, kind: str, only: Sequence[int] | None = None) -> list[int]:
    """Indices of the map's tasks of ``kind``'s task kind (those in ``only``, if given)."""
    tk = task_kind(kind)
    ids = [i for i, task in enumerate(robot_map.tasks) if task.kind == tk]
    return ids if not only else [i for i in ids if i in only]


def expert_runs(
    robot_map: RobotMap, kind: str, tasks: Sequence[int] | None = None
) -> dict[int, RunResult]:
    """The planner expert's run of every task of ``kind`` (or of those in ``tasks``): the
    reference paths."""
    world = World(robot_map)
    planner = GridPlanner(robot_map)
    out = {}
    for i in kind_tasks(robot_map, kind, tasks):
        ctl = make_driver("planner", robot_map, robot_map.tasks[i], 0, planner)
        out[i] = run_task(world, robot_map.tasks[i], ctl, seed=0)
    return out


def task_row(i: int, res: RunResult, counts: Counter[str] | None = None) -> dict[str, Any]:
    """The figures of one run of task ``i``."""
    row = {
        "task": i,
        "success": bool(res.success),
        "reason": res.reason,
        "path_error": None if res.path_error is None else round(float(res.path_error), 6),
        "proximity_penalty": float(res.penalty),
        "time_s": round(float(res.time_s), 2),
        "hits": res.hits,
    }
    if counts is not None:
        row.update({k: int(v) for k, v in counts.items()})
    return row


def summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Runs, success rate and the means of the rows' figures."""

    def mean(key: str) -> float | None:
        vals = [r[key] for r in rows if r.get(key) is not None]
        return float(np.mean(vals)) if vals else None

    return {
        "runs": len(rows),
        "success_rate": float(np.mean([r["success"] for r in rows])) if rows else 0.0,
        "path_error": mean("path_error"),
        "proximity_penalty": mean("proximity_penalty"),
        "time_s": mean("time_s"),
        "hits": mean("hits"),
    }


def evaluate_policy(
    policy: Policy,
    robot_map: RobotMap,
    mode: str,
    *,
    lwr: LWRDatabase | None = None,
    triangulation: TriangulatedRegisters | None = None,
    tasks: Sequence[int] | None = None,
    runs: int | None = None,
    seed: int = 0,
    experts: dict[int, RunResult] | None = None,
    max_steps: int = 1500,
    keep_paths: bool = False,
    progress: bool = False,
    teacher: Teacher | None = scripted_teacher,
    taught: Taught | None = None,
) -> dict[str, Any]:
    """``runs`` runs (default: one per task) of the policy on the map's tasks of its kind
    (those in ``tasks``), seeded as the module docstring says; figures per run and averaged.
    With ``keep_paths`` the driven paths go in ``paths`` (one per run). ``teacher`` and
    ``taught``: see :class:`PolicyController`; ``teacher_share`` is the share of all
    decisions the teacher made."""
    kind = policy.kinds[0]
    ids = kind_tasks(robot_map, kind, tasks)
    if not ids:
        which = f" among tasks {list(tasks)}" if tasks else ""
        raise ConfigError(
            f"no {task_kind(kind)} task{which} in map {robot_map.name}", robot_map.path
        )
    experts = experts if experts is not None else expert_runs(robot_map, kind, ids)
    world = World(robot_map)
    clf = default_classifier()
    n = len(ids) if runs is None else runs
    rows, paths = [], []
    bar = Progress(n, f"evaluating robot {kind} {mode} on {robot_map.name}", enabled=progress)
    for j in range(n):
        i = ids[j % len(ids)]
        noise = i + LAP_SEEDS * (seed + j // len(ids))
        ctl = PolicyController(
            policy,
            robot_map,
            mode,
            lwr=lwr,
            triangulation=triangulation,
            seed=noise,
            teacher=teacher,
            taught=taught,
            where=f"evaluation on {robot_map.name}, task {i}, noise seed {noise}",
        )
        ref = experts[i].path if i in experts else None
        res = run_task(
            world,
            robot_map.tasks[i],
            ctl,
            seed=noise,
            max_steps=max_steps,
            place_classifier=clf,
            reference=ref,
        )
        rows.append(task_row(i, res, ctl.counts))
        if keep_paths:
            paths.append(res.path.tolist())
        bar.update(1)
    bar.close()
    out = {
        "map": robot_map.name,
        "task": task_kind(kind),
        "mode": mode,
        **summary(rows),
        "teacher_share": _share(rows, "teacher"),
        "unanswered": sum(r.get("unanswered", 0) for r in rows),
        "per_task": rows,
    }
    if keep_paths:
        out["paths"] = paths
    return out


def _share(rows: list[dict[str, Any]], key: str) -> float:
    decisions = sum(r.get("decisions", 0) for r in rows)
    return sum(r.get(key, 0) for r in rows) / decisions if decisions else 0.0
