"""The flight domain's registry entry: what the one pipeline needs to train, evaluate and
export flight policies (``pyrelrl train flight``, ``pyrelrl flight train``).

The configuration is the core's (:mod:`pyrelrl.learn.config`) plus the sections of
:mod:`pyrelrl.flight.sections`; ``domains/flight/experiments/*.toml`` are the chapter's
experiments 1-5 and their variants, ``domains/flight/train.toml`` the default.
"""

from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Term
from pyrelrl.fileio import atomic_write_text
from pyrelrl.flight import demonstrations as demos
from pyrelrl.flight.curves import learning_curves, plot_curves
from pyrelrl.flight.env import FlightEnv
from pyrelrl.flight.evaluation import evaluate
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.sections import (
    MISSION_COPY,
    SECTIONS,
    check,
    environment,
    experts,
    exploration_mission_of,
    kinds_of,
    mission_file,
    mission_of,
    rewards,
)
from pyrelrl.flight.teachers import ScriptedTeacher
from pyrelrl.flight.traces import Trace, record_flight
from pyrelrl.learn import Policy, RunConfig
from pyrelrl.learn.pipeline import RunContext
from pyrelrl.learn.seeding import Demonstrations
from pyrelrl.registry import DomainSpec

DEFAULT_POLICY = "exp1_compact"
"""The best shipped policy: ``pyrelrl flight eval/tables/plot`` without ``--policy``."""


@functools.lru_cache(maxsize=4)
def _sample_flight(seed: int) -> Trace:
    """One scripted flight per seed, shared by the samples of every kind."""
    return record_flight("eight_goals", pilot="pid-noisy", turbulence=10, seed=seed)


class FlightSpec(DomainSpec):
    name = "flight"
    description = "fly a JSBSim T-6 through waypoints with two stick controllers (chapter 1-5)"
    sections = SECTIONS
    success_key = "w100"

    def default_policy(self) -> Path | None:
        path = self.folder() / "policies" / DEFAULT_POLICY
        return path if (path / "policy.json").is_file() else None

    def example_queries(self) -> list[str]:
        """A state of a scripted flight (``flight(Dist, Elev, Orient, Roll, RollTrend,
        BankErr, ElevTrend)``, feet and degrees) seen by the compact controllers of the
        default policy: the aileron r-state, the elevator's r-actions, the aileron's choice."""
        s = "S = flight(5787.1, -0.18, -5.34, -12.1, 0.06, -1.46, -0.09)"
        return [
            f"{s}, relrl:rstate(flight, al_c, S, RS).",
            f"{s}, relrl:applicable(flight, el_c, S, Actions).",
            f"{s}, relrl:best_action(flight, al_c, S, Id, Moves).",
        ]

    def make_env(self, config: RunConfig) -> FlightEnv:
        check(config)
        return _flight_env(config, mission_of(config))

    def exploration_env(self, config: RunConfig) -> FlightEnv:
        check(config)
        return _flight_env(config, exploration_mission_of(config))

    def demonstrations(self, config: RunConfig, out: Path, *, progress: bool) -> Demonstrations:
        ex = experts(config)
        traces = demos.record_traces(
            mission_of(config),
            ex.pilots,
            turbulence=ex.turbulence,
            seed=ex.seed,
            environment=environment(config),
            out=out,
            progress=progress,
        )
        traces += demos.read_traces([config.resolve(f) for f in ex.files])
        return demos.demonstrations(traces, kinds_of(config), rewards(config))

    def teacher(self, env: Any, config: RunConfig) -> ScriptedTeacher:
        ex = experts(config)
        return ScriptedTeacher(env, ex.teacher, intervenes=ex.teacher_intervenes)

    def sample_states(self, kind: str, n: int, seed: int) -> list[Term]:
        """``n`` state terms of ``kind`` from a scripted flight of the 8-goal mission at
        maximum turbulence."""
        frames = demos.trace_frames(_sample_flight(seed), [kind])
        rng = np.random.default_rng(seed)
        picks = rng.choice(len(frames), size=min(n, len(frames)), replace=False)
        return [frames[int(i)].state for i in sorted(picks)]

    def evaluate(
        self, policy: Policy, config: RunConfig, *, episodes: int, seed: int, progress: bool
    ) -> dict[str, Any]:
        """``episodes`` greedy flights of the configured mission and turbulence: the figures
        of ``pyrelrl flight eval`` without what differs between two equal runs (wall time,
        folder paths)."""
        figures = evaluate(
            policy,
            config,
            mission_of(config, policy.folder),
            turbulence=environment(config).turbulence,
            trials=episodes,
            seed=seed,
            progress=progress,
        )
        for volatile in ("seconds", "policy", "mission_file"):
            figures.pop(volatile)
        return figures

    def finish(self, ctx: RunContext) -> dict[str, Any]:
        """``curves.json`` / ``curves.png`` from every training flight's row, and the mission
        file beside the policy when it is not a shipped one."""
        block = ctx.config.section("curves").block
        curves = learning_curves(ctx.result.history, block)
        atomic_write_text(ctx.out / "curves.json", json.dumps(curves, indent=1))
        png = plot_curves(curves, ctx.out / "curves.png", ctx.config.name)
        report: dict[str, Any] = {
            "flights": len(ctx.result.history),
            "curves": "curves.json",
            "curves_png": "curves.png" if png else None,
        }
        source = mission_file(ctx.config, ctx.out)
        if source is not None:
            copy = ctx.out / MISSION_COPY
            if source.resolve() != copy.resolve():
                atomic_write_text(copy, source.read_text(encoding="utf-8"))
            report["mission_file"] = MISSION_COPY
        return report

    def add_commands(self, subparsers: Any) -> None:
        from pyrelrl.flight.cli import register

        register(subparsers)

    def demo(self, out: Path, *, seed: int) -> dict[str, Any]:
        from pyrelrl.flight.tables import demo_tables

        return demo_tables(out, seed=seed)


def _flight_env(config: RunConfig, mission: Mission) -> FlightEnv:
    env = environment(config)
    return FlightEnv(
        mission, kinds_of(config), turbulence=env.turbulence, rewards=rewards(config), sim=env.sim()
    )


SPEC = FlightSpec()
