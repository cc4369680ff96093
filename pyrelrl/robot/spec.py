"""The robot as a domain of the one pipeline: its configuration sections and registry entry.

``pyrelrl train robot`` (or ``pyrelrl robot train``) runs ``domains/robot/train.toml``:
traces of the scripted drivers -> behavioural cloning -> Q seeded from the traces' returns
-> rQ-learning with the route teacher -> the exported policy, plus the registers built from
the same traces for the continuous modes (``lwr.json``: LWR regression; ``triangulation.json``:
the chapter's triangulated corrections). The robot's own sections:

``[environment]``   ``map`` (a shipped map name or a ``.toml`` file), ``kind`` (the feature
                    kind: navigate, follow, chapter_navigate, chapter_follow)
``[demonstrations]`` ``traces`` recorded by ``drivers`` in turn, or the trace ``files``
                    (``.jsonl`` files or folders) instead
``[lwr]``           ``scale`` of the LWR features, ``speed_power`` of the register weights,
                    ``bandwidth`` (m) of the triangulated mode's kernel
``[evaluation]``    ``map`` ("" = the training map), ``mode`` (discrete, continuous or
                    triangulated),
                    ``tasks`` (indices; empty = every task of the kind), ``max_steps``

Map files are looked up relative to the configuration's folder, then as a file of that name
in it (a run folder keeps a copy of the map it was trained on), then relative to the
current directory.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyrelrl.errors import ConfigError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.learn import Domain, LWRDatabase, Policy, RunConfig, TriangulatedRegisters
from pyrelrl.learn.config import CONFIG_FILE
from pyrelrl.learn.pipeline import RunContext
from pyrelrl.registry import DomainSpec
from pyrelrl.robot.env import RobotEnv
from pyrelrl.robot.evaluation import MODES, evaluate_policy
from pyrelrl.robot.experts import DRIVERS
from pyrelrl.robot.lwr import (
    BANDWIDTH_M,
    LWR_FEATURES,
    LWR_FILE,
    LWR_SCALE,
    TRIANGULATION_FILE,
    build_lwr,
    build_triangulation,
    lwr_to_json,
    read_lwr,
    read_triangulation,
    triangulation_to_json,
)
from pyrelrl.robot.maps import RobotMap, load_map
from pyrelrl.robot.recording import (
    TRACE_DRIVERS,
    RobotDemonstrations,
    demonstrations,
    load_traces,
    record_traces,
)
from pyrelrl.robot.route import RouteTeacher
from pyrelrl.robot.state import KINDS, sample_states, task_kind
from pyrelrl.robot.teaching import HandTeacher, Taught, make_teacher


@dataclass(frozen=True)
class Environment:
    """``[environment]``: the map and the feature kind learned on it."""

    map: str = "map1"
    kind: str = field(default="navigate", metadata={"choices": KINDS})


@dataclass(frozen=True)
class Experts:
    """``[demonstrations]``: trace ``i`` by ``drivers[i % len(drivers)]`` on task ``i``
    modulo the kind's tasks, noise seed ``i`` (written to the run folder's ``traces/``),
    or the traces of ``files`` (relative to the configuration)."""

    traces: int = field(default=15, metadata={"min": 0})
    drivers: tuple[str, ...] = TRACE_DRIVERS
    files: tuple[str, ...] = ()


@dataclass(frozen=True)
class Registers:
    """``[lwr]``: the continuous modes' registers (see :mod:`pyrelrl.robot.lwr`)."""

    scale: tuple[float, ...] = LWR_SCALE
    speed_power: float = field(default=1.0, metadata={"min": 0.0})
    bandwidth: float = field(default=BANDWIDTH_M, metadata={"min": 0.01, "omit_default": True})


@dataclass(frozen=True)
class Evaluation:
    """``[evaluation]``: what ``pyrelrl eval robot`` and periodic evaluations drive."""

    map: str = ""
    mode: str = field(default="discrete", metadata={"choices": MODES})
    tasks: tuple[int, ...] = ()
    max_steps: int = field(default=1500, metadata={"min": 1})


def find_map(ref: str, config: RunConfig) -> Path | str:
    """The map ``ref`` names (see the module docstring): a shipped name is kept as is."""
    if not Path(ref).suffix:
        return ref
    candidates = [config.resolve(ref)]
    if config.path is not None:
        candidates.append(config.path.parent / Path(ref).name)
    candidates.append(Path(ref))
    candidates = list(dict.fromkeys(candidates))
    for path in candidates:
        if path.is_file():
            return path
    raise ConfigError(
        f"map {ref!r} not found (looked at {', '.join(map(str, candidates))})", config.path
    )


def shipped_policy(kind: str) -> Path:
    """The folder of the policy shipped for ``navigate`` or ``follow``."""
    return SPEC.folder() / "policies" / task_kind(kind)


class RobotSpec(DomainSpec):
    """The registry entry of the robot domain."""

    name = "robot"
    description = "mobile robot in pymunk: navigation and following over natural landmarks"
    sections = {
        "environment": Environment,
        "demonstrations": Experts,
        "lwr": Registers,
        "evaluation": Evaluation,
    }
    success_key = "success"

    def default_policy(self) -> Path | None:
        path = shipped_policy("navigate")
        return path if (path / "policy.json").is_file() else None

    def robot_map(self, config: RunConfig, ref: str | None = None) -> RobotMap:
        """The training map of ``config`` (or the map ``ref``)."""
        env: Environment = config.section("environment")
        return load_map(find_map(ref or env.map, config))

    def example_queries(self) -> list[str]:
        """A corridor on map1 seen by the navigate kind (``robot(Place, Goal, Route, Leader,
        Free, Doors, Walls, Corners, Obstacles)``, degrees and metres): the r-state, the
        r-actions on offer, the policy's choice."""
        s = (
            "S = robot(in_corridor, goal(-91.4, 7.0), route(-61.2, 0.76), none, "
            "free(0.54, 0.45, 0.95), [], [wall(-25.8, 0.9, 2.34), wall(64.3, 0.48, 1.12)], "
            "[corner(2.0, 1.01)], [obstacle(150.0, 1.01)])"
        )
        return [
            f"{s}, relrl:rstate(robot, navigate, S, RS).",
            f"{s}, relrl:applicable(robot, navigate, S, Actions).",
            f"{s}, relrl:best_action(robot, navigate, S, Id, Moves).",
        ]

    def make_env(self, config: RunConfig) -> RobotEnv:
        env: Environment = config.section("environment")
        _check(config)
        return RobotEnv(self.robot_map(config), env.kind, max_steps=config.training.max_steps)

    def demonstrations(
        self, config: RunConfig, out: Path, *, progress: bool
    ) -> RobotDemonstrations:
        env: Environment = config.section("environment")
        ex: Experts = config.section("demonstrations")
        m = self.robot_map(config)
        if ex.files:
            paths = [config.resolve(f) for f in ex.files]
            traces = load_traces(paths, env.kind)
            sources = [str(p) for p in paths]
        else:
            traces = record_traces(m, env.kind, ex.traces, out / "traces", ex.drivers)
            sources = [f"traces/{task_kind(env.kind)}_{i:02d}.jsonl" for i in range(ex.traces)]
        return demonstrations(traces, m, env.kind, sources)

    def teacher(self, env: Any, config: RunConfig) -> RouteTeacher:
        return RouteTeacher(env)

    def sample_states(self, kind: str, n: int, seed: int) -> list[Any]:
        return sample_states(kind, n, seed)

    def evaluate(
        self, policy: Policy, config: RunConfig, *, episodes: int, seed: int, progress: bool
    ) -> dict[str, Any]:
        return self.evaluation(policy, config, runs=episodes, seed=seed, progress=progress)

    def evaluation(
        self,
        policy: Policy,
        config: RunConfig,
        *,
        runs: int | None = None,
        seed: int = 0,
        progress: bool = False,
        teacher: str = "scripted",
        taught: Taught | None = None,
    ) -> dict[str, Any]:
        """:func:`evaluate_policy` as ``[evaluation]`` says (``runs`` None: each task once),
        with the teacher named ``teacher`` (:data:`pyrelrl.robot.teaching.TEACHERS`)."""
        ev: Evaluation = config.section("evaluation")
        folder = policy.folder
        lwr = read_lwr(folder) if folder is not None else None
        tri = read_triangulation(folder) if folder is not None else None
        if tri is not None:  # the kernel is a query parameter: --set lwr.bandwidth=... applies
            tri.bandwidth = config.section("lwr").bandwidth
        if ev.mode == "continuous" and lwr is None:
            raise ConfigError("the continuous mode needs the policy folder's lwr.json", folder)
        if ev.mode == "triangulated" and tri is None:
            raise ConfigError(
                f"the triangulated mode needs the policy folder's {TRIANGULATION_FILE}"
                " (pyrelrl robot registers --policy DIR writes it)",
                folder,
            )
        robot_map = self.robot_map(config, ev.map or None)
        asked = make_teacher(teacher, robot_map)
        try:
            return evaluate_policy(
                policy,
                robot_map,
                ev.mode,
                lwr=lwr,
                triangulation=tri,
                tasks=ev.tasks,
                runs=runs,
                seed=seed,
                max_steps=ev.max_steps,
                progress=progress,
                teacher=asked,
                taught=taught,
            )
        finally:
            if isinstance(asked, HandTeacher):
                asked.close()

    def finish(self, ctx: RunContext) -> dict[str, Any]:
        """The registers from the run's traces (recorded again after a resume: recording is
        deterministic), and a copy of a map file, so that the run folder evaluates alone."""
        config = ctx.config
        demos = ctx.demonstrations
        if not isinstance(demos, RobotDemonstrations):
            demos = self.demonstrations(config, ctx.out, progress=False)
        kind = config.section("environment").kind
        db, tri = write_registers(ctx.domain, config, demos, ctx.out)
        rstates = {ctx.domain.rstate(kind, f.state) for f in demos.frames}
        source = find_map(config.section("environment").map, config)
        if isinstance(source, Path):
            copy = ctx.out / source.name
            if copy.name != CONFIG_FILE and source.resolve() != copy.resolve():
                atomic_write_text(copy, source.read_text(encoding="utf-8"))
        return {
            "lwr_file": LWR_FILE,
            "lwr_registers": len(db),
            "triangulation_file": TRIANGULATION_FILE,
            "triangulation_registers": len(tri),
            "rstates_in_traces": len(rstates),
        }

    def add_commands(self, subparsers: Any) -> None:
        from pyrelrl.robot.cli import register

        register(subparsers)

    def demo(self, out: Path, *, seed: int) -> dict[str, Any] | None:
        from pyrelrl.robot.demo import run_demo

        return run_demo(out, seed=seed)


def write_registers(
    domain: Domain, config: RunConfig, demos: RobotDemonstrations, out: Path
) -> tuple[LWRDatabase, TriangulatedRegisters]:
    """``lwr.json`` and ``triangulation.json`` of ``demos``' traces into ``out`` (atomic)."""
    kind = config.section("environment").kind
    reg: Registers = config.section("lwr")
    db = build_lwr(domain, demos.traces, kind, speed_power=reg.speed_power, scale=reg.scale)
    tri = build_triangulation(
        domain, demos.traces, kind, speed_power=reg.speed_power, bandwidth=reg.bandwidth
    )
    atomic_write_text(out / LWR_FILE, json.dumps(lwr_to_json(db)))
    atomic_write_text(out / TRIANGULATION_FILE, json.dumps(triangulation_to_json(tri)))
    return db, tri


def _check(config: RunConfig) -> None:
    """What the sections' types cannot say, refused before any work."""
    ex: Experts = config.section("demonstrations")
    unknown = sorted(set(ex.drivers) - set(DRIVERS))
    if unknown or not ex.drivers:
        raise ConfigError(
            f"demonstrations.drivers: unknown {unknown or 'none given'} (known: {sorted(DRIVERS)})",
            config.path,
        )
    reg: Registers = config.section("lwr")
    if len(reg.scale) != len(LWR_FEATURES) or min(reg.scale) <= 0:
        raise ConfigError(
            f"lwr.scale: {len(LWR_FEATURES)} positive numbers ({', '.join(LWR_FEATURES)}), "
            f"not {list(reg.scale)}",
            config.path,
        )


SPEC = RobotSpec()
